//! Robustness: random triangles with NaN, ±inf, huge, tiny, degenerate and
//! w ≤ 0 coordinates never panic, keep the stats partition and give finite
//! colours; bad index buffers and target sizes are errors with messages.

mod common;

use common::*;
use proptest::prelude::*;
use soft_raster::{
    Blend, ColorFormat, CullMode, DepthCompare, DrawError, Interpolation, PipelineState,
    Rasterizer, Target,
};
use typed_math::{ClipPoint, linear_rgba};

fn coord() -> impl Strategy<Value = f32> {
    prop_oneof![
        4 => -2.0f32..2.0,
        1 => Just(0.0f32),
        1 => Just(f32::NAN),
        1 => Just(f32::INFINITY),
        1 => Just(f32::NEG_INFINITY),
        1 => prop_oneof![Just(1e30f32), Just(-1e30), Just(f32::MAX), Just(-f32::MAX), Just(1e6), Just(-3e7)],
        1 => prop_oneof![Just(1e-30f32), Just(-1e-38), Just(f32::MIN_POSITIVE), Just(1e-7)],
        1 => any::<f32>(),
    ]
}

fn vertex() -> impl Strategy<Value = (ClipPoint, (f32, f32))> {
    (
        coord(),
        coord(),
        coord(),
        prop_oneof![3 => 0.1f32..4.0, 2 => coord()],
        0.0f32..1.0,
        0.0f32..1.0,
    )
        .prop_map(|(x, y, z, w, u, v)| (ClipPoint::new(x, y, z, w), (u, v)))
}

fn size() -> impl Strategy<Value = (u32, u32)> {
    prop_oneof![
        Just((7, 5)),
        Just((1, 1)),
        Just((130, 67)),
        Just((64, 64)),
        (1u32..80, 1u32..80)
    ]
}

fn state() -> impl Strategy<Value = PipelineState> {
    (
        prop_oneof![
            Just(CullMode::None),
            Just(CullMode::Back),
            Just(CullMode::Front)
        ],
        prop_oneof![
            Just(DepthCompare::Less),
            Just(DepthCompare::Always),
            Just(DepthCompare::GreaterEqual)
        ],
        any::<bool>(),
        prop_oneof![
            Just(Blend::Replace),
            Just(Blend::AlphaOver),
            Just(Blend::Additive)
        ],
        prop_oneof![
            Just(Interpolation::Perspective),
            Just(Interpolation::Linear),
            Just(Interpolation::Flat)
        ],
    )
        .prop_map(
            |(cull, depth_compare, depth_write, blend, interpolation)| PipelineState {
                cull,
                depth_compare,
                depth_write,
                blend,
                interpolation,
                ..PipelineState::default()
            },
        )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn random_triangles_never_panic(
        verts in prop::collection::vec(vertex(), 3..24),
        picks in prop::collection::vec(any::<prop::sample::Index>(), 3..60),
        (w, h) in size(),
        state in state(),
        float in any::<bool>(),
        threads in 1usize..4,
    ) {
        let n = picks.len() / 3 * 3;
        let idx: Vec<u32> = picks[..n].iter().map(|i| i.index(verts.len()) as u32).collect();
        let format = if float { ColorFormat::Rgba32Float } else { ColorFormat::Rgba8Srgb };
        let mut t = Target::new(w, h, format).unwrap();
        let mut r = Rasterizer::<(f32, f32)>::with_threads(threads).unwrap();
        let stats = r
            .draw(&mut t, &state, &verts, &idx, |v| *v, |f| {
                // Varyings interpolate values in [0, 1]: they must stay finite.
                let (u, v) = f.varyings;
                assert!(u.is_finite() && v.is_finite(), "non-finite varyings {u} {v}");
                assert!((0.0..=1.0).contains(&f.depth), "depth {}", f.depth);
                Some(linear_rgba(u, v, 0.5, 0.75))
            })
            .unwrap();
        assert_partition(&stats);
        prop_assert_eq!(stats.triangles_submitted, (n / 3) as u64);
        prop_assert_eq!(stats.vertices_shaded, verts.len() as u64);
        prop_assert!(stats.fragments_written <= stats.fragments_shaded);
        for y in 0..h {
            for x in 0..w {
                let c = t.color_at(x, y).unwrap();
                prop_assert!(c.to_array().iter().all(|v| v.is_finite()), "{:?}", c);
                let d = t.depth_at(x, y).unwrap();
                prop_assert!((0.0..=1.0).contains(&d), "depth {}", d);
            }
        }
    }
}

#[test]
fn bad_index_buffers_are_errors_with_messages() {
    let verts = [(ClipPoint::new(0.0, 0.0, 0.5, 1.0), 0.0f32); 3];
    let mut t = Target::new(8, 8, ColorFormat::Rgba8Srgb).unwrap();
    let mut r = Rasterizer::<f32>::new();
    let st = PipelineState::default();
    let e = r
        .draw(&mut t, &st, &verts, &[0, 1, 2, 3, 1, 2], |v| *v, |_| None)
        .unwrap_err();
    assert_eq!(
        e,
        DrawError::IndexOutOfRange {
            position: 3,
            index: 3,
            vertex_count: 3
        }
    );
    assert_eq!(
        e.to_string(),
        "index 3 at position 3 is out of range: the vertex buffer has 3 vertices"
    );
    let e = r
        .draw(&mut t, &st, &verts, &[0, 1, 2, 0], |v| *v, |_| None)
        .unwrap_err();
    assert_eq!(
        e,
        DrawError::IndexCount {
            count: 4,
            per_primitive: 3
        }
    );
    assert!(e.to_string().contains("4 indices"), "{e}");
    let e = r
        .draw(&mut t, &st, &verts[..0], &[0, 0, 0], |v| *v, |_| None)
        .unwrap_err();
    assert!(matches!(
        e,
        DrawError::IndexOutOfRange {
            vertex_count: 0,
            ..
        }
    ));
    // Empty draws are fine and do nothing.
    let s = r
        .draw(&mut t, &st, &verts[..0], &[], |v| *v, |_| None)
        .unwrap();
    assert_eq!(s, soft_raster::Stats::default());
}

#[test]
fn zero_and_oversized_targets_are_errors() {
    for (w, h) in [
        (0, 0),
        (0, 5),
        (5, 0),
        (shaders::image::MAX_IMAGE_SIDE + 1, 1),
    ] {
        let e = Target::new(w, h, ColorFormat::Rgba8Srgb).unwrap_err();
        assert_eq!(
            e,
            DrawError::InvalidTargetSize {
                width: w,
                height: h
            }
        );
        let expected = if w == 0 || h == 0 {
            "both sides must be at least 1"
        } else {
            "is too large: sides may be at most 32768 pixels"
        };
        assert!(e.to_string().contains(expected), "{e}");
    }
    assert!(Target::new(1, 1, ColorFormat::Rgba32Float).is_ok());
}
