//! Shader programs on the GPU: a user program written by hand (Rust stages
//! and WGSL functions) with its own uniform block and a texture, every
//! built-in model, and programs the GPU cannot run, which are errors naming
//! the program.

use std::sync::Arc;

use gpu_backend::{GpuBackend, GpuError};
use shaders::program::{FragmentInput, MAX_TEXTURES, NoParams, Program};
use shaders::{
    AddressMode, Backend, Camera, FilterMode, FrameUniforms, Image, Instance, InstanceUniforms,
    Light, Material, Mesh, Scene, Shading, Texture, Uv, Vertex, generate,
};
use typed_math::{
    ClipPoint, Color, Dir3, LinearRgb, LinearRgba, Mat4, Point2, Point3, Srgba8, Vec3, degs,
    linear_rgba,
};

fn skip_gpu() -> bool {
    std::env::var("TYPED3D_SKIP_GPU_TESTS").is_ok_and(|v| v == "1")
}

fn gpu() -> GpuBackend {
    GpuBackend::new().expect("a Vulkan adapter: apt-get install mesa-vulkan-drivers")
}

shaders::wgsl_struct! {
    /// The tint's uniform block.
    pub struct TintParams {
        pub tint: Color<LinearRgba>,
    }
}

shaders::varyings! {
    /// Only texture coordinates.
    pub struct UvVaryings {
        pub uv: Point2<Uv>,
    }
}

/// A texture multiplied by a per-material tint, unlit.
struct Tinted;

const TINTED_WGSL: &str = "fn tinted_vertex(v: Vertex) -> VertexResult {
    var out: UvVaryings;
    out.uv = v.uv;
    return VertexResult(instance.model_to_clip * vec4<f32>(v.position, 1.0), out);
}
fn tinted_fragment(in: UvVaryings) -> vec4<f32> {
    return textureSample(picture, picture_sampler, in.uv) * material.tint;
}
";

impl Program for Tinted {
    type Params = TintParams;
    type Varyings = UvVaryings;
    const NAME: &'static str = "tinted";
    const TEXTURES: &'static [&'static str] = &["picture"];
    const VERTEX_FN: &'static str = "tinted_vertex";
    const FRAGMENT_FN: &'static str = "tinted_fragment";
    const FRAGMENT_TAKES_INPUT: bool = false;
    fn wgsl_functions() -> Vec<&'static str> {
        vec![TINTED_WGSL]
    }
    fn wgsl_structs() -> Vec<String> {
        Vec::new()
    }
    fn vertex(
        _frame: &FrameUniforms,
        instance: &InstanceUniforms,
        _params: &TintParams,
        v: &Vertex,
    ) -> (ClipPoint, UvVaryings) {
        (instance.model_to_clip * v.position, UvVaryings { uv: v.uv })
    }
    fn fragment(
        _frame: &FrameUniforms,
        _instance: &InstanceUniforms,
        params: &TintParams,
        textures: &[Arc<Texture>],
        v: &UvVaryings,
        _input: &FragmentInput,
    ) -> Color<LinearRgba> {
        textures[0].sample(v.uv) * params.tint
    }
}

/// A program whose WGSL calls a function that does not exist.
struct Broken;

impl Program for Broken {
    type Params = NoParams;
    type Varyings = UvVaryings;
    const NAME: &'static str = "broken on purpose";
    const TEXTURES: &'static [&'static str] = &[];
    const VERTEX_FN: &'static str = "broken_vertex";
    const FRAGMENT_FN: &'static str = "broken_fragment";
    const FRAGMENT_TAKES_INPUT: bool = false;
    fn wgsl_functions() -> Vec<&'static str> {
        vec![
            "fn broken_vertex(v: Vertex) -> VertexResult { return no_such_function(v); }\n\
             fn broken_fragment(in: UvVaryings) -> vec4<f32> { return vec4<f32>(1.0); }\n",
        ]
    }
    fn wgsl_structs() -> Vec<String> {
        Vec::new()
    }
    fn vertex(
        _: &FrameUniforms,
        instance: &InstanceUniforms,
        _: &NoParams,
        v: &Vertex,
    ) -> (ClipPoint, UvVaryings) {
        (instance.model_to_clip * v.position, UvVaryings { uv: v.uv })
    }
    fn fragment(
        _: &FrameUniforms,
        _: &InstanceUniforms,
        _: &NoParams,
        _: &[Arc<Texture>],
        _: &UvVaryings,
        _: &FragmentInput,
    ) -> Color<LinearRgba> {
        Color::<LinearRgba>::WHITE
    }
}

/// A program with more textures than the GPU backend binds.
struct TooManyTextures;

impl Program for TooManyTextures {
    type Params = NoParams;
    type Varyings = UvVaryings;
    const NAME: &'static str = "too many textures";
    const TEXTURES: &'static [&'static str] = &["t0", "t1", "t2", "t3", "t4"];
    const VERTEX_FN: &'static str = "tinted_vertex";
    const FRAGMENT_FN: &'static str = "none_fragment";
    const FRAGMENT_TAKES_INPUT: bool = false;
    fn wgsl_functions() -> Vec<&'static str> {
        vec![
            TINTED_WGSL,
            "fn none_fragment(in: UvVaryings) -> vec4<f32> { return vec4<f32>(1.0); }\n",
        ]
    }
    fn wgsl_structs() -> Vec<String> {
        Vec::new()
    }
    fn vertex(
        _: &FrameUniforms,
        instance: &InstanceUniforms,
        _: &NoParams,
        v: &Vertex,
    ) -> (ClipPoint, UvVaryings) {
        (instance.model_to_clip * v.position, UvVaryings { uv: v.uv })
    }
    fn fragment(
        _: &FrameUniforms,
        _: &InstanceUniforms,
        _: &NoParams,
        _: &[Arc<Texture>],
        _: &UvVaryings,
        _: &FragmentInput,
    ) -> Color<LinearRgba> {
        Color::<LinearRgba>::WHITE
    }
}

/// A unit quad in the z = 0 plane facing +z, u growing with x.
fn quad() -> Arc<Mesh> {
    let positions = vec![
        Point3::new(-0.5, -0.5, 0.0),
        Point3::new(0.5, -0.5, 0.0),
        Point3::new(0.5, 0.5, 0.0),
        Point3::new(-0.5, 0.5, 0.0),
    ];
    let uvs = vec![
        Point2::new(0.0, 0.5),
        Point2::new(1.0, 0.5),
        Point2::new(1.0, 0.5),
        Point2::new(0.0, 0.5),
    ];
    let mesh = Mesh::new(positions, vec![[0, 1, 2], [0, 2, 3]]).unwrap();
    Arc::new(mesh.with_uvs(uvs).unwrap())
}

/// Two texels: red on the left, green on the right, sampled nearest.
fn red_green() -> Arc<Texture> {
    let image = Image::from_rgba8(2, 1, &[255, 0, 0, 255, 0, 255, 0, 255]).unwrap();
    Arc::new(Texture::new(image, FilterMode::Nearest, AddressMode::ClampToEdge).unwrap())
}

fn camera(size: u32) -> Camera {
    Camera::look_at(
        Point3::new(0.0, 0.0, 3.0),
        Point3::ORIGIN,
        degs(45.0),
        size,
        size,
    )
    .unwrap()
}

/// The pixel column that world-space `x` on the z = 0 plane lands in,
/// for [`camera`].
fn column(x: f32, size: u32) -> u32 {
    let half_width = 3.0 * (22.5f32).to_radians().tan();
    ((x / half_width + 1.0) * 0.5 * size as f32) as u32
}

fn close(a: Color<Srgba8>, b: Color<Srgba8>) -> bool {
    a.to_array()
        .iter()
        .zip(b.to_array())
        .all(|(x, y)| x.abs_diff(y) <= 1)
}

#[test]
fn a_user_program_renders_with_its_params_and_texture() {
    if skip_gpu() {
        eprintln!("SKIPPED (TYPED3D_SKIP_GPU_TESTS=1)");
        return;
    }
    let size = 64;
    let mut scene = Scene::new(camera(size));
    let texture = red_green();
    let tints = [
        linear_rgba(1.0, 1.0, 1.0, 1.0),
        linear_rgba(0.25, 0.5, 1.0, 1.0),
    ];
    // Two instances of one program side by side, each with its own block.
    for (offset, tint) in [-0.55, 0.55].into_iter().zip(tints) {
        scene.add(Instance {
            mesh: quad(),
            transform: Mat4::translate(Vec3::new(offset, 0.0, 0.0)),
            material: Material::custom::<Tinted>(TintParams { tint }).with_texture(texture.clone()),
        });
    }
    let mut gpu = gpu();
    let image = gpu.render(&scene).expect("the user program renders");

    // What the Rust fragment stage says each half of each quad is.
    let frame = scene.frame_uniforms().unwrap();
    let instance = scene.instance_uniforms(frame.world_to_clip).unwrap()[0];
    let expected = |tint, u: f32| {
        let input = FragmentInput {
            position: Point2::new(0.0, 0.0),
            depth: 0.5,
            front_facing: true,
        };
        let v = UvVaryings {
            uv: Point2::new(u, 0.5),
        };
        let linear = Tinted::fragment(
            &frame,
            &instance,
            &TintParams { tint },
            std::slice::from_ref(&texture),
            &v,
            &input,
        );
        linear.to_srgb8()
    };
    let row = size / 2;
    let cases = [
        (-0.8, tints[0], 0.25),
        (-0.3, tints[0], 0.75),
        (0.3, tints[1], 0.25),
        (0.8, tints[1], 0.75),
    ];
    for (x, tint, u) in cases {
        let got = image.pixel(column(x, size), row).unwrap();
        let want = expected(tint, u);
        assert!(close(got, want), "at x = {x}: {got:?}, want {want:?}");
    }
    // The tints really differ: full red against a quarter of it.
    let left = image.pixel(column(-0.8, size), row).unwrap().to_array();
    let right = image.pixel(column(0.3, size), row).unwrap().to_array();
    assert_eq!((left[0], left[1]), (255, 0));
    assert!(
        right[0] > 100 && right[0] < 160 && right[1] == 0,
        "{right:?}"
    );
    // Outside the quads: the clear colour.
    assert_eq!(image.pixel(0, 0).unwrap(), scene.clear_color.to_srgb8());

    // A new block next frame reaches the GPU (the pipeline is reused).
    scene.instances[0].material =
        Material::custom::<Tinted>(TintParams { tint: tints[1] }).with_texture(texture.clone());
    let image = gpu.render(&scene).unwrap();
    let got = image.pixel(column(-0.8, size), row).unwrap();
    assert!(close(got, expected(tints[1], 0.25)), "{got:?}");
}

#[test]
fn every_builtin_model_renders() {
    if skip_gpu() {
        eprintln!("SKIPPED (TYPED3D_SKIP_GPU_TESTS=1)");
        return;
    }
    let size = 32;
    let mut gpu = gpu();
    let sphere = Arc::new(generate::uv_sphere(1.0, 24, 12).unwrap());
    let mut colours = Vec::new();
    for shading in Shading::ALL {
        let mut scene = Scene::new(camera(size));
        scene.add_light(Light::Directional {
            direction: Dir3::new(Vec3::new(-1.0, -1.0, -1.0)).unwrap(),
            color: Color::<LinearRgb>::WHITE,
            intensity: 1.0,
        });
        let mut material = Material::new(shading, linear_rgba(0.8, 0.3, 0.2, 1.0));
        for _ in 0..shading.program().texture_count() {
            material = material.with_texture(red_green());
        }
        scene.add(Instance {
            mesh: sphere.clone(),
            transform: Mat4::IDENTITY,
            material,
        });
        let image = gpu
            .render(&scene)
            .unwrap_or_else(|e| panic!("{shading:?}: {e}"));
        let clear = scene.clear_color.to_srgb8();
        let covered = image.pixels().iter().filter(|&&p| p != clear).count();
        // The sphere covers about 40% of the image.
        assert!(
            covered > image.pixels().len() / 4,
            "{shading:?} covered {covered} pixels"
        );
        colours.push(image.pixel(size / 2, size / 2).unwrap());
    }
    // Each model gives its own colour at the centre.
    for (i, a) in colours.iter().enumerate() {
        for b in &colours[i + 1..] {
            assert_ne!(a, b, "two models gave the same centre colour: {colours:?}");
        }
    }
}

#[test]
fn wgsl_that_does_not_compile_is_an_error_naming_the_program() {
    if skip_gpu() {
        eprintln!("SKIPPED (TYPED3D_SKIP_GPU_TESTS=1)");
        return;
    }
    let mut gpu = gpu();
    let mut scene = Scene::new(camera(16));
    scene.add(Instance {
        mesh: quad(),
        transform: Mat4::IDENTITY,
        material: Material::custom::<Broken>(NoParams),
    });
    let err = gpu.render(&scene).unwrap_err();
    match &err {
        GpuError::Shader { program, message } => {
            assert_eq!(*program, "broken on purpose");
            assert!(message.contains("no_such_function"), "{message}");
        }
        other => panic!("expected a shader error, got {other:?}"),
    }
    assert!(err.to_string().contains("broken on purpose"), "{err}");
    // The backend stays usable, and the same error comes back next time.
    let good = Material::custom::<Tinted>(TintParams {
        tint: linear_rgba(1.0, 1.0, 1.0, 1.0),
    })
    .with_texture(red_green());
    let mut fixed = scene.clone();
    fixed.instances[0].material = good;
    assert!(gpu.render(&fixed).is_ok());
    assert!(matches!(gpu.render(&scene), Err(GpuError::Shader { .. })));
}

#[test]
fn programs_over_the_binding_limits_are_errors() {
    if skip_gpu() {
        eprintln!("SKIPPED (TYPED3D_SKIP_GPU_TESTS=1)");
        return;
    }
    let mut gpu = gpu();
    let mut scene = Scene::new(camera(16));
    let mut material = Material::custom::<TooManyTextures>(NoParams);
    for _ in 0..TooManyTextures::TEXTURES.len() {
        material = material.with_texture(red_green());
    }
    assert!(TooManyTextures::TEXTURES.len() > MAX_TEXTURES);
    scene.add(Instance {
        mesh: quad(),
        transform: Mat4::IDENTITY,
        material,
    });
    // The scene refuses it before any GPU work, as the CPU backend does.
    let err = gpu.render(&scene).unwrap_err();
    assert!(
        matches!(
            &err,
            GpuError::Scene(shaders::SceneError::ProgramTooLarge {
                program: "too many textures",
                textures: 5,
                ..
            })
        ),
        "{err:?}"
    );
}

shaders::wgsl_struct! {
    /// 320 bytes: more than `MAX_PARAMS_SIZE`.
    pub struct HugeParams {
        pub a: glam::Mat4,
        pub b: glam::Mat4,
        pub c: glam::Mat4,
        pub d: glam::Mat4,
        pub e: glam::Mat4,
    }
}

/// A program whose uniform block is larger than a material slot.
struct HugeBlock;

impl Program for HugeBlock {
    type Params = HugeParams;
    type Varyings = UvVaryings;
    const NAME: &'static str = "huge block";
    const TEXTURES: &'static [&'static str] = &[];
    const VERTEX_FN: &'static str = "tinted_vertex";
    const FRAGMENT_FN: &'static str = "huge_fragment";
    const FRAGMENT_TAKES_INPUT: bool = false;
    fn wgsl_functions() -> Vec<&'static str> {
        vec![
            TINTED_WGSL,
            "fn huge_fragment(in: UvVaryings) -> vec4<f32> { return material.e[0]; }\n",
        ]
    }
    fn wgsl_structs() -> Vec<String> {
        Vec::new()
    }
    fn vertex(
        _: &FrameUniforms,
        instance: &InstanceUniforms,
        _: &HugeParams,
        v: &Vertex,
    ) -> (ClipPoint, UvVaryings) {
        (instance.model_to_clip * v.position, UvVaryings { uv: v.uv })
    }
    fn fragment(
        _: &FrameUniforms,
        _: &InstanceUniforms,
        params: &HugeParams,
        _: &[Arc<Texture>],
        _: &UvVaryings,
        _: &FragmentInput,
    ) -> Color<LinearRgba> {
        Color::<LinearRgba>::from_array(params.e.x_axis.to_array())
    }
}

#[test]
fn uniform_blocks_larger_than_a_slot_are_errors() {
    if skip_gpu() {
        eprintln!("SKIPPED (TYPED3D_SKIP_GPU_TESTS=1)");
        return;
    }
    assert!(size_of::<HugeParams>() > shaders::program::MAX_PARAMS_SIZE);
    let mut gpu = gpu();
    let mut scene = Scene::new(camera(16));
    let material = Material::custom::<HugeBlock>(bytemuck::Zeroable::zeroed());
    // Refused by the scene, drawn or not (even on a mesh without
    // triangles), the same way on both backends.
    scene.add(Instance {
        mesh: Arc::new(Mesh::new(vec![], vec![]).unwrap()),
        transform: Mat4::IDENTITY,
        material: material.clone(),
    });
    let err = gpu.render(&scene).unwrap_err();
    assert!(
        matches!(
            &err,
            GpuError::Scene(shaders::SceneError::ProgramTooLarge {
                program: "huge block",
                params_size: 320,
                ..
            })
        ),
        "{err:?}"
    );
    scene.instances[0].material =
        Material::new(shaders::Shading::Unlit, linear_rgba(1.0, 1.0, 1.0, 1.0));
    scene.add(Instance {
        mesh: quad(),
        transform: Mat4::IDENTITY,
        material,
    });
    assert!(gpu.render(&scene).is_err());
}

#[test]
fn alternating_scenes_each_get_their_own_uniforms() {
    if skip_gpu() {
        eprintln!("SKIPPED (TYPED3D_SKIP_GPU_TESTS=1)");
        return;
    }
    // The backend skips uniform writes whose bytes did not change: frames
    // that alternate between two scenes (colour, light, transform) must
    // still draw each scene as it is, and repeat a frame exactly.
    let size = 32;
    let sphere = Arc::new(generate::uv_sphere(1.0, 24, 12).unwrap());
    let scene = |colour: Color<LinearRgba>, light: Vec3<typed_math::World>, dx: f32| {
        let mut scene = Scene::new(camera(size));
        scene.add_light(Light::Directional {
            direction: Dir3::new(light).unwrap(),
            color: Color::<LinearRgb>::WHITE,
            intensity: 1.0,
        });
        scene.add(Instance {
            mesh: sphere.clone(),
            transform: Mat4::translate(Vec3::new(dx, 0.0, 0.0)),
            material: Material::new(Shading::Lambert, colour),
        });
        scene
    };
    let a = scene(
        linear_rgba(0.8, 0.3, 0.2, 1.0),
        Vec3::new(-1.0, -1.0, -1.0),
        0.0,
    );
    let b = scene(
        linear_rgba(0.1, 0.6, 0.9, 1.0),
        Vec3::new(1.0, 0.0, -1.0),
        0.3,
    );
    let mut gpu = gpu();
    let first_a = gpu.render(&a).unwrap();
    let first_b = gpu.render(&b).unwrap();
    assert_ne!(first_a, first_b);
    for _ in 0..2 {
        assert_eq!(gpu.render(&a).unwrap(), first_a);
        assert_eq!(gpu.render(&b).unwrap(), first_b);
    }
    // A fresh backend draws the second scene the same as the reused one.
    assert_eq!(self::gpu().render(&b).unwrap(), first_b);
}

#[test]
fn render_into_matches_render_and_reuses_any_image() {
    if skip_gpu() {
        return;
    }
    let mut gpu = gpu();
    let mut image = Image::new(3, 5, Color::<Srgba8>::new(9, 9, 9, 9)).expect("image");
    // 64 is a width without row padding, 40 and 50 need it.
    for size in [40u32, 64, 50] {
        let mut scene = Scene::new(camera(size));
        scene.add_light(Light::Directional {
            direction: Dir3::new(Vec3::new(-1.0, -1.0, -1.0)).expect("direction"),
            color: typed_math::linear_rgb(1.0, 1.0, 1.0),
            intensity: 1.0,
        });
        scene.add(Instance {
            mesh: quad(),
            transform: Mat4::IDENTITY,
            material: Material::new(Shading::Lambert, linear_rgba(0.8, 0.3, 0.2, 1.0)),
        });
        let expected = gpu.render(&scene).expect("render");
        gpu.render_into(&scene, &mut image).expect("render_into");
        assert_eq!(image, expected, "{size}×{size}");
    }
}
