// A model-space normal dotted with a world-space light direction, inside a
// shader: the frames disagree, so it does not compile.
use shaders::{InstanceUniforms, Vertex};
use typed_math::{Color, LinearRgba, Model, Normal3, Vec3, World};

shaders::shader! {

    pub fn diffuse(instance: &InstanceUniforms, v: Vertex) -> f32 {
        let n: Normal3<Model> = v.normal;
        let to_light: Vec3<World> = Vec3::new(0.0, 1.0, 0.0);
        n.dot(to_light).max(0.0)
    }

    pub fn tint(c: Color<LinearRgba>) -> Color<LinearRgba> {
        c
    }
}

fn main() {}
