// Reading sRGB-encoded values as linear light with a cast.
use typed_math::{Color, LinearRgb, Srgb};

fn main() {
    let c = Color::<Srgb>::new(0.5, 0.5, 0.5);
    let _wrong: Color<LinearRgb> = bytemuck::cast(c);
}
