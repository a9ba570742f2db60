// Scaling a point by a scalar: the result would depend on the origin.
use typed_math::{Point3, World};

fn main() {
    let p = Point3::<World>::new(1.0, 2.0, 3.0);
    let _left = 2.0 * p;
    let _right = p * 2.0;
    let _halved = p / 2.0;
}
