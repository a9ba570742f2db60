//! The shading models, each twice: WGSL for the GPU and Rust over
//! typed-math for the CPU, the same formulas in the same order.
//!
//! | model | fragment colour (linear RGB) |
//! |---|---|
//! | [`unlit`] | `base · vertex_colour` |
//! | [`lambert`] | `albedo · (ambient + Σ radiance · max(n·l, 0))` |
//! | [`blinn_phong`] | Lambert `+ specular · Σ radiance · max(n·h, 0)^shininess` (lights with n·l > 0) |
//! | [`textured`] | Lambert with `albedo = texture(uv) · base · vertex_colour` |
//! | [`normals`] | `n · 0.5 + 0.5` |
//! | [`depth`] | fragment depth in [0, 1] as grey |
//!
//! with `albedo = base · vertex_colour`, `n` the normalized interpolated
//! world normal, `radiance = colour · intensity` (divided by `1 + d²` for a
//! point light at distance `d`), `l` the unit direction to the light, and
//! `h = normalize(l + to_eye)`. Alpha is the albedo's alpha.

pub mod blinn_phong;
pub mod depth;
pub mod lambert;
pub mod lighting;
pub mod normals;
pub mod textured;
pub mod unlit;

use typed_math::{
    Affine, ClipPoint, Color, LinearRgba, Model, Normal3, NormalMatrix, Point2, Point3, Vec2, Vec3,
    World,
};

use crate::Uv;
use crate::layout::WgslStruct;
use crate::scene::Shading;
use crate::texture::Texture;
use crate::uniforms::{
    FrameUniforms, InstanceUniforms, LIGHT_DIRECTIONAL, LIGHT_POINT, LightUniform, MAX_LIGHTS,
    Vertex,
};

crate::varyings! {
    /// What the standard vertex stage hands to the built-in fragment
    /// stages, interpolated across the triangle.
    pub struct SurfaceVaryings {
        /// Surface position in world space.
        pub world_position: Point3<World>,
        /// Interpolated (not yet normalized) world-space normal.
        pub world_normal: Normal3<World>,
        /// Texture coordinates.
        pub uv: Point2<Uv>,
        /// Vertex colour.
        pub color: Color<LinearRgba>,
    }
}

/// The vertex stage shared by every model (WGSL `vs_main`) for one
/// instance, with the normal matrix unpacked from its padded uniform
/// layout once rather than per vertex.
#[derive(Clone, Copy, Debug)]
pub struct VertexStage<'a> {
    instance: &'a InstanceUniforms,
    normal_matrix: NormalMatrix<Model, World>,
}

impl<'a> VertexStage<'a> {
    /// The vertex stage of `instance`.
    pub fn new(instance: &'a InstanceUniforms) -> Self {
        Self {
            instance,
            normal_matrix: instance.normal_matrix.to_normal_matrix(),
        }
    }

    /// Runs the stage on one vertex.
    #[inline]
    pub fn run(&self, v: &Vertex) -> (ClipPoint, SurfaceVaryings) {
        let clip = self.instance.model_to_clip * v.position;
        let varyings = SurfaceVaryings {
            world_position: self.instance.model_to_world * v.position,
            world_normal: self.normal_matrix * v.normal,
            uv: v.uv,
            color: v.color,
        };
        (clip, varyings)
    }
}

/// The vertex stage for a single vertex (see [`VertexStage`] for many).
#[inline]
pub fn vertex(instance: &InstanceUniforms, v: &Vertex) -> (ClipPoint, SurfaceVaryings) {
    VertexStage::new(instance).run(v)
}

/// Shared WGSL of the temporary hand-written built-ins (replaced by the
/// `shader!` translation).
const SURFACE_VERTEX_WGSL: &str = "fn surface_vertex(v: Vertex) -> VertexResult {
    var varyings: SurfaceVaryings;
    varyings.world_position = (instance.model_to_world * vec4<f32>(v.position, 1.0)).xyz;
    varyings.world_normal = instance.normal_matrix * v.normal;
    varyings.uv = v.uv;
    varyings.color = v.color;
    return VertexResult(instance.model_to_clip * vec4<f32>(v.position, 1.0), varyings);
}
";
const LIGHTING_WGSL: &str = include_str!("lighting_tmp.wgsl");

macro_rules! builtin_program {
    ($module:ident, $name:literal, $textures:expr, $wgsl:expr, |$frame:ident, $instance:ident, $textures_arg:ident, $v:ident, $input:ident| $body:expr) => {
        /// The built-in program.
        pub struct Shader;
        impl crate::program::Program for Shader {
            type Params = crate::program::NoParams;
            type Varyings = super::SurfaceVaryings;
            const NAME: &'static str = $name;
            const TEXTURES: &'static [&'static str] = $textures;
            const VERTEX_FN: &'static str = "surface_vertex";
            const FRAGMENT_FN: &'static str = concat!(stringify!($module), "_fragment");
            const FRAGMENT_TAKES_INPUT: bool = true;
            fn wgsl_functions() -> Vec<&'static str> {
                vec![super::SURFACE_VERTEX_WGSL, super::LIGHTING_WGSL, $wgsl]
            }
            fn wgsl_structs() -> Vec<String> {
                Vec::new()
            }
            #[inline(always)]
            fn vertex(
                _frame: &crate::FrameUniforms,
                instance: &crate::InstanceUniforms,
                _params: &crate::program::NoParams,
                v: &crate::Vertex,
            ) -> (typed_math::ClipPoint, super::SurfaceVaryings) {
                super::vertex(instance, v)
            }
            #[inline(always)]
            #[allow(unused_variables)]
            fn fragment(
                $frame: &crate::FrameUniforms,
                $instance: &crate::InstanceUniforms,
                _params: &crate::program::NoParams,
                $textures_arg: &[std::sync::Arc<crate::Texture>],
                $v: &super::SurfaceVaryings,
                $input: &crate::program::FragmentInput,
            ) -> typed_math::Color<typed_math::LinearRgba> {
                $body
            }
        }
    };
}
pub(crate) use builtin_program;

impl Shading {
    /// The program of this built-in model.
    pub fn program(self) -> std::sync::Arc<dyn crate::program::DynProgram> {
        use crate::program::Erased;
        use std::sync::{Arc, LazyLock};
        type Shared = LazyLock<Arc<dyn crate::program::DynProgram>>;
        static UNLIT: Shared = LazyLock::new(Erased::<unlit::Shader>::shared);
        static LAMBERT: Shared = LazyLock::new(Erased::<lambert::Shader>::shared);
        static BLINN_PHONG: Shared = LazyLock::new(Erased::<blinn_phong::Shader>::shared);
        static TEXTURED: Shared = LazyLock::new(Erased::<textured::Shader>::shared);
        static NORMALS: Shared = LazyLock::new(Erased::<normals::Shader>::shared);
        static DEPTH: Shared = LazyLock::new(Erased::<depth::Shader>::shared);
        let program: &Shared = match self {
            Shading::Unlit => &UNLIT,
            Shading::Lambert => &LAMBERT,
            Shading::BlinnPhong => &BLINN_PHONG,
            Shading::Textured => &TEXTURED,
            Shading::Normals => &NORMALS,
            Shading::Depth => &DEPTH,
        };
        Arc::clone(program)
    }
}
