// The typed vertex shader: every frame change is explicit and checked.
use typed_math::prelude::*;

/// What the vertex stage hands to the rasterizer.
struct VertexOut {
    clip: ClipPoint,
    lambert: f32,
}

fn vertex_shader(
    model_view: Mat4<Model, View>,
    projection: Mat4<View, Clip>,
    light_dir: Dir3<View>,
    position: Point3<Model>,
    normal: Normal3<Model>,
) -> Option<VertexOut> {
    // Normals use the inverse-transpose, never the point matrix.
    let normal_matrix: NormalMatrix<Model, View> = model_view.normal_matrix()?;
    let view_pos: Point3<View> = model_view * position;
    let clip: ClipPoint = projection * view_pos;
    let n: Dir3<View> = (normal_matrix * normal).normalize()?;
    // `light_dir` points from the surface towards the light.
    let lambert = n.dot(light_dir).max(0.0);
    Some(VertexOut { clip, lambert })
}

fn main() {
    let camera: Mat4<World, View> =
        Mat4::look_at(Point3::new(0.0, 0.0, 5.0), Point3::ORIGIN, Vec3::Y).unwrap();
    let model: Mat4<Model, World> = Mat4::scale(1.0, 2.0, 1.0).then_rotate_y(degs(30.0));
    let projection = Mat4::perspective(degs(60.0), 16.0 / 9.0, 0.1, 100.0).unwrap();
    let light = Dir3::<View>::new(Vec3::new(0.0, 1.0, 1.0)).unwrap();

    let out = vertex_shader(
        model.then(camera),
        projection,
        light,
        Point3::new(0.0, 0.5, 0.0),
        Normal3::new(0.0, 1.0, 0.0),
    )
    .unwrap();

    assert!(out.clip.is_in_view_volume());
    assert!(out.lambert > 0.0 && out.lambert <= 1.0);
    let ndc: Point3<Ndc> = out.clip.perspective_divide().unwrap();
    let pixel: Point3<Screen> = Mat4::viewport(1920.0, 1080.0) * ndc;
    assert!(pixel.x() > 0.0 && pixel.x() < 1920.0);
}
