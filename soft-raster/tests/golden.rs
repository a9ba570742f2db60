//! Golden image: the Stanford bunny, Lambert-lit, through `SoftBackend` at
//! 160×120, against `tests/golden/bunny.png`.
//!
//! Tolerance: at most 0.1% of the pixels (19 of 19 200) may differ by more
//! than 2/255 in any channel; this absorbs float differences between
//! platforms and compilers, not a changed rasterization rule (a one-pixel
//! shift of the silhouette alone moves more than 19 pixels).
//!
//! Regenerate with `UPDATE_GOLDEN=1 cargo test -p soft-raster --test golden`.
//! On failure the actual image and a diff (differing pixels red, others
//! dimmed grey) are written to `CARGO_TARGET_TMPDIR`.

use std::sync::Arc;

use shaders::{Backend, Camera, Image, Instance, Light, Material, Scene, Shading, load_obj};
use soft_raster::SoftBackend;
use typed_math::{Color, Dir3, Mat4, Point3, Srgba8, Vec3, degs, linear_rgb, linear_rgba};

const GOLDEN: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/golden/bunny.png");

fn render() -> Image {
    let bunny = Arc::new(
        load_obj(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../shaders/assets/bunny.obj"
        ))
        .unwrap(),
    );
    // The bunny spans x ±5, y 0..9.7, z ±3.8.
    let camera = Camera::look_at(
        Point3::new(4.0, 7.0, 16.0),
        Point3::new(0.0, 4.5, 0.0),
        degs(45.0),
        160,
        120,
    )
    .unwrap();
    let mut scene = Scene::new(camera);
    scene.ambient = linear_rgb(0.05, 0.05, 0.06);
    scene.clear_color = linear_rgba(0.1, 0.12, 0.16, 1.0);
    scene.add_light(Light::Directional {
        direction: Dir3::new(Vec3::new(-1.0, -1.5, -1.0)).unwrap(),
        color: linear_rgb(1.0, 0.95, 0.9),
        intensity: 1.0,
    });
    scene.add(Instance {
        mesh: bunny,
        transform: Mat4::IDENTITY,
        material: Material::new(Shading::Lambert, linear_rgba(0.8, 0.7, 0.6, 1.0)),
    });
    let mut backend = SoftBackend::with_threads(2).unwrap();
    let image = backend.render(&scene).unwrap();
    let stats = backend.last_stats();
    assert_eq!(stats.triangles_submitted, 3674);
    assert!(stats.culled_facing > 1000, "back faces culled: {stats:?}");
    image
}

#[test]
fn bunny_matches_the_golden_image() {
    let image = render();
    if std::env::var("UPDATE_GOLDEN").is_ok_and(|v| v == "1") && std::env::var_os("CI").is_none() {
        image.save_png(GOLDEN).unwrap();
        eprintln!("wrote {GOLDEN}");
        return;
    }
    let golden = Image::load_png(GOLDEN).expect("golden image missing: run with UPDATE_GOLDEN=1");
    assert_eq!(
        (golden.width(), golden.height()),
        (image.width(), image.height())
    );
    // The bunny covers a good part of the frame (not an empty render).
    let background = image.pixel(0, 0).unwrap();
    let covered = image.pixels().iter().filter(|p| **p != background).count();
    assert!(covered > 3000, "bunny covers only {covered} pixels");

    let mut diff = Vec::with_capacity(image.pixels().len());
    let mut bad = 0;
    for (a, b) in image.pixels().iter().zip(golden.pixels()) {
        let (a, b) = (a.to_array(), b.to_array());
        let err = (0..4).map(|k| a[k].abs_diff(b[k])).max().unwrap();
        if err > 2 {
            bad += 1;
            diff.push(Color::<Srgba8>::new(255, 0, 0, 255));
        } else {
            let g = (a[0] as u16 + a[1] as u16 + a[2] as u16) / 12;
            diff.push(Color::<Srgba8>::new(g as u8, g as u8, g as u8, 255));
        }
    }
    let allowed = image.pixels().len() / 1000;
    if bad > allowed {
        let dir = env!("CARGO_TARGET_TMPDIR");
        let actual = format!("{dir}/bunny.actual.png");
        let diff_path = format!("{dir}/bunny.diff.png");
        image.save_png(&actual).unwrap();
        Image::from_pixels(image.width(), image.height(), diff)
            .unwrap()
            .save_png(&diff_path)
            .unwrap();
        panic!(
            "{bad} pixels differ by more than 2/255 (allowed {allowed}); wrote {actual} and {diff_path}"
        );
    }
}
