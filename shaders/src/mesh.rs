//! Indexed triangle meshes with typed vertex attributes.

pub mod generate;
mod obj;
mod obj_write;

use typed_math::{Color, LinearRgba, Model, Normal3, Point2, Point3};

use crate::Uv;
use crate::error::MeshError;
use crate::uniforms::Vertex;

pub use obj::{load_obj, parse_obj};
pub use obj_write::{save_obj, write_obj};

/// A process-unique identity of a mesh's contents, so that backends can
/// upload a mesh once and reuse the GPU copy across frames. Cloning a mesh
/// gives the clone a new id.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct MeshId(u64);

impl MeshId {
    fn next() -> Self {
        Self(crate::id::next_id())
    }
}

/// An indexed triangle mesh in model space. Always valid: every index is in
/// range, every attribute has one entry per vertex, every value is finite.
/// Triangles are expected to wind counter-clockwise seen from outside (the
/// generators and the bunny do; the winding itself is not checked).
#[derive(Debug)]
pub struct Mesh {
    id: MeshId,
    positions: Vec<Point3<Model>>,
    normals: Vec<Normal3<Model>>,
    uvs: Vec<Point2<Uv>>,
    colors: Option<Vec<Color<LinearRgba>>>,
    triangles: Vec<[u32; 3]>,
}

impl Clone for Mesh {
    fn clone(&self) -> Self {
        Self {
            id: MeshId::next(),
            positions: self.positions.clone(),
            normals: self.normals.clone(),
            uvs: self.uvs.clone(),
            colors: self.colors.clone(),
            triangles: self.triangles.clone(),
        }
    }
}

impl Mesh {
    /// A mesh from positions and triangles, with smooth normals computed
    /// from the faces and all texture coordinates at (0, 0).
    ///
    /// ```
    /// use shaders::Mesh;
    /// use typed_math::Point3;
    /// let tri = Mesh::new(
    ///     vec![Point3::new(0.0, 0.0, 0.0), Point3::new(1.0, 0.0, 0.0), Point3::new(0.0, 1.0, 0.0)],
    ///     vec![[0, 1, 2]],
    /// )
    /// .unwrap();
    /// assert_eq!(tri.normals()[0].normalize().unwrap().z(), 1.0);
    /// assert!(Mesh::new(vec![Point3::ORIGIN], vec![[0, 0, 1]]).is_err());
    /// ```
    pub fn new(positions: Vec<Point3<Model>>, triangles: Vec<[u32; 3]>) -> Result<Self, MeshError> {
        if let Some(i) = positions.iter().position(|p| !p.is_finite()) {
            return Err(MeshError::NonFinitePosition { vertex: i });
        }
        let n = positions.len();
        for (t, tri) in triangles.iter().enumerate() {
            if let Some(&index) = tri.iter().find(|&&i| i as usize >= n) {
                return Err(MeshError::IndexOutOfRange {
                    triangle: t,
                    index,
                    vertex_count: n,
                });
            }
        }
        let normals = smooth_normals(&positions, &triangles);
        Ok(Self {
            id: MeshId::next(),
            uvs: vec![Point2::ORIGIN; n],
            positions,
            normals,
            colors: None,
            triangles,
        })
    }

    /// Replaces the normals (one per vertex, finite).
    pub fn with_normals(mut self, normals: Vec<Normal3<Model>>) -> Result<Self, MeshError> {
        self.check_len("normals", normals.len())?;
        if let Some(i) = normals.iter().position(|n| !n.is_finite()) {
            return Err(MeshError::NonFiniteAttribute {
                attribute: "normals",
                vertex: i,
            });
        }
        self.normals = normals;
        self.id = MeshId::next();
        Ok(self)
    }

    /// Replaces the texture coordinates (one per vertex, finite).
    pub fn with_uvs(mut self, uvs: Vec<Point2<Uv>>) -> Result<Self, MeshError> {
        self.check_len("uvs", uvs.len())?;
        if let Some(i) = uvs.iter().position(|uv| !uv.is_finite()) {
            return Err(MeshError::NonFiniteAttribute {
                attribute: "uvs",
                vertex: i,
            });
        }
        self.uvs = uvs;
        self.id = MeshId::next();
        Ok(self)
    }

    /// Sets per-vertex colours (one per vertex, finite).
    pub fn with_colors(mut self, colors: Vec<Color<LinearRgba>>) -> Result<Self, MeshError> {
        self.check_len("colors", colors.len())?;
        if let Some(i) = colors.iter().position(|c| !c.is_finite()) {
            return Err(MeshError::NonFiniteAttribute {
                attribute: "colors",
                vertex: i,
            });
        }
        self.colors = Some(colors);
        self.id = MeshId::next();
        Ok(self)
    }

    fn check_len(&self, attribute: &'static str, len: usize) -> Result<(), MeshError> {
        if len == self.positions.len() {
            Ok(())
        } else {
            Err(MeshError::AttributeLength {
                attribute,
                len,
                vertex_count: self.positions.len(),
            })
        }
    }

    /// Identity of this mesh's contents (see [`MeshId`]).
    pub fn id(&self) -> MeshId {
        self.id
    }
    /// Vertex positions.
    pub fn positions(&self) -> &[Point3<Model>] {
        &self.positions
    }
    /// Vertex normals.
    pub fn normals(&self) -> &[Normal3<Model>] {
        &self.normals
    }
    /// Vertex texture coordinates.
    pub fn uvs(&self) -> &[Point2<Uv>] {
        &self.uvs
    }
    /// Vertex colours, if the mesh has them.
    pub fn colors(&self) -> Option<&[Color<LinearRgba>]> {
        self.colors.as_deref()
    }
    /// Triangles as vertex index triples, counter-clockwise from outside.
    pub fn triangles(&self) -> &[[u32; 3]] {
        &self.triangles
    }
    /// Number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.positions.len()
    }
    /// Interleaved vertices in the layout both backends consume.
    pub fn vertices(&self) -> Vec<Vertex> {
        let white = Color::<LinearRgba>::WHITE;
        (0..self.positions.len())
            .map(|i| Vertex {
                position: self.positions[i],
                normal: self.normals[i],
                uv: self.uvs[i],
                color: self.colors.as_ref().map_or(white, |c| c[i]),
            })
            .collect()
    }
    /// Indices flattened, three per triangle.
    pub fn indices(&self) -> &[u32] {
        bytemuck::cast_slice(&self.triangles)
    }
}

/// Smooth vertex normals: the area-weighted sum of the normals of the faces
/// around each vertex, normalized. A vertex on no face, or only on
/// degenerate faces, gets +y. Triangles with an index past `positions` are
/// ignored ([`Mesh::new`] rejects them before this is called).
pub fn smooth_normals(positions: &[Point3<Model>], triangles: &[[u32; 3]]) -> Vec<Normal3<Model>> {
    let mut sums = vec![Normal3::<Model>::new(0.0, 0.0, 0.0); positions.len()];
    for &[a, b, c] in triangles {
        let [Some(&pa), Some(&pb), Some(&pc)] = [a, b, c].map(|i| positions.get(i as usize)) else {
            continue;
        };
        // |(b − a) × (c − a)| is twice the area: larger faces weigh more.
        let face = (pb - pa).cross(pc - pa).to_normal();
        for i in [a, b, c] {
            sums[i as usize] += face;
        }
    }
    sums.into_iter()
        .map(|n| {
            n.normalize()
                .map_or(Normal3::new(0.0, 1.0, 0.0), |d| d.to_normal())
        })
        .collect()
}
