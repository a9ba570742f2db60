//! Median frame times of the benchmark scenes, for quick A/B comparisons
//! of two builds run alternately on a noisy machine (criterion's full run
//! is `cargo bench -p soft-raster --bench raster`).
//!
//! `cargo run --release -p soft-raster --example frametime [frames] [filter…]`
//!
//! Prints `name median_ms min_ms` per scene.
//!
//! `FRAMETIME_THREADS=2` renders on a pool of its own with that many
//! pinned workers (`SoftBackend::with_threads`), and with
//! `FRAMETIME_UNPINNED=1` unpinned (a plain rayon pool); by default on
//! rayon's global pool.
//!
//! `FRAMETIME_IMAGE=1` renders into a kept image (`render_into`: the
//! resolve included), not only into the target.
//!
//! `FRAMETIME_GAP_MS=30` keeps the calling thread busy that long before
//! every sixth frame, as other work between frames would (the workers
//! fall asleep meanwhile): the frames after a gap are what an application
//! calling the renderer once per frame sees.

use std::time::Instant;

use shaders::{Backend, Scene};
use soft_raster::SoftBackend;

#[path = "../benches/common/mod.rs"]
mod scenes;
use scenes::{bunny, grid, quads, sphere};

/// A named scene builder.
type SceneFn = Box<dyn Fn() -> Scene>;

fn main() {
    let mut args = std::env::args().skip(1);
    let frames: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(15);
    let filters: Vec<String> = args.collect();
    let d = scenes::distance_for(0.87);
    let scenes: Vec<(&str, SceneFn)> = vec![
        ("classic/4", Box::new(|| sphere(4, 4, 3.0, 640, 480))),
        // Almost nothing covered: the per-frame fixed cost.
        ("far/4", Box::new(|| sphere(4, 4, 300.0, 640, 480))),
        ("classic/64", Box::new(|| sphere(64, 64, 3.0, 640, 480))),
        (
            "classic/1024",
            Box::new(|| sphere(1024, 1024, 3.0, 640, 480)),
        ),
        ("fill640/2k", Box::new(move || sphere(46, 23, d, 640, 480))),
        (
            "fill640/100k",
            Box::new(move || sphere(316, 158, d, 640, 480)),
        ),
        (
            "fill640/500k",
            Box::new(move || sphere(708, 354, d, 640, 480)),
        ),
        (
            "fill1080/2k",
            Box::new(move || sphere(46, 23, d, 1920, 1080)),
        ),
        (
            "fill1080/100k",
            Box::new(move || sphere(316, 158, d, 1920, 1080)),
        ),
        (
            "fill1080/500k",
            Box::new(move || sphere(708, 354, d, 1920, 1080)),
        ),
        ("quads640/b2f", Box::new(|| quads(16, true, 640, 480))),
        ("quads640/f2b", Box::new(|| quads(16, false, 640, 480))),
        ("bunny640", Box::new(|| bunny(640, 480))),
        ("bunny1080", Box::new(|| bunny(1920, 1080))),
        ("vertex/tiny", Box::new(|| grid(90.0))),
        ("vertex/culled", Box::new(|| grid(-90.0))),
    ];
    for (name, build) in &scenes {
        if !filters.is_empty() && !filters.iter().any(|f| name.contains(f.as_str())) {
            continue;
        }
        let scene = build();
        let mut backend = backend();
        backend.render_to_target(&scene).expect("render");
        backend.render_to_target(&scene).expect("render");
        let mut image = std::env::var_os("FRAMETIME_IMAGE").map(|_| {
            shaders::Image::new(1, 1, typed_math::Color::<typed_math::Srgba8>::TRANSPARENT)
                .expect("an image")
        });
        let gap = std::env::var("FRAMETIME_GAP_MS")
            .ok()
            .and_then(|v| v.parse::<f64>().ok())
            .map(|ms| std::time::Duration::from_secs_f64(ms / 1e3));
        let mut times: Vec<f64> = (0..frames)
            .map(|frame| {
                if let Some(gap) = gap.filter(|_| frame % 6 == 0) {
                    let busy = Instant::now();
                    while busy.elapsed() < gap {
                        std::hint::spin_loop();
                    }
                }
                let start = Instant::now();
                if let Some(image) = image.as_mut() {
                    backend.render_into(&scene, image).expect("render");
                } else {
                    std::hint::black_box(backend.render_to_target(&scene).expect("render"));
                }
                start.elapsed().as_secs_f64() * 1e3
            })
            .collect();
        times.sort_by(f64::total_cmp);
        println!("{name:14} {:8.3} {:8.3}", times[times.len() / 2], times[0]);
    }
}

/// The backend the environment asks for (see the module).
fn backend() -> SoftBackend {
    let Some(threads) = std::env::var("FRAMETIME_THREADS")
        .ok()
        .and_then(|v| v.parse::<usize>().ok())
    else {
        return SoftBackend::new();
    };
    if std::env::var_os("FRAMETIME_UNPINNED").is_some() {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("a thread pool");
        SoftBackend::with_pool(std::sync::Arc::new(pool))
    } else {
        SoftBackend::with_threads(threads).expect("a thread pool")
    }
}
