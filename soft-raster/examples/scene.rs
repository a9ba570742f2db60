//! A lit scene through `shaders::Backend`: the Stanford bunny and a sphere
//! under two lights. Writes `scene.png`.
//!
//! `cargo run --release -p soft-raster --example scene [output.png]`

use std::sync::Arc;

use shaders::{Backend, Camera, Instance, Light, Material, Scene, Shading, generate, load_obj};
use soft_raster::SoftBackend;
use typed_math::{Dir3, Mat4, Point3, Vec3, degs, linear_rgb, linear_rgba};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "scene.png".into());
    let bunny = Arc::new(load_obj(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../shaders/assets/bunny.obj"
    ))?);
    let sphere = Arc::new(generate::uv_sphere(1.0, 48, 24)?);

    let camera = Camera::look_at(
        Point3::new(0.0, 3.0, 9.0),
        Point3::new(0.0, 1.0, 0.0),
        degs(40.0),
        800,
        600,
    )?;
    let mut scene = Scene::new(camera);
    scene.ambient = linear_rgb(0.03, 0.03, 0.04);
    scene.clear_color = linear_rgba(0.1, 0.12, 0.16, 1.0);
    scene
        .add_light(Light::Directional {
            direction: Dir3::new(Vec3::new(-1.0, -1.5, -1.0)).ok_or("light direction")?,
            color: linear_rgb(1.0, 0.95, 0.9),
            intensity: 1.0,
        })
        .add_light(Light::Point {
            position: Point3::new(3.0, 2.0, 3.0),
            color: linear_rgb(0.3, 0.5, 1.0),
            intensity: 8.0,
        });
    scene.add(Instance {
        mesh: bunny,
        transform: Mat4::uniform_scale(0.5).then_translate(Vec3::new(-1.5, -1.0, 0.0)),
        material: Material::new(Shading::BlinnPhong, linear_rgba(0.8, 0.7, 0.6, 1.0)),
    });
    scene.add(Instance {
        mesh: sphere,
        transform: Mat4::translate(Vec3::new(2.0, 1.0, 0.0)),
        material: Material::new(Shading::Lambert, linear_rgba(0.2, 0.6, 0.3, 1.0)),
    });
    let mut backend = SoftBackend::new();
    let image = backend.render(&scene)?;
    image.save_png(&out)?;
    println!(
        "wrote {out} ({}×{}): {:?}",
        image.width(),
        image.height(),
        backend.last_stats()
    );
    Ok(())
}
