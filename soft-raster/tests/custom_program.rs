//! A user-defined [`Program`], written by hand here (Rust stages and the
//! WGSL they mirror), rendered by `SoftBackend` with no change to it; and
//! the batch API's discard mask and vertex-count check.

use std::sync::Arc;

use shaders::program::{FragmentInput, Program, Varyings};
use shaders::{
    Camera, FrameUniforms, Instance, InstanceUniforms, Material, Scene, Texture, Vertex, generate,
};
use soft_raster::{
    ColorFormat, DrawError, PipelineState, Rasterizer, SoftBackend, Target, encode_srgb8,
};
use typed_math::{ClipPoint, Color, LinearRgba, Mat4, Point3, degs, linear_rgba};

shaders::wgsl_struct! {
    /// The material block: one colour.
    pub struct TintParams {
        /// Multiplies the height gradient.
        pub tint: Color<LinearRgba>,
    }
}

shaders::varyings! {
    /// One varying: the model-space height of the surface.
    pub struct HeightVaryings {
        /// Model-space y.
        pub height: f32,
    }
}

/// `tint · (y/2 + 1/2)`: a vertical gradient in the material's colour.
struct HeightTint;

/// The WGSL twin of the Rust stages below.
const HEIGHT_TINT_WGSL: &str = "fn height_tint_vertex(v: Vertex) -> VertexResult {
    var varyings: HeightVaryings;
    varyings.height = v.position.y;
    return VertexResult(instance.model_to_clip * vec4<f32>(v.position, 1.0), varyings);
}
fn height_tint_fragment(v: HeightVaryings) -> vec4<f32> {
    let b = v.height * 0.5 + 0.5;
    return vec4<f32>(material.tint.rgb * b, material.tint.a);
}
";

impl Program for HeightTint {
    type Params = TintParams;
    type Varyings = HeightVaryings;
    const NAME: &'static str = "height_tint";
    const TEXTURES: &'static [&'static str] = &[];
    const VERTEX_FN: &'static str = "height_tint_vertex";
    const FRAGMENT_FN: &'static str = "height_tint_fragment";
    const FRAGMENT_TAKES_INPUT: bool = false;

    fn wgsl_functions() -> Vec<&'static str> {
        vec![HEIGHT_TINT_WGSL]
    }
    fn wgsl_structs() -> Vec<String> {
        Vec::new()
    }
    fn vertex(
        _frame: &FrameUniforms,
        instance: &InstanceUniforms,
        _params: &TintParams,
        v: &Vertex,
    ) -> (ClipPoint, HeightVaryings) {
        let height = v.position.y();
        (
            instance.model_to_clip * v.position,
            HeightVaryings { height },
        )
    }
    fn fragment(
        _frame: &FrameUniforms,
        _instance: &InstanceUniforms,
        params: &TintParams,
        _textures: &[Arc<Texture>],
        v: &HeightVaryings,
        _input: &FragmentInput,
    ) -> Color<LinearRgba> {
        let b = v.height * 0.5 + 0.5;
        let t = params.tint;
        Color::<LinearRgba>::new(t.r() * b, t.g() * b, t.b() * b, t.a())
    }
}

const SIZE: u32 = 64;

/// The bytes an sRGB8 target stores for `c`.
fn srgb8(c: Color<LinearRgba>) -> [u8; 4] {
    let [r, g, b, a] = c.to_array();
    [
        encode_srgb8(r),
        encode_srgb8(g),
        encode_srgb8(b),
        (a * 255.0).round() as u8,
    ]
}

fn scene(tint: Color<LinearRgba>) -> Scene {
    let camera = Camera::look_at(
        Point3::new(0.0, 0.0, 3.0),
        Point3::ORIGIN,
        degs(45.0),
        SIZE,
        SIZE,
    )
    .unwrap();
    let mut scene = Scene::new(camera);
    scene.clear_color = linear_rgba(0.0, 0.0, 0.25, 1.0);
    scene.add(Instance {
        mesh: Arc::new(generate::uv_sphere(1.0, 32, 16).unwrap()),
        transform: Mat4::IDENTITY,
        material: Material::custom::<HeightTint>(TintParams { tint }),
    });
    scene
}

/// The same scene through the per-fragment API, calling the program's
/// stages directly.
fn reference(scene: &Scene, tint: Color<LinearRgba>) -> Target {
    let frame = scene.frame_uniforms().unwrap();
    let instance = scene.instance_uniforms(frame.world_to_clip).unwrap()[0];
    let inst = &scene.instances[0];
    let params = TintParams { tint };
    let mut target = Target::new(SIZE, SIZE, ColorFormat::Rgba8Srgb).unwrap();
    target.clear(scene.clear_color, 1.0);
    let state = PipelineState::from_raster(inst.material.raster_state());
    Rasterizer::new()
        .draw(
            &mut target,
            &state,
            &inst.mesh.vertices(),
            inst.mesh.indices(),
            |v| {
                let (clip, varyings) = HeightTint::vertex(&frame, &instance, &params, v);
                (clip, varyings.to_block())
            },
            |f| {
                let input = FragmentInput {
                    position: f.position,
                    depth: f.depth,
                    front_facing: f.front_facing,
                };
                Some(HeightTint::fragment(
                    &frame,
                    &instance,
                    &params,
                    &[],
                    &HeightVaryings::from_block(&f.varyings),
                    &input,
                ))
            },
        )
        .unwrap();
    target
}

#[test]
fn soft_backend_renders_a_user_program() {
    let tint = linear_rgba(1.0, 0.5, 0.0, 1.0);
    let scene = scene(tint);
    scene.validate().unwrap();
    let mut backend = SoftBackend::with_threads(2).unwrap();
    backend.render_to_target(&scene).unwrap();
    let target = backend.render_to_target(&scene).unwrap();

    // The corner is background.
    let bg = target.color_at(0, 0).unwrap();
    assert_eq!(srgb8(bg), srgb8(scene.clear_color));

    // The centre sees the sphere at y ≈ 0: half the tint, in its hue.
    let c = target.color_at(SIZE / 2, SIZE / 2).unwrap();
    assert!((c.r() - 0.5).abs() < 0.03, "{c:?}");
    assert!((c.g() - 0.25).abs() < 0.02, "{c:?}");
    assert!(c.b() < 0.01, "{c:?}");

    // Brighter towards the top (+y is up on screen), down the centre column
    // of sphere pixels.
    let column: Vec<f32> = (0..SIZE)
        .map(|y| target.color_at(SIZE / 2, y).unwrap())
        .filter(|p| srgb8(*p) != srgb8(scene.clear_color))
        .map(|p| p.r())
        .collect();
    assert!(column.len() > SIZE as usize / 3, "{}", column.len());
    assert!(column.windows(2).all(|w| w[0] >= w[1]), "{column:?}");
    assert!(
        column[0] > 0.85 && *column.last().unwrap() < 0.15,
        "{column:?}"
    );

    // Bit for bit what the per-fragment API gives with the same stages.
    let expected = reference(&scene, tint);
    for y in 0..SIZE {
        for x in 0..SIZE {
            assert_eq!(
                target.color_at(x, y).unwrap(),
                expected.color_at(x, y).unwrap(),
                "colour at {x},{y}"
            );
            assert_eq!(
                target.depth_at(x, y).unwrap().to_bits(),
                expected.depth_at(x, y).unwrap().to_bits(),
                "depth at {x},{y}"
            );
        }
    }

    // The parameters reach the shader: a green tint has no red.
    let green = backend
        .render_to_target(&self::scene(linear_rgba(0.0, 1.0, 0.0, 1.0)))
        .unwrap()
        .color_at(SIZE / 2, SIZE / 2)
        .unwrap();
    assert!(
        green.r() < 0.01 && (green.g() - 0.5).abs() < 0.03,
        "{green:?}"
    );
}

/// A big triangle over an 8×8 target, the varying 0 to 1 left to right.
fn triangle() -> [(ClipPoint, f32); 3] {
    [
        (ClipPoint::new(-1.0, -1.0, 0.5, 1.0), 0.0),
        (ClipPoint::new(3.0, -1.0, 0.5, 1.0), 1.0),
        (ClipPoint::new(-1.0, 3.0, 0.5, 1.0), 0.0),
    ]
}

#[test]
fn batch_discard_mask_drops_exactly_the_marked_fragments() {
    // 8 × 4 pixels: one batch of 32 (a batch holds a triangle's rows in a
    // tile), so bit 63 lies past it.
    let mut target = Target::new(8, 4, ColorFormat::Rgba8Srgb).unwrap();
    target.clear(linear_rgba(0.0, 0.0, 0.0, 1.0), 1.0);
    let mut raster = Rasterizer::new();
    let stats = raster
        .draw_batched(
            &mut target,
            &PipelineState::default(),
            &triangle(),
            &[0, 1, 2],
            |batch: &[(ClipPoint, f32)], out: &mut Vec<(ClipPoint, f32)>| {
                out.extend_from_slice(batch)
            },
            |inputs: &[FragmentInput], _: &[f32], out: &mut [Color<LinearRgba>]| {
                assert!(inputs.len() < 64);
                let mut discard = 0;
                for (i, (input, o)) in inputs.iter().zip(out).enumerate() {
                    *o = linear_rgba(1.0, 1.0, 1.0, 1.0);
                    // A checkerboard; bits past the batch must be ignored.
                    let (x, y) = (input.position.x() as u32, input.position.y() as u32);
                    if (x + y) % 2 == 1 {
                        discard |= 1 << i;
                    }
                }
                discard | 1 << 63
            },
        )
        .unwrap();
    assert_eq!(stats.fragments_shaded, 32);
    assert_eq!(stats.fragments_discarded, 16);
    assert_eq!(stats.fragments_written, 16);
    for y in 0..4 {
        for x in 0..8 {
            let written = target.depth_at(x, y).unwrap() < 1.0;
            assert_eq!(written, (x + y) % 2 == 0, "{x},{y}");
            assert_eq!(
                target.color_at(x, y).unwrap().r() > 0.99,
                written,
                "{x},{y}"
            );
        }
    }
}

#[test]
fn batch_vertex_shader_must_return_one_vertex_per_input() {
    let mut target = Target::new(8, 8, ColorFormat::Rgba8Srgb).unwrap();
    let mut raster = Rasterizer::new();
    let mut draw = |drop: usize| {
        target.clear(linear_rgba(0.0, 0.0, 0.0, 1.0), 1.0);
        raster.draw_batched(
            &mut target,
            &PipelineState::default(),
            &triangle(),
            &[0, 1, 2],
            |batch: &[(ClipPoint, f32)], out: &mut Vec<(ClipPoint, f32)>| {
                out.extend_from_slice(&batch[drop..])
            },
            |_: &[FragmentInput], _: &[f32], _: &mut [Color<LinearRgba>]| 0,
        )
    };
    // The first draw shades on the calling thread, later ones in parallel:
    // both check.
    for _ in 0..2 {
        let err = draw(1).unwrap_err();
        assert_eq!(
            err,
            DrawError::VertexShaderOutput {
                expected: 3,
                got: 2
            }
        );
        assert!(err.to_string().contains("2 vertices for a batch of 3"));
        assert_eq!(draw(0).unwrap().fragments_shaded, 64);
    }
}
