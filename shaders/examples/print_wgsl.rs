//! Prints the generated WGSL module of a built-in shading model:
//! `cargo run -p shaders --example print_wgsl -- blinn_phong`.

use shaders::Shading;

fn main() {
    let name = std::env::args().nth(1).unwrap_or_else(|| "lambert".into());
    let Some(shading) = Shading::ALL
        .into_iter()
        .find(|s| s.program().name().ends_with(&format!("::{name}")))
    else {
        eprintln!(
            "unknown model `{name}`: one of unlit, lambert, blinn_phong, textured, normals, depth"
        );
        std::process::exit(2);
    };
    print!("{}", shading.program().wgsl());
}
