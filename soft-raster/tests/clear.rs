//! `Target::clear` is written lazily, tile by tile: every way of reading a
//! target (pixels, depth, samples, the image) and every way of drawing
//! (triangles, lines, 4× MSAA) sees the last clear in the tiles nothing
//! drew into, and the drawn pixels on top of it in the others.

mod common;

use common::*;
use soft_raster::{ColorFormat, CullMode, PipelineState, Rasterizer, Target};
use typed_math::{ClipPoint, Color, LinearRgba, linear_rgba};

/// 200 × 150 pixels: 4 × 3 tiles of 64, the last ones partial.
const W: u32 = 200;
const H: u32 = 150;

fn red() -> Color<LinearRgba> {
    linear_rgba(1.0, 0.0, 0.0, 1.0)
}

fn blue() -> Color<LinearRgba> {
    linear_rgba(0.0, 0.0, 1.0, 1.0)
}

/// A small triangle inside the first tile, at depth 0.5.
fn small_triangle() -> Vec<(ClipPoint, Color<LinearRgba>)> {
    let p = |x, y| screen_to_clip(x, y, 0.5, 1.0, W, H);
    vec![
        (p(2.0, 2.0), red()),
        (p(40.0, 3.0), red()),
        (p(3.0, 40.0), red()),
    ]
}

fn draw_triangle(target: &mut Target) {
    Rasterizer::<Color<LinearRgba>>::new()
        .draw(
            target,
            &PipelineState {
                cull: CullMode::None,
                ..PipelineState::default()
            },
            &small_triangle(),
            &[0, 1, 2],
            |v| *v,
            |f| Some(f.varyings),
        )
        .unwrap();
}

fn assert_cleared(target: &Target, x: u32, y: u32, color: [u8; 4], depth: f32) {
    let image = target.to_image().unwrap();
    assert_eq!(
        image.pixel(x, y).unwrap().to_array(),
        color,
        "image at ({x}, {y})"
    );
    assert_eq!(target.depth_at(x, y), Some(depth), "depth at ({x}, {y})");
    for s in 0..target.samples() {
        assert_eq!(
            target.sample_depth_at(x, y, s),
            Some(depth),
            "sample {s} at ({x}, {y})"
        );
    }
    let c = target.color_at(x, y).unwrap().to_srgb8();
    assert_eq!(c.to_array(), color, "colour at ({x}, {y})");
}

#[test]
fn a_cleared_target_reads_as_cleared_before_and_after_a_draw() {
    for samples in [1, 4] {
        for format in [ColorFormat::Rgba8Srgb, ColorFormat::Rgba32Float] {
            let mut t = Target::with_samples(W, H, format, samples).unwrap();
            // Nothing drawn yet: the clear everywhere, the last corner too.
            t.clear(blue(), 0.75);
            assert_cleared(&t, 0, 0, [0, 0, 255, 255], 0.75);
            assert_cleared(&t, W - 1, H - 1, [0, 0, 255, 255], 0.75);
            // A draw into one tile: the triangle there, the clear around it
            // and in every other tile.
            draw_triangle(&mut t);
            assert_eq!(t.depth_at(5, 5), Some(0.5), "{samples} samples, {format:?}");
            assert_eq!(
                t.to_image().unwrap().pixel(5, 5).unwrap().to_array(),
                [255, 0, 0, 255]
            );
            assert_cleared(&t, 60, 60, [0, 0, 255, 255], 0.75);
            assert_cleared(&t, 130, 100, [0, 0, 255, 255], 0.75);
            assert_cleared(&t, W - 1, H - 1, [0, 0, 255, 255], 0.75);
            // A second clear replaces the first and the drawing.
            t.clear(red(), 0.25);
            assert_cleared(&t, 5, 5, [255, 0, 0, 255], 0.25);
            assert_cleared(&t, 130, 100, [255, 0, 0, 255], 0.25);
        }
    }
}

#[test]
fn lines_draw_over_a_pending_clear() {
    let mut t = Target::new(W, H, ColorFormat::Rgba8Srgb).unwrap();
    t.clear(blue(), 1.0);
    let p = |x, y| screen_to_clip(x, y, 0.5, 1.0, W, H);
    Rasterizer::<Color<LinearRgba>>::new()
        .draw_lines(
            &mut t,
            &PipelineState::default(),
            &[(p(10.5, 100.5), red()), (p(190.5, 100.5), red())],
            &[0, 1],
            |v| *v,
            |f| Some(f.varyings),
        )
        .unwrap();
    let image = t.to_image().unwrap();
    assert_eq!(image.pixel(100, 100).unwrap().to_array(), [255, 0, 0, 255]);
    assert_eq!(t.depth_at(100, 100), Some(0.5));
    // The rest of the line's tiles and the others: the clear.
    assert_cleared(&t, 100, 90, [0, 0, 255, 255], 1.0);
    assert_cleared(&t, 5, 5, [0, 0, 255, 255], 1.0);
}

#[test]
fn a_depth_only_target_keeps_depth_and_has_no_colour() {
    let mut t = Target::new(W, H, ColorFormat::DepthOnly).unwrap();
    assert_eq!(t.format(), ColorFormat::DepthOnly);
    t.clear(blue(), 0.75);
    draw_triangle(&mut t);
    assert_eq!(t.depth_at(5, 5), Some(0.5));
    assert_eq!(t.depth_at(130, 100), Some(0.75));
    assert_eq!(t.color_at(5, 5), None);
    assert_eq!(t.sample_color_at(5, 5, 0), None);
    let image = t.to_image().unwrap();
    assert!(image.pixels().iter().all(|p| p.to_array() == [0, 0, 0, 0]));
}
