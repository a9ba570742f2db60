// A shadow-map pass: the light is a camera with its own view frame, so its
// view, clip and NDC values are typed apart from the main camera's, with no
// `retag` anywhere.
use typed_math::{ClipPointOf, Mat4, NdcOf, Point3, ScreenOf, Vec3, World, degs, frame};

frame!(
    /// The light's camera space.
    pub struct LightView;
);

/// Where a world point lands in the shadow map: light NDC.
fn shadow_coords(
    world_to_light_clip: Mat4<World, typed_math::ClipOf<LightView>>,
    p: Point3<World>,
) -> Option<Point3<NdcOf<LightView>>> {
    let clip: ClipPointOf<LightView> = world_to_light_clip * p;
    clip.perspective_divide()
}

fn main() {
    // Main camera, default frames: today's code, unchanged.
    let view = Mat4::look_at(Point3::new(0.0, 2.0, 5.0), Point3::ORIGIN, Vec3::Y).unwrap();
    let proj = Mat4::perspective(degs(60.0), 16.0 / 9.0, 0.1, 100.0).unwrap();
    let camera = view.then(proj);

    // The light: a directional light's orthographic camera.
    let light_view: Mat4<World, LightView> =
        Mat4::camera_look_at(Point3::new(4.0, 8.0, 4.0), Point3::ORIGIN, Vec3::Y).unwrap();
    let light_proj = Mat4::camera_orthographic(-5.0, 5.0, -5.0, 5.0, 0.1, 30.0).unwrap();
    let light = light_view.then(light_proj);

    let p = Point3::<World>::new(0.5, 0.0, -0.5);
    let seen = (camera * p).perspective_divide().unwrap();
    let shadow = shadow_coords(light, p).unwrap();
    assert!(seen.x().abs() <= 1.0 && shadow.x().abs() <= 1.0);
    // The shadow map's texel, in the light's own framebuffer space.
    let texel: Point3<ScreenOf<LightView>> = Mat4::camera_viewport(1024.0, 1024.0) * shadow;
    let pixel = Mat4::viewport(1920.0, 1080.0) * seen;
    assert!(texel.x() <= 1024.0 && pixel.x() <= 1920.0);
    // Back from the shadow map to the world, through the light's own
    // inverse projection.
    let back = light_proj.unproject(shadow).unwrap();
    let world = light_view.try_inverse().unwrap() * back;
    assert!(world.abs_diff_eq(p, 1e-4));
}
