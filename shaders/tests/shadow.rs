//! Shadow maps on the shaders side: the CPU comparison sampler, the
//! settings' validation, the light cameras in the frame uniforms, spot
//! lights, and the WGSL of the lookup and of the depth pass.

use std::sync::Arc;

use shaders::shadow::{MAX_SHADOW_MAP_SIZE, MAX_SHADOW_MAPS, NO_SHADOW, ShadowMaps, Shadows};
use shaders::uniforms::LIGHT_SPOT;
use shaders::{Camera, Instance, Light, Material, Scene, SceneError, Shading, Uv, generate};
use typed_math::{Dir3, Mat4, Point2, Point3, Vec3, degs, linear_rgb, linear_rgba};

fn uv(u: f32, v: f32) -> Point2<Uv> {
    Point2::new(u, v)
}

/// A 2×2 map: depth 0.25 on the left column, 0.75 on the right.
fn two_by_two() -> ShadowMaps {
    let mut maps = ShadowMaps::new(2, 1).unwrap();
    let index: Vec<usize> = (0..4).map(|i| maps.texel_index(i % 2, i / 2)).collect();
    let layer = maps.layer_mut(0).unwrap();
    for (i, d) in index.into_iter().zip([0.25, 0.75, 0.25, 0.75]) {
        layer[i] = d;
    }
    maps
}

#[test]
fn maps_are_stored_in_tiles_and_swap_whole_layers() {
    // 100² texels: 2 × 2 tiles of 64², every texel at its own index.
    let mut maps = ShadowMaps::new(100, 2).unwrap();
    let tile = (ShadowMaps::TILE * ShadowMaps::TILE) as usize;
    assert_eq!(maps.layer(0).unwrap().len(), 4 * tile);
    let mut seen = vec![false; 4 * tile];
    for y in 0..100 {
        for x in 0..100 {
            let i = maps.texel_index(x, y);
            assert!(
                !std::mem::replace(&mut seen[i], true),
                "({x}, {y}) shares {i}"
            );
        }
    }
    // A lookup reads the texel at its index: make (70, 10) the only one
    // nearer than 0.5 and look it up at its centre.
    let i = maps.texel_index(70, 10);
    let mut texels = vec![1.0; 4 * tile];
    texels[i] = 0.25;
    maps.swap_layer(1, &mut texels).unwrap();
    assert!(texels.iter().all(|&d| d == 1.0), "the old layer comes back");
    let centre = |t: u32| (t as f32 + 0.5) / 100.0;
    assert_eq!(maps.compare(1, uv(centre(70), centre(10)), 0.5), 0.0);
    assert_eq!(maps.compare(1, uv(centre(71), centre(10)), 0.5), 1.0);
    assert_eq!(maps.compare(0, uv(centre(70), centre(10)), 0.5), 1.0);
    // Only a buffer of the layer's length, and only an existing layer.
    assert!(maps.swap_layer(0, &mut vec![1.0; 100 * 100]).is_err());
    assert!(maps.swap_layer(2, &mut vec![1.0; 4 * tile]).is_err());
}

#[test]
fn comparison_is_reference_le_stored_per_texel() {
    let maps = two_by_two();
    // Texel centres: no blending. Left texel (0.25): lit only at or below.
    assert_eq!(maps.compare(0, uv(0.25, 0.25), 0.25), 1.0);
    assert_eq!(maps.compare(0, uv(0.25, 0.25), 0.2500001), 0.0);
    assert_eq!(maps.compare(0, uv(0.75, 0.75), 0.5), 1.0);
    assert_eq!(maps.compare(0, uv(0.75, 0.75), 0.8), 0.0);
}

#[test]
fn pcf_blends_the_four_comparisons_bilinearly() {
    let maps = two_by_two();
    // Reference 0.5: left texels shadow (0), right lit (1); between the
    // centres the result is the horizontal weight of the right texels.
    for (u, expected) in [
        (0.25, 0.0),
        (0.375, 0.25),
        (0.5, 0.5),
        (0.625, 0.75),
        (0.75, 1.0),
    ] {
        let got = maps.compare(0, uv(u, 0.5), 0.5);
        assert!((got - expected).abs() < 1e-6, "u {u}: {got} vs {expected}");
    }
    // Clamp to edge: beyond the outer texel centres nothing changes.
    assert_eq!(maps.compare(0, uv(0.0, 0.0), 0.5), 0.0);
    assert_eq!(maps.compare(0, uv(1.0, 1.0), 0.5), 1.0);
}

#[test]
fn a_missing_map_and_non_finite_coordinates_are_lit() {
    let maps = two_by_two();
    assert_eq!(maps.compare(1, uv(0.5, 0.5), 2.0), 1.0);
    assert_eq!(ShadowMaps::NONE.compare(0, uv(0.5, 0.5), 2.0), 1.0);
    assert_eq!(maps.compare(0, uv(f32::NAN, 0.5), 2.0), 1.0);
}

#[test]
fn huge_finite_coordinates_clamp_to_the_edge_texels() {
    // Far beyond i64's range: the texel index saturates (the next texel's
    // index once overflowed, a panic in debug builds) and clamps.
    let maps = two_by_two();
    assert_eq!(maps.compare(0, uv(1e30, 1e30), 0.5), 1.0);
    assert_eq!(maps.compare(0, uv(-1e30, -1e30), 0.5), 0.0);
    assert_eq!(maps.compare(0, uv(f32::MAX, 0.5), 0.5), 1.0);
}

#[test]
fn map_memory_is_bounded() {
    assert!(ShadowMaps::new(0, 1).is_err());
    assert!(ShadowMaps::new(MAX_SHADOW_MAP_SIZE + 1, 1).is_err());
    assert!(ShadowMaps::new(16, MAX_SHADOW_MAPS + 1).is_err());
    let maps = ShadowMaps::new(16, 2).unwrap();
    assert_eq!((maps.size(), maps.layers()), (16, 2));
    assert!(maps.layer(1).unwrap().iter().all(|&d| d == 1.0));
    assert!(maps.layer(2).is_none());
}

fn sun() -> Light {
    Light::Directional {
        direction: Dir3::new(Vec3::new(0.3, -1.0, 0.2)).unwrap(),
        color: linear_rgb(1.0, 1.0, 1.0),
        intensity: 1.0,
    }
}

fn spot() -> Light {
    Light::Spot {
        position: Point3::new(0.0, 4.0, 0.0),
        direction: Dir3::NEG_Y,
        inner_angle: degs(20.0),
        outer_angle: degs(30.0),
        color: linear_rgb(1.0, 1.0, 1.0),
        intensity: 10.0,
    }
}

fn scene_with(lights: &[Light]) -> Scene {
    let camera = Camera::look_at(
        Point3::new(0.0, 3.0, 5.0),
        Point3::ORIGIN,
        degs(45.0),
        32,
        24,
    )
    .unwrap();
    let mut scene = Scene::new(camera);
    for l in lights {
        scene.add_light(*l);
    }
    scene.add(Instance {
        mesh: Arc::new(generate::plane(4.0, 4.0, 1, 1).unwrap()),
        transform: Mat4::IDENTITY,
        material: Material::new(Shading::Lambert, linear_rgba(0.8, 0.8, 0.8, 1.0)),
    });
    scene
}

#[test]
fn invalid_shadow_settings_are_errors_that_say_why() {
    let point = Light::Point {
        position: Point3::new(0.0, 2.0, 0.0),
        color: linear_rgb(1.0, 1.0, 1.0),
        intensity: 1.0,
    };
    let cases: Vec<(Shadows, &str)> = vec![
        (
            Shadows {
                lights: vec![2],
                ..Shadows::default()
            },
            "not a light",
        ),
        (
            Shadows {
                lights: vec![1],
                ..Shadows::default()
            },
            "point light",
        ),
        (
            Shadows {
                lights: vec![0, 0],
                ..Shadows::default()
            },
            "twice",
        ),
        (
            Shadows {
                lights: vec![0],
                map_size: 0,
                ..Shadows::default()
            },
            "size",
        ),
        (
            Shadows {
                lights: vec![0],
                map_size: MAX_SHADOW_MAP_SIZE + 1,
                ..Shadows::default()
            },
            "size",
        ),
        (
            Shadows {
                lights: vec![0],
                constant_bias: f32::NAN,
                ..Shadows::default()
            },
            "constant_bias",
        ),
        (
            Shadows {
                lights: vec![0],
                slope_bias: -1.0,
                ..Shadows::default()
            },
            "slope_bias",
        ),
        (
            Shadows {
                lights: vec![0; MAX_SHADOW_MAPS + 1],
                ..Shadows::default()
            },
            "at most",
        ),
    ];
    for (shadows, says) in cases {
        let mut scene = scene_with(&[sun(), point]);
        scene.shadows = shadows.clone();
        let err = scene.validate().unwrap_err();
        assert!(
            matches!(err, SceneError::InvalidShadows(_)),
            "{shadows:?}: {err:?}"
        );
        assert!(err.to_string().contains(says), "{shadows:?}: {err}");
    }
}

#[test]
fn spot_cones_outside_the_range_are_invalid_lights() {
    let bad = |inner: f32, outer: f32| Light::Spot {
        position: Point3::new(0.0, 4.0, 0.0),
        direction: Dir3::NEG_Y,
        inner_angle: degs(inner),
        outer_angle: degs(outer),
        color: linear_rgb(1.0, 1.0, 1.0),
        intensity: 1.0,
    };
    for (inner, outer) in [
        (30.0, 20.0),
        (-1.0, 20.0),
        (0.0, 0.0),
        (10.0, 86.0),
        (f32::NAN, 20.0),
    ] {
        let err = scene_with(&[bad(inner, outer)]).validate().unwrap_err();
        assert!(
            matches!(err, SceneError::InvalidLight { light: 0 }),
            "{inner} {outer}: {err:?}"
        );
        assert!(err.to_string().contains("spot cone"), "{err}");
    }
    assert!(scene_with(&[bad(30.0, 30.0)]).validate().is_ok());
}

#[test]
fn the_frame_uniforms_carry_one_map_per_shadowed_light() {
    let mut scene = scene_with(&[sun(), spot()]);
    let frame = scene.frame_uniforms().unwrap();
    assert_eq!(frame.shadow_count, 0);
    assert!(frame.lights[..2].iter().all(|l| l.shadow == NO_SHADOW));
    assert_eq!(frame.lights[1].kind, LIGHT_SPOT);
    assert!((frame.lights[1].spot_cos_outer - degs(30.0).cos()).abs() < 1e-6);

    scene.shadows.lights = vec![1, 0];
    let frame = scene.frame_uniforms().unwrap();
    assert_eq!(frame.shadow_count, 2);
    assert_eq!((frame.lights[1].shadow, frame.lights[0].shadow), (0, 1));
    // The floor's centre is inside both maps, in front of both lights.
    for s in &frame.shadows[..2] {
        let ndc = (s.world_to_light_clip * Point3::ORIGIN)
            .perspective_divide()
            .unwrap();
        assert!(ndc.x().abs() < 1.0 && ndc.y().abs() < 1.0, "{ndc:?}");
        assert!(ndc.z() > 0.0 && ndc.z() < 1.0, "{ndc:?}");
    }
    // Orthographic (sun): texels of a constant world size; perspective
    // (spot): growing with depth.
    assert!(frame.shadows[1].texel_world > 0.0 && frame.shadows[1].texel_per_depth == 0.0);
    assert!(frame.shadows[0].texel_world == 0.0 && frame.shadows[0].texel_per_depth > 0.0);
}

#[test]
fn a_scene_with_nothing_opaque_casts_nothing() {
    let mut scene = scene_with(&[sun()]);
    scene.instances.clear();
    scene.shadows.lights = vec![0];
    let frame = scene.frame_uniforms().unwrap();
    assert_eq!(frame.shadow_count, 0);
    assert_eq!(frame.lights[0].shadow, NO_SHADOW);
}

#[cfg(feature = "validate")]
#[test]
fn the_depth_pass_and_the_lookup_are_valid_wgsl() {
    let depth = shaders::shadow::depth::wgsl();
    shaders::program::validate_wgsl(&depth).unwrap_or_else(|e| panic!("{e}\n{depth}"));
    assert!(depth.contains("fn vs_depth("));
    for shading in [Shading::Lambert, Shading::BlinnPhong, Shading::Textured] {
        let wgsl = shading.program().wgsl();
        assert!(
            wgsl.contains("textureSampleCompareLevel(shadow_maps, shadow_sampler"),
            "{shading:?}"
        );
        assert!(wgsl.contains("var shadow_maps: texture_depth_2d_array;"));
    }
}

#[test]
fn bad_indices_in_the_lookup_are_clamped_not_panics() {
    let mut scene = scene_with(&[sun()]);
    scene.shadows.lights = vec![0];
    let mut frame = scene.frame_uniforms().unwrap();
    let maps = ShadowMaps::new(4, 1).unwrap();
    let (p, n) = (Point3::ORIGIN, Vec3::Y);
    // A light index past the array reads the last light (no map: lit).
    let v = shaders::shadow::shadow_visibility(&frame, &maps, 1000, p, n, n);
    assert_eq!(v, 1.0);
    // A shadow count past the array is clamped to it.
    frame.shadow_count = 1000;
    frame.lights[0].shadow = 7;
    let v = shaders::shadow::shadow_visibility(&frame, &maps, 0, p, n, n);
    assert_eq!(v, 1.0);
    let l = shaders::shading::lighting::sample_light(&frame, 1000, p);
    assert!(l.radiance.to_array().iter().all(|c| c.is_finite()));
}
