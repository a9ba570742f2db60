//! Lines in a scene: world-space segments and polylines with a colour and a
//! width in pixels, depth tested, drawn by both backends with the ordinary
//! triangle pipeline.
//!
//! **The rule both backends follow**: a segment is the quad of its two end
//! points each moved half the width perpendicular to the segment as it
//! appears on screen (the vertex stage of [`shading::line`](crate::shading::line)
//! does this), rasterized like any triangle (top-left rule, 8 sub-pixel
//! bits). A segment crossing the near plane is cut where it enters the view;
//! one wholly behind the eye draws nothing. Lines are pulled towards the eye
//! by 2·10⁻⁴ of the depth range, so that a mesh's own edges drawn as lines
//! are not hidden by (or fighting with) its surface. Joints of a polyline are not
//! mitred. The debug views build on it: [`wireframe`] (every edge of a mesh
//! once) and [`normal_lines`] (a mesh's normals as segments).
//!
//! ```
//! use std::sync::Arc;
//! use shaders::lines::{line_mesh, Segment};
//! use shaders::{Camera, Instance, Material, Scene};
//! use typed_math::{degs, linear_rgba, Mat4, Point3};
//!
//! let camera = Camera::look_at(Point3::new(0.0, 1.0, 4.0), Point3::ORIGIN, degs(45.0), 320, 240)?;
//! let axis = Segment { start: Point3::ORIGIN, end: Point3::new(1.0, 0.0, 0.0), color: linear_rgba(1.0, 0.2, 0.2, 1.0) };
//! let mut scene = Scene::new(camera);
//! scene.add(Instance {
//!     mesh: Arc::new(line_mesh(&[axis])?),
//!     transform: Mat4::IDENTITY,
//!     material: Material::lines(2.0, 320, 240),
//! });
//! assert!(scene.validate().is_ok());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use std::collections::HashSet;

use typed_math::{Color, LinearRgba, Mat4, Model, Normal3, Point2, Point3, World};

use crate::error::MeshError;
use crate::mesh::Mesh;
use crate::scene::Material;
use crate::shading::line::{LineParams, Shader};

/// One straight segment in world space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    /// Where it starts.
    pub start: Point3<World>,
    /// Where it ends.
    pub end: Point3<World>,
    /// Colour (linear, straight alpha).
    pub color: Color<LinearRgba>,
}

/// Most segments in one [`line_mesh`] (four vertices each): the bound on
/// its memory.
pub const MAX_SEGMENTS: usize = 1 << 22;

/// The quads of `segments` for [`Material::lines`], in world space (draw
/// with an identity transform). Segments with a non-finite end or colour
/// are skipped; more than [`MAX_SEGMENTS`] is an error.
pub fn line_mesh(segments: &[Segment]) -> Result<Mesh, MeshError> {
    if segments.len() > MAX_SEGMENTS {
        return Err(MeshError::InvalidParameter(format!(
            "{} line segments: at most {MAX_SEGMENTS} per mesh",
            segments.len()
        )));
    }
    let ok = |s: &&Segment| s.start.is_finite() && s.end.is_finite() && s.color.is_finite();
    let n = segments.iter().filter(ok).count();
    let mut positions = Vec::with_capacity(4 * n);
    let mut others = Vec::with_capacity(4 * n);
    let mut uvs = Vec::with_capacity(4 * n);
    let mut colors = Vec::with_capacity(4 * n);
    let mut triangles = Vec::with_capacity(2 * n);
    for s in segments.iter().filter(ok) {
        // World space stored as the mesh's model space (identity transform);
        // the normal slot carries the other end, uv the side and the end.
        let (a, b): (Point3<Model>, Point3<Model>) = (s.start.retag(), s.end.retag());
        let base = positions.len() as u32;
        for (p, other, side, end) in [
            (a, b, 1.0, 0.0),
            (a, b, -1.0, 0.0),
            (b, a, -1.0, 1.0),
            (b, a, 1.0, 1.0),
        ] {
            positions.push(p);
            let o = other.to_glam();
            others.push(Normal3::new(o.x, o.y, o.z));
            uvs.push(Point2::new(side, end));
            colors.push(s.color);
        }
        triangles.push([base, base + 1, base + 2]);
        triangles.push([base, base + 2, base + 3]);
    }
    Mesh::new(positions, triangles)?
        .with_normals(others)?
        .with_uvs(uvs)?
        .with_colors(colors)
}

/// The segments joining consecutive `points`.
pub fn polyline(points: &[Point3<World>], color: Color<LinearRgba>) -> Vec<Segment> {
    points
        .windows(2)
        .map(|w| Segment {
            start: w[0],
            end: w[1],
            color,
        })
        .collect()
}

/// Every edge of `mesh`'s triangles once, placed by `transform`.
pub fn wireframe(
    mesh: &Mesh,
    transform: Mat4<Model, World>,
    color: Color<LinearRgba>,
) -> Vec<Segment> {
    let mut seen = HashSet::new();
    let p = mesh.positions();
    let mut out = Vec::new();
    for t in mesh.triangles() {
        for (i, j) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
            if seen.insert((i.min(j), i.max(j))) {
                out.push(Segment {
                    start: transform * p[i as usize],
                    end: transform * p[j as usize],
                    color,
                });
            }
        }
    }
    out
}

/// Each vertex normal of `mesh` as a segment `length` long from its vertex
/// (normals through the inverse-transpose of `transform`, then normalized);
/// vertices with a zero normal are skipped, as is everything if `transform`
/// is singular.
pub fn normal_lines(
    mesh: &Mesh,
    transform: Mat4<Model, World>,
    length: f32,
    color: Color<LinearRgba>,
) -> Vec<Segment> {
    let Some(normal_matrix) = transform.normal_matrix() else {
        return Vec::new();
    };
    mesh.positions()
        .iter()
        .zip(mesh.normals())
        .filter_map(|(&p, &n)| {
            let dir = (normal_matrix * n).normalize()?;
            let start = transform * p;
            Some(Segment {
                start,
                end: start + dir.to_vec() * length,
                color,
            })
        })
        .collect()
}

impl Material {
    /// The material of a [`line_mesh`]: lines `width` pixels wide in a
    /// `width_px × height_px` target, unlit, depth tested and written.
    pub fn lines(width: f32, viewport_width: u32, viewport_height: u32) -> Self {
        let width = if width.is_finite() {
            width.max(0.0)
        } else {
            1.0
        };
        Material::custom::<Shader>(LineParams {
            width,
            viewport_width: viewport_width.max(1) as f32,
            viewport_height: viewport_height.max(1) as f32,
            _pad: 0.0,
        })
    }
}
