// Applying a Model -> World matrix to a point that lives in View space.
use typed_math::{Mat4, Model, Point3, Transform, Vec3, View, World};

fn main() {
    let model: Mat4<Model, World> = Mat4::translate(Vec3::new(0.0, 1.0, 0.0));
    let p = Point3::<View>::new(0.0, 0.0, -5.0);
    let _by_mul = model * p;
    let _by_method = model.transform(p);
}
