//! Clipping: near plane with vertices behind the eye (w ≤ 0), fully
//! behind, huge coordinates (1e6·w, 1e30) through the guard band, far
//! plane; stats add up.

mod common;

use common::*;
use soft_raster::{ColorFormat, DepthCompare, PipelineState, Rasterizer, Stats, Target};
use typed_math::ClipPoint;

const S: u32 = 64;
const NEAR: f32 = 0.1;
const FAR: f32 = 100.0;

/// Perspective (fov 90°, aspect 1, depth [0, 1] from NEAR to FAR) of a
/// view-space point.
fn project(x: f32, y: f32, z: f32) -> ClipPoint {
    let a = FAR / (NEAR - FAR);
    ClipPoint::new(x, y, a * z + a * NEAR, -z)
}

fn ndc_of_pixel(px: u32, py: u32) -> (f32, f32) {
    (
        2.0 * (px as f32 + 0.5) / S as f32 - 1.0,
        1.0 - 2.0 * (py as f32 + 0.5) / S as f32,
    )
}

fn state() -> PipelineState {
    PipelineState {
        depth_compare: DepthCompare::Always,
        ..counting_state()
    }
}

/// Draws with `(f32, f32)` varyings written to red/green (blue = 1 as a
/// coverage count).
fn draw2(clip: &[(ClipPoint, (f32, f32))], idx: &[u32]) -> (Target, Stats) {
    let mut target = Target::new(S, S, ColorFormat::Rgba32Float).unwrap();
    let stats = Rasterizer::<(f32, f32)>::with_threads(2)
        .unwrap()
        .draw(
            &mut target,
            &state(),
            clip,
            idx,
            |v| *v,
            |f| {
                Some(typed_math::linear_rgba(
                    f.varyings.0,
                    f.varyings.1,
                    1.0,
                    1.0,
                ))
            },
        )
        .unwrap();
    assert_partition(&stats);
    (target, stats)
}

#[test]
fn triangle_through_the_near_plane_keeps_only_the_visible_part() {
    // A floor triangle at y = -0.5; vertex C is one unit behind the eye
    // (w = -1). Varyings: the view-space (x, z) of the surface point.
    let view = [(-1.0f32, -2.0f32), (1.0, -2.0), (0.0, 1.0)];
    let verts: Vec<_> = view
        .iter()
        .map(|&(x, z)| (project(x, -0.5, z), (x, z)))
        .collect();
    assert!(verts[2].0.w() < 0.0);
    let (target, stats) = draw2(&verts, &[0, 1, 2]);
    assert_eq!(
        (stats.triangles_clipped, stats.triangles_rasterized),
        (1, 1)
    );
    let inside = |x: f32, z: f32, m: f32| {
        // Inside the view-space triangle ABC (x, z) with margin m.
        let e = |(ax, az): (f32, f32), (bx, bz): (f32, f32)| {
            ((bx - ax) * (z - az) - (bz - az) * (x - ax)) / ((bx - ax).hypot(bz - az))
        };
        let s = [
            e(view[0], view[1]),
            e(view[1], view[2]),
            e(view[2], view[0]),
        ];
        s.iter().all(|&d| d > m) || s.iter().all(|&d| d < -m)
    };
    let mut checked = 0;
    for py in 0..S {
        for px in 0..S {
            let c = target.color_at(px, py).unwrap();
            let (nx, ny) = ndc_of_pixel(px, py);
            assert!(c.b() == 0.0 || c.b() == 1.0);
            if ny >= 0.0 {
                assert_eq!(c.b(), 0.0, "({px}, {py}) above the horizon");
                continue;
            }
            // The view ray t·(nx, ny, -1) meets y = -0.5 at t = -0.5 / ny.
            let t = -0.5 / ny;
            let (hx, hz) = (nx * t, -t);
            if inside(hx, hz, 0.01) {
                assert_eq!(c.b(), 1.0, "({px}, {py}) visible part missed");
                assert!(
                    (c.r() - hx).abs() < 1e-4 * t.max(1.0),
                    "({px}, {py}) x {} vs {hx}",
                    c.r()
                );
                assert!(
                    (c.g() - hz).abs() < 1e-4 * t.max(1.0),
                    "({px}, {py}) z {} vs {hz}",
                    c.g()
                );
                checked += 1;
            } else if !inside(hx, hz, -0.01) {
                assert_eq!(c.b(), 0.0, "({px}, {py}) outside drawn");
            }
        }
    }
    assert!(checked > 300, "{checked}");
}

#[test]
fn triangle_entirely_behind_the_eye_is_culled() {
    let verts: Vec<_> = [(-1.0f32, 1.0f32), (1.0, 1.0), (0.0, 3.0)]
        .iter()
        .map(|&(x, z)| (project(x, -0.5, z), (x, z)))
        .collect();
    let (target, stats) = draw2(&verts, &[0, 1, 2]);
    assert_eq!(stats.culled_outside, 1);
    assert_eq!(stats.triangles_rasterized, 0);
    assert_eq!(stats.fragments_shaded, 0);
    assert!((0..S).all(|y| (0..S).all(|x| target.color_at(x, y).unwrap().b() == 0.0)));
    // Also with w exactly 0 and negative mixed: still nothing drawn.
    let verts = [
        (ClipPoint::new(0.0, 0.0, 0.0, 0.0), (0.0, 0.0)),
        (ClipPoint::new(1.0, 0.0, 0.0, 0.0), (0.0, 0.0)),
        (ClipPoint::new(0.0, 1.0, -1.0, -1.0), (0.0, 0.0)),
    ];
    let (_, stats) = draw2(&verts, &[0, 1, 2]);
    assert_eq!(stats.triangles_rasterized, 0);
    assert_eq!(stats.fragments_shaded, 0);
}

fn assert_fills_screen(target: &Target, what: &str) {
    for y in 0..S {
        for x in 0..S {
            assert_eq!(
                target.color_at(x, y).unwrap().b(),
                1.0,
                "{what}: ({x}, {y})"
            );
        }
    }
}

#[test]
fn huge_triangles_fill_the_screen_without_overflow() {
    // 1e6·w: the guard band clips it; varyings are the NDC (x, y), which the
    // clipped pieces must reproduce at every pixel centre.
    for w in [0.5f32, 1.0, 3.0] {
        let ndc = [(-1e6f32, -1e6f32), (3e6, -1e6), (-1e6, 3e6)];
        let verts: Vec<_> = ndc
            .iter()
            .map(|&(x, y)| (ClipPoint::new(x * w, y * w, 0.5 * w, w), (x, y)))
            .collect();
        let (target, stats) = draw2(&verts, &[0, 1, 2]);
        assert_eq!(
            (stats.triangles_clipped, stats.triangles_rasterized),
            (1, 1)
        );
        assert_eq!(stats.fragments_written, (S * S) as u64);
        assert_fills_screen(&target, "1e6·w");
        let mut worst = 0.0f32;
        for py in 0..S {
            for px in 0..S {
                let c = target.color_at(px, py).unwrap();
                let (nx, ny) = ndc_of_pixel(px, py);
                worst = worst.max((c.r() - nx).abs()).max((c.g() - ny).abs());
                assert_eq!(target.depth_at(px, py), Some(1.0), "no depth write");
            }
        }
        // Pixels are 2/64 = 0.03 NDC apart; the interpolation over a
        // triangle millions of pixels wide stays well below that (the
        // varyings themselves are ~1e6, where f32 steps are 0.06).
        assert!(worst < 1e-2, "w = {w}: NDC error {worst}");
    }
    // 1e30 in clip space (w = 1), and the whole triangle scaled by 1e30.
    for (scale, w) in [(1e30f32, 1.0f32), (1e30, 1e30), (1e35, 1e35)] {
        let verts: Vec<_> = [(-1.0f32, -1.0f32), (3.0, -1.0), (-1.0, 3.0)]
            .iter()
            .map(|&(x, y)| {
                (
                    ClipPoint::new(x * scale, y * scale, 0.5 * w, w),
                    (0.25, 0.75),
                )
            })
            .collect();
        let (target, stats) = draw2(&verts, &[0, 1, 2]);
        assert_eq!(stats.triangles_rasterized, 1, "{scale} {w}: {stats:?}");
        assert_fills_screen(&target, &format!("scale {scale}, w {w}"));
        let c = target.color_at(17, 40).unwrap();
        assert!(
            (c.r() - 0.25).abs() < 1e-5 && (c.g() - 0.75).abs() < 1e-5,
            "{c:?}"
        );
    }
}

#[test]
fn far_plane_clips_at_depth_one() {
    // Screen-space depth runs from 0.5 at x = 0 to 1.5 at x = 64 (w = 1):
    // the far plane cuts it at x = 32.
    let mut target = Target::new(S, S, ColorFormat::Rgba32Float).unwrap();
    let s = S as f32;
    let verts = [
        (screen_to_clip(0.0, 0.0, 0.5, 1.0, S, S), 0.0f32),
        (screen_to_clip(s, 0.0, 1.5, 1.0, S, S), 0.0),
        (screen_to_clip(s, s, 1.5, 1.0, S, S), 0.0),
        (screen_to_clip(0.0, s, 0.5, 1.0, S, S), 0.0),
    ];
    let stats = Rasterizer::<f32>::new()
        .draw(
            &mut target,
            &PipelineState {
                cull: soft_raster::CullMode::None,
                ..PipelineState::default()
            },
            &verts,
            &[0, 1, 2, 0, 2, 3],
            |v| *v,
            |_| Some(red()),
        )
        .unwrap();
    assert_partition(&stats);
    assert_eq!(
        (stats.triangles_clipped, stats.triangles_rasterized),
        (2, 2)
    );
    for y in 0..S {
        for x in 0..S {
            let depth = 0.5 + (x as f32 + 0.5) / s;
            let drawn = target.color_at(x, y).unwrap().r() == 1.0;
            assert_eq!(drawn, x < 32, "({x}, {y})");
            if drawn {
                let d = target.depth_at(x, y).unwrap();
                assert!((d - depth).abs() < 1e-5, "({x}, {y}): depth {d} vs {depth}");
            } else {
                assert_eq!(target.depth_at(x, y), Some(1.0));
            }
        }
    }
}

#[test]
fn stats_add_up_over_a_mixed_batch() {
    let v = |x: f32, y: f32, z: f32, w: f32| (ClipPoint::new(x, y, z, w), (0.0, 0.0));
    let verts = [
        // 0..3 visible, counter-clockwise in NDC.
        v(-0.5, -0.5, 0.5, 1.0),
        v(0.5, -0.5, 0.5, 1.0),
        v(0.0, 0.5, 0.5, 1.0),
        // 3..6 off to the right.
        v(2.0, 0.0, 0.5, 1.0),
        v(3.0, 0.0, 0.5, 1.0),
        v(2.0, 1.0, 0.5, 1.0),
        // 6 NaN, 7 behind the eye, 8 huge.
        v(f32::NAN, 0.0, 0.5, 1.0),
        v(0.0, 0.0, 1.0, -1.0),
        v(1e9, 5e8, 0.5, 1.0),
    ];
    let idx = [
        0, 1, 2, // rasterized
        0, 2, 1, // back face: counted as rasterized (cull None)
        3, 4, 5, // outside
        0, 1, 6, // NaN
        0, 1, 7, // crosses the near plane: clipped, rasterized
        0, 0, 1, // degenerate
        0, 1, 8, // guard band: clipped, rasterized
        7, 7, 7, // behind: outside
    ];
    let (_, stats) = draw2(&verts, &idx);
    assert_eq!(stats.triangles_submitted, 8);
    assert_eq!(stats.triangles_rasterized, 4, "{stats:?}");
    assert_eq!(stats.triangles_clipped, 2, "{stats:?}");
    assert_eq!(stats.culled_outside, 2, "{stats:?}");
    assert_eq!(stats.culled_non_finite, 1);
    assert_eq!(stats.culled_degenerate, 1);
    assert_eq!(stats.vertices_shaded, 9);
}
