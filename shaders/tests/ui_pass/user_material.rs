// A complete user material outside the shaders crate: uniform block,
// varyings, vertex and fragment stages, one texture.
use std::sync::Arc;

use shaders::shader_ops::prelude::*;
use shaders::{FrameUniforms, InstanceUniforms, Material, Program, Texture, Vertex};
use typed_math::{ClipPoint, Color, LinearRgb, LinearRgba, Point2, Point3, World};

shaders::wgsl_struct! {
    /// The material's uniform block.
    pub struct TintParams {
        pub tint: Color<LinearRgba>,
    }
}

shaders::shader! {

    shaders::varyings! {
        /// Position and uv.
        pub struct TintVaryings {
            pub world_position: Point3<World>,
            pub uv: Point2<shaders::Uv>,
        }
    }

    #[vertex]
    pub fn vertex(instance: &InstanceUniforms, v: Vertex) -> (ClipPoint, TintVaryings) {
        let out = TintVaryings {
            world_position: instance.model_to_world.transform_point(v.position),
            uv: v.uv,
        };
        (instance.model_to_clip.project(v.position), out)
    }

    #[fragment]
    pub fn fragment(
        frame: &FrameUniforms,
        material: &TintParams,
        pattern: &Texture,
        v: TintVaryings,
    ) -> Color<LinearRgba> {
        let glow: Color<LinearRgb> = frame.ambient * 2.0;
        let texel = pattern.sample(v.uv);
        (texel.without_alpha() * material.tint.without_alpha() + glow).with_alpha(texel.a())
    }
}

fn main() {
    let params = TintParams { tint: Color::<LinearRgba>::new(1.0, 0.5, 0.25, 1.0) };
    let _material = Material::custom::<Shader>(params);
    assert_eq!(<Shader as Program>::TEXTURES, &["pattern"]);
    assert!(<Shader as Program>::wgsl().contains("textureSample(pattern, pattern_sampler"));
    let _unused: Option<Arc<Texture>> = None;
}
