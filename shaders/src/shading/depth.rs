//! Debug view: the fragment's depth in [0, 1] (near = black) as grey.

use typed_math::{Color, LinearRgba};

/// The WGSL fragment stage.
pub const WGSL: &str = include_str!("depth.wgsl");

/// The CPU fragment stage, given the fragment's framebuffer depth.
#[inline]
pub fn fragment(depth: f32) -> Color<LinearRgba> {
    Color::<LinearRgba>::new(depth, depth, depth, 1.0)
}

super::builtin_program!(
    depth,
    "depth",
    &[],
    WGSL,
    |frame, instance, textures, v, input| fragment(input.depth)
);
