//! Renders the articulated car (see `examples::car`) at a few times along
//! its path, from the overview and the chase camera, to PNG files, on the
//! backend selected by cargo feature.
//!
//! ```text
//! cargo run --release -p examples --bin car [-- OUT_PREFIX [T1 T2 ...]]
//! ```
//!
//! Writes `OUT_PREFIX-overview-T.png` and `OUT_PREFIX-chase-T.png` for each
//! time `T` in seconds (default prefix `car`, times 0 2.5 5).

use examples::car::CarDemo;
use shaders::Backend;

fn main() {
    if let Err(e) = run() {
        eprintln!("car: {e}");
        std::process::exit(1);
    }
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let prefix = args.next().unwrap_or_else(|| "car".into());
    let mut times = args
        .map(|a| {
            a.parse::<f32>()
                .ok()
                .filter(|t| t.is_finite())
                .ok_or_else(|| format!("times are seconds, got {a:?}"))
        })
        .collect::<Result<Vec<_>, _>>()?;
    if times.is_empty() {
        times = vec![0.0, 2.5, 5.0];
    }
    let mut backend = examples::selected_backend()?;
    let mut demo = CarDemo::new()?;
    for t in times {
        demo.follow_path(t)?;
        for (view, camera) in [
            ("overview", demo.overview_camera(960, 540)?),
            ("chase", demo.chase_camera(960, 540)?),
        ] {
            let scene = demo.scene(camera)?;
            let image = backend.render(&scene).map_err(shaders::RenderError::from)?;
            let out = format!("{prefix}-{view}-{t}.png");
            image.save_png(&out)?;
            println!("wrote {out}");
        }
    }
    Ok(())
}
