//! The sky and cube-map programs: their WGSL (with `texture_cube` slots)
//! validates with naga, materials with a texture of the wrong kind are
//! refused with a clear error, and the sky fills exactly the pixels no
//! opaque surface covers, in any instance order (CPU backend).

use std::sync::Arc;

use shaders::cubemap::TextureKind;
use shaders::program::validate_wgsl;
use shaders::shading::reflective;
use shaders::{
    AddressMode, Backend, Camera, FilterMode, Image, Instance, Material, Program, Scene, Shading,
    Texture, generate, sky,
};
use typed_math::{Color, Mat4, Point3, Srgba8, Vec3, degs, linear_rgb, linear_rgba};

fn sky_texture() -> Arc<Texture> {
    let cube = sky::gradient(
        8,
        linear_rgb(0.1, 0.3, 0.9),
        linear_rgb(0.9, 0.9, 0.8),
        linear_rgb(0.3, 0.2, 0.1),
    )
    .unwrap();
    Arc::new(Texture::from_cube(cube).unwrap())
}

#[test]
fn cube_programs_validate_and_bind_texture_cubes() {
    for (name, wgsl) in [
        ("sky", sky::program::Shader::wgsl()),
        ("reflective", reflective::Shader::wgsl()),
    ] {
        validate_wgsl(&wgsl).unwrap_or_else(|e| panic!("{name}:\n{e}\n{wgsl}"));
        assert!(wgsl.contains(": texture_cube<f32>;"), "{name}");
        assert!(wgsl.contains("textureSample("), "{name}");
    }
    assert_eq!(sky::program::Shader::TEXTURE_KINDS, &[TextureKind::Cube]);
    // 2D programs declare 2D slots.
    assert_eq!(
        Shading::Textured.program().texture_kinds(),
        &[TextureKind::D2]
    );
}

#[test]
fn textures_of_the_wrong_kind_are_refused() {
    let camera =
        Camera::look_at(Point3::new(0.0, 0.0, 3.0), Point3::ORIGIN, degs(45.0), 8, 8).unwrap();
    let flat = Arc::new(
        Texture::new(
            Image::new(2, 2, Color::<Srgba8>::new(9, 9, 9, 255)).unwrap(),
            FilterMode::Bilinear,
            AddressMode::Repeat,
        )
        .unwrap(),
    );
    let mut scene = Scene::new(camera);
    scene.add(sky::skybox(flat).unwrap());
    assert_eq!(
        scene.validate().unwrap_err().to_string(),
        "instance 0: program `shaders::sky::program` samples texture 0 as a cube map, but the material's texture 0 is not one"
    );
    let mut scene = Scene::new(camera);
    scene.add(Instance {
        mesh: Arc::new(generate::cube(1.0).unwrap()),
        transform: Mat4::IDENTITY,
        material: Material::textured(sky_texture()),
    });
    assert_eq!(
        scene.validate().unwrap_err().to_string(),
        "instance 0: program `shaders::shading::textured` samples texture 0 as a 2D texture, but the material's texture 0 is not one"
    );
}

fn scene_with(sky_first: bool) -> Scene {
    let camera = Camera::look_at(
        Point3::new(0.0, 0.5, 4.0),
        Point3::ORIGIN,
        degs(50.0),
        48,
        32,
    )
    .unwrap();
    let mut scene = Scene::new(camera);
    let sky = sky::skybox(sky_texture()).unwrap();
    let ball = Instance {
        mesh: Arc::new(generate::uv_sphere(1.0, 24, 12).unwrap()),
        transform: Mat4::translate(Vec3::new(0.0, 0.0, 0.0)),
        material: Material::new(Shading::Unlit, linear_rgba(1.0, 0.0, 0.0, 1.0)),
    };
    if sky_first {
        scene.add(sky).add(ball);
    } else {
        scene.add(ball).add(sky);
    }
    scene
}

#[test]
fn the_sky_is_behind_everything_in_any_order() {
    let mut cpu = soft_raster::SoftBackend::with_threads(1).unwrap();
    let first = cpu.render(&scene_with(true)).unwrap();
    let last = cpu.render(&scene_with(false)).unwrap();
    assert_eq!(first, last);
    let red = Color::<Srgba8>::new(255, 0, 0, 255);
    let ball = first.pixels().iter().filter(|p| **p == red).count();
    assert!(ball > 100, "{ball} ball pixels");
    // No pixel is left at the black clear colour: the sky covers the rest.
    let clear = Color::<Srgba8>::new(0, 0, 0, 255);
    assert!(first.pixels().iter().all(|p| *p != clear));
    // Up is bluer than down.
    let (top, bottom) = (first.pixel(0, 0).unwrap(), first.pixel(0, 31).unwrap());
    assert!(
        top.b() > bottom.b() && top.b() > top.r(),
        "{top:?} {bottom:?}"
    );
}

#[test]
fn a_reflective_surface_mirrors_the_sky() {
    // A mirror floor (black albedo, no lights): what it shows comes from
    // the environment only; with strength 0 it is black.
    let render = |strength: f32| {
        let camera = Camera::look_at(
            Point3::new(0.0, 1.0, 3.0),
            Point3::new(0.0, 0.0, 0.0),
            degs(50.0),
            32,
            32,
        )
        .unwrap();
        let mut scene = Scene::new(camera);
        scene.ambient = linear_rgb(0.0, 0.0, 0.0);
        let mut floor =
            Material::reflective(linear_rgba(0.0, 0.0, 0.0, 1.0), sky_texture(), strength);
        floor.specular = linear_rgb(1.0, 1.0, 1.0);
        scene.add(Instance {
            mesh: Arc::new(generate::plane(20.0, 20.0, 1, 1).unwrap()),
            transform: Mat4::IDENTITY,
            material: floor,
        });
        soft_raster::SoftBackend::with_threads(1)
            .unwrap()
            .render(&scene)
            .unwrap()
    };
    let dark = render(0.0);
    let mirror = render(1.0);
    let bottom = |img: &Image| img.pixel(16, 31).unwrap();
    assert_eq!(bottom(&dark), Color::<Srgba8>::new(0, 0, 0, 255));
    // The floor below the camera mirrors the sky above: blue dominates.
    let m = bottom(&mirror);
    assert!(m.b() > m.r() && m.b() > 100, "{m:?}");
}
