//! The speed issue's peers, side by side in one run: `SoftBackend` on 1 and
//! 2 threads, euc 0.5 (one thread, the software renderer a Rust user would
//! pick) and, with `--features gpu`, a minimal hand-written wgpu renderer of
//! the same scene (`peers_gpu`) and `GpuBackend`, both on the first Vulkan
//! adapter (lavapipe here). Every renderer of a cell is timed interleaved
//! with the others, round after round; one table with every ratio of the
//! issue's goals and the machine load is printed at the end.
//!
//! ```text
//! cargo bench -p examples --features gpu --bench peers             # 5 rounds
//! PEERS_ROUNDS=11 cargo bench -p examples --features gpu --bench peers
//! cargo bench -p examples --bench peers                            # CPU peers only
//! PEERS_CELLS=2k cargo bench -p examples --features gpu --bench peers  # cells whose label has "2k"
//! PEERS_CELLS=showcase+bunny cargo bench -p examples --features gpu --bench peers  # either
//! PEERS_ONLY=Soft1,Euc cargo bench -p examples --bench peers  # these renderers only (profiling)
//! ```
//!
//! Cells: the issue's UV spheres (2k–500k triangles filling 87% of the
//! image height, Lambert with one directional light, depth test, back-face
//! culling) at 640×480 and 1920×1080, then the lit bunny (Blinn–Phong, two
//! lights) and the showcase (seven instances, texture, blending) at both
//! sizes. euc and the minimal renderer draw the spheres only: they are
//! written for exactly that scene, as their users would write them; for the
//! bunny and the showcase the lavapipe reference is `GpuBackend` itself.
//!
//! The euc pipeline is what a euc user writes for the sphere: the same
//! model-to-clip matrix and world normals, Lambert per fragment from the
//! interpolated normal, 8-bit output (linear, without sRGB encoding, which
//! gives euc the cheaper fragment).
//!
//! Checked before anything is timed, so every renderer draws the same work:
//! euc covers the pixels `SoftBackend` covers (within 1%), and the minimal
//! renderer's and `GpuBackend`'s images match `SoftBackend`'s per pixel
//! (at most 0.1% of the pixels differ by more than 2/255 in a channel).
//!
//! "GpuBackend bare Lambert" draws the sphere through `GpuBackend` with the
//! minimal renderer's shading written as a program
//! (`peers_gpu::bare_lambert`): against the minimal renderer it is the
//! backend's own overhead, against "GpuBackend" the price of the general
//! shading model.
//!
//! Times: `SoftBackend` and `GpuBackend` "+ readback" are
//! `Backend::render_into`, the finished image in the caller's reused
//! `Image` (as euc draws into its reused buffers and the minimal renderer
//! "+ readback" maps a persistent buffer into a reused `Vec`; before
//! 2026-12-16, part 2, they were `Backend::render`, a fresh `Image` per
//! frame). "render" columns submit the frame into a texture and wait for
//! it, with no copy (`GpuBackend::render_to_view`).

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

#[cfg(feature = "gpu")]
/// The share of pixels of `a` and `b` (RGBA8, same size) that differ by
/// more than 2/255 in some channel, and the largest difference.
fn differing(a: &[u8], b: &[u8]) -> (f64, u8) {
    let mut count = 0usize;
    let mut max = 0u8;
    for (p, q) in a.chunks_exact(4).zip(b.chunks_exact(4)) {
        let d = p
            .iter()
            .zip(q)
            .map(|(x, y)| x.abs_diff(*y))
            .max()
            .unwrap_or(0);
        max = max.max(d);
        count += usize::from(d > 2);
    }
    (count as f64 / (a.len() / 4).max(1) as f64, max)
}

#[cfg(feature = "gpu")]
/// Pixels of an `Image` as RGBA8 bytes.
fn rgba(image: &shaders::Image) -> Vec<u8> {
    image.pixels().iter().flat_map(|p| p.to_array()).collect()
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

/// One renderer of the table, in column order.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Peer {
    /// The minimal wgpu renderer, render only.
    Minimal,
    /// The minimal wgpu renderer with readback.
    MinimalReadback,
    /// `GpuBackend::render_to_view`, render only.
    Gpu,
    /// `GpuBackend::render_to_view` of the sphere drawn with the minimal
    /// renderer's shading as a program (`peers_gpu::bare_lambert`).
    GpuBare,
    /// `GpuBackend::render_into`, with readback into a reused `Image`.
    GpuReadback,
    /// euc 0.5, one thread.
    Euc,
    /// `SoftBackend`, 2 threads.
    Soft2,
    /// `SoftBackend`, 1 thread.
    Soft1,
}

const PEERS: [Peer; 8] = [
    Peer::Minimal,
    Peer::MinimalReadback,
    Peer::Gpu,
    Peer::GpuBare,
    Peer::GpuReadback,
    Peer::Euc,
    Peer::Soft2,
    Peer::Soft1,
];

/// One row of the table: a scene and whether the sphere-only peers draw it.
struct Cell {
    label: String,
    scene: Scene,
    sphere: bool,
}

fn cells(quick: bool) -> Vec<Cell> {
    let d = common::distance_for(0.87);
    let mut cells = Vec::new();
    for (w, h) in [(640u32, 480u32), (1920, 1080)] {
        for (label, sectors, stacks) in SPHERES {
            if quick && label != "2k" {
                continue;
            }
            cells.push(Cell {
                label: format!("{w}×{h}, sphere {label}"),
                scene: common::sphere(sectors, stacks, d, w, h),
                sphere: true,
            });
        }
        for name in ["lit_bunny", "showcase"] {
            if quick && (w, name) != (640, "lit_bunny") {
                continue;
            }
            let scene = examples::scenes::scene(name, w, h)
                .expect("a known scene")
                .expect("the scene builds");
            cells.push(Cell {
                label: format!("{w}×{h}, {name}"),
                scene,
                sphere: false,
            });
        }
    }
    cells
}

/// The renderers of one cell, set up and checked against `SoftBackend`.
struct Renderers<'a> {
    cell: &'a Cell,
    soft1: &'a mut SoftBackend,
    soft2: &'a mut SoftBackend,
    euc: Option<Euc>,
    #[cfg(feature = "gpu")]
    gpu: Option<peers_gpu::GpuPeers<'a>>,
    /// Per-pixel agreement of the GPU images with `SoftBackend`'s, for the
    /// table: (share beyond 2/255, max difference) of lavapipe's reference.
    agreement: Option<(f64, u8)>,
    /// The image `SoftBackend` renders into, reused from frame to frame as
    /// euc's buffers and the minimal renderer's readback bytes are.
    image: shaders::Image,
}

impl<'a> Renderers<'a> {
    #[cfg_attr(not(feature = "gpu"), allow(unused_variables))]
    fn new(
        cell: &'a Cell,
        soft1: &'a mut SoftBackend,
        soft2: &'a mut SoftBackend,
        #[cfg(feature = "gpu")] gpu: &'a mut gpu_backend::GpuBackend,
    ) -> Self {
        let scene = &cell.scene;
        let ours = soft1.render(scene).expect("render");
        assert_eq!(
            ours,
            soft2.render(scene).expect("render"),
            "{}: 1 and 2 threads differ",
            cell.label
        );
        let clear = scene.clear_color.to_srgb8().to_array();
        let euc = cell.sphere.then(|| {
            let mut euc = Euc::new(scene);
            euc.render();
            let (a, b) = (euc.covered() as f64, covered(&ours, clear) as f64);
            assert!(
                (a - b).abs() <= 0.01 * b,
                "{}: euc covers {a} pixels, SoftBackend {b}: not the same work",
                cell.label
            );
            euc
        });
        #[cfg(feature = "gpu")]
        {
            let mut peers = peers_gpu::GpuPeers::new(gpu, scene, cell.sphere);
            let ours_image = ours.clone();
            let ours = rgba(&ours);
            let mut agreement = None;
            for (name, image) in peers.images(scene) {
                let (share, max) = differing(&image, &ours);
                assert!(
                    share <= 0.001,
                    "{}: {name} differs from SoftBackend in {:.3}% of the pixels (max {max}/255)",
                    cell.label,
                    100.0 * share
                );
                agreement.get_or_insert((share, max));
            }
            Self {
                cell,
                soft1,
                soft2,
                euc,
                gpu: Some(peers),
                agreement,
                image: ours_image,
            }
        }
        #[cfg(not(feature = "gpu"))]
        Self {
            cell,
            soft1,
            soft2,
            euc,
            agreement: None,
            image: ours,
        }
    }

    /// Times `peer` once (`samples` calls, median), if it draws this cell.
    fn time(&mut self, peer: Peer, samples: usize) -> Option<Duration> {
        let scene = &self.cell.scene;
        match peer {
            Peer::Euc => self.euc.as_mut().map(|e| time(|| e.render(), samples)),
            Peer::Soft1 => Some(time(
                || {
                    self.soft1
                        .render_into(scene, &mut self.image)
                        .expect("render")
                },
                samples,
            )),
            Peer::Soft2 => Some(time(
                || {
                    self.soft2
                        .render_into(scene, &mut self.image)
                        .expect("render")
                },
                samples,
            )),
            #[cfg(feature = "gpu")]
            _ => self.gpu.as_mut().and_then(|g| g.time(peer, scene, samples)),
            #[cfg(not(feature = "gpu"))]
            _ => None,
        }
    }
}

fn ms(d: Option<Duration>) -> String {
    d.map_or("—".into(), |d| format!("{:.2}", d.as_secs_f64() * 1e3))
}

fn ratio(a: Option<Duration>, b: Option<Duration>) -> String {
    match (a, b) {
        (Some(a), Some(b)) => format!("{:.2}", a.as_secs_f64() / b.as_secs_f64()),
        _ => "—".into(),
    }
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
    #[cfg(feature = "gpu")]
    let mut gpu = gpu_backend::GpuBackend::new().expect("a Vulkan adapter (lavapipe)");
    // `PEERS_CELLS=2k` keeps only the cells whose label contains "2k";
    // `PEERS_CELLS=showcase+bunny` those with either (labels have commas).
    let only = std::env::var("PEERS_CELLS").unwrap_or_default();
    let wanted = |label: &str| only.split('+').any(|part| label.contains(part.trim()));
    // `PEERS_ONLY=Soft1,Euc` times only these renderers (names as in
    // `Peer`), e.g. to profile one of them.
    let renderers = std::env::var("PEERS_ONLY").unwrap_or_default();
    let timed = |p: Peer| {
        renderers.is_empty() || renderers.split(',').any(|n| n.trim() == format!("{p:?}"))
    };
    let before = load();
    let mut rows = Vec::new();
    for cell in cells(quick).into_iter().filter(|c| wanted(&c.label)) {
        let mut r = Renderers::new(
            &cell,
            &mut soft1,
            &mut soft2,
            #[cfg(feature = "gpu")]
            &mut gpu,
        );
        let mut t: Vec<Vec<Duration>> = vec![Vec::new(); PEERS.len()];
        for round in 0..rounds {
            // Alternate the order so no renderer always runs first.
            let mut order: Vec<usize> = (0..PEERS.len()).collect();
            if round % 2 == 1 {
                order.reverse();
            }
            for i in order.into_iter().filter(|&i| timed(PEERS[i])) {
                if let Some(d) = r.time(PEERS[i], samples) {
                    t[i].push(d);
                }
            }
        }
        let med: Vec<Option<Duration>> = t
            .iter_mut()
            .map(|v| {
                v.sort();
                v.get(v.len() / 2).copied()
            })
            .collect();
        let at = |p: Peer| med[PEERS.iter().position(|&q| q == p).expect("a peer")];
        // lavapipe's time: the minimal renderer where it draws the cell,
        // else GpuBackend (the bunny and the showcase).
        let lavapipe = at(Peer::Minimal).or(at(Peer::Gpu));
        rows.push(format!(
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            cell.label,
            ms(at(Peer::Minimal)),
            ms(at(Peer::MinimalReadback)),
            ms(at(Peer::Gpu)),
            ms(at(Peer::GpuBare)),
            ms(at(Peer::GpuReadback)),
            ms(at(Peer::Euc)),
            ms(at(Peer::Soft2)),
            ms(at(Peer::Soft1)),
            ratio(at(Peer::Soft2), lavapipe),
            ratio(at(Peer::Soft1), at(Peer::Euc)),
            ratio(at(Peer::Gpu), at(Peer::Minimal)),
            ratio(at(Peer::GpuReadback), at(Peer::MinimalReadback)),
            r.agreement.map_or("—".into(), |(s, m)| format!(
                "{:.3}% (max {m})",
                100.0 * s
            )),
        ));
    }
    println!("peers: {rounds} rounds × {samples} samples per renderer and cell, medians in ms");
    println!("peers: load before {before}, after {}", load());
    println!(
        "| cell | lavapipe minimal wgpu, render | minimal + readback | GpuBackend, render | GpuBackend bare Lambert, render | GpuBackend + readback | euc 1 thread | SoftBackend 2 threads | SoftBackend 1 thread | soft2 / lavapipe | soft1 / euc | GpuBackend / minimal, render | GpuBackend / minimal, readback | lavapipe pixels beyond 2/255 |"
    );
    println!("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    for row in rows {
        println!("{row}");
    }
}
