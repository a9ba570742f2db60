// Moving a World point by a Model-space displacement.
use typed_math::{Model, Point3, Vec3, World};

fn main() {
    let p = Point3::<World>::new(0.0, 0.0, 0.0);
    let _q = p + Vec3::<Model>::X;
}
