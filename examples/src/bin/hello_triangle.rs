//! The hello triangle through `shaders::Backend`: one triangle with red,
//! green and blue vertices, written as a PNG.
//!
//! ```text
//! cargo run -p examples --bin hello_triangle                  # triangle-cpu.png
//! cargo run -p examples --features gpu --bin hello_triangle   # triangle-gpu.png
//! cargo run -p examples --bin hello_triangle -- --help
//! ```

use std::path::PathBuf;

use clap::Parser;
use examples::cli::{BackendChoice, Size};

/// Renders one triangle with red, green and blue vertices to a PNG.
#[derive(Parser)]
#[command(version)]
struct Args {
    /// Where to write the PNG [default: triangle-cpu.png or
    /// triangle-gpu.png, after the backend]
    #[arg(short, long, value_name = "PATH")]
    output: Option<PathBuf>,
    /// Image size
    #[arg(short, long, value_name = "WIDTHxHEIGHT", default_value = "640x480")]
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
    let result = (|| -> Result<(), Box<dyn std::error::Error>> {
        let backend = args.backend.unwrap_or(BackendChoice::BUILT_DEFAULT);
        let out = args
            .output
            .unwrap_or_else(|| backend.output_name("triangle"));
        let Size { width, height } = args.size;
        let scene =
            examples::scenes::scene("hello_triangle", width, height).ok_or("missing scene")??;
        let (image, by) = backend.render(&scene)?;
        image.save_png(&out)?;
        println!("wrote {} with {by}", out.display());
        Ok(())
    })();
    if let Err(e) = result {
        eprintln!("hello_triangle: {e}");
        std::process::exit(1);
    }
}
