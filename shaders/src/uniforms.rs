//! The structs shared by host and shaders: one vertex format and the
//! per-frame and per-instance uniforms, declared once for Rust and WGSL.

use typed_math::{
    Clip, Color, LinearRgb, LinearRgba, Mat4, Model, Normal3, Point2, Point3, Vec3, World,
};

use crate::Uv;
use crate::layout::GpuNormalMatrix;
use crate::shadow::{MAX_SHADOW_MAPS, ShadowUniform};

/// Most lights a scene may have (the size of the uniform light array).
pub const MAX_LIGHTS: usize = 8;

/// `LightUniform::kind` of a directional light.
pub const LIGHT_DIRECTIONAL: u32 = 0;
/// `LightUniform::kind` of a point light.
pub const LIGHT_POINT: u32 = 1;
/// `LightUniform::kind` of a spot light.
pub const LIGHT_SPOT: u32 = 2;

crate::wgsl_vertex! {
    /// One mesh vertex as both backends consume it.
    pub struct Vertex {
        /// Position in model space.
        pub position: Point3<Model>,
        /// Normal in model space (not necessarily unit).
        pub normal: Normal3<Model>,
        /// Texture coordinates, (0, 0) at the top-left of the image.
        pub uv: Point2<Uv>,
        /// Vertex colour (linear, straight alpha), white if the mesh has none.
        pub color: Color<LinearRgba>,
    }
}

crate::wgsl_struct! {
    /// One light, in world space.
    pub struct LightUniform {
        /// Position of a point or spot light.
        pub position: Point3<World>,
        /// [`LIGHT_DIRECTIONAL`], [`LIGHT_POINT`] or [`LIGHT_SPOT`].
        pub kind: u32,
        /// Unit direction *towards* a directional light; for a spot light,
        /// the opposite of the direction it shines.
        pub to_light: Vec3<World>,
        /// Scale applied to `color`.
        pub intensity: f32,
        /// Linear colour of the light.
        pub color: Color<LinearRgb>,
        /// Explicit padding to WGSL's 16-byte struct alignment.
        pub _pad: f32,
        /// Cosine of a spot light's outer half-angle (no light beyond it).
        pub spot_cos_outer: f32,
        /// Cosine of a spot light's inner half-angle (full light within it).
        pub spot_cos_inner: f32,
        /// Index of the light's shadow map in `FrameUniforms::shadows`, or
        /// [`NO_SHADOW`](crate::shadow::NO_SHADOW).
        pub shadow: u32,
        /// Explicit padding to WGSL's 16-byte struct size.
        pub _pad_spot: f32,
    }
}

crate::wgsl_struct! {
    /// Per-frame data: camera and lights.
    pub struct FrameUniforms {
        /// World → clip transform of the camera.
        pub world_to_clip: Mat4<World, Clip>,
        /// Camera position in world space (for specular highlights).
        pub camera_position: Point3<World>,
        /// How many entries of `lights` are in use.
        pub light_count: u32,
        /// Ambient light (linear).
        pub ambient: Color<LinearRgb>,
        /// Explicit padding before the light array.
        pub _pad: f32,
        /// The lights; entries past `light_count` are ignored.
        pub lights: [LightUniform; MAX_LIGHTS],
        /// Linear exposure scale, `2^EV` ([`crate::tone`]).
        pub exposure_scale: f32,
        /// The tone curve, a `TONE_*` code of [`crate::tone`].
        pub tone_mapping: u32,
        /// Bit `k` is set when one of the first `light_count` lights has
        /// kind `k` (`1 << LIGHT_*`): what
        /// [`scene_has_light_kind`](crate::shader_ops::scene_has_light_kind)
        /// reads. [`Scene::frame_uniforms`](crate::Scene::frame_uniforms)
        /// fills it; uniforms built by hand must too, or the lights of a
        /// missing kind go dark.
        pub light_kinds: u32,
        /// Explicit padding to WGSL's 16-byte struct size.
        pub _pad_tone1: f32,
        /// How many entries of `shadows` are in use.
        pub shadow_count: u32,
        /// Explicit padding before the shadow array.
        pub _pad_shadow0: f32,
        /// Explicit padding before the shadow array.
        pub _pad_shadow1: f32,
        /// Explicit padding before the shadow array.
        pub _pad_shadow2: f32,
        /// The shadow maps ([`crate::shadow`]); entries past `shadow_count`
        /// are ignored.
        pub shadows: [ShadowUniform; MAX_SHADOW_MAPS],
    }
}

crate::wgsl_struct! {
    /// Per-instance data: transforms and material.
    pub struct InstanceUniforms {
        /// Model → clip, precomputed on the host (projection · view · model)
        /// so both backends use bit-identical matrices.
        pub model_to_clip: Mat4<Model, Clip>,
        /// Model → world, for lighting positions.
        pub model_to_world: Mat4<Model, World>,
        /// Inverse-transpose of the model matrix, for normals.
        pub normal_matrix: GpuNormalMatrix<Model, World>,
        /// Material base colour (linear, straight alpha).
        pub base_color: Color<LinearRgba>,
        /// Specular colour (Blinn–Phong).
        pub specular: Color<LinearRgb>,
        /// Blinn–Phong exponent.
        pub shininess: f32,
    }
}
