//! Unit and property tests for `Angle`.
//!
//! Precision limits these tests document:
//! - Unit conversions are single multiplications, so a degrees/turns round
//!   trip is exact to a few ulps of the value (relative tolerance).
//! - Wrapping reduces modulo the `f32` value of τ exactly (`fmod`), so an
//!   angle already in range comes back bit-for-bit, and the result is always
//!   in range. Beyond about 2^24 rad the spacing of `f32` values exceeds a
//!   full turn, so the *input* no longer determines a meaningful direction;
//!   the result is still in range, but only equivalent modulo the `f32` τ
//!   (which differs from 2π by about 1.7e-7).

use core::f32::consts::{FRAC_PI_2, PI, TAU};

use proptest::prelude::*;
use typed_math::{Angle, degs, rads, turns};

/// `a` and `b` are within `tol` of each other, relative to their size (or
/// absolutely, for values below one).
fn close(a: f32, b: f32, tol: f32) -> bool {
    (a - b).abs() <= tol * a.abs().max(b.abs()).max(1.0)
}

/// The two angles point the same way (equal modulo a full turn), compared
/// through sine and cosine so no wrap convention is assumed.
fn same_direction(a: Angle, b: Angle, tol: f32) -> bool {
    (a.sin() - b.sin()).abs() <= tol && (a.cos() - b.cos()).abs() <= tol
}

#[test]
fn constants() {
    assert_eq!(Angle::ZERO.as_rads(), 0.0);
    assert_eq!(Angle::RIGHT.as_rads(), FRAC_PI_2);
    assert_eq!(Angle::STRAIGHT.as_rads(), PI);
    assert_eq!(Angle::FULL.as_rads(), TAU);
    assert!(close(Angle::RIGHT.as_degs(), 90.0, 1e-6));
    assert!(close(Angle::STRAIGHT.as_turns(), 0.5, 1e-6));
    assert_eq!(Angle::default(), Angle::ZERO);
}

#[test]
fn known_values() {
    assert!(close(degs(180.0).as_rads(), PI, 1e-6));
    assert!(close(turns(0.25).as_degs(), 90.0, 1e-6));
    assert!(close(rads(PI).as_turns(), 0.5, 1e-6));
    assert!((degs(90.0).sin() - 1.0).abs() < 1e-6);
    assert!(degs(90.0).cos().abs() < 1e-6);
    assert!((degs(45.0).tan() - 1.0).abs() < 1e-6);
    assert!((degs(30.0).sin() - 0.5).abs() < 1e-6);
    let (s, c) = degs(60.0).sin_cos();
    assert!((s - 3f32.sqrt() / 2.0).abs() < 1e-6 && (c - 0.5).abs() < 1e-6);
}

#[test]
fn inverse_functions_known_values() {
    assert!(close(Angle::asin(1.0).as_degs(), 90.0, 1e-6));
    assert!(close(Angle::asin(-1.0).as_degs(), -90.0, 1e-6));
    assert!(close(Angle::acos(-1.0).as_degs(), 180.0, 1e-6));
    assert_eq!(Angle::acos(1.0), Angle::ZERO);
    assert!(close(Angle::atan2(1.0, 0.0).as_degs(), 90.0, 1e-6));
    assert!(close(Angle::atan2(0.0, -1.0).as_degs(), 180.0, 1e-6));
    assert!(close(Angle::atan2(-1.0, -1.0).as_degs(), -135.0, 1e-6));
    // Out of the domain: NaN, detectable with `is_finite`.
    assert!(!Angle::asin(1.5).is_finite());
    assert!(!Angle::acos(-1.5).is_finite());
}

#[test]
fn arithmetic() {
    let a = degs(30.0);
    let b = degs(60.0);
    assert!(close((a + b).as_degs(), 90.0, 1e-6));
    assert!(close((b - a).as_degs(), 30.0, 1e-6));
    assert!(close((-a).as_degs(), -30.0, 1e-6));
    assert!(close((a * 3.0).as_degs(), 90.0, 1e-6));
    assert!(close((3.0 * a).as_degs(), 90.0, 1e-6));
    assert!(close((b / 2.0).as_degs(), 30.0, 1e-6));
    assert!(close(b / a, 2.0, 1e-6));
    let mut c = a;
    c += b;
    assert!(close(c.as_degs(), 90.0, 1e-6));
    c -= a;
    assert!(close(c.as_degs(), 60.0, 1e-6));
    assert_eq!(a.min(b), a);
    assert_eq!(a.max(b), b);
    assert_eq!(degs(100.0).clamp(a, b), b);
    assert_eq!(degs(10.0).clamp(a, b), a);
    assert_eq!((-a).abs(), a);
    assert!(a < b);
    assert!(close(typed_math::lerp(a, b, 0.5).as_degs(), 45.0, 1e-6));
}

#[test]
fn debug_prints_degrees() {
    assert_eq!(format!("{:?}", degs(0.0)), "0.0°");
    assert_eq!(format!("{:?}", Angle::STRAIGHT), "180.0°");
}

#[test]
fn wrap_known_values() {
    assert!(close(degs(370.0).wrap_positive().as_degs(), 10.0, 1e-5));
    assert!(close(degs(-10.0).wrap_positive().as_degs(), 350.0, 1e-6));
    assert!(close(degs(720.0).wrap_positive().as_degs(), 0.0, 1e-5));
    assert!(close(degs(270.0).wrap_signed().as_degs(), -90.0, 1e-5));
    assert!(close(degs(-190.0).wrap_signed().as_degs(), 170.0, 1e-5));
    // The half-open ranges: 360° wraps to 0, +180° wraps to -180°.
    assert_eq!(Angle::FULL.wrap_positive(), Angle::ZERO);
    assert_eq!(Angle::STRAIGHT.wrap_signed(), -Angle::STRAIGHT);
    assert_eq!((-Angle::STRAIGHT).wrap_signed(), -Angle::STRAIGHT);
    assert_eq!(Angle::STRAIGHT.wrap_positive(), Angle::STRAIGHT);
}

#[test]
fn wrap_negative_zero() {
    let w = rads(-0.0).wrap_positive();
    assert_eq!(w.as_rads(), 0.0);
    assert!(w.as_rads() >= 0.0);
    let s = rads(-0.0).wrap_signed();
    assert_eq!(s.as_rads(), 0.0);
}

#[test]
fn wrap_tiny_negative() {
    // -1e-30 rad is equivalent to τ - 1e-30, which rounds to τ itself: the
    // result must still be in [0, τ), i.e. 0.
    for x in [-1e-30f32, -f32::MIN_POSITIVE, -1e-45, -1e-8] {
        let w = rads(x).wrap_positive().as_rads();
        assert!((0.0..TAU).contains(&w), "{x} wrapped to {w}");
        assert!(same_direction(rads(w), rads(x), 1e-6));
        // Already in [-π, π): unchanged, bit for bit.
        assert_eq!(rads(x).wrap_signed().as_rads().to_bits(), x.to_bits());
    }
}

#[test]
fn wrap_small_angles_keep_precision() {
    // An angle already in range must come back unchanged, not snapped to a
    // multiple of ulp(π) ≈ 2.4e-7 rad.
    for x in [1e-7f32, -1e-7, 3e-8, 1e-20, 0.001, -0.001, 3.0, -3.0] {
        assert_eq!(rads(x).wrap_signed().as_rads(), x, "wrap_signed({x})");
    }
    for x in [1e-7f32, 1e-20, 0.001, 3.0, 6.0] {
        assert_eq!(rads(x).wrap_positive().as_rads(), x, "wrap_positive({x})");
    }
}

#[test]
fn wrap_huge_values_stay_in_range() {
    for x in [1e7f32, -1e7, 1e10, -1e10, 1e30, -1e30, f32::MAX, f32::MIN] {
        let p = rads(x).wrap_positive().as_rads();
        assert!((0.0..TAU).contains(&p), "wrap_positive({x}) = {p}");
        let s = rads(x).wrap_signed().as_rads();
        assert!((-PI..PI).contains(&s), "wrap_signed({x}) = {s}");
    }
    // Exact multiples of the f32 τ wrap to exactly zero (1024 τ is exact;
    // 1000 τ rounds, leaving a remainder of about 6.5e-5 rad).
    assert_eq!(rads(TAU * 1024.0).wrap_positive().as_rads(), 0.0);
}

#[test]
fn wrap_non_finite_is_nan() {
    for x in [f32::INFINITY, f32::NEG_INFINITY, f32::NAN] {
        assert!(!rads(x).wrap_positive().is_finite());
        assert!(!rads(x).wrap_signed().is_finite());
    }
}

proptest! {
    #[test]
    fn degs_round_trip(x in -1e6f32..1e6) {
        prop_assert!(close(degs(x).as_degs(), x, 1e-6));
    }

    #[test]
    fn turns_round_trip(x in -1e4f32..1e4) {
        prop_assert!(close(turns(x).as_turns(), x, 1e-6));
    }

    #[test]
    fn rads_round_trip_exact(x in proptest::num::f32::ANY) {
        prop_assert_eq!(rads(x).as_rads().to_bits(), x.to_bits());
    }

    #[test]
    fn units_agree(x in -1e4f32..1e4) {
        prop_assert!(close(degs(x).as_rads(), x.to_radians(), 1e-6));
        prop_assert!(close(turns(x).as_degs(), x * 360.0, 1e-6));
        prop_assert!(close(rads(x).as_degs(), x.to_degrees(), 1e-6));
    }

    #[test]
    fn wrap_positive_in_range(x in -1e6f32..1e6) {
        let w = degs(x).wrap_positive();
        prop_assert!(w.as_rads() >= 0.0 && w.as_rads() < TAU, "{:?}", w);
        prop_assert!(w.as_degs() >= 0.0 && w.as_degs() <= 360.0);
    }

    #[test]
    fn wrap_signed_in_range(x in -1e6f32..1e6) {
        let w = degs(x).wrap_signed();
        prop_assert!(w.as_rads() >= -PI && w.as_rads() < PI, "{:?}", w);
    }

    #[test]
    fn wraps_in_range_for_any_finite(x in proptest::num::f32::NORMAL | proptest::num::f32::SUBNORMAL | proptest::num::f32::ZERO) {
        let p = rads(x).wrap_positive().as_rads();
        prop_assert!((0.0..TAU).contains(&p), "wrap_positive({}) = {}", x, p);
        let s = rads(x).wrap_signed().as_rads();
        prop_assert!((-PI..PI).contains(&s), "wrap_signed({}) = {}", x, s);
    }

    #[test]
    fn wraps_are_equivalent(x in -1e4f32..1e4) {
        let a = degs(x);
        // Tolerance grows with |x| because the input's own rounding does.
        let tol = 1e-5 * x.abs().max(1.0);
        prop_assert!(same_direction(a.wrap_positive(), a, tol));
        prop_assert!(same_direction(a.wrap_signed(), a, tol));
        prop_assert!(same_direction(a.wrap_positive(), a.wrap_signed(), 1e-5));
        // Exactly: they differ by 0 or one full turn.
        let d = a.wrap_positive().as_rads() - a.wrap_signed().as_rads();
        prop_assert!(d.abs() < 1e-5 || (d - TAU).abs() < 1e-5, "difference {}", d);
    }

    #[test]
    fn wraps_are_idempotent(x in -1e6f32..1e6) {
        let p = degs(x).wrap_positive();
        prop_assert_eq!(p.wrap_positive(), p);
        let s = degs(x).wrap_signed();
        prop_assert_eq!(s.wrap_signed(), s);
    }

    #[test]
    fn wrap_ignores_whole_turns(x in -360f32..360.0, k in -100i32..100) {
        let a = degs(x);
        let b = a + Angle::FULL * k as f32;
        prop_assert!(same_direction(a.wrap_positive(), b.wrap_positive(), 1e-4));
        prop_assert!(same_direction(a.wrap_signed(), b.wrap_signed(), 1e-4));
    }

    #[test]
    fn asin_inverts_sin(x in -90f32..=90.0) {
        let a = degs(x);
        let back = Angle::asin(a.sin());
        prop_assert!(back.as_degs() >= -90.0 && back.as_degs() <= 90.0);
        prop_assert!((back.sin() - a.sin()).abs() < 1e-6);
        // asin is ill-conditioned near ±90° (its slope is infinite there),
        // so the angle itself is only compared away from the ends.
        if x.abs() < 89.0 {
            prop_assert!((back - a).as_degs().abs() < 1e-3, "{:?} vs {:?}", back, a);
        }
    }

    #[test]
    fn acos_inverts_cos(x in 0f32..=180.0) {
        let a = degs(x);
        let back = Angle::acos(a.cos());
        prop_assert!(back.as_rads() >= 0.0 && back.as_rads() <= PI);
        prop_assert!((back.cos() - a.cos()).abs() < 1e-6);
        // Ill-conditioned near 0° and 180°, like asin near ±90°.
        if x > 1.0 && x < 179.0 {
            prop_assert!((back - a).as_degs().abs() < 1e-3, "{:?} vs {:?}", back, a);
        }
    }

    #[test]
    fn atan2_inverts_sin_cos(x in -180f32..180.0, r in 1e-3f32..1e3) {
        let a = degs(x);
        let (s, c) = a.sin_cos();
        let back = Angle::atan2(r * s, r * c);
        prop_assert!(same_direction(back, a, 1e-5));
        prop_assert!(back.as_rads() >= -PI && back.as_rads() <= PI);
        // Same angle in (-180°, 180°] (x = -180° maps to +180°).
        prop_assert!((back - a).wrap_signed().as_degs().abs() < 1e-3);
    }

    #[test]
    fn sin_cos_identities(x in -1e4f32..1e4) {
        let a = degs(x);
        let (s, c) = a.sin_cos();
        prop_assert_eq!((s, c), (a.sin(), a.cos()));
        prop_assert!((s * s + c * c - 1.0).abs() < 1e-5);
        prop_assert!(((-a).sin() + s).abs() < 1e-5);
        prop_assert!(((a + Angle::STRAIGHT).cos() + c).abs() < 1e-3);
    }

    #[test]
    fn arithmetic_matches_f32(x in -1e4f32..1e4, y in -1e4f32..1e4, k in -10f32..10.0) {
        let (a, b) = (rads(x), rads(y));
        prop_assert_eq!((a + b).as_rads(), x + y);
        prop_assert_eq!((a - b).as_rads(), x - y);
        prop_assert_eq!((-a).as_rads(), -x);
        prop_assert_eq!((a * k).as_rads(), x * k);
        prop_assert_eq!((k * a).as_rads(), k * x);
        prop_assert_eq!(a.min(b).as_rads(), x.min(y));
        prop_assert_eq!(a.max(b).as_rads(), x.max(y));
        prop_assert_eq!(a < b, x < y);
        if y != 0.0 {
            prop_assert_eq!(a / b, x / y);
        }
    }
}
