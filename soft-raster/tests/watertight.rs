//! Watertightness: meshes sharing edges cover every pixel centre of their
//! union exactly once — none missed, none twice — whatever the vertex
//! positions, per-vertex w, thread count, and when edges run exactly
//! through pixel centres.

mod common;

use common::*;
use typed_math::ClipPoint;

const W: u32 = 160;
const H: u32 = 120;

/// A `nx × ny` grid of quads (two triangles each) over `[x0, x1] × [y0, y1]`
/// with interior vertices jittered by up to `jitter` of a cell, each quad
/// split along an alternating diagonal. Positions are on the sub-pixel grid.
fn grid(
    nx: usize,
    ny: usize,
    (x0, y0, x1, y1): (f32, f32, f32, f32),
    jitter: f32,
    rng: &mut Rng,
) -> (Vec<(f32, f32)>, Vec<u32>) {
    let (cw, ch) = ((x1 - x0) / nx as f32, (y1 - y0) / ny as f32);
    let mut pos = Vec::new();
    for j in 0..=ny {
        for i in 0..=nx {
            let mut x = x0 + i as f32 * cw;
            let mut y = y0 + j as f32 * ch;
            if i > 0 && i < nx {
                x += rng.range(-jitter, jitter) * cw;
            }
            if j > 0 && j < ny {
                y += rng.range(-jitter, jitter) * ch;
            }
            pos.push((quantize(x), quantize(y)));
        }
    }
    let mut idx = Vec::new();
    let v = |i: usize, j: usize| (j * (nx + 1) + i) as u32;
    for j in 0..ny {
        for i in 0..nx {
            let (a, b, c, d) = (v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1));
            if (i + j) % 2 == 0 {
                idx.extend_from_slice(&[a, b, c, a, c, d]);
            } else {
                idx.extend_from_slice(&[a, b, d, b, c, d]);
            }
        }
    }
    (pos, idx)
}

fn screen_tris(pos: &[(f32, f32)], idx: &[u32]) -> Vec<[(f32, f32); 3]> {
    idx.chunks_exact(3)
        .map(|t| [pos[t[0] as usize], pos[t[1] as usize], pos[t[2] as usize]])
        .collect()
}

/// Clip positions with a random w per vertex (the divide must land back
/// on the same sub-pixel position).
fn to_clip(pos: &[(f32, f32)], rng: &mut Rng) -> Vec<ClipPoint> {
    pos.iter()
        .map(|&(x, y)| screen_to_clip(x, y, 0.5, rng.range(0.25, 8.0), W, H))
        .collect()
}

fn check(pos: &[(f32, f32)], idx: &[u32], clip: &[ClipPoint], min_covered: usize) {
    let reference = reference(W, H, &screen_tris(pos, idx));
    for threads in [1, 3] {
        let (cov, stats) = coverage(W, H, clip, idx, threads);
        assert_partition(&stats);
        assert_eq!(stats.triangles_submitted, idx.len() as u64 / 3);
        let covered = check_coverage(W, &cov, &reference);
        assert!(covered >= min_covered, "only {covered} pixels covered");
        assert_eq!(stats.fragments_written, covered as u64);
    }
}

#[test]
fn jittered_grid_covers_each_pixel_once() {
    let mut rng = Rng::new(1);
    for _ in 0..4 {
        let (pos, idx) = grid(17, 13, (3.37, 2.71, 151.81, 117.29), 0.3, &mut rng);
        assert_eq!(idx.len(), 17 * 13 * 6);
        let clip = to_clip(&pos, &mut rng);
        // (151.81 - 3.37) × (117.29 - 2.71) ≈ 17 000 pixel centres.
        check(&pos, &idx, &clip, 16_500);
    }
}

#[test]
fn grid_partly_off_screen_covers_each_visible_pixel_once() {
    let mut rng = Rng::new(2);
    let (pos, idx) = grid(9, 7, (-41.3, -23.9, 201.7, 150.2), 0.45, &mut rng);
    let clip = to_clip(&pos, &mut rng);
    check(&pos, &idx, &clip, (W * H) as usize);
}

#[test]
fn fan_of_64_triangles_around_an_off_centre_point() {
    let mut rng = Rng::new(3);
    let centre = (quantize(61.37), quantize(47.91));
    let mut pos = vec![centre];
    for k in 0..64 {
        let a = k as f32 / 64.0 * std::f32::consts::TAU;
        let r = rng.range(25.0, 75.0);
        pos.push((
            quantize(centre.0 + r * a.cos()),
            quantize(centre.1 + r * a.sin()),
        ));
    }
    let mut idx = Vec::new();
    for k in 0..64u32 {
        idx.extend_from_slice(&[0, 1 + k, 1 + (k + 1) % 64]);
    }
    let clip = to_clip(&pos, &mut rng);
    check(&pos, &idx, &clip, 5_000);
}

#[test]
fn shared_edges_through_pixel_centres() {
    // Vertices on pixel centres, 4-pixel cells with diagonals of slope ±1:
    // many pixel centres lie exactly on shared edges and on the outline.
    let (x0, y0, n) = (2.5f32, 3.5f32, 4.0f32);
    let (nx, ny) = (12usize, 9usize);
    let mut rng = Rng::new(4);
    let (pos, idx) = grid(
        nx,
        ny,
        (x0, y0, x0 + n * nx as f32, y0 + n * ny as f32),
        0.0,
        &mut rng,
    );
    let clip = to_clip(&pos, &mut rng);
    let (cov, stats) = coverage(W, H, &clip, &idx, 2);
    assert_partition(&stats);
    assert_eq!(stats.triangles_rasterized, (nx * ny * 2) as u64);
    // Top-left rule on the outline: the left column (x = 2.5) and top row
    // (y = 3.5) are in, the right column (x = 50.5) and bottom row (y = 39.5)
    // are out; everything between exactly once.
    for y in 0..H {
        for x in 0..W {
            let inside = (2..50).contains(&x) && (3..39).contains(&y);
            let c = cov[(y * W + x) as usize];
            assert_eq!(c, if inside { 1.0 } else { 0.0 }, "pixel ({x}, {y})");
        }
    }
    let reference = reference(W, H, &screen_tris(&pos, &idx));
    check_coverage(W, &cov, &reference);
}

/// A perspective projection (fov 90° vertically, aspect W/H, depth [0, 1]
/// between `NEAR` and `FAR`) of a view-space point.
pub fn project(x: f32, y: f32, z: f32) -> ClipPoint {
    const NEAR: f32 = 0.1;
    const FAR: f32 = 100.0;
    let aspect = W as f32 / H as f32;
    let a = FAR / (NEAR - FAR);
    ClipPoint::new(x / aspect, y, a * z + a * NEAR, -z)
}

#[test]
fn floor_grid_crossing_the_near_plane_stays_watertight() {
    // A floor at y = -1 running from 30 units ahead to 5 units behind the
    // camera: the rows that straddle the camera are clipped against the
    // near and w planes, and their shared edges must still meet exactly.
    let mut rng = Rng::new(5);
    let (nx, nz) = (10usize, 9usize);
    let (x0, x1, z0, z1) = (-20.0f32, 20.0f32, -30.0f32, 5.0f32);
    let mut pos = Vec::new();
    for j in 0..=nz {
        for i in 0..=nx {
            let mut x = x0 + (x1 - x0) * i as f32 / nx as f32;
            let mut z = z0 + (z1 - z0) * j as f32 / nz as f32;
            if i > 0 && i < nx {
                x += rng.range(-0.2, 0.2) * (x1 - x0) / nx as f32;
            }
            if j > 0 && j < nz {
                z += rng.range(-0.2, 0.2) * (z1 - z0) / nz as f32;
            }
            pos.push(project(x, -1.0, z));
        }
    }
    let mut idx = Vec::new();
    let v = |i: usize, j: usize| (j * (nx + 1) + i) as u32;
    for j in 0..nz {
        for i in 0..nx {
            let (a, b, c, d) = (v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1));
            idx.extend_from_slice(&[a, b, c, a, c, d]);
        }
    }
    let (cov, stats) = coverage(W, H, &pos, &idx, 2);
    assert_partition(&stats);
    assert!(stats.triangles_clipped > 0, "{stats:?}");
    let aspect = W as f32 / H as f32;
    let mut checked = 0;
    for py in 0..H {
        for px in 0..W {
            let c = cov[(py * W + px) as usize];
            assert!(c == 0.0 || c == 1.0, "pixel ({px}, {py}) covered {c} times");
            let nx = 2.0 * (px as f32 + 0.5) / W as f32 - 1.0;
            let ny = 1.0 - 2.0 * (py as f32 + 0.5) / H as f32;
            if ny >= 0.0 {
                assert_eq!(c, 0.0, "pixel ({px}, {py}) above the horizon");
                continue;
            }
            // Where this pixel's view ray meets the floor.
            let t = -1.0 / ny;
            let (hx, hz) = (nx * aspect * t, -t);
            let margin = 0.02 * t;
            let inside = hx > x0 + margin && hx < x1 - margin && hz > z0 + margin;
            let outside = hx < x0 - margin || hx > x1 + margin || hz < z0 - margin;
            if inside {
                assert_eq!(c, 1.0, "pixel ({px}, {py}) on the floor missed");
                checked += 1;
            } else if outside {
                assert_eq!(c, 0.0, "pixel ({px}, {py}) beyond the floor covered");
            }
        }
    }
    assert!(checked > 5_000, "{checked}");
}

#[test]
fn wall_cut_by_the_near_plane_in_view_stays_watertight() {
    // A wall z = -0.1 - k (x - 0.04) that meets the near plane (z = -0.1)
    // in the middle of the screen, so near-clipped shared edges are visible:
    // both triangles of each such edge must compute the same new vertex.
    let aspect = W as f32 / H as f32;
    let (k, xs) = (0.5f32, 0.04f32);
    let wall_z = |x: f32| -0.1 - k * (x - xs);
    let (x0, x1, y0, y1) = (-0.6f32, 0.6f32, -0.4f32, 0.4f32);
    let (nx, ny) = (13usize, 11usize);
    for seed in 0..40 {
        let mut rng = Rng::new(100 + seed);
        let mut pos = Vec::new();
        let mut param = Vec::new();
        for j in 0..=ny {
            for i in 0..=nx {
                let mut x = x0 + (x1 - x0) * i as f32 / nx as f32;
                let mut y = y0 + (y1 - y0) * j as f32 / ny as f32;
                if i > 0 && i < nx {
                    x += rng.range(-0.2, 0.2) * (x1 - x0) / nx as f32;
                }
                if j > 0 && j < ny {
                    y += rng.range(-0.2, 0.2) * (y1 - y0) / ny as f32;
                }
                param.push((x, y));
                pos.push(project(x, y, wall_z(x)));
            }
        }
        let mut idx = Vec::new();
        let v = |i: usize, j: usize| (j * (nx + 1) + i) as u32;
        for j in 0..ny {
            for i in 0..nx {
                let (a, b, c, d) = (v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1));
                idx.extend_from_slice(&[a, b, c, a, c, d]);
            }
        }
        // The mesh does not fold over itself: every triangle keeps the
        // orientation of the regular grid in the wall's (x, y) coordinates.
        for t in idx.chunks_exact(3) {
            let [p, q, r] = [0, 1, 2].map(|k| param[t[k] as usize]);
            let area = (q.0 - p.0) * (r.1 - p.1) - (q.1 - p.1) * (r.0 - p.0);
            assert!(area > 0.0, "seed {seed}: folded triangle {t:?}");
        }
        let (cov, stats) = coverage(W, H, &pos, &idx, 1);
        assert_partition(&stats);
        assert!(stats.triangles_clipped > 0);
        let mut covered = 0;
        for py in 0..H {
            for px in 0..W {
                let c = cov[(py * W + px) as usize];
                assert!(
                    c == 0.0 || c == 1.0,
                    "seed {seed}: pixel ({px}, {py}) covered {c} times"
                );
                let ndx = 2.0 * (px as f32 + 0.5) / W as f32 - 1.0;
                let ndy = 1.0 - 2.0 * (py as f32 + 0.5) / H as f32;
                // The view ray t·(ndx·aspect, ndy, -1) meets the wall at t.
                let t = (0.1 - k * xs) / (1.0 - k * ndx * aspect);
                let (hx, hy) = (t * ndx * aspect, t * ndy);
                let in_rect = hx > x0 + 0.01 && hx < x1 - 0.01 && hy > y0 + 0.01 && hy < y1 - 0.01;
                if t > 0.1 * (1.0 + 1e-3) && in_rect {
                    assert_eq!(c, 1.0, "seed {seed}: pixel ({px}, {py}) on the wall missed");
                } else if t < 0.1 * (1.0 - 1e-3) {
                    assert_eq!(
                        c, 0.0,
                        "seed {seed}: pixel ({px}, {py}) nearer than the near plane"
                    );
                }
                covered += c as usize;
            }
        }
        assert!(covered > 4_000, "{covered}");
    }
}
