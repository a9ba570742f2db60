//! The cost of shadow maps on the CPU: the bunny on a floor at 640×480
//! (Blinn–Phong bunny, Lambert floor, a directional and a point light),
//! without shadows and with the directional light casting shadows into a
//! 512², 1024² or 2048² map (a depth pass of bunny and floor, then the
//! lookup with 2×2 PCF per lit fragment). Compare the times of one run.
//!
//! `cargo bench -p soft-raster --bench shadows`

use std::hint::black_box;
use std::sync::Arc;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use shaders::{Instance, Material, Scene, Shading, generate};
use soft_raster::SoftBackend;
use typed_math::{Mat4, Vec3, linear_rgba};

#[path = "common/mod.rs"]
#[allow(dead_code)]
mod scenes;

fn scene(map_size: Option<u32>) -> Scene {
    let mut scene = scenes::bunny(640, 480);
    scene.add(Instance {
        mesh: Arc::new(generate::plane(6.0, 6.0, 1, 1).expect("plane")),
        transform: Mat4::translate(Vec3::new(0.0, -1.0, 0.0)),
        material: Material::new(Shading::Lambert, linear_rgba(0.7, 0.7, 0.7, 1.0)),
    });
    if let Some(size) = map_size {
        scene.shadows.lights = vec![0];
        scene.shadows.map_size = size;
    }
    scene
}

fn shadows(c: &mut Criterion) {
    let mut g = c.benchmark_group("shadows_640x480");
    g.sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(3));
    for (name, size) in [
        ("none", None),
        ("sun_512", Some(512)),
        ("sun_1024", Some(1024)),
        ("sun_2048", Some(2048)),
    ] {
        let scene = scene(size);
        let mut backend = SoftBackend::new();
        backend.render_to_target(&scene).expect("render");
        g.bench_function(name, |b| {
            b.iter(|| {
                black_box(backend.render_to_target(black_box(&scene)).expect("render")).width()
            })
        });
    }
    g.finish();
}

criterion_group!(benches, shadows);
criterion_main!(benches);
