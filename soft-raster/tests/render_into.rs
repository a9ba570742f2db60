//! `Backend::render_into` gives the image `render` gives, into an image of
//! any earlier size (its memory reused), with one and four samples.

use std::sync::Arc;

use shaders::{Backend, Camera, Image, Instance, Light, Material, Scene, Shading, generate};
use soft_raster::SoftBackend;
use typed_math::{Color, Dir3, Mat4, Point3, Srgba8, Vec3, degs, linear_rgb, linear_rgba};

fn scene(width: u32, height: u32, samples: u32) -> Scene {
    let camera = Camera::look_at(
        Point3::new(0.0, 0.0, 3.0),
        Point3::ORIGIN,
        degs(45.0),
        width,
        height,
    )
    .expect("camera");
    let mut scene = Scene::new(camera);
    scene.samples = samples;
    scene.add_light(Light::Directional {
        direction: Dir3::new(Vec3::new(-1.0, -1.0, -1.0)).expect("direction"),
        color: linear_rgb(1.0, 1.0, 1.0),
        intensity: 1.0,
    });
    scene.add(Instance {
        mesh: Arc::new(generate::uv_sphere(1.0, 24, 12).expect("sphere")),
        transform: Mat4::IDENTITY,
        material: Material::new(Shading::BlinnPhong, linear_rgba(0.8, 0.3, 0.2, 1.0)),
    });
    scene
}

#[test]
fn render_into_matches_render_at_every_size() {
    let mut backend = SoftBackend::new();
    let mut image = Image::new(7, 3, Color::<Srgba8>::new(1, 2, 3, 4)).expect("image");
    for (w, h, samples) in [
        (64, 48, 1),
        (32, 32, 4),
        (80, 60, 1),
        (64, 48, 4),
        (16, 8, 1),
    ] {
        let scene = scene(w, h, samples);
        let expected = backend.render(&scene).expect("render");
        backend
            .render_into(&scene, &mut image)
            .expect("render_into");
        assert_eq!(image, expected, "{w}×{h}, {samples} samples");
    }
}
