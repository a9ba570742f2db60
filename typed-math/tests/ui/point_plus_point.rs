// Adding two points: positions do not add, only point + vector does.
use typed_math::{Point3, World};

fn main() {
    let a = Point3::<World>::new(1.0, 0.0, 0.0);
    let b = Point3::<World>::new(0.0, 1.0, 0.0);
    let _midpoint_wrong = a + b;
}
