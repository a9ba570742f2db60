// Passing a bare f32 where an angle is expected: radians or degrees?
use typed_math::{Mat4, Model, World};

fn main() {
    let _spin: Mat4<Model, World> = Mat4::rotate_z(1.57);
}
