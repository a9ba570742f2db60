//! Allocations that scale with a user-given size are errors, not aborts,
//! when memory runs out.
//!
//! Each test re-runs this test binary as a child process, filtered to
//! itself and marked by [`CASE`], which limits its own address space with
//! `setrlimit(RLIMIT_AS)` and then asks for more than the limit leaves. An
//! abort (`memory allocation of N bytes failed`) kills only the child; the
//! parent sees the signal and fails with the child's output.
#![cfg(target_os = "linux")]

use std::process::Command;
use std::sync::Arc;

use rustix::process::{Resource, Rlimit, setrlimit};
use shaders::{
    AddressMode, Backend, Camera, DecodeLimits, FilterMode, Image, ImageError, Instance, Material,
    Scene, Shading, Texture, generate,
};
use soft_raster::backend::SoftError;
use soft_raster::{ColorFormat, DrawError, SoftBackend, Target};
use typed_math::{Color, Mat4, Point3, Srgba8, degs, linear_rgba};

/// Environment variable naming the test a child process runs.
const CASE: &str = "TYPED3D_MEMORY_LIMIT_CASE";
const MIB: u64 = 1 << 20;

/// Runs `body` in a child process; `body` gets a function that limits the
/// address space to what is mapped now plus the given bytes.
fn in_child(name: &str, body: impl FnOnce(&dyn Fn(u64))) {
    if std::env::var(CASE).as_deref() == Ok(name) {
        body(&|extra| {
            let limit = mapped_bytes() + extra;
            setrlimit(
                Resource::As,
                Rlimit {
                    current: Some(limit),
                    maximum: None,
                },
            )
            .expect("setrlimit(RLIMIT_AS)");
        });
        println!("case {name}: passed under the limit");
        return;
    }
    let out = Command::new(std::env::current_exe().unwrap())
        .args([name, "--exact", "--nocapture", "--test-threads=1"])
        .env(CASE, name)
        // One malloc arena: threads do not reserve 64 MiB each.
        .env("MALLOC_ARENA_MAX", "1")
        .output()
        .expect("cannot re-run the test binary");
    let (stdout, stderr) = (
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr),
    );
    assert!(
        out.status.success() && stdout.contains(&format!("case {name}: passed under the limit")),
        "{name}: the child under a memory limit ended with {} (an abort is a failure)\n\
         --- stdout\n{stdout}\n--- stderr\n{stderr}",
        out.status
    );
}

/// The process's mapped address space (`VmSize`), which RLIMIT_AS bounds.
fn mapped_bytes() -> u64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap();
    let kib: u64 = status
        .lines()
        .find_map(|l| l.strip_prefix("VmSize:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
        .expect("VmSize in /proc/self/status");
    kib * 1024
}

/// A scene of `width × height` pixels, with a sphere if `sphere`.
fn scene(width: u32, height: u32, sphere: bool) -> Scene {
    let camera = Camera::look_at(
        Point3::new(0.0, 0.0, 3.0),
        Point3::ORIGIN,
        degs(45.0),
        width,
        height,
    )
    .unwrap();
    let mut scene = Scene::new(camera);
    if !sphere {
        return scene;
    }
    scene.add(Instance {
        mesh: Arc::new(generate::uv_sphere(1.0, 16, 8).unwrap()),
        transform: Mat4::IDENTITY,
        material: Material::new(Shading::Unlit, linear_rgba(0.8, 0.2, 0.2, 1.0)),
    });
    scene
}

#[test]
fn a_30000_square_target_is_an_error_under_a_memory_limit() {
    in_child(
        "a_30000_square_target_is_an_error_under_a_memory_limit",
        |limit| {
            limit(1024 * MIB);
            // 900 M pixels: 7.2 GB as RGBA8 + depth, 18 GB as f32.
            for format in [ColorFormat::Rgba8Srgb, ColorFormat::Rgba32Float] {
                let err = Target::new(30000, 30000, format).unwrap_err();
                assert_eq!(
                    err,
                    DrawError::OutOfMemory {
                        width: 30000,
                        height: 30000
                    }
                );
                assert_eq!(
                    err.to_string(),
                    "not enough memory for a 30000×30000 render target"
                );
            }
        },
    );
}

#[test]
fn the_copy_into_the_image_is_an_error_under_a_memory_limit() {
    in_child(
        "the_copy_into_the_image_is_an_error_under_a_memory_limit",
        |limit| {
            let mut soft = SoftBackend::new();
            // Start the thread pool and size the small buffers first.
            soft.render(&scene(64, 64, true)).unwrap();
            // 8192² pixels: a 512 MiB target (colour + depth) fits in the
            // limit; the 256 MiB image copied out of it does not.
            limit(512 * MIB + 128 * MIB);
            // (Nothing drawn: clearing is the work, and debug builds are slow.)
            let err = soft.render(&scene(8192, 8192, false)).unwrap_err();
            match &err {
                SoftError::Image(ImageError::OutOfMemory {
                    width,
                    height,
                    bytes,
                }) => assert_eq!((*width, *height, *bytes), (8192, 8192, 256 * MIB)),
                other => panic!("expected an image out-of-memory error, got {other:?}"),
            }
            assert_eq!(
                err.to_string(),
                "not enough memory for a 8192×8192 image (268435456 bytes)"
            );
            // The limit still lets a smaller frame through.
            let small = soft.render(&scene(512, 512, true)).unwrap();
            assert_eq!((small.width(), small.height()), (512, 512));
        },
    );
}

#[test]
fn a_texture_too_large_for_memory_is_an_error() {
    in_child("a_texture_too_large_for_memory_is_an_error", |limit| {
        let image = Image::new(4096, 4096, Color::<Srgba8>::new(9, 9, 9, 255)).unwrap();
        // The linear copy is 16 bytes a texel: 256 MiB.
        limit(64 * MIB);
        let err = Texture::new(image, FilterMode::Bilinear, AddressMode::Repeat).unwrap_err();
        assert!(
            matches!(
                err,
                ImageError::OutOfMemory {
                    width: 4096,
                    height: 4096,
                    ..
                }
            ),
            "{err:?}"
        );
    });
}

#[test]
fn decoding_a_png_too_large_for_memory_is_an_error() {
    in_child("decoding_a_png_too_large_for_memory_is_an_error", |limit| {
        // A valid header for 16384×16384 RGBA8 (1 GiB decoded) and a tiny
        // IDAT: only the allocation can fail first.
        let mut png = Vec::new();
        let mut encoder = png::Encoder::new(&mut png, 16384, 16384);
        encoder.set_color(png::ColorType::Rgba);
        let mut writer = encoder.write_header().unwrap();
        writer
            .write_chunk(png::chunk::IDAT, &[0x78, 0x9c, 0x03, 0x00])
            .unwrap();
        drop(writer);
        let unlimited = DecodeLimits {
            max_pixels: u64::MAX,
            ..DecodeLimits::default()
        };
        limit(256 * MIB);
        let err = Image::decode_png_with(&png, &unlimited).unwrap_err();
        assert!(
            matches!(
                err,
                ImageError::OutOfMemory {
                    width: 16384,
                    height: 16384,
                    ..
                }
            ),
            "{err:?}"
        );
    });
}
