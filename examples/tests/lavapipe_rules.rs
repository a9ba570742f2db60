//! Coverage and depth exactly as lavapipe computes them, for triangles
//! inside the viewport (issue 10, part 1).
//!
//! Triangles are given in clip space directly (a user program passes the
//! vertex position through, with `w` in `uv.x`), so both backends start
//! from the same bits. Each triangle writes its own ID as a flat colour;
//! the images must be identical: zero pixels covered by another triangle
//! (or by none) on one backend than on the other. The near-coplanar test
//! draws two surfaces about 1e-6 apart in depth and requires the same
//! winner in every pixel.
//!
//! These tests need a Vulkan adapter. Without one they fail with
//! instructions, unless `TYPED3D_SKIP_GPU_TESTS=1` is set, which skips them
//! loudly.

use std::sync::{Arc, Mutex, OnceLock};

use gpu_backend::GpuBackend;
use shaders::program::{FragmentInput, Program};
use shaders::{
    Backend, Camera, FrameUniforms, Image, Instance, InstanceUniforms, Material, Mesh, NoParams,
    Scene, Texture, Vertex,
};
use soft_raster::SoftBackend;
use typed_math::{
    ClipPoint, Color, LinearRgba, Mat4, Point2, Point3, degs, linear_rgba, srgb8_decode,
};

fn gpu() -> Option<&'static Mutex<GpuBackend>> {
    static GPU: OnceLock<Option<Mutex<GpuBackend>>> = OnceLock::new();
    GPU.get_or_init(|| match GpuBackend::new() {
        Ok(b) => Some(Mutex::new(b)),
        Err(e) => {
            if std::env::var("TYPED3D_SKIP_GPU_TESTS").is_ok_and(|v| v == "1") {
                eprintln!("SKIPPING GPU TESTS (TYPED3D_SKIP_GPU_TESTS=1): {e}");
                None
            } else {
                panic!(
                    "{e}\n\nThe lavapipe rules tests need a Vulkan adapter: run `apt-get install mesa-vulkan-drivers` \
                     (lavapipe), or set TYPED3D_SKIP_GPU_TESTS=1 to skip them explicitly."
                )
            }
        }
    })
    .as_ref()
}

shaders::varyings! {
    /// The triangle's ID colour.
    pub struct IdVaryings {
        pub color: Color<LinearRgba>,
    }
}

/// Clip position = the vertex position with `w = uv.x`; colour = the
/// vertex colour.
struct PassThrough;

impl Program for PassThrough {
    type Params = NoParams;
    type Varyings = IdVaryings;
    const NAME: &'static str = "pass_through";
    const TEXTURES: &'static [&'static str] = &[];
    const VERTEX_FN: &'static str = "pass_through_vertex";
    const FRAGMENT_FN: &'static str = "pass_through_fragment";
    const FRAGMENT_TAKES_INPUT: bool = false;
    fn wgsl_functions() -> Vec<&'static str> {
        vec![
            "fn pass_through_vertex(v: Vertex) -> VertexResult {
    var out: IdVaryings;
    out.color = v.color;
    return VertexResult(vec4<f32>(v.position, v.uv.x), out);
}
fn pass_through_fragment(in: IdVaryings) -> vec4<f32> {
    return in.color;
}
",
        ]
    }
    fn wgsl_structs() -> Vec<String> {
        Vec::new()
    }
    fn vertex(
        _: &FrameUniforms,
        _: &InstanceUniforms,
        _: &NoParams,
        v: &Vertex,
    ) -> (ClipPoint, IdVaryings) {
        let p = v.position;
        (
            ClipPoint::new(p.x(), p.y(), p.z(), v.uv.x()),
            IdVaryings { color: v.color },
        )
    }
    fn fragment(
        _: &FrameUniforms,
        _: &InstanceUniforms,
        _: &NoParams,
        _: &[Arc<Texture>],
        v: &IdVaryings,
        _: &FragmentInput,
    ) -> Color<LinearRgba> {
        v.color
    }
}

/// A small deterministic generator, so failures reproduce.
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f32 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 40) as f32 / (1u64 << 24) as f32
    }
    fn range(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * self.next()
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() * n as f32) as usize % n
    }
}

/// IDs use 6 bits per channel (codes that are multiples of 4), so a
/// driver's sRGB encoding a code off could not alias another ID.
fn id_color(id: u32) -> Color<LinearRgba> {
    let code = |shift: u32| srgb8_decode((((id >> shift) & 63) * 4) as u8);
    linear_rgba(code(0), code(6), code(12), 1.0)
}

/// The ID in a pixel (0: background).
fn pixel_id(c: Color<typed_math::Srgba8>) -> u32 {
    let six = |v: u8| (u32::from(v) + 2) / 4;
    six(c.r()) | six(c.g()) << 6 | six(c.b()) << 12
}

/// One triangle in screen pixels (x right, y down) with a depth and a
/// per-vertex `w` (clip = ndc · w).
#[derive(Clone, Copy)]
struct ScreenTri {
    p: [[f32; 2]; 3],
    z: [f32; 3],
    w: [f32; 3],
}

/// A scene of `tris` drawn in order by [`PassThrough`], each with colour
/// `colors[i]`, on a `width × height` target.
fn scene_of(width: u32, height: u32, layers: &[(&[ScreenTri], &[Color<LinearRgba>])]) -> Scene {
    let camera = Camera::look_at(
        Point3::new(0.0, 0.0, 1.0),
        Point3::ORIGIN,
        degs(60.0),
        width,
        height,
    )
    .expect("camera");
    let mut scene = Scene::new(camera);
    scene.clear_color = linear_rgba(0.0, 0.0, 0.0, 1.0);
    let (hw, hh) = (0.5 * width as f32, 0.5 * height as f32);
    for (tris, colors) in layers {
        let mut positions = Vec::new();
        let mut uvs = Vec::new();
        let mut vertex_colors = Vec::new();
        let mut triangles = Vec::new();
        for (t, c) in tris.iter().zip(colors.iter()) {
            let base = positions.len() as u32;
            for k in 0..3 {
                let [x, y] = t.p[k];
                let w = t.w[k];
                // Screen → NDC → clip; both backends then see these bits.
                let nx = x / hw - 1.0;
                let ny = 1.0 - y / hh;
                positions.push(Point3::new(nx * w, ny * w, t.z[k] * w));
                uvs.push(Point2::new(w, 0.0));
                vertex_colors.push(*c);
            }
            triangles.push([base, base + 1, base + 2]);
        }
        let mesh = Mesh::new(positions, triangles)
            .and_then(|m| m.with_uvs(uvs))
            .and_then(|m| m.with_colors(vertex_colors))
            .expect("mesh");
        scene.add(Instance {
            mesh: Arc::new(mesh),
            transform: Mat4::IDENTITY,
            material: Material::custom::<PassThrough>(NoParams),
        });
    }
    scene
}

fn render_both(scene: &Scene) -> Option<(Image, Image)> {
    let gpu = gpu()?;
    let cpu = SoftBackend::new().render(scene).expect("CPU render");
    let gpu = gpu
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .render(scene)
        .expect("GPU render");
    Some((cpu, gpu))
}

/// How a vertex coordinate is placed.
#[derive(Clone, Copy)]
enum Grid {
    /// Any float.
    Free,
    /// A pixel centre, `i + 0.5`.
    Centre,
    /// A multiple of 1/256: on the sub-pixel grid.
    Subpixel,
    /// An odd multiple of 1/512: a rounding tie.
    Tie,
    /// A multiple of 1/8: edges through 4× sample locations.
    Eighth,
}

fn place(v: f32, grid: Grid) -> f32 {
    match grid {
        Grid::Free => v,
        Grid::Centre => v.floor() + 0.5,
        Grid::Subpixel => (v * 256.0).round() / 256.0,
        Grid::Tie => ((v * 256.0).floor() + 0.5) / 256.0,
        Grid::Eighth => (v * 8.0).round() / 8.0,
    }
}

const GRIDS: [Grid; 4] = [Grid::Free, Grid::Centre, Grid::Subpixel, Grid::Tie];

/// Orders the vertices counter-clockwise in NDC (clockwise on screen), so
/// that back-face culling keeps the triangle.
fn front_facing(mut t: ScreenTri) -> ScreenTri {
    let [a, b, c] = t.p;
    let cross = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    if cross > 0.0 {
        t.p.swap(1, 2);
        t.z.swap(1, 2);
        t.w.swap(1, 2);
    }
    t
}

/// Random triangles of every kind for one `width × height` batch:
/// sub-pixel and small ones, slivers, jittered grids (shared edges) and
/// fans, with vertices free, on pixel centres, on the 1/256 grid and on
/// 1/512 ties; `w` is 1 (exact screen positions) or random.
fn batch(rng: &mut Lcg, width: u32, height: u32, count: usize) -> Vec<ScreenTri> {
    let (wf, hf) = (width as f32, height as f32);
    let mut tris = Vec::with_capacity(count + 64);
    while tris.len() < count {
        let grid = GRIDS[rng.below(4)];
        let random_w = rng.next() < 0.3;
        let w = |rng: &mut Lcg| if random_w { rng.range(0.5, 3.0) } else { 1.0 };
        let ws = [w(rng), w(rng), w(rng)];
        let pt = |x: f32, y: f32| {
            [
                place(x.clamp(0.0, wf - 0.01), grid),
                place(y.clamp(0.0, hf - 0.01), grid),
            ]
        };
        match rng.below(4) {
            // Small and sub-pixel triangles.
            0 => {
                let r = [0.3, 0.8, 2.0, 6.0][rng.below(4)];
                let (cx, cy) = (rng.range(1.0, wf - 1.0), rng.range(1.0, hf - 1.0));
                let p = [0, 1, 2].map(|_| {
                    let (x, y) = (cx + rng.range(-r, r), cy + rng.range(-r, r));
                    pt(x, y)
                });
                tris.push(ScreenTri {
                    p,
                    z: [0.0; 3],
                    w: ws,
                });
            }
            // Slivers: two far vertices, the third close to their line.
            1 => {
                let a = pt(rng.range(0.0, wf), rng.range(0.0, hf));
                let b = pt(rng.range(0.0, wf), rng.range(0.0, hf));
                let t = rng.next();
                let off = rng.range(-0.3, 0.3);
                let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
                let len = (dx * dx + dy * dy).sqrt().max(1e-3);
                let c = pt(
                    a[0] + t * dx - dy / len * off,
                    a[1] + t * dy + dx / len * off,
                );
                tris.push(ScreenTri {
                    p: [a, b, c],
                    z: [0.0; 3],
                    w: ws,
                });
            }
            // A jittered grid: every inner edge shared by two triangles.
            2 => {
                let (nx, ny) = (2 + rng.below(5), 2 + rng.below(5));
                let cell = rng.range(0.7, 6.0);
                let (x0, y0) = (
                    rng.range(0.0, (wf - cell * nx as f32).max(0.0)),
                    rng.range(0.0, (hf - cell * ny as f32).max(0.0)),
                );
                let jitter = rng.range(0.0, 0.45) * cell;
                let mut v = Vec::new();
                for j in 0..=ny {
                    for i in 0..=nx {
                        let x = x0 + i as f32 * cell + rng.range(-jitter, jitter);
                        let y = y0 + j as f32 * cell + rng.range(-jitter, jitter);
                        v.push((pt(x, y), w(rng)));
                    }
                }
                let at = |i: usize, j: usize| v[j * (nx + 1) + i];
                for j in 0..ny {
                    for i in 0..nx {
                        let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i, j + 1), at(i + 1, j + 1));
                        for (p, q, r) in [(a, b, d), (a, d, c)] {
                            tris.push(ScreenTri {
                                p: [p.0, q.0, r.0],
                                z: [0.0; 3],
                                w: [p.1, q.1, r.1],
                            });
                        }
                    }
                }
            }
            // A fan around a centre.
            _ => {
                let n = 3 + rng.below(8);
                let r = rng.range(1.0, 12.0);
                let (cx, cy) = (rng.range(r, wf - r), rng.range(r, hf - r));
                let c = (pt(cx, cy), w(rng));
                let phase = rng.next();
                let rim: Vec<_> = (0..n)
                    .map(|k| {
                        let a = (k as f32 + phase) / n as f32 * std::f32::consts::TAU;
                        let rr = r * rng.range(0.5, 1.0);
                        (pt(cx + rr * a.cos(), cy + rr * a.sin()), w(rng))
                    })
                    .collect();
                for k in 0..n {
                    let (p, q) = (rim[k], rim[(k + 1) % n]);
                    tris.push(ScreenTri {
                        p: [c.0, p.0, q.0],
                        z: [0.0; 3],
                        w: [c.1, p.1, q.1],
                    });
                }
            }
        }
    }
    tris.truncate(count);
    // Later triangles are nearer, so each pixel shows the last one
    // covering it; a rotation of the vertex order changes which vertex
    // setup refers to.
    let n = tris.len() as f32;
    tris.iter()
        .enumerate()
        .map(|(i, t)| {
            let mut t = front_facing(*t);
            let z = 0.9 - 0.8 * i as f32 / n;
            t.z = [z; 3];
            let r = i % 3;
            t.p.rotate_left(r);
            t.w.rotate_left(r);
            t
        })
        .collect()
}

#[test]
fn coverage_matches_lavapipe_exactly() {
    if gpu().is_none() {
        return;
    }
    // Sizes with power-of-two halves keep 1/512 ties exact through the
    // viewport; the others exercise its fused multiply-add.
    let sizes = [
        (128, 64),
        (97, 61),
        (160, 120),
        (64, 128),
        (200, 75),
        (256, 96),
    ];
    let mut rng = Lcg(0x1e57_c0de);
    let (mut total_tris, mut covered, mut mismatched) = (0usize, 0usize, 0usize);
    let mut ids_seen = std::collections::HashSet::new();
    for round in 0..2 {
        for &(w, h) in &sizes {
            let tris = batch(&mut rng, w, h, 900);
            let colors: Vec<_> = (0..tris.len()).map(|i| id_color(i as u32 + 1)).collect();
            let scene = scene_of(w, h, &[(&tris, &colors)]);
            let Some((cpu, gpu)) = render_both(&scene) else {
                return;
            };
            total_tris += tris.len();
            let mut here = 0;
            for (i, (a, b)) in cpu.pixels().iter().zip(gpu.pixels()).enumerate() {
                let (ia, ib) = (pixel_id(*a), pixel_id(*b));
                if ia != 0 {
                    covered += 1;
                    ids_seen.insert((round, w, ia));
                }
                if ia != ib {
                    here += 1;
                    if here <= 5 {
                        eprintln!(
                            "{w}×{h} round {round}: pixel ({}, {}) is triangle {ia} on the CPU, {ib} on the GPU",
                            i as u32 % w,
                            i as u32 / w
                        );
                    }
                }
            }
            mismatched += here;
        }
    }
    println!(
        "{total_tris} triangles, {covered} covered pixels, {} visible triangles, {mismatched} mismatched pixels",
        ids_seen.len()
    );
    assert!(total_tris >= 10_000);
    assert!(covered > 20_000, "too little drawn: {covered} pixels");
    assert!(
        ids_seen.len() > 5_000,
        "too few visible triangles: {}",
        ids_seen.len()
    );
    assert_eq!(mismatched, 0, "pixels covered differently from lavapipe");
}

/// Two surfaces (jittered grids, perspective `w`) about 1e-6 apart in depth
/// and crossing each other: the same one wins in every pixel.
#[test]
fn near_coplanar_depth_is_ordered_as_lavapipe_orders_it() {
    near_coplanar(1);
}

/// The same at 4× multisampling, where depth is per sample: black under
/// white, so a pixel's resolved value counts the samples white wins.
#[test]
fn near_coplanar_samples_are_ordered_as_lavapipe_orders_them() {
    near_coplanar(4);
}

/// Resolved codes of 0..=4 covered samples of white on black (9: other).
fn sample_count(c: Color<typed_math::Srgba8>) -> usize {
    [0.0f32, 0.25, 0.5, 0.75, 1.0]
        .iter()
        .position(|&v| typed_math::srgb8_encode(v).abs_diff(c.r()) <= 1)
        .unwrap_or(9)
}

fn near_coplanar(samples: u32) {
    if gpu().is_none() {
        return;
    }
    let (width, height) = (160u32, 120u32);
    let mut rng = Lcg(0xdee9_0001);
    let (mut contested, mut mismatched) = (0usize, 0usize);
    for case in 0..6 {
        let (nx, ny) = (6, 5);
        let mut surfaces: Vec<Vec<ScreenTri>> = Vec::new();
        // Both surfaces share the screen grid but not their depths: the
        // second is the first plus a tilted offset of ±1e-6 that crosses 0.
        let base = [
            rng.range(0.3, 0.6),
            rng.range(-0.002, 0.002),
            rng.range(-0.002, 0.002),
        ];
        let tilt = [
            rng.range(-1e-6, 1e-6),
            rng.range(-2e-8, 2e-8),
            rng.range(-2e-8, 2e-8),
        ];
        let mut v = Vec::new();
        for j in 0..=ny {
            for i in 0..=nx {
                let x = i as f32 * width as f32 / nx as f32 + rng.range(-4.0, 4.0);
                let y = j as f32 * height as f32 / ny as f32 + rng.range(-4.0, 4.0);
                v.push((
                    [x.clamp(0.0, width as f32), y.clamp(0.0, height as f32)],
                    rng.range(0.7, 2.5),
                ));
            }
        }
        for offset in [false, true] {
            let depth = |p: [f32; 2]| {
                let z = base[0] + base[1] * p[0] + base[2] * p[1];
                if offset {
                    z + tilt[0]
                        + tilt[1] * (p[0] - width as f32 / 2.0)
                        + tilt[2] * (p[1] - height as f32 / 2.0)
                } else {
                    z
                }
            };
            let at = |i: usize, j: usize| v[j * (nx + 1) + i];
            let mut tris = Vec::new();
            for j in 0..ny {
                for i in 0..nx {
                    let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i, j + 1), at(i + 1, j + 1));
                    for (p, q, r) in [(a, b, d), (a, d, c)] {
                        let t = front_facing(ScreenTri {
                            p: [p.0, q.0, r.0],
                            z: [depth(p.0), depth(q.0), depth(r.0)],
                            w: [p.1, q.1, r.1],
                        });
                        tris.push(t);
                    }
                }
            }
            surfaces.push(tris);
        }
        let (first, second) = if samples == 1 {
            (id_color(1), id_color(2))
        } else {
            (
                linear_rgba(0.0, 0.0, 0.0, 1.0),
                linear_rgba(1.0, 1.0, 1.0, 1.0),
            )
        };
        let first = vec![first; surfaces[0].len()];
        let second = vec![second; surfaces[1].len()];
        let mut scene = scene_of(
            width,
            height,
            &[(&surfaces[0], &first), (&surfaces[1], &second)],
        );
        scene.samples = samples;
        let Some((cpu, gpu)) = render_both(&scene) else {
            return;
        };
        let mut here = 0;
        let mut wins = [0usize; 3];
        for (a, b) in cpu.pixels().iter().zip(gpu.pixels()) {
            let (ia, ib) = if samples == 1 {
                (pixel_id(*a) as usize, pixel_id(*b) as usize)
            } else {
                // 1: black wins every sample, 2: white wins one or more;
                // another count on the GPU is a mismatch.
                let (na, nb) = (sample_count(*a), sample_count(*b));
                let ia = 1 + usize::from(na > 0);
                (ia, if na == nb { ia } else { 0 })
            };
            wins[ia.min(2)] += 1;
            here += usize::from(ia != ib);
        }
        println!(
            "case {case}: first surface wins {} pixels, second {}, {here} ordered differently",
            wins[1], wins[2]
        );
        // Both surfaces must win somewhere, or the test orders nothing.
        assert!(wins[1] > 100 && wins[2] > 100, "case {case}: {wins:?}");
        contested += wins[1].min(wins[2]);
        mismatched += here;
    }
    println!("{mismatched} pixels ordered differently ({contested} contested)");
    assert_eq!(
        mismatched, 0,
        "near-coplanar pixels ordered differently from lavapipe"
    );
}

/// 4× multisampling: one small triangle per 8 × 8 cell, white on black,
/// so a pixel's resolved value counts its covered samples.
#[test]
fn multisample_coverage_matches_lavapipe() {
    if gpu().is_none() {
        return;
    }
    let mut rng = Lcg(0x5a3b_1e50);
    let (mut samples_total, mut mismatched) = (0usize, 0usize);
    for &(w, h) in &[(128u32, 64u32), (97, 61), (160, 120)] {
        let mut tris = Vec::new();
        for cy in 0..h / 8 {
            for cx in 0..w / 8 {
                let grid = [
                    Grid::Free,
                    Grid::Centre,
                    Grid::Subpixel,
                    Grid::Tie,
                    Grid::Eighth,
                ][rng.below(5)];
                let (x0, y0) = (cx as f32 * 8.0 + 1.0, cy as f32 * 8.0 + 1.0);
                let p = [0, 1, 2].map(|_| {
                    [
                        place(x0 + rng.range(0.0, 6.0), grid),
                        place(y0 + rng.range(0.0, 6.0), grid),
                    ]
                });
                tris.push(front_facing(ScreenTri {
                    p,
                    z: [0.5; 3],
                    w: [1.0; 3],
                }));
            }
        }
        let white = vec![linear_rgba(1.0, 1.0, 1.0, 1.0); tris.len()];
        let mut scene = scene_of(w, h, &[(&tris, &white)]);
        scene.samples = 4;
        let Some((cpu, gpu)) = render_both(&scene) else {
            return;
        };
        let count = sample_count;
        for (i, (a, b)) in cpu.pixels().iter().zip(gpu.pixels()).enumerate() {
            let (na, nb) = (count(*a), count(*b));
            samples_total += na;
            if na != nb {
                mismatched += 1;
                let (x, y) = (i as u32 % w, i as u32 / w);
                let t = &tris[((y / 8) * (w / 8) + x / 8) as usize];
                eprintln!(
                    "{w}×{h} ({x}, {y}): {na} samples on the CPU, {nb} on the GPU; triangle {:?}",
                    t.p
                );
            }
        }
    }
    println!("{samples_total} covered samples, {mismatched} pixels with another sample count");
    assert_eq!(mismatched, 0);
}
