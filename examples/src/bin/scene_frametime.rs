//! Median SoftBackend frame times of the named example scenes, for A/B
//! comparisons and profiling of the scenes the peers benchmark times
//! (`lit_bunny`, `showcase`) without the peers around them.
//!
//! `cargo run --release -p examples --bin scene_frametime -- [frames] [WIDTHxHEIGHT] scene…`
//!
//! Prints `name median_ms min_ms` per scene. `FRAMETIME_THREADS=n`
//! renders on a pool of its own with that many pinned workers; by default
//! on rayon's global pool. `FRAMETIME_IMAGE=1` renders into a kept image
//! (`render_into`, the resolve included, as the peers benchmark does).

use std::time::Instant;

use shaders::Backend;
use soft_raster::SoftBackend;

fn main() {
    let mut args = std::env::args().skip(1);
    let frames: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(15);
    let size: examples::cli::Size =
        args.next()
            .and_then(|a| a.parse().ok())
            .unwrap_or(examples::cli::Size {
                width: 640,
                height: 480,
            });
    let names: Vec<String> = args.collect();
    let threads = std::env::var("FRAMETIME_THREADS")
        .ok()
        .and_then(|v| v.parse::<usize>().ok());
    for name in &names {
        let Some(scene) = examples::scenes::scene(name, size.width, size.height) else {
            eprintln!("scene_frametime: no scene named {name}");
            std::process::exit(2);
        };
        let scene = scene.expect("the scene builds");
        let mut backend = match threads {
            Some(n) => SoftBackend::with_threads(n).expect("a thread pool"),
            None => SoftBackend::new(),
        };
        let mut image = std::env::var_os("FRAMETIME_IMAGE").map(|_| {
            shaders::Image::new(1, 1, typed_math::Color::<typed_math::Srgba8>::TRANSPARENT)
                .expect("an image")
        });
        let mut frame = |backend: &mut SoftBackend| match image.as_mut() {
            Some(image) => backend.render_into(&scene, image).expect("render"),
            None => {
                std::hint::black_box(backend.render_to_target(&scene).expect("render"));
            }
        };
        frame(&mut backend);
        let mut times: Vec<f64> = (0..frames)
            .map(|_| {
                let start = Instant::now();
                frame(&mut backend);
                start.elapsed().as_secs_f64() * 1e3
            })
            .collect();
        times.sort_by(f64::total_cmp);
        println!("{name:14} {:8.3} {:8.3}", times[times.len() / 2], times[0]);
    }
}
