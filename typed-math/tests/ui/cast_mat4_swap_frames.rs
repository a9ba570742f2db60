// An "inverse" without inverting: swapping a matrix's frames with a cast.
use typed_math::{Mat4, Model, Vec3, World};

fn main() {
    let m: Mat4<Model, World> = Mat4::translate(Vec3::new(1.0, 0.0, 0.0));
    let _not_inverse: Mat4<World, Model> = bytemuck::cast(m);
}
