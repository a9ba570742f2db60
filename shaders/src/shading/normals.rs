//! Debug view: the unit world-space normal as a colour, n · 0.5 + 0.5.

use typed_math::{Color, LinearRgba};

use super::SurfaceVaryings as Varyings;
use super::lighting::unit_normal;

/// The WGSL fragment stage.
pub const WGSL: &str = include_str!("normals.wgsl");

/// The CPU fragment stage.
#[inline]
pub fn fragment(v: &Varyings) -> Color<LinearRgba> {
    let n = unit_normal(v.world_normal).to_glam() * 0.5 + glam::Vec3::splat(0.5);
    Color::<LinearRgba>::new(n.x, n.y, n.z, 1.0)
}

super::builtin_program!(
    normals,
    "normals",
    &[],
    WGSL,
    |frame, instance, textures, v, input| fragment(v)
);
