//! The CPU shading functions against values computed by hand.

use shaders::layout::GpuNormalMatrix;
use std::sync::Arc;

use shaders::program::Varyings as _;
use shaders::shading::{SurfaceVaryings as Varyings, lighting, surface};
use shaders::uniforms::{LIGHT_DIRECTIONAL, LIGHT_POINT};
use shaders::{FragmentInput, Texture, VaryingBlock};
use shaders::{FrameUniforms, InstanceUniforms, LightUniform, MAX_LIGHTS, Shading, Uv, Vertex};
use typed_math::{
    Color, LinearRgb, LinearRgba, Mat4, Model, Normal3, Point2, Point3, Vec3, World, barycentric,
    degs,
};

const EPS: f32 = 1e-5;

fn directional(to_light: Vec3<World>, intensity: f32) -> LightUniform {
    LightUniform {
        position: Point3::ORIGIN,
        kind: LIGHT_DIRECTIONAL,
        to_light,
        intensity,
        color: Color::<LinearRgb>::WHITE,
        _pad: 0.0,
        spot_cos_outer: -1.0,
        spot_cos_inner: -1.0,
        shadow: shaders::shadow::NO_SHADOW,
        _pad_spot: 0.0,
    }
}

fn point(position: Point3<World>, intensity: f32) -> LightUniform {
    LightUniform {
        position,
        kind: LIGHT_POINT,
        to_light: Vec3::ZERO,
        intensity,
        color: Color::<LinearRgb>::WHITE,
        _pad: 0.0,
        spot_cos_outer: -1.0,
        spot_cos_inner: -1.0,
        shadow: shaders::shadow::NO_SHADOW,
        _pad_spot: 0.0,
    }
}

fn frame(camera: Point3<World>, ambient: f32, lights: &[LightUniform]) -> FrameUniforms {
    let mut slots = [<LightUniform as bytemuck::Zeroable>::zeroed(); MAX_LIGHTS];
    slots[..lights.len()].copy_from_slice(lights);
    FrameUniforms {
        world_to_clip: Mat4::IDENTITY,
        camera_position: camera,
        light_count: lights.len() as u32,
        ambient: Color::<LinearRgb>::new(ambient, ambient, ambient),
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

fn instance(base: Color<LinearRgba>) -> InstanceUniforms {
    InstanceUniforms {
        model_to_clip: Mat4::IDENTITY,
        model_to_world: Mat4::IDENTITY,
        normal_matrix: GpuNormalMatrix::from(
            Mat4::<Model, World>::IDENTITY.normal_matrix().unwrap(),
        ),
        base_color: base,
        specular: Color::<LinearRgb>::WHITE,
        shininess: 32.0,
    }
}

fn varyings(normal: Normal3<World>) -> Varyings {
    Varyings {
        world_position: Point3::ORIGIN,
        world_normal: normal,
        uv: Point2::new(0.25, 0.75),
        color: Color::<LinearRgba>::WHITE,
    }
}

/// The fragment stage of a built-in model through the erased program
/// interface the backends use.
fn fragment(
    shading: Shading,
    f: &FrameUniforms,
    inst: &InstanceUniforms,
    texture: Option<&Texture>,
    v: &Varyings,
    depth: f32,
) -> Color<LinearRgba> {
    let textures: Vec<Arc<Texture>> = texture.map(|t| Arc::new(t.clone())).into_iter().collect();
    let input = FragmentInput {
        position: Point2::new(0.5, 0.5),
        depth,
        front_facing: true,
    };
    let mut out = [Color::<LinearRgba>::TRANSPARENT];
    shading
        .program()
        .shade_fragments(f, inst, &[], &textures, &[input], &[v.to_block()], &mut out);
    out[0]
}

fn grey(v: f32) -> Color<LinearRgba> {
    Color::<LinearRgba>::new(v, v, v, 1.0)
}

fn assert_color(actual: Color<LinearRgba>, expected: [f32; 4]) {
    assert!(
        actual.abs_diff_eq(Color::<LinearRgba>::from_array(expected), EPS),
        "got {actual:?}, expected {expected:?}"
    );
}

#[test]
fn vertex_stage_transforms_position_and_normal() {
    let model: Mat4<Model, World> =
        Mat4::scale(2.0, 1.0, 1.0).then_translate(Vec3::new(0.0, 0.0, -3.0));
    let proj = Mat4::perspective(degs(90.0), 1.0, 1.0, 10.0).unwrap();
    let view: Mat4<World, typed_math::View> = Mat4::IDENTITY;
    let mut inst = instance(grey(1.0));
    inst.model_to_world = model;
    inst.model_to_clip = model.then(view).then(proj);
    inst.normal_matrix = GpuNormalMatrix::from(model.normal_matrix().unwrap());
    let v = Vertex {
        position: Point3::new(0.5, 0.0, 0.0),
        normal: Normal3::new(1.0, 1.0, 0.0),
        uv: Point2::new(0.5, 0.5),
        color: grey(0.5),
    };
    let (clip, out) = surface::surface_vertex(&inst, v);
    // World position (1, 0, -3): w = 3 (distance), x = 1 (cot 45° = 1).
    assert!(
        out.world_position
            .abs_diff_eq(Point3::new(1.0, 0.0, -3.0), EPS)
    );
    assert!((clip.w() - 3.0).abs() < EPS && (clip.x() - 1.0).abs() < EPS);
    // Inverse-transpose of diag(2, 1, 1) halves x: (0.5, 1, 0).
    assert!(
        out.world_normal
            .abs_diff_eq(Normal3::new(0.5, 1.0, 0.0), EPS)
    );
    assert_eq!(out.uv, v.uv);
    assert_eq!(out.color, v.color);
}

#[test]
fn unlit_multiplies_base_and_vertex_colour() {
    let inst = instance(Color::<LinearRgba>::new(0.5, 0.25, 1.0, 0.5));
    let mut v = varyings(Normal3::new(0.0, 1.0, 0.0));
    v.color = Color::<LinearRgba>::new(1.0, 0.5, 0.5, 1.0);
    let f = frame(Point3::ORIGIN, 0.0, &[]);
    assert_color(
        fragment(Shading::Unlit, &f, &inst, None, &v, 0.5),
        [0.5, 0.125, 0.5, 0.5],
    );
}

#[test]
fn lambert_directional_light() {
    let inst = instance(Color::<LinearRgba>::new(0.5, 0.5, 0.5, 0.75));
    let f = frame(
        Point3::new(0.0, 5.0, 0.0),
        0.1,
        &[directional(Vec3::Y, 2.0)],
    );
    // Facing the light: 0.5 · (0.1 + 2 · 1) = 1.05.
    let up = varyings(Normal3::new(0.0, 3.0, 0.0)); // not unit: the shader normalizes
    assert_color(
        fragment(Shading::Lambert, &f, &inst, None, &up, 0.5),
        [1.05, 1.05, 1.05, 0.75],
    );
    // Tilted 60°: n·l = cos 60° = 0.5 → 0.5 · (0.1 + 1) = 0.55.
    let (s, c) = degs(60.0).sin_cos();
    let tilted = varyings(Normal3::new(s, c, 0.0));
    assert_color(
        fragment(Shading::Lambert, &f, &inst, None, &tilted, 0.5),
        [0.55, 0.55, 0.55, 0.75],
    );
    // Facing away: only ambient, 0.5 · 0.1.
    let down = varyings(Normal3::new(0.0, -1.0, 0.0));
    assert_color(
        fragment(Shading::Lambert, &f, &inst, None, &down, 0.5),
        [0.05, 0.05, 0.05, 0.75],
    );
}

#[test]
fn point_light_falls_off_as_one_over_one_plus_d_squared() {
    let inst = instance(grey(1.0));
    // Light 2 above the surface with intensity 5: radiance 5 / (1 + 4) = 1.
    let f = frame(
        Point3::new(0.0, 9.0, 0.0),
        0.0,
        &[point(Point3::new(0.0, 2.0, 0.0), 5.0)],
    );
    let v = varyings(Normal3::new(0.0, 1.0, 0.0));
    assert_color(
        fragment(Shading::Lambert, &f, &inst, None, &v, 0.5),
        [1.0, 1.0, 1.0, 1.0],
    );
    // Light 1 above and 1 to the side: d² = 2, radiance 5/3, n·l = cos 45°.
    let f = frame(
        Point3::ORIGIN,
        0.0,
        &[point(Point3::new(1.0, 1.0, 0.0), 5.0)],
    );
    let e = 5.0 / 3.0 * core::f32::consts::FRAC_1_SQRT_2;
    assert_color(
        fragment(Shading::Lambert, &f, &inst, None, &v, 0.5),
        [e, e, e, 1.0],
    );
}

#[test]
fn several_lights_add_up() {
    let inst = instance(grey(0.5));
    let f = frame(
        Point3::ORIGIN,
        0.0,
        &[directional(Vec3::Y, 1.0), directional(Vec3::X, 0.5)],
    );
    // n = +y sees only the first light fully; the second is perpendicular.
    let v = varyings(Normal3::new(0.0, 1.0, 0.0));
    assert_color(
        fragment(Shading::Lambert, &f, &inst, None, &v, 0.5),
        [0.5, 0.5, 0.5, 1.0],
    );
    // n = (1, 1, 0)/√2: 1 · cos 45° + 0.5 · cos 45°.
    let v = varyings(Normal3::new(1.0, 1.0, 0.0));
    let e = 0.5 * 1.5 * core::f32::consts::FRAC_1_SQRT_2;
    assert_color(
        fragment(Shading::Lambert, &f, &inst, None, &v, 0.5),
        [e, e, e, 1.0],
    );
}

#[test]
fn blinn_phong_highlight() {
    let inst = instance(grey(0.5));
    let v = varyings(Normal3::new(0.0, 1.0, 0.0));
    // Eye straight above, light straight above: h = n, specular = radiance.
    let f = frame(
        Point3::new(0.0, 10.0, 0.0),
        0.0,
        &[directional(Vec3::Y, 1.0)],
    );
    assert_color(
        fragment(Shading::BlinnPhong, &f, &inst, None, &v, 0.5),
        [1.5, 1.5, 1.5, 1.0],
    );
    // Eye at 45°: h is 22.5° off n, specular = cos(22.5°)^32 ≈ 0.0794.
    let f = frame(
        Point3::new(10.0, 10.0, 0.0),
        0.0,
        &[directional(Vec3::Y, 1.0)],
    );
    let spec = degs(22.5).cos().powf(32.0);
    assert!((spec - 0.0794).abs() < 1e-3);
    let e = 0.5 + spec;
    assert_color(
        fragment(Shading::BlinnPhong, &f, &inst, None, &v, 0.5),
        [e, e, e, 1.0],
    );
    // Light below the surface: no diffuse and no highlight.
    let f = frame(
        Point3::new(0.0, 10.0, 0.0),
        0.0,
        &[directional(-Vec3::Y, 1.0)],
    );
    assert_color(
        fragment(Shading::BlinnPhong, &f, &inst, None, &v, 0.5),
        [0.0, 0.0, 0.0, 1.0],
    );
}

#[test]
fn textured_multiplies_texel_base_and_vertex_colour_then_lights() {
    let img =
        shaders::Image::new(1, 1, Color::<typed_math::Srgba8>::new(255, 188, 0, 255)).unwrap();
    let tex = shaders::Texture::new(
        img,
        shaders::FilterMode::Nearest,
        shaders::AddressMode::Repeat,
    )
    .unwrap();
    let inst = instance(Color::<LinearRgba>::new(0.5, 1.0, 1.0, 1.0));
    let f = frame(Point3::ORIGIN, 0.0, &[directional(Vec3::Y, 1.0)]);
    let v = varyings(Normal3::new(0.0, 1.0, 0.0));
    let g = typed_math::srgb8_decode(188); // ≈ 0.5029
    assert_color(
        fragment(Shading::Textured, &f, &inst, Some(&tex), &v, 0.5),
        [0.5, g, 0.0, 1.0],
    );
}

#[test]
fn debug_views() {
    let inst = instance(grey(1.0));
    let f = frame(Point3::ORIGIN, 0.0, &[]);
    let v = varyings(Normal3::new(0.0, 0.0, 2.0));
    assert_color(
        fragment(Shading::Normals, &f, &inst, None, &v, 0.5),
        [0.5, 0.5, 1.0, 1.0],
    );
    assert_color(
        fragment(Shading::Depth, &f, &inst, None, &v, 0.25),
        [0.25, 0.25, 0.25, 1.0],
    );
}

#[test]
fn a_vanished_normal_gives_ambient_only_never_nan() {
    let inst = instance(grey(1.0));
    let f = frame(
        Point3::ORIGIN,
        0.2,
        &[directional(Vec3::Y, 1.0), point(Point3::ORIGIN, 1.0)],
    );
    let v = varyings(Normal3::new(0.0, 0.0, 0.0));
    for shading in [Shading::Lambert, Shading::BlinnPhong] {
        assert_color(
            fragment(shading, &f, &inst, None, &v, 0.5),
            [0.2, 0.2, 0.2, 1.0],
        );
    }
    assert_color(
        fragment(Shading::Normals, &f, &inst, None, &v, 0.5),
        [0.5, 0.5, 0.5, 1.0],
    );
    assert_eq!(lighting::safe_normalize(Vec3::ZERO), Vec3::ZERO);
}

#[test]
fn light_count_is_clamped_to_the_array() {
    let inst = instance(grey(1.0));
    let mut f = frame(
        Point3::ORIGIN,
        0.0,
        &[directional(Vec3::Y, 0.125); MAX_LIGHTS],
    );
    f.light_count = 1000;
    let v = varyings(Normal3::new(0.0, 1.0, 0.0));
    let e = 0.125 * MAX_LIGHTS as f32;
    assert_color(
        fragment(Shading::Lambert, &f, &inst, None, &v, 0.5),
        [e, e, e, 1.0],
    );
}

#[test]
fn varying_blocks_interpolate_like_the_typed_fields() {
    let a = Varyings {
        world_position: Point3::new(0.1, 0.2, 0.3),
        world_normal: Normal3::new(0.0, 1.0, 0.0),
        uv: Point2::<Uv>::new(0.0, 0.0),
        color: grey(0.0),
    };
    let b = Varyings {
        world_position: Point3::new(3.0, 0.7, -1.0),
        uv: Point2::new(1.0, 0.25),
        color: grey(1.0),
        ..a
    };
    let c = Varyings {
        world_position: Point3::new(0.0, 3.0, 0.9),
        world_normal: Normal3::new(0.3, 0.1, 0.7),
        uv: Point2::new(0.0, 1.0),
        ..a
    };
    let (u, w) = (0.3, 0.45);
    let block: VaryingBlock = barycentric(a.to_block(), b.to_block(), c.to_block(), u, w);
    let m = Varyings::from_block(&block);
    // The same lane-wise operations as on the typed fields: the same bits.
    assert_eq!(
        m.world_position,
        barycentric(a.world_position, b.world_position, c.world_position, u, w)
    );
    assert_eq!(
        m.world_normal,
        barycentric(a.world_normal, b.world_normal, c.world_normal, u, w)
    );
    assert_eq!(m.uv, barycentric(a.uv, b.uv, c.uv, u, w));
    assert_eq!(m.color, barycentric(a.color, b.color, c.color, u, w));
    assert!(
        m.world_position
            .abs_diff_eq(Point3::new(0.925, 1.61, 0.18), 1e-5)
    );
}
