//! The user materials of `examples::materials`: their generated WGSL
//! validates with naga, and the CPU backend draws them as the formulas say.
//! (Both backends agreeing is checked by the cross-backend tests.)

use examples::materials::{self, toon, wave, wood};
use shaders::program::validate_wgsl;
use shaders::{Backend, Program};

#[test]
fn the_generated_wgsl_of_every_user_material_validates() {
    for (name, source) in [
        ("toon", toon::Shader::wgsl()),
        ("wood", wood::Shader::wgsl()),
        ("wave", wave::Shader::wgsl()),
    ] {
        if let Err(e) = validate_wgsl(&source) {
            panic!("{name}: invalid WGSL\n{e}\n{source}");
        }
    }
    // The uniform block is bound where the vertex and fragment stages
    // read it, and the wave's time reaches the vertex stage.
    let wave_wgsl = wave::Shader::wgsl();
    assert!(wave_wgsl.contains("@group(1) @binding(1) var<uniform> material: WaveParams;"));
    assert!(wave_wgsl.contains("material.speed * material.time"));
}

fn covered(image: &shaders::Image, clear: [u8; 4]) -> usize {
    image
        .pixels()
        .iter()
        .filter(|p| p.to_array() != clear)
        .count()
}

#[cfg(feature = "soft")]
#[test]
fn every_user_material_renders_on_the_cpu() {
    let mut cpu = soft_raster::SoftBackend::new();
    for name in materials::SCENES {
        let scene = materials::scene(name, 96, 72, 0.75).unwrap().unwrap();
        let clear = scene.clear_color.to_srgb8().to_array();
        let image = cpu.render(&scene).unwrap();
        let share = covered(&image, clear) as f64 / (96.0 * 72.0);
        assert!(share > 0.2, "{name}: only {share:.3} of the image drawn");
    }
}

#[cfg(feature = "soft")]
#[test]
fn the_wave_moves_with_its_time_uniform() {
    let mut cpu = soft_raster::SoftBackend::new();
    let mut at = |t| {
        let scene = materials::scene("wave_material", 96, 72, t)
            .unwrap()
            .unwrap();
        cpu.render(&scene).unwrap()
    };
    let (a, b, a_again) = (at(0.0), at(0.4), at(0.0));
    assert_eq!(a.pixels(), a_again.pixels(), "same time, same image");
    let changed = a
        .pixels()
        .iter()
        .zip(b.pixels())
        .filter(|(x, y)| x != y)
        .count();
    assert!(
        changed > 500,
        "only {changed} pixels changed between t = 0 and 0.4"
    );
}

#[cfg(feature = "soft")]
#[test]
fn toon_shading_has_few_distinct_diffuse_levels() {
    // Without a rim (power → ∞) a toon sphere lit by one white light shows
    // at most `bands` + 1 distinct colours.
    use std::sync::Arc;
    use typed_math::{Dir3, Mat4, Point3, degs, linear_rgb, linear_rgba};
    let camera = shaders::Camera::look_at(
        Point3::new(0.0, 0.0, 3.0),
        Point3::ORIGIN,
        degs(45.0),
        64,
        64,
    )
    .unwrap();
    let mut scene = shaders::Scene::new(camera);
    scene.ambient = linear_rgb(0.0, 0.0, 0.0);
    scene.add_light(shaders::Light::Directional {
        direction: Dir3::NEG_Z,
        color: linear_rgb(1.0, 1.0, 1.0),
        intensity: 1.0,
    });
    scene.add(shaders::Instance {
        mesh: Arc::new(shaders::generate::uv_sphere(1.0, 48, 24).unwrap()),
        transform: Mat4::IDENTITY,
        material: shaders::Material::custom::<toon::Shader>(toon::ToonParams {
            base: linear_rgba(1.0, 1.0, 1.0, 1.0),
            rim_color: linear_rgb(0.0, 0.0, 0.0),
            bands: 3.0,
            rim_power: 1.0,
            _pad0: 0.0,
            _pad1: 0.0,
            _pad2: 0.0,
        }),
    });
    let image = soft_raster::SoftBackend::new().render(&scene).unwrap();
    let clear = scene.clear_color.to_srgb8().to_array();
    let mut counts = std::collections::HashMap::<[u8; 4], usize>::new();
    for p in image
        .pixels()
        .iter()
        .map(|p| p.to_array())
        .filter(|p| *p != clear)
    {
        *counts.entry(p).or_default() += 1;
    }
    let covered: usize = counts.values().sum();
    let mut by_count: Vec<usize> = counts.into_values().collect();
    by_count.sort_unstable_by(|a, b| b.cmp(a));
    // Levels 0, 1/3, 2/3 (and 1 at the centre) hold almost every pixel; only
    // the narrow smooth steps between bands have other colours.
    let in_bands: usize = by_count.iter().take(4).sum();
    assert!(
        in_bands as f64 > 0.85 * covered as f64,
        "{in_bands} of {covered} pixels in the 4 most common colours"
    );
    // Without banding a lit sphere would show a smooth ramp of many colours.
    assert!(by_count.len() > 3);
}

#[cfg(feature = "soft")]
#[test]
fn lines_are_as_wide_as_asked_and_survive_the_near_plane() {
    use shaders::lines::{Segment, line_mesh};
    use std::sync::Arc;
    use typed_math::{Mat4, Point3, degs, linear_rgba};
    let (w, h) = (64u32, 48u32);
    let render = |segments: &[Segment], width: f32| {
        let camera =
            shaders::Camera::look_at(Point3::new(0.0, 0.0, 4.0), Point3::ORIGIN, degs(45.0), w, h)
                .unwrap();
        let mut scene = shaders::Scene::new(camera);
        scene.add(shaders::Instance {
            mesh: Arc::new(line_mesh(segments).unwrap()),
            transform: Mat4::IDENTITY,
            material: shaders::Material::lines(width, w, h),
        });
        let image = soft_raster::SoftBackend::new().render(&scene).unwrap();
        let clear = scene.clear_color.to_srgb8();
        (image, clear)
    };
    let red = linear_rgba(1.0, 0.0, 0.0, 1.0);
    let horizontal = Segment {
        start: Point3::new(-1.0, 0.0, 0.0),
        end: Point3::new(1.0, 0.0, 0.0),
        color: red,
    };
    for width in [1.0, 3.0, 6.0] {
        let (image, clear) = render(&[horizontal], width);
        // The column through the middle crosses the line: `width` pixels.
        let column = (0..h)
            .filter(|&y| image.pixel(w / 2, y).unwrap() != clear)
            .count();
        assert_eq!(column as f32, width, "width {width}");
    }
    // From behind the eye to in front of it: the visible part is drawn.
    let through = Segment {
        start: Point3::new(0.3, -0.2, 10.0),
        end: Point3::new(0.3, -0.2, -3.0),
        color: red,
    };
    let (image, clear) = render(&[through], 2.0);
    assert!(image.pixels().iter().any(|p| *p != clear));
    // Wholly behind the eye: nothing.
    let behind = Segment {
        start: Point3::new(0.0, 0.0, 6.0),
        end: Point3::new(1.0, 0.0, 8.0),
        color: red,
    };
    let (image, clear) = render(&[behind], 2.0);
    assert!(image.pixels().iter().all(|p| *p == clear));
}

/// Every lane of a `#![wide]` user material's eight-lane stage against its
/// scalar stage, bit for bit (NaN equal to NaN), on varyings of a
/// pseudo-random stream with zeros, infinities and NaN mixed in, under
/// the lights of its scene.
fn lanes_match_scalar<P: Program>(scene: &shaders::Scene, params: P::Params) {
    use shaders::program::Varyings as _;
    use shaders::wide::LANES;
    use shaders::{FragmentInput, VaryingBlock};
    assert!(P::WIDE, "{} should be #![wide]", P::NAME);
    let frame = scene.frame_uniforms().expect("frame");
    let inst = scene
        .instance_uniforms(frame.world_to_clip)
        .expect("instances")[0];
    let mut state = 0x9E37_79B9u32;
    let mut float = || {
        state ^= state << 13;
        state ^= state >> 17;
        state ^= state << 5;
        match state % 23 {
            0 => 0.0,
            1 => f32::NAN,
            2 => f32::INFINITY,
            _ => (state >> 8) as f32 / (1u32 << 23) as f32 * 4.0 - 2.0,
        }
    };
    let input = FragmentInput {
        position: typed_math::Point2::new(0.5, 0.5),
        depth: 0.5,
        front_facing: true,
    };
    for _ in 0..64 {
        let blocks: [VaryingBlock; LANES] = core::array::from_fn(|_| {
            VaryingBlock(core::array::from_fn(|_| {
                glam::Vec4::new(float(), float(), float(), float())
            }))
        });
        let shadows = &shaders::shadow::ShadowMaps::NONE;
        let wide = P::fragment_lanes(
            &frame,
            &inst,
            &params,
            &[],
            shadows,
            &blocks,
            &[input; LANES],
        );
        for k in 0..LANES {
            let v = P::Varyings::from_block(&blocks[k]);
            let scalar = P::fragment(&frame, &inst, &params, &[], &v, &input);
            let same = wide[k]
                .to_array()
                .iter()
                .zip(scalar.to_array())
                .all(|(a, b)| a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()));
            assert!(same, "{} lane {k}: {:?} vs {scalar:?}", P::NAME, wide[k]);
        }
    }
}

#[test]
fn the_wide_user_materials_shade_every_lane_as_the_scalar_stage() {
    use typed_math::{linear_rgb, linear_rgba};
    lanes_match_scalar::<toon::Shader>(
        &materials::toon_scene(64, 48).expect("scene"),
        toon::ToonParams {
            base: linear_rgba(0.9, 0.3, 0.2, 1.0),
            rim_color: linear_rgb(0.2, 0.4, 1.0),
            bands: 4.0,
            rim_power: 3.0,
            _pad0: 0.0,
            _pad1: 0.0,
            _pad2: 0.0,
        },
    );
    lanes_match_scalar::<wood::Shader>(
        &materials::wood_scene(64, 48).expect("scene"),
        wood::WoodParams {
            light: linear_rgb(0.75, 0.5, 0.28),
            rings: 9.0,
            dark: linear_rgb(0.35, 0.18, 0.07),
            wobble: 0.35,
        },
    );
    lanes_match_scalar::<wave::Shader>(
        &materials::wave_scene(64, 48, 0.4).expect("scene"),
        wave::WaveParams {
            color: linear_rgb(0.05, 0.3, 0.45),
            time: 0.4,
            amplitude: 0.12,
            wave_number: 4.0,
            speed: 2.5,
            _pad: 0.0,
        },
    );
}
