// The frame's shadow maps are one module-scope variable in WGSL: the
// binding must be called `shadow_maps`.
use shaders::{FrameUniforms, ShadowMaps};
use shaders::shader_ops::prelude::*;
use typed_math::{Point3, Vec3, World};

shaders::shader! {
    pub fn lit(frame: &FrameUniforms, maps: &ShadowMaps, p: Point3<World>, n: Vec3<World>) -> f32 {
        shaders::shadow::shadow_visibility(frame, maps, 0, p, n, n)
    }
}

fn main() {}
