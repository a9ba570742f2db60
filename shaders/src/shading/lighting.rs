//! Lighting shared by the lit models: zero-safe normalization and the sum
//! of the Lambert and Blinn–Phong terms over the scene's lights, with or
//! without their shadow maps.

crate::shader! {
    #![uses(crate::shadow)]
    #![wide]
    use typed_math::{Color, LinearRgb, Normal3, Point3, Vec3, World};
    use crate::shader_ops::prelude::*;
    use crate::shadow::{light_has_shadow_map, shadow_visibility, ShadowMaps};
    use crate::uniforms::{FrameUniforms, InstanceUniforms, LIGHT_POINT, LIGHT_SPOT, MAX_LIGHTS};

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

    /// One light as it arrives at a surface point.
    pub struct LightSample {
        /// Radiance arriving (colour · intensity, with falloff and cone).
        pub radiance: Color<LinearRgb>,
        /// Unit direction from the point to the light.
        pub to_light: Vec3<World>,
    }

    /// Light `i` of the frame (clamped to the array) at world position `p`:
    /// point and spot lights
    /// fall off as `1 / (1 + d²)`; a spot light's cone scales it by
    /// `clamp((cos α − cos outer) / (cos inner − cos outer), 0, 1)`, with α
    /// the angle between its axis and the ray to `p`.
    pub fn sample_light(frame: &FrameUniforms, i: u32, p: Point3<World>) -> LightSample {
        let light = frame.lights[i.min(MAX_LIGHTS as u32 - 1) as usize];
        let mut radiance = light.color * light.intensity;
        let mut l = light.to_light;
        // Each kind's code guarded by whether the scene has that kind: the
        // same result, and no code on the GPU for absent kinds.
        let point = scene_has_light_kind(frame, LIGHT_POINT) && light.kind == LIGHT_POINT;
        let spot = scene_has_light_kind(frame, LIGHT_SPOT) && light.kind == LIGHT_SPOT;
        if point || spot {
            let d = light.position - p;
            l = safe_normalize(d);
            radiance /= 1.0 + d.dot(d);
        }
        if spot {
            let cos = l.dot(light.to_light);
            let width = (light.spot_cos_inner - light.spot_cos_outer).max(0.0001);
            radiance *= ((cos - light.spot_cos_outer) / width).clamp(0.0, 1.0);
        }
        LightSample { radiance, to_light: l }
    }

    /// `lighting` plus the Lambert (and, `with_specular`, Blinn–Phong)
    /// terms of one light sample at unit normal `n`.
    pub fn add_light(
        instance: &InstanceUniforms,
        lighting: Lighting,
        light: LightSample,
        n: Vec3<World>,
        to_eye: Vec3<World>,
        with_specular: bool,
    ) -> Lighting {
        let mut result = lighting;
        let n_dot_l = n.dot(light.to_light).max(0.0);
        result.diffuse += light.radiance * n_dot_l;
        if with_specular && n_dot_l > 0.0 {
            let h = safe_normalize(light.to_light + to_eye);
            let n_dot_h = n.dot(h).max(0.0);
            if n_dot_h > 0.0 {
                result.specular += light.radiance * n_dot_h.powf(instance.shininess);
            }
        }
        result
    }

    /// Lights world position `p` with unit normal `n` (as a vector, zero if
    /// the interpolated normal vanished), without shadows.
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
        let count = scene_light_count(frame);
        for i in 0..count {
            let light = sample_light(frame, i, p);
            result = add_light(instance, result, light, n, to_eye, with_specular);
        }
        result
    }

    /// [`light_surface`] with each shadow-casting light scaled by its
    /// [`shadow_visibility`] at `p` (lights without a map are unchanged,
    /// bit for bit).
    pub fn light_surface_shadowed(
        frame: &FrameUniforms,
        instance: &InstanceUniforms,
        shadow_maps: &ShadowMaps,
        p: Point3<World>,
        n: Vec3<World>,
        with_specular: bool,
    ) -> Lighting {
        let mut result = Lighting {
            diffuse: Color::<LinearRgb>::BLACK,
            specular: Color::<LinearRgb>::BLACK,
        };
        let to_eye = safe_normalize(frame.camera_position - p);
        let count = scene_light_count(frame);
        for i in 0..count {
            let mut light = sample_light(frame, i, p);
            // The map test first: it is the same for every fragment, so the
            // CPU's eight-lane code skips the lookup for a light without a
            // map (whose visibility is 1: the same bits either way).
            if light_has_shadow_map(frame, i) && n.dot(light.to_light) > 0.0 {
                light.radiance *= shadow_visibility(frame, shadow_maps, i, p, n, light.to_light);
            }
            result = add_light(instance, result, light, n, to_eye, with_specular);
        }
        result
    }
}
