//! Named scenes rendered by both backends in the cross-backend tests and
//! the `diff` tool, and the showcase.

use std::sync::Arc;

use shaders::{
    AddressMode, Blend, Camera, FilterMode, Image, Instance, Light, Material, Mesh, RenderError,
    Scene, Shading, Texture, generate, parse_obj,
};
use typed_math::{
    Color, Dir3, Mat4, Model, Point2, Point3, Srgba8, Vec3, World, degs, linear_rgb, linear_rgba,
};

/// Every named test scene.
pub const SCENES: [&str; 11] = [
    "hello_triangle",
    "depth_overlap",
    "lit_bunny",
    "textured_quad",
    "spheres_lod",
    "frustum_crossing",
    "alpha_blending",
    "tiny_triangles",
    "nonuniform_scale",
    "car",
    "shadows",
];

/// The time along its path (seconds) at which the `car` scene shows the
/// articulated car: in a left turn, wheels steered and body leaning.
pub const CAR_TIME: f32 = 3.0;

/// The Stanford bunny shipped with the project.
pub fn bunny() -> Result<Mesh, RenderError> {
    // Embedded, so that the programs work wherever the binary is copied.
    parse_obj(include_str!("../../shaders/assets/bunny.obj")).map_err(|e| RenderError::Backend {
        backend: "scene",
        message: e.to_string(),
    })
}

fn mesh_err(e: shaders::MeshError) -> RenderError {
    RenderError::Backend {
        backend: "scene",
        message: e.to_string(),
    }
}

/// A `size × size` checkerboard of `cells × cells` squares.
pub fn checker(
    size: u32,
    cells: u32,
    a: Color<Srgba8>,
    b: Color<Srgba8>,
) -> Result<Image, RenderError> {
    let cell = (size / cells.max(1)).max(1);
    let pixels = (0..size * size)
        .map(|i| {
            let (x, y) = (i % size, i / size);
            if (x / cell + y / cell).is_multiple_of(2) {
                a
            } else {
                b
            }
        })
        .collect();
    Ok(Image::from_pixels(size, size, pixels)?)
}

fn sun() -> Light {
    Light::Directional {
        direction: Dir3::new(Vec3::new(-0.4, -1.0, -0.6)).expect("non-zero"),
        color: linear_rgb(1.0, 0.97, 0.92),
        intensity: 1.0,
    }
}

fn place(mesh: &Arc<Mesh>, transform: Mat4<Model, World>, material: Material) -> Instance {
    Instance {
        mesh: mesh.clone(),
        transform,
        material,
    }
}

/// The scene called `name` at `width × height`, or `None` for an unknown
/// name.
pub fn scene(name: &str, width: u32, height: u32) -> Option<Result<Scene, RenderError>> {
    let build = match name {
        "hello_triangle" => hello_triangle,
        "depth_overlap" => depth_overlap,
        "lit_bunny" => lit_bunny,
        "textured_quad" => textured_quad,
        "spheres_lod" => spheres_lod,
        "frustum_crossing" => frustum_crossing,
        "alpha_blending" => alpha_blending,
        "tiny_triangles" => tiny_triangles,
        "nonuniform_scale" => nonuniform_scale,
        "car" => car,
        "shadows" => shadows,
        "showcase" => showcase,
        _ => return None,
    };
    Some(build(width, height))
}

fn camera(
    eye: Point3<World>,
    target: Point3<World>,
    width: u32,
    height: u32,
) -> Result<Camera, RenderError> {
    Ok(Camera::look_at(eye, target, degs(45.0), width, height)?)
}

fn hello_triangle(w: u32, h: u32) -> Result<Scene, RenderError> {
    let mesh = Mesh::new(
        vec![
            Point3::new(-1.0, -0.8, 0.0),
            Point3::new(1.0, -0.8, 0.0),
            Point3::new(0.0, 0.9, 0.0),
        ],
        vec![[0, 1, 2]],
    )
    .and_then(|m| {
        m.with_colors(vec![
            linear_rgba(1.0, 0.0, 0.0, 1.0),
            linear_rgba(0.0, 1.0, 0.0, 1.0),
            linear_rgba(0.0, 0.0, 1.0, 1.0),
        ])
    })
    .map_err(mesh_err)?;
    let mut scene = Scene::new(camera(Point3::new(0.0, 0.0, 2.6), Point3::ORIGIN, w, h)?);
    scene.add(place(
        &Arc::new(mesh),
        Mat4::IDENTITY,
        Material::new(Shading::Unlit, linear_rgba(1.0, 1.0, 1.0, 1.0)),
    ));
    Ok(scene)
}

fn depth_overlap(w: u32, h: u32) -> Result<Scene, RenderError> {
    // Three interpenetrating cards, submitted far to near and near to far.
    let card = Arc::new(generate::plane(2.0, 1.2, 1, 1).map_err(mesh_err)?);
    let mut scene = Scene::new(camera(Point3::new(0.0, 0.0, 4.0), Point3::ORIGIN, w, h)?);
    scene.add_light(sun());
    let colours = [
        linear_rgba(0.9, 0.2, 0.2, 1.0),
        linear_rgba(0.2, 0.9, 0.2, 1.0),
        linear_rgba(0.2, 0.3, 0.9, 1.0),
    ];
    for (i, c) in colours.into_iter().enumerate() {
        let tilt = degs(-60.0 + 60.0 * i as f32);
        let t: Mat4<Model, World> = Mat4::rotate_x(degs(90.0))
            .then_rotate_y(tilt)
            .then_translate(Vec3::new(0.3 * i as f32 - 0.3, 0.0, 0.0));
        scene.add(place(&card, t, Material::new(Shading::Lambert, c)));
    }
    Ok(scene)
}

fn lit_bunny(w: u32, h: u32) -> Result<Scene, RenderError> {
    let bunny = Arc::new(bunny()?);
    let mut scene = Scene::new(camera(
        Point3::new(0.0, 0.3, 3.2),
        Point3::new(0.0, 0.0, 0.0),
        w,
        h,
    )?);
    scene.add_light(sun()).add_light(Light::Point {
        position: Point3::new(1.5, 1.0, 1.5),
        color: linear_rgb(0.4, 0.6, 1.0),
        intensity: 4.0,
    });
    scene.add(place(
        &bunny,
        bunny_transform(&bunny, 2.0),
        Material::new(Shading::BlinnPhong, linear_rgba(0.8, 0.75, 0.7, 1.0)),
    ));
    Ok(scene)
}

/// Centres `mesh` at the origin with its largest extent `size`.
pub fn bunny_transform(mesh: &Mesh, size: f32) -> Mat4<Model, World> {
    let bounds = typed_math::Aabb::from_points(mesh.positions().iter().copied());
    let (center, extent) = match bounds.center() {
        Some(c) => (c, bounds.extents()),
        None => (Point3::ORIGIN, Vec3::new(1.0, 1.0, 1.0)),
    };
    let largest = extent
        .x()
        .max(extent.y())
        .max(extent.z())
        .max(f32::MIN_POSITIVE);
    Mat4::translate(Point3::<World>::ORIGIN - center.retag::<World>()).then_scale(
        size / largest,
        size / largest,
        size / largest,
    )
}

fn textured_quad(w: u32, h: u32) -> Result<Scene, RenderError> {
    let image = checker(
        16,
        4,
        Color::<Srgba8>::new(240, 240, 240, 255),
        Color::<Srgba8>::new(30, 60, 200, 255),
    )?;
    let texture = Arc::new(Texture::new(
        image,
        FilterMode::Bilinear,
        AddressMode::Repeat,
    )?);
    let plane = generate::plane(4.0, 4.0, 1, 1).map_err(mesh_err)?;
    // Texture coordinates 0..3: the checker repeats three times.
    let uvs = plane
        .uvs()
        .iter()
        .map(|uv| Point2::new(uv.x() * 3.0, uv.y() * 3.0))
        .collect();
    let plane = Arc::new(plane.with_uvs(uvs).map_err(mesh_err)?);
    let mut scene = Scene::new(camera(
        Point3::new(0.0, 1.6, 3.0),
        Point3::new(0.0, 0.0, -0.5),
        w,
        h,
    )?);
    scene.ambient = linear_rgb(0.3, 0.3, 0.3);
    scene.add_light(sun());
    scene.add(place(&plane, Mat4::IDENTITY, Material::textured(texture)));
    Ok(scene)
}

fn spheres_lod(w: u32, h: u32) -> Result<Scene, RenderError> {
    let mut scene = Scene::new(camera(Point3::new(0.0, 0.0, 6.0), Point3::ORIGIN, w, h)?);
    scene.add_light(sun());
    for (i, n) in [4u32, 8, 16, 48].into_iter().enumerate() {
        let sphere = Arc::new(generate::uv_sphere(0.8, n, n).map_err(mesh_err)?);
        let t = Mat4::translate(Vec3::new(-2.7 + 1.8 * i as f32, 0.0, 0.0));
        scene.add(place(
            &sphere,
            t,
            Material::new(Shading::Lambert, linear_rgba(0.9, 0.6, 0.2, 1.0)),
        ));
    }
    Ok(scene)
}

fn frustum_crossing(w: u32, h: u32) -> Result<Scene, RenderError> {
    // A floor that passes under and behind the camera (crossing the near
    // plane) and cubes cut by the sides of the frustum.
    let floor = Arc::new(generate::plane(40.0, 40.0, 8, 8).map_err(mesh_err)?);
    let cube = Arc::new(generate::cube(1.0).map_err(mesh_err)?);
    let mut scene = Scene::new(camera(
        Point3::new(0.0, 0.5, 2.0),
        Point3::new(0.0, 0.3, 0.0),
        w,
        h,
    )?);
    scene.add_light(sun());
    scene.add(place(
        &floor,
        Mat4::translate(Vec3::new(0.0, -0.5, 0.0)),
        Material::new(Shading::Lambert, linear_rgba(0.5, 0.5, 0.55, 1.0)),
    ));
    for x in [-2.2f32, 0.0, 2.2] {
        let t = Mat4::rotate_y(degs(30.0)).then_translate(Vec3::new(x, 0.0, -1.0));
        scene.add(place(
            &cube,
            t,
            Material::new(Shading::BlinnPhong, linear_rgba(0.8, 0.3, 0.3, 1.0)),
        ));
    }
    // A cube that reaches through the near plane.
    scene.add(place(
        &cube,
        Mat4::translate(Vec3::new(0.4, 0.2, 1.6)),
        Material::new(Shading::Normals, linear_rgba(1.0, 1.0, 1.0, 1.0)),
    ));
    Ok(scene)
}

fn alpha_blending(w: u32, h: u32) -> Result<Scene, RenderError> {
    let card = Arc::new(generate::plane(1.6, 1.6, 1, 1).map_err(mesh_err)?);
    let mut scene = Scene::new(camera(Point3::new(0.0, 0.0, 4.0), Point3::ORIGIN, w, h)?);
    scene.clear_color = linear_rgba(0.05, 0.05, 0.08, 1.0);
    // Opaque first, then blended back to front.
    let face: Mat4<Model, World> = Mat4::rotate_x(degs(90.0));
    scene.add(place(
        &card,
        face.then_translate(Vec3::new(0.0, 0.0, -1.0)),
        Material::new(Shading::Unlit, linear_rgba(0.9, 0.9, 0.9, 1.0)),
    ));
    let layers = [
        (
            Vec3::new(-0.5, 0.3, 0.0),
            linear_rgba(1.0, 0.1, 0.1, 0.5),
            Blend::AlphaOver,
        ),
        (
            Vec3::new(0.5, 0.3, 0.3),
            linear_rgba(0.1, 1.0, 0.1, 0.35),
            Blend::AlphaOver,
        ),
        (
            Vec3::new(0.0, -0.4, 0.6),
            linear_rgba(0.2, 0.3, 1.0, 0.6),
            Blend::Additive,
        ),
    ];
    for (offset, colour, blend) in layers {
        scene.add(place(
            &card,
            face.then_translate(offset),
            Material::new(Shading::Unlit, colour).with_blend(blend),
        ));
    }
    Ok(scene)
}

fn tiny_triangles(w: u32, h: u32) -> Result<Scene, RenderError> {
    // 5 icospheres of 20·4⁵ = 20480 triangles, a few pixels each or less.
    let ico = Arc::new(generate::icosphere(0.5, 5).map_err(mesh_err)?);
    let mut scene = Scene::new(camera(Point3::new(0.0, 0.0, 7.0), Point3::ORIGIN, w, h)?);
    scene.add_light(sun());
    for i in 0..5 {
        let t = Mat4::uniform_scale(0.3 + 0.25 * i as f32).then_translate(Vec3::new(
            -2.4 + 1.2 * i as f32,
            0.0,
            0.0,
        ));
        scene.add(place(
            &ico,
            t,
            Material::new(Shading::Lambert, linear_rgba(0.3, 0.8, 0.9, 1.0)),
        ));
    }
    Ok(scene)
}

/// A cube, a sphere and a torus on a floor, shadowed by a directional sun
/// (orthographic map) and a spot light (perspective map).
fn shadows(w: u32, h: u32) -> Result<Scene, RenderError> {
    let mut scene = Scene::new(camera(
        Point3::new(0.0, 3.5, 6.5),
        Point3::new(0.0, 0.3, 0.0),
        w,
        h,
    )?);
    scene.add_shadowed_light(Light::Directional {
        direction: Dir3::new(Vec3::new(0.6, -1.0, 0.45)).expect("non-zero"),
        color: linear_rgb(1.0, 0.96, 0.9),
        intensity: 0.6,
    });
    let spot_at = Point3::new(2.0, 3.5, 2.5);
    scene.add_shadowed_light(Light::Spot {
        position: spot_at,
        direction: (Point3::new(0.0, 0.0, 0.0) - spot_at)
            .normalize()
            .expect("non-zero"),
        inner_angle: degs(20.0),
        outer_angle: degs(32.0),
        color: linear_rgb(0.5, 0.7, 1.0),
        intensity: 14.0,
    });
    scene.shadows.map_size = 512;
    let floor = Arc::new(generate::plane(7.0, 7.0, 1, 1).map_err(mesh_err)?);
    scene.add(place(
        &floor,
        Mat4::IDENTITY,
        Material::new(Shading::Lambert, linear_rgba(0.75, 0.75, 0.72, 1.0)),
    ));
    let cube = Arc::new(generate::cube(1.0).map_err(mesh_err)?);
    scene.add(place(
        &cube,
        Mat4::rotate_y(degs(25.0)).then_translate(Vec3::new(-1.3, 0.5, -0.2)),
        Material::new(Shading::Lambert, linear_rgba(0.8, 0.3, 0.25, 1.0)),
    ));
    let sphere = Arc::new(generate::uv_sphere(0.6, 32, 16).map_err(mesh_err)?);
    scene.add(place(
        &sphere,
        Mat4::translate(Vec3::new(0.9, 0.9, 0.2)),
        Material::new(Shading::BlinnPhong, linear_rgba(0.25, 0.5, 0.8, 1.0)),
    ));
    let torus = Arc::new(generate::torus(0.45, 0.15, 32, 12).map_err(mesh_err)?);
    scene.add(place(
        &torus,
        Mat4::rotate_x(degs(70.0)).then_translate(Vec3::new(0.0, 0.75, 1.5)),
        Material::new(Shading::Lambert, linear_rgba(0.85, 0.75, 0.3, 1.0)),
    ));
    Ok(scene)
}

fn nonuniform_scale(w: u32, h: u32) -> Result<Scene, RenderError> {
    let sphere = Arc::new(generate::uv_sphere(1.0, 48, 24).map_err(mesh_err)?);
    let mut scene = Scene::new(camera(Point3::new(0.0, 0.5, 5.0), Point3::ORIGIN, w, h)?);
    scene.add_light(sun());
    let t = Mat4::scale(2.0, 0.5, 1.0).then_rotate_z(degs(20.0));
    scene.add(place(
        &sphere,
        t,
        Material::new(Shading::BlinnPhong, linear_rgba(0.3, 0.5, 0.9, 1.0)),
    ));
    Ok(scene)
}

/// The articulated car of [`crate::car`] at [`CAR_TIME`] on its path, seen
/// from above a corner: a scene graph's instances on the checkered floor.
pub fn car(w: u32, h: u32) -> Result<Scene, RenderError> {
    let mut demo = crate::car::CarDemo::new()?;
    demo.follow_path(CAR_TIME)?;
    let camera = demo.overview_camera(w, h)?;
    demo.scene(camera)
}

/// The showcase: the bunny and a set of generated meshes with every
/// material, three lights and a texture, and everything the renderers do
/// for image quality: 4× multisampling, the sun's shadows, a mipmapped
/// (trilinear) floor, a sky with a chrome ball reflecting it, and ACES
/// tone mapping.
pub fn showcase(w: u32, h: u32) -> Result<Scene, RenderError> {
    let bunny = Arc::new(bunny()?);
    let floor = generate::plane(12.0, 12.0, 1, 1).map_err(mesh_err)?;
    let uvs = floor
        .uvs()
        .iter()
        .map(|uv| Point2::new(uv.x() * 6.0, uv.y() * 6.0))
        .collect();
    let floor = Arc::new(floor.with_uvs(uvs).map_err(mesh_err)?);
    let checker = checker(
        64,
        8,
        Color::<Srgba8>::new(200, 200, 190, 255),
        Color::<Srgba8>::new(70, 70, 80, 255),
    )?;
    let texture = Arc::new(Texture::new(
        checker,
        FilterMode::Trilinear,
        AddressMode::Repeat,
    )?);
    let sky = Arc::new(Texture::from_cube(shaders::sky::gradient(
        64,
        linear_rgb(0.04, 0.1, 0.32),
        linear_rgb(0.3, 0.38, 0.5),
        linear_rgb(0.04, 0.04, 0.05),
    )?)?);
    let sphere = Arc::new(generate::uv_sphere(0.6, 64, 32).map_err(mesh_err)?);
    let ball = Arc::new(generate::uv_sphere(0.35, 48, 24).map_err(mesh_err)?);
    let torus = Arc::new(generate::torus(0.5, 0.18, 64, 24).map_err(mesh_err)?);
    let ico = Arc::new(generate::icosphere(0.5, 1).map_err(mesh_err)?);
    let cone = Arc::new(generate::cone(0.45, 1.0, 48).map_err(mesh_err)?);

    let mut scene = Scene::new(camera(
        Point3::new(0.0, 2.2, 6.0),
        Point3::new(0.0, 0.6, 0.0),
        w,
        h,
    )?);
    scene.ambient = linear_rgb(0.04, 0.045, 0.06);
    scene.clear_color = linear_rgba(0.015, 0.02, 0.035, 1.0);
    scene.samples = 4;
    scene.tone_mapping = shaders::ToneMapping::AcesFitted;
    scene.exposure = -0.4;
    scene.shadows.map_size = 2048;
    scene
        .add_shadowed_light(Light::Directional {
            direction: Dir3::new(Vec3::new(-0.5, -1.0, -0.35)).expect("non-zero"),
            color: linear_rgb(1.0, 0.93, 0.82),
            intensity: 2.6,
        })
        .add_light(Light::Point {
            position: Point3::new(-2.5, 2.0, 2.0),
            color: linear_rgb(1.0, 0.55, 0.3),
            intensity: 2.5,
        })
        .add_light(Light::Point {
            position: Point3::new(2.5, 1.5, 1.0),
            color: linear_rgb(0.3, 0.5, 1.0),
            intensity: 2.0,
        });

    scene.add(place(&floor, Mat4::IDENTITY, Material::textured(texture)));
    let bunny_at = bunny_transform(&bunny, 1.8).then_translate(Vec3::new(0.0, 0.85, 0.0));
    scene.add(place(
        &bunny,
        bunny_at,
        Material::new(Shading::BlinnPhong, linear_rgba(0.55, 0.5, 0.45, 1.0)),
    ));
    scene.add(place(
        &sphere,
        Mat4::translate(Vec3::new(-2.0, 0.6, 0.3)),
        Material::new(Shading::BlinnPhong, linear_rgba(0.8, 0.15, 0.1, 1.0)),
    ));
    let torus_at = Mat4::rotate_x(degs(70.0))
        .then_rotate_y(degs(25.0))
        .then_translate(Vec3::new(2.0, 0.55, 0.2));
    scene.add(place(
        &torus,
        torus_at,
        Material::new(Shading::Lambert, linear_rgba(0.95, 0.7, 0.15, 1.0)),
    ));
    scene.add(place(
        &ico,
        Mat4::translate(Vec3::new(-1.1, 0.5, 1.6)),
        Material::new(Shading::Normals, linear_rgba(1.0, 1.0, 1.0, 1.0)),
    ));
    let mut chrome = Material::reflective(linear_rgba(0.08, 0.08, 0.1, 1.0), sky.clone(), 0.85);
    chrome.specular = linear_rgb(0.9, 0.9, 0.9);
    scene.add(place(
        &ball,
        Mat4::translate(Vec3::new(-2.9, 0.35, 1.5)),
        chrome,
    ));
    scene.add(place(
        &cone,
        Mat4::translate(Vec3::new(1.2, 0.5, 1.7)),
        Material::new(Shading::Lambert, linear_rgba(0.2, 0.7, 0.35, 1.0)),
    ));
    let glass = Mat4::rotate_x(degs(90.0)).then_translate(Vec3::new(0.0, 0.9, 2.2));
    let card = Arc::new(generate::plane(1.2, 1.0, 1, 1).map_err(mesh_err)?);
    scene.add(place(
        &card,
        glass,
        Material::new(Shading::Unlit, linear_rgba(0.3, 0.6, 1.0, 0.3)).with_blend(Blend::AlphaOver),
    ));
    scene.add(shaders::sky::skybox(sky).map_err(mesh_err)?);
    Ok(scene)
}
