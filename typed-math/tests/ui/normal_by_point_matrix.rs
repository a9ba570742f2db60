// Transforming a surface normal with the point matrix instead of the normal matrix.
use typed_math::{Mat4, Model, Normal3, World};

fn main() {
    let model: Mat4<Model, World> = Mat4::scale(1.0, 0.5, 1.0);
    let n = Normal3::<Model>::new(0.0, 1.0, 0.0);
    let _tilted = model * n;
}
