//! Lambert: albedo × (ambient + Σ radiance · max(n·l, 0)).

use typed_math::{Color, LinearRgba};

use super::SurfaceVaryings as Varyings;
use super::lighting::{light_surface, unit_normal};
use crate::uniforms::{FrameUniforms, InstanceUniforms};

/// The WGSL fragment stage.
pub const WGSL: &str = include_str!("lambert.wgsl");

/// The CPU fragment stage.
#[inline]
pub fn fragment(
    frame: &FrameUniforms,
    instance: &InstanceUniforms,
    v: &Varyings,
) -> Color<LinearRgba> {
    let albedo = instance.base_color * v.color;
    let n = unit_normal(v.world_normal);
    let light = light_surface(frame, instance, v.world_position, n, false);
    (albedo.without_alpha() * (frame.ambient + light.diffuse)).with_alpha(albedo.a())
}

super::builtin_program!(
    lambert,
    "lambert",
    &[],
    WGSL,
    |frame, instance, textures, v, input| fragment(frame, instance, v)
);
