//! Unlit: base colour × vertex colour.

crate::shader! {
    #![uses(super::surface)]
    #![wide]
    use typed_math::{ClipPoint, Color, LinearRgba};
    use super::surface::{surface_vertex, SurfaceVaryings};
    use crate::{InstanceUniforms, Vertex};

    /// The standard vertex stage.
    #[vertex]
    pub fn vertex(instance: &InstanceUniforms, v: Vertex) -> (ClipPoint, SurfaceVaryings) {
        surface_vertex(instance, v)
    }

    /// Base colour × vertex colour.
    #[fragment]
    pub fn fragment(instance: &InstanceUniforms, v: SurfaceVaryings) -> Color<LinearRgba> {
        instance.base_color * v.color
    }
}
