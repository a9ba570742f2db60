//! 4× multisampling: coverage and depth per sample at the Vulkan standard
//! locations, one fragment per pixel and triangle, resolve in linear light.

use shaders::{Backend, Camera, FragmentInput, Scene, SceneError};
use soft_raster::backend::SoftError;
use soft_raster::msaa::SAMPLE_LOCATIONS_4X;
use soft_raster::{
    Blend, ColorFormat, CullMode, DepthCompare, DrawError, PipelineState, Rasterizer, SoftBackend,
    Target,
};
use typed_math::{ClipPoint, Color, LinearRgba, Point3, degs, linear_rgba};

/// Clip position of pixel coordinates (x, y) on a w × h target.
fn px(x: f32, y: f32, z: f32, (w, h): (u32, u32)) -> ClipPoint {
    ClipPoint::new(2.0 * x / w as f32 - 1.0, 1.0 - 2.0 * y / h as f32, z, 1.0)
}

fn counting() -> PipelineState {
    PipelineState {
        cull: CullMode::None,
        depth_compare: DepthCompare::Always,
        depth_write: false,
        blend: Blend::Additive,
        ..PipelineState::default()
    }
}

/// Whether the sample at (sx, sy) lies inside the triangle by the top-left
/// rule, evaluated exactly on the 1/256 grid (the reference).
fn inside(t: [[f32; 2]; 3], sx: f32, sy: f32) -> bool {
    let f = |v: f32| (v * 256.0).round() as i64;
    let (px, py) = (f(sx), f(sy));
    let p = t.map(|v| [f(v[0]), f(v[1])]);
    let area =
        (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]);
    let p = if area < 0 { [p[0], p[2], p[1]] } else { p };
    (0..3).all(|i| {
        let (a, b) = (p[(i + 1) % 3], p[(i + 2) % 3]);
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let e = dx * (py - a[1]) - dy * (px - a[0]);
        let top_left = dy < 0 || (dy == 0 && dx > 0);
        e > 0 || (e == 0 && top_left)
    })
}

#[test]
fn a_tiled_mesh_covers_every_sample_once_and_matches_the_exact_reference() {
    let size = (37u32, 23u32);
    let mut target = Target::with_samples(size.0, size.1, ColorFormat::Rgba32Float, 4).unwrap();
    // A jittered grid of triangles on odd sub-pixel positions.
    let (nx, ny) = (7, 5);
    let mut verts = Vec::new();
    let mut state = 0x2545_f491_4f6c_dd1du64;
    let mut rnd = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 40) as f32 / (1u64 << 24) as f32
    };
    for j in 0..=ny {
        for i in 0..=nx {
            let jitter = |r: f32, edge: bool| if edge { 0.0 } else { (r - 0.5) * 2.4 };
            let x = i as f32 * size.0 as f32 / nx as f32 + jitter(rnd(), i == 0 || i == nx);
            let y = j as f32 * size.1 as f32 / ny as f32 + jitter(rnd(), j == 0 || j == ny);
            verts.push([(x * 256.0).round() / 256.0, (y * 256.0).round() / 256.0]);
        }
    }
    let mut tris = Vec::new();
    for j in 0..ny {
        for i in 0..nx {
            let k = j * (nx + 1) + i;
            tris.push([k, k + 1, k + nx + 2]);
            tris.push([k, k + nx + 2, k + nx + 1]);
        }
    }
    let clip: Vec<_> = verts.iter().map(|v| px(v[0], v[1], 0.5, size)).collect();
    let indices: Vec<u32> = tris.iter().flatten().map(|&i| i as u32).collect();
    let stats = Rasterizer::new()
        .draw(
            &mut target,
            &counting(),
            &clip,
            &indices,
            |p| (*p, 0.0f32),
            |_| Some(linear_rgba(1.0, 0.0, 0.0, 1.0)),
        )
        .unwrap();
    for y in 0..size.1 {
        for x in 0..size.0 {
            for (s, loc) in SAMPLE_LOCATIONS_4X.iter().enumerate() {
                let (sx, sy) = (x as f32 + loc[0], y as f32 + loc[1]);
                let expected = tris
                    .iter()
                    .filter(|t| inside(t.map(|i| verts[i]), sx, sy))
                    .count();
                let got = target.sample_color_at(x, y, s as u32).unwrap().r();
                assert_eq!(got, expected as f32, "pixel ({x}, {y}) sample {s}");
                assert_eq!(expected, 1, "the grid tiles the target");
            }
        }
    }
    // One fragment per pixel and triangle, whatever its samples.
    assert!(stats.fragments_shaded >= u64::from(size.0 * size.1));
    assert!(stats.fragments_shaded < 4 * u64::from(size.0 * size.1));
}

#[test]
fn an_edge_resolves_in_linear_light_and_shades_once_at_the_centre() {
    let size = (8u32, 8u32);
    let mut target = Target::with_samples(size.0, size.1, ColorFormat::Rgba8Srgb, 4).unwrap();
    target.clear(linear_rgba(0.0, 0.0, 0.0, 1.0), 1.0);
    // A vertical edge at x = 4.5: pixel 4's samples at x 4.125 and 4.375
    // are inside, 4.625 and 4.875 outside.
    let v = [
        px(0.0, 0.0, 0.5, size),
        px(4.5, 0.0, 0.5, size),
        px(4.5, 8.0, 0.5, size),
        px(0.0, 8.0, 0.5, size),
    ];
    let positions = std::sync::Mutex::new(Vec::new());
    let stats = Rasterizer::new()
        .draw_batched(
            &mut target,
            &PipelineState {
                cull: CullMode::None,
                ..PipelineState::default()
            },
            &v,
            &[0, 1, 2, 0, 2, 3],
            |b: &[ClipPoint], out: &mut Vec<(ClipPoint, f32)>| {
                out.extend(b.iter().map(|p| (*p, 0.0)))
            },
            |inputs: &[FragmentInput], _: &[f32], out: &mut [Color<LinearRgba>]| {
                positions
                    .lock()
                    .unwrap()
                    .extend(inputs.iter().map(|i| (i.position.x(), i.position.y())));
                out.fill(linear_rgba(1.0, 1.0, 1.0, 1.0));
                0
            },
        )
        .unwrap();
    let image = target.to_image().unwrap();
    for y in 0..8 {
        assert_eq!(image.pixel(3, y).unwrap().r(), 255);
        // Half the samples white, half black: half the light, code 188.
        assert_eq!(image.pixel(4, y).unwrap().r(), 188, "row {y}");
        assert_eq!(image.pixel(5, y).unwrap().r(), 0);
        assert_eq!(target.color_at(4, y).unwrap().r(), 0.5);
    }
    // 5 × 8 pixels, each shaded once, at its centre (the diagonal's pixels
    // belong to one triangle or both).
    let positions = positions.into_inner().unwrap();
    assert!(
        positions
            .iter()
            .all(|(x, y)| x.fract() == 0.5 && y.fract() == 0.5)
    );
    let mut unique = positions.clone();
    unique.sort_by(|a, b| a.partial_cmp(b).unwrap());
    unique.dedup();
    assert_eq!(unique.len(), 40);
    assert_eq!(stats.fragments_shaded as usize, positions.len());
}

#[test]
fn depth_is_tested_per_sample() {
    let size = (4u32, 4u32);
    let mut target = Target::with_samples(size.0, size.1, ColorFormat::Rgba32Float, 4).unwrap();
    let state = PipelineState {
        cull: CullMode::None,
        ..PipelineState::default()
    };
    let full = [
        px(-1.0, -1.0, 0.5, size),
        px(9.0, -1.0, 0.5, size),
        px(-1.0, 9.0, 0.5, size),
    ];
    // A far surface everywhere, then a near one over the left half of
    // pixel column 2 (x < 2.5): only the samples left of 2.5 change.
    let near = [
        px(-1.0, -1.0, 0.25, size),
        px(2.5, -1.0, 0.25, size),
        px(2.5, 9.0, 0.25, size),
        px(-1.0, 9.0, 0.25, size),
    ];
    let mut raster = Rasterizer::new();
    let red = |_: &_| Some(linear_rgba(1.0, 0.0, 0.0, 1.0));
    let green = |_: &_| Some(linear_rgba(0.0, 1.0, 0.0, 1.0));
    raster
        .draw(
            &mut target,
            &state,
            &full,
            &[0, 1, 2],
            |p| (*p, 0.0f32),
            red,
        )
        .unwrap();
    raster
        .draw(
            &mut target,
            &state,
            &near,
            &[0, 1, 2, 0, 2, 3],
            |p| (*p, 0.0f32),
            green,
        )
        .unwrap();
    // Drawn again at the far depth: fails where the near one won.
    raster
        .draw(
            &mut target,
            &state,
            &full,
            &[0, 1, 2],
            |p| (*p, 0.0f32),
            red,
        )
        .unwrap();
    for (s, loc) in SAMPLE_LOCATIONS_4X.iter().enumerate() {
        let c = target.sample_color_at(2, 1, s as u32).unwrap();
        let d = target.sample_depth_at(2, 1, s as u32).unwrap();
        if 2.0 + loc[0] < 2.5 {
            assert_eq!((c.g(), d), (1.0, 0.25), "sample {s}");
        } else {
            assert_eq!((c.r(), d), (1.0, 0.5), "sample {s}");
        }
    }
    assert_eq!(target.color_at(2, 1).unwrap().g(), 0.5);
}

#[test]
fn lines_and_blending_work_on_four_samples() {
    let size = (8u32, 4u32);
    let mut target = Target::with_samples(size.0, size.1, ColorFormat::Rgba32Float, 4).unwrap();
    let v = [px(0.5, 1.5, 0.5, size), px(6.5, 1.5, 0.5, size)];
    let stats = Rasterizer::new()
        .draw_lines(
            &mut target,
            &counting(),
            &v,
            &[0, 1],
            |p| (*p, 0.0f32),
            |_| Some(linear_rgba(0.5, 0.0, 0.0, 1.0)),
        )
        .unwrap();
    assert_eq!(stats.fragments_written, 6);
    for x in 0..6 {
        // Every sample of a line pixel, blended additively.
        for s in 0..4 {
            assert_eq!(target.sample_color_at(x, 1, s).unwrap().r(), 0.5);
        }
    }
    assert_eq!(target.color_at(6, 1).unwrap().r(), 0.0);
}

#[test]
fn sample_counts_other_than_1_or_4_are_errors() {
    for bad in [0, 2, 3, 8] {
        assert_eq!(
            Target::with_samples(4, 4, ColorFormat::Rgba8Srgb, bad).unwrap_err(),
            DrawError::InvalidSamples { samples: bad }
        );
    }
    let camera =
        Camera::look_at(Point3::new(0.0, 0.0, 3.0), Point3::ORIGIN, degs(45.0), 8, 8).unwrap();
    let mut scene = Scene::new(camera);
    scene.samples = 2;
    match SoftBackend::new().render(&scene) {
        Err(SoftError::Scene(SceneError::InvalidSamples { samples: 2 })) => {}
        other => panic!("expected InvalidSamples, got {other:?}"),
    }
    scene.samples = 4;
    let image = SoftBackend::new().render(&scene).unwrap();
    assert_eq!((image.width(), image.height()), (8, 8));
}
