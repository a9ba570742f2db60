// Projecting a direction vector: a projection applies to points only.
use typed_math::{Mat4, Vec3, View, degs};

fn main() {
    let proj = Mat4::perspective(degs(60.0), 1.0, 0.1, 100.0).unwrap();
    let _clip = proj * Vec3::<View>::new(0.0, 0.0, -1.0);
}
