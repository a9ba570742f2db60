//! Renders the three user-written materials of `examples::materials` (toon
//! with a rim light, procedural wood, a vertex-animated wave) side by side
//! into one PNG, on the backend selected by cargo feature.
//!
//! ```text
//! cargo run --release -p examples --bin custom_material [-- [OPTIONS]]
//! cargo run --release -p examples --features gpu --bin custom_material
//!
//!   --out PATH      output file (default: custom_material-cpu.png or -gpu.png)
//!   --size WxH      size of each panel (default 480x360)
//!   --time SECONDS  time of the wave animation (default 0.75)
//! ```

use shaders::{Backend, Image};

const USAGE: &str = "usage: custom_material [--out PATH] [--size WxH] [--time SECONDS]

Renders the toon, wood and wave materials (examples/src/materials.rs) side by
side on the backend chosen by cargo feature (CPU by default, `--features gpu`
for wgpu) and writes a PNG (default custom_material-cpu.png or -gpu.png).";

fn main() {
    match run() {
        Ok(()) => {}
        Err(e) => {
            eprintln!("custom_material: {e}");
            std::process::exit(1);
        }
    }
}

struct Options {
    out: String,
    width: u32,
    height: u32,
    time: f32,
}

fn parse(args: impl Iterator<Item = String>) -> Result<Option<Options>, String> {
    let backend = if cfg!(feature = "gpu") { "gpu" } else { "cpu" };
    let mut o = Options {
        out: format!("custom_material-{backend}.png"),
        width: 480,
        height: 360,
        time: 0.75,
    };
    let mut args = args.peekable();
    while let Some(a) = args.next() {
        let mut value = |name: &str| args.next().ok_or_else(|| format!("{name} needs a value"));
        match a.as_str() {
            "-h" | "--help" => return Ok(None),
            "--out" => o.out = value("--out")?,
            "--size" => {
                let s = value("--size")?;
                let (w, h) = s
                    .split_once('x')
                    .and_then(|(w, h)| Some((w.parse().ok()?, h.parse().ok()?)))
                    .ok_or_else(|| format!("--size must look like 480x360, got {s:?}"))?;
                (o.width, o.height) = (w, h);
            }
            "--time" => {
                let s = value("--time")?;
                o.time = s
                    .parse::<f32>()
                    .ok()
                    .filter(|t| t.is_finite())
                    .ok_or_else(|| {
                        format!("--time must be a finite number of seconds, got {s:?}")
                    })?;
            }
            other => return Err(format!("unknown argument {other:?}\n\n{USAGE}")),
        }
    }
    Ok(Some(o))
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let Some(o) = parse(std::env::args().skip(1))? else {
        println!("{USAGE}");
        return Ok(());
    };
    let mut backend = examples::selected_backend()?;
    let mut panels = Vec::new();
    for name in examples::materials::SCENES {
        let scene = examples::materials::scene(name, o.width, o.height, o.time)
            .expect("a known scene name")?;
        panels.push(backend.render(&scene).map_err(shaders::RenderError::from)?);
    }
    let (w, h) = (o.width as usize, o.height as usize);
    let mut pixels = Vec::new();
    pixels.try_reserve_exact(w * h * panels.len())?;
    for y in 0..h {
        for p in &panels {
            pixels.extend_from_slice(&p.pixels()[y * w..(y + 1) * w]);
        }
    }
    let image = Image::from_pixels(o.width * panels.len() as u32, o.height, pixels)?;
    image.save_png(&o.out)?;
    println!(
        "wrote {} ({}: toon | wood | wave at t = {} s) with the {} backend",
        o.out,
        examples::materials::SCENES.join(", "),
        o.time,
        backend.name()
    );
    Ok(())
}
