//! What the CPU fragment stage costs per fragment: the built-in Lambert
//! and Blinn–Phong models over a batch of 4096 fragments of a lit sphere
//! (one directional light, like the peers benchmark's scene), shaded
//!
//! - `scalar`: one fragment per call of the scalar stage
//!   (`Program::fragment_with_shadows`), the path before `#![wide]`;
//! - `wide`: the batch interface the CPU backend calls
//!   (`DynProgram::shade_fragments`), eight fragments per call of the
//!   eight-lane stage that `shader!` makes from the same source.
//!
//! Both give the same bits (`tests/wide.rs`). Timed side by side in one
//! run; read the ratio, not the absolute times.
//!
//! `cargo bench -p shaders --bench fragments`

use std::hint::black_box;
use std::sync::Arc;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use shaders::program::Varyings as _;
use shaders::shading::{SurfaceVaryings, blinn_phong, lambert};
use shaders::shadow::ShadowMaps;
use shaders::{
    Camera, FragmentInput, FrameUniforms, Instance, InstanceUniforms, Light, Material, NoParams,
    Program, Scene, Shading, VaryingBlock, generate,
};
use typed_math::{
    Color, Dir3, LinearRgba, Mat4, Normal3, Point2, Point3, Vec3, degs, linear_rgb, linear_rgba,
};

const FRAGMENTS: usize = 4096;

struct Batch {
    frame: FrameUniforms,
    instance: InstanceUniforms,
    blocks: Vec<VaryingBlock>,
    inputs: Vec<FragmentInput>,
}

fn batch() -> Batch {
    let camera = Camera::look_at(
        Point3::new(0.0, 0.0, 3.0),
        Point3::ORIGIN,
        degs(45.0),
        640,
        480,
    )
    .expect("camera");
    let mut scene = Scene::new(camera);
    scene.add_light(Light::Directional {
        direction: Dir3::new(Vec3::new(-1.0, -1.0, -1.0)).expect("direction"),
        color: linear_rgb(1.0, 1.0, 1.0),
        intensity: 1.0,
    });
    scene.add(Instance {
        mesh: Arc::new(generate::uv_sphere(1.0, 32, 16).expect("sphere")),
        transform: Mat4::IDENTITY,
        material: Material::new(Shading::Lambert, linear_rgba(0.8, 0.3, 0.2, 1.0)),
    });
    let frame = scene.frame_uniforms().expect("frame");
    let instance = scene
        .instance_uniforms(frame.world_to_clip)
        .expect("instances")[0];
    // Points over the front of the unit sphere, with their normals.
    let varyings: Vec<SurfaceVaryings> = (0..FRAGMENTS)
        .map(|i| {
            let (u, v) = ((i % 64) as f32 / 63.0 - 0.5, (i / 64) as f32 / 63.0 - 0.5);
            let z = (1.0 - u * u - v * v).max(0.0).sqrt();
            SurfaceVaryings {
                world_position: Point3::new(u, v, z),
                world_normal: Normal3::from_glam(glam::Vec3::new(u, v, z) * 1.01),
                uv: Point2::new(u, v),
                color: Color::<LinearRgba>::WHITE,
            }
        })
        .collect();
    let blocks = varyings.iter().map(|v| v.to_block()).collect();
    let inputs = (0..FRAGMENTS)
        .map(|i| FragmentInput {
            position: Point2::new((i % 64) as f32 + 0.5, (i / 64) as f32 + 0.5),
            depth: 0.5,
            front_facing: true,
        })
        .collect();
    Batch {
        frame,
        instance,
        blocks,
        inputs,
    }
}

fn scalar<P: Program<Params = NoParams, Varyings = SurfaceVaryings>>(
    b: &Batch,
    out: &mut [Color<LinearRgba>],
) {
    for ((o, block), input) in out.iter_mut().zip(&b.blocks).zip(&b.inputs) {
        *o = P::fragment_with_shadows(
            &b.frame,
            &b.instance,
            &NoParams,
            &[],
            &ShadowMaps::NONE,
            &SurfaceVaryings::from_block(block),
            input,
        );
    }
}

fn fragments(c: &mut Criterion) {
    let b = batch();
    let mut out = vec![Color::<LinearRgba>::TRANSPARENT; FRAGMENTS];
    let mut group = c.benchmark_group("fragments");
    group
        .sample_size(40)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    for (name, shading) in [
        ("lambert", Shading::Lambert),
        ("blinn_phong", Shading::BlinnPhong),
    ] {
        group.bench_function(format!("{name}/scalar"), |bench| {
            bench.iter(|| {
                match shading {
                    Shading::Lambert => scalar::<lambert::Shader>(&b, &mut out),
                    _ => scalar::<blinn_phong::Shader>(&b, &mut out),
                }
                black_box(&out);
            })
        });
        let program = shading.program();
        group.bench_function(format!("{name}/wide"), |bench| {
            bench.iter(|| {
                program.shade_fragments(
                    &b.frame,
                    &b.instance,
                    &[],
                    &[],
                    &b.inputs,
                    &b.blocks,
                    &mut out,
                );
                black_box(&out);
            })
        });
    }
    group.finish();
}

criterion_group!(benches, fragments);
criterion_main!(benches);
