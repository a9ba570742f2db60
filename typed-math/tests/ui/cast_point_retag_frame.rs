// Retagging a point's frame with a bytemuck cast: tagged values are not
// `Pod`, so no cast can produce one.
use typed_math::{Model, Point3, World};

fn main() {
    let p = Point3::<World>::new(1.0, 2.0, 3.0);
    let _in_model: Point3<Model> = bytemuck::cast(p);
}
