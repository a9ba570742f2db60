//! Scenes about texture filtering, rendered by both backends in the
//! cross-backend tests: a checker floor seen at a grazing angle, minified
//! far into the distance, with any filter.

use std::sync::Arc;

use shaders::{
    AddressMode, Camera, FilterMode, Instance, Material, RenderError, Scene, Texture, generate,
};
use typed_math::{Color, Mat4, Point2, Point3, Srgba8, degs, linear_rgb};

use crate::scenes::checker;

/// A 40 × 40 floor under a camera 0.6 units above it, looking towards
/// the horizon, textured with a 64-texel checker of 8 × 8 cells repeated 40
/// times across it: near the camera a texel covers several pixels, near
/// the horizon hundreds of texels share a pixel (what mipmaps are for).
pub fn grazing_checker(width: u32, height: u32, filter: FilterMode) -> Result<Scene, RenderError> {
    let image = checker(
        64,
        8,
        Color::<Srgba8>::new(235, 235, 235, 255),
        Color::<Srgba8>::new(20, 40, 120, 255),
    )?;
    let texture = Arc::new(Texture::new(image, filter, AddressMode::Repeat)?);
    let floor = generate::plane(40.0, 40.0, 1, 1).map_err(mesh_err)?;
    let uvs = floor
        .uvs()
        .iter()
        .map(|uv| Point2::new(uv.x() * 40.0, uv.y() * 40.0))
        .collect();
    let floor = Arc::new(floor.with_uvs(uvs).map_err(mesh_err)?);
    let camera = Camera::look_at(
        Point3::new(0.3, 0.6, 19.0),
        Point3::new(0.0, 0.25, 0.0),
        degs(50.0),
        width,
        height,
    )?;
    let mut scene = Scene::new(camera);
    scene.ambient = linear_rgb(1.0, 1.0, 1.0);
    scene.add(Instance {
        mesh: floor,
        transform: Mat4::IDENTITY,
        material: Material::textured(texture),
    });
    Ok(scene)
}

fn mesh_err(e: shaders::MeshError) -> RenderError {
    RenderError::Backend {
        backend: "scene",
        message: e.to_string(),
    }
}
