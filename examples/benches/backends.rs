//! The same scenes through both backends — soft-raster on the CPU and
//! gpu-backend (lavapipe in CI, any Vulkan GPU elsewhere) — so frame-time
//! ratios come from one run. Each iteration is `Backend::render`: draw plus
//! the image the caller gets (readback on the GPU, encode on the CPU);
//! scene building, uploads and pipeline creation happen in the warm-up.
//!
//! `cargo bench -p examples --features gpu --bench backends`

use std::hint::black_box;
use std::sync::Arc;
use std::time::Duration;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use shaders::{Backend, Camera, Instance, Light, Material, Scene, Shading, generate};
use typed_math::{Dir3, Mat4, Point3, Vec3, degs, linear_rgb, linear_rgba};

/// The classic sphere benchmark scene: radius 1 at distance 3, Lambert,
/// one light, 640×480.
fn sphere_scene(sectors: u32, stacks: u32) -> Scene {
    let camera = Camera::look_at(
        Point3::new(0.0, 0.0, 3.0),
        Point3::ORIGIN,
        degs(60.0),
        640,
        480,
    )
    .expect("camera");
    let mut scene = Scene::new(camera);
    scene.add_light(Light::Directional {
        direction: Dir3::new(Vec3::new(-1.0, -1.0, -1.0)).expect("direction"),
        color: linear_rgb(1.0, 1.0, 1.0),
        intensity: 1.0,
    });
    scene.add(Instance {
        mesh: Arc::new(generate::uv_sphere(1.0, sectors, stacks).expect("sphere")),
        transform: Mat4::IDENTITY,
        material: Material::new(Shading::Lambert, linear_rgba(0.8, 0.3, 0.2, 1.0)),
    });
    scene
}

fn bench(c: &mut Criterion) {
    let mut gpu = match gpu_backend::GpuBackend::new() {
        Ok(g) => Some(g),
        Err(e) => {
            eprintln!("GPU backend unavailable, benchmarking the CPU only: {e}");
            None
        }
    };
    let mut cpu = soft_raster::SoftBackend::new();
    let mut group = c.benchmark_group("backends");
    group
        .sample_size(20)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(3));
    let mut scenes: Vec<(String, Scene)> = [4u32, 16, 64, 256]
        .iter()
        .map(|&n| (format!("sphere_{n}x{n}"), sphere_scene(n, n)))
        .collect();
    // ≈100k triangles: 2·224·(224−1).
    scenes.push(("sphere_100k".into(), sphere_scene(224, 224)));
    for name in ["lit_bunny", "showcase"] {
        let scene = examples::scenes::scene(name, 640, 480)
            .expect("known")
            .expect("builds");
        scenes.push((name.into(), scene));
    }
    for (name, scene) in &scenes {
        group.bench_with_input(BenchmarkId::new("cpu", name), scene, |b, s| {
            b.iter(|| black_box(cpu.render(s).expect("CPU render")))
        });
        if let Some(gpu) = gpu.as_mut() {
            group.bench_with_input(BenchmarkId::new("gpu", name), scene, |b, s| {
                b.iter(|| black_box(gpu.render(s).expect("GPU render")))
            });
        }
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
