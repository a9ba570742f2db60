// Adding two orientations: attitudes do not add, only orientation + rotation does.
use typed_math::{Orientation, World};

fn main() {
    let a = Orientation::<World>::IDENTITY;
    let b = Orientation::<World>::IDENTITY;
    let _sum = a + b;
}
