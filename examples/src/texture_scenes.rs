//! Scenes about textures, rendered by both backends in the cross-backend
//! tests: a checker floor seen at a grazing angle, minified far into the
//! distance, with any filter; a sky of six distinct faces seen towards a
//! corner of the cube (every kind of seam); a gradient sky reflected by a
//! sphere above a lit floor.

use std::sync::Arc;

use shaders::cubemap::{CubeFace, CubeTexture, texel_direction};
use shaders::{
    AddressMode, Camera, FilterMode, Image, Instance, Light, Material, RenderError, Scene, Shading,
    Texture, generate, sky,
};
use typed_math::{Color, Dir3, Mat4, Point2, Point3, Srgba8, Vec3, degs, linear_rgb, linear_rgba};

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

/// A cube map whose six faces have distinct hues, each with a faint
/// gradient along the face (so filtering across a seam shows).
pub fn distinct_faces(side: u32) -> Result<CubeTexture, RenderError> {
    let hues = [
        [230, 60, 50],
        [60, 200, 80],
        [70, 90, 230],
        [230, 210, 60],
        [200, 70, 210],
        [60, 210, 220],
    ];
    let mut faces = Vec::new();
    for face in CubeFace::ALL {
        let [r, g, b] = hues[face.layer()];
        let pixels = (0..side * side)
            .map(|i| {
                let (x, y) = (i % side, i / side);
                let d = texel_direction(face, x, y, side).normalize_or_zero();
                let shade = |c: u8| (f32::from(c) * (0.75 + 0.25 * d.y)) as u8;
                Color::<Srgba8>::new(shade(r), shade(g), shade(b), 255)
            })
            .collect();
        faces.push(Image::from_pixels(side, side, pixels)?);
    }
    let faces: [Image; 6] = faces.try_into().map_err(|_| RenderError::Backend {
        backend: "scene",
        message: "six faces".into(),
    })?;
    Ok(CubeTexture::new(faces)?)
}

/// The sky of [`distinct_faces`] seen from the origin towards the cube's
/// (+X, +Y, −Z) corner, so three faces, their three edges and the corner
/// where they meet are in view, with a wide lens.
pub fn sky_faces(width: u32, height: u32) -> Result<Scene, RenderError> {
    let sky = Arc::new(Texture::from_cube(distinct_faces(16)?)?);
    let camera = Camera::look_at(
        Point3::new(0.0, 0.0, 0.0),
        Point3::new(1.0, 0.8, -1.1),
        degs(100.0),
        width,
        height,
    )?;
    let mut scene = Scene::new(camera);
    scene.add(sky::skybox(sky).map_err(mesh_err)?);
    Ok(scene)
}

/// A gradient sky behind a lit floor and a sphere that reflects it
/// (`Material::reflective`), with the sky added after the opaque objects
/// to show that order does not matter.
pub fn sky_reflections(width: u32, height: u32) -> Result<Scene, RenderError> {
    let cube = sky::gradient(
        32,
        linear_rgb(0.05, 0.2, 0.7),
        linear_rgb(0.8, 0.85, 0.9),
        linear_rgb(0.25, 0.2, 0.15),
    )?;
    let sky = Arc::new(Texture::from_cube(cube)?);
    let camera = Camera::look_at(
        Point3::new(0.0, 1.2, 4.0),
        Point3::new(0.0, 0.6, 0.0),
        degs(55.0),
        width,
        height,
    )?;
    let mut scene = Scene::new(camera);
    scene.ambient = linear_rgb(0.1, 0.1, 0.1);
    scene.add_light(Light::Directional {
        direction: Dir3::new(Vec3::new(-0.4, -1.0, -0.6)).ok_or_else(|| RenderError::Backend {
            backend: "scene",
            message: "light direction".into(),
        })?,
        color: linear_rgb(1.0, 0.95, 0.9),
        intensity: 1.0,
    });
    let floor = Arc::new(generate::plane(8.0, 8.0, 1, 1).map_err(mesh_err)?);
    scene.add(Instance {
        mesh: floor,
        transform: Mat4::IDENTITY,
        material: Material::new(Shading::Lambert, linear_rgba(0.6, 0.55, 0.5, 1.0)),
    });
    let ball = Arc::new(generate::uv_sphere(0.7, 48, 24).map_err(mesh_err)?);
    let mut chrome = Material::reflective(linear_rgba(0.1, 0.1, 0.12, 1.0), sky.clone(), 0.8);
    chrome.specular = linear_rgb(0.9, 0.9, 0.9);
    scene.add(Instance {
        mesh: ball,
        transform: Mat4::translate(Vec3::new(0.0, 0.7, 0.0)),
        material: chrome,
    });
    scene.add(sky::skybox(sky).map_err(mesh_err)?);
    Ok(scene)
}

fn mesh_err(e: shaders::MeshError) -> RenderError {
    RenderError::Backend {
        backend: "scene",
        message: e.to_string(),
    }
}
