//! Wavefront OBJ loading (being written on branch wt-mesh).
use crate::error::ObjError;
use crate::mesh::Mesh;
/// Loads an OBJ file.
pub fn load_obj(_path: impl AsRef<std::path::Path>) -> Result<Mesh, ObjError> {
    todo!()
}
/// Parses OBJ text.
pub fn parse_obj(_text: &str) -> Result<Mesh, ObjError> {
    todo!()
}
