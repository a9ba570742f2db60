// Adding sRGB-encoded colours: the encoding is non-linear, so sums are wrong light.
use typed_math::{Color, Srgb, srgb};

fn main() {
    let a: Color<Srgb> = srgb(0.5, 0.5, 0.5);
    let _too_dark = a + srgb(0.1, 0.1, 0.1);
}
