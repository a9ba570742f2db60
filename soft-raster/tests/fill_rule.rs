//! Fill-rule edge cases on a 64×64 target (power of two, so the screen
//! positions below are exact): pixel centres on top/left edges are in,
//! on bottom/right edges out; tiny and sliver triangles; both windings and
//! the facing cull.

mod common;

use common::*;
use soft_raster::{ColorFormat, CullMode, FrontFace, PipelineState, Rasterizer, Stats, Target};

const S: u32 = 64;

fn draw(tris: &[[(f32, f32); 3]]) -> (Vec<f32>, Stats) {
    let clip: Vec<_> = tris
        .iter()
        .flatten()
        .map(|&(x, y)| screen_to_clip(x, y, 0.5, 1.0, S, S))
        .collect();
    let idx: Vec<u32> = (0..clip.len() as u32).collect();
    coverage(S, S, &clip, &idx, 1)
}

fn covered(cov: &[f32]) -> Vec<(u32, u32)> {
    cov.iter()
        .enumerate()
        .filter(|(_, c)| **c > 0.0)
        .map(|(i, c)| {
            assert_eq!(*c, 1.0);
            (i as u32 % S, i as u32 / S)
        })
        .collect()
}

fn reversed(t: [(f32, f32); 3]) -> [(f32, f32); 3] {
    [t[0], t[2], t[1]]
}

/// Right triangle with its top edge on y = 2.5, left edge on x = 2.5 and
/// hypotenuse x + y = 13 through pixel centres.
const UPPER_LEFT: [(f32, f32); 3] = [(2.5, 2.5), (10.5, 2.5), (2.5, 10.5)];
/// Its complement in the square: right edge x = 10.5, bottom edge y = 10.5,
/// hypotenuse now on its top-left side.
const LOWER_RIGHT: [(f32, f32); 3] = [(10.5, 2.5), (10.5, 10.5), (2.5, 10.5)];

#[test]
fn top_and_left_edges_in_bottom_and_right_out() {
    for tri in [UPPER_LEFT, reversed(UPPER_LEFT)] {
        let (cov, stats) = draw(&[tri]);
        assert_partition(&stats);
        let got = covered(&cov);
        // Top row y = 2 and left column x = 2 in; hypotenuse (i + j = 12) out.
        let want: Vec<_> = (0..S)
            .flat_map(|y| (0..S).map(move |x| (x, y)))
            .filter(|&(x, y)| x >= 2 && y >= 2 && x + y <= 11)
            .collect();
        assert_eq!(got, want);
        assert_eq!(got.len(), 36);
    }
    for tri in [LOWER_RIGHT, reversed(LOWER_RIGHT)] {
        let (cov, _) = draw(&[tri]);
        let got = covered(&cov);
        // Right column x = 10, bottom row y = 10 out; hypotenuse in.
        let want: Vec<_> = (0..S)
            .flat_map(|y| (0..S).map(move |x| (x, y)))
            .filter(|&(x, y)| x <= 9 && y <= 9 && x + y >= 12)
            .collect();
        assert_eq!(got, want);
        assert_eq!(got.len(), 28);
    }
    // Together: the 8×8 square [2, 9]², each pixel once.
    let (cov, _) = draw(&[UPPER_LEFT, LOWER_RIGHT]);
    let got = covered(&cov);
    assert_eq!(got.len(), 64);
    assert!(
        got.iter()
            .all(|&(x, y)| (2..10).contains(&x) && (2..10).contains(&y))
    );
}

#[test]
fn horizontal_bottom_edge_and_vertical_right_edge_excluded() {
    // Apex up: horizontal bottom edge on y = 20.5 (excluded), left edge
    // (going up) included, right edge excluded — and with it the apex.
    let (cov, _) = draw(&[[(20.5, 10.5), (30.5, 20.5), (10.5, 20.5)]]);
    let got = covered(&cov);
    assert!(got.iter().all(|&(_, y)| y < 20), "bottom edge row drawn");
    assert!(
        !got.contains(&(20, 10)),
        "apex pixel centre lies on a right edge"
    );
    assert!(got.contains(&(11, 19)) && got.contains(&(28, 19)) && !got.contains(&(29, 19)));
    // Row 10 + k holds x = 20 − k ..= 20 + k − 1: 2k pixels.
    assert_eq!(got.len(), (0..10).map(|k| 2 * k).sum::<usize>());
    // Apex left: both slanted edges are left edges (included, apex too),
    // the vertical right edge on x = 30.5 is excluded.
    let (cov, _) = draw(&[[(20.5, 20.5), (30.5, 10.5), (30.5, 30.5)]]);
    let got = covered(&cov);
    assert!(got.iter().all(|&(x, _)| x < 30), "right edge column drawn");
    assert!(got.contains(&(20, 20)) && got.contains(&(29, 11)) && got.contains(&(29, 29)));
    // Column 20 + k holds y = 20 − k ..= 20 + k: 2k + 1 pixels.
    assert_eq!(got.len(), (0..10).map(|k| 2 * k + 1).sum::<usize>());
}

#[test]
fn one_pixel_triangle_and_empty_tiny_triangle() {
    let (cov, stats) = draw(&[[(5.4, 5.4), (5.7, 5.45), (5.5, 5.7)]]);
    assert_eq!(covered(&cov), vec![(5, 5)]);
    assert_eq!(stats.triangles_rasterized, 1);
    assert_eq!(stats.fragments_written, 1);
    // Between pixel centres: no centre in its bounding box, culled.
    let (cov, stats) = draw(&[[(5.6, 5.6), (5.9, 5.6), (5.6, 5.9)]]);
    assert!(covered(&cov).is_empty());
    assert_eq!(stats.culled_outside, 1);
    assert_partition(&stats);
    // Smaller than a sub-pixel: snaps to zero area.
    let (cov, stats) = draw(&[[(5.5, 5.5), (5.501, 5.5), (5.5, 5.501)]]);
    assert!(covered(&cov).is_empty());
    assert_eq!(stats.culled_degenerate, 1);
    assert_partition(&stats);
}

#[test]
fn sliver_covers_exactly_the_centres_inside_it() {
    // Between y = 5 + 0.75·t and y = 5.125 + 0.625·t, t = (x − 1) / 50:
    // only row 5 and only x ∈ (31, 34.33), i.e. pixels 31..=33.
    let sliver = [(1.0, 5.0), (51.0, 5.75), (1.0, 5.125)];
    for tri in [sliver, reversed(sliver)] {
        let (cov, stats) = draw(&[tri]);
        assert_eq!(covered(&cov), (31..=33).map(|x| (x, 5)).collect::<Vec<_>>());
        assert_eq!(stats.fragments_written, 3);
    }
    // A zero-width sliver through centres draws nothing.
    let (cov, stats) = draw(&[[(1.5, 7.5), (40.5, 7.5), (20.5, 7.5)]]);
    assert!(covered(&cov).is_empty());
    assert_eq!(stats.culled_degenerate, 1);
}

#[test]
fn windings_and_facing_cull() {
    // UPPER_LEFT runs top-left → top-right → bottom-left of the picture:
    // clockwise as seen, in NDC (+y up) as on screen, so a back face by
    // default; reversed, it is counter-clockwise, a front face.
    let ccw_ndc = reversed(UPPER_LEFT);
    let cw_ndc = UPPER_LEFT;
    let run = |tri: [(f32, f32); 3], cull, front_face| {
        let clip: Vec<_> = tri
            .iter()
            .map(|&(x, y)| screen_to_clip(x, y, 0.5, 1.0, S, S))
            .collect();
        let mut target = Target::new(S, S, ColorFormat::Rgba32Float).unwrap();
        let state = PipelineState {
            cull,
            front_face,
            ..PipelineState::default()
        };
        let stats = Rasterizer::<f32>::new()
            .draw(
                &mut target,
                &state,
                &clip,
                &[0, 1, 2],
                |p| (*p, 0.0),
                |f| {
                    Some(if f.front_facing {
                        red()
                    } else {
                        typed_math::linear_rgba(0.0, 1.0, 0.0, 1.0)
                    })
                },
            )
            .unwrap();
        (target.color_at(3, 3).unwrap(), stats)
    };
    let (c, s) = run(cw_ndc, CullMode::Back, FrontFace::Ccw);
    assert_eq!((s.culled_facing, s.triangles_rasterized), (1, 0));
    assert_eq!(c.a(), 0.0);
    let (c, s) = run(ccw_ndc, CullMode::Back, FrontFace::Ccw);
    assert_eq!((s.culled_facing, s.triangles_rasterized), (0, 1));
    assert_eq!(c.to_array(), [1.0, 0.0, 0.0, 1.0], "front face");
    let (c, s) = run(cw_ndc, CullMode::None, FrontFace::Ccw);
    assert_eq!(s.triangles_rasterized, 1);
    assert_eq!(
        c.to_array(),
        [0.0, 1.0, 0.0, 1.0],
        "back face seen from behind"
    );
    let (c, s) = run(cw_ndc, CullMode::Front, FrontFace::Cw);
    assert_eq!((s.culled_facing, c.a()), (1, 0.0));
    let (c, s) = run(ccw_ndc, CullMode::Front, FrontFace::Cw);
    assert_eq!(s.triangles_rasterized, 1);
    assert_eq!(c.to_array(), [0.0, 1.0, 0.0, 1.0]);
}
