//! Curves over affine spaces: interpolation, tangents and continuity.

use proptest::prelude::*;
use typed_math::{
    BSpline, CatmullRom, CatmullRomSpline, CubicBezier, Curve, Hermite, Point2, Point3, Screen,
    Vec2, Vec3, World, affine_combination,
};

type P = Point3<World>;
type V = Vec3<World>;

fn p(x: f32, y: f32, z: f32) -> P {
    P::new(x, y, z)
}

fn close(a: P, b: P, tol: f32) -> bool {
    a.distance(b) <= tol
}

fn close_v(a: V, b: V, tol: f32) -> bool {
    (a - b).length() <= tol * (1.0 + a.length().max(b.length()))
}

/// Central finite difference of `c` at `t`.
fn finite_difference<C: Curve<P>>(c: &C, t: f32) -> V {
    let h = 1e-2;
    (c.eval(t + h) - c.eval(t - h)) / (2.0 * h)
}

/// `tangent` agrees with the numerical derivative across the segment.
fn assert_tangent_is_derivative<C: Curve<P>>(c: &C) {
    for i in 1..10 {
        let t = i as f32 / 10.0;
        let (exact, numeric) = (c.tangent(t), finite_difference(c, t));
        assert!(
            close_v(exact, numeric, 1e-2),
            "t = {t}: {exact:?} vs {numeric:?}"
        );
    }
}

// ---------------------------------------------------------------- unit tests

#[test]
fn bezier_known_values() {
    let c = CubicBezier::new(
        p(0.0, 0.0, 0.0),
        p(0.0, 3.0, 0.0),
        p(3.0, 3.0, 0.0),
        p(3.0, 0.0, 0.0),
    );
    assert_eq!(c.eval(0.0), c.points[0]);
    assert_eq!(c.eval(1.0), c.points[3]);
    assert_eq!(c.eval(0.5), p(1.5, 2.25, 0.0));
    assert_eq!(c.tangent(0.0), V::new(0.0, 9.0, 0.0));
    assert_eq!(c.tangent(1.0), V::new(0.0, -9.0, 0.0));
    assert_eq!(c.tangent(0.5), V::new(4.5, 0.0, 0.0));
    assert_tangent_is_derivative(&c);
}

#[test]
fn bezier_matches_bernstein_form() {
    let c = CubicBezier::new(
        p(1.0, 0.0, 2.0),
        p(-2.0, 5.0, 0.0),
        p(4.0, 1.0, -3.0),
        p(0.0, 2.0, 1.0),
    );
    for i in 0..=10 {
        let t = i as f32 / 10.0;
        let s = 1.0 - t;
        let w = [s * s * s, 3.0 * s * s * t, 3.0 * s * t * t, t * t * t];
        let bernstein = affine_combination(&c.points, &w).unwrap();
        assert!(close(c.eval(t), bernstein, 1e-5), "t = {t}");
    }
}

#[test]
fn bezier_split_reproduces_both_halves() {
    let c = CubicBezier::new(
        p(0.0, 0.0, 0.0),
        p(1.0, 4.0, 0.0),
        p(3.0, -2.0, 1.0),
        p(4.0, 0.0, 2.0),
    );
    let (l, r) = c.split(0.3);
    for i in 0..=10 {
        let t = i as f32 / 10.0;
        assert!(close(l.eval(t), c.eval(0.3 * t), 1e-5));
        assert!(close(r.eval(t), c.eval(0.3 + 0.7 * t), 1e-5));
    }
}

#[test]
fn curves_work_on_points_2d_and_vectors() {
    let p2 = |x, y| Point2::<Screen>::new(x, y);
    let c = CubicBezier::new(p2(0.0, 0.0), p2(0.0, 1.0), p2(1.0, 1.0), p2(1.0, 0.0));
    assert_eq!(c.eval(0.5), p2(0.5, 0.75));
    assert_eq!(c.tangent(0.0), Vec2::new(0.0, 3.0));
    // Vectors (and any linear type, such as a linear-light colour) are
    // affine over themselves.
    let h = Hermite::new(V::ZERO, V::X, V::Y, V::X);
    assert_eq!(h.eval(0.0), V::ZERO);
    assert_eq!(h.eval(1.0), V::Y);
    assert_eq!(h.tangent(1.0), V::X);
    let b = BSpline::new(V::X, V::X, V::X, V::X);
    assert!(b.eval(0.37).abs_diff_eq(V::X, 1e-6));
    assert!(b.tangent(0.37).abs_diff_eq(V::ZERO, 1e-6));
}

#[test]
fn hermite_known_values_and_bezier_form() {
    let h = Hermite::new(
        p(0.0, 0.0, 0.0),
        V::new(3.0, 0.0, 0.0),
        p(2.0, 2.0, 0.0),
        V::new(0.0, 3.0, 0.0),
    );
    assert_eq!(h.eval(0.0), h.p0);
    assert_eq!(h.eval(1.0), h.p1);
    assert_eq!(h.tangent(0.0), h.m0);
    assert_eq!(h.tangent(1.0), h.m1);
    assert_tangent_is_derivative(&h);
    let b = h.to_bezier();
    for i in 0..=10 {
        let t = i as f32 / 10.0;
        assert!(close(b.eval(t), h.eval(t), 1e-5));
        assert!(close_v(b.tangent(t), h.tangent(t), 1e-5));
    }
}

#[test]
fn hermite_with_zero_tangents_is_smoothstep() {
    let h = Hermite::new(p(0.0, 0.0, 0.0), V::ZERO, p(1.0, 0.0, 0.0), V::ZERO);
    for i in 0..=10 {
        let t = i as f32 / 10.0;
        let smooth = t * t * (3.0 - 2.0 * t);
        assert!((h.eval(t).x() - smooth).abs() < 1e-6);
    }
}

#[test]
fn catmull_rom_known_values() {
    let c = CatmullRom::new(
        p(0.0, 0.0, 0.0),
        p(1.0, 1.0, 0.0),
        p(2.0, 1.0, 0.0),
        p(3.0, 0.0, 0.0),
    );
    assert_eq!(c.eval(0.0), c.points[1]);
    assert_eq!(c.eval(1.0), c.points[2]);
    assert_eq!(c.tangent(0.0), V::new(1.0, 0.5, 0.0));
    assert_eq!(c.tangent(1.0), V::new(1.0, -0.5, 0.0));
    assert_tangent_is_derivative(&c);
    // Collinear, evenly spaced points give uniform motion.
    let line = CatmullRom::new(
        p(0.0, 0.0, 0.0),
        p(1.0, 0.0, 0.0),
        p(2.0, 0.0, 0.0),
        p(3.0, 0.0, 0.0),
    );
    assert!(close(line.eval(0.25), p(1.25, 0.0, 0.0), 1e-6));
}

#[test]
fn catmull_rom_spline_through_slice() {
    let pts = [
        p(0.0, 0.0, 0.0),
        p(1.0, 2.0, 0.0),
        p(3.0, 2.0, 1.0),
        p(4.0, 0.0, 1.0),
        p(6.0, 1.0, 0.0),
    ];
    let s = CatmullRomSpline::new(&pts).unwrap();
    assert_eq!(s.segment_count(), 4);
    assert_eq!(s.points(), &pts);
    for (i, &q) in pts.iter().enumerate() {
        assert!(close(s.eval(i as f32).unwrap(), q, 1e-5), "knot {i}");
    }
    // Clamped outside [0, n - 1].
    assert_eq!(s.eval(-3.0), Some(pts[0]));
    assert_eq!(s.eval(99.0), Some(pts[4]));
    assert_eq!(s.eval(f32::INFINITY), Some(pts[4]));
    assert_eq!(s.eval(f32::NAN), None);
    assert_eq!(s.tangent(f32::NAN), None);
    assert!(s.segment(4).is_none());
    // C¹ at interior knots.
    for i in 0..3 {
        let left = s.segment(i).unwrap().tangent(1.0);
        let right = s.segment(i + 1).unwrap().tangent(0.0);
        assert!(close_v(left, right, 1e-6), "knot {}", i + 1);
    }
    // Reflected end neighbours: the end tangents point at the neighbours.
    assert!(close_v(s.tangent(0.0).unwrap(), pts[1] - pts[0], 1e-6));
    assert!(close_v(s.tangent(4.0).unwrap(), pts[4] - pts[3], 1e-6));
}

#[test]
fn catmull_rom_spline_small_inputs() {
    assert!(CatmullRomSpline::<P>::new(&[]).is_none());
    let one = [p(1.0, 2.0, 3.0)];
    let s = CatmullRomSpline::new(&one).unwrap();
    assert_eq!(s.segment_count(), 0);
    assert_eq!(s.eval(0.0), Some(one[0]));
    assert_eq!(s.eval(5.0), Some(one[0]));
    assert_eq!(s.tangent(0.5), Some(V::ZERO));
    let two = [p(0.0, 0.0, 0.0), p(2.0, 0.0, 0.0)];
    let s = CatmullRomSpline::new(&two).unwrap();
    assert!(close(s.eval(0.5).unwrap(), p(1.0, 0.0, 0.0), 1e-6));
    assert!(close_v(
        s.tangent(0.5).unwrap(),
        V::new(2.0, 0.0, 0.0),
        1e-6
    ));
}

#[test]
fn bspline_known_values_and_bezier_form() {
    let b = BSpline::new(
        p(0.0, 0.0, 0.0),
        p(6.0, 6.0, 0.0),
        p(12.0, 0.0, 0.0),
        p(18.0, 6.0, 6.0),
    );
    assert!(close(b.eval(0.0), p(6.0, 4.0, 0.0), 1e-5));
    assert!(close(b.eval(1.0), p(12.0, 2.0, 1.0), 1e-5));
    assert!(close_v(b.tangent(0.0), V::new(6.0, 0.0, 0.0), 1e-5)); // (P2 - P0) / 2
    assert_tangent_is_derivative(&b);
    let z = b.to_bezier();
    for i in 0..=10 {
        let t = i as f32 / 10.0;
        assert!(close(z.eval(t), b.eval(t), 1e-4));
    }
}

#[test]
fn nan_parameters_propagate_without_panicking() {
    let c = CubicBezier::new(
        p(0.0, 0.0, 0.0),
        p(1.0, 0.0, 0.0),
        p(2.0, 0.0, 0.0),
        p(3.0, 0.0, 0.0),
    );
    assert!(!c.eval(f32::NAN).is_finite());
    assert!(!c.tangent(f32::NAN).is_finite());
    let b = BSpline::new(c.points[0], c.points[1], c.points[2], c.points[3]);
    assert!(!b.eval(f32::NAN).is_finite());
}

// ---------------------------------------------------------------- properties

fn point() -> impl Strategy<Value = P> {
    (-10.0f32..10.0, -10.0f32..10.0, -10.0f32..10.0).prop_map(|(x, y, z)| p(x, y, z))
}

fn vector() -> impl Strategy<Value = V> {
    (-10.0f32..10.0, -10.0f32..10.0, -10.0f32..10.0).prop_map(|(x, y, z)| V::new(x, y, z))
}

fn four_points() -> impl Strategy<Value = [P; 4]> {
    [point(), point(), point(), point()]
}

proptest! {
    #[test]
    fn bezier_interpolates_endpoints(c in four_points()) {
        let [p0, p1, p2, p3] = c;
        let b = CubicBezier::new(p0, p1, p2, p3);
        prop_assert_eq!(b.eval(0.0), p0);
        prop_assert!(close(b.eval(1.0), p3, 1e-5));
        prop_assert!(close_v(b.tangent(0.0), (p1 - p0) * 3.0, 1e-6));
        prop_assert!(close_v(b.tangent(1.0), (p3 - p2) * 3.0, 1e-6));
    }

    #[test]
    fn bezier_stays_in_control_hull_box(c in four_points(), t in 0.0f32..1.0) {
        let b = CubicBezier::new(c[0], c[1], c[2], c[3]);
        let hull = typed_math::Aabb::from_points(c);
        let slack = V::new(1e-4, 1e-4, 1e-4);
        prop_assert!(typed_math::Aabb::new(hull.min - slack, hull.max + slack).contains(b.eval(t)));
    }

    #[test]
    fn curves_are_translation_equivariant(c in four_points(), d in vector(), t in 0.0f32..1.0) {
        let moved = c.map(|q| q + d);
        let (b, bm) = (CubicBezier { points: c }, CubicBezier { points: moved });
        prop_assert!(close(bm.eval(t), b.eval(t) + d, 1e-4));
        let (r, rm) = (CatmullRom { points: c }, CatmullRom { points: moved });
        prop_assert!(close(rm.eval(t), r.eval(t) + d, 1e-4));
        let (s, sm) = (BSpline { points: c }, BSpline { points: moved });
        prop_assert!(close(sm.eval(t), s.eval(t) + d, 1e-4));
        prop_assert!(close_v(sm.tangent(t), s.tangent(t), 1e-5));
    }

    #[test]
    fn hermite_endpoints_and_tangents(p0 in point(), m0 in vector(), p1 in point(), m1 in vector()) {
        let h = Hermite::new(p0, m0, p1, m1);
        prop_assert_eq!(h.eval(0.0), p0);
        prop_assert!(close(h.eval(1.0), p1, 1e-5));
        prop_assert_eq!(h.tangent(0.0), m0);
        prop_assert!(close_v(h.tangent(1.0), m1, 1e-6));
    }

    #[test]
    fn catmull_rom_interpolates_inner_points(c in four_points()) {
        let [p0, p1, p2, p3] = c;
        let r = CatmullRom::new(p0, p1, p2, p3);
        prop_assert_eq!(r.eval(0.0), p1);
        prop_assert!(close(r.eval(1.0), p2, 1e-5));
        prop_assert!(close_v(r.tangent(0.0), (p2 - p0) * 0.5, 1e-6));
        prop_assert!(close_v(r.tangent(1.0), (p3 - p1) * 0.5, 1e-6));
    }

    #[test]
    fn catmull_rom_spline_hits_every_knot(pts in prop::collection::vec(point(), 1..12), s in -1.0f32..13.0) {
        let spline = CatmullRomSpline::new(&pts).unwrap();
        for (i, &q) in pts.iter().enumerate() {
            prop_assert!(close(spline.eval(i as f32).unwrap(), q, 1e-4));
        }
        prop_assert!(spline.eval(s).unwrap().is_finite());
        prop_assert!(spline.tangent(s).unwrap().is_finite());
    }

    #[test]
    fn tangents_match_finite_differences(c in four_points(), m in [vector(), vector()], t in 0.05f32..0.95) {
        let curves: [&dyn Curve<P>; 4] = [
            &CubicBezier { points: c },
            &Hermite::new(c[0], m[0], c[3], m[1]),
            &CatmullRom { points: c },
            &BSpline { points: c },
        ];
        for (k, curve) in curves.iter().enumerate() {
            let h = 1e-2;
            let numeric = (curve.eval(t + h) - curve.eval(t - h)) / (2.0 * h);
            let exact = curve.tangent(t);
            prop_assert!(close_v(exact, numeric, 1e-2), "curve {}: {:?} vs {:?}", k, exact, numeric);
        }
    }

    #[test]
    fn bspline_segments_join_with_c2_continuity(pts in [point(), point(), point(), point(), point()]) {
        let a = BSpline::new(pts[0], pts[1], pts[2], pts[3]);
        let b = BSpline::new(pts[1], pts[2], pts[3], pts[4]);
        prop_assert!(close(a.eval(1.0), b.eval(0.0), 1e-4));
        prop_assert!(close_v(a.tangent(1.0), b.tangent(0.0), 1e-5));
        // Second derivative by differencing the exact tangents; the tangents
        // are quadratic, so these second-order one-sided differences are
        // exact up to rounding.
        let h = 1e-1;
        let acc_a = (a.tangent(1.0) * 3.0 - a.tangent(1.0 - h) * 4.0 + a.tangent(1.0 - 2.0 * h)) / (2.0 * h);
        let acc_b = (b.tangent(0.0) * -3.0 + b.tangent(h) * 4.0 - b.tangent(2.0 * h)) / (2.0 * h);
        prop_assert!(close_v(acc_a, acc_b, 5e-2));
    }

    #[test]
    fn weights_of_every_curve_sum_to_one(c in four_points(), t in 0.0f32..1.0) {
        // Collapsing all control points to one collapses the curve to it:
        // the weights form an affine combination.
        let q = c[0];
        for curve in [
            &CubicBezier { points: [q; 4] } as &dyn Curve<P>,
            &CatmullRom { points: [q; 4] },
            &BSpline { points: [q; 4] },
        ] {
            prop_assert!(close(curve.eval(t), q, 1e-5));
            prop_assert!(curve.tangent(t).length() < 1e-5);
        }
    }
}
