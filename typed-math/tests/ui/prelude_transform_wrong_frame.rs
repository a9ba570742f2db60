// With the prelude: a model matrix applied to a view-space point.
use typed_math::prelude::*;

fn main() {
    let model: Mat4<Model, World> = Mat4::translate(Vec3::new(1.0, 0.0, 0.0));
    let _wrong = model * Point3::<View>::ORIGIN;
}
