//! Known values and property tests for `Polar` and `Spherical`.

use core::f32::consts::{FRAC_PI_2, PI};

use proptest::prelude::*;
use typed_math::{Angle, Polar, Spherical, Vec2, Vec3, View, World, degs, rads};

/// The two angles are equal modulo a full turn (compared via sin/cos).
fn same_angle(a: Angle, b: Angle, tol: f32) -> bool {
    (a.sin() - b.sin()).abs() <= tol && (a.cos() - b.cos()).abs() <= tol
}

fn v2(x: f32, y: f32) -> Vec2<World> {
    Vec2::new(x, y)
}

fn v3(x: f32, y: f32, z: f32) -> Vec3<World> {
    Vec3::new(x, y, z)
}

// ---------------------------------------------------------------- polar ---

#[test]
fn polar_known_axes() {
    let cases = [
        (0.0, v2(1.0, 0.0)),
        (90.0, v2(0.0, 1.0)),
        (180.0, v2(-1.0, 0.0)),
        (270.0, v2(0.0, -1.0)),
        (-90.0, v2(0.0, -1.0)),
        (45.0, v2(0.5f32.sqrt(), 0.5f32.sqrt())),
    ];
    for (az, v) in cases {
        let c = Polar::<World>::new(1.0, degs(az)).to_cartesian();
        assert!(c.abs_diff_eq(v, 1e-6), "az {az}: {c:?} vs {v:?}");
        assert!(
            Polar::<World>::unit(degs(az))
                .to_cartesian()
                .abs_diff_eq(v, 1e-6)
        );
    }
    let p = Polar::<World>::new(3.0, degs(90.0));
    assert!(p.to_cartesian().abs_diff_eq(v2(0.0, 3.0), 1e-6));
}

#[test]
fn polar_from_cartesian_known_values() {
    let p = v2(0.0, 2.0).to_polar();
    assert_eq!(p.r(), 2.0);
    assert!((p.az().as_rads() - FRAC_PI_2).abs() < 1e-6);
    let p = v2(-3.0, 0.0).to_polar();
    assert_eq!(p.r(), 3.0);
    assert_eq!(p.az().as_rads(), PI);
    let p = v2(3.0, -4.0).to_polar();
    assert_eq!(p.r(), 5.0);
    assert!((p.az().as_rads() - (-4f32).atan2(3.0)).abs() < 1e-6);
    // The From impls agree with the methods.
    assert_eq!(Polar::from(v2(3.0, -4.0)), p);
    assert_eq!(Vec2::from(p), p.to_cartesian());
}

#[test]
fn polar_zero_length() {
    for v in [v2(0.0, 0.0), v2(-0.0, 0.0), v2(0.0, -0.0), v2(-0.0, -0.0)] {
        let p = v.to_polar();
        assert_eq!(p.r(), 0.0);
        assert_eq!(p.az(), Angle::ZERO, "{v:?}");
        assert_eq!(p, Polar::ZERO);
    }
    assert_eq!(Polar::<World>::default(), Polar::ZERO);
    assert_eq!(Polar::<World>::ZERO.to_cartesian(), Vec2::ZERO);
    // Length zero with any azimuth is the zero vector.
    assert!(
        Polar::<World>::new(0.0, degs(123.0))
            .to_cartesian()
            .abs_diff_eq(Vec2::ZERO, 0.0)
    );
}

#[test]
fn polar_negative_zero_y_is_plus_180() {
    // atan2(-0.0, -1) would be -180°; the documented range is (-180°, 180°].
    assert_eq!(v2(-1.0, -0.0).to_polar().az(), Angle::STRAIGHT);
}

#[test]
fn polar_non_finite() {
    assert!(!v2(f32::NAN, 1.0).to_polar().is_finite());
    assert!(!v2(f32::INFINITY, 1.0).to_polar().is_finite());
    assert!(!Polar::<World>::new(1.0, rads(f32::NAN)).is_finite());
    assert!(Polar::<World>::new(1.0, degs(10.0)).is_finite());
}

#[test]
fn polar_negative_radius_and_canonical() {
    let p = Polar::<World>::new(-2.0, degs(0.0));
    assert!(p.to_cartesian().abs_diff_eq(v2(-2.0, 0.0), 1e-6));
    let c = p.canonical();
    assert_eq!(c.r(), 2.0);
    assert_eq!(c.az(), Angle::STRAIGHT);
    assert!(c.to_cartesian().abs_diff_eq(p.to_cartesian(), 1e-5));
    let c = Polar::<World>::new(1.0, degs(-180.0)).canonical();
    assert_eq!(c.az(), Angle::STRAIGHT);
}

#[test]
fn polar_debug_retag_and_layout() {
    let p = Polar::<World>::new(1.0, degs(0.0));
    assert_eq!(format!("{p:?}"), "Polar<World>{ r: 1.0, az: 0.0° }");
    let q: Polar<View> = p.retag();
    assert_eq!((q.r(), q.az()), (p.r(), p.az()));
    assert_eq!(core::mem::size_of::<Polar<World>>(), 8);
    let raw: [f32; 2] = bytemuck::cast(Polar::<World>::new(2.0, rads(0.5)));
    assert_eq!(raw, [2.0, 0.5]);
}

// ------------------------------------------------------------ spherical ---

#[test]
fn spherical_known_axes() {
    let cases = [
        // (azimuth, elevation, expected)
        (0.0, 0.0, Vec3::Z),
        (90.0, 0.0, Vec3::X),
        (180.0, 0.0, -Vec3::Z),
        (-90.0, 0.0, -Vec3::X),
        (270.0, 0.0, -Vec3::X),
        (0.0, 90.0, Vec3::Y),
        (37.0, 90.0, Vec3::Y),
        (0.0, -90.0, -Vec3::Y),
        (90.0, 45.0, v3(0.5f32.sqrt(), 0.5f32.sqrt(), 0.0)),
    ];
    for (az, el, v) in cases {
        let c = Spherical::<World>::new(1.0, degs(az), degs(el)).to_cartesian();
        assert!(c.abs_diff_eq(v, 1e-6), "az {az} el {el}: {c:?} vs {v:?}");
    }
    let s = Spherical::<World>::new(2.0, degs(90.0), degs(0.0));
    assert!(s.to_cartesian().abs_diff_eq(v3(2.0, 0.0, 0.0), 1e-6));
}

#[test]
fn spherical_from_cartesian_known_values() {
    let s = v3(0.0, 0.0, 5.0).to_spherical();
    assert_eq!((s.r(), s.az(), s.el()), (5.0, Angle::ZERO, Angle::ZERO));
    let s = v3(2.0, 0.0, 0.0).to_spherical();
    assert_eq!(s.r(), 2.0);
    assert_eq!(s.az().as_rads(), FRAC_PI_2);
    let s = v3(0.0, 0.0, -1.0).to_spherical();
    assert_eq!(s.az(), Angle::STRAIGHT);
    let s = v3(1.0, 1.0, 0.0).to_spherical();
    assert!((s.el().as_degs() - 45.0).abs() < 1e-5);
    assert!((s.az().as_degs() - 90.0).abs() < 1e-5);
    // View space looks down -z: forward is azimuth 180°.
    let fwd = Vec3::<View>::new(0.0, 0.0, -1.0).to_spherical();
    assert_eq!(fwd.az(), Angle::STRAIGHT);
    assert_eq!(Spherical::from(v3(1.0, 1.0, 0.0)), s);
    assert_eq!(Vec3::from(s), s.to_cartesian());
}

#[test]
fn spherical_matches_rotation_about_y() {
    // Azimuth is the right-handed rotation about +y applied to +z.
    for az in [-170.0f32, -90.0, -30.0, 0.0, 30.0, 90.0, 135.0] {
        let rotated = glam::Mat3::from_rotation_y(az.to_radians()) * glam::Vec3::Z;
        let s = Spherical::<World>::unit(degs(az), Angle::ZERO).to_cartesian();
        assert!(s.to_glam().abs_diff_eq(rotated, 1e-6), "az {az}");
    }
    // Elevation tilts toward +y: rotation about the horizontal axis that is
    // +z rotated by the azimuth and crossed with +y, i.e. the "right" axis.
    let s = Spherical::<World>::unit(Angle::ZERO, degs(30.0)).to_cartesian();
    let tilted = glam::Mat3::from_rotation_x(-30f32.to_radians()) * glam::Vec3::Z;
    assert!(s.to_glam().abs_diff_eq(tilted, 1e-6));
}

#[test]
fn spherical_zero_length_and_poles() {
    for v in [v3(0.0, 0.0, 0.0), v3(-0.0, -0.0, -0.0), v3(-0.0, 0.0, -0.0)] {
        let s = v.to_spherical();
        assert_eq!(
            (s.r(), s.az(), s.el()),
            (0.0, Angle::ZERO, Angle::ZERO),
            "{v:?}"
        );
        assert_eq!(s, Spherical::ZERO);
    }
    assert_eq!(Spherical::<World>::default(), Spherical::ZERO);
    assert_eq!(Spherical::<World>::ZERO.to_cartesian(), Vec3::ZERO);
    let up = v3(-0.0, 3.0, -0.0).to_spherical();
    assert_eq!((up.r(), up.az(), up.el()), (3.0, Angle::ZERO, Angle::RIGHT));
    let down = v3(0.0, -3.0, 0.0).to_spherical();
    assert_eq!(
        (down.r(), down.az(), down.el()),
        (3.0, Angle::ZERO, -Angle::RIGHT)
    );
    // -0.0 x on the -z axis stays +180°.
    assert_eq!(v3(-0.0, 0.0, -1.0).to_spherical().az(), Angle::STRAIGHT);
}

#[test]
fn spherical_non_finite() {
    assert!(!v3(f32::NAN, 0.0, 1.0).to_spherical().is_finite());
    assert!(!v3(0.0, f32::INFINITY, 1.0).to_spherical().is_finite());
    assert!(Spherical::<World>::unit(degs(1.0), degs(2.0)).is_finite());
}

#[test]
fn spherical_canonical_known_values() {
    let s = Spherical::<World>::new(-1.0, degs(90.0), degs(30.0)).canonical();
    assert_eq!(s.r(), 1.0);
    assert!((s.az().as_degs() + 90.0).abs() < 1e-4);
    assert!((s.el().as_degs() + 30.0).abs() < 1e-4);
    let s = Spherical::<World>::new(1.0, degs(0.0), degs(-100.0)).canonical();
    assert!((s.el().as_degs() + 80.0).abs() < 1e-4);
    assert_eq!(s.az(), Angle::STRAIGHT);
}

#[test]
fn spherical_debug_retag_and_layout() {
    let s = Spherical::<World>::new(1.0, degs(0.0), degs(0.0));
    assert_eq!(
        format!("{s:?}"),
        "Spherical<World>{ r: 1.0, az: 0.0°, el: 0.0° }"
    );
    let t: Spherical<View> = s.retag();
    assert_eq!((t.r(), t.az(), t.el()), (s.r(), s.az(), s.el()));
    let raw: [f32; 3] = bytemuck::cast(Spherical::<World>::new(2.0, rads(0.5), rads(0.25)));
    assert_eq!(raw, [2.0, 0.5, 0.25]);
}

// ----------------------------------------------------------- properties ---

/// Coordinates spanning several orders of magnitude, including zero.
fn coord() -> impl Strategy<Value = f32> {
    prop_oneof![
        -1e3f32..1e3,
        -1f32..1.0,
        -1e-3f32..1e-3,
        Just(0.0f32),
        Just(-0.0f32),
    ]
}

proptest! {
    #[test]
    fn polar_cartesian_round_trip(x in coord(), y in coord()) {
        let v = v2(x, y);
        let p = v.to_polar();
        prop_assert!(p.r() >= 0.0);
        prop_assert!(p.az().as_rads() > -PI && p.az().as_rads() <= PI, "{:?}", p);
        let back = p.to_cartesian();
        let tol = 1e-6 * v.length().max(f32::MIN_POSITIVE);
        prop_assert!((back - v).length() <= tol * 4.0, "{:?} -> {:?} -> {:?}", v, p, back);
    }

    #[test]
    fn polar_length_matches(x in coord(), y in coord()) {
        let v = v2(x, y);
        prop_assert_eq!(v.to_polar().r(), v.length());
    }

    #[test]
    fn polar_to_cartesian_round_trip(r in 1e-3f32..1e3, az in -720f32..720.0) {
        let p = Polar::<World>::new(r, degs(az));
        let back = p.to_cartesian().to_polar();
        prop_assert!((back.r() - r).abs() <= 1e-5 * r, "{:?} -> {:?}", p, back);
        prop_assert!(same_angle(back.az(), p.az(), 1e-5), "{:?} -> {:?}", p, back);
        // And it matches the canonical form.
        let c = p.canonical();
        prop_assert!((c.az() - back.az()).wrap_signed().as_degs().abs() < 1e-3);
    }

    #[test]
    fn polar_is_linear_in_r(r in -1e3f32..1e3, az in -360f32..360.0) {
        let unit = Polar::<World>::unit(degs(az)).to_cartesian();
        let scaled = Polar::<World>::new(r, degs(az)).to_cartesian();
        prop_assert!((unit * r - scaled).length() <= 1e-6 * r.abs().max(1.0));
        prop_assert!((unit.length() - 1.0).abs() < 1e-6);
    }

    #[test]
    fn polar_canonical_same_vector(r in -1e3f32..1e3, az in -1e3f32..1e3) {
        let p = Polar::<World>::new(r, degs(az));
        let c = p.canonical();
        prop_assert!(c.r() >= 0.0);
        prop_assert!(c.az().as_rads() > -PI && c.az().as_rads() <= PI);
        let tol = 1e-4 * r.abs().max(1.0);
        prop_assert!((c.to_cartesian() - p.to_cartesian()).length() <= tol);
    }

    #[test]
    fn spherical_cartesian_round_trip(x in coord(), y in coord(), z in coord()) {
        let v = v3(x, y, z);
        let s = v.to_spherical();
        prop_assert!(s.r() >= 0.0);
        prop_assert!(s.az().as_rads() > -PI && s.az().as_rads() <= PI, "{:?}", s);
        prop_assert!(s.el().as_rads() >= -FRAC_PI_2 && s.el().as_rads() <= FRAC_PI_2, "{:?}", s);
        let back = s.to_cartesian();
        let tol = 1e-6 * v.length().max(f32::MIN_POSITIVE);
        prop_assert!((back - v).length() <= tol * 4.0, "{:?} -> {:?} -> {:?}", v, s, back);
    }

    #[test]
    fn spherical_length_matches(x in coord(), y in coord(), z in coord()) {
        let v = v3(x, y, z);
        prop_assert_eq!(v.to_spherical().r(), v.length());
    }

    #[test]
    fn spherical_to_cartesian_round_trip(
        r in 1e-3f32..1e3,
        az in -720f32..720.0,
        el in -89.0f32..89.0,
    ) {
        let s = Spherical::<World>::new(r, degs(az), degs(el));
        let back = s.to_cartesian().to_spherical();
        prop_assert!((back.r() - r).abs() <= 1e-5 * r, "{:?} -> {:?}", s, back);
        prop_assert!(same_angle(back.az(), s.az(), 1e-4), "{:?} -> {:?}", s, back);
        prop_assert!((back.el() - s.el()).as_degs().abs() < 1e-3, "{:?} -> {:?}", s, back);
    }

    #[test]
    fn spherical_poles_round_trip(r in 1e-3f32..1e3, az in -360f32..360.0, up in any::<bool>()) {
        // At the poles the azimuth is lost; the elevation and length are not.
        let el = if up { Angle::RIGHT } else { -Angle::RIGHT };
        let back = Spherical::<World>::new(r, degs(az), el).to_cartesian().to_spherical();
        prop_assert!((back.r() - r).abs() <= 1e-5 * r);
        prop_assert!((back.el() - el).as_degs().abs() < 1e-3, "{:?}", back);
    }

    #[test]
    fn spherical_unit_is_unit(az in -360f32..360.0, el in -360f32..360.0) {
        let v = Spherical::<World>::unit(degs(az), degs(el)).to_cartesian();
        prop_assert!((v.length() - 1.0).abs() < 1e-5);
    }

    #[test]
    fn spherical_horizontal_agrees_with_polar(r in 1e-3f32..1e3, az in -360f32..360.0) {
        // Seen from +y, the (z, x) plane with azimuth from +z toward +x is
        // the polar plane with (first, second) = (z, x).
        let v = Spherical::<World>::new(r, degs(az), Angle::ZERO).to_cartesian();
        let p = Polar::<World>::new(r, degs(az)).to_cartesian();
        prop_assert!((v.z() - p.x()).abs() <= 1e-6 * r && (v.x() - p.y()).abs() <= 1e-6 * r);
        prop_assert_eq!(v.y(), 0.0);
    }

    #[test]
    fn spherical_canonical_same_vector(
        r in -1e3f32..1e3,
        az in -1e3f32..1e3,
        el in -1e3f32..1e3,
    ) {
        let s = Spherical::<World>::new(r, degs(az), degs(el));
        let c = s.canonical();
        prop_assert!(c.r() >= 0.0);
        prop_assert!(c.az().as_rads() > -PI && c.az().as_rads() <= PI, "{:?}", c);
        prop_assert!(c.el().as_rads() >= -FRAC_PI_2 && c.el().as_rads() <= FRAC_PI_2, "{:?}", c);
        let tol = 1e-4 * r.abs().max(1.0);
        prop_assert!((c.to_cartesian() - s.to_cartesian()).length() <= tol, "{:?} vs {:?}", s, c);
    }
}
