//! What trilinear filtering costs the CPU backend: the same grazing
//! checker floor (a 64-texel checker repeated 40 times over a 40 × 40
//! plane, camera 0.6 above it, 640×480, about half the image covered)
//! with the textured model under `Bilinear` and `Trilinear` filtering
//! (the latter records each 2 × 2 quad's sample coordinates for its
//! derivatives, see `shaders::derivatives`), and untextured (Lambert) as
//! the floor's cost without any sampling.
//!
//! `cargo bench -p soft-raster --bench textures`

use std::hint::black_box;
use std::sync::Arc;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use shaders::{
    AddressMode, Camera, FilterMode, Image, Instance, Material, Scene, Shading, Texture, generate,
};
use soft_raster::SoftBackend;
use typed_math::{Color, Mat4, Point2, Point3, Srgba8, degs, linear_rgb, linear_rgba};

fn floor(material: Option<FilterMode>) -> Scene {
    let pixels = (0..64 * 64)
        .map(|i| {
            let (x, y) = (i % 64, i / 64);
            if (x / 8 + y / 8) % 2 == 0 {
                Color::<Srgba8>::new(235, 235, 235, 255)
            } else {
                Color::<Srgba8>::new(20, 40, 120, 255)
            }
        })
        .collect();
    let image = Image::from_pixels(64, 64, pixels).expect("64 × 64");
    let plane = generate::plane(40.0, 40.0, 1, 1).expect("plane");
    let uvs = plane
        .uvs()
        .iter()
        .map(|uv| Point2::new(uv.x() * 40.0, uv.y() * 40.0))
        .collect();
    let plane = Arc::new(plane.with_uvs(uvs).expect("uvs"));
    let camera = Camera::look_at(
        Point3::new(0.3, 0.6, 19.0),
        Point3::new(0.0, 0.25, 0.0),
        degs(50.0),
        640,
        480,
    )
    .expect("camera");
    let mut scene = Scene::new(camera);
    scene.ambient = linear_rgb(1.0, 1.0, 1.0);
    let material = match material {
        Some(filter) => Material::textured(Arc::new(
            Texture::new(image, filter, AddressMode::Repeat).expect("texture"),
        )),
        None => Material::new(Shading::Lambert, linear_rgba(0.5, 0.5, 0.5, 1.0)),
    };
    scene.add(Instance {
        mesh: plane,
        transform: Mat4::IDENTITY,
        material,
    });
    scene
}

fn textures(c: &mut Criterion) {
    let mut group = c.benchmark_group("grazing_floor_640x480");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(3));
    for (name, filter) in [
        ("untextured", None),
        ("bilinear", Some(FilterMode::Bilinear)),
        ("trilinear", Some(FilterMode::Trilinear)),
    ] {
        let scene = floor(filter);
        let mut backend = SoftBackend::new();
        backend.render_to_target(&scene).expect("render");
        group.bench_function(name, |b| {
            b.iter(|| {
                black_box(backend.render_to_target(black_box(&scene)).expect("render"));
            })
        });
    }
    group.finish();
}

criterion_group!(benches, textures);
criterion_main!(benches);
