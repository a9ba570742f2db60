//! Renders a named scene on both backends and writes CPU | GPU | heat map
//! side by side as one PNG, printing the agreement metrics.
//!
//! ```text
//! cargo run -p examples --features gpu --bin diff -- SCENE [OUTPUT.png] [WIDTHxHEIGHT]
//! cargo run -p examples --features gpu --bin diff -- --list
//! ```

use shaders::Backend;

fn main() {
    if let Err(e) = run() {
        eprintln!("diff: {e}");
        std::process::exit(1);
    }
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let name = args
        .next()
        .ok_or("usage: diff SCENE [OUTPUT.png] [WIDTHxHEIGHT]   (diff --list for the scenes)")?;
    if name == "--list" {
        for s in examples::scenes::SCENES.iter().chain(&["showcase"]) {
            println!("{s}");
        }
        return Ok(());
    }
    let out = args.next().unwrap_or_else(|| format!("diff-{name}.png"));
    let (w, h) = match args.next() {
        Some(s) => s
            .split_once('x')
            .and_then(|(w, h)| Some((w.parse().ok()?, h.parse().ok()?)))
            .ok_or_else(|| format!("size must look like 320x240, got {s:?}"))?,
        None => (320, 240),
    };
    let scene = examples::scenes::scene(&name, w, h)
        .ok_or_else(|| format!("unknown scene {name:?}; try --list"))??;
    let cpu = soft_raster::SoftBackend::new().render(&scene)?;
    let gpu = gpu_backend::GpuBackend::new()?.render(&scene)?;
    let clear = scene.clear_color.to_srgb8();
    let metrics = examples::metrics::compare(&cpu, &gpu, clear).ok_or("images differ in size")?;
    let heat = examples::metrics::heat_map(&cpu, &gpu).ok_or("images differ in size")?;
    examples::metrics::side_by_side(&[&cpu, &gpu, &heat])
        .ok_or("images differ in size")?
        .save_png(&out)?;
    println!("{name}: {metrics}");
    println!("wrote {out} (CPU | GPU | heat map)");
    Ok(())
}
