//! The standard vertex stage shared by the built-in models: model → clip,
//! world position, world normal (through the normal matrix), uv and vertex
//! colour.

crate::shader! {
    #![wide]
    use typed_math::{ClipPoint, Color, LinearRgba, Normal3, Point2, Point3, World};
    use crate::shader_ops::prelude::*;
    use crate::{InstanceUniforms, Uv, Vertex};

    crate::varyings! {
        /// What the standard vertex stage hands to the built-in fragment
        /// stages, interpolated across the triangle.
        pub struct SurfaceVaryings {
            /// Surface position in world space.
            pub world_position: Point3<World>,
            /// Interpolated (not yet normalized) world-space normal.
            pub world_normal: Normal3<World>,
            /// Texture coordinates.
            pub uv: Point2<Uv>,
            /// Vertex colour.
            pub color: Color<LinearRgba>,
        }
    }

    /// The standard vertex stage of `v` for `instance`.
    pub fn surface_vertex(instance: &InstanceUniforms, v: Vertex) -> (ClipPoint, SurfaceVaryings) {
        let varyings = SurfaceVaryings {
            world_position: instance.model_to_world.transform_point(v.position),
            world_normal: instance.normal_matrix * v.normal,
            uv: v.uv,
            color: v.color,
        };
        (instance.model_to_clip.project(v.position), varyings)
    }
}
