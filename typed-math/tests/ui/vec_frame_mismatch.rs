// Adding vectors of two different frames.
use typed_math::{Model, Vec3, World};

fn main() {
    let wind = Vec3::<World>::new(1.0, 0.0, 0.0);
    let thrust = Vec3::<Model>::new(0.0, 0.0, -1.0);
    let _total = wind + thrust;
}
