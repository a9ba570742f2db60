//! Textured: Lambert lighting of texture × base colour × vertex colour.

crate::shader! {
    #![uses(super::surface, super::lighting)]
    #![wide]
    use typed_math::{ClipPoint, Color, LinearRgba};
    use super::surface::{surface_vertex, SurfaceVaryings};
    use super::lighting::{light_surface_shadowed, unit_normal};
    use crate::shadow::ShadowMaps;
    use crate::{FrameUniforms, InstanceUniforms, Texture, Vertex};

    /// The standard vertex stage.
    #[vertex]
    pub fn vertex(instance: &InstanceUniforms, v: Vertex) -> (ClipPoint, SurfaceVaryings) {
        surface_vertex(instance, v)
    }

    /// Lambert lighting of the sampled albedo (texture 0, `albedo_map`).
    #[fragment]
    pub fn fragment(
        frame: &FrameUniforms,
        instance: &InstanceUniforms,
        albedo_map: &Texture,
        shadow_maps: &ShadowMaps,
        v: SurfaceVaryings,
    ) -> Color<LinearRgba> {
        let texel = albedo_map.sample(v.uv);
        let albedo = texel * instance.base_color * v.color;
        let n = unit_normal(v.world_normal);
        let light = light_surface_shadowed(frame, instance, shadow_maps, v.world_position, n, false);
        (albedo.without_alpha() * (frame.ambient + light.diffuse)).with_alpha(albedo.a())
    }
}
