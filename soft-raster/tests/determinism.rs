//! Thousands of overlapping, blended (order-dependent) triangles give
//! byte-identical images for 1, 2 and 7 threads, and on repeated draws.

mod common;

use common::*;
use soft_raster::{Blend, ColorFormat, CullMode, PipelineState, Rasterizer, Target};
use typed_math::{ClipPoint, Color, LinearRgba, linear_rgba};

const W: u32 = 203;
const H: u32 = 151;

fn scene() -> (Vec<(ClipPoint, Color<LinearRgba>)>, Vec<u32>) {
    let mut rng = Rng::new(0x5eed);
    let mut verts = Vec::new();
    let mut centre = (0.0, 0.0);
    for i in 0..4000 * 3 {
        if i % 3 == 0 {
            centre = (rng.range(-1.1, 1.1), rng.range(-1.1, 1.1));
        }
        let w = rng.range(0.5, 4.0);
        // Mostly small and on screen, one in 100 huge (clipped by the guard
        // band), some crossing the near plane.
        let r = if (i / 3) % 100 == 0 { 1e4 } else { 0.2 };
        let (x, y) = (centre.0 + rng.range(-r, r), centre.1 + rng.range(-r, r));
        let z = rng.range(-0.1, 1.0);
        let c = linear_rgba(
            rng.range(0.0, 1.0),
            rng.range(0.0, 1.0),
            rng.range(0.0, 1.0),
            rng.range(0.1, 0.9),
        );
        verts.push((ClipPoint::new(x * w, y * w, z * w, w), c));
    }
    let idx = (0..verts.len() as u32).collect();
    (verts, idx)
}

fn render(
    threads: usize,
    format: ColorFormat,
    state: &PipelineState,
) -> (Target, soft_raster::Stats) {
    let (verts, idx) = scene();
    let mut t = Target::new(W, H, format).unwrap();
    t.clear(linear_rgba(0.1, 0.2, 0.3, 1.0), 1.0);
    let mut r = Rasterizer::<Color<LinearRgba>>::with_threads(threads).unwrap();
    let mut stats = r
        .draw(&mut t, state, &verts, &idx, |v| *v, |f| Some(f.varyings))
        .unwrap();
    // A second draw with the same rasterizer (reused buffers) on top.
    let s2 = r
        .draw(
            &mut t,
            state,
            &verts,
            &idx[..3 * 1000],
            |v| *v,
            |f| Some(f.varyings),
        )
        .unwrap();
    stats.accumulate(&s2);
    (t, stats)
}

fn bits(t: &Target) -> Vec<u32> {
    let mut out = Vec::new();
    for y in 0..H {
        for x in 0..W {
            out.extend(t.color_at(x, y).unwrap().to_array().map(f32::to_bits));
            out.push(t.depth_at(x, y).unwrap().to_bits());
        }
    }
    out
}

#[test]
fn any_thread_count_gives_identical_images() {
    for blend in [Blend::AlphaOver, Blend::Additive] {
        let state = PipelineState {
            cull: CullMode::None,
            blend,
            depth_write: false,
            ..PipelineState::default()
        };
        for format in [ColorFormat::Rgba32Float, ColorFormat::Rgba8Srgb] {
            let (base, base_stats) = render(1, format, &state);
            assert_partition(&base_stats);
            assert!(base_stats.fragments_written > 300_000, "{base_stats:?}");
            assert!(base_stats.triangles_clipped > 40, "{base_stats:?}");
            let base_bits = bits(&base);
            let base_png = base.to_image().unwrap().encode_png().unwrap();
            for threads in [2, 7] {
                let (t, stats) = render(threads, format, &state);
                assert_eq!(stats, base_stats, "{threads} threads");
                assert!(
                    bits(&t) == base_bits,
                    "{blend:?} {format:?}: {threads} threads differ from 1"
                );
                assert!(t.to_image().unwrap().encode_png().unwrap() == base_png);
            }
        }
    }
}

#[test]
fn submission_order_matters_so_the_test_is_meaningful() {
    // Reversing the triangles changes an AlphaOver image: determinism
    // above is not trivially satisfied.
    let state = PipelineState {
        cull: CullMode::None,
        blend: Blend::AlphaOver,
        depth_write: false,
        ..PipelineState::default()
    };
    let (verts, idx) = scene();
    let rev: Vec<u32> = idx.chunks_exact(3).rev().flatten().copied().collect();
    let draw = |idx: &[u32]| {
        let mut t = Target::new(W, H, ColorFormat::Rgba32Float).unwrap();
        Rasterizer::<Color<LinearRgba>>::with_threads(2)
            .unwrap()
            .draw(&mut t, &state, &verts, idx, |v| *v, |f| Some(f.varyings))
            .unwrap();
        bits(&t)
    };
    assert!(draw(&idx) != draw(&rev));
}
