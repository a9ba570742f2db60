//! The operations a ray tracer reaches for first: reflection, refraction,
//! scalar × direction, mixed dot products, fallback normalization, moving
//! rays between frames, the nearest hit, the centroid, and colour constants
//! without a turbofish.

use proptest::prelude::*;
use typed_math::{
    Color, Dir3, Hit, LinearRgb, LinearRgba, Mat4, Model, Normal3, Point3, Ray, Rigid, Rotation,
    Sphere, Srgba8, Vec3, World, centroid, degs,
};

type D = Dir3<World>;

fn unit() -> impl Strategy<Value = D> {
    prop::array::uniform3(-1.0f32..1.0)
        .prop_filter_map("zero", |v| Dir3::new(Vec3::from_glam(v.into())))
}

proptest! {
    /// Reflection keeps the length, flips the normal component and keeps the
    /// tangential one.
    #[test]
    fn reflect_mirrors_about_the_normal(d in unit(), n in unit()) {
        let r = d.reflect(n);
        prop_assert!((r.to_vec().length() - 1.0).abs() < 1e-6);
        prop_assert!((r.dot(n) + d.dot(n)).abs() < 1e-5);
        let tangential = |x: D| x.to_vec() - n.to_vec() * x.dot(n);
        prop_assert!(tangential(r).abs_diff_eq(tangential(d), 1e-5));
    }

    /// Snell's law: `sin θt = η sin θi`, on the far side of the surface;
    /// `None` exactly when `η sin θi > 1`.
    #[test]
    fn refract_obeys_snell(d in unit(), n in unit(), eta in 0.2f32..3.0) {
        // The normal faces the incoming ray.
        let n = if d.dot(n) > 0.0 { -n } else { n };
        let cos_i = -d.dot(n);
        let sin_i = (1.0 - cos_i * cos_i).max(0.0).sqrt();
        match d.refract(n, eta) {
            Some(t) => {
                prop_assert!(eta * sin_i <= 1.0 + 1e-4);
                prop_assert!((t.to_vec().length() - 1.0).abs() < 1e-6);
                let cos_t = -t.dot(n);
                prop_assert!(cos_t >= -1e-5, "transmitted ray on the wrong side");
                let sin_t = (1.0 - cos_t * cos_t).max(0.0).sqrt();
                prop_assert!((sin_t - eta * sin_i).abs() < 2e-3, "{sin_t} vs {}", eta * sin_i);
            }
            None => prop_assert!(eta * sin_i >= 1.0 - 1e-4),
        }
    }
}

#[test]
fn refract_rejects_bad_indices() {
    for eta in [0.0, -1.0, f32::NAN, f32::INFINITY] {
        assert_eq!(D::NEG_Y.refract(D::Y, eta), None, "eta {eta}");
    }
}

#[test]
fn scalar_times_direction_and_vector() {
    let d = D::Z;
    assert_eq!(2.0 * d, Vec3::new(0.0, 0.0, 2.0));
    assert_eq!(2.0 * d, d * 2.0);
    assert_eq!(3.0 * Vec3::<World>::X, Vec3::new(3.0, 0.0, 0.0));
}

#[test]
fn dot_products_across_kinds_of_one_frame() {
    let v = Vec3::<World>::new(1.0, 2.0, 3.0);
    let n = Normal3::<World>::new(0.0, 2.0, 0.0);
    assert_eq!(v.dot(D::Y), 2.0);
    assert_eq!(v.dot(n), 4.0);
    assert_eq!(D::Y.dot(v), 2.0);
    assert_eq!(D::Y.dot(n), 2.0);
    assert_eq!(D::Y.dot(D::Y), 1.0);
    assert_eq!(n.dot(v), 4.0);
    assert_eq!(n.dot(D::Y), 2.0);
}

#[test]
fn normalize_or_falls_back_only_when_needed() {
    assert_eq!(Vec3::<World>::new(0.0, 5.0, 0.0).normalize_or(D::X), D::Y);
    assert_eq!(Vec3::<World>::new(1e-40, 0.0, 0.0).normalize_or(D::Y), D::X);
    assert_eq!(
        Vec3::<World>::new(f32::NAN, 0.0, 0.0).normalize_or(D::Y),
        D::Y
    );
    assert_eq!(
        Normal3::<World>::new(0.0, 0.0, 0.0).normalize_or(D::Z),
        D::Z
    );
}

#[test]
fn rays_move_between_frames() {
    let pose: Rigid<Model, World> =
        Rigid::new(Rotation::about(D::Y, degs(90.0)), Vec3::new(1.0, 2.0, 3.0));
    let ray = Ray::new(Point3::<Model>::new(1.0, 0.0, 0.0), Dir3::X);
    let moved = pose * ray;
    assert!(moved.origin.abs_diff_eq(pose * ray.origin, 1e-6));
    assert!(moved.dir.abs_diff_eq(pose * ray.dir, 1e-6));
    // The same motion as a matrix gives the same ray.
    let by_matrix = (pose.to_mat4() * ray).unwrap();
    assert!(by_matrix.origin.abs_diff_eq(moved.origin, 1e-5));
    assert!(by_matrix.dir.abs_diff_eq(moved.dir, 1e-5));
    // Hits in the moved frame are the hits of the moved ray.
    let ball = Sphere::new(Point3::<Model>::new(5.0, 0.0, 0.0), 1.0);
    let world_ball = Sphere::new(pose * ball.center, 1.0);
    let t_model = ray.intersect_sphere(&ball).unwrap().t;
    let t_world = moved.intersect_sphere(&world_ball).unwrap().t;
    assert!((t_model - t_world).abs() < 1e-4);
    // A singular matrix has no image of the direction.
    let flat = Mat4::<Model, World>::scale(0.0, 1.0, 1.0);
    assert!((flat * ray).is_none());
}

#[test]
fn nearest_hit() {
    let ray = Ray::new(Point3::<World>::ORIGIN, D::Z);
    let spheres = [9.0, 3.0, -5.0, 6.0].map(|z| Sphere::new(Point3::new(0.0, 0.0, z), 1.0));
    let hits: Vec<Hit<World>> = spheres
        .iter()
        .filter_map(|s| ray.intersect_sphere(s))
        .collect();
    assert_eq!(hits.len(), 3);
    let nearest = Hit::nearest(hits.iter().copied()).unwrap();
    assert_eq!(nearest.t, 2.0);
    assert_eq!(hits[0].nearer(hits[1]), hits[1]);
    assert_eq!(hits[1].nearer(hits[0]), hits[1]);
    assert_eq!(Hit::<World>::nearest([]), None);
}

#[test]
fn centroid_of_points_and_colours() {
    let far = 1e6;
    let pts = [(0.0, 0.0), (2.0, 0.0), (2.0, 2.0), (0.0, 2.0)]
        .map(|(x, y)| Point3::<World>::new(far + x, y, 0.0));
    assert_eq!(centroid(pts), Some(Point3::new(far + 1.0, 1.0, 0.0)));
    assert_eq!(centroid(pts.iter().copied().take(1)), Some(pts[0]));
    let c = centroid([Color::<LinearRgb>::BLACK, Color::WHITE]).unwrap();
    assert_eq!(c, Color::splat(0.5));
}

#[test]
fn colour_constants_infer_their_space() {
    fn takes_rgba(c: Color<LinearRgba>) -> f32 {
        c.a()
    }
    let black: Color<LinearRgb> = Color::BLACK;
    let mut acc: Color<LinearRgb> = Color::WHITE;
    acc = acc * 0.5 + black;
    assert_eq!(acc, Color::splat(0.5));
    assert_eq!(takes_rgba(Color::WHITE), 1.0);
    assert_eq!(takes_rgba(Color::TRANSPARENT), 0.0);
    let clear: Color<Srgba8> = Color::TRANSPARENT;
    assert_eq!(clear.to_array(), [0; 4]);
    assert_eq!(Color::<Srgba8>::WHITE.to_array(), [255; 4]);
}
