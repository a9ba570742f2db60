// Two GPU structs of the same layout, one in world space and one in model
// space: bytemuck cannot cast one into the other (which would retag every
// field), though both upload as bytes.
use typed_math::{Model, Point3, World};

shaders::wgsl_struct! {
    /// A light in world space.
    pub struct WorldLight { pub position: Point3<World>, pub intensity: f32 }
}
shaders::wgsl_struct! {
    /// The same layout in model space.
    pub struct ModelLight { pub position: Point3<Model>, pub intensity: f32 }
}

fn main() {
    let light = WorldLight { position: Point3::ORIGIN, intensity: 1.0 };
    let _upload: &[u8] = shaders::bytemuck::bytes_of(&light);
    let _retagged: ModelLight = shaders::bytemuck::cast(light);
    let _slice: &[ModelLight] = shaders::bytemuck::cast_slice(std::slice::from_ref(&light));
}
