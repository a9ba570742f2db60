// A material uniform block whose Rust layout differs from WGSL's uniform
// layout (WGSL aligns a vec3 to 16 bytes): refused at compile time, before a
// GPU could read the fields from the wrong bytes.
use typed_math::{Color, LinearRgb};

shaders::wgsl_struct! {
    /// A scalar, then a colour that WGSL puts at offset 16.
    pub struct BadParams {
        pub strength: f32,
        pub tint: Color<LinearRgb>,
    }
}

fn main() {}
