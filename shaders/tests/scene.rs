//! Integration tests of the scene description: building and validating a
//! [`Scene`] (every [`SceneError`]), the uniforms it produces, and the
//! [`Mesh`] invariants, errors, normals, vertices and identities.
//!
//! Meshes are built by hand with [`Mesh::new`] only.
//!
//! Tolerances: uniforms copied from the scene are compared exactly;
//! matrices recomputed here another way (inverse-transpose through glam,
//! transforming points) to 1e-5, a few ulps of the entries involved
//! (all of magnitude ≤ ~10); unit normals to 1e-6.

use std::sync::Arc;

use shaders::uniforms::{LIGHT_DIRECTIONAL, LIGHT_POINT};
use shaders::{
    AddressMode, Camera, FilterMode, Image, Instance, LightUniform, MAX_LIGHTS, Material, Mesh,
    MeshError, Projection, Scene, SceneError, Shading, Texture, Uv, smooth_normals,
};
use shaders::{Light, Vertex};
use typed_math::{
    Color, Dir3, LinearRgb, LinearRgba, Mat4, Model, Normal3, Point2, Point3, Srgba8, Vec3, World,
    degs,
};

// ---------------------------------------------------------------- helpers

fn p3(x: f32, y: f32, z: f32) -> Point3<Model> {
    Point3::new(x, y, z)
}

/// A regular tetrahedron centred on the origin, every face counter-clockwise
/// seen from outside (checked in `tetrahedron_faces_wind_outwards`).
fn tetrahedron() -> Mesh {
    Mesh::new(
        vec![
            p3(1.0, 1.0, 1.0),
            p3(1.0, -1.0, -1.0),
            p3(-1.0, 1.0, -1.0),
            p3(-1.0, -1.0, 1.0),
        ],
        vec![[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]],
    )
    .unwrap()
}

/// The unit square in z = 0 as two triangles, counter-clockwise seen from +z.
fn quad() -> Mesh {
    Mesh::new(
        vec![
            p3(0.0, 0.0, 0.0),
            p3(1.0, 0.0, 0.0),
            p3(1.0, 1.0, 0.0),
            p3(0.0, 1.0, 0.0),
        ],
        vec![[0, 1, 2], [0, 2, 3]],
    )
    .unwrap()
}

fn camera() -> Camera {
    Camera::look_at(
        Point3::new(0.0, 1.0, 4.0),
        Point3::ORIGIN,
        degs(45.0),
        320,
        240,
    )
    .unwrap()
}

fn sun() -> Light {
    Light::Directional {
        direction: Dir3::new(Vec3::new(-1.0, -2.0, -3.0)).unwrap(),
        color: Color::<LinearRgb>::new(1.0, 0.9, 0.8),
        intensity: 2.5,
    }
}

fn lamp() -> Light {
    Light::Point {
        position: Point3::new(1.0, 3.0, -2.0),
        color: Color::<LinearRgb>::new(0.2, 0.4, 1.0),
        intensity: 7.0,
    }
}

fn instance(mesh: Mesh, transform: Mat4<Model, World>) -> Instance {
    Instance {
        mesh: Arc::new(mesh),
        transform,
        material: Material::new(
            Shading::Lambert,
            Color::<LinearRgba>::new(0.8, 0.2, 0.2, 1.0),
        ),
    }
}

/// A valid scene: camera, two lights, two instances.
fn scene() -> Scene {
    let mut scene = Scene::new(camera());
    scene.add_light(sun()).add_light(lamp());
    scene.add(instance(tetrahedron(), Mat4::IDENTITY));
    scene.add(instance(quad(), Mat4::translate(Vec3::new(0.0, -1.0, 0.0))));
    scene
}

fn texture() -> Arc<Texture> {
    let img = Image::new(2, 2, Color::<Srgba8>::WHITE).unwrap();
    Arc::new(Texture::new(img, FilterMode::Bilinear, AddressMode::Repeat).unwrap())
}

fn invalid_camera(r: Result<impl std::fmt::Debug, SceneError>, what: &str) -> String {
    match r {
        Err(SceneError::InvalidCamera(msg)) => {
            assert!(!msg.is_empty(), "{what}: empty message");
            msg
        }
        other => panic!("{what}: expected InvalidCamera, got {other:?}"),
    }
}

// ---------------------------------------------------------------- building and validating

#[test]
fn a_scene_built_in_a_few_lines_validates() {
    let s = scene();
    assert_eq!(s.validate(), Ok(()));
    assert_eq!((s.lights.len(), s.instances.len()), (2, 2));
    // Defaults of Scene::new.
    assert_eq!(s.ambient, Color::<LinearRgb>::new(0.05, 0.05, 0.05));
    assert_eq!(s.clear_color, Color::<LinearRgba>::new(0.0, 0.0, 0.0, 1.0));
    // Every shading model validates (with the textures its program binds).
    let mut all = Scene::new(camera());
    for shading in Shading::ALL {
        let mut inst = instance(quad(), Mat4::IDENTITY);
        inst.material = Material::new(shading, Color::<LinearRgba>::WHITE);
        for _ in 0..shading.program().texture_count() {
            inst.material.textures.push(texture());
        }
        all.add(inst);
    }
    assert_eq!(all.validate(), Ok(()));
    // Exactly MAX_LIGHTS lights is fine.
    let mut full = scene();
    full.lights = vec![sun(); MAX_LIGHTS];
    assert_eq!(full.validate(), Ok(()));
}

#[test]
fn camera_look_at_places_the_eye_and_looks_at_the_target() {
    let cam = camera();
    assert_eq!(cam.position, Point3::new(0.0, 1.0, 4.0));
    assert_eq!((cam.width, cam.height), (320, 240));
    assert!((cam.aspect() - 4.0 / 3.0).abs() < 1e-6);
    // The target projects to the centre of the image, in front of the
    // camera (depth in (0, 1)).
    let ndc = (cam.world_to_clip().unwrap() * Point3::<World>::ORIGIN)
        .perspective_divide()
        .unwrap();
    assert!(ndc.x().abs() < 1e-6 && ndc.y().abs() < 1e-6, "{ndc:?}");
    assert!(ndc.z() > 0.0 && ndc.z() < 1.0, "{ndc:?}");
    // The view moves the eye to the origin.
    assert!((cam.view * cam.position).abs_diff_eq(Point3::ORIGIN, 1e-5));
}

#[test]
fn zero_viewport_sides_are_empty_viewport_errors() {
    for (w, h) in [(0, 240), (320, 0), (0, 0)] {
        let expected = SceneError::EmptyViewport {
            width: w,
            height: h,
        };
        let r = Camera::look_at(Point3::new(0.0, 0.0, 3.0), Point3::ORIGIN, degs(60.0), w, h);
        assert_eq!(r.unwrap_err(), expected, "look_at {w}×{h}");
        let mut s = scene();
        (s.camera.width, s.camera.height) = (w, h);
        assert_eq!(s.validate(), Err(expected.clone()));
        assert!(s.frame_uniforms().is_err());
        assert!(
            expected.to_string().contains(&format!("{w}×{h}")),
            "{expected}"
        );
    }
}

#[test]
fn degenerate_look_at_is_an_invalid_camera() {
    let eye = Point3::new(1.0, 2.0, 3.0);
    invalid_camera(
        Camera::look_at(eye, eye, degs(60.0), 64, 48),
        "eye == target",
    );
    // Straight up and straight down are parallel to +y up.
    invalid_camera(
        Camera::look_at(
            Point3::ORIGIN,
            Point3::new(0.0, 5.0, 0.0),
            degs(60.0),
            64,
            48,
        ),
        "up",
    );
    invalid_camera(
        Camera::look_at(
            Point3::ORIGIN,
            Point3::new(0.0, -5.0, 0.0),
            degs(60.0),
            64,
            48,
        ),
        "down",
    );
    let nan = Point3::new(f32::NAN, 0.0, 0.0);
    invalid_camera(
        Camera::look_at(nan, Point3::ORIGIN, degs(60.0), 64, 48),
        "NaN eye",
    );
    // Almost straight up is fine.
    assert!(
        Camera::look_at(
            Point3::ORIGIN,
            Point3::new(0.01, 5.0, 0.0),
            degs(60.0),
            64,
            48
        )
        .is_ok()
    );
}

#[test]
fn field_of_view_outside_0_to_180_degrees_is_an_invalid_camera() {
    let eye = Point3::new(0.0, 0.0, 3.0);
    for fov in [0.0, 180.0, -10.0, 200.0, f32::NAN] {
        let msg = invalid_camera(
            Camera::look_at(eye, Point3::ORIGIN, degs(fov), 64, 48),
            &format!("fov {fov}"),
        );
        assert!(msg.contains("fov"), "{msg}");
    }
    for fov in [0.5, 90.0, 179.0] {
        assert!(
            Camera::look_at(eye, Point3::ORIGIN, degs(fov), 64, 48).is_ok(),
            "fov {fov}"
        );
    }
}

#[test]
fn near_not_below_far_is_an_invalid_camera() {
    for (near, far) in [
        (5.0, 5.0),
        (10.0, 1.0),
        (0.0, 10.0),
        (-1.0, 10.0),
        (0.1, f32::INFINITY),
    ] {
        let mut s = scene();
        s.camera = s.camera.with_depth_range(near, far);
        invalid_camera(s.validate(), &format!("perspective near {near} far {far}"));
    }
    let mut s = scene();
    s.camera = s.camera.with_depth_range(0.5, 50.0);
    assert_eq!(
        s.camera.projection,
        Projection::Perspective {
            fov_y: degs(45.0),
            near: 0.5,
            far: 50.0
        }
    );
    assert_eq!(s.validate(), Ok(()));
}

#[test]
fn orthographic_height_zero_or_bad_depth_is_an_invalid_camera() {
    let ortho = |height, near, far| {
        let mut s = scene();
        s.camera.projection = Projection::Orthographic { height, near, far };
        s.validate()
    };
    assert_eq!(ortho(4.0, 0.1, 100.0), Ok(()));
    // Orthographic near may be zero or negative (a box behind the eye).
    assert_eq!(ortho(4.0, -1.0, 100.0), Ok(()));
    for (h, n, f) in [
        (0.0, 0.1, 100.0),
        (-2.0, 0.1, 100.0),
        (f32::NAN, 0.1, 100.0),
        (4.0, 3.0, 3.0),
        (4.0, 5.0, 1.0),
    ] {
        let msg = invalid_camera(ortho(h, n, f), &format!("ortho h {h} near {n} far {f}"));
        assert!(msg.contains("orthographic"), "{msg}");
    }
}

/// Parameters in range whose matrices are not finite or are singular in
/// f32: they passed validation once and rendered only the clear colour.
#[test]
fn cameras_too_extreme_for_f32_are_invalid_cameras() {
    let with = |projection| {
        let mut s = scene();
        s.camera.projection = projection;
        s.validate()
    };
    let cases = [
        Projection::Perspective {
            fov_y: typed_math::rads(1e-39),
            near: 0.1,
            far: 100.0,
        },
        Projection::Orthographic {
            height: 1e-40,
            near: 0.1,
            far: 100.0,
        },
        Projection::Orthographic {
            height: 3e38,
            near: 0.1,
            far: 100.0,
        },
    ];
    for projection in cases {
        let msg = invalid_camera(with(projection), &format!("{projection:?}"));
        assert!(
            msg.contains("not finite or is singular") || msg.contains("finite and not singular"),
            "{projection:?}: {msg}"
        );
        assert_eq!(
            SceneError::InvalidCamera(msg.clone()).to_string(),
            format!("invalid camera: {msg}")
        );
    }
    // Small but representable values still work.
    assert_eq!(
        with(Projection::Perspective {
            fov_y: degs(0.01),
            near: 1e-4,
            far: 1e6
        }),
        Ok(())
    );
    // A view and a projection each finite and invertible, whose product
    // overflows f32 (2e30 · 1e30): the product is checked too.
    let mut s = scene();
    s.camera.view = typed_math::Mat4::from_glam(glam::Mat4::from_scale(glam::Vec3::splat(1e30)));
    s.camera.position = Point3::ORIGIN;
    s.camera.projection = Projection::Orthographic {
        height: 1e-30,
        near: 0.1,
        far: 100.0,
    };
    assert!(s.camera.view_to_clip().is_ok());
    let msg = invalid_camera(s.validate(), "huge view scale");
    assert!(msg.contains("view and projection together"), "{msg}");
}

#[test]
fn viewports_above_max_viewport_side_are_refused_like_the_gpu_does() {
    let max = shaders::limits::MAX_VIEWPORT_SIDE;
    assert_eq!(max, 16384);
    let mut s = scene();
    (s.camera.width, s.camera.height) = (max + 1, 1);
    assert_eq!(
        s.validate(),
        Err(SceneError::ViewportTooLarge {
            width: max + 1,
            height: 1,
            max
        })
    );
    assert_eq!(
        s.validate().unwrap_err().to_string(),
        "camera viewport is 16385×1: sides may be at most 16384 pixels"
    );
    (s.camera.width, s.camera.height) = (max, 1);
    assert_eq!(s.validate(), Ok(()));
}

#[test]
fn non_finite_view_is_an_invalid_camera() {
    let mut s = scene();
    s.camera.view = Mat4::from_glam(typed_math::glam::Mat4::NAN);
    invalid_camera(s.validate(), "NaN view");
    let mut s = scene();
    s.camera.position = Point3::new(0.0, f32::INFINITY, 0.0);
    invalid_camera(s.validate(), "infinite position");
}

#[test]
fn more_than_max_lights_is_too_many_lights() {
    let mut s = scene();
    s.lights = vec![lamp(); MAX_LIGHTS + 1];
    let e = s.validate().unwrap_err();
    assert_eq!(
        e,
        SceneError::TooManyLights {
            count: MAX_LIGHTS + 1,
            max: MAX_LIGHTS
        }
    );
    assert!(
        e.to_string().contains(&format!("{}", MAX_LIGHTS + 1)),
        "{e}"
    );
    assert!(s.frame_uniforms().is_err());
}

#[test]
fn invalid_lights_are_reported_with_their_index() {
    // A `Dir3` cannot hold NaN, so directional lights can only go wrong in
    // colour or intensity; point lights also in position.
    let d = Dir3::new(Vec3::new(0.0, -1.0, 0.0)).unwrap();
    let white = Color::<LinearRgb>::WHITE;
    let bad = [
        Light::Directional {
            direction: d,
            color: white,
            intensity: f32::NAN,
        },
        Light::Directional {
            direction: d,
            color: white,
            intensity: -1.0,
        },
        Light::Directional {
            direction: d,
            color: white,
            intensity: f32::INFINITY,
        },
        Light::Directional {
            direction: d,
            color: Color::<LinearRgb>::new(1.0, -0.1, 1.0),
            intensity: 1.0,
        },
        Light::Directional {
            direction: d,
            color: Color::<LinearRgb>::new(f32::NAN, 1.0, 1.0),
            intensity: 1.0,
        },
        Light::Point {
            position: Point3::new(f32::NAN, 0.0, 0.0),
            color: white,
            intensity: 1.0,
        },
        Light::Point {
            position: Point3::new(0.0, 0.0, f32::NEG_INFINITY),
            color: white,
            intensity: 1.0,
        },
        Light::Point {
            position: Point3::ORIGIN,
            color: white,
            intensity: f32::NAN,
        },
        Light::Point {
            position: Point3::ORIGIN,
            color: Color::<LinearRgb>::new(0.0, 0.0, -1.0),
            intensity: 1.0,
        },
    ];
    for (k, light) in bad.into_iter().enumerate() {
        let mut s = scene(); // lights 0 and 1 are valid
        s.add_light(light);
        let e = s.validate().unwrap_err();
        assert_eq!(
            e,
            SceneError::InvalidLight { light: 2 },
            "case {k}: {light:?}"
        );
        assert!(e.to_string().contains("light 2"), "{e}");
    }
    // Zero intensity and black are valid (a light switched off).
    let mut s = scene();
    s.add_light(Light::Point {
        position: Point3::ORIGIN,
        color: Color::<LinearRgb>::BLACK,
        intensity: 0.0,
    });
    assert_eq!(s.validate(), Ok(()));
}

#[test]
fn singular_or_non_finite_transforms_are_invalid() {
    let nan = Mat4::from_glam(typed_math::glam::Mat4::from_translation(
        typed_math::glam::Vec3::new(f32::NAN, 0.0, 0.0),
    ));
    for (k, transform) in [
        Mat4::uniform_scale(0.0),
        Mat4::scale(1.0, 0.0, 1.0),
        Mat4::scale(2.0, 3.0, 0.0),
        nan,
    ]
    .into_iter()
    .enumerate()
    {
        let mut s = scene();
        s.add(instance(quad(), transform));
        let e = s.validate().unwrap_err();
        assert_eq!(e, SceneError::InvalidTransform { instance: 2 }, "case {k}");
        assert!(e.to_string().contains("instance 2"), "{e}");
        let w2c = s.camera.world_to_clip().unwrap();
        // instance_uniforms refuses singular transforms too (it does not
        // re-validate, but needs the normal matrix).
        if k < 3 {
            assert_eq!(
                s.instance_uniforms(w2c).unwrap_err(),
                SceneError::InvalidTransform { instance: 2 }
            );
        }
    }
}

#[test]
fn a_texture_count_other_than_the_program_binds_is_an_error() {
    let mut s = scene();
    let mut inst = instance(quad(), Mat4::IDENTITY);
    inst.material = Material::new(Shading::Textured, Color::<LinearRgba>::WHITE);
    s.add(inst);
    let e = s.validate().unwrap_err();
    assert_eq!(
        e,
        SceneError::TextureCount {
            instance: 2,
            program: "shaders::shading::textured",
            expected: 1,
            got: 0
        }
    );
    assert!(
        e.to_string().contains("instance 2") && e.to_string().contains("binds 1 texture"),
        "{e}"
    );
    // With the texture it validates.
    s.instances[2].material.textures.push(texture());
    assert_eq!(s.validate(), Ok(()));
    // A texture on a material whose program binds none is refused too: it
    // would silently be ignored.
    s.instances[1].material.textures.push(texture());
    assert!(matches!(
        s.validate(),
        Err(SceneError::TextureCount {
            instance: 1,
            expected: 0,
            got: 1,
            ..
        })
    ));
}

#[test]
fn material_constructors() {
    let m = Material::new(
        Shading::BlinnPhong,
        Color::<LinearRgba>::new(0.1, 0.2, 0.3, 0.4),
    );
    assert_eq!(m.base_color, Color::<LinearRgba>::new(0.1, 0.2, 0.3, 0.4));
    assert_eq!(m.specular, Color::<LinearRgb>::WHITE);
    assert_eq!(m.shininess, 32.0);
    assert!(m.textures.is_empty());
    assert_eq!(m.shading(), Some(Shading::BlinnPhong));
    assert_eq!(m.blend, shaders::Blend::Replace);
    let t = texture();
    let m = Material::textured(t.clone()).with_blend(shaders::Blend::AlphaOver);
    assert_eq!(m.shading(), Some(Shading::Textured));
    assert_eq!(m.textures.len(), 1);
    assert_eq!(m.textures[0].id(), t.id());
    assert_eq!(m.blend, shaders::Blend::AlphaOver);
}

// ---------------------------------------------------------------- uniforms

#[test]
fn frame_uniforms_fill_light_slots_and_zero_the_rest() {
    let s = scene();
    let f = s.frame_uniforms().unwrap();
    assert_eq!(f.light_count, 2);
    assert_eq!(f.world_to_clip, s.camera.world_to_clip().unwrap());
    assert_eq!(f.camera_position, s.camera.position);
    assert_eq!(f.ambient, s.ambient);

    // Slot 0: the sun. `to_light` points *towards* the light: −direction.
    let Light::Directional { direction, .. } = sun() else {
        unreachable!()
    };
    let l0 = f.lights[0];
    assert_eq!(l0.kind, LIGHT_DIRECTIONAL);
    assert_eq!(l0.to_light, -direction.to_vec());
    // Hand check: direction (−1, −2, −3)/√14 → to_light (1, 2, 3)/√14.
    let r14 = 14f32.sqrt();
    assert!(
        l0.to_light
            .abs_diff_eq(Vec3::new(1.0 / r14, 2.0 / r14, 3.0 / r14), 1e-6)
    );
    assert_eq!(l0.intensity, 2.5);
    assert_eq!(l0.color, Color::<LinearRgb>::new(1.0, 0.9, 0.8));

    // Slot 1: the lamp, at its position, no direction.
    let l1 = f.lights[1];
    assert_eq!(l1.kind, LIGHT_POINT);
    assert_eq!(l1.position, Point3::new(1.0, 3.0, -2.0));
    assert_eq!(l1.to_light, Vec3::ZERO);
    assert_eq!(l1.intensity, 7.0);
    assert_eq!(l1.color, Color::<LinearRgb>::new(0.2, 0.4, 1.0));

    // Every other slot is all-zero bytes.
    let zero = <LightUniform as bytemuck::Zeroable>::zeroed();
    for (i, slot) in f.lights.iter().enumerate().skip(2) {
        assert!(
            bytemuck::bytes_of(slot).iter().all(|&b| b == 0),
            "slot {i}: {slot:?}"
        );
        assert_eq!(*slot, zero);
    }
    assert_eq!(f._pad, 0.0);
    assert!(f.lights.iter().all(|l| l._pad == 0.0));
}

#[test]
fn frame_uniforms_with_no_and_with_max_lights() {
    let mut s = scene();
    s.lights.clear();
    let f = s.frame_uniforms().unwrap();
    assert_eq!(f.light_count, 0);
    assert!(
        bytemuck::cast_slice::<_, u8>(&f.lights)
            .iter()
            .all(|&b| b == 0)
    );

    s.lights = (0..MAX_LIGHTS)
        .map(|i| Light::Point {
            position: Point3::new(i as f32, 0.0, 0.0),
            color: Color::<LinearRgb>::WHITE,
            intensity: 1.0,
        })
        .collect();
    let f = s.frame_uniforms().unwrap();
    assert_eq!(f.light_count as usize, MAX_LIGHTS);
    for (i, l) in f.lights.iter().enumerate() {
        assert_eq!(
            (l.kind, l.position.x()),
            (LIGHT_POINT, i as f32),
            "slot {i}"
        );
    }
}

#[test]
fn instance_uniforms_compose_transforms_and_invert_transpose_normals() {
    let mut s = Scene::new(camera());
    // Translation, rotation and non-uniform scale: the normal matrix differs
    // from the linear part.
    let transform: Mat4<Model, World> = Mat4::scale(2.0, 0.5, 1.5)
        .then_rotate_y(degs(30.0))
        .then_rotate_x(degs(-20.0))
        .then_translate(Vec3::new(1.0, -2.0, 0.5));
    s.add(instance(tetrahedron(), transform));
    let mut blinn = instance(quad(), Mat4::IDENTITY);
    blinn.material = Material::new(
        Shading::BlinnPhong,
        Color::<LinearRgba>::new(0.1, 0.2, 0.3, 0.5),
    );
    blinn.material.specular = Color::<LinearRgb>::new(0.9, 0.8, 0.7);
    blinn.material.shininess = 64.0;
    s.add(blinn);

    let w2c = s.camera.world_to_clip().unwrap();
    let u = s.instance_uniforms(w2c).unwrap();
    assert_eq!(u.len(), 2);

    // model_to_clip is exactly model.then(world_to_clip).
    assert_eq!(u[0].model_to_clip, transform.then(w2c));
    assert_eq!(u[0].model_to_world, transform);
    // ...which applied to a point agrees with the two steps.
    let p = p3(0.3, -0.7, 1.1);
    let direct = (u[0].model_to_clip * p).to_glam();
    let steps = (w2c * (transform * p)).to_glam();
    assert!(direct.abs_diff_eq(steps, 1e-5), "{direct} vs {steps}");

    // Normal matrix = inverse transpose of the linear part.
    let expected = transform.to_glam();
    let expected = typed_math::glam::Mat3::from_mat4(expected)
        .inverse()
        .transpose();
    let got = u[0].normal_matrix.to_normal_matrix().to_glam();
    assert!(got.abs_diff_eq(expected, 1e-5), "{got} vs {expected}");
    // It keeps normals perpendicular to transformed tangents.
    let n = Normal3::<Model>::new(1.0, 1.0, 0.0);
    let t = Vec3::<Model>::new(1.0, -1.0, 0.0);
    let n2 = u[0].normal_matrix.to_normal_matrix() * n;
    assert!(n2.dot(transform * t).abs() < 1e-5);

    // Material values are copied.
    assert_eq!(
        u[1].base_color,
        Color::<LinearRgba>::new(0.1, 0.2, 0.3, 0.5)
    );
    assert_eq!(u[1].specular, Color::<LinearRgb>::new(0.9, 0.8, 0.7));
    assert_eq!(u[1].shininess, 64.0);
    assert_eq!(u[1].model_to_clip, w2c.retag::<Model, typed_math::Clip>());
}

// ---------------------------------------------------------------- mesh errors

#[test]
fn mesh_index_out_of_range() {
    let e = Mesh::new(
        vec![p3(0.0, 0.0, 0.0), p3(1.0, 0.0, 0.0), p3(0.0, 1.0, 0.0)],
        vec![[0, 1, 2], [0, 3, 1]],
    )
    .unwrap_err();
    assert_eq!(
        e,
        MeshError::IndexOutOfRange {
            triangle: 1,
            index: 3,
            vertex_count: 3
        }
    );
    assert_eq!(
        e.to_string(),
        "triangle 1 uses vertex index 3, but the mesh has only 3 vertices"
    );
    // u32::MAX and an empty mesh with a triangle.
    assert!(matches!(
        Mesh::new(vec![p3(0.0, 0.0, 0.0)], vec![[0, u32::MAX, 0]]),
        Err(MeshError::IndexOutOfRange {
            triangle: 0,
            index: u32::MAX,
            vertex_count: 1
        })
    ));
    assert!(matches!(
        Mesh::new(vec![], vec![[0, 0, 0]]),
        Err(MeshError::IndexOutOfRange {
            triangle: 0,
            index: 0,
            vertex_count: 0
        })
    ));
}

#[test]
fn mesh_non_finite_position() {
    for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
        let e = Mesh::new(
            vec![p3(0.0, 0.0, 0.0), p3(1.0, bad, 0.0), p3(0.0, 1.0, 0.0)],
            vec![[0, 1, 2]],
        )
        .unwrap_err();
        assert_eq!(e, MeshError::NonFinitePosition { vertex: 1 });
        assert_eq!(e.to_string(), "vertex 1 has a NaN or infinite position");
    }
}

#[test]
fn mesh_attribute_length_errors() {
    let e = quad()
        .with_normals(vec![Normal3::new(0.0, 0.0, 1.0); 3])
        .unwrap_err();
    assert_eq!(
        e,
        MeshError::AttributeLength {
            attribute: "normals",
            len: 3,
            vertex_count: 4
        }
    );
    assert_eq!(
        e.to_string(),
        "normals has 3 entries but the mesh has 4 vertices"
    );

    let e = quad().with_uvs(vec![Point2::ORIGIN; 5]).unwrap_err();
    assert_eq!(
        e,
        MeshError::AttributeLength {
            attribute: "uvs",
            len: 5,
            vertex_count: 4
        }
    );
    assert_eq!(
        e.to_string(),
        "uvs has 5 entries but the mesh has 4 vertices"
    );

    let e = quad().with_colors(vec![]).unwrap_err();
    assert_eq!(
        e,
        MeshError::AttributeLength {
            attribute: "colors",
            len: 0,
            vertex_count: 4
        }
    );
    assert_eq!(
        e.to_string(),
        "colors has 0 entries but the mesh has 4 vertices"
    );
}

#[test]
fn mesh_non_finite_attribute_errors() {
    let mut normals = vec![Normal3::<Model>::new(0.0, 0.0, 1.0); 4];
    normals[2] = Normal3::new(0.0, f32::NAN, 1.0);
    let e = quad().with_normals(normals).unwrap_err();
    assert_eq!(
        e,
        MeshError::NonFiniteAttribute {
            attribute: "normals",
            vertex: 2
        }
    );
    assert_eq!(
        e.to_string(),
        "vertex 2 has a NaN or infinite value in normals"
    );

    let mut uvs = vec![Point2::<Uv>::ORIGIN; 4];
    uvs[3] = Point2::new(f32::INFINITY, 0.0);
    let e = quad().with_uvs(uvs).unwrap_err();
    assert_eq!(
        e,
        MeshError::NonFiniteAttribute {
            attribute: "uvs",
            vertex: 3
        }
    );
    assert_eq!(e.to_string(), "vertex 3 has a NaN or infinite value in uvs");

    let mut colors = vec![Color::<LinearRgba>::WHITE; 4];
    colors[0] = Color::<LinearRgba>::new(1.0, 1.0, 1.0, f32::NAN);
    let e = quad().with_colors(colors).unwrap_err();
    assert_eq!(
        e,
        MeshError::NonFiniteAttribute {
            attribute: "colors",
            vertex: 0
        }
    );
    assert_eq!(
        e.to_string(),
        "vertex 0 has a NaN or infinite value in colors"
    );
}

#[test]
fn mesh_errors_convert_to_std_errors() {
    let e: Box<dyn std::error::Error> =
        Box::new(MeshError::InvalidParameter("segments must be ≥ 3".into()));
    assert_eq!(
        e.to_string(),
        "invalid mesh parameters: segments must be ≥ 3"
    );
}

// ---------------------------------------------------------------- normals

#[test]
fn tetrahedron_faces_wind_outwards() {
    // Sanity check of the fixture: every face normal (b − a) × (c − a)
    // points away from the centre (the origin).
    let m = tetrahedron();
    for &[a, b, c] in m.triangles() {
        let [pa, pb, pc] = [a, b, c].map(|i| m.positions()[i as usize]);
        let n = (pb - pa).cross(pc - pa);
        let centroid = (pa.to_vec() + pb.to_vec() + pc.to_vec()) / 3.0;
        assert!(n.dot(centroid) > 0.0, "face {a} {b} {c} winds inwards");
    }
}

#[test]
fn smooth_normals_of_a_tetrahedron_point_outwards_from_the_centre() {
    // By symmetry, the sum of the three face normals around a vertex of a
    // regular tetrahedron centred at the origin is along the vertex
    // position: the smooth normal is p / |p| = (±1, ±1, ±1)/√3.
    let m = tetrahedron();
    for (i, (&p, &n)) in m.positions().iter().zip(m.normals()).enumerate() {
        assert!(
            (n.length() - 1.0).abs() < 1e-6,
            "vertex {i}: |n| = {}",
            n.length()
        );
        let expected = p.to_vec() / 3f32.sqrt();
        assert!(
            n.to_glam().abs_diff_eq(expected.to_glam(), 1e-6),
            "vertex {i}: {n:?} vs {expected:?}"
        );
    }
    // Mesh::new uses smooth_normals.
    assert_eq!(
        m.normals(),
        &smooth_normals(m.positions(), m.triangles())[..]
    );
}

#[test]
fn smooth_normals_of_a_flat_quad_are_its_face_normal() {
    let m = quad();
    for (i, n) in m.normals().iter().enumerate() {
        assert!(
            n.to_glam().abs_diff_eq(typed_math::glam::Vec3::Z, 1e-6),
            "vertex {i}: {n:?}"
        );
    }
    // Reversing the winding flips them.
    let flipped = smooth_normals(m.positions(), &[[0, 2, 1], [0, 3, 2]]);
    assert!(
        flipped
            .iter()
            .all(|n| n.to_glam().abs_diff_eq(-typed_math::glam::Vec3::Z, 1e-6))
    );
}

#[test]
fn smooth_normals_are_area_weighted() {
    // Vertex 0 shared by a big face in z = 0 (normal +z, area 50) and a
    // small face in x = 0 (normal +x, area 0.005): the result is +z
    // tilted by atan(0.005/50) = 1e-4 rad towards +x.
    let positions = vec![
        p3(0.0, 0.0, 0.0),
        p3(10.0, 0.0, 0.0),
        p3(0.0, 10.0, 0.0),
        p3(0.0, 0.1, 0.0),
        p3(0.0, 0.0, 0.1),
    ];
    let n = smooth_normals(&positions, &[[0, 1, 2], [0, 3, 4]]);
    let (x, z) = (n[0].x(), n[0].z());
    assert!((x / z - 1e-4).abs() < 1e-7, "{:?}", n[0]);
    assert!((n[0].length() - 1.0).abs() < 1e-6);
}

#[test]
fn vertices_without_faces_or_on_degenerate_faces_get_plus_y() {
    let positions = vec![
        p3(0.0, 0.0, 0.0),
        p3(1.0, 0.0, 0.0),
        p3(2.0, 0.0, 0.0),
        p3(5.0, 5.0, 5.0),
    ];
    // One collinear (zero-area) triangle; vertex 3 on no triangle.
    let m = Mesh::new(positions, vec![[0, 1, 2]]).unwrap();
    assert!(
        m.normals()
            .iter()
            .all(|&n| n == Normal3::new(0.0, 1.0, 0.0)),
        "{:?}",
        m.normals()
    );
}

// ---------------------------------------------------------------- vertices and ids

#[test]
fn vertices_interleave_attributes_with_white_default_colour() {
    let uvs: Vec<Point2<Uv>> = vec![
        Point2::new(0.0, 1.0),
        Point2::new(1.0, 1.0),
        Point2::new(1.0, 0.0),
        Point2::new(0.0, 0.0),
    ];
    let normals: Vec<Normal3<Model>> = (0..4).map(|i| Normal3::new(i as f32, 0.5, -1.0)).collect();
    let m = quad()
        .with_uvs(uvs.clone())
        .unwrap()
        .with_normals(normals.clone())
        .unwrap();
    assert!(m.colors().is_none());
    let v = m.vertices();
    assert_eq!(v.len(), 4);
    for (i, vert) in v.iter().enumerate() {
        let expected = Vertex {
            position: m.positions()[i],
            normal: normals[i],
            uv: uvs[i],
            color: Color::<LinearRgba>::WHITE,
        };
        assert_eq!(*vert, expected, "vertex {i}");
    }
    // With colours, they come through.
    let colors: Vec<_> = (0..4)
        .map(|i| Color::<LinearRgba>::new(0.25 * i as f32, 0.0, 1.0, 0.5))
        .collect();
    let m = m.with_colors(colors.clone()).unwrap();
    assert_eq!(m.colors(), Some(&colors[..]));
    assert!(m.vertices().iter().zip(&colors).all(|(v, &c)| v.color == c));
    // Indices: the triangles flattened.
    assert_eq!(m.indices(), &[0, 1, 2, 0, 2, 3]);
    assert_eq!(m.vertex_count(), 4);
    // Mesh::new defaults uvs to (0, 0).
    assert!(quad().uvs().iter().all(|&uv| uv == Point2::ORIGIN));
}

#[test]
fn mesh_id_changes_on_clone_and_with_attributes() {
    let a = quad();
    let b = a.clone();
    assert_ne!(a.id(), b.id());
    assert_eq!(a.positions(), b.positions());
    assert_eq!(a.triangles(), b.triangles());
    let id = b.id();
    let c = b
        .with_normals(vec![Normal3::new(0.0, 0.0, 1.0); 4])
        .unwrap();
    assert_ne!(c.id(), id);
    let id = c.id();
    let d = c.with_uvs(vec![Point2::ORIGIN; 4]).unwrap();
    assert_ne!(d.id(), id);
    let id = d.id();
    let e = d.with_colors(vec![Color::<LinearRgba>::WHITE; 4]).unwrap();
    assert_ne!(e.id(), id);
    // Every id seen is distinct, including a fresh mesh's.
    let ids = [a.id(), e.id(), tetrahedron().id(), quad().id()];
    for i in 0..ids.len() {
        for j in i + 1..ids.len() {
            assert_ne!(ids[i], ids[j]);
        }
    }
}

#[test]
fn invalid_materials_are_rejected() {
    use shaders::{Camera, Instance, Material, Mesh, Scene, SceneError, Shading};
    use std::sync::Arc;
    use typed_math::{Mat4, Point3, degs, linear_rgb, linear_rgba};
    let mesh = Arc::new(
        Mesh::new(
            vec![
                Point3::new(0.0, 0.0, 0.0),
                Point3::new(1.0, 0.0, 0.0),
                Point3::new(0.0, 1.0, 0.0),
            ],
            vec![[0, 1, 2]],
        )
        .unwrap(),
    );
    let camera =
        Camera::look_at(Point3::new(0.0, 0.0, 3.0), Point3::ORIGIN, degs(45.0), 8, 8).unwrap();
    let broken = [
        Material::new(Shading::Lambert, linear_rgba(f32::NAN, 0.0, 0.0, 1.0)),
        Material::new(Shading::Lambert, linear_rgba(-0.5, 0.0, 0.0, 1.0)),
        {
            let mut m = Material::new(Shading::BlinnPhong, linear_rgba(1.0, 1.0, 1.0, 1.0));
            m.specular = linear_rgb(f32::INFINITY, 0.0, 0.0);
            m
        },
        {
            let mut m = Material::new(Shading::BlinnPhong, linear_rgba(1.0, 1.0, 1.0, 1.0));
            m.shininess = -1.0;
            m
        },
    ];
    for material in broken {
        let mut scene = Scene::new(camera);
        scene.add(Instance {
            mesh: mesh.clone(),
            transform: Mat4::IDENTITY,
            material,
        });
        let err = scene.validate().unwrap_err();
        assert_eq!(err, SceneError::InvalidMaterial { instance: 0 });
        assert!(err.to_string().contains("instance 0"), "{err}");
    }
}

#[test]
fn oversized_viewports_bad_scene_colours_and_a_stray_camera_position_are_rejected() {
    use shaders::{Camera, Scene, SceneError};
    use typed_math::{Point3, degs, linear_rgb, linear_rgba};
    let camera =
        Camera::look_at(Point3::new(0.0, 0.0, 3.0), Point3::ORIGIN, degs(45.0), 8, 8).unwrap();
    let mut big = camera;
    big.width = shaders::image::MAX_IMAGE_SIDE + 1;
    assert!(matches!(
        Scene::new(big).validate(),
        Err(SceneError::ViewportTooLarge { .. })
    ));

    let mut scene = Scene::new(camera);
    scene.ambient = linear_rgb(f32::NAN, 0.0, 0.0);
    assert_eq!(
        scene.validate(),
        Err(SceneError::InvalidColor { what: "ambient" })
    );
    let mut scene = Scene::new(camera);
    scene.clear_color = linear_rgba(0.0, f32::INFINITY, 0.0, 1.0);
    let err = scene.validate().unwrap_err();
    assert_eq!(
        err,
        SceneError::InvalidColor {
            what: "clear_color"
        }
    );
    assert!(err.to_string().contains("clear_color"), "{err}");

    // Specular highlights use `position`: it must agree with `view`.
    let mut stray = camera;
    stray.position = Point3::new(5.0, 0.0, 3.0);
    let err = Scene::new(stray).validate().unwrap_err();
    assert!(
        matches!(&err, SceneError::InvalidCamera(m) if m.contains("position")),
        "{err}"
    );
}

#[test]
fn programs_over_the_binding_limits_are_refused_by_the_scene() {
    use shaders::program::{FragmentInput, MAX_PARAMS_SIZE, NoParams};
    use shaders::shading::SurfaceVaryings;
    use shaders::{FrameUniforms, InstanceUniforms, Program, Vertex};
    shaders::wgsl_struct! {
        /// 272 bytes: over the 256-byte limit.
        pub struct Huge {
            pub m: [glam::Mat4; 4],
            pub extra: Color<LinearRgba>,
        }
    }
    struct TooBig;
    impl Program for TooBig {
        type Params = Huge;
        type Varyings = SurfaceVaryings;
        const NAME: &'static str = "too_big";
        const TEXTURES: &'static [&'static str] = &[];
        const VERTEX_FN: &'static str = "v";
        const FRAGMENT_FN: &'static str = "f";
        const FRAGMENT_TAKES_INPUT: bool = false;
        fn wgsl_functions() -> Vec<&'static str> {
            Vec::new()
        }
        fn wgsl_structs() -> Vec<String> {
            Vec::new()
        }
        fn vertex(
            _: &FrameUniforms,
            i: &InstanceUniforms,
            _: &Huge,
            v: &Vertex,
        ) -> (typed_math::ClipPoint, SurfaceVaryings) {
            shaders::shading::surface::surface_vertex(i, *v)
        }
        fn fragment(
            _: &FrameUniforms,
            _: &InstanceUniforms,
            p: &Huge,
            _: &[std::sync::Arc<shaders::Texture>],
            _: &SurfaceVaryings,
            _: &FragmentInput,
        ) -> Color<LinearRgba> {
            p.extra
        }
    }
    let _ = NoParams;
    assert!(size_of::<Huge>() > MAX_PARAMS_SIZE);
    let mut s = scene();
    let mut inst = instance(quad(), Mat4::IDENTITY);
    inst.material = Material::custom::<TooBig>(bytemuck::Zeroable::zeroed());
    s.add(inst);
    let e = s.validate().unwrap_err();
    assert!(
        matches!(
            e,
            SceneError::ProgramTooLarge {
                instance: 2,
                params_size: 272,
                ..
            }
        ),
        "{e:?}"
    );
    assert!(e.to_string().contains("256 bytes"), "{e}");
}

#[test]
fn sample_counts_other_than_1_or_4_are_refused() {
    let mut s = scene();
    assert_eq!(s.samples, 1, "Scene::new renders one sample per pixel");
    s.samples = 4;
    assert!(s.validate().is_ok());
    for bad in [0, 2, 3, 8, 16, u32::MAX] {
        s.samples = bad;
        let e = s.validate().unwrap_err();
        assert_eq!(e, SceneError::InvalidSamples { samples: bad });
        assert!(e.to_string().contains("1 or 4"), "{e}");
    }
}
