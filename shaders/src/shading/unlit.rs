//! Unlit: base colour × vertex colour.

use typed_math::{Color, LinearRgba};

use super::SurfaceVaryings as Varyings;
use crate::uniforms::InstanceUniforms;

/// The WGSL fragment stage.
pub const WGSL: &str = include_str!("unlit.wgsl");

/// The CPU fragment stage.
#[inline]
pub fn fragment(instance: &InstanceUniforms, v: &Varyings) -> Color<LinearRgba> {
    instance.base_color * v.color
}

super::builtin_program!(
    unlit,
    "unlit",
    &[],
    WGSL,
    |frame, instance, textures, v, input| fragment(instance, v)
);
