//! Lines: quads with the other end in the normal slot, polylines, wireframes
//! that list each edge once, normals as segments, and a program that
//! validates.

use shaders::Program;
use shaders::lines::{MAX_SEGMENTS, Segment, line_mesh, normal_lines, polyline, wireframe};
use typed_math::{Mat4, Point3, Vec3, linear_rgba};

fn seg(a: [f32; 3], b: [f32; 3]) -> Segment {
    Segment {
        start: Point3::new(a[0], a[1], a[2]),
        end: Point3::new(b[0], b[1], b[2]),
        color: linear_rgba(1.0, 0.5, 0.0, 1.0),
    }
}

#[test]
fn a_segment_is_a_quad_carrying_its_other_end() {
    let mesh = line_mesh(&[seg([0.0, 0.0, 0.0], [1.0, 2.0, 3.0])]).unwrap();
    assert_eq!(mesh.triangles(), &[[0, 1, 2], [0, 2, 3]]);
    let p: Vec<_> = mesh
        .positions()
        .iter()
        .map(|p| p.to_glam().to_array())
        .collect();
    let n: Vec<_> = mesh
        .normals()
        .iter()
        .map(|n| n.to_glam().to_array())
        .collect();
    assert_eq!(
        p,
        [
            [0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0],
            [1.0, 2.0, 3.0],
            [1.0, 2.0, 3.0]
        ]
    );
    assert_eq!(
        n,
        [
            [1.0, 2.0, 3.0],
            [1.0, 2.0, 3.0],
            [0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0]
        ]
    );
    let uv: Vec<_> = mesh.uvs().iter().map(|uv| (uv.x(), uv.y())).collect();
    assert_eq!(uv, [(1.0, 0.0), (-1.0, 0.0), (-1.0, 1.0), (1.0, 1.0)]);
}

#[test]
fn bad_segments_are_skipped_and_too_many_is_an_error() {
    let mesh = line_mesh(&[
        seg([f32::NAN, 0.0, 0.0], [1.0, 0.0, 0.0]),
        seg([0.0; 3], [1.0; 3]),
    ])
    .unwrap();
    assert_eq!(mesh.triangles().len(), 2);
    let many = vec![seg([0.0; 3], [1.0; 3]); MAX_SEGMENTS + 1];
    assert!(
        line_mesh(&many)
            .unwrap_err()
            .to_string()
            .contains("segments")
    );
}

#[test]
fn polylines_wireframes_and_normals() {
    let pts = [
        Point3::new(0.0, 0.0, 0.0),
        Point3::new(1.0, 0.0, 0.0),
        Point3::new(1.0, 1.0, 0.0),
    ];
    let line = polyline(&pts, linear_rgba(1.0, 1.0, 1.0, 1.0));
    assert_eq!(line.len(), 2);
    assert_eq!(line[1].start, pts[1]);
    // A unit cube's generator splits vertices per face: each face's four
    // edges and its diagonal, each once.
    let cube = shaders::generate::cube(1.0).unwrap();
    let edges = wireframe(
        &cube,
        Mat4::translate(Vec3::new(5.0, 0.0, 0.0)),
        linear_rgba(1.0, 1.0, 1.0, 1.0),
    );
    assert_eq!(edges.len(), 6 * 5);
    assert!(
        edges
            .iter()
            .all(|e| e.start.to_glam().x >= 4.4 && e.end.to_glam().x <= 5.6)
    );
    // Normals: unit length times `length`, from each vertex, outward.
    let sphere = shaders::generate::uv_sphere(1.0, 8, 4).unwrap();
    let normals = normal_lines(
        &sphere,
        Mat4::uniform_scale(2.0),
        0.25,
        linear_rgba(0.0, 1.0, 0.0, 1.0),
    );
    assert_eq!(normals.len(), sphere.vertex_count());
    for n in &normals {
        assert!((n.start.distance(n.end) - 0.25).abs() < 1e-5);
        assert!(n.end.to_vec().length() > n.start.to_vec().length());
    }
    // A singular transform gives no normals rather than NaN segments.
    assert!(
        normal_lines(
            &sphere,
            Mat4::uniform_scale(0.0),
            0.25,
            linear_rgba(0.0, 1.0, 0.0, 1.0)
        )
        .is_empty()
    );
}

#[test]
fn the_line_program_validates() {
    let wgsl = shaders::shading::line::Shader::wgsl();
    shaders::program::validate_wgsl(&wgsl).unwrap_or_else(|e| panic!("{e}\n{wgsl}"));
}
