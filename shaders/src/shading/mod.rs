//! The built-in shading models, each written once in the shader subset
//! (see [`writing_shaders`](crate::writing_shaders)): the CPU backend runs
//! the Rust, the GPU backend the WGSL that `shader!` translates from it.
//!
//! | model | fragment colour (linear RGB) |
//! |---|---|
//! | [`unlit`] | `base · vertex_colour` |
//! | [`lambert`] | `albedo · (ambient + Σ radiance · max(n·l, 0))` |
//! | [`blinn_phong`] | Lambert `+ specular · Σ radiance · max(n·h, 0)^shininess` (lights with n·l > 0) |
//! | [`textured`] | Lambert with `albedo = texture(uv) · base · vertex_colour` |
//! | [`normals`] | `n · 0.5 + 0.5` |
//! | [`depth`] | fragment depth in [0, 1] as grey |
//! | [`reflective`] | Blinn–Phong `+ specular · strength · environment(reflect(view, n))` (a cube map) |
//!
//! with `albedo = base · vertex_colour`, `n` the normalized interpolated
//! world normal, `radiance = colour · intensity` (divided by `1 + d²` for a
//! point or spot light at distance `d`, times a spot light's cone factor,
//! times the light's [shadow visibility](crate::shadow) when it casts
//! shadows), `l` the unit direction to the light, and
//! `h = normalize(l + to_eye)`. Alpha is the albedo's alpha.

pub mod blinn_phong;
pub mod depth;
pub mod lambert;
pub mod lighting;
pub mod line;
pub mod normals;
pub mod reflective;
pub mod sprite;
pub mod surface;
pub mod text;
pub mod textured;
pub mod unlit;

pub use surface::SurfaceVaryings;

use std::sync::{Arc, LazyLock};

use crate::program::{DynProgram, Erased};
use crate::scene::Shading;

impl Shading {
    /// The program of this built-in model (shared, created once).
    pub fn program(self) -> Arc<dyn DynProgram> {
        type Shared = LazyLock<Arc<dyn DynProgram>>;
        static UNLIT: Shared = LazyLock::new(Erased::<unlit::Shader>::shared);
        static LAMBERT: Shared = LazyLock::new(Erased::<lambert::Shader>::shared);
        static BLINN_PHONG: Shared = LazyLock::new(Erased::<blinn_phong::Shader>::shared);
        static TEXTURED: Shared = LazyLock::new(Erased::<textured::Shader>::shared);
        static NORMALS: Shared = LazyLock::new(Erased::<normals::Shader>::shared);
        static DEPTH: Shared = LazyLock::new(Erased::<depth::Shader>::shared);
        static SPRITE: Shared = LazyLock::new(Erased::<sprite::Shader>::shared);
        let program: &Shared = match self {
            Shading::Unlit => &UNLIT,
            Shading::Lambert => &LAMBERT,
            Shading::BlinnPhong => &BLINN_PHONG,
            Shading::Textured => &TEXTURED,
            Shading::Normals => &NORMALS,
            Shading::Depth => &DEPTH,
            Shading::Sprite => &SPRITE,
        };
        Arc::clone(program)
    }
}
