//! Renders the showcase scene (the Stanford bunny, generated meshes, every
//! shading model, three lights, a mipmapped texture, 4× MSAA, shadows, a sky, tone mapping) to a PNG.
//!
//! ```text
//! cargo run --release -p examples --bin showcase                      # CPU: showcase-cpu.png
//! cargo run --release -p examples --features gpu --bin showcase       # GPU: showcase-gpu.png
//! cargo run --release -p examples --bin showcase -- --output out.png --size 1920x1080
//! cargo run --release -p examples --bin showcase -- --help
//! ```

use std::path::PathBuf;
use std::time::Instant;

use clap::Parser;
use examples::cli::{BackendChoice, Size};

/// Renders the showcase scene (the Stanford bunny, generated meshes, every
/// shading model, three lights, a mipmapped texture, 4× MSAA, shadows, a sky, tone mapping) to a PNG.
#[derive(Parser)]
#[command(version)]
struct Args {
    /// Where to write the PNG [default: showcase-cpu.png or
    /// showcase-gpu.png, after the backend]
    #[arg(short, long, value_name = "PATH")]
    output: Option<PathBuf>,
    /// Image size
    #[arg(short, long, value_name = "WIDTHxHEIGHT", default_value = "1280x720")]
    size: Size,
    /// Backend to render on [default: gpu if built with `--features gpu`,
    /// else cpu]
    #[arg(short, long, value_enum)]
    backend: Option<BackendChoice>,
}

fn main() {
    #[cfg(feature = "gpu")]
    gpu_backend::quiet_mesa_device_select();
    let args = Args::parse();
    if let Err(e) = run(args) {
        eprintln!("showcase: {e}");
        std::process::exit(1);
    }
}

fn run(args: Args) -> Result<(), Box<dyn std::error::Error>> {
    let backend = args.backend.unwrap_or(BackendChoice::BUILT_DEFAULT);
    let out = args
        .output
        .unwrap_or_else(|| backend.output_name("showcase"));
    let Size { width, height } = args.size;
    let scene = examples::scenes::showcase(width, height)?;
    let start = Instant::now();
    let (image, by) = backend.render(&scene)?;
    let elapsed = start.elapsed();
    image.save_png(&out)?;
    println!(
        "wrote {} ({width}×{height}, {} instances) with {by} in {:.1} ms",
        out.display(),
        scene.instances.len(),
        elapsed.as_secs_f64() * 1e3
    );
    Ok(())
}
