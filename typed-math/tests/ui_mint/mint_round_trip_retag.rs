// A round trip through mint that silently changes the frame: mint values
// convert into a tagged value only through a named constructor.
use typed_math::{Model, Point3, World};

fn main() {
    let p = Point3::<World>::new(1.0, 2.0, 3.0);
    let m: mint::Point3<f32> = p.into();
    let _retagged: Point3<Model> = m.into();
}
