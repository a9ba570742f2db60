//! Median frame times of the benchmark scenes, for quick A/B comparisons
//! of two builds run alternately on a noisy machine (criterion's full run
//! is `cargo bench -p soft-raster --bench raster`).
//!
//! `cargo run --release -p soft-raster --example frametime [frames] [filter…]`
//!
//! Prints `name median_ms min_ms` per scene.

use std::sync::Arc;
use std::time::Instant;

use shaders::{Camera, Instance, Light, Material, Mesh, Scene, Shading, generate};
use soft_raster::SoftBackend;
use typed_math::{Dir3, Mat4, Model, Point3, Vec3, World, degs, linear_rgb, linear_rgba};

const FOV_DEG: f32 = 45.0;

fn lit_scene(camera: Camera, mesh: Mesh, transform: Mat4<Model, World>) -> Scene {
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

fn camera(distance: f32, w: u32, h: u32) -> Camera {
    Camera::look_at(
        Point3::new(0.0, 0.0, distance),
        Point3::ORIGIN,
        degs(FOV_DEG),
        w,
        h,
    )
    .expect("camera")
}

fn sphere(sectors: u32, stacks: u32, distance: f32, w: u32, h: u32) -> Scene {
    let mesh = generate::uv_sphere(1.0, sectors, stacks).expect("sphere");
    lit_scene(camera(distance, w, h), mesh, Mat4::IDENTITY)
}

fn quads(layers: u32, back_to_front: bool, w: u32, h: u32) -> Scene {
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
    let mesh = Mesh::new(positions, tris).expect("quads");
    lit_scene(camera(3.0, w, h), mesh, Mat4::IDENTITY)
}

fn grid(angle: f32) -> Scene {
    let (w, h) = (640u32, 480u32);
    let half_h = 3.0 * (0.5 * FOV_DEG).to_radians().tan();
    let half_w = half_h * w as f32 / h as f32;
    let mesh = generate::plane(2.0 * half_w, 2.0 * half_h, 1000, 500).expect("grid");
    lit_scene(camera(3.0, w, h), mesh, Mat4::rotate_x(degs(angle)))
}

/// A named scene builder.
type SceneFn = Box<dyn Fn() -> Scene>;

fn main() {
    let mut args = std::env::args().skip(1);
    let frames: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(15);
    let filters: Vec<String> = args.collect();
    let t = 0.87 * (0.5 * FOV_DEG).to_radians().tan();
    let d = (1.0 + 1.0 / (t * t)).sqrt();
    let scenes: Vec<(&str, SceneFn)> = vec![
        ("classic/4", Box::new(|| sphere(4, 4, 3.0, 640, 480))),
        ("classic/64", Box::new(|| sphere(64, 64, 3.0, 640, 480))),
        (
            "classic/1024",
            Box::new(|| sphere(1024, 1024, 3.0, 640, 480)),
        ),
        ("fill640/2k", Box::new(move || sphere(46, 23, d, 640, 480))),
        (
            "fill640/100k",
            Box::new(move || sphere(316, 158, d, 640, 480)),
        ),
        (
            "fill640/500k",
            Box::new(move || sphere(708, 354, d, 640, 480)),
        ),
        (
            "fill1080/100k",
            Box::new(move || sphere(316, 158, d, 1920, 1080)),
        ),
        (
            "fill1080/500k",
            Box::new(move || sphere(708, 354, d, 1920, 1080)),
        ),
        ("quads640/b2f", Box::new(|| quads(16, true, 640, 480))),
        ("quads640/f2b", Box::new(|| quads(16, false, 640, 480))),
        ("vertex/tiny", Box::new(|| grid(90.0))),
        ("vertex/culled", Box::new(|| grid(-90.0))),
    ];
    for (name, build) in &scenes {
        if !filters.is_empty() && !filters.iter().any(|f| name.contains(f.as_str())) {
            continue;
        }
        let scene = build();
        let mut backend = SoftBackend::new();
        backend.render_to_target(&scene).expect("render");
        backend.render_to_target(&scene).expect("render");
        let mut times: Vec<f64> = (0..frames)
            .map(|_| {
                let start = Instant::now();
                std::hint::black_box(backend.render_to_target(&scene).expect("render"));
                start.elapsed().as_secs_f64() * 1e3
            })
            .collect();
        times.sort_by(f64::total_cmp);
        println!("{name:14} {:8.3} {:8.3}", times[times.len() / 2], times[0]);
    }
}
