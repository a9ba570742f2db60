//! Textured: Lambert lighting of texture × base colour × vertex colour.

use typed_math::{Color, LinearRgba};

use super::SurfaceVaryings as Varyings;
use super::lighting::{light_surface, unit_normal};
use crate::uniforms::{FrameUniforms, InstanceUniforms};

/// The WGSL fragment stage (texture at group 2, binding 0; sampler at
/// binding 1).
pub const WGSL: &str = include_str!("textured.wgsl");

/// The CPU fragment stage, given the already sampled (linear) `texel`.
#[inline]
pub fn fragment(
    frame: &FrameUniforms,
    instance: &InstanceUniforms,
    texel: Color<LinearRgba>,
    v: &Varyings,
) -> Color<LinearRgba> {
    let albedo = texel * instance.base_color * v.color;
    let n = unit_normal(v.world_normal);
    let light = light_surface(frame, instance, v.world_position, n, false);
    (albedo.without_alpha() * (frame.ambient + light.diffuse)).with_alpha(albedo.a())
}

super::builtin_program!(
    textured,
    "textured",
    &["albedo"],
    WGSL,
    |frame, instance, textures, v, input| fragment(frame, instance, textures[0].sample(v.uv), v)
);
