//! The CPU peers, side by side: `SoftBackend` on 1 and 2 threads against
//! euc 0.5 (one thread, the software renderer a Rust user would pick), on
//! the UV spheres of the speed issue (2k–500k triangles filling 87% of the
//! image height, Lambert with one directional light, depth test, back-face
//! culling), rendered interleaved in one run; prints medians, the ratio
//! table and the machine load.
//!
//! ```text
//! cargo bench -p examples --bench peers               # 5 rounds
//! PEERS_ROUNDS=11 cargo bench -p examples --bench peers
//! ```
//!
//! The euc pipeline is what a euc user writes for this scene: the same
//! model-to-clip matrix and world normals, Lambert per fragment from the
//! interpolated normal, 8-bit output (linear, without sRGB encoding, which
//! gives euc the cheaper fragment). Before timing, the euc image is checked
//! to cover the same pixels as ours (within 1%), so the two draw the same
//! work.
//!
//! With `--features gpu`, a second table puts `GpuBackend` beside a minimal
//! hand-written wgpu renderer of the same scene (`peers_gpu`), both on the
//! first Vulkan adapter (lavapipe here), each frame rendered, read back and
//! waited for:
//!
//! ```text
//! cargo bench -p examples --features gpu --bench peers
//! ```

#[path = "../../soft-raster/benches/common/mod.rs"]
#[allow(dead_code)]
mod common;
#[cfg(feature = "gpu")]
mod peers_gpu;

use std::time::{Duration, Instant};

use euc::buffer::Buffer2d;
use euc::rasterizer::{BackfaceCullingEnabled, Triangles};
use euc::{Pipeline, Target};
use shaders::{Backend, Scene};
use soft_raster::SoftBackend;

/// (label, sectors, stacks): 2·sectors·(stacks − 1) ≈ the label's triangles.
const SPHERES: [(&str, u32, u32); 4] = [
    ("2k", 46, 23),
    ("20k", 142, 71),
    ("100k", 316, 158),
    ("500k", 708, 354),
];

/// The scene of one cell as euc consumes it.
struct EucLambert {
    model_to_clip: [[f32; 4]; 4],
    positions: Vec<[f32; 3]>,
    normals: Vec<[f32; 3]>,
    to_light: [f32; 3],
    albedo: [f32; 3],
    ambient: f32,
}

impl Pipeline for EucLambert {
    type Vertex = u32;
    type VsOut = (f32, f32, f32);
    type Pixel = u32;

    #[inline(always)]
    fn vert(&self, i: &u32) -> ([f32; 4], (f32, f32, f32)) {
        let p = self.positions[*i as usize];
        let m = &self.model_to_clip;
        let clip =
            core::array::from_fn(|r| m[0][r] * p[0] + m[1][r] * p[1] + m[2][r] * p[2] + m[3][r]);
        let n = self.normals[*i as usize];
        (clip, (n[0], n[1], n[2]))
    }

    #[inline(always)]
    fn frag(&self, n: &(f32, f32, f32)) -> u32 {
        let len = (n.0 * n.0 + n.1 * n.1 + n.2 * n.2).sqrt().max(1e-20);
        let l = self.to_light;
        let d = ((n.0 * l[0] + n.1 * l[1] + n.2 * l[2]) / len).max(0.0);
        let c = self
            .albedo
            .map(|a| ((a * (self.ambient + d)).min(1.0) * 255.0) as u32);
        c[0] | c[1] << 8 | c[2] << 16 | 255 << 24
    }
}

impl EucLambert {
    fn new(scene: &Scene) -> Self {
        let frame = scene.frame_uniforms().expect("frame");
        let instance = scene
            .instance_uniforms(frame.world_to_clip)
            .expect("instances")[0];
        let mesh = &scene.instances[0].mesh;
        let light = frame.lights[0].to_light.to_glam();
        Self {
            model_to_clip: instance.model_to_clip.to_glam().to_cols_array_2d(),
            positions: mesh
                .positions()
                .iter()
                .map(|p| p.to_glam().to_array())
                .collect(),
            // The sphere's transform is the identity: model normals are world normals.
            normals: mesh
                .normals()
                .iter()
                .map(|n| n.to_glam().to_array())
                .collect(),
            to_light: light.to_array(),
            albedo: [0.8, 0.3, 0.2],
            ambient: frame.ambient.to_array()[0],
        }
    }
}

/// euc's renderer for one cell: pipeline, index list, reused buffers.
struct Euc {
    pipeline: EucLambert,
    indices: Vec<u32>,
    color: Buffer2d<u32>,
    depth: Buffer2d<f32>,
}

impl Euc {
    fn new(scene: &Scene) -> Self {
        let (w, h) = (scene.camera.width as usize, scene.camera.height as usize);
        let mesh = &scene.instances[0].mesh;
        Self {
            pipeline: EucLambert::new(scene),
            // euc's y axis points down, so its winding is the mirror of
            // ours: reverse each triangle to cull the same faces.
            indices: mesh
                .triangles()
                .iter()
                .flat_map(|t| [t[0], t[2], t[1]])
                .collect(),
            color: Buffer2d::new([w, h], 0),
            depth: Buffer2d::new([w, h], 1.0),
        }
    }
    fn render(&mut self) {
        self.color.clear(0);
        self.depth.clear(1.0);
        self.pipeline
            .draw::<Triangles<_, BackfaceCullingEnabled>, _>(
                &self.indices,
                &mut self.color,
                Some(&mut self.depth),
            );
    }
    fn covered(&self) -> usize {
        self.color.as_ref().iter().filter(|&&p| p != 0).count()
    }
}

fn covered(image: &shaders::Image, clear: [u8; 4]) -> usize {
    image
        .pixels()
        .iter()
        .filter(|p| p.to_array() != clear)
        .count()
}

/// Median of `samples` timings of `f`, after one warm-up call.
fn time(mut f: impl FnMut(), samples: usize) -> Duration {
    f();
    let mut t: Vec<Duration> = (0..samples)
        .map(|_| {
            let start = Instant::now();
            f();
            start.elapsed()
        })
        .collect();
    t.sort();
    t[t.len() / 2]
}

fn load() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "unknown".into())
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

fn main() {
    // `cargo bench` passes `--bench`; `cargo test --benches` runs one quick
    // round so the bench stays compiled and working.
    let quick = !std::env::args().any(|a| a == "--bench");
    let rounds: usize = std::env::var("PEERS_ROUNDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(if quick { 1 } else { 5 });
    let samples = if quick { 1 } else { 5 };
    let mut soft1 = SoftBackend::with_threads(1).expect("1 thread");
    let mut soft2 = SoftBackend::with_threads(2).expect("2 threads");
    println!("peers: load before {}", load());
    println!(
        "| cell | euc 1 thread (ms) | SoftBackend 1 thread (ms) | SoftBackend 2 threads (ms) | soft1 / euc | soft2 / euc |"
    );
    println!("|---|---:|---:|---:|---:|---:|");
    let d = common::distance_for(0.87);
    for (w, h) in [(640u32, 480u32), (1920, 1080)] {
        for (label, sectors, stacks) in SPHERES {
            if quick && label != "2k" {
                continue;
            }
            let scene = common::sphere(sectors, stacks, d, w, h);
            let mut euc = Euc::new(&scene);
            euc.render();
            let ours = soft1.render(&scene).expect("render");
            let clear = scene.clear_color.to_srgb8().to_array();
            let (a, b) = (euc.covered() as f64, covered(&ours, clear) as f64);
            assert!(
                (a - b).abs() <= 0.01 * b,
                "{w}x{h} {label}: euc covers {a} pixels, SoftBackend {b}: not the same work"
            );
            let mut t = [Vec::new(), Vec::new(), Vec::new()];
            for round in 0..rounds {
                // Alternate the order so no renderer always runs first.
                let order: [usize; 3] = if round % 2 == 0 { [0, 1, 2] } else { [2, 1, 0] };
                for which in order {
                    let d = match which {
                        0 => time(|| euc.render(), samples),
                        1 => time(|| drop(soft1.render(&scene).expect("render")), samples),
                        _ => time(|| drop(soft2.render(&scene).expect("render")), samples),
                    };
                    t[which].push(d);
                }
            }
            let med = |v: &mut Vec<Duration>| {
                v.sort();
                v[v.len() / 2]
            };
            let (e, s1, s2) = (med(&mut t[0]), med(&mut t[1]), med(&mut t[2]));
            println!(
                "| {w}×{h}, {label} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} |",
                ms(e),
                ms(s1),
                ms(s2),
                ms(s1) / ms(e),
                ms(s2) / ms(e)
            );
        }
    }
    #[cfg(feature = "gpu")]
    gpu_table(rounds, samples, quick);
    println!("peers: load after {}", load());
}

/// `GpuBackend` against the minimal wgpu renderer, render + readback.
#[cfg(feature = "gpu")]
fn gpu_table(rounds: usize, samples: usize, quick: bool) {
    let mut gpu = gpu_backend::GpuBackend::new().expect("a Vulkan adapter (lavapipe)");
    println!();
    println!("| cell | minimal wgpu (ms) | GpuBackend (ms) | GpuBackend / minimal |");
    println!("|---|---:|---:|---:|");
    let d = common::distance_for(0.87);
    for (w, h) in [(640u32, 480u32), (1920, 1080)] {
        for (label, sectors, stacks) in SPHERES {
            if quick && label != "2k" {
                continue;
            }
            let scene = common::sphere(sectors, stacks, d, w, h);
            let mut minimal = peers_gpu::MinimalWgpu::new(&scene);
            let mut bytes = Vec::new();
            minimal.render(true, &mut bytes);
            let ours = gpu.render(&scene).expect("render");
            let clear = scene.clear_color.to_srgb8().to_array();
            let a = bytes
                .chunks_exact(4)
                .filter(|p| p != &[0, 0, 0, 255])
                .count() as f64;
            let b = covered(&ours, clear) as f64;
            assert!(
                (a - b).abs() <= 0.01 * b,
                "{w}x{h} {label}: the minimal renderer covers {a} pixels, GpuBackend {b}"
            );
            let (mut tm, mut tg) = (Vec::new(), Vec::new());
            for round in 0..rounds {
                let mut one = |which: usize| match which {
                    0 => tm.push(time(|| minimal.render(true, &mut bytes), samples)),
                    _ => tg.push(time(|| drop(gpu.render(&scene).expect("render")), samples)),
                };
                if round % 2 == 0 {
                    one(0);
                    one(1);
                } else {
                    one(1);
                    one(0);
                }
            }
            tm.sort();
            tg.sort();
            let (m, g) = (tm[tm.len() / 2], tg[tg.len() / 2]);
            println!(
                "| {w}×{h}, {label} | {:.2} | {:.2} | {:.2} |",
                ms(m),
                ms(g),
                ms(g) / ms(m)
            );
        }
    }
}
