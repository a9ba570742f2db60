//! Exposure and tone curves: the formulas, the default leaving colours
//! untouched, validation, and the WGSL entry point applying the curve.

use shaders::tone::{
    MAX_EXPOSURE_EV, TONE_ACES_FITTED, TONE_NONE, TONE_REINHARD, exposure_scale, tone_map,
};
use shaders::{Camera, Program, Scene, SceneError, Shading, ToneMapping};
use typed_math::{Color, LinearRgba, Point3, degs};

fn frame(tone: ToneMapping, ev: f32) -> shaders::FrameUniforms {
    let camera = Camera::look_at(Point3::new(0.0, 0.0, 3.0), Point3::ORIGIN, degs(45.0), 8, 8)
        .expect("camera");
    let mut scene = Scene::new(camera);
    scene.tone_mapping = tone;
    scene.exposure = ev;
    scene.frame_uniforms().expect("valid scene")
}

#[test]
fn codes_are_the_shader_constants() {
    assert_eq!(ToneMapping::None.code(), TONE_NONE);
    assert_eq!(ToneMapping::Reinhard.code(), TONE_REINHARD);
    assert_eq!(ToneMapping::AcesFitted.code(), TONE_ACES_FITTED);
    assert_eq!(
        frame(ToneMapping::AcesFitted, 1.0).tone_mapping,
        TONE_ACES_FITTED
    );
    assert_eq!(frame(ToneMapping::None, 1.0).exposure_scale, 2.0);
}

#[test]
fn the_default_leaves_every_colour_bit_identical() {
    let camera =
        Camera::look_at(Point3::new(0.0, 0.0, 3.0), Point3::ORIGIN, degs(45.0), 8, 8).unwrap();
    let scene = Scene::new(camera);
    assert_eq!(scene.tone_mapping, ToneMapping::None);
    assert_eq!(scene.exposure, 0.0);
    let f = scene.frame_uniforms().unwrap();
    for v in [0.0, 1e-30, 0.1, 0.5, 0.999, 1.0, 3.7, 1e20] {
        let c = Color::<LinearRgba>::new(v, v * 0.5, v * 0.25, 0.3);
        assert_eq!(
            tone_map(&f, c).to_array().map(f32::to_bits),
            c.to_array().map(f32::to_bits)
        );
    }
}

#[test]
fn reinhard_is_x_over_one_plus_x_after_exposure() {
    let f = frame(ToneMapping::Reinhard, -1.0);
    let out = tone_map(&f, Color::<LinearRgba>::new(2.0, 6.0, 0.0, 0.5)).to_array();
    // x = c · 2⁻¹ = (1, 3, 0); x / (1 + x) = (1/2, 3/4, 0); alpha kept.
    assert_eq!(out, [0.5, 0.75, 0.0, 0.5]);
}

#[test]
fn aces_fitted_matches_the_formula_and_saturates_only_far_above_one() {
    let f = frame(ToneMapping::AcesFitted, 0.0);
    let aces = |x: f32| {
        let y = (x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14);
        y.clamp(0.0, 1.0)
    };
    for x in [0.0, 0.05, 0.18, 0.5, 1.0, 2.0, 4.0] {
        let out = tone_map(&f, Color::<LinearRgba>::new(x, x, x, 1.0)).r();
        assert!((out - aces(x)).abs() <= 1e-6, "x {x}: {out} vs {}", aces(x));
        assert!(out < 1.0, "x {x} already white");
    }
    assert_eq!(
        tone_map(&f, Color::<LinearRgba>::new(100.0, 0.0, 0.0, 1.0)).r(),
        1.0
    );
}

#[test]
fn curves_are_monotonic_and_stay_in_the_unit_range() {
    for tone in [ToneMapping::Reinhard, ToneMapping::AcesFitted] {
        let f = frame(tone, 0.0);
        let mut last = -1.0;
        for i in 0..2000 {
            let x = i as f32 * 0.01;
            let y = tone_map(&f, Color::<LinearRgba>::new(x, x, x, 1.0)).r();
            assert!((0.0..=1.0).contains(&y), "{tone:?} at {x}: {y}");
            assert!(y >= last, "{tone:?} decreases at {x}: {y} < {last}");
            last = y;
        }
    }
}

#[test]
fn exposure_out_of_range_is_an_error() {
    assert_eq!(exposure_scale(MAX_EXPOSURE_EV).unwrap(), 2f32.powi(64));
    let camera =
        Camera::look_at(Point3::new(0.0, 0.0, 3.0), Point3::ORIGIN, degs(45.0), 8, 8).unwrap();
    for ev in [f32::NAN, f32::INFINITY, -f32::INFINITY, 64.5, -1000.0] {
        let mut scene = Scene::new(camera);
        scene.exposure = ev;
        let err = scene.validate().unwrap_err();
        assert!(
            matches!(err, SceneError::InvalidExposure { .. }),
            "{ev}: {err:?}"
        );
        assert!(err.to_string().contains("exposure"), "{err}");
    }
}

#[test]
fn every_fragment_entry_point_applies_the_curve() {
    for shading in Shading::ALL {
        let wgsl = shading.program().wgsl();
        assert!(wgsl.contains("fn tone_map("), "{shading:?}");
        let fs = &wgsl[wgsl.find("fn fs_main").expect("entry point")..];
        assert!(fs.contains("return tone_map("), "{shading:?}: {fs}");
    }
    let wgsl = shaders::shading::lambert::Shader::wgsl();
    assert_eq!(wgsl.matches("fn tone_map(").count(), 1);
}
