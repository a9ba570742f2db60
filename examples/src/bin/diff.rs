//! Renders a named scene on both backends and writes CPU | GPU | heat map
//! side by side as one PNG, each panel labelled, printing the agreement
//! metrics.
//!
//! ```text
//! cargo run --release -p examples --features gpu --bin diff -- lit_bunny
//! cargo run --release -p examples --features gpu --bin diff -- lit_bunny --output d.png --size 640x480
//! cargo run --release -p examples --features gpu --bin diff -- --list
//! ```

use std::path::PathBuf;

use clap::Parser;
use examples::cli::Size;
use shaders::Backend;

/// Renders a scene on the CPU and on the GPU backend and writes the two
/// images and a heat map of their differences side by side as one PNG
/// (panels labelled CPU, GPU and DIFF; in the heat map black is equal,
/// blue within 2/255, red to yellow larger), printing the agreement
/// metrics.
#[derive(Parser)]
#[command(version)]
struct Args {
    /// The scene to render (see --list)
    #[arg(required_unless_present = "list")]
    scene: Option<String>,
    /// Where to write the PNG [default: diff-SCENE.png]
    #[arg(short, long, value_name = "PATH")]
    output: Option<PathBuf>,
    /// Size of each panel
    #[arg(short, long, value_name = "WIDTHxHEIGHT", default_value = "320x240")]
    size: Size,
    /// List the scenes and exit
    #[arg(long)]
    list: bool,
}

fn main() {
    gpu_backend::quiet_mesa_device_select();
    let args = Args::parse();
    if let Err(e) = run(args) {
        eprintln!("diff: {e}");
        std::process::exit(1);
    }
}

fn run(args: Args) -> Result<(), Box<dyn std::error::Error>> {
    if args.list {
        for s in examples::scenes::SCENES.iter().chain(&["showcase"]) {
            println!("{s}");
        }
        return Ok(());
    }
    let name = args.scene.ok_or("a scene name is needed (see --list)")?;
    let out = args
        .output
        .unwrap_or_else(|| PathBuf::from(format!("diff-{name}.png")));
    let Size { width, height } = args.size;
    let scene = examples::scenes::scene(&name, width, height)
        .ok_or_else(|| format!("unknown scene {name:?}; try --list"))??;
    let cpu = soft_raster::SoftBackend::new().render(&scene)?;
    let mut gpu_backend = gpu_backend::GpuBackend::new()?;
    let gpu = gpu_backend.render(&scene)?;
    let clear = scene.clear_color.to_srgb8();
    let metrics = examples::metrics::compare(&cpu, &gpu, clear).ok_or("images differ in size")?;
    let heat = examples::metrics::heat_map(&cpu, &gpu).ok_or("images differ in size")?;
    examples::metrics::labelled_side_by_side(&[
        (&cpu, "CPU: soft-raster"),
        (&gpu, "GPU: wgpu"),
        (&heat, "DIFF: blue <= 2/255"),
    ])
    .ok_or("images differ in size")?
    .save_png(&out)?;
    println!("{name}: {metrics}");
    println!(
        "wrote {} (CPU | GPU on {} | heat map)",
        out.display(),
        gpu_backend.context().adapter_name()
    );
    Ok(())
}
