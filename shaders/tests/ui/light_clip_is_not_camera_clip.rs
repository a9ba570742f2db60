// A point projected by a shadow-casting light is in the light's clip
// space (`ClipPointOf<LightView>`), not the camera's (`ClipPoint`).
use shaders::FrameUniforms;
use shaders::shader_ops::prelude::*;
use typed_math::{ClipPoint, Point3, World};

shaders::shader! {
    pub fn light_space_as_camera_clip(frame: &FrameUniforms, p: Point3<World>) -> ClipPoint {
        frame.shadows[0].world_to_light_clip.project(p)
    }
}

fn main() {}
