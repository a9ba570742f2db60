//! Blinn–Phong: Lambert + specular × Σ radiance · max(n·h, 0)^shininess.

use typed_math::{Color, LinearRgba};

use super::SurfaceVaryings as Varyings;
use super::lighting::{light_surface, unit_normal};
use crate::uniforms::{FrameUniforms, InstanceUniforms};

/// The WGSL fragment stage.
pub const WGSL: &str = include_str!("blinn_phong.wgsl");

/// The CPU fragment stage.
#[inline]
pub fn fragment(
    frame: &FrameUniforms,
    instance: &InstanceUniforms,
    v: &Varyings,
) -> Color<LinearRgba> {
    let albedo = instance.base_color * v.color;
    let n = unit_normal(v.world_normal);
    let light = light_surface(frame, instance, v.world_position, n, true);
    let rgb = albedo.without_alpha() * (frame.ambient + light.diffuse)
        + instance.specular * light.specular;
    rgb.with_alpha(albedo.a())
}

super::builtin_program!(
    blinn_phong,
    "blinn_phong",
    &[],
    WGSL,
    |frame, instance, textures, v, input| fragment(frame, instance, v)
);
