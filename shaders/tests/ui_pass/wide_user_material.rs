// A user material in a `#![wide]` module: a branch on a per-fragment
// value, a helper function with an `if`/`else if` chain assigning a
// mutable local, an `if` expression, uniform and per-fragment operands
// mixed. The CPU backend shades it eight fragments at a time; every lane
// must equal the scalar stage.
use shaders::program::Varyings as _;
use shaders::shadow::ShadowMaps;
use shaders::{FragmentInput, FrameUniforms, InstanceUniforms, Program};
use typed_math::{Color, LinearRgb, Normal3, Point2, Point3};

shaders::wgsl_struct! {
    /// The material's uniform block.
    pub struct BandParams {
        pub tint: Color<LinearRgb>,
        pub bands: f32,
    }
}

/// The material's shader module.
pub mod band {
shaders::shader! {
    #![wide]
    use shaders::shader_ops::prelude::*;
    use shaders::{FrameUniforms, InstanceUniforms, Vertex};
    use typed_math::{ClipPoint, Color, LinearRgba, Normal3, Point3, Vec3, World};
    use super::BandParams;

    shaders::varyings! {
        /// Position and normal.
        pub struct BandVaryings {
            pub world_position: Point3<World>,
            pub world_normal: Normal3<World>,
        }
    }

    /// `x` in `bands` steps; dark below −0.5.
    pub fn band(x: f32, bands: f32) -> f32 {
        let mut level = 0.0;
        if x > 0.0 {
            level = (x * bands).floor() / bands;
        } else if x < -0.5 {
            level = -0.25;
        }
        level
    }

    #[vertex]
    pub fn vertex(instance: &InstanceUniforms, v: Vertex) -> (ClipPoint, BandVaryings) {
        let out = BandVaryings {
            world_position: instance.model_to_world.transform_point(v.position),
            world_normal: instance.normal_matrix * v.normal,
        };
        (instance.model_to_clip.project(v.position), out)
    }

    #[fragment]
    pub fn fragment(
        frame: &FrameUniforms,
        material: &BandParams,
        v: BandVaryings,
    ) -> Color<LinearRgba> {
        let n = v.world_normal.to_vec();
        let len2 = n.dot(n);
        let unit = if len2 > 0.0 { n / len2.sqrt() } else { Vec3::ZERO };
        let shade = band(unit.dot(frame.lights[0].to_light), material.bands);
        (material.tint * shade + frame.ambient).with_alpha(1.0)
    }
}
}

use band::{BandVaryings, Shader};

fn main() {
    assert!(<Shader as Program>::WIDE);
    let mut frame: FrameUniforms = bytemuck::Zeroable::zeroed();
    frame.lights[0].to_light = typed_math::Vec3::new(0.0, 0.6, 0.8);
    frame.ambient = Color::<LinearRgb>::new(0.1, 0.1, 0.1);
    let instance: InstanceUniforms = bytemuck::Zeroable::zeroed();
    let params = BandParams {
        tint: Color::<LinearRgb>::new(1.0, 0.5, 0.25),
        bands: 4.0,
    };
    let varyings: [BandVaryings; 8] = core::array::from_fn(|k| BandVaryings {
        world_position: Point3::new(k as f32, 0.0, 0.0),
        world_normal: Normal3::from_glam(glam::Vec3::new(0.3 * k as f32 - 1.2, -0.8 + 0.25 * k as f32, 0.5)),
    });
    let input = FragmentInput {
        position: Point2::new(0.5, 0.5),
        depth: 0.5,
        front_facing: true,
    };
    let blocks = varyings.map(|v| v.to_block());
    let wide =
        Shader::fragment_lanes(&frame, &instance, &params, &[], &ShadowMaps::NONE, &blocks, &[input; 8]);
    for k in 0..8 {
        let scalar = Shader::fragment(&frame, &instance, &params, &[], &varyings[k], &input);
        assert_eq!(wide[k].to_array().map(f32::to_bits), scalar.to_array().map(f32::to_bits), "lane {k}");
    }
}
