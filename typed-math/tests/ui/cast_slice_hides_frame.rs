// A slice cast that retags a whole mesh, with no frame at the call site.
use typed_math::{Model, Point3, World};

fn upload_world(_points: &[Point3<World>]) {}

fn main() {
    let mesh = vec![Point3::<Model>::new(1.0, 2.0, 3.0)];
    upload_world(bytemuck::cast_slice(&mesh));
}
