// With the recommended prelude import: moving a point by a normal, which is
// an orientation, not a displacement.
use typed_math::prelude::*;

fn main() {
    let p = Point3::<World>::new(0.0, 1.0, 0.0);
    let n = Normal3::<World>::new(0.0, 1.0, 0.0);
    let _offset = p + n;
}
