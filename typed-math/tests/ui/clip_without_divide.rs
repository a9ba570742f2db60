// Using a homogeneous clip-space point as a world point without the perspective divide.
use typed_math::{Mat4, Point3, View, World, degs};

fn main() {
    let proj = Mat4::perspective(degs(60.0), 1.0, 0.1, 100.0).unwrap();
    let clip = proj * Point3::<View>::new(0.0, 0.0, -5.0);
    let _p: Point3<World> = clip;
}
