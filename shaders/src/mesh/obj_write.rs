//! Writing meshes as Wavefront OBJ: positions, normals and texture
//! coordinates, one `v`/`vt`/`vn` triple per vertex and `f a/a/a` faces, so
//! that [`parse_obj`](crate::parse_obj) reads back the same triangles.

use std::io::{self, Write};
use std::path::Path;

use crate::error::ObjError;
use crate::mesh::Mesh;

/// Writes `mesh` as OBJ text to `out`.
///
/// Numbers are written with Rust's shortest representation that reads back
/// to the same `f32`, so a round trip through [`parse_obj`](crate::parse_obj)
/// is exact. Texture coordinates are flipped to OBJ's convention (v = 0 at
/// the bottom of the image). Vertex colours have no standard OBJ form and
/// are not written.
///
/// ```
/// let mesh = shaders::generate::cube(1.0).unwrap();
/// let mut text = Vec::new();
/// shaders::write_obj(&mesh, &mut text).unwrap();
/// let back = shaders::parse_obj(std::str::from_utf8(&text).unwrap()).unwrap();
/// assert_eq!(back.triangles().len(), mesh.triangles().len());
/// ```
pub fn write_obj(mesh: &Mesh, out: &mut impl Write) -> io::Result<()> {
    let mut out = io::BufWriter::new(out);
    writeln!(
        out,
        "# written by shaders::write_obj: {} vertices, {} triangles",
        mesh.vertex_count(),
        mesh.triangles().len()
    )?;
    for p in mesh.positions() {
        let p = p.to_glam();
        writeln!(out, "v {} {} {}", p.x, p.y, p.z)?;
    }
    for uv in mesh.uvs() {
        writeln!(out, "vt {} {}", uv.x(), 1.0 - uv.y())?;
    }
    for n in mesh.normals() {
        let n = n.to_glam();
        writeln!(out, "vn {} {} {}", n.x, n.y, n.z)?;
    }
    for [a, b, c] in mesh.triangles() {
        let (a, b, c) = (a + 1, b + 1, c + 1);
        writeln!(out, "f {a}/{a}/{a} {b}/{b}/{b} {c}/{c}/{c}")?;
    }
    out.flush()
}

/// Writes `mesh` as an OBJ file at `path` (see [`write_obj`]); errors name
/// the path.
pub fn save_obj(mesh: &Mesh, path: impl AsRef<Path>) -> Result<(), ObjError> {
    let path = path.as_ref();
    let err = |e: io::Error| ObjError {
        path: path.to_path_buf(),
        line: None,
        message: format!("cannot write: {e}"),
    };
    let mut file = std::fs::File::create(path).map_err(err)?;
    write_obj(mesh, &mut file).map_err(err)
}
