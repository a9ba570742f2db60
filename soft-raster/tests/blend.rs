//! Blending in linear light on sRGB and float targets; a discarded
//! fragment writes neither colour nor depth.

mod common;

use common::*;
use soft_raster::{Blend, ColorFormat, CullMode, PipelineState, Rasterizer, Target};
use typed_math::{Color, LinearRgba, linear_rgba};

const S: u32 = 16;

/// A full-screen triangle with constant colour `c`.
fn fill(t: &mut Target, blend: Blend, c: Color<LinearRgba>) {
    let v = [
        screen_to_clip(-1.0, -1.0, 0.5, 1.0, S, S),
        screen_to_clip(3.0 * S as f32, -1.0, 0.5, 1.0, S, S),
        screen_to_clip(-1.0, 3.0 * S as f32, 0.5, 1.0, S, S),
    ];
    let state = PipelineState {
        cull: CullMode::None,
        blend,
        depth_write: false,
        ..PipelineState::default()
    };
    let s = Rasterizer::<f32>::new()
        .draw(t, &state, &v, &[0, 1, 2], |p| (*p, 0.0), |_| Some(c))
        .unwrap();
    assert_eq!(s.fragments_written, (S * S) as u64);
}

fn srgb_pixel(t: &Target, x: u32, y: u32) -> [u8; 4] {
    t.to_image().unwrap().pixel(x, y).unwrap().to_array()
}

#[test]
fn srgb_target_blends_in_linear_light() {
    let mut t = Target::new(S, S, ColorFormat::Rgba8Srgb).unwrap();
    t.clear(linear_rgba(0.0, 0.0, 0.0, 1.0), 1.0);
    fill(&mut t, Blend::AlphaOver, linear_rgba(1.0, 1.0, 1.0, 0.5));
    // Half the light is linear 0.5 = sRGB code 188, not 128.
    assert_eq!(srgb_pixel(&t, 3, 7), [188, 188, 188, 255]);
    // Additive: 0.5 (stored as code 188 ≈ 0.5029) + 0.25·1 → 0.7529 → 225.
    fill(&mut t, Blend::Additive, linear_rgba(0.25, 0.0, 0.5, 1.0));
    let want = |c: f32| soft_raster::encode_srgb8(typed_math::srgb8_decode(188) + c);
    assert_eq!(
        srgb_pixel(&t, 15, 15),
        [want(0.25), want(0.0), want(0.5), 255]
    );
    assert_eq!(want(0.25), 225);
    // Sources clamp to [0, 1] as for a UNORM attachment.
    fill(&mut t, Blend::Replace, linear_rgba(4.0, -1.0, 0.5, 2.0));
    assert_eq!(srgb_pixel(&t, 0, 0), [255, 0, 188, 255]);
}

#[test]
fn float_target_blends_without_clamping() {
    let mut t = Target::new(S, S, ColorFormat::Rgba32Float).unwrap();
    t.clear(linear_rgba(0.2, 0.4, 0.6, 1.0), 1.0);
    fill(&mut t, Blend::AlphaOver, linear_rgba(1.0, 0.0, 0.0, 0.25));
    let c = t.color_at(5, 5).unwrap().to_array();
    let want = [0.25 + 0.2 * 0.75, 0.4 * 0.75, 0.6 * 0.75, 0.25 + 0.75];
    for k in 0..4 {
        assert!((c[k] - want[k]).abs() < 1e-6, "{c:?} vs {want:?}");
    }
    fill(&mut t, Blend::Additive, linear_rgba(2.0, 1.0, 0.0, 0.5));
    let c = t.color_at(9, 2).unwrap().to_array();
    let want = [want[0] + 1.0, want[1] + 0.5, want[2], want[3] + 0.5];
    for k in 0..4 {
        assert!((c[k] - want[k]).abs() < 1e-6, "{c:?} vs {want:?}");
    }
    assert!(c[0] > 1.0, "no clamping on float targets");
}

#[test]
fn discard_writes_neither_colour_nor_depth() {
    for format in [ColorFormat::Rgba8Srgb, ColorFormat::Rgba32Float] {
        let mut t = Target::new(S, S, format).unwrap();
        t.clear(linear_rgba(0.0, 0.0, 1.0, 1.0), 1.0);
        let v = [
            screen_to_clip(-1.0, -1.0, 0.25, 1.0, S, S),
            screen_to_clip(3.0 * S as f32, -1.0, 0.25, 1.0, S, S),
            screen_to_clip(-1.0, 3.0 * S as f32, 0.25, 1.0, S, S),
        ];
        let state = PipelineState {
            cull: CullMode::None,
            ..PipelineState::default()
        };
        // Discard the left half.
        let s = Rasterizer::<f32>::new()
            .draw(
                &mut t,
                &state,
                &v,
                &[0, 1, 2],
                |p| (*p, 0.0),
                |f| (f.position.x() > 8.0).then(|| linear_rgba(1.0, 0.0, 0.0, 1.0)),
            )
            .unwrap();
        assert_eq!(s.fragments_shaded, (S * S) as u64);
        assert_eq!(s.fragments_discarded, (S * S / 2) as u64);
        assert_eq!(s.fragments_written, (S * S / 2) as u64);
        for y in 0..S {
            for x in 0..S {
                let (c, d) = (t.color_at(x, y).unwrap(), t.depth_at(x, y).unwrap());
                if x < 8 {
                    assert_eq!((c.r(), c.b(), d), (0.0, 1.0, 1.0), "{format:?} ({x}, {y})");
                } else {
                    assert_eq!((c.r(), c.b()), (1.0, 0.0), "{format:?} ({x}, {y})");
                    assert!((d - 0.25).abs() < 1e-6, "{format:?} ({x}, {y}): depth {d}");
                }
            }
        }
    }
}
