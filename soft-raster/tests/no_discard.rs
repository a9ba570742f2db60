//! `draw_batched_no_discard` (depth written at the test, batches shared
//! by the triangles of a tile) draws exactly what `draw_batched` draws
//! with a shader that keeps every fragment: the same bytes, depth and
//! counters, for overlapping small and large triangles under every depth
//! mode and blend, in both colour formats; `draw_depth` (no fragment
//! stage) writes the same depth.

mod common;

use common::*;
use soft_raster::{
    Blend, ColorFormat, CullMode, DepthCompare, PipelineState, Rasterizer, Stats, Target,
};
use typed_math::{ClipPoint, Color, LinearRgba, linear_rgba};

const W: u32 = 150;
const H: u32 = 97;

/// Many tiny triangles piled on a few pixels, a few big ones across
/// tiles, all overlapping at random depths.
fn scene() -> Vec<(ClipPoint, Color<LinearRgba>)> {
    let mut rng = Rng::new(0xd15c);
    let mut verts = Vec::new();
    for t in 0..3000 {
        let r = if t % 50 == 0 { 1.0 } else { 0.03 };
        let centre = (rng.range(-1.0, 1.0), rng.range(-1.0, 1.0));
        let c = linear_rgba(
            rng.range(0.0, 1.0),
            rng.range(0.0, 1.0),
            rng.range(0.0, 1.0),
            rng.range(0.1, 0.9),
        );
        for _ in 0..3 {
            let w = rng.range(0.5, 2.0);
            let (x, y) = (centre.0 + rng.range(-r, r), centre.1 + rng.range(-r, r));
            verts.push((ClipPoint::new(x * w, y * w, rng.range(0.0, 1.0) * w, w), c));
        }
    }
    verts
}

fn render(format: ColorFormat, state: &PipelineState, shared: bool) -> (Target, Stats) {
    let verts = scene();
    let idx: Vec<u32> = (0..verts.len() as u32).collect();
    let mut t = Target::new(W, H, format).unwrap();
    t.clear(linear_rgba(0.1, 0.2, 0.3, 1.0), 0.8);
    let mut r = Rasterizer::<Color<LinearRgba>>::with_threads(2).unwrap();
    let vs =
        |batch: &[(ClipPoint, Color<LinearRgba>)],
         out: &mut Vec<(ClipPoint, Color<LinearRgba>)>| out.extend_from_slice(batch);
    let fs = |_: &[shaders::FragmentInput],
              v: &[Color<LinearRgba>],
              out: &mut [Color<LinearRgba>]| { out.copy_from_slice(v) };
    let stats = if shared {
        r.draw_batched_no_discard(&mut t, state, &verts, &idx, vs, fs)
    } else {
        r.draw_batched(&mut t, state, &verts, &idx, vs, |i, v, out| {
            fs(i, v, out);
            0
        })
    }
    .unwrap();
    (t, stats)
}

#[test]
fn sharing_batches_across_triangles_draws_the_same() {
    for format in [ColorFormat::Rgba8Srgb, ColorFormat::Rgba32Float] {
        for depth_compare in [
            DepthCompare::Less,
            DepthCompare::GreaterEqual,
            DepthCompare::Always,
        ] {
            for depth_write in [true, false] {
                for blend in [Blend::Replace, Blend::AlphaOver, Blend::Additive] {
                    let state = PipelineState {
                        cull: CullMode::None,
                        depth_compare,
                        depth_write,
                        blend,
                        ..PipelineState::default()
                    };
                    let (a, sa) = render(format, &state, false);
                    let (b, sb) = render(format, &state, true);
                    let what =
                        format!("{format:?} {depth_compare:?} write {depth_write} {blend:?}");
                    assert!(sa.fragments_written > 1000, "{what}: the scene draws");
                    assert_eq!(sa, sb, "{what}: counters");
                    assert_eq!(
                        a.to_image().unwrap(),
                        b.to_image().unwrap(),
                        "{what}: image"
                    );
                    for y in 0..H {
                        for x in 0..W {
                            assert_eq!(
                                a.depth_at(x, y),
                                b.depth_at(x, y),
                                "{what}: depth at ({x}, {y})"
                            );
                            assert_eq!(
                                a.color_at(x, y),
                                b.color_at(x, y),
                                "{what}: colour at ({x}, {y})"
                            );
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn a_depth_pass_writes_the_same_depth_without_shading() {
    for depth_compare in [DepthCompare::Less, DepthCompare::GreaterEqual] {
        let state = PipelineState {
            cull: CullMode::None,
            depth_compare,
            ..PipelineState::default()
        };
        let (colour, sc) = render(ColorFormat::Rgba8Srgb, &state, true);
        let verts = scene();
        let idx: Vec<u32> = (0..verts.len() as u32).collect();
        let mut depth = Target::new(W, H, ColorFormat::DepthOnly).unwrap();
        depth.clear(linear_rgba(0.1, 0.2, 0.3, 1.0), 0.8);
        let sd = Rasterizer::<Color<LinearRgba>>::with_threads(2)
            .unwrap()
            .draw_depth(&mut depth, &state, &verts, &idx, |batch, out| {
                out.extend_from_slice(batch)
            })
            .unwrap();
        assert!(sc.fragments_written > 1000);
        assert_eq!(sd.fragments_shaded, 0, "no fragment stage");
        assert_eq!(sd.fragments_written, sc.fragments_written);
        for y in 0..H {
            for x in 0..W {
                assert_eq!(
                    depth.depth_at(x, y),
                    colour.depth_at(x, y),
                    "depth at ({x}, {y})"
                );
            }
        }
    }
}
