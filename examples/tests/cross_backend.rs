//! The same scenes rendered by soft-raster and by gpu-backend (lavapipe in
//! CI), compared pixel by pixel.
//!
//! Tolerances, the same for every scene (measured on lavapipe: every scene
//! has 0 % of pixels beyond 2/255, a largest difference of 1/255 and no
//! coverage mismatch): at most 0.1 % of pixels with a channel difference
//! above 2/255, at most 0.1 % covered by one backend only, and no channel
//! difference above 4/255 anywhere. Each scene must also cover at least a
//! minimum share of the image (about half of what it covers), so that two
//! empty images cannot pass. None of these is loosened to make a test pass.
//!
//! These tests need a Vulkan adapter. Without one they fail with
//! instructions, unless `TYPED3D_SKIP_GPU_TESTS=1` is set, which skips them
//! loudly.

use std::path::PathBuf;
use std::sync::{Mutex, OnceLock};

use examples::metrics::{Metrics, compare, heat_map};
use examples::scenes::scene;
use gpu_backend::GpuBackend;
use shaders::Backend;
use soft_raster::SoftBackend;

const WIDTH: u32 = 256;
const HEIGHT: u32 = 192;

/// Largest share of pixels allowed to differ by more than 2/255.
const MAX_DIFFERING: f64 = 0.001;
/// Largest share of pixels allowed to be covered in one image only.
const MAX_COVERAGE_MISMATCH: f64 = 0.001;
/// Largest channel difference allowed anywhere, in 8-bit codes.
const MAX_CHANNEL_DIFF: u8 = 4;

fn gpu() -> Option<&'static Mutex<GpuBackend>> {
    static GPU: OnceLock<Option<Mutex<GpuBackend>>> = OnceLock::new();
    GPU.get_or_init(|| match GpuBackend::new() {
        Ok(b) => Some(Mutex::new(b)),
        Err(e) => {
            if std::env::var("TYPED3D_SKIP_GPU_TESTS").is_ok_and(|v| v == "1") {
                eprintln!("SKIPPING GPU TESTS (TYPED3D_SKIP_GPU_TESTS=1): {e}");
                None
            } else {
                panic!(
                    "{e}\n\nThe cross-backend tests need a Vulkan adapter: run `apt-get install mesa-vulkan-drivers` \
                     (lavapipe), or set TYPED3D_SKIP_GPU_TESTS=1 to skip them explicitly."
                )
            }
        }
    })
    .as_ref()
}

fn out_dir(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("cross-backend")
        .join(name);
    std::fs::create_dir_all(&dir).expect("create output directory");
    dir
}

/// Renders `name` on both backends, writes the images when they disagree
/// too much, and returns the metrics.
fn check(name: &str, min_covered: f64) -> Option<Metrics> {
    let gpu = gpu()?;
    let scene = scene(name, WIDTH, HEIGHT)
        .expect("known scene")
        .expect("scene builds");
    let cpu_image = SoftBackend::new().render(&scene).expect("CPU render");
    let gpu_image = gpu
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .render(&scene)
        .expect("GPU render");
    let metrics = compare(&cpu_image, &gpu_image, scene.clear_color.to_srgb8()).expect("same size");
    println!("{name}: {metrics}");
    if metrics.differing > MAX_DIFFERING
        || metrics.coverage_mismatch > MAX_COVERAGE_MISMATCH
        || metrics.max_diff > MAX_CHANNEL_DIFF
        || metrics.covered < min_covered
    {
        let dir = out_dir(name);
        cpu_image
            .save_png(dir.join("cpu.png"))
            .expect("write cpu.png");
        gpu_image
            .save_png(dir.join("gpu.png"))
            .expect("write gpu.png");
        heat_map(&cpu_image, &gpu_image)
            .expect("same size")
            .save_png(dir.join("diff.png"))
            .expect("write diff.png");
        panic!(
            "{name}: backends disagree or draw too little (at least {:.1}% covered expected): {metrics}; images in {}",
            100.0 * min_covered,
            dir.display()
        );
    }
    Some(metrics)
}

macro_rules! scene_tests {
    ($($name:ident: $min_covered:expr),* $(,)?) => {$(
        #[test]
        fn $name() {
            check(stringify!($name), $min_covered);
        }
    )*};
}

// Scene: minimum share of covered pixels (about half the measured share).
scene_tests!(
    hello_triangle: 0.13,
    depth_overlap: 0.08,
    lit_bunny: 0.15,
    textured_quad: 0.3,
    spheres_lod: 0.11,
    frustum_crossing: 0.29,
    alpha_blending: 0.21,
    tiny_triangles: 0.03,
    nonuniform_scale: 0.07,
    showcase: 0.3,
);

#[test]
fn readback_handles_widths_that_are_not_multiples_of_64() {
    let Some(gpu) = gpu() else { return };
    for (w, h) in [(1, 1), (63, 5), (65, 7), (100, 3)] {
        let scene = scene("hello_triangle", w, h)
            .expect("known scene")
            .expect("scene builds");
        let image = gpu
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .render(&scene)
            .expect("GPU render");
        assert_eq!((image.width(), image.height()), (w, h));
        let cpu = SoftBackend::new().render(&scene).expect("CPU render");
        let m = compare(&cpu, &image, scene.clear_color.to_srgb8()).expect("same size");
        assert!(
            m.max_diff <= 2 || m.differing <= 1.0 / (w * h) as f64,
            "{w}×{h}: {m}"
        );
    }
}
