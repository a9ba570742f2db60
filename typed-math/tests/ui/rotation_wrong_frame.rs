// Applying a rotation of World space to a vector in Model space.
use typed_math::{Dir3, Model, Rotation, Vec3, World, degs};

fn main() {
    let yaw = Rotation::<World>::about(Dir3::Y, degs(90.0));
    let _v = yaw * Vec3::<Model>::X;
}
