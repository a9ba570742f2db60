//! The hello triangle through `shaders::Backend` on the selected backend:
//! one triangle with red, green and blue vertices. Writes `triangle.png`.
//!
//! `cargo run -p examples --bin hello_triangle [-- OUTPUT.png]`

use shaders::Backend;

fn main() {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "triangle.png".into());
    let result = (|| -> Result<(), Box<dyn std::error::Error>> {
        let scene =
            examples::scenes::scene("hello_triangle", 640, 480).ok_or("missing scene")??;
        let mut backend = examples::selected_backend()?;
        backend
            .render(&scene)
            .map_err(shaders::RenderError::from)?
            .save_png(&out)?;
        println!("wrote {out} with the {} backend", backend.name());
        Ok(())
    })();
    if let Err(e) = result {
        eprintln!("hello_triangle: {e}");
        std::process::exit(1);
    }
}
