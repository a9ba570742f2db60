//! The hello triangle, through the generic pipeline: three vertices with
//! colours, a pass-through vertex shader and a fragment shader returning the
//! interpolated colour. Writes `triangle.png`.
//!
//! `cargo run -p soft-raster --example triangle [output.png]`

use soft_raster::{ColorFormat, PipelineState, Rasterizer, Target};
use typed_math::{ClipPoint, linear_rgba};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "triangle.png".into());
    let vertices = [
        (
            ClipPoint::new(-0.8, -0.8, 0.5, 1.0),
            linear_rgba(1.0, 0.0, 0.0, 1.0),
        ),
        (
            ClipPoint::new(0.8, -0.8, 0.5, 1.0),
            linear_rgba(0.0, 1.0, 0.0, 1.0),
        ),
        (
            ClipPoint::new(0.0, 0.8, 0.5, 1.0),
            linear_rgba(0.0, 0.0, 1.0, 1.0),
        ),
    ];
    let mut target = Target::new(640, 480, ColorFormat::Rgba8Srgb)?;
    target.clear(linear_rgba(0.02, 0.02, 0.03, 1.0), 1.0);
    let stats = Rasterizer::new().draw(
        &mut target,
        &PipelineState::default(),
        &vertices,
        &[0, 1, 2],
        |&(position, color)| (position, color),
        |fragment| Some(fragment.varyings),
    )?;
    target.to_image()?.save_png(&out)?;
    println!("wrote {out}: {} fragments", stats.fragments_written);
    Ok(())
}
