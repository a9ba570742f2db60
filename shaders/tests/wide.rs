//! The eight-lane fragment stages of the `#![wide]` built-in models give
//! the scalar stages' bits in every lane: random and hostile varyings
//! (zero, NaN and infinite normals and positions), the three light kinds,
//! one to four lights, the tone curves, and batches of every length
//! through the erased interface the CPU backend uses (the last group
//! padded).

use proptest::prelude::*;
use shaders::layout::GpuNormalMatrix;
use shaders::program::Varyings as _;
use std::sync::Arc;

use shaders::cubemap::CubeTexture;
use shaders::shading::{
    SurfaceVaryings, blinn_phong, lambert, normals, reflective, sprite, text, textured, unlit,
};
use shaders::shadow::ShadowMaps;
use shaders::uniforms::{LIGHT_DIRECTIONAL, LIGHT_POINT, LIGHT_SPOT};
use shaders::wide::LANES;
use shaders::{
    AddressMode, FilterMode, FragmentInput, FrameUniforms, Image, InstanceUniforms, LightUniform,
    MAX_LIGHTS, NoParams, Program, Shading, Texture, VaryingBlock,
};
use typed_math::{
    Color, LinearRgb, LinearRgba, Mat4, Model, Normal3, Point2, Point3, Srgba8, Vec3, World,
};

fn light(kind: u32, v: [f32; 6], intensity: f32) -> LightUniform {
    LightUniform {
        position: Point3::new(v[0], v[1], v[2]),
        kind,
        to_light: Vec3::new(v[3], v[4], v[5]),
        intensity,
        color: Color::<LinearRgb>::new(1.0, 0.8, 0.6),
        _pad: 0.0,
        spot_cos_outer: 0.7,
        spot_cos_inner: 0.9,
        shadow: shaders::shadow::NO_SHADOW,
        _pad_spot: 0.0,
    }
}

fn frame(lights: &[LightUniform]) -> FrameUniforms {
    let mut slots = [<LightUniform as bytemuck::Zeroable>::zeroed(); MAX_LIGHTS];
    slots[..lights.len()].copy_from_slice(lights);
    FrameUniforms {
        world_to_clip: Mat4::IDENTITY,
        camera_position: Point3::new(0.5, 1.0, 4.0),
        light_count: lights.len() as u32,
        ambient: Color::<LinearRgb>::new(0.05, 0.06, 0.07),
        _pad: 0.0,
        lights: slots,
        exposure_scale: 1.0,
        tone_mapping: shaders::tone::TONE_NONE,
        light_kinds: lights.iter().fold(0, |kinds, l| kinds | 1 << l.kind),
        _pad_tone1: 0.0,
        shadow_count: 0,
        _pad_shadow0: 0.0,
        _pad_shadow1: 0.0,
        _pad_shadow2: 0.0,
        shadows: [bytemuck::Zeroable::zeroed(); shaders::shadow::MAX_SHADOW_MAPS],
    }
}

fn instance() -> InstanceUniforms {
    InstanceUniforms {
        model_to_clip: Mat4::IDENTITY,
        model_to_world: Mat4::IDENTITY,
        normal_matrix: GpuNormalMatrix::from(
            Mat4::<Model, World>::IDENTITY.normal_matrix().unwrap(),
        ),
        base_color: Color::<LinearRgba>::new(0.8, 0.4, 0.2, 0.9),
        specular: Color::<LinearRgb>::new(0.5, 0.5, 0.5),
        shininess: 24.0,
    }
}

/// Mostly ordinary components, sometimes zero, NaN or infinite.
fn component() -> impl Strategy<Value = f32> {
    prop_oneof![
        8 => -4.0f32..4.0,
        1 => Just(0.0f32),
        1 => prop_oneof![Just(f32::NAN), Just(f32::INFINITY), Just(-f32::INFINITY), Just(-0.0)],
    ]
}

fn varyings() -> impl Strategy<Value = SurfaceVaryings> {
    (
        proptest::array::uniform3(component()),
        proptest::array::uniform3(component()),
        0.0f32..1.0,
    )
        .prop_map(|(p, n, c)| SurfaceVaryings {
            world_position: Point3::new(p[0], p[1], p[2]),
            world_normal: Normal3::from_glam(glam::Vec3::from_array(n)),
            uv: Point2::new(0.25, 0.75),
            color: Color::<LinearRgba>::new(c, 1.0 - c, 0.5, 1.0),
        })
}

fn lights() -> impl Strategy<Value = Vec<LightUniform>> {
    proptest::collection::vec(
        (
            prop_oneof![Just(LIGHT_DIRECTIONAL), Just(LIGHT_POINT), Just(LIGHT_SPOT)],
            proptest::array::uniform6(-3.0f32..3.0),
            0.1f32..3.0,
        )
            .prop_map(|(kind, v, i)| light(kind, v, i)),
        1..=4,
    )
}

fn same(a: Color<LinearRgba>, b: Color<LinearRgba>) -> bool {
    a.to_array()
        .iter()
        .zip(b.to_array())
        .all(|(x, y)| x.to_bits() == y.to_bits() || (x.is_nan() && y.is_nan()))
}

fn input() -> FragmentInput {
    FragmentInput {
        position: Point2::new(0.5, 0.5),
        depth: 0.5,
        front_facing: true,
    }
}

/// Lane by lane, `P`'s eight-lane stage against its scalar stage on the
/// varyings in `blocks` (any floats are some program's varyings).
fn check_lanes<P: Program>(
    frame: &FrameUniforms,
    params: &P::Params,
    textures: &[Arc<Texture>],
    blocks: &[VaryingBlock; LANES],
) -> Result<(), TestCaseError> {
    check_lanes_shadowed::<P>(frame, params, textures, &ShadowMaps::NONE, blocks)
}

/// [`check_lanes`] with the frame's shadow maps.
fn check_lanes_shadowed<P: Program>(
    frame: &FrameUniforms,
    params: &P::Params,
    textures: &[Arc<Texture>],
    maps: &ShadowMaps,
    blocks: &[VaryingBlock; LANES],
) -> Result<(), TestCaseError> {
    assert!(P::WIDE, "{} should be a #![wide] program", P::NAME);
    let inst = instance();
    let inputs = [input(); LANES];
    let wide = P::fragment_lanes(frame, &inst, params, textures, maps, blocks, &inputs);
    for k in 0..LANES {
        let v = P::Varyings::from_block(&blocks[k]);
        let scalar = P::fragment_with_shadows(frame, &inst, params, textures, maps, &v, &inputs[k]);
        prop_assert!(
            same(wide[k], scalar),
            "{} lane {k}: wide {:?}, scalar {:?}",
            P::NAME,
            wide[k],
            scalar
        );
    }
    Ok(())
}

/// A 16² map of depths between 0.3 and 0.9 in a pattern, and a frame
/// whose first light casts into it from an orthographic or a perspective
/// light camera.
fn shadowed(mut frame: FrameUniforms, perspective: bool) -> (FrameUniforms, ShadowMaps) {
    let mut maps = ShadowMaps::new(16, 1).expect("maps");
    let index: Vec<usize> = (0..256).map(|i| maps.texel_index(i % 16, i / 16)).collect();
    let layer = maps.layer_mut(0).expect("layer");
    for (i, t) in index.into_iter().enumerate() {
        layer[t] = 0.3 + ((i * 37) % 61) as f32 / 100.0;
    }
    let view = Mat4::camera_look_at(Point3::new(1.0, 5.0, 2.0), Point3::ORIGIN, Vec3::Y)
        .expect("a light view");
    let proj = if perspective {
        Mat4::camera_perspective(typed_math::degs(70.0), 1.0, 0.5, 12.0)
    } else {
        Mat4::camera_orthographic(-4.0, 4.0, -4.0, 4.0, 0.5, 12.0)
    }
    .expect("a light projection");
    frame.shadows[0] = shaders::shadow::ShadowUniform {
        world_to_light_clip: view.then(proj),
        texel_world: if perspective { 0.0 } else { 0.5 },
        texel_per_depth: if perspective { 0.09 } else { 0.0 },
        constant_bias: 0.7,
        slope_bias: 1.3,
    };
    frame.shadow_count = 1;
    frame.lights[0].shadow = 0;
    (frame, maps)
}

/// A 4 × 4 bilinear, repeating texture of distinct texels.
fn texture() -> Arc<Texture> {
    let pixels = (0..16u8)
        .map(|i| Color::<Srgba8>::new(i * 16, 255 - i * 16, i * 7, 128 + i * 8))
        .collect();
    let image = Image::from_pixels(4, 4, pixels).expect("4 × 4");
    Arc::new(Texture::new(image, FilterMode::Bilinear, AddressMode::Repeat).expect("texture"))
}

/// A cube map whose faces differ.
fn cube() -> Arc<Texture> {
    let face = |i: u8| {
        Image::new(2, 2, Color::<Srgba8>::new(40 * i, 200 - 30 * i, 90, 255)).expect("face")
    };
    let faces = [face(0), face(1), face(2), face(3), face(4), face(5)];
    Arc::new(Texture::from_cube(CubeTexture::new(faces).expect("cube")).expect("texture"))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn wide_shadow_lookups_match_the_scalar_stages(
        lights in lights(),
        perspective in proptest::bool::ANY,
        vs in proptest::collection::vec(varyings(), LANES),
    ) {
        // The lookup in lanes (projection, bias, comparison) against the
        // scalar one, through the lit models.
        let blocks: [VaryingBlock; LANES] = core::array::from_fn(|k| vs[k].to_block());
        let (frame, maps) = shadowed(frame(&lights), perspective);
        check_lanes_shadowed::<lambert::Shader>(&frame, &NoParams, &[], &maps, &blocks)?;
        check_lanes_shadowed::<blinn_phong::Shader>(&frame, &NoParams, &[], &maps, &blocks)?;
    }

    #[test]
    fn wide_built_in_models_match_the_scalar_stages(
        lights in lights(),
        vs in proptest::collection::vec(varyings(), LANES),
    ) {
        let blocks: [VaryingBlock; LANES] = core::array::from_fn(|k| vs[k].to_block());
        let frame = frame(&lights);
        check_lanes::<lambert::Shader>(&frame, &NoParams, &[], &blocks)?;
        check_lanes::<blinn_phong::Shader>(&frame, &NoParams, &[], &blocks)?;
        check_lanes::<unlit::Shader>(&frame, &NoParams, &[], &blocks)?;
        check_lanes::<normals::Shader>(&frame, &NoParams, &[], &blocks)?;
        let (tex, env) = (texture(), cube());
        check_lanes::<textured::Shader>(&frame, &NoParams, std::slice::from_ref(&tex), &blocks)?;
        check_lanes::<sprite::Shader>(&frame, &NoParams, std::slice::from_ref(&tex), &blocks)?;
        let text_params = text::TextParams { width: 64.0, height: 32.0 };
        check_lanes::<text::Shader>(&frame, &text_params, &[tex], &blocks)?;
        let reflection = reflective::ReflectionParams { strength: 0.6, _pad0: 0.0, _pad1: 0.0, _pad2: 0.0 };
        check_lanes::<reflective::Shader>(&frame, &reflection, std::slice::from_ref(&env), &blocks)?;
        check_lanes::<shaders::sky::program::Shader>(&frame, &NoParams, &[env], &blocks)?;
    }

    #[test]
    fn wide_tone_mapping_matches_the_scalar_curve(
        curve in prop_oneof![
            Just(shaders::tone::TONE_NONE),
            Just(shaders::tone::TONE_REINHARD),
            Just(shaders::tone::TONE_ACES_FITTED),
        ],
        exposure in prop_oneof![Just(1.0f32), 0.01f32..16.0],
        channels in proptest::collection::vec(proptest::array::uniform4(component()), LANES),
    ) {
        let mut frame = frame(&[]);
        frame.tone_mapping = curve;
        frame.exposure_scale = exposure;
        let colors: [Color<LinearRgba>; LANES] =
            core::array::from_fn(|k| Color::<LinearRgba>::from_array(channels[k]));
        let wide = shaders::wide::colors_of(shaders::tone::wide::tone_map(
            &frame,
            shaders::wide::wide_colors(&colors),
        ));
        for k in 0..LANES {
            let scalar = shaders::tone::tone_map(&frame, colors[k]);
            prop_assert!(same(wide[k], scalar), "curve {curve} lane {k}: {:?} vs {scalar:?}", wide[k]);
        }
    }

    #[test]
    fn batches_of_any_length_shade_as_the_scalar_stage(
        lights in lights(),
        vs in proptest::collection::vec(varyings(), 1..=20),
    ) {
        let mut frame = frame(&lights);
        // Toned, so that the batch's tone pass (eight lanes and a scalar
        // tail) is covered too.
        frame.tone_mapping = shaders::tone::TONE_ACES_FITTED;
        frame.exposure_scale = 0.75;
        let inst = instance();
        let inputs = vec![input(); vs.len()];
        let blocks: Vec<_> = vs.iter().map(|v| v.to_block()).collect();
        for shading in [Shading::Lambert, Shading::BlinnPhong] {
            let mut out = vec![Color::<LinearRgba>::TRANSPARENT; vs.len()];
            shading.program().shade_fragments(&frame, &inst, &[], &[], &inputs, &blocks, &mut out);
            for (i, (v, o)) in vs.iter().zip(&out).enumerate() {
                let scalar = shaders::tone::tone_map(&frame, match shading {
                    Shading::Lambert => <lambert::Shader as Program>::fragment(
                        &frame, &inst, &NoParams, &[], v, &inputs[i]),
                    _ => <blinn_phong::Shader as Program>::fragment(
                        &frame, &inst, &NoParams, &[], v, &inputs[i]),
                });
                prop_assert!(same(*o, scalar), "{shading:?} fragment {i} of {}: {o:?} vs {scalar:?}", vs.len());
            }
        }
    }
}
