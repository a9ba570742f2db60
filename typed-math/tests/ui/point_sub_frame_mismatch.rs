// Subtracting points of two different frames.
use typed_math::{Point3, View, World};

fn main() {
    let target = Point3::<World>::new(0.0, 0.0, 0.0);
    let eye = Point3::<View>::new(0.0, 0.0, 5.0);
    let _to_target = target - eye;
}
