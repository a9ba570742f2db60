// Normals cannot be projected: a projection has no normal matrix.
use typed_math::{Mat4, degs};

fn main() {
    let proj = Mat4::perspective(degs(60.0), 1.0, 0.1, 10.0).unwrap();
    let _n = proj.normal_matrix();
}
