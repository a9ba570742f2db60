//! Zero-cost check: every kernel is written twice, once with typed-math and
//! once with plain glam, doing exactly the same arithmetic (and the same
//! checks), and the two are benchmarked side by side in one criterion group.
//! The typed/glam time ratio should be 1.00.
//!
//! Run with
//!
//! ```text
//! cargo bench -p typed-math --bench zero_cost -- --warm-up-time 1 --measurement-time 3
//! ```
//!
//! Criterion measures the two variants one after the other. On a shared,
//! noisy machine that ordering alone can skew a ratio by a few percent, so
//! setting `ZERO_COST_INTERLEAVED=<rounds>` additionally runs every kernel
//! interleaved (typed, glam, typed, glam, ...) for that many rounds and
//! prints the ratio of the medians and of the minima.
//!
//! Honesty rules for the glam baselines:
//!
//! * Both variants read the *same* input buffer and write the *same* reused
//!   output buffer (the typed one views the glam `Vec`s through the
//!   zero-copy `slice_from_glam`/`slice_from_glam_mut` casts), so allocation,
//!   alignment and cache behaviour are identical.
//! * Wherever typed-math checks something and returns an `Option`, the glam
//!   baseline performs the very same check (documented at each kernel), so
//!   the comparison is of equal work, not "typed + checks" vs "glam without".
//! * Every kernel is an `#[inline(never)]` function so that its machine code
//!   can be compared with `objdump -d` on the bench binary.

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group};
use glam::{Quat, Vec3 as GVec3};
use typed_math::prelude::*;

/// Number of points / normals per kernel (a) and (b).
const N: usize = 1 << 20;
/// Length of the transform chains in kernel (c).
const CHAIN: usize = 1000;
/// Every `NAN_EVERY`-th input point is NaN, so the perspective divide's
/// finiteness check rejects it (in both variants).
const NAN_EVERY: usize = 1024;
/// What a rejected (non-finite after the divide) point is written as.
const CULLED: GVec3 = GVec3::new(-1.0, -1.0, -1.0);

// ---------------------------------------------------------------------------
// Deterministic input data (no RNG dependency).

struct Lcg(u64);

impl Lcg {
    fn next_f32(&mut self) -> f32 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        // 24 random bits -> [0, 1).
        (self.0 >> 40) as f32 / (1u64 << 24) as f32
    }
    /// Uniform in [-1, 1).
    fn signed(&mut self) -> f32 {
        2.0 * self.next_f32() - 1.0
    }
    fn vec3(&mut self) -> GVec3 {
        GVec3::new(self.signed(), self.signed(), self.signed())
    }
}

fn input_points(rng: &mut Lcg) -> Vec<GVec3> {
    (0..N)
        .map(|i| {
            if i % NAN_EVERY == NAN_EVERY - 1 {
                GVec3::splat(f32::NAN)
            } else {
                rng.vec3()
            }
        })
        .collect()
}

fn input_normals(rng: &mut Lcg) -> Vec<GVec3> {
    (0..N).map(|_| rng.vec3()).collect()
}

// ---------------------------------------------------------------------------
// (a) model -> clip -> NDC -> screen.

/// Typed: `mvp * p` is `m * p.extend(1.0)` (a `ClipPoint`);
/// `perspective_divide` divides by w and returns `None` unless the result is
/// finite; the viewport is an affine `transform_point3`.
#[inline(never)]
fn project_typed(
    mvp: &Mat4<Model, Clip>,
    viewport: &Mat4<Ndc, Screen>,
    src: &[Point3<Model>],
    dst: &mut [Point3<Screen>],
) {
    let culled = Point3::from_glam(CULLED);
    for (out, &p) in dst.iter_mut().zip(src) {
        *out = match (*mvp * p).perspective_divide() {
            Some(ndc) => *viewport * ndc,
            None => culled,
        };
    }
}

/// Glam: the same arithmetic, including the checks that
/// `ClipPoint::perspective_divide` performs (`xyz / w`, then `w > 0` and
/// `is_finite`),
/// so that both variants reject the same points and do the same work.
#[inline(never)]
fn project_glam(mvp: &glam::Mat4, viewport: &glam::Mat4, src: &[GVec3], dst: &mut [GVec3]) {
    for (out, &p) in dst.iter_mut().zip(src) {
        let clip = *mvp * p.extend(1.0);
        let ndc = clip.truncate() / clip.w;
        *out = if clip.w > 0.0 && ndc.is_finite() {
            viewport.transform_point3(ndc)
        } else {
            CULLED
        };
    }
}

// ---------------------------------------------------------------------------
// (b) normals through the normal matrix, normalized.

/// Typed: `NormalMatrix * n` is a `Mat3 * Vec3`; `Normal3::normalize` is
/// `try_normalize` (returns `None` for zero or non-finite results).
#[inline(never)]
fn normals_typed(
    nm: &NormalMatrix<Model, World>,
    src: &[Normal3<Model>],
    dst: &mut [Normal3<World>],
) {
    for (out, &n) in dst.iter_mut().zip(src) {
        *out = (*nm * n)
            .normalize()
            .map_or(<Normal3<World> as Linear>::ZERO, Dir3::to_normal);
    }
}

/// Glam: the same product and the same checked `try_normalize` (a plain
/// `normalize` would skip the zero/non-finite check the typed API makes).
#[inline(never)]
fn normals_glam(nm: &glam::Mat3, src: &[GVec3], dst: &mut [GVec3]) {
    for (out, &n) in dst.iter_mut().zip(src) {
        *out = (*nm * n).try_normalize().unwrap_or(GVec3::ZERO);
    }
}

// ---------------------------------------------------------------------------
// (c) long chains of transforms.

/// Typed: `acc.then(m)` is `m * acc`.
#[inline(never)]
fn mat_chain_typed(mats: &[Mat4<Model, Model>]) -> Mat4<Model, Model> {
    mats.iter().fold(Mat4::IDENTITY, |acc, &m| acc.then(m))
}

#[inline(never)]
fn mat_chain_glam(mats: &[glam::Mat4]) -> glam::Mat4 {
    mats.iter().fold(glam::Mat4::IDENTITY, |acc, &m| m * acc)
}

/// The glam spelling of a rigid motion: a unit quaternion and a translation.
#[derive(Clone, Copy)]
struct GlamRigid {
    rotation: Quat,
    translation: GVec3,
}

/// Typed: `Rigid::then` renormalizes the composed quaternion (so long chains
/// do not drift off the unit sphere).
#[inline(never)]
fn rigid_chain_typed(motions: &[Rigid<Model, Model>]) -> Rigid<Model, Model> {
    motions
        .iter()
        .fold(Rigid::IDENTITY, |acc, &next| acc.then(next))
}

/// Glam: the same composition, including the renormalization that
/// `Rigid::then` performs.
#[inline(never)]
fn rigid_chain_glam(motions: &[GlamRigid]) -> GlamRigid {
    motions.iter().fold(
        GlamRigid {
            rotation: Quat::IDENTITY,
            translation: GVec3::ZERO,
        },
        |acc, next| GlamRigid {
            rotation: (next.rotation * acc.rotation).normalize(),
            translation: next.rotation * acc.translation + next.translation,
        },
    )
}

// (e) Ray–triangle: Möller–Trumbore over 256k (ray, triangle) pairs, about
// half of them hits. The glam twin does the textbook version with the same
// culling, parallel test, range checks and unit normal; the typed one is
// `Ray::intersect_triangle`, which also rescales each triangle so that it
// hits at any scale (issue 11's numerics) — the ratio is that price.

/// Number of (ray, triangle) pairs in kernel (e).
const TRIANGLES: usize = 1 << 18;

fn input_triangles(rng: &mut Lcg) -> (Vec<[GVec3; 3]>, Vec<(GVec3, GVec3)>) {
    let mut triangles = Vec::with_capacity(TRIANGLES);
    let mut rays = Vec::with_capacity(TRIANGLES);
    for _ in 0..TRIANGLES {
        let a = rng.vec3();
        let tri = [a, a + 0.5 * rng.vec3(), a + 0.5 * rng.vec3()];
        // Aim at a point near the triangle's centroid, from outside.
        let target = (tri[0] + tri[1] + tri[2]) / 3.0 + 0.2 * rng.vec3();
        let origin = 4.0 * rng.vec3() + GVec3::new(0.0, 0.0, 6.0);
        triangles.push(tri);
        rays.push((origin, (target - origin).normalize()));
    }
    (triangles, rays)
}

#[inline(never)]
fn ray_triangle_typed(rays: &[Ray<World>], triangles: &[Triangle<World>], out: &mut [GVec3]) {
    for ((ray, tri), o) in rays.iter().zip(triangles).zip(out.iter_mut()) {
        *o = match ray.intersect_triangle(tri, Culling::DoubleSided) {
            Some(h) => GVec3::new(h.hit.t, h.u, h.v),
            None => CULLED,
        };
    }
}

#[inline(never)]
fn ray_triangle_glam(rays: &[(GVec3, GVec3)], triangles: &[[GVec3; 3]], out: &mut [GVec3]) {
    for ((&(origin, d), tri), o) in rays.iter().zip(triangles).zip(out.iter_mut()) {
        *o = (|| {
            let (e1, e2) = (tri[1] - tri[0], tri[2] - tri[0]);
            let n = e1.cross(e2);
            let p = d.cross(e2);
            let det = e1.dot(p);
            if det.abs() <= 1e-7 * n.length() {
                return None;
            }
            let inv = 1.0 / det;
            let s = origin - tri[0];
            let u = s.dot(p) * inv;
            if !(0.0..=1.0).contains(&u) {
                return None;
            }
            let q = s.cross(e1);
            let v = d.dot(q) * inv;
            if !(v >= 0.0 && u + v <= 1.0) {
                return None;
            }
            let t = e2.dot(q) * inv;
            if !(t >= 0.0 && t.is_finite()) {
                return None;
            }
            // The hit's unit normal, as the typed version computes it.
            let _normal = n.try_normalize()?;
            Some(GVec3::new(t, u, v))
        })()
        .unwrap_or(CULLED);
    }
}

// (f) A rotation applied to 1M unit directions. The typed `Rotation * Dir3`
// renormalizes (one multiply-add per lane), so that a direction rotated a
// million times stays unit; the glam twin is `Quat * Vec3`. The ratio is
// that price.

#[inline(never)]
fn rotate_dir_typed(r: &Rotation<Model>, src: &[GVec3], dst: &mut [GVec3]) {
    for (d, o) in src.iter().zip(dst.iter_mut()) {
        *o = (*r * Dir3::<Model>::new_unchecked(Vec3::from_glam(*d))).to_glam();
    }
}

#[inline(never)]
fn rotate_dir_glam(q: &Quat, src: &[GVec3], dst: &mut [GVec3]) {
    for (d, o) in src.iter().zip(dst.iter_mut()) {
        *o = *q * *d;
    }
}

// ---------------------------------------------------------------------------
// Fixtures shared by the criterion groups and the interleaved pass.

struct Fixtures {
    mvp: Mat4<Model, Clip>,
    viewport: Mat4<Ndc, Screen>,
    normal_matrix: NormalMatrix<Model, World>,
    points: Vec<GVec3>,
    normals: Vec<GVec3>,
    out: Vec<GVec3>,
    mats: Vec<glam::Mat4>,
    motions: Vec<GlamRigid>,
    triangles: Vec<[GVec3; 3]>,
    rays: Vec<(GVec3, GVec3)>,
    typed_triangles: Vec<Triangle<World>>,
    typed_rays: Vec<Ray<World>>,
    rotation: Quat,
    dirs: Vec<GVec3>,
}

impl Fixtures {
    fn new() -> Self {
        let mut rng = Lcg(0x5eed_1234_abcd_0001);
        let model: Mat4<Model, World> = Mat4::scale(2.0, 0.5, 1.5)
            .then_rotate_y(degs(30.0))
            .then_rotate_x(degs(-10.0))
            .then_translate(Vec3::new(0.3, -0.2, 0.1));
        let view = Mat4::look_at(Point3::new(0.0, 1.0, 6.0), Point3::ORIGIN, Vec3::Y).unwrap();
        let proj = Mat4::perspective(degs(60.0), 16.0 / 9.0, 0.1, 100.0).unwrap();
        let mats = (0..CHAIN)
            .map(|_| {
                let axis = rng.vec3().normalize_or(GVec3::Y);
                glam::Mat4::from_rotation_translation(
                    Quat::from_axis_angle(axis, rng.signed()),
                    0.01 * rng.vec3(),
                )
            })
            .collect();
        let motions = (0..CHAIN)
            .map(|_| {
                let axis = rng.vec3().normalize_or(GVec3::Y);
                // Through the typed constructor (which renormalizes), so that
                // both variants start from bit-identical quaternions.
                let rotation =
                    Rotation::<Model>::from_glam(Quat::from_axis_angle(axis, rng.signed()))
                        .unwrap();
                GlamRigid {
                    rotation: rotation.to_glam(),
                    translation: 0.01 * rng.vec3(),
                }
            })
            .collect();
        let (triangles, rays) = input_triangles(&mut rng);
        let typed_triangles = triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(Point3::from_glam);
                Triangle::new(a, b, c)
            })
            .collect();
        let typed_rays = rays
            .iter()
            .map(|&(o, d)| Ray::new(Point3::from_glam(o), Dir3::new(Vec3::from_glam(d)).unwrap()))
            .collect();
        // Unit directions, exactly as `Dir3` stores them.
        let dirs = input_normals(&mut rng)
            .iter()
            .map(|&n| {
                Dir3::<Model>::new(Vec3::from_glam(n))
                    .unwrap_or(Dir3::Y)
                    .to_glam()
            })
            .collect();
        let rotation = Rotation::<Model>::from_glam(Quat::from_axis_angle(
            GVec3::new(0.3, 0.8, -0.5).normalize(),
            0.7,
        ))
        .unwrap()
        .to_glam();
        Fixtures {
            triangles,
            rays,
            typed_triangles,
            typed_rays,
            rotation,
            dirs,
            mvp: model.then(view).then(proj),
            viewport: Mat4::viewport(1920.0, 1080.0),
            normal_matrix: model.normal_matrix().unwrap(),
            points: input_points(&mut rng),
            normals: input_normals(&mut rng),
            out: vec![GVec3::ZERO; N],
            mats,
            motions,
        }
    }

    fn typed_mats(&self) -> &[Mat4<Model, Model>] {
        Mat4::slice_from_glam(&self.mats)
    }

    fn typed_motions(&self) -> Vec<Rigid<Model, Model>> {
        self.motions
            .iter()
            .map(|m| {
                Rigid::new(
                    Rotation::from_glam(m.rotation).unwrap(),
                    Vec3::from_glam(m.translation),
                )
            })
            .collect()
    }
}

/// Runs one kernel variant once: the bodies criterion times.
#[derive(Clone, Copy, Debug)]
enum Kernel {
    Project,
    Normals,
    MatChain,
    RigidChain,
    RayTriangle,
    RotateDir,
}

impl Kernel {
    const ALL: [Kernel; 6] = [
        Kernel::Project,
        Kernel::Normals,
        Kernel::MatChain,
        Kernel::RigidChain,
        Kernel::RayTriangle,
        Kernel::RotateDir,
    ];

    fn group(self) -> &'static str {
        match self {
            Kernel::Project => "project_mvp_divide_viewport_1M",
            Kernel::Normals => "normal_matrix_normalize_1M",
            Kernel::MatChain => "mat4_then_chain_1000",
            Kernel::RigidChain => "rigid_then_chain_1000",
            Kernel::RayTriangle => "ray_triangle_256k",
            Kernel::RotateDir => "rotation_times_dir3_1M",
        }
    }

    fn elements(self) -> u64 {
        match self {
            Kernel::Project | Kernel::Normals | Kernel::RotateDir => N as u64,
            Kernel::MatChain | Kernel::RigidChain => CHAIN as u64,
            Kernel::RayTriangle => TRIANGLES as u64,
        }
    }

    fn run(self, typed: bool, fx: &mut Fixtures, motions: &[Rigid<Model, Model>]) {
        // The glam matrices are the typed ones with the frames forgotten,
        // so both variants use bit-identical operands.
        match (self, typed) {
            (Kernel::Project, true) => project_typed(
                black_box(&fx.mvp),
                black_box(&fx.viewport),
                Point3::slice_from_glam(black_box(&fx.points)),
                Point3::slice_from_glam_mut(&mut fx.out),
            ),
            (Kernel::Project, false) => project_glam(
                black_box(&fx.mvp.to_glam()),
                black_box(&fx.viewport.to_glam()),
                black_box(&fx.points),
                &mut fx.out,
            ),
            (Kernel::Normals, true) => normals_typed(
                black_box(&fx.normal_matrix),
                Normal3::slice_from_glam(black_box(&fx.normals)),
                Normal3::slice_from_glam_mut(&mut fx.out),
            ),
            (Kernel::Normals, false) => normals_glam(
                black_box(&fx.normal_matrix.to_glam()),
                black_box(&fx.normals),
                &mut fx.out,
            ),
            (Kernel::MatChain, true) => {
                black_box(mat_chain_typed(black_box(fx.typed_mats())));
            }
            (Kernel::MatChain, false) => {
                black_box(mat_chain_glam(black_box(&fx.mats)));
            }
            (Kernel::RigidChain, true) => {
                black_box(rigid_chain_typed(black_box(motions)));
            }
            (Kernel::RigidChain, false) => {
                black_box(rigid_chain_glam(black_box(&fx.motions)));
            }
            (Kernel::RayTriangle, true) => ray_triangle_typed(
                black_box(&fx.typed_rays),
                black_box(&fx.typed_triangles),
                &mut fx.out,
            ),
            (Kernel::RayTriangle, false) => {
                ray_triangle_glam(black_box(&fx.rays), black_box(&fx.triangles), &mut fx.out)
            }
            (Kernel::RotateDir, true) => rotate_dir_typed(
                black_box(&Rotation::from_glam(fx.rotation).unwrap()),
                // `Dir3` has no zero-copy view of glam (a raw `Vec3` is no
                // direction): the kernel wraps each unit input with
                // `new_unchecked`, which is free in release builds.
                black_box(&fx.dirs),
                &mut fx.out,
            ),
            (Kernel::RotateDir, false) => {
                rotate_dir_glam(black_box(&fx.rotation), black_box(&fx.dirs), &mut fx.out)
            }
        }
        black_box(&mut fx.out);
    }
}

/// Sanity check outside the timing: both variants compute the same bits.
fn check_equal_results(fx: &mut Fixtures, motions: &[Rigid<Model, Model>]) {
    for kernel in [Kernel::Project, Kernel::Normals] {
        kernel.run(true, fx, motions);
        let typed = fx.out.clone();
        kernel.run(false, fx, motions);
        let same = typed
            .iter()
            .zip(&fx.out)
            .all(|(a, b)| a.to_array().map(f32::to_bits) == b.to_array().map(f32::to_bits));
        assert!(same, "{kernel:?}: typed and glam results differ");
    }
    // Ray–triangle: the typed version rescales the triangle for robustness
    // at any size, so the hits agree to rounding, not bit for bit.
    for kernel in [Kernel::RayTriangle, Kernel::RotateDir] {
        kernel.run(true, fx, motions);
        let typed = fx.out.clone();
        kernel.run(false, fx, motions);
        let close = typed
            .iter()
            .zip(&fx.out)
            .all(|(a, b)| a.abs_diff_eq(*b, 1e-4 * a.abs().max_element().max(1.0)));
        assert!(close, "{kernel:?}: typed and glam results differ");
    }
    let typed = mat_chain_typed(fx.typed_mats()).to_glam();
    assert_eq!(typed, mat_chain_glam(&fx.mats), "Mat4 chains differ");
    let typed = rigid_chain_typed(motions).to_mat4().to_glam();
    let g = rigid_chain_glam(&fx.motions);
    let glam = glam::Mat4::from_rotation_translation(g.rotation, g.translation);
    assert_eq!(typed, glam, "Rigid chains differ");
}

fn zero_cost(c: &mut Criterion) {
    let mut fx = Fixtures::new();
    let motions = fx.typed_motions();
    check_equal_results(&mut fx, &motions);
    for kernel in Kernel::ALL {
        let mut group = c.benchmark_group(kernel.group());
        group.throughput(Throughput::Elements(kernel.elements()));
        for (name, typed) in [("typed", true), ("glam", false)] {
            group.bench_function(BenchmarkId::from_parameter(name), |b| {
                b.iter(|| kernel.run(typed, &mut fx, &motions))
            });
        }
        group.finish();
    }
}

/// Times every kernel interleaved (typed, glam, typed, glam, ...), which is
/// far less sensitive to a noisy neighbour than two consecutive criterion
/// measurements, and prints typed/glam ratios of the medians and minima.
fn interleaved(rounds: usize) {
    let mut fx = Fixtures::new();
    let motions = fx.typed_motions();
    check_equal_results(&mut fx, &motions);
    println!("\ninterleaved typed/glam, {rounds} rounds per kernel");
    println!(
        "{:<34} {:>12} {:>12} {:>8} {:>8}",
        "kernel", "typed med", "glam med", "med", "min"
    );
    for kernel in Kernel::ALL {
        // Batch the short kernels so one sample is ~1 ms.
        let reps = match kernel {
            Kernel::Project | Kernel::Normals | Kernel::RayTriangle | Kernel::RotateDir => 1,
            Kernel::MatChain | Kernel::RigidChain => 100,
        };
        let time = |typed: bool, fx: &mut Fixtures| {
            let t = Instant::now();
            for _ in 0..reps {
                kernel.run(typed, fx, &motions);
            }
            t.elapsed() / reps
        };
        // Warm up both.
        for _ in 0..3 {
            time(true, &mut fx);
            time(false, &mut fx);
        }
        let (mut t, mut g) = (Vec::new(), Vec::new());
        for round in 0..rounds {
            // Alternate which variant goes first in each round.
            if round % 2 == 0 {
                t.push(time(true, &mut fx));
                g.push(time(false, &mut fx));
            } else {
                g.push(time(false, &mut fx));
                t.push(time(true, &mut fx));
            }
        }
        t.sort();
        g.sort();
        let ratio = |a: Duration, b: Duration| a.as_secs_f64() / b.as_secs_f64();
        let (tm, gm) = (t[t.len() / 2], g[g.len() / 2]);
        println!(
            "{:<34} {:>12.3?} {:>12.3?} {:>8.3} {:>8.3}",
            kernel.group(),
            tm,
            gm,
            ratio(tm, gm),
            ratio(t[0], g[0]),
        );
    }
}

criterion_group!(benches, zero_cost);

fn main() {
    let rounds = std::env::var("ZERO_COST_INTERLEAVED")
        .ok()
        .and_then(|s| s.parse::<usize>().ok());
    // `ZERO_COST_INTERLEAVED` alone skips criterion; add
    // `ZERO_COST_CRITERION=1` to run both.
    if rounds.is_none() || std::env::var_os("ZERO_COST_CRITERION").is_some() {
        benches();
        Criterion::default().configure_from_args().final_summary();
    }
    if let Some(rounds) = rounds {
        interleaved(rounds.max(1));
    }
}
