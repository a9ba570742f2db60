// Mixing a linear colour with an sRGB-encoded one without converting.
use typed_math::{linear_rgb, srgb};

fn main() {
    let light = linear_rgb(1.0, 0.9, 0.8);
    let _mixed = light + srgb(0.5, 0.5, 0.5);
}
