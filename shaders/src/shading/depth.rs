//! Debug view: the fragment's depth in [0, 1] (near = black) as grey.

crate::shader! {
    #![uses(super::surface)]
    use typed_math::{ClipPoint, Color, LinearRgba};
    use super::surface::{surface_vertex, SurfaceVaryings};
    use crate::program::FragmentInput;
    use crate::{InstanceUniforms, Vertex};

    /// The standard vertex stage.
    #[vertex]
    pub fn vertex(instance: &InstanceUniforms, v: Vertex) -> (ClipPoint, SurfaceVaryings) {
        surface_vertex(instance, v)
    }

    /// The fragment depth as grey.
    #[fragment]
    pub fn fragment(_v: SurfaceVaryings, input: FragmentInput) -> Color<LinearRgba> {
        Color::<LinearRgba>::new(input.depth, input.depth, input.depth, 1.0)
    }
}
