// Moving a point with a linear Mat3: points need an affine Mat4 (translation).
use typed_math::{Mat3, Model, Point3, World, degs};

fn main() {
    let rot: Mat3<Model, World> = Mat3::rotate_z(degs(90.0));
    let _p = rot * Point3::<Model>::new(1.0, 0.0, 0.0);
}
