// A `#![wide]` user material calling a helper module in per-lane mode
// (`#![wide(per_lane)]`): the helper's `while` loop is outside the
// translated subset, so its scalar code runs once per lane inside the
// material's eight-lane stage. Every lane must equal the scalar stage.
use shaders::program::Varyings as _;
use shaders::shadow::ShadowMaps;
use shaders::{FragmentInput, FrameUniforms, InstanceUniforms, NoParams, Program};
use typed_math::{Color, LinearRgb, Normal3, Point2, Point3};

/// Scalar helpers, run lane by lane in wide code.
pub mod steps {
shaders::shader! {
    #![wide(per_lane)]

    /// How many halvings bring `x` below 1 (at most 16).
    pub fn halvings(x: f32) -> f32 {
        let mut v = x.abs();
        let mut n = 0.0;
        while v >= 1.0 && n < 16.0 {
            v = v * 0.5;
            n = n + 1.0;
        }
        n
    }
}
}

/// The material's shader module.
pub mod stepped {
shaders::shader! {
    #![uses(super::steps)]
    #![wide]
    use shaders::shader_ops::prelude::*;
    use shaders::{FrameUniforms, InstanceUniforms, Vertex};
    use typed_math::{ClipPoint, Color, LinearRgba, Normal3, Point3, World};
    use super::steps::halvings;

    shaders::varyings! {
        /// Position and normal.
        pub struct StepVaryings {
            pub world_position: Point3<World>,
            pub world_normal: Normal3<World>,
        }
    }

    #[vertex]
    pub fn vertex(instance: &InstanceUniforms, v: Vertex) -> (ClipPoint, StepVaryings) {
        let out = StepVaryings {
            world_position: instance.model_to_world.transform_point(v.position),
            world_normal: instance.normal_matrix * v.normal,
        };
        (instance.model_to_clip.project(v.position), out)
    }

    #[fragment]
    pub fn fragment(frame: &FrameUniforms, v: StepVaryings) -> Color<LinearRgba> {
        let level = halvings(v.world_position.x() * 40.0) / 16.0;
        (frame.ambient + frame.ambient * level).with_alpha(1.0)
    }
}
}

use stepped::{Shader, StepVaryings};

fn main() {
    assert!(<Shader as Program>::WIDE);
    let mut frame: FrameUniforms = bytemuck::Zeroable::zeroed();
    frame.ambient = Color::<LinearRgb>::new(0.2, 0.4, 0.6);
    let instance: InstanceUniforms = bytemuck::Zeroable::zeroed();
    let varyings: [StepVaryings; 8] = core::array::from_fn(|k| StepVaryings {
        world_position: Point3::new(k as f32 * 1.7 - 3.0, 0.0, 0.0),
        world_normal: Normal3::from_glam(glam::Vec3::Y),
    });
    let input = FragmentInput {
        position: Point2::new(0.5, 0.5),
        depth: 0.5,
        front_facing: true,
    };
    let blocks = varyings.map(|v| v.to_block());
    let wide =
        Shader::fragment_lanes(&frame, &instance, &NoParams, &[], &ShadowMaps::NONE, &blocks, &[input; 8]);
    let mut levels = Vec::new();
    for k in 0..8 {
        let scalar = Shader::fragment(&frame, &instance, &NoParams, &[], &varyings[k], &input);
        assert_eq!(wide[k].to_array().map(f32::to_bits), scalar.to_array().map(f32::to_bits), "lane {k}");
        levels.push(scalar.to_array()[0].to_bits());
    }
    levels.dedup();
    assert!(levels.len() > 3, "the lanes took different trip counts");
}
