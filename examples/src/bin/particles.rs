//! Renders ten thousand sprites in a ball and a particle fountain side by
//! side on the backend selected by cargo feature.
//!
//! ```text
//! cargo run --release -p examples --bin particles [-- [--out PATH] [--count N] [--time SECONDS]]
//! cargo run --release -p examples --features gpu --bin particles
//! ```

use shaders::{Backend, Image};

const USAGE: &str = "usage: particles [--out PATH] [--count N] [--time SECONDS]

Renders N sprites (default 10000) uniformly in a ball and a fountain of
particles simulated to the given time (default 1.5 s), side by side, on the
backend chosen by cargo feature, to a PNG (default particles-cpu.png or
particles-gpu.png).";

fn main() {
    if let Err(e) = run() {
        eprintln!("particles: {e}");
        std::process::exit(1);
    }
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let backend_name = if cfg!(feature = "gpu") { "gpu" } else { "cpu" };
    let mut out = format!("particles-{backend_name}.png");
    let (mut count, mut time) = (10_000usize, 1.5f32);
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = |name: &str| args.next().ok_or_else(|| format!("{name} needs a value"));
        match a.as_str() {
            "-h" | "--help" => {
                println!("{USAGE}");
                return Ok(());
            }
            "--out" => out = value("--out")?,
            "--count" => {
                let v = value("--count")?;
                count = v
                    .parse()
                    .ok()
                    .filter(|n| *n <= 1_000_000)
                    .ok_or_else(|| format!("--count must be 0..=1000000, got {v:?}"))?;
            }
            "--time" => {
                let v = value("--time")?;
                time = v
                    .parse()
                    .ok()
                    .filter(|t: &f32| t.is_finite() && *t >= 0.0)
                    .ok_or_else(|| format!("--time must be a number of seconds ≥ 0, got {v:?}"))?;
            }
            other => return Err(format!("unknown argument {other:?}\n\n{USAGE}").into()),
        }
    }
    let (w, h) = (640u32, 480u32);
    let mut backend = examples::selected_backend()?;
    let ball = backend
        .render(&examples::particles::particle_ball(w, h, count)?)
        .map_err(shaders::RenderError::from)?;
    let fountain = backend
        .render(&examples::particles::fountain(w, h, time)?)
        .map_err(shaders::RenderError::from)?;
    let mut pixels = Vec::new();
    pixels.try_reserve_exact(2 * (w * h) as usize)?;
    for y in 0..h as usize {
        let row = y * w as usize..(y + 1) * w as usize;
        pixels.extend_from_slice(&ball.pixels()[row.clone()]);
        pixels.extend_from_slice(&fountain.pixels()[row]);
    }
    Image::from_pixels(2 * w, h, pixels)?.save_png(&out)?;
    println!(
        "wrote {out} ({count} sprites | fountain at t = {time} s) with the {} backend",
        backend.name()
    );
    Ok(())
}
