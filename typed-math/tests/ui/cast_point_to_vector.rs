// Turning a point into a vector with a bytemuck cast.
use typed_math::{Point3, Vec3, World};

fn main() {
    let p = Point3::<World>::new(1.0, 2.0, 3.0);
    let _v: Vec3<World> = bytemuck::cast(p);
}
