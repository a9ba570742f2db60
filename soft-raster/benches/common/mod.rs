//! The benchmark scenes, shared by `benches/raster.rs` (criterion) and
//! `examples/frametime.rs` (quick A/B timing): Lambert, one directional
//! light, depth test, back-face culling; and the bunny (Blinn–Phong, a
//! directional and a point light).

use std::sync::Arc;

use shaders::{Camera, Instance, Light, Material, Mesh, Scene, Shading, generate};
use typed_math::{Dir3, Mat4, Model, Point3, Vec3, World, degs, linear_rgb, linear_rgba};

/// Vertical field of view of every benchmark camera, in degrees.
pub const FOV_DEG: f32 = 45.0;

/// `mesh` placed by `transform`, lit by one white directional light.
pub fn lit_scene(camera: Camera, mesh: Mesh, transform: Mat4<Model, World>) -> Scene {
    let mut scene = Scene::new(camera);
    scene.add_light(Light::Directional {
        direction: Dir3::new(Vec3::new(-1.0, -1.0, -1.0)).expect("light direction"),
        color: linear_rgb(1.0, 1.0, 1.0),
        intensity: 1.0,
    });
    scene.add(Instance {
        mesh: Arc::new(mesh),
        transform,
        material: Material::new(Shading::Lambert, linear_rgba(0.8, 0.3, 0.2, 1.0)),
    });
    scene
}

/// A camera on +z at `distance`, looking at the origin.
pub fn camera(distance: f32, w: u32, h: u32) -> Camera {
    Camera::look_at(
        Point3::new(0.0, 0.0, distance),
        Point3::ORIGIN,
        degs(FOV_DEG),
        w,
        h,
    )
    .expect("camera")
}

/// Camera distance at which a unit sphere's silhouette spans `fraction` of
/// the image height: the silhouette's half-angle α satisfies
/// tan α = fraction · tan(fov / 2) and sin α = 1 / d.
pub fn distance_for(fraction: f32) -> f32 {
    let t = fraction * (0.5 * FOV_DEG).to_radians().tan();
    (1.0 + 1.0 / (t * t)).sqrt()
}

/// A unit UV sphere of `sectors × stacks` seen from `distance`.
pub fn sphere(sectors: u32, stacks: u32, distance: f32, w: u32, h: u32) -> Scene {
    let mesh = generate::uv_sphere(1.0, sectors, stacks).expect("sphere");
    lit_scene(camera(distance, w, h), mesh, Mat4::IDENTITY)
}

/// `layers` quads at z = 0, −0.01, …, each covering the whole view of a
/// camera at z = 3 (drawn far to near when `back_to_front`).
pub fn quads(layers: u32, back_to_front: bool, w: u32, h: u32) -> Scene {
    let mut positions = Vec::new();
    let mut tris = Vec::new();
    for k in 0..layers {
        let layer = if back_to_front { layers - 1 - k } else { k };
        let z = -0.01 * layer as f32;
        let s = 10.0;
        let base = positions.len() as u32;
        positions.extend([
            Point3::new(-s, -s, z),
            Point3::new(s, -s, z),
            Point3::new(s, s, z),
            Point3::new(-s, s, z),
        ]);
        tris.push([base, base + 1, base + 2]);
        tris.push([base, base + 2, base + 3]);
    }
    let mesh = Mesh::new(positions, tris).expect("quads");
    lit_scene(camera(3.0, w, h), mesh, Mat4::IDENTITY)
}

/// A 1000 × 500 grid (1 M triangles) spanning the 640×480 view of a camera
/// at distance 3, turned by `angle` degrees about x: +90° faces the camera,
/// −90° faces away (all back faces).
pub fn grid(angle: f32) -> Scene {
    let (w, h) = (640u32, 480u32);
    let half_h = 3.0 * (0.5 * FOV_DEG).to_radians().tan();
    let half_w = half_h * w as f32 / h as f32;
    let mesh = generate::plane(2.0 * half_w, 2.0 * half_h, 1000, 500).expect("grid");
    lit_scene(camera(3.0, w, h), mesh, Mat4::rotate_x(degs(angle)))
}

/// The Stanford bunny (3 674 triangles, Blinn–Phong) scaled to about 2
/// units, about 70% of the height of a `w`×`h` view, lit by a directional
/// and a point light.
pub fn bunny(w: u32, h: u32) -> Scene {
    let mesh = shaders::load_obj(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../shaders/assets/bunny.obj"
    ))
    .expect("bunny");
    let camera = Camera::look_at(
        Point3::new(0.0, 0.5, 3.2),
        Point3::new(0.0, 0.0, 0.0),
        degs(FOV_DEG),
        w,
        h,
    )
    .expect("camera");
    let mut scene = Scene::new(camera);
    scene.add_light(Light::Directional {
        direction: Dir3::new(Vec3::new(-1.0, -1.0, -1.0)).expect("light direction"),
        color: linear_rgb(1.0, 1.0, 1.0),
        intensity: 1.0,
    });
    scene.add_light(Light::Point {
        position: Point3::new(2.0, 2.0, 2.0),
        color: linear_rgb(0.3, 0.5, 1.0),
        intensity: 6.0,
    });
    scene.add(Instance {
        mesh: Arc::new(mesh),
        transform: Mat4::uniform_scale(0.2).then_translate(Vec3::new(0.0, -1.0, 0.0)),
        material: Material::new(Shading::BlinnPhong, linear_rgba(0.8, 0.7, 0.6, 1.0)),
    });
    scene
}
