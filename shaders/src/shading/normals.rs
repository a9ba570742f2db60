//! Debug view: the unit world-space normal as a colour, n · 0.5 + 0.5.

crate::shader! {
    #![uses(super::surface, super::lighting)]
    #![wide]
    use typed_math::{ClipPoint, Color, LinearRgb, LinearRgba};
    use super::surface::{surface_vertex, SurfaceVaryings};
    use super::lighting::unit_normal;
    use crate::{InstanceUniforms, Vertex};

    /// The standard vertex stage.
    #[vertex]
    pub fn vertex(instance: &InstanceUniforms, v: Vertex) -> (ClipPoint, SurfaceVaryings) {
        surface_vertex(instance, v)
    }

    /// The unit normal mapped to [0, 1] per channel.
    #[fragment]
    pub fn fragment(v: SurfaceVaryings) -> Color<LinearRgba> {
        let n = unit_normal(v.world_normal) * 0.5 + typed_math::Vec3::new(0.5, 0.5, 0.5);
        Color::<LinearRgb>::new(n.x(), n.y(), n.z()).with_alpha(1.0)
    }
}
