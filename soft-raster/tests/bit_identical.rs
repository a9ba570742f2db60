//! Bit-exactness guard for optimizations: every scene here is rendered and
//! its colour and depth buffers hashed; the expected hashes were recorded
//! with the unoptimized rasterizer (commit `de6aad6`), then re-recorded for
//! three deliberate changes: the exact-plane clipping fix, the third
//! barycentric taken from its own edge value instead of `1 − l1 − l2`, and
//! lavapipe's arithmetic (issue 10: fused viewport, ties-to-even snapping,
//! `1/w` multiply, depth plane through the unsnapped vertices; for clipped
//! triangles an exact f64 plane), which
//! changes depth bits everywhere and colours only where surfaces overlap at
//! nearly equal depth or a vertex sits on a rounding tie. Any
//! other change to how a pixel is computed, even one ulp of depth, changes a
//! hash.
//!
//! The hashes depend on IEEE f32 arithmetic only (Rust has no fast-math) and
//! on `f32::sin_cos` in mesh generation; should a platform's libm round a
//! sphere vertex differently, re-record them there with the unoptimized
//! rasterizer (`GOLDEN_PRINT=1 cargo test -p soft-raster --test bit_identical --
//! --nocapture`).

use std::sync::Arc;

use shaders::{Blend, Camera, Instance, Light, Material, Mesh, Scene, Shading, generate, load_obj};
use soft_raster::{
    ColorFormat, CullMode, DepthCompare, FrontFace, Interpolation, PipelineState, Rasterizer,
    SoftBackend, Target,
};
use typed_math::{ClipPoint, Dir3, Mat4, Point3, Vec3, degs, linear_rgb, linear_rgba};

struct Fnv(u64);
impl Fnv {
    fn new() -> Self {
        Self(0xcbf2_9ce4_8422_2325)
    }
    fn bytes(&mut self, b: &[u8]) {
        for &x in b {
            self.0 ^= u64::from(x);
            self.0 = self.0.wrapping_mul(0x0100_0000_01b3);
        }
    }
}

fn hash_target(t: &Target) -> u64 {
    let mut h = Fnv::new();
    for y in 0..t.height() {
        for x in 0..t.width() {
            let c = t.color_at(x, y).unwrap().to_array();
            for v in c {
                h.bytes(&v.to_bits().to_le_bytes());
            }
            h.bytes(&t.depth_at(x, y).unwrap().to_bits().to_le_bytes());
        }
    }
    h.0
}

fn camera(eye: Point3<typed_math::World>, w: u32, h: u32) -> Camera {
    Camera::look_at(eye, Point3::new(0.0, 0.5, 0.0), degs(50.0), w, h).unwrap()
}

fn lights(scene: &mut Scene) {
    scene
        .add_light(Light::Directional {
            direction: Dir3::new(Vec3::new(-1.0, -1.5, -1.0)).unwrap(),
            color: linear_rgb(1.0, 0.95, 0.9),
            intensity: 1.0,
        })
        .add_light(Light::Point {
            position: Point3::new(3.0, 2.0, 3.0),
            color: linear_rgb(0.3, 0.5, 1.0),
            intensity: 8.0,
        });
}

fn scenes() -> Vec<(&'static str, Scene)> {
    let mut out = Vec::new();

    // A plain Lambert sphere, off-centre so that it straddles tiles.
    let mut s = Scene::new(camera(Point3::new(0.3, 0.7, 3.0), 320, 240));
    lights(&mut s);
    s.add(Instance {
        mesh: Arc::new(generate::uv_sphere(1.0, 64, 32).unwrap()),
        transform: Mat4::IDENTITY,
        material: Material::new(Shading::Lambert, linear_rgba(0.8, 0.3, 0.2, 1.0)),
    });
    out.push(("sphere", s));

    // The example scene plus a ground plane through the near plane (clipped
    // triangles) and an odd target size (partial tiles).
    let bunny = Arc::new(
        load_obj(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../shaders/assets/bunny.obj"
        ))
        .unwrap(),
    );
    let mut s = Scene::new(camera(Point3::new(0.0, 3.0, 9.0), 333, 201));
    lights(&mut s);
    s.ambient = linear_rgb(0.03, 0.03, 0.04);
    s.add(Instance {
        mesh: bunny,
        transform: Mat4::uniform_scale(0.5).then_translate(Vec3::new(-1.5, -1.0, 0.0)),
        material: Material::new(Shading::BlinnPhong, linear_rgba(0.8, 0.7, 0.6, 1.0)),
    });
    s.add(Instance {
        mesh: Arc::new(generate::uv_sphere(1.0, 48, 24).unwrap()),
        transform: Mat4::translate(Vec3::new(2.0, 1.0, 0.0)),
        material: Material::new(Shading::Normals, linear_rgba(0.2, 0.6, 0.3, 1.0)),
    });
    s.add(Instance {
        mesh: Arc::new(generate::plane(200.0, 200.0, 3, 3).unwrap()),
        transform: Mat4::translate(Vec3::new(0.0, -1.0, 0.0)),
        material: Material::new(Shading::Depth, linear_rgba(1.0, 1.0, 1.0, 1.0)),
    });
    out.push(("bunny", s));

    // Alpha-blended and additive layers over an opaque torus.
    let mut s = Scene::new(camera(Point3::new(0.5, 1.0, 4.0), 256, 256));
    lights(&mut s);
    s.add(Instance {
        mesh: Arc::new(generate::torus(1.0, 0.4, 40, 20).unwrap()),
        transform: Mat4::rotate_x(degs(60.0)),
        material: Material::new(Shading::BlinnPhong, linear_rgba(0.3, 0.4, 0.9, 1.0)),
    });
    for (k, blend) in [Blend::AlphaOver, Blend::Additive, Blend::AlphaOver]
        .into_iter()
        .enumerate()
    {
        s.add(Instance {
            mesh: Arc::new(generate::icosphere(0.8, 2).unwrap()),
            transform: Mat4::translate(Vec3::new(-0.8 + 0.8 * k as f32, 0.5, 0.5)),
            material: Material::new(Shading::Lambert, linear_rgba(0.9, 0.5, 0.1, 0.4))
                .with_blend(blend),
        });
    }
    out.push(("blend", s));

    // Many tiny triangles: a dense sphere far away.
    let mut s = Scene::new(camera(Point3::new(0.0, 0.5, 12.0), 200, 150));
    lights(&mut s);
    s.add(Instance {
        mesh: Arc::new(generate::uv_sphere(1.0, 300, 150).unwrap()),
        transform: Mat4::translate(Vec3::new(0.2, 0.5, 0.0)),
        material: Material::new(Shading::Lambert, linear_rgba(0.8, 0.8, 0.8, 1.0)),
    });
    out.push(("tiny", s));

    // Full-screen quads, every layer passing the depth test.
    let mut positions = Vec::new();
    let mut tris = Vec::new();
    for k in 0..4u32 {
        let z = -0.3 + 0.1 * k as f32;
        let s = 8.0 - k as f32;
        let base = positions.len() as u32;
        positions.extend([
            Point3::new(-s, -s, z),
            Point3::new(s, -s, z),
            Point3::new(s, s, z),
            Point3::new(-s, s, z),
        ]);
        tris.push([base, base + 1, base + 2]);
        tris.push([base, base + 2, base + 3]);
    }
    let mut s = Scene::new(camera(Point3::new(0.0, 0.5, 3.0), 130, 70));
    lights(&mut s);
    s.add(Instance {
        mesh: Arc::new(Mesh::new(positions, tris).unwrap()),
        transform: Mat4::IDENTITY,
        material: Material::new(Shading::Lambert, linear_rgba(0.5, 0.5, 0.5, 1.0)),
    });
    out.push(("quads", s));
    out
}

/// Recorded with the unoptimized rasterizer.
const EXPECTED: &[(&str, u64)] = &[
    ("sphere", 0x775718704bc7ccb1),
    ("bunny", 0x2b548b601f67b887),
    ("blend", 0x88fbcf66a1b614ff),
    ("tiny", 0x5f52a1362bab7cfd),
    ("quads", 0x9e47db257c0b38ca),
];

#[test]
fn backend_scenes_are_bit_identical_to_the_reference() {
    let print = std::env::var_os("GOLDEN_PRINT").is_some();
    for (name, scene) in scenes() {
        let mut hashes = Vec::new();
        for threads in [1, 3] {
            let mut backend = SoftBackend::with_threads(threads).unwrap();
            // Twice: the second frame reuses every cached buffer.
            backend.render_to_target(&scene).unwrap();
            hashes.push(hash_target(backend.render_to_target(&scene).unwrap()));
        }
        assert_eq!(hashes[0], hashes[1], "{name}: thread counts differ");
        if print {
            println!("(\"{name}\", {:#018x}),", hashes[0]);
        } else {
            let expected = EXPECTED.iter().find(|(n, _)| *n == name).unwrap().1;
            assert_eq!(hashes[0], expected, "{name} changed");
        }
    }
}

/// A small deterministic generator (xorshift64*).
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f32 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let r = self.0.wrapping_mul(0x2545_f491_4f6c_dd1d);
        (r >> 40) as f32 / (1u64 << 24) as f32
    }
    fn range(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * self.next()
    }
}

fn random_draw(seed: u64, state: PipelineState, format: ColorFormat) -> u64 {
    let mut rng = Rng(seed);
    let mut vertices = Vec::new();
    for _ in 0..600 {
        // Mostly on screen, some far outside, some behind the eye.
        let spread = if rng.next() < 0.8 { 1.3 } else { 40.0 };
        let w = if rng.next() < 0.9 {
            rng.range(0.5, 3.0)
        } else {
            rng.range(-1.0, 0.5)
        };
        let p = ClipPoint::new(
            rng.range(-spread, spread) * w,
            rng.range(-spread, spread) * w,
            rng.range(-0.2, 1.1) * w,
            w,
        );
        let c = linear_rgba(rng.next(), rng.next(), rng.next(), rng.range(0.2, 1.0));
        vertices.push((p, c));
    }
    let mut indices = Vec::new();
    for _ in 0..400 {
        // Neighbouring vertices make small triangles, random ones big ones.
        let i = (rng.next() * 590.0) as u32;
        if rng.next() < 0.5 {
            indices.extend([i, i + 1 + (rng.next() * 8.0) as u32, i + 2]);
        } else {
            indices.extend([i, (rng.next() * 599.0) as u32, (rng.next() * 599.0) as u32]);
        }
    }
    // Tiny triangles around pixel centres, exercising the fill rule.
    let base = vertices.len() as u32;
    for k in 0..200 {
        let (x, y) = (rng.range(-1.0, 1.0), rng.range(-1.0, 1.0));
        let d = 2.0 / 97.0 * rng.range(0.1, 2.0);
        for (dx, dy) in [(0.0, 0.0), (d, 0.0), (0.0, d)] {
            vertices.push((
                ClipPoint::new(x + dx, y + dy, 0.5, 1.0),
                linear_rgba(1.0, 0.5, 0.25, 1.0),
            ));
        }
        let b = base + 3 * k;
        if k % 2 == 0 {
            indices.extend([b, b + 1, b + 2]);
        } else {
            indices.extend([b, b + 2, b + 1]);
        }
    }
    let mut hashes = Vec::new();
    for threads in [1, 2] {
        let mut target = Target::new(97, 83, format).unwrap();
        target.clear(linear_rgba(0.1, 0.2, 0.3, 1.0), 0.6);
        let mut raster = Rasterizer::with_threads(threads).unwrap();
        let frag = |f: &soft_raster::Fragment<typed_math::Color<typed_math::LinearRgba>>| {
            // Discard a pattern, to exercise the discard path.
            if (f.position.x() as u32 + f.position.y() as u32).is_multiple_of(7) {
                None
            } else {
                Some(f.varyings)
            }
        };
        raster
            .draw(&mut target, &state, &vertices, &indices, |v| *v, frag)
            .unwrap();
        hashes.push(hash_target(&target));
    }
    assert_eq!(hashes[0], hashes[1], "thread counts differ");
    hashes[0]
}

const EXPECTED_RANDOM: &[u64] = &[
    0x6bb7086e84a24fa7,
    0x4aaaf26611e99334,
    0x85bbaad03a81b037,
    0x690a960194ac5a3f,
    0xd2819aab8ccb05dc,
    0x236a0be29d996de7,
    0xf19f8c98fa2e7598,
    0xfb6df33114d72f09,
];

#[test]
fn random_draws_are_bit_identical_to_the_reference() {
    let print = std::env::var_os("GOLDEN_PRINT").is_some();
    let states = [
        PipelineState::default(),
        PipelineState {
            cull: CullMode::None,
            depth_compare: DepthCompare::LessEqual,
            blend: Blend::AlphaOver,
            interpolation: Interpolation::Linear,
            ..PipelineState::default()
        },
        PipelineState {
            cull: CullMode::Front,
            front_face: FrontFace::Cw,
            depth_compare: DepthCompare::Always,
            depth_write: false,
            blend: Blend::Additive,
            interpolation: Interpolation::Flat,
        },
        PipelineState {
            cull: CullMode::None,
            depth_compare: DepthCompare::Greater,
            ..PipelineState::default()
        },
    ];
    let mut k = 0;
    for (s, state) in states.iter().enumerate() {
        for format in [ColorFormat::Rgba8Srgb, ColorFormat::Rgba32Float] {
            let h = random_draw(0x9e37_79b9_7f4a_7c15 ^ (s as u64 + 1), *state, format);
            if print {
                println!("{h:#018x},");
            } else {
                assert_eq!(h, EXPECTED_RANDOM[k], "state {s}, {format:?} changed");
            }
            k += 1;
        }
    }
}
