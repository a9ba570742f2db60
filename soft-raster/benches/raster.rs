//! Frame-time benchmarks of the CPU rasterizer through
//! [`SoftBackend::render_to_target`] (no image conversion; scenes are built
//! and rendered once before timing).
//!
//! `cargo bench -p soft-raster --bench raster`, or one group with e.g.
//! `cargo bench -p soft-raster --bench raster -- sphere_fill`.
//!
//! * `sphere_classic/n`: a UV sphere of n sectors × n stacks, radius 1 at
//!   distance 3, 45° field of view, 640×480, Lambert, depth test and
//!   back-face culling. Throughput in submitted triangles.
//! * `sphere_fill_WxH/Nk`: spheres of ≈N thousand triangles whose projected
//!   diameter is 87% of the image height. Throughput in triangles.
//! * `fill_WxH/…`: 16 full-screen quads (Lambert). `back_to_front`: every
//!   layer passes the depth test (16 shaded fragments per pixel);
//!   `front_to_back`: all but the first fail the early depth test.
//!   Throughput in covered pixels (16 per pixel).
//! * `bunny/WxH`: the Stanford bunny (Blinn–Phong, two lights) at 640×480
//!   and 1920×1080.
//! * `per_fragment/…`: [`Rasterizer::draw`] directly, with a per-fragment
//!   closure that returns the interpolated colour (the API's overhead, not
//!   a shader's): the 16 back-to-front quads and the 100k sphere at 640×480.
//! * `vertex/…`: one million tiny triangles (a 1000 × 500 grid over the
//!   whole 640×480 screen, ≈0.3 px² each), seen from the front (`tiny`) or
//!   from behind (`culled`, all back faces). Throughput in triangles.

use std::hint::black_box;
use std::time::Duration;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use shaders::{Scene, Vertex};
use soft_raster::{ColorFormat, PipelineState, Rasterizer, SoftBackend, Target};
use typed_math::linear_rgba;

#[path = "common/mod.rs"]
mod scenes;
use scenes::{bunny, distance_for, grid, quads, sphere};

fn triangles(scene: &Scene) -> u64 {
    scene
        .instances
        .iter()
        .map(|i| i.mesh.triangles().len() as u64)
        .sum()
}

fn bench_scene(
    c: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    id: BenchmarkId,
    scene: &Scene,
    throughput: Throughput,
) {
    let mut backend = SoftBackend::new();
    backend.render_to_target(scene).expect("render");
    c.throughput(throughput);
    c.bench_function(id, |b| {
        b.iter(|| {
            black_box(backend.render_to_target(black_box(scene)).expect("render"));
        })
    });
}

fn sphere_classic(c: &mut Criterion) {
    let mut g = c.benchmark_group("sphere_classic");
    g.sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    for n in [4u32, 16, 64, 256, 1024] {
        let scene = sphere(n, n, 3.0, 640, 480);
        let tris = triangles(&scene);
        bench_scene(
            &mut g,
            BenchmarkId::from_parameter(n),
            &scene,
            Throughput::Elements(tris),
        );
    }
    g.finish();
}

/// (sectors, stacks) with 2·sectors·(stacks − 1) ≈ the label's triangles.
const FILL_SPHERES: [(&str, u32, u32); 4] = [
    ("2k", 46, 23),
    ("20k", 142, 71),
    ("100k", 316, 158),
    ("500k", 708, 354),
];

fn sphere_fill(c: &mut Criterion) {
    let d = distance_for(0.87);
    for (w, h) in [(640u32, 480u32), (1920, 1080)] {
        let mut g = c.benchmark_group(format!("sphere_fill_{w}x{h}"));
        g.sample_size(10)
            .warm_up_time(Duration::from_millis(500))
            .measurement_time(Duration::from_secs(2));
        for (label, sectors, stacks) in FILL_SPHERES {
            let scene = sphere(sectors, stacks, d, w, h);
            let tris = triangles(&scene);
            bench_scene(
                &mut g,
                BenchmarkId::from_parameter(label),
                &scene,
                Throughput::Elements(tris),
            );
        }
        g.finish();
    }
}

fn fill_rate(c: &mut Criterion) {
    const LAYERS: u32 = 16;
    for (w, h) in [(640u32, 480u32), (1920, 1080)] {
        let mut g = c.benchmark_group(format!("fill_{w}x{h}"));
        g.sample_size(10)
            .warm_up_time(Duration::from_millis(500))
            .measurement_time(Duration::from_secs(2));
        for (name, back_to_front) in [("back_to_front", true), ("front_to_back", false)] {
            let scene = quads(LAYERS, back_to_front, w, h);
            let pixels = u64::from(LAYERS) * u64::from(w) * u64::from(h);
            bench_scene(
                &mut g,
                BenchmarkId::from_parameter(name),
                &scene,
                Throughput::Elements(pixels),
            );
        }
        g.finish();
    }
}

fn vertex_rate(c: &mut Criterion) {
    let mut g = c.benchmark_group("vertex");
    g.sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    // The grid faces the camera (+90°) or away from it (−90°).
    for (name, angle) in [("tiny", 90.0), ("culled", -90.0)] {
        let scene = grid(angle);
        let tris = triangles(&scene);
        bench_scene(
            &mut g,
            BenchmarkId::from_parameter(name),
            &scene,
            Throughput::Elements(tris),
        );
    }
    g.finish();
}

fn bunny_rate(c: &mut Criterion) {
    let mut g = c.benchmark_group("bunny");
    g.sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    for (w, h) in [(640u32, 480u32), (1920, 1080)] {
        let scene = bunny(w, h);
        let tris = triangles(&scene);
        bench_scene(
            &mut g,
            BenchmarkId::from_parameter(format!("{w}x{h}")),
            &scene,
            Throughput::Elements(tris),
        );
    }
    g.finish();
}

fn per_fragment(c: &mut Criterion) {
    let mut g = c.benchmark_group("per_fragment");
    g.sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    let d = distance_for(0.87);
    for (name, scene) in [
        ("quads_back_to_front", quads(16, true, 640, 480)),
        ("sphere_100k", sphere(316, 158, d, 640, 480)),
    ] {
        let frame = scene.frame_uniforms().expect("frame");
        let instance = scene
            .instance_uniforms(frame.world_to_clip)
            .expect("instances")[0];
        let mesh = &scene.instances[0].mesh;
        let vertices = mesh.vertices();
        let (w, h) = (scene.camera.width, scene.camera.height);
        let mut target = Target::new(w, h, ColorFormat::Rgba8Srgb).expect("target");
        let mut raster = Rasterizer::new();
        let state = PipelineState::default();
        let mut draw = |target: &mut Target| {
            target.clear(linear_rgba(0.0, 0.0, 0.0, 1.0), 1.0);
            raster
                .draw(
                    target,
                    &state,
                    &vertices,
                    mesh.indices(),
                    |v: &Vertex| {
                        let color = linear_rgba(v.uv.x(), v.uv.y(), 0.5, 1.0);
                        (instance.model_to_clip * v.position, color)
                    },
                    |f| Some(f.varyings),
                )
                .expect("draw")
        };
        draw(&mut target);
        g.bench_function(name, |b| b.iter(|| black_box(draw(&mut target))));
    }
    g.finish();
}

criterion_group!(
    benches,
    sphere_classic,
    sphere_fill,
    fill_rate,
    bunny_rate,
    per_fragment,
    vertex_rate
);
criterion_main!(benches);
