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
//! * `vertex/…`: one million tiny triangles (a 1000 × 500 grid over the
//!   whole 640×480 screen, ≈0.3 px² each), seen from the front (`tiny`) or
//!   from behind (`culled`, all back faces). Throughput in triangles.

use std::hint::black_box;
use std::sync::Arc;
use std::time::Duration;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use shaders::{Camera, Instance, Light, Material, Mesh, Scene, Shading, generate};
use soft_raster::SoftBackend;
use typed_math::{Dir3, Mat4, Point3, Vec3, degs, linear_rgb, linear_rgba};

const FOV_DEG: f32 = 45.0;

fn lit_scene(
    camera: Camera,
    mesh: Mesh,
    transform: Mat4<typed_math::Model, typed_math::World>,
) -> Scene {
    let mut scene = Scene::new(camera);
    scene.add_light(Light::Directional {
        direction: Dir3::new(Vec3::new(-1.0, -1.0, -1.0)).expect("light direction"),
        color: linear_rgb(1.0, 1.0, 1.0),
        intensity: 1.0,
    });
    scene.add(Instance {
        mesh: Arc::new(mesh),
        transform,
        material: Material::new(Shading::Lambert, linear_rgba(0.8, 0.3, 0.2, 1.0)),
    });
    scene
}

/// Camera distance at which a unit sphere's silhouette spans `fraction` of
/// the image height under a vertical field of view `fov_deg`: the
/// silhouette's half-angle α satisfies tan α = fraction · tan(fov / 2) and
/// sin α = 1 / d.
fn distance_for(fraction: f32, fov_deg: f32) -> f32 {
    let t = fraction * (0.5 * fov_deg).to_radians().tan();
    (1.0 + 1.0 / (t * t)).sqrt()
}

fn sphere_scene(sectors: u32, stacks: u32, distance: f32, w: u32, h: u32) -> Scene {
    let camera = Camera::look_at(
        Point3::new(0.0, 0.0, distance),
        Point3::ORIGIN,
        degs(FOV_DEG),
        w,
        h,
    )
    .expect("camera");
    let mesh = generate::uv_sphere(1.0, sectors, stacks).expect("sphere");
    lit_scene(camera, mesh, Mat4::IDENTITY)
}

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
        let scene = sphere_scene(n, n, 3.0, 640, 480);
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
    let d = distance_for(0.87, FOV_DEG);
    for (w, h) in [(640u32, 480u32), (1920, 1080)] {
        let mut g = c.benchmark_group(format!("sphere_fill_{w}x{h}"));
        g.sample_size(10)
            .warm_up_time(Duration::from_millis(500))
            .measurement_time(Duration::from_secs(2));
        for (label, sectors, stacks) in FILL_SPHERES {
            let scene = sphere_scene(sectors, stacks, d, w, h);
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

/// `layers` quads at z = 0, −0.01, …, each covering the whole view of a
/// camera at z = 3 (drawn far to near when `back_to_front`).
fn quads_scene(layers: u32, back_to_front: bool, w: u32, h: u32) -> Scene {
    let mut positions = Vec::new();
    let mut tris = Vec::new();
    for k in 0..layers {
        let layer = if back_to_front { layers - 1 - k } else { k };
        let z = -0.01 * layer as f32;
        let s = 10.0;
        let base = positions.len() as u32;
        positions.extend([
            Point3::new(-s, -s, z),
            Point3::new(s, -s, z),
            Point3::new(s, s, z),
            Point3::new(-s, s, z),
        ]);
        tris.push([base, base + 1, base + 2]);
        tris.push([base, base + 2, base + 3]);
    }
    let camera = Camera::look_at(
        Point3::new(0.0, 0.0, 3.0),
        Point3::ORIGIN,
        degs(FOV_DEG),
        w,
        h,
    )
    .expect("camera");
    let mesh = Mesh::new(positions, tris).expect("quads");
    lit_scene(camera, mesh, Mat4::IDENTITY)
}

fn fill_rate(c: &mut Criterion) {
    const LAYERS: u32 = 16;
    for (w, h) in [(640u32, 480u32), (1920, 1080)] {
        let mut g = c.benchmark_group(format!("fill_{w}x{h}"));
        g.sample_size(10)
            .warm_up_time(Duration::from_millis(500))
            .measurement_time(Duration::from_secs(2));
        for (name, back_to_front) in [("back_to_front", true), ("front_to_back", false)] {
            let scene = quads_scene(LAYERS, back_to_front, w, h);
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
    // A 1000 × 500 grid spanning the view of a camera at distance 3.
    let (w, h) = (640u32, 480u32);
    let half_h = 3.0 * (0.5 * FOV_DEG).to_radians().tan();
    let half_w = half_h * w as f32 / h as f32;
    let grid = generate::plane(2.0 * half_w, 2.0 * half_h, 1000, 500).expect("grid");
    let tris = grid.triangles().len() as u64;
    let camera = Camera::look_at(
        Point3::new(0.0, 0.0, 3.0),
        Point3::ORIGIN,
        degs(FOV_DEG),
        w,
        h,
    )
    .expect("camera");
    // The plane's normal is +y: rotated +90° about x it faces +z (the
    // camera), −90° it faces away.
    for (name, angle) in [("tiny", 90.0), ("culled", -90.0)] {
        let scene = lit_scene(camera, grid.clone(), Mat4::rotate_x(degs(angle)));
        bench_scene(
            &mut g,
            BenchmarkId::from_parameter(name),
            &scene,
            Throughput::Elements(tris),
        );
    }
    g.finish();
}

criterion_group!(benches, sphere_classic, sphere_fill, fill_rate, vertex_rate);
criterion_main!(benches);
