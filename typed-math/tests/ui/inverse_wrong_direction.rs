// Using the inverse World -> Model matrix on a Model point (wrong direction).
use typed_math::{Mat4, Model, Point3, Vec3, World};

fn main() {
    let m: Mat4<Model, World> = Mat4::translate(Vec3::new(1.0, 2.0, 3.0));
    let inv = m.try_inverse().unwrap();
    let _p = inv * Point3::<Model>::new(0.0, 0.0, 0.0);
}
