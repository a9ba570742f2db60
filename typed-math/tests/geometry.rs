//! Rays, shapes and their intersections: known cases and properties.

use proptest::prelude::*;
use typed_math::{
    Aabb, AabbHit, Culling, Dir3, Hit, Plane, Point3, Ray, Sphere, Triangle, Vec3, World,
};

type P = Point3<World>;
type V = Vec3<World>;

const TOL: f32 = 1e-3;

fn p(x: f32, y: f32, z: f32) -> P {
    P::new(x, y, z)
}

fn dir(x: f32, y: f32, z: f32) -> Dir3<World> {
    Dir3::new(V::new(x, y, z)).unwrap()
}

fn unit_cube() -> Aabb<World> {
    Aabb::new(p(-1.0, -1.0, -1.0), p(1.0, 1.0, 1.0))
}

fn unit_triangle() -> Triangle<World> {
    Triangle::new(p(0.0, 0.0, 0.0), p(1.0, 0.0, 0.0), p(0.0, 1.0, 0.0))
}

/// Distance from `q` to the ray's supporting line.
fn distance_to_line(ray: &Ray<World>, q: P) -> f32 {
    (q - ray.origin).cross(ray.dir.to_vec()).length()
}

/// Checks what every hit must satisfy: `t ≥ 0`, the point at `t` on the ray
/// and a unit normal.
fn assert_on_ray(ray: &Ray<World>, hit: &Hit<World>) {
    assert!(hit.t >= 0.0, "negative t in {hit:?}");
    assert!(
        hit.point.distance(ray.at(hit.t)) <= TOL,
        "{hit:?} off {ray:?}"
    );
    assert!(distance_to_line(ray, hit.point) <= TOL * (1.0 + hit.t));
    assert!((hit.normal.to_vec().length() - 1.0).abs() <= 1e-5);
}

// ---------------------------------------------------------------- Ray

#[test]
fn ray_at_and_through() {
    let ray = Ray::through(p(1.0, 1.0, 1.0), p(1.0, 1.0, 5.0)).unwrap();
    assert_eq!(ray.dir, Dir3::Z);
    assert_eq!(ray.at(0.0), ray.origin);
    assert_eq!(ray.at(2.0), p(1.0, 1.0, 3.0));
    assert!(Ray::through(p(1.0, 1.0, 1.0), p(1.0, 1.0, 1.0)).is_none());
    assert!(Ray::through(p(f32::NAN, 0.0, 0.0), p(1.0, 0.0, 0.0)).is_none());
    assert!(Ray::through(p(0.0, 0.0, 0.0), p(f32::INFINITY, 0.0, 0.0)).is_none());
}

#[test]
fn debug_output_names_the_frame() {
    let ray = Ray::new(P::ORIGIN, Dir3::X);
    let s = format!("{ray:?}");
    assert!(s.starts_with("Ray {") && s.contains("World"), "{s}");
}

// ---------------------------------------------------------------- Plane

#[test]
fn plane_constructors_and_distance() {
    let a = Plane::from_point_normal(p(0.0, 2.0, 0.0), Dir3::Y);
    assert_eq!(a.offset, 2.0);
    assert_eq!(a.signed_distance(p(3.0, 5.0, 1.0)), 3.0);
    assert_eq!(a.signed_distance(p(3.0, -1.0, 1.0)), -3.0);
    assert_eq!(a.flip().signed_distance(p(3.0, 5.0, 1.0)), -3.0);
    let b = Plane::from_points(p(0.0, 2.0, 0.0), p(0.0, 2.0, 1.0), p(1.0, 2.0, 0.0)).unwrap();
    assert_eq!(b, a);
    // Clockwise order flips the normal.
    let c = Plane::from_points(p(0.0, 2.0, 0.0), p(1.0, 2.0, 0.0), p(0.0, 2.0, 1.0)).unwrap();
    assert_eq!(c.normal, Dir3::NEG_Y);
}

#[test]
fn plane_from_degenerate_points_is_none() {
    let o = P::ORIGIN;
    assert!(Plane::from_points(o, o, o).is_none());
    assert!(Plane::from_points(o, p(1.0, 1.0, 1.0), p(2.0, 2.0, 2.0)).is_none());
    assert!(Plane::from_points(o, p(1.0, 0.0, 0.0), p(f32::NAN, 1.0, 0.0)).is_none());
}

#[test]
fn ray_plane_known_hit_from_both_sides() {
    let plane = Plane::new(Dir3::Y, 1.0);
    let hit = Ray::new(p(2.0, 4.0, 0.0), Dir3::NEG_Y)
        .intersect_plane(&plane)
        .unwrap();
    assert_eq!(
        (hit.t, hit.point, hit.normal),
        (3.0, p(2.0, 1.0, 0.0), Dir3::Y)
    );
    let ray = Ray::new(p(2.0, -1.0, 0.0), Dir3::Y);
    let hit = ray.intersect_plane(&plane).unwrap();
    assert_eq!(
        (hit.t, hit.point, hit.normal),
        (2.0, p(2.0, 1.0, 0.0), Dir3::Y)
    );
    assert!(!hit.is_front_face(&ray));
}

#[test]
fn ray_plane_misses() {
    let plane = Plane::new(Dir3::Y, 1.0);
    // Pointing away.
    assert!(
        Ray::new(p(0.0, 4.0, 0.0), Dir3::Y)
            .intersect_plane(&plane)
            .is_none()
    );
    // Parallel above, and lying in the plane.
    assert!(
        Ray::new(p(0.0, 4.0, 0.0), Dir3::X)
            .intersect_plane(&plane)
            .is_none()
    );
    assert!(
        Ray::new(p(0.0, 1.0, 0.0), Dir3::X)
            .intersect_plane(&plane)
            .is_none()
    );
}

#[test]
fn ray_plane_origin_on_plane_hits_at_zero() {
    let plane = Plane::new(Dir3::Y, 1.0);
    let hit = Ray::new(p(0.0, 1.0, 0.0), dir(1.0, -1.0, 0.0))
        .intersect_plane(&plane)
        .unwrap();
    assert_eq!(hit.t, 0.0);
}

#[test]
fn ray_plane_nan() {
    let plane = Plane::new(Dir3::Y, 1.0);
    assert!(
        Ray::new(p(f32::NAN, 4.0, 0.0), Dir3::NEG_Y)
            .intersect_plane(&plane)
            .is_none()
    );
    assert!(
        Ray::new(p(0.0, 4.0, 0.0), Dir3::NEG_Y)
            .intersect_plane(&Plane::new(Dir3::Y, f32::NAN))
            .is_none()
    );
    // A NaN direction cannot be built: `Dir3` is unit length by construction.
    assert!(Dir3::<World>::from_glam(typed_math::glam::Vec3::NAN).is_none());
}

// ---------------------------------------------------------------- Sphere

#[test]
fn sphere_helpers() {
    let s = Sphere::new(p(1.0, 0.0, 0.0), 2.0);
    assert!(s.contains(p(3.0, 0.0, 0.0)));
    assert!(!s.contains(p(3.1, 0.0, 0.0)));
    assert_eq!(s.signed_distance(p(1.0, 0.0, 5.0)), 3.0);
    assert_eq!(s.aabb(), Aabb::new(p(-1.0, -2.0, -2.0), p(3.0, 2.0, 2.0)));
}

#[test]
fn ray_sphere_known_hit() {
    let s = Sphere::new(p(0.0, 0.0, -5.0), 1.0);
    let ray = Ray::new(P::ORIGIN, Dir3::NEG_Z);
    let hit = ray.intersect_sphere(&s).unwrap();
    assert_eq!(
        (hit.t, hit.point, hit.normal),
        (4.0, p(0.0, 0.0, -4.0), Dir3::Z)
    );
    assert!(hit.is_front_face(&ray));
}

#[test]
fn ray_sphere_miss_and_behind() {
    let s = Sphere::new(p(0.0, 0.0, -5.0), 1.0);
    assert!(
        Ray::new(p(0.0, 1.5, 0.0), Dir3::NEG_Z)
            .intersect_sphere(&s)
            .is_none()
    );
    assert!(Ray::new(P::ORIGIN, Dir3::Z).intersect_sphere(&s).is_none());
    assert!(Ray::new(P::ORIGIN, Dir3::X).intersect_sphere(&s).is_none());
}

#[test]
fn ray_sphere_grazing() {
    let s = Sphere::new(P::ORIGIN, 1.0);
    let hit = Ray::new(p(-5.0, 1.0, 0.0), Dir3::X)
        .intersect_sphere(&s)
        .unwrap();
    assert_eq!(hit.point, p(0.0, 1.0, 0.0));
    assert_eq!(hit.normal, Dir3::Y);
    assert!(
        Ray::new(p(-5.0, 1.0001, 0.0), Dir3::X)
            .intersect_sphere(&s)
            .is_none()
    );
}

#[test]
fn ray_sphere_from_inside_hits_the_exit() {
    let s = Sphere::new(P::ORIGIN, 2.0);
    let ray = Ray::new(p(1.0, 0.0, 0.0), Dir3::NEG_X);
    let hit = ray.intersect_sphere(&s).unwrap();
    assert_eq!(
        (hit.t, hit.point, hit.normal),
        (3.0, p(-2.0, 0.0, 0.0), Dir3::NEG_X)
    );
    assert!(!hit.is_front_face(&ray));
    // Origin on the surface, moving in.
    let hit = Ray::new(p(2.0, 0.0, 0.0), Dir3::NEG_X)
        .intersect_sphere(&s)
        .unwrap();
    assert!(hit.t == 0.0 || (hit.t - 4.0).abs() < TOL);
}

#[test]
fn ray_sphere_far_away_keeps_precision() {
    let s = Sphere::new(p(0.0, 0.0, -1.0e4), 1.0);
    let hit = Ray::new(P::ORIGIN, Dir3::NEG_Z)
        .intersect_sphere(&s)
        .unwrap();
    assert!((hit.t - 9999.0).abs() <= 1e-2, "{hit:?}");
}

#[test]
fn ray_sphere_degenerate_and_nan() {
    let ray = Ray::new(p(0.0, 0.0, 5.0), Dir3::NEG_Z);
    for r in [0.0, -1.0, f32::NAN, f32::INFINITY] {
        assert!(
            ray.intersect_sphere(&Sphere::new(P::ORIGIN, r)).is_none(),
            "r = {r}"
        );
    }
    let unit = Sphere::new(P::ORIGIN, 1.0);
    assert!(
        ray.intersect_sphere(&Sphere::new(p(f32::NAN, 0.0, 0.0), 1.0))
            .is_none()
    );
    assert!(
        Ray::new(p(0.0, f32::NAN, 5.0), Dir3::NEG_Z)
            .intersect_sphere(&unit)
            .is_none()
    );
}

// ---------------------------------------------------------------- Aabb

#[test]
fn aabb_construction_and_queries() {
    let b = Aabb::new(p(1.0, 2.0, 3.0), p(-1.0, 0.0, 5.0));
    assert_eq!((b.min, b.max), (p(-1.0, 0.0, 3.0), p(1.0, 2.0, 5.0)));
    assert_eq!(b.center(), Some(p(0.0, 1.0, 4.0)));
    assert_eq!(b.extents(), V::new(2.0, 2.0, 2.0));
    assert_eq!(b.half_extents(), V::new(1.0, 1.0, 1.0));
    assert!(b.contains(p(1.0, 2.0, 5.0)), "corners are inside");
    assert!(!b.contains(p(1.0, 2.0, 5.01)));
    assert!(!b.contains(p(f32::NAN, 1.0, 4.0)));
    let collected: Aabb<World> = [p(1.0, 2.0, 3.0), p(-1.0, 0.0, 5.0)].into_iter().collect();
    assert_eq!(collected, b);
}

#[test]
fn aabb_empty_handling() {
    let e = Aabb::<World>::EMPTY;
    assert!(e.is_empty());
    assert!(Aabb::<World>::from_points([]).is_empty());
    assert_eq!(e.center(), None);
    assert_eq!(e.extents(), V::ZERO);
    assert!(!e.contains(P::ORIGIN));
    let b = unit_cube();
    assert_eq!(e.union(&b), b);
    assert_eq!(b.union(&e), b);
    assert_eq!(e.union(&e), e);
    // A single point is a valid, zero-size box.
    let pt = Aabb::from_points([p(1.0, 2.0, 3.0)]);
    assert!(!pt.is_empty() && pt.contains(p(1.0, 2.0, 3.0)));
    assert_eq!(pt.extents(), V::ZERO);
    // Inverted boxes and NaN corners are empty.
    assert!(
        Aabb {
            min: p(1.0, 0.0, 0.0),
            max: p(0.0, 1.0, 1.0)
        }
        .is_empty()
    );
    assert!(
        Aabb {
            min: p(f32::NAN, 0.0, 0.0),
            max: p(1.0, 1.0, 1.0)
        }
        .is_empty()
    );
    // NaN points are ignored when bounding.
    let b = Aabb::from_points([p(0.0, 0.0, 0.0), p(f32::NAN, 5.0, 5.0), p(1.0, 1.0, 1.0)]);
    assert!(!b.is_empty() && b.min.is_finite() && b.max.is_finite());
}

#[test]
fn ray_aabb_known_hit_and_normals() {
    let cube = unit_cube();
    let cases = [
        (p(-5.0, 0.0, 0.0), Dir3::X, Dir3::NEG_X),
        (p(5.0, 0.0, 0.0), Dir3::NEG_X, Dir3::X),
        (p(0.0, -5.0, 0.0), Dir3::Y, Dir3::NEG_Y),
        (p(0.0, 5.0, 0.0), Dir3::NEG_Y, Dir3::Y),
        (p(0.0, 0.0, -5.0), Dir3::Z, Dir3::NEG_Z),
        (p(0.0, 0.0, 5.0), Dir3::NEG_Z, Dir3::Z),
    ];
    for (origin, d, normal) in cases {
        let AabbHit {
            t_enter,
            t_exit,
            hit,
        } = Ray::new(origin, d).intersect_aabb(&cube).unwrap();
        assert_eq!((t_enter, t_exit), (4.0, 6.0));
        assert_eq!((hit.t, hit.normal), (4.0, normal));
        assert_eq!(hit.point, origin + d * 4.0);
    }
    // Diagonal ray through the corner region.
    let ray = Ray::new(p(-3.0, -3.0, -3.0), dir(1.0, 1.0, 1.0));
    let span = ray.intersect_aabb(&cube).unwrap();
    assert!((span.t_enter - 2.0 * 3f32.sqrt()).abs() < TOL);
    assert!((span.t_exit - 4.0 * 3f32.sqrt()).abs() < TOL);
}

#[test]
fn ray_aabb_misses_and_behind() {
    let cube = unit_cube();
    assert!(
        Ray::new(p(-5.0, 2.0, 0.0), Dir3::X)
            .intersect_aabb(&cube)
            .is_none()
    );
    assert!(
        Ray::new(p(-5.0, 0.0, 0.0), Dir3::NEG_X)
            .intersect_aabb(&cube)
            .is_none()
    );
    assert!(
        Ray::new(p(-5.0, 0.0, 0.0), dir(1.0, 1.0, 0.0))
            .intersect_aabb(&cube)
            .is_none()
    );
    assert!(
        Ray::new(P::ORIGIN, Dir3::X)
            .intersect_aabb(&Aabb::EMPTY)
            .is_none()
    );
}

#[test]
fn ray_aabb_axis_parallel_on_faces_and_edges() {
    let cube = unit_cube();
    // Sliding along a face, and along an edge: touching counts.
    let face = Ray::new(p(-5.0, 1.0, 0.0), Dir3::X)
        .intersect_aabb(&cube)
        .unwrap();
    assert_eq!((face.t_enter, face.t_exit), (4.0, 6.0));
    let edge = Ray::new(p(-5.0, 1.0, -1.0), Dir3::X)
        .intersect_aabb(&cube)
        .unwrap();
    assert_eq!(edge.hit.point, p(-1.0, 1.0, -1.0));
    // Just outside the face is a miss.
    assert!(
        Ray::new(p(-5.0, 1.0001, 0.0), Dir3::X)
            .intersect_aabb(&cube)
            .is_none()
    );
}

#[test]
fn ray_aabb_subnormal_direction_component_is_parallel() {
    // 1 / 1e-40 overflows to infinity; on the slab boundary that would be
    // 0 · ∞ = NaN without special handling.
    let d = Dir3::new(V::new(1.0, 1e-40, 0.0)).unwrap();
    assert!(
        d.y() > 0.0 && d.y() < f32::MIN_POSITIVE,
        "subnormal survives normalization"
    );
    let span = Ray::new(p(-5.0, 1.0, 0.0), d)
        .intersect_aabb(&unit_cube())
        .unwrap();
    assert_eq!((span.t_enter, span.t_exit), (4.0, 6.0));
    assert!(
        Ray::new(p(-5.0, 1.5, 0.0), d)
            .intersect_aabb(&unit_cube())
            .is_none()
    );
}

#[test]
fn ray_aabb_origin_inside_and_on_boundary() {
    let cube = unit_cube();
    let span = Ray::new(P::ORIGIN, Dir3::Z).intersect_aabb(&cube).unwrap();
    assert_eq!((span.t_enter, span.t_exit), (-1.0, 1.0));
    assert_eq!((span.hit.t, span.hit.normal), (1.0, Dir3::Z));
    // On the entry face: t = 0.
    let span = Ray::new(p(-1.0, 0.0, 0.0), Dir3::X)
        .intersect_aabb(&cube)
        .unwrap();
    assert_eq!(span.hit.t, 0.0);
    assert_eq!(span.hit.normal, Dir3::NEG_X);
    // On the exit face leaving: the box is touched at t = 0.
    let span = Ray::new(p(1.0, 0.0, 0.0), Dir3::X)
        .intersect_aabb(&cube)
        .unwrap();
    assert_eq!((span.hit.t, span.hit.normal), (0.0, Dir3::X));
}

#[test]
fn ray_aabb_flat_and_unbounded_boxes() {
    let flat = Aabb::new(p(-1.0, 0.0, -1.0), p(1.0, 0.0, 1.0));
    let span = Ray::new(p(0.0, 3.0, 0.0), Dir3::NEG_Y)
        .intersect_aabb(&flat)
        .unwrap();
    assert_eq!(
        (span.t_enter, span.t_exit, span.hit.normal),
        (3.0, 3.0, Dir3::Y)
    );
    let half_space = Aabb::new(
        p(f32::NEG_INFINITY, f32::NEG_INFINITY, 0.0),
        p(f32::INFINITY, f32::INFINITY, f32::INFINITY),
    );
    let span = Ray::new(p(0.0, 0.0, -2.0), dir(0.0, 1.0, 1.0))
        .intersect_aabb(&half_space)
        .unwrap();
    assert!((span.hit.t - 2.0 * 2f32.sqrt()).abs() < TOL);
    assert_eq!(span.t_exit, f32::INFINITY);
    // Starting inside an unbounded box, the exit is at infinity: no hit.
    assert!(
        Ray::new(p(0.0, 0.0, 1.0), Dir3::Z)
            .intersect_aabb(&half_space)
            .is_none()
    );
}

#[test]
fn ray_aabb_nan() {
    let cube = unit_cube();
    assert!(
        Ray::new(p(f32::NAN, 0.0, 0.0), Dir3::X)
            .intersect_aabb(&cube)
            .is_none()
    );
    assert!(Dir3::<World>::from_glam(typed_math::glam::Vec3::ZERO).is_none());
    let nan_box = Aabb {
        min: p(-1.0, -1.0, -1.0),
        max: p(1.0, f32::NAN, 1.0),
    };
    assert!(
        Ray::new(p(-5.0, 0.0, 0.0), Dir3::X)
            .intersect_aabb(&nan_box)
            .is_none()
    );
}

// ---------------------------------------------------------------- Triangle

#[test]
fn triangle_helpers() {
    let t = Triangle::new(p(0.0, 0.0, 0.0), p(4.0, 0.0, 0.0), p(0.0, 0.0, -2.0));
    assert_eq!(t.normal(), Some(Dir3::Y));
    assert_eq!(t.area(), 4.0);
    assert!(
        t.centroid()
            .abs_diff_eq(p(4.0 / 3.0, 0.0, -2.0 / 3.0), 1e-6)
    );
    assert_eq!(t.plane().unwrap(), Plane::new(Dir3::Y, 0.0));
    assert_eq!(t.aabb(), Aabb::new(p(0.0, 0.0, -2.0), p(4.0, 0.0, 0.0)));
    assert_eq!(t.barycentric(p(0.0, 0.0, 0.0)), Some((0.0, 0.0)));
    assert_eq!(t.barycentric(p(4.0, 0.0, 0.0)), Some((1.0, 0.0)));
    assert_eq!(
        t.barycentric(p(0.0, 7.0, -2.0)),
        Some((0.0, 1.0)),
        "projected onto the plane"
    );
    let (u, v) = t.barycentric(p(4.0, 0.0, -2.0)).unwrap();
    assert!(u + v > 1.0, "outside points have weights outside [0, 1]");
}

#[test]
fn degenerate_triangles() {
    let collinear = Triangle::new(p(0.0, 0.0, 0.0), p(1.0, 1.0, 1.0), p(3.0, 3.0, 3.0));
    let point = Triangle::new(p(1.0, 1.0, 1.0), p(1.0, 1.0, 1.0), p(1.0, 1.0, 1.0));
    let sliver = Triangle::new(p(0.0, 0.0, 0.0), p(1.0, 0.0, 0.0), p(2.0, 1e-9, 0.0));
    let nan = Triangle::new(p(0.0, 0.0, 0.0), p(1.0, 0.0, 0.0), p(0.0, f32::NAN, 0.0));
    let ray = Ray::new(p(0.5, 0.5, 5.0), Dir3::NEG_Z);
    for t in [collinear, point, sliver, nan] {
        assert!(t.normal().is_none(), "{t:?}");
        assert!(t.plane().is_none());
        assert!(t.barycentric(P::ORIGIN).is_none());
        assert!(ray.intersect_triangle(&t, Culling::DoubleSided).is_none());
    }
    assert_eq!(point.area(), 0.0);
}

#[test]
fn ray_triangle_known_hit() {
    let tri = unit_triangle();
    let ray = Ray::new(p(0.2, 0.3, 2.0), Dir3::NEG_Z);
    let th = ray.intersect_triangle(&tri, Culling::BackFaces).unwrap();
    assert!((th.hit.t - 2.0).abs() < 1e-6);
    assert!(th.hit.point.abs_diff_eq(p(0.2, 0.3, 0.0), 1e-6));
    assert_eq!(th.hit.normal, Dir3::Z);
    assert!((th.u - 0.2).abs() < 1e-6 && (th.v - 0.3).abs() < 1e-6);
    assert!(th.hit.is_front_face(&ray));
}

#[test]
fn ray_triangle_backface_culling() {
    let tri = unit_triangle();
    let below = Ray::new(p(0.2, 0.3, -2.0), Dir3::Z);
    assert!(below.intersect_triangle(&tri, Culling::BackFaces).is_none());
    let th = below
        .intersect_triangle(&tri, Culling::DoubleSided)
        .unwrap();
    assert_eq!(th.hit.normal, Dir3::Z);
    assert!(!th.hit.is_front_face(&below));
}

#[test]
fn ray_triangle_edges_vertices_and_misses() {
    let tri = unit_triangle();
    let down = |x, y| Ray::new(p(x, y, 1.0), Dir3::NEG_Z);
    for (x, y) in [
        (0.0, 0.0),
        (1.0, 0.0),
        (0.0, 1.0),
        (0.5, 0.0),
        (0.5, 0.5),
        (0.0, 0.5),
    ] {
        assert!(
            down(x, y)
                .intersect_triangle(&tri, Culling::BackFaces)
                .is_some(),
            "({x}, {y})"
        );
    }
    for (x, y) in [(-0.01, 0.5), (0.5, -0.01), (0.51, 0.51), (2.0, 2.0)] {
        assert!(
            down(x, y)
                .intersect_triangle(&tri, Culling::DoubleSided)
                .is_none(),
            "({x}, {y})"
        );
    }
    // Behind the origin.
    let up = Ray::new(p(0.2, 0.2, 1.0), Dir3::Z);
    assert!(up.intersect_triangle(&tri, Culling::DoubleSided).is_none());
}

#[test]
fn ray_triangle_parallel_and_grazing() {
    let tri = unit_triangle();
    // In the triangle's plane, crossing it: parallel, no hit.
    let in_plane = Ray::new(p(-1.0, 0.2, 0.0), Dir3::X);
    assert!(
        in_plane
            .intersect_triangle(&tri, Culling::DoubleSided)
            .is_none()
    );
    // Parallel above.
    let above = Ray::new(p(-1.0, 0.2, 0.5), Dir3::X);
    assert!(
        above
            .intersect_triangle(&tri, Culling::DoubleSided)
            .is_none()
    );
    // Steeply grazing the hypotenuse still hits.
    let graze = Ray::new(p(0.5, 0.5, 1.0), dir(0.0, 0.0, -1.0));
    let th = graze.intersect_triangle(&tri, Culling::BackFaces).unwrap();
    assert!((th.u + th.v - 1.0).abs() < 1e-6);
}

#[test]
fn ray_triangle_nan() {
    let tri = unit_triangle();
    let nan_origin = Ray::new(p(f32::NAN, 0.2, 1.0), Dir3::NEG_Z);
    assert!(
        nan_origin
            .intersect_triangle(&tri, Culling::DoubleSided)
            .is_none()
    );
    let inf_origin = Ray::new(p(0.2, 0.2, f32::INFINITY), Dir3::NEG_Z);
    assert!(
        inf_origin
            .intersect_triangle(&tri, Culling::DoubleSided)
            .is_none()
    );
}

// ---------------------------------------------------------------- properties

fn coord() -> impl Strategy<Value = f32> {
    -10.0f32..10.0
}

fn point() -> impl Strategy<Value = P> {
    (coord(), coord(), coord()).prop_map(|(x, y, z)| p(x, y, z))
}

fn direction() -> impl Strategy<Value = Dir3<World>> {
    (-1.0f32..1.0, -1.0f32..1.0, -1.0f32..1.0)
        .prop_filter("long enough to normalize", |&(x, y, z)| {
            x * x + y * y + z * z > 0.01
        })
        .prop_map(|(x, y, z)| dir(x, y, z))
}

fn vector() -> impl Strategy<Value = V> {
    (coord(), coord(), coord()).prop_map(|(x, y, z)| V::new(x, y, z))
}

/// A signed distance off a plane, at least 0.5 either way.
fn height() -> impl Strategy<Value = f32> {
    prop_oneof![0.5f32..10.0, -10.0f32..-0.5]
}

/// The part of `v` perpendicular to `n`.
fn along_plane(v: V, n: Dir3<World>) -> V {
    v - n * n.to_vec().dot(v)
}

fn ray() -> impl Strategy<Value = Ray<World>> {
    (point(), direction()).prop_map(|(o, d)| Ray::new(o, d))
}

fn aabb() -> impl Strategy<Value = Aabb<World>> {
    (point(), (0.1f32..5.0, 0.1f32..5.0, 0.1f32..5.0))
        .prop_map(|(lo, (x, y, z))| Aabb::new(lo, lo + V::new(x, y, z)))
}

fn triangle() -> impl Strategy<Value = Triangle<World>> {
    (point(), point(), point())
        .prop_map(|(a, b, c)| Triangle::new(a, b, c))
        .prop_filter("well-shaped", |t| {
            let [a, b, c] = t.vertices;
            let (e1, e2) = (b - a, c - a);
            t.area() > 0.5 && e1.cross(e2).length() > 0.05 * e1.length() * e2.length()
        })
}

/// Barycentric coordinates `(u, v)` strictly inside the unit triangle.
fn uv() -> impl Strategy<Value = (f32, f32)> {
    (0.01f32..0.98, 0.01f32..0.98).prop_map(|(u, v)| {
        if u + v < 0.99 {
            (u, v)
        } else {
            (0.99 - v, 0.99 - u)
        }
    })
}

proptest! {
    #[test]
    fn plane_hits_lie_on_ray_and_plane(o in point(), n in direction(), ray in ray()) {
        let plane = Plane::from_point_normal(o, n);
        prop_assert!(plane.signed_distance(o).abs() < TOL);
        if let Some(hit) = ray.intersect_plane(&plane) {
            assert_on_ray(&ray, &hit);
            let tol = TOL * (1.0 + hit.t);
            prop_assert!(plane.signed_distance(hit.point).abs() < tol);
            prop_assert_eq!(hit.normal, n);
        } else {
            // A miss means the ray is parallel or points away.
            let towards = -plane.signed_distance(ray.origin) * plane.normal.dot(ray.dir);
            prop_assert!(towards <= 0.0);
        }
    }

    #[test]
    fn rays_aimed_at_a_plane_point_hit_it(o in point(), n in direction(), h in height(), lateral in vector()) {
        let plane = Plane::from_point_normal(o, n);
        let ray = Ray::through(o + n * h + along_plane(lateral, n), o).unwrap();
        let hit = ray.intersect_plane(&plane).unwrap();
        prop_assert!(hit.point.distance(o) < TOL * (1.0 + hit.t));
    }

    #[test]
    fn sphere_hits_lie_on_ray_and_surface(c in point(), r in 0.1f32..5.0, ray in ray()) {
        let s = Sphere::new(c, r);
        match ray.intersect_sphere(&s) {
            Some(hit) => {
                assert_on_ray(&ray, &hit);
                prop_assert!((hit.point.distance(c) - r).abs() < TOL);
                prop_assert!(hit.normal.to_vec().abs_diff_eq((hit.point - c) / r, TOL));
                // The nearest hit: from outside, nothing before it is inside.
                if !s.contains(ray.origin) {
                    prop_assert!(s.signed_distance(ray.at(hit.t * 0.5)) > -TOL);
                    prop_assert!(hit.is_front_face(&ray) || hit.normal.dot(ray.dir).abs() < 1e-2);
                } else {
                    prop_assert!(hit.normal.dot(ray.dir) >= -1e-3);
                }
            }
            None => {
                // Closest approach at t ≥ 0 stays outside the sphere.
                let t = (c - ray.origin).dot(ray.dir.to_vec()).max(0.0);
                prop_assert!(ray.at(t).distance(c) > r - TOL);
            }
        }
    }

    #[test]
    fn rays_aimed_into_a_sphere_hit_it(c in point(), r in 0.5f32..5.0, from in point(), off in direction(), k in 0.0f32..0.9) {
        let target = c + off * (k * r);
        let ray = Ray::through(from, target);
        prop_assume!(ray.is_some());
        prop_assert!(ray.unwrap().intersect_sphere(&Sphere::new(c, r)).is_some());
    }

    #[test]
    fn aabb_hits_lie_on_ray_and_box_face(b in aabb(), ray in ray()) {
        match ray.intersect_aabb(&b) {
            Some(AabbHit { t_enter, t_exit, hit }) => {
                assert_on_ray(&ray, &hit);
                prop_assert!(t_enter <= t_exit && t_exit >= 0.0);
                prop_assert!(hit.t == t_enter || hit.t == t_exit);
                let inflated = Aabb::new(b.min - V::new(TOL, TOL, TOL), b.max + V::new(TOL, TOL, TOL));
                prop_assert!(inflated.contains(hit.point));
                // The point is on the face the normal names.
                let n = hit.normal.to_glam();
                let axis = n.abs().max_position();
                let face = if n[axis] > 0.0 { b.max.to_glam()[axis] } else { b.min.to_glam()[axis] };
                prop_assert!((hit.point.to_glam()[axis] - face).abs() < TOL);
                // Inside the interval the ray is inside the box.
                let mid = ray.at(0.5 * (t_enter.max(0.0) + t_exit));
                prop_assert!(inflated.contains(mid));
            }
            None => {
                for i in 0..=200 {
                    let q = ray.at(i as f32 * 0.2);
                    let shrunk = Aabb::new(b.min + V::new(TOL, TOL, TOL), b.max - V::new(TOL, TOL, TOL));
                    prop_assert!(!shrunk.contains(q), "missed box contains {:?}", q);
                }
            }
        }
    }

    #[test]
    fn rays_aimed_into_a_box_hit_it(b in aabb(), from in point(), w in (0.0f32..1.0, 0.0f32..1.0, 0.0f32..1.0)) {
        let target = b.min + b.extents().mul_elements(V::new(w.0, w.1, w.2));
        let ray = Ray::through(from, target);
        prop_assume!(ray.is_some());
        let span = ray.unwrap().intersect_aabb(&b);
        prop_assert!(span.is_some());
        let t_target = from.distance(target);
        let span = span.unwrap();
        prop_assert!(span.t_enter <= t_target + TOL && t_target <= span.t_exit + TOL);
    }

    #[test]
    fn axis_parallel_rays_never_panic_or_nan(b in aabb(), o in point(), axis in 0usize..6) {
        let d = [Dir3::X, Dir3::NEG_X, Dir3::Y, Dir3::NEG_Y, Dir3::Z, Dir3::NEG_Z][axis];
        // Put the origin exactly on a slab boundary sometimes.
        let o = if axis % 2 == 0 { P::new(o.x(), b.min.y(), o.z()) } else { o };
        let ray = Ray::new(o, d);
        if let Some(span) = ray.intersect_aabb(&b) {
            prop_assert!(span.hit.point.is_finite() && span.t_enter.is_finite() && span.t_exit.is_finite());
        }
    }

    #[test]
    fn aabb_from_points_contains_them(pts in prop::collection::vec(point(), 0..20), q in point()) {
        let b = Aabb::from_points(pts.iter().copied());
        prop_assert_eq!(b.is_empty(), pts.is_empty());
        for &x in &pts {
            prop_assert!(b.contains(x));
        }
        let grown = b.union(&Aabb::from_points([q]));
        prop_assert!(grown.contains(q));
        for &x in &pts {
            prop_assert!(grown.contains(x));
        }
        if let Some(c) = b.center() {
            prop_assert!(b.contains(c));
        }
    }

    #[test]
    fn triangle_hits_reconstruct_from_barycentrics(tri in triangle(), (u, v) in uv(), h in height(), lateral in vector()) {
        let target = tri.point_at(u, v);
        let n = tri.normal().unwrap();
        // Start off the triangle's plane, so the ray is never parallel to it.
        let ray = Ray::through(target + n * h + along_plane(lateral, n), target).unwrap();
        let th = ray.intersect_triangle(&tri, Culling::DoubleSided);
        prop_assert!(th.is_some(), "{:?} missed {:?}", ray, tri);
        let th = th.unwrap();
        assert_on_ray(&ray, &th.hit);
        prop_assert!((th.u - u).abs() < 1e-2 && (th.v - v).abs() < 1e-2);
        prop_assert!(th.u >= 0.0 && th.v >= 0.0 && th.u + th.v <= 1.0);
        prop_assert!(tri.point_at(th.u, th.v).distance(th.hit.point) < TOL * 10.0);
        prop_assert!(tri.plane().unwrap().signed_distance(th.hit.point).abs() < TOL * 10.0);
        prop_assert_eq!(th.hit.normal, n);
        let (bu, bv) = tri.barycentric(th.hit.point).unwrap();
        prop_assert!((bu - th.u).abs() < 1e-2 && (bv - th.v).abs() < 1e-2);
        // Culling keeps exactly the front faces.
        let culled = ray.intersect_triangle(&tri, Culling::BackFaces);
        prop_assert_eq!(culled.is_some(), th.hit.is_front_face(&ray));
    }

    #[test]
    fn triangle_hits_lie_on_the_triangle(tri in triangle(), ray in ray()) {
        if let Some(th) = ray.intersect_triangle(&tri, Culling::DoubleSided) {
            assert_on_ray(&ray, &th.hit);
            prop_assert!(th.u >= 0.0 && th.v >= 0.0 && th.u + th.v <= 1.0);
            prop_assert!(tri.point_at(th.u, th.v).distance(th.hit.point) < TOL * (1.0 + th.hit.t));
        }
    }

    #[test]
    fn barycentric_reconstructs_the_projection(tri in triangle(), q in point()) {
        let (u, v) = tri.barycentric(q).unwrap();
        let projected = tri.plane().unwrap().project(q);
        prop_assert!(tri.point_at(u, v).distance(projected) < TOL * 10.0);
        if u >= 0.0 && v >= 0.0 && u + v <= 1.0 {
            let b = tri.aabb();
            let slack = V::new(TOL, TOL, TOL);
            prop_assert!(Aabb::new(b.min - slack, b.max + slack).contains(projected));
        }
    }

    #[test]
    fn nan_rays_never_hit(o in point(), d in direction(), which in 0usize..3) {
        let mut c = o.to_glam().to_array();
        c[which] = f32::NAN;
        let ray = Ray::new(P::from_glam(typed_math::glam::Vec3::from_array(c)), d);
        prop_assert!(ray.intersect_plane(&Plane::new(d, 0.0)).is_none());
        prop_assert!(ray.intersect_sphere(&Sphere::new(P::ORIGIN, 100.0)).is_none());
        prop_assert!(ray.intersect_aabb(&Aabb::new(p(-100.0, -100.0, -100.0), p(100.0, 100.0, 100.0))).is_none());
        prop_assert!(ray.intersect_triangle(&unit_triangle(), Culling::DoubleSided).is_none());
    }
}
