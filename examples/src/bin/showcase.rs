//! Renders the showcase scene (the bunny, generated meshes, every material,
//! three lights, a texture) to `showcase.png` on the backend selected by
//! cargo feature: `soft` (default, CPU) or `gpu` (wgpu).
//!
//! ```text
//! cargo run --release -p examples --bin showcase [-- OUTPUT.png [WIDTHxHEIGHT]]
//! cargo run --release -p examples --features gpu --bin showcase
//! ```

use std::time::Instant;

use shaders::Backend;

fn main() {
    if let Err(e) = run() {
        eprintln!("showcase: {e}");
        std::process::exit(1);
    }
}

fn parse_size(s: &str) -> Option<(u32, u32)> {
    let (w, h) = s.split_once('x')?;
    Some((w.parse().ok()?, h.parse().ok()?))
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let out = args.next().unwrap_or_else(|| "showcase.png".into());
    let (w, h) = match args.next() {
        Some(s) => {
            parse_size(&s).ok_or_else(|| format!("size must look like 1280x720, got {s:?}"))?
        }
        None => (1280, 720),
    };
    let scene = examples::scenes::showcase(w, h)?;
    let mut backend = examples::selected_backend()?;
    let start = Instant::now();
    let image = backend.render(&scene).map_err(shaders::RenderError::from)?;
    let elapsed = start.elapsed();
    image.save_png(&out)?;
    println!(
        "wrote {out} ({w}×{h}, {} instances) with the {} backend in {:.1} ms",
        scene.instances.len(),
        backend.name(),
        elapsed.as_secs_f64() * 1e3
    );
    Ok(())
}
