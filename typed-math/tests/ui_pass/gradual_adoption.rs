// Gradual adoption: an untyped glam function wrapped by a typed one, zero-copy.
use typed_math::{Mat4, Model, Point3, Vec3, World, glam};

/// Existing code that knows nothing about frames.
fn legacy_centroid(points: &[glam::Vec3]) -> glam::Vec3 {
    points.iter().copied().sum::<glam::Vec3>() / points.len() as f32
}

/// Existing code that mutates in place.
fn legacy_offset_all(points: &mut [glam::Vec3], by: glam::Vec3) {
    for p in points {
        *p += by;
    }
}

/// The typed facade: the frame is stated once, at the boundary, and the
/// slice is reinterpreted, not copied.
fn centroid<F: 'static>(points: &[Point3<F>]) -> Point3<F> {
    Point3::from_glam(legacy_centroid(Point3::slice_to_glam(points)))
}

fn offset_all<F: 'static>(points: &mut [Point3<F>], by: Vec3<F>) {
    legacy_offset_all(Point3::slice_to_glam_mut(points), by.to_glam());
}

fn main() {
    // Data coming from an untyped source (a mesh loader, say).
    let raw = vec![
        glam::Vec3::new(0.0, 0.0, 0.0),
        glam::Vec3::new(2.0, 0.0, 0.0),
        glam::Vec3::new(0.0, 2.0, 0.0),
        glam::Vec3::new(2.0, 2.0, 0.0),
    ];
    let mesh: &[Point3<Model>] = Point3::slice_from_glam(&raw);
    assert_eq!(mesh.as_ptr().cast::<glam::Vec3>(), raw.as_ptr()); // no copy

    let c: Point3<Model> = centroid(mesh);
    assert_eq!(c, Point3::new(1.0, 1.0, 0.0));

    // Typed code keeps working with the result.
    let model: Mat4<Model, World> = Mat4::translate(Vec3::new(0.0, 0.0, -3.0));
    let world_c: Point3<World> = model * c;
    assert_eq!(world_c, Point3::new(1.0, 1.0, -3.0));

    let mut moved: Vec<Point3<World>> = mesh.iter().map(|&p| model * p).collect();
    offset_all(&mut moved, Vec3::new(1.0, 0.0, 0.0));
    assert_eq!(centroid(&moved), Point3::new(2.0, 1.0, -3.0));

    // And typed values go back to untyped APIs without copying either.
    let back: &[glam::Vec3] = Point3::slice_to_glam(&moved);
    assert_eq!(back[0], glam::Vec3::new(1.0, 0.0, -3.0));
    // A single matrix crosses the boundary the same way.
    let m: glam::Mat4 = model.to_glam();
    assert_eq!(Mat4::<Model, World>::from_glam(m), model);
}
