//! Lighting shared by the lit models: zero-safe normalization and the sum
//! of the Lambert and Blinn–Phong terms over the scene's lights.

crate::shader! {
    use typed_math::{Color, LinearRgb, Normal3, Point3, Vec3, World};
    use crate::shader_ops::prelude::*;
    use crate::uniforms::{FrameUniforms, InstanceUniforms, LIGHT_POINT, MAX_LIGHTS};

    /// The summed light arriving at a surface point.
    pub struct Lighting {
        /// Σ radiance · max(n·l, 0).
        pub diffuse: Color<LinearRgb>,
        /// Σ radiance · max(n·h, 0)^shininess over lights with n·l > 0.
        pub specular: Color<LinearRgb>,
    }

    /// Unit vector along `v`, or zero for a zero vector (never NaN).
    pub fn safe_normalize(v: Vec3<World>) -> Vec3<World> {
        let len2 = v.dot(v);
        if len2 > 0.0 {
            v / len2.sqrt()
        } else {
            Vec3::ZERO
        }
    }

    /// The interpolated normal, normalized (zero if it vanished).
    pub fn unit_normal(n: Normal3<World>) -> Vec3<World> {
        safe_normalize(n.to_vec())
    }

    /// Lights world position `p` with unit normal `n` (as a vector, zero if
    /// the interpolated normal vanished).
    pub fn light_surface(
        frame: &FrameUniforms,
        instance: &InstanceUniforms,
        p: Point3<World>,
        n: Vec3<World>,
        with_specular: bool,
    ) -> Lighting {
        let mut result = Lighting {
            diffuse: Color::<LinearRgb>::BLACK,
            specular: Color::<LinearRgb>::BLACK,
        };
        let to_eye = safe_normalize(frame.camera_position - p);
        let count = frame.light_count.min(MAX_LIGHTS as u32);
        for i in 0..count {
            let light = frame.lights[i as usize];
            let mut radiance = light.color * light.intensity;
            let mut l = light.to_light;
            if light.kind == LIGHT_POINT {
                let d = light.position - p;
                l = safe_normalize(d);
                radiance /= 1.0 + d.dot(d);
            }
            let n_dot_l = n.dot(l).max(0.0);
            result.diffuse += radiance * n_dot_l;
            if with_specular && n_dot_l > 0.0 {
                let h = safe_normalize(l + to_eye);
                let n_dot_h = n.dot(h).max(0.0);
                if n_dot_h > 0.0 {
                    result.specular += radiance * n_dot_h.powf(instance.shininess);
                }
            }
        }
        result
    }
}
