// Interpolating something that is neither a position nor a vector (a matrix).
use typed_math::{Mat4, Model, World, lerp};

fn main() {
    let a: Mat4<Model, World> = Mat4::IDENTITY;
    let b: Mat4<Model, World> = Mat4::uniform_scale(2.0);
    let _halfway = lerp(a, b, 0.5);
}
