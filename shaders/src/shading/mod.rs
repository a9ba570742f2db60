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

/// What the vertex stage hands to the fragment stage, interpolated across
/// the triangle (the WGSL `VertexOutput` minus the position).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Varyings {
    /// Surface position in world space.
    pub world_position: Point3<World>,
    /// Interpolated (not yet normalized) world-space normal.
    pub world_normal: Normal3<World>,
    /// Texture coordinates.
    pub uv: Point2<Uv>,
    /// Vertex colour.
    pub color: Color<LinearRgba>,
}

/// The difference of two [`Varyings`]: what interpolation scales and adds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VaryingsDelta {
    world_position: Vec3<World>,
    world_normal: Normal3<World>,
    uv: Vec2<Uv>,
    color: Color<LinearRgba>,
}

impl typed_math::Linear for VaryingsDelta {
    const ZERO: Self = Self {
        world_position: Vec3::ZERO,
        world_normal: Normal3::new(0.0, 0.0, 0.0),
        uv: Vec2::ZERO,
        color: Color::<LinearRgba>::TRANSPARENT,
    };
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Self {
            world_position: self.world_position + o.world_position,
            world_normal: self.world_normal + o.world_normal,
            uv: self.uv + o.uv,
            color: self.color + o.color,
        }
    }
    #[inline(always)]
    fn scale(self, s: f32) -> Self {
        Self {
            world_position: self.world_position * s,
            world_normal: self.world_normal * s,
            uv: self.uv * s,
            color: self.color * s,
        }
    }
}

/// Positions and texture coordinates are affine, so varyings are too:
/// rasterizers interpolate them with `lerp` / `barycentric`.
impl Affine for Varyings {
    type Diff = VaryingsDelta;
    #[inline(always)]
    fn diff(self, o: Self) -> VaryingsDelta {
        VaryingsDelta {
            world_position: self.world_position - o.world_position,
            world_normal: self.world_normal - o.world_normal,
            uv: self.uv - o.uv,
            color: self.color - o.color,
        }
    }
    #[inline(always)]
    fn offset(self, d: VaryingsDelta) -> Self {
        Self {
            world_position: self.world_position + d.world_position,
            world_normal: self.world_normal + d.world_normal,
            uv: self.uv + d.uv,
            color: self.color + d.color,
        }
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
    pub fn run(&self, v: &Vertex) -> (ClipPoint, Varyings) {
        let clip = self.instance.model_to_clip * v.position;
        let varyings = Varyings {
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
pub fn vertex(instance: &InstanceUniforms, v: &Vertex) -> (ClipPoint, Varyings) {
    VertexStage::new(instance).run(v)
}

/// The fragment stage of `shading` (WGSL `fs_main` of that model): the
/// linear colour of a fragment at framebuffer depth `depth`.
///
/// `texture` is used by [`Shading::Textured`] only; without one (which
/// [`Scene::validate`](crate::Scene::validate) rejects before any backend
/// runs) the CPU samples opaque white.
#[inline]
pub fn fragment(
    shading: Shading,
    frame: &FrameUniforms,
    instance: &InstanceUniforms,
    texture: Option<&Texture>,
    v: &Varyings,
    depth: f32,
) -> Color<LinearRgba> {
    match shading {
        Shading::Unlit => unlit::fragment(instance, v),
        Shading::Lambert => lambert::fragment(frame, instance, v),
        Shading::BlinnPhong => blinn_phong::fragment(frame, instance, v),
        Shading::Textured => {
            let texel = texture.map_or(Color::<LinearRgba>::WHITE, |t| t.sample(v.uv));
            textured::fragment(frame, instance, texel, v)
        }
        Shading::Normals => normals::fragment(v),
        Shading::Depth => depth::fragment(depth),
    }
}

/// The complete WGSL module of a shading model: generated declarations,
/// the shared vertex stage and lighting, and the model's fragment stage.
pub fn wgsl_source(shading: Shading) -> String {
    let model = match shading {
        Shading::Unlit => unlit::WGSL,
        Shading::Lambert => lambert::WGSL,
        Shading::BlinnPhong => blinn_phong::WGSL,
        Shading::Textured => textured::WGSL,
        Shading::Normals => normals::WGSL,
        Shading::Depth => depth::WGSL,
    };
    format!(
        "{}\n{}\n{model}",
        wgsl_declarations(),
        include_str!("common.wgsl")
    )
}

/// The generated part of every shader: constants and the shared structs,
/// from the Rust declarations.
pub fn wgsl_declarations() -> String {
    format!(
        "// Generated from shaders/src/uniforms.rs; do not edit by hand.\n\
         const MAX_LIGHTS: u32 = {MAX_LIGHTS}u;\n\
         const LIGHT_DIRECTIONAL: u32 = {LIGHT_DIRECTIONAL}u;\n\
         const LIGHT_POINT: u32 = {LIGHT_POINT}u;\n\n{}\n{}\n{}\n{}",
        Vertex::declaration(),
        LightUniform::declaration(),
        FrameUniforms::declaration(),
        InstanceUniforms::declaration(),
    )
}
