//! Depth: nearer wins whatever the order, Less vs LessEqual on ties, no
//! writes with depth_write off, and the buffer holds the interpolated
//! depth at pixel centres.

mod common;

use common::*;
use soft_raster::{ColorFormat, CullMode, DepthCompare, PipelineState, Rasterizer, Target};
use typed_math::{ClipPoint, Color, LinearRgba, linear_rgba};

const S: u32 = 64;

/// Two overlapping triangles: A (red) at depth 0.3 on the left, B (green)
/// slanting from depth 0.1 to 0.7 across x.
fn scene() -> Vec<(ClipPoint, Color<LinearRgba>)> {
    let red = linear_rgba(1.0, 0.0, 0.0, 1.0);
    let green = linear_rgba(0.0, 1.0, 0.0, 1.0);
    let p = |x, y, z, w| screen_to_clip(x, y, z, w, S, S);
    vec![
        (p(2.0, 2.0, 0.3, 1.0), red),
        (p(60.0, 4.0, 0.3, 2.0), red),
        (p(4.0, 60.0, 0.3, 0.5), red),
        (p(0.0, 10.0, 0.1, 1.5), green),
        (p(64.0, 20.0, 0.7, 1.0), green),
        (p(30.0, 64.0, 0.4, 3.0), green),
    ]
}

fn render(indices: &[u32], state: &PipelineState) -> Target {
    let mut t = Target::new(S, S, ColorFormat::Rgba32Float).unwrap();
    Rasterizer::<Color<LinearRgba>>::new()
        .draw(
            &mut t,
            state,
            &scene(),
            indices,
            |v| *v,
            |f| Some(f.varyings),
        )
        .unwrap();
    t
}

fn cull_none() -> PipelineState {
    PipelineState {
        cull: CullMode::None,
        ..PipelineState::default()
    }
}

#[test]
fn nearer_wins_in_both_submission_orders() {
    let ab = render(&[0, 1, 2, 3, 4, 5], &cull_none());
    let ba = render(&[3, 4, 5, 0, 1, 2], &cull_none());
    let (mut red, mut green) = (0, 0);
    for y in 0..S {
        for x in 0..S {
            assert_eq!(ab.color_at(x, y), ba.color_at(x, y), "({x}, {y})");
            assert_eq!(ab.depth_at(x, y), ba.depth_at(x, y), "({x}, {y})");
            let c = ab.color_at(x, y).unwrap();
            red += (c.r() == 1.0) as u32;
            green += (c.g() == 1.0) as u32;
        }
    }
    // Both are visible somewhere: B is in front on its left, behind on
    // its right.
    assert!(red > 300 && green > 300, "{red} {green}");
    // B's depth at x ≈ 10 is about 0.19 < 0.3: green there.
    assert_eq!(ab.color_at(10, 20).unwrap().g(), 1.0);
    // At (30, 20) B is at depth ≈ 0.38, behind A.
    assert_eq!(ab.color_at(30, 20).unwrap().r(), 1.0);
}

#[test]
fn less_keeps_the_first_of_equal_depths_less_equal_the_last() {
    let same = |c: f32| -> Vec<(ClipPoint, Color<LinearRgba>)> {
        [(2.0, 2.0, 1.0), (60.0, 8.0, 2.0), (8.0, 60.0, 0.5)]
            .iter()
            .map(|&(x, y, w)| {
                (
                    screen_to_clip(x, y, 0.4, w, S, S),
                    linear_rgba(c, 1.0 - c, 0.0, 1.0),
                )
            })
            .collect()
    };
    for (compare, want_red) in [
        (DepthCompare::Less, 1.0),
        (DepthCompare::LessEqual, 0.0),
        (DepthCompare::Equal, 0.0),
        (DepthCompare::Greater, 1.0),
    ] {
        let mut t = Target::new(S, S, ColorFormat::Rgba32Float).unwrap();
        let mut r = Rasterizer::<Color<LinearRgba>>::new();
        let state = PipelineState {
            cull: CullMode::None,
            depth_compare: DepthCompare::Less,
            ..PipelineState::default()
        };
        r.draw(
            &mut t,
            &state,
            &same(1.0),
            &[0, 1, 2],
            |v| *v,
            |f| Some(f.varyings),
        )
        .unwrap();
        let state = PipelineState {
            depth_compare: compare,
            ..state
        };
        let s = r
            .draw(
                &mut t,
                &state,
                &same(0.0),
                &[0, 1, 2],
                |v| *v,
                |f| Some(f.varyings),
            )
            .unwrap();
        assert!(s.triangles_rasterized == 1);
        let mut n = 0;
        for y in 0..S {
            for x in 0..S {
                if t.depth_at(x, y).unwrap() < 1.0 {
                    assert_eq!(
                        t.color_at(x, y).unwrap().r(),
                        want_red,
                        "{compare:?} ({x}, {y})"
                    );
                    n += 1;
                }
            }
        }
        assert!(n > 500, "{n}");
    }
}

#[test]
fn depth_write_off_tests_but_does_not_write() {
    let mut t = Target::new(S, S, ColorFormat::Rgba32Float).unwrap();
    let mut r = Rasterizer::<Color<LinearRgba>>::new();
    let no_write = PipelineState {
        depth_write: false,
        ..cull_none()
    };
    // Near triangle without depth writes, then far one with: far wins.
    r.draw(
        &mut t,
        &no_write,
        &scene(),
        &[0, 1, 2],
        |v| *v,
        |f| Some(f.varyings),
    )
    .unwrap();
    assert!((0..S).all(|y| (0..S).all(|x| t.depth_at(x, y) == Some(1.0))));
    assert_eq!(t.color_at(20, 20).unwrap().r(), 1.0);
    let far: Vec<_> = scene()
        .into_iter()
        .map(|(p, c)| (ClipPoint::new(p.x(), p.y(), 0.9 * p.w(), p.w()), c))
        .collect();
    r.draw(
        &mut t,
        &cull_none(),
        &far,
        &[3, 4, 5],
        |v| *v,
        |f| Some(f.varyings),
    )
    .unwrap();
    assert_eq!(t.color_at(20, 30).unwrap().g(), 1.0);
    assert_eq!(t.color_at(20, 30).unwrap().r(), 0.0);
    // …but it is still tested: a triangle behind the far one is hidden.
    let s = r
        .draw(
            &mut t,
            &no_write,
            &scene(),
            &[0, 1, 2],
            |v| *v,
            |_| Some(linear_rgba(0.0, 0.0, 1.0, 1.0)),
        )
        .unwrap();
    assert_eq!(t.color_at(20, 30).unwrap().b(), 1.0, "0.3 < 0.9 passes");
    assert!(s.fragments_written > 0);
}

#[test]
fn depth_buffer_holds_the_interpolated_depth_at_pixel_centres() {
    // Depth z_ndc is affine in screen space: the plane through the three
    // projected vertices, evaluated at each pixel centre. Vertices are on
    // the sub-pixel grid so snapping does not move them.
    let v = [
        (3.25f32, 5.5f32, 0.1f32, 1.0f32),
        (61.0, 9.75, 0.9, 4.0),
        (12.5, 62.0, 0.45, 0.25),
    ];
    let clip: Vec<_> = v
        .iter()
        .map(|&(x, y, z, w)| {
            (
                screen_to_clip(x, y, z, w, S, S),
                linear_rgba(1.0, 1.0, 1.0, 1.0),
            )
        })
        .collect();
    let mut t = Target::new(S, S, ColorFormat::Rgba32Float).unwrap();
    let s = Rasterizer::<Color<LinearRgba>>::new()
        .draw(
            &mut t,
            &cull_none(),
            &clip,
            &[0, 1, 2],
            |v| *v,
            |f| Some(linear_rgba(f.depth, 0.0, 0.0, 1.0)),
        )
        .unwrap();
    let [(x0, y0, z0, _), (x1, y1, z1, _), (x2, y2, z2, _)] =
        v.map(|(x, y, z, w)| (x as f64, y as f64, z as f64, w));
    let det = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
    let mut n = 0;
    for py in 0..S {
        for px in 0..S {
            let d = t.depth_at(px, py).unwrap();
            if d == 1.0 {
                continue;
            }
            let (x, y) = (px as f64 + 0.5, py as f64 + 0.5);
            let l1 = ((x - x0) * (y2 - y0) - (x2 - x0) * (y - y0)) / det;
            let l2 = ((x1 - x0) * (y - y0) - (x - x0) * (y1 - y0)) / det;
            let want = z0 + l1 * (z1 - z0) + l2 * (z2 - z0);
            assert!(
                (d as f64 - want).abs() < 1e-6,
                "({px}, {py}): {d} vs {want}"
            );
            assert_eq!(
                t.color_at(px, py).unwrap().r(),
                d,
                "fragment depth = stored depth"
            );
            n += 1;
        }
    }
    assert_eq!(n as u64, s.fragments_written);
    assert!(n > 1000);
}
