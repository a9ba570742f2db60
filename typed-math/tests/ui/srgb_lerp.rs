// Blending sRGB-encoded colours: interpolation must happen in linear light.
use typed_math::{lerp, srgb8};

fn main() {
    let _muddy = lerp(srgb8(255, 0, 0), srgb8(0, 0, 255), 0.5);
}
