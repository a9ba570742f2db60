//! Reflective: Blinn–Phong plus an environment reflection, `specular ·
//! strength · environment(reflect(view, n))`, the environment a cube map
//! (a sky, see [`sky`](crate::sky)) sampled along the mirror direction of
//! the eye ray. [`Material::reflective`] makes one.

use std::sync::Arc;

use crate::scene::Material;
use crate::texture::Texture;

crate::shader! {
    #![uses(super::surface, super::lighting)]
    #![wide]
    use typed_math::{ClipPoint, Color, LinearRgba, Vec3, World};
    use super::surface::{surface_vertex, SurfaceVaryings};
    use super::lighting::{light_surface, safe_normalize, unit_normal};
    use crate::cubemap::CubeTexture;
    use crate::{FrameUniforms, InstanceUniforms, Vertex};

    crate::wgsl_struct! {
        /// How strongly the environment is reflected.
        pub struct ReflectionParams {
            /// Scale of the reflected environment (times the specular colour).
            pub strength: f32,
            /// Explicit padding to WGSL's 16-byte struct size.
            pub _pad0: f32,
            /// Explicit padding.
            pub _pad1: f32,
            /// Explicit padding.
            pub _pad2: f32,
        }
    }

    /// The standard vertex stage.
    #[vertex]
    pub fn vertex(instance: &InstanceUniforms, v: Vertex) -> (ClipPoint, SurfaceVaryings) {
        surface_vertex(instance, v)
    }

    /// Blinn–Phong plus the environment along the mirrored eye ray.
    #[fragment]
    pub fn fragment(
        frame: &FrameUniforms,
        instance: &InstanceUniforms,
        material: &ReflectionParams,
        environment: &CubeTexture,
        v: SurfaceVaryings,
    ) -> Color<LinearRgba> {
        let albedo = instance.base_color * v.color;
        let n = unit_normal(v.world_normal);
        let light = light_surface(frame, instance, v.world_position, n, true);
        let view: Vec3<World> = safe_normalize(v.world_position - frame.camera_position);
        let mirrored: Vec3<World> = view - n * (2.0 * view.dot(n));
        let reflected = environment.sample(mirrored).without_alpha();
        let rgb = albedo.without_alpha() * (frame.ambient + light.diffuse)
            + instance.specular * light.specular
            + instance.specular * reflected * material.strength;
        rgb.with_alpha(albedo.a())
    }
}

impl Material {
    /// A Blinn–Phong material of base colour `color` that also reflects
    /// `environment` (a texture made by [`Texture::from_cube`]) with
    /// `strength` (0 is plain Blinn–Phong; the specular colour tints it).
    pub fn reflective(color: Color<LinearRgba>, environment: Arc<Texture>, strength: f32) -> Self {
        let mut m = Material::custom::<Shader>(ReflectionParams {
            strength,
            _pad0: 0.0,
            _pad1: 0.0,
            _pad2: 0.0,
        })
        .with_texture(environment);
        m.base_color = color;
        m
    }
}
