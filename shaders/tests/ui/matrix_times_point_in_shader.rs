// `Mat4 * Point3` has no single WGSL form (w = 1 or w = 0?): shaders name
// the operation instead.
use shaders::InstanceUniforms;
use typed_math::{Model, Point3, World};

shaders::shader! {

    pub fn to_world(instance: &InstanceUniforms, p: Point3<Model>) -> Point3<World> {
        instance.model_to_world * p
    }
}

fn main() {}
