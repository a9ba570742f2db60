//! World-space lines of a given width in pixels: each segment a quad
//! expanded in the vertex stage perpendicular to the segment as it appears
//! on screen (see [`crate::lines`]).

crate::shader! {
    use typed_math::{ClipPoint, Color, LinearRgba, Point3};
    use crate::shader_ops::prelude::*;
    use crate::{InstanceUniforms, Vertex};

    crate::wgsl_struct! {
        /// Line width and the target it is drawn into, in pixels.
        pub struct LineParams {
            /// Line width in pixels.
            pub width: f32,
            /// Target width in pixels.
            pub viewport_width: f32,
            /// Target height in pixels.
            pub viewport_height: f32,
            /// Explicit padding to WGSL's 16-byte struct size.
            pub _pad: f32,
        }
    }

    crate::varyings! {
        /// The line's colour.
        pub struct LineVaryings {
            /// Colour (linear, straight alpha).
            pub color: Color<LinearRgba>,
        }
    }

    /// Clip-space `p` moved along the segment towards `q` until it is in
    /// front of the eye (w ≥ 1e-5), so that a segment crossing the near
    /// plane keeps its visible part.
    pub fn in_front(p: ClipPoint, q: ClipPoint) -> ClipPoint {
        let near = 0.00001;
        let mut out = p;
        if p.w() < near && q.w() > p.w() {
            let t = (near - p.w()) / (q.w() - p.w());
            out = ClipPoint::new(
                p.x() + (q.x() - p.x()) * t,
                p.y() + (q.y() - p.y()) * t,
                p.z() + (q.z() - p.z()) * t,
                p.w() + (q.w() - p.w()) * t,
            );
        }
        out
    }

    /// The segment end `v.position` (the other end in the normal slot; uv.x
    /// the side, ±1; uv.y 0 at the start, 1 at the end) offset by half the
    /// width perpendicular to the segment on screen.
    #[vertex]
    pub fn vertex(
        instance: &InstanceUniforms,
        material: &LineParams,
        v: Vertex,
    ) -> (ClipPoint, LineVaryings) {
        let other_end = Point3::new(v.normal.x(), v.normal.y(), v.normal.z());
        let this_clip = instance.model_to_clip.project(v.position);
        let other_clip = instance.model_to_clip.project(other_end);
        let p = in_front(this_clip, other_clip);
        let q = in_front(other_clip, this_clip);
        // Direction start → end in pixels, the same at both ends.
        let sign = 1.0 - 2.0 * v.uv.y();
        let half_w = 0.5 * material.viewport_width;
        let half_h = 0.5 * material.viewport_height;
        let dx = (q.x() / q.w() - p.x() / p.w()) * half_w * sign;
        let dy = (q.y() / q.w() - p.y() / p.w()) * half_h * sign;
        let len = (dx * dx + dy * dy).sqrt();
        let mut ux = 1.0;
        let mut uy = 0.0;
        if len > 0.0 {
            ux = dx / len;
            uy = dy / len;
        }
        // Perpendicular, counter-clockwise of the direction; a side of +1
        // at the start and −1 at the end winds the quad counter-clockwise.
        let off = 0.5 * material.width * v.uv.x();
        let ox = -uy * off / half_w * p.w();
        let oy = ux * off / half_h * p.w();
        // Pulled towards the eye by 2·10⁻⁴ of the depth range, so that the
        // edges of a surface drawn as lines win the depth test against the
        // surface itself instead of fighting it.
        let z = (p.z() - 0.0002 * p.w()).max(0.0);
        let mut clip = ClipPoint::new(p.x() + ox, p.y() + oy, z, p.w());
        if p.w() < 0.00001 {
            // Both ends behind the eye: nothing to draw.
            clip = ClipPoint::new(0.0, 0.0, 0.0, 0.0);
        }
        (clip, LineVaryings { color: v.color })
    }

    /// The line colour.
    #[fragment]
    pub fn fragment(v: LineVaryings) -> Color<LinearRgba> {
        v.color
    }
}
