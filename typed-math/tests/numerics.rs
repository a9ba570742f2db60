//! Regression tests for the numerics the docs promise at the edges of the
//! `f32` range: scale-aware inversion, normalization of any finite vector,
//! `look_at` at any scale, ray–triangle at any scale, validated
//! projections, unpremultiplication with a tiny alpha, and directions that
//! stay unit under repeated rotation.

use proptest::prelude::*;
use typed_math::{
    Color, Culling, Dir3, LinearRgba, Mat3, Mat4, Model, Orientation, Point3, PremultipliedRgba,
    Ray, Rigid, Rotation, Triangle, Vec3, View, World, degs, rads,
};

type M4 = Mat4<Model, World>;

/// Largest element of `|m · m⁻¹ − I|`.
fn inverse_error(m: glam::Mat4, inv: glam::Mat4) -> f32 {
    let d = m * inv - glam::Mat4::IDENTITY;
    d.to_cols_array().iter().fold(0.0f32, |a, v| a.max(v.abs()))
}

#[test]
fn uniform_scales_across_the_range_are_invertible() {
    for s in [1e-20f32, 1e-30, 1e-12, 1.0, 1e13, 1e20, 1e30] {
        let m = M4::uniform_scale(s);
        let inv = m
            .try_inverse()
            .unwrap_or_else(|| panic!("scale {s} has no inverse"));
        assert!(
            inverse_error(m.to_glam(), inv.to_glam()) < 1e-6,
            "scale {s}"
        );
        assert!(Mat3::<Model, World>::scale(s, s, s).try_inverse().is_some());
    }
    // Per-axis scales spanning forty orders of magnitude.
    let m = M4::scale(1e-20, 1.0, 1e20);
    let inv = m.try_inverse().unwrap();
    assert!(inverse_error(m.to_glam(), inv.to_glam()) < 1e-6);
}

#[test]
fn rank_deficient_matrices_are_singular() {
    // Third column = first + second: rank 2, whatever the determinant rounds
    // to.
    let a = glam::Vec3::new(0.3, 0.7, 0.1);
    let b = glam::Vec3::new(0.2, -0.4, 0.9);
    let m3 = glam::Mat3::from_cols(a, b, a + b);
    assert_eq!(Mat3::<Model, World>::from_glam(m3).try_inverse(), None);
    let m4 = glam::Mat4::from_cols(
        a.extend(0.0),
        b.extend(0.0),
        (a + b).extend(0.0),
        glam::Vec4::W,
    );
    assert_eq!(M4::from_glam(m4).try_inverse(), None);
    // The classic [[1, 2, 3], [4, 5, 6], [7, 8, 9]].
    let m = glam::Mat3::from_cols_array(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]);
    assert_eq!(Mat3::<Model, World>::from_glam(m).try_inverse(), None);
    // Zero column, NaN.
    assert_eq!(M4::scale(1.0, 0.0, 1.0).try_inverse(), None);
    assert_eq!(M4::uniform_scale(f32::NAN).try_inverse(), None);
}

proptest! {
    /// `a·x + b·y` in the third column: rank 2 at any scale, never inverted.
    #[test]
    fn random_rank_two_matrices_are_singular(
        x in prop::array::uniform3(-1.0f32..1.0),
        y in prop::array::uniform3(-1.0f32..1.0),
        a in -1.0f32..1.0,
        b in -1.0f32..1.0,
        scale in prop::sample::select(vec![1e-20f32, 1e-5, 1.0, 1e5, 1e20]),
    ) {
        let (x, y) = (glam::Vec3::from(x) * scale, glam::Vec3::from(y) * scale);
        let m = glam::Mat3::from_cols(x, y, a * x + b * y);
        prop_assert!(Mat3::<Model, World>::from_glam(m).try_inverse().is_none());
    }

    /// Rotations scaled per axis before or after, by up to 10¹⁵ either way,
    /// invert accurately.
    #[test]
    fn rotations_times_scales_invert(
        angle in -180.0f32..180.0,
        sx in -15i32..15, sy in -15i32..15, sz in -15i32..15,
    ) {
        let s = |e: i32| 10f32.powi(e);
        let rotate_then_scale = M4::rotate_y(degs(angle)).then_scale(s(sx), s(sy), s(sz));
        let scale_then_rotate = M4::scale(s(sx), s(sy), s(sz)).then_rotate_y(degs(angle));
        // Products taken in the order where the scales cancel term by term
        // (the other order amplifies f32 rounding by the scale ratio, up to
        // 10³⁰ here, whatever the inverse).
        let inv = rotate_then_scale.try_inverse();
        prop_assert!(inv.is_some(), "{rotate_then_scale:?}");
        let id = inv.unwrap().to_glam() * rotate_then_scale.to_glam();
        prop_assert!(id.abs_diff_eq(glam::Mat4::IDENTITY, 1e-5), "{id:?}");
        let inv = scale_then_rotate.try_inverse();
        prop_assert!(inv.is_some(), "{scale_then_rotate:?}");
        let id = scale_then_rotate.to_glam() * inv.unwrap().to_glam();
        prop_assert!(id.abs_diff_eq(glam::Mat4::IDENTITY, 1e-5), "{id:?}");
    }
}

#[test]
fn unproject_uses_the_same_inverse() {
    let proj = Mat4::perspective(degs(60.0), 1.5, 0.1, 100.0).unwrap();
    let p = Point3::<View>::new(0.3, -0.2, -2.0);
    let ndc = (proj * p).perspective_divide().unwrap();
    assert!(proj.unproject(ndc).unwrap().abs_diff_eq(p, 1e-4));
}

#[test]
fn dir3_normalizes_every_finite_nonzero_vector() {
    let cases = [
        (Vec3::new(1e-40, 0.0, 0.0), Dir3::X),
        (Vec3::new(1e20, 0.0, 0.0), Dir3::X),
        (Vec3::new(0.0, -f32::MAX, 0.0), Dir3::NEG_Y),
        (Vec3::new(0.0, 0.0, f32::from_bits(1)), Dir3::Z),
    ];
    for (v, d) in cases {
        assert_eq!(Dir3::<World>::new(v), Some(d), "{v:?}");
    }
    let diagonal = Dir3::<World>::new(Vec3::new(f32::MAX, f32::MAX, f32::MAX)).unwrap();
    assert!((diagonal.to_vec().length() - 1.0).abs() < 1e-6);
    assert!(diagonal.abs_diff_eq(Dir3::new(Vec3::new(1.0, 1.0, 1.0)).unwrap(), 1e-6));
    assert_eq!(Dir3::<World>::new(Vec3::ZERO), None);
    assert_eq!(Dir3::<World>::new(Vec3::new(f32::INFINITY, 0.0, 0.0)), None);
    assert_eq!(Dir3::<World>::new(Vec3::new(f32::NAN, 1e-40, 0.0)), None);
}

#[test]
fn dir3_normalizes_mixed_magnitudes() {
    let tiny = f32::from_bits(1);
    // Overflowing squared length with a subnormal and an ordinary component.
    let d = Dir3::<World>::new(Vec3::new(f32::MAX, tiny, 1.0)).unwrap();
    assert_eq!(d.x(), 1.0);
    assert_eq!(d.y(), 0.0);
    assert!((d.z() - 1.0 / f32::MAX).abs() <= 1e-45, "{d:?}");
    // Underflowing squared length, components 2¹²⁶ apart in size.
    let d = Dir3::<World>::new(Vec3::new(-1e-20, 1e-40, tiny)).unwrap();
    assert_eq!(d.x(), -1.0);
    assert!((d.y() - 1e-20).abs() < 1e-25, "{d:?}");
    // Just outside the normal range on either side.
    for v in [
        Vec3::new(1.8e19, 1.8e19, 0.0),
        Vec3::new(6e-20, -6e-20, 6e-20),
    ] {
        let d = Dir3::<World>::new(v).unwrap();
        assert!((d.to_vec().length() - 1.0).abs() < 1e-6, "{v:?}");
    }
    // Every subnormal magnitude along one axis gives exactly that axis.
    for bits in [1, 2, 3, 0x7f_ffff, 0x40_0001] {
        let v = Vec3::<World>::new(0.0, -f32::from_bits(bits), 0.0);
        assert_eq!(Dir3::new(v), Some(Dir3::NEG_Y), "{v:?}");
    }
    assert_eq!(
        Dir3::<World>::new(Vec3::new(f32::INFINITY, f32::NAN, 0.0)),
        None
    );
    assert_eq!(
        Dir3::<World>::new(Vec3::new(-f32::INFINITY, 1e-40, 0.0)),
        None
    );
}

proptest! {
    /// Wherever glam's squared length is a normal number, `Dir3::new` is
    /// glam's `try_normalize` bit for bit (the rescale never runs there).
    #[test]
    fn dir3_is_glam_try_normalize_where_the_squared_length_is_normal(
        bits in prop::array::uniform3(any::<u32>()),
    ) {
        let v = glam::Vec3::from(bits.map(f32::from_bits));
        let len2 = v.length_squared();
        prop_assume!((f32::MIN_POSITIVE..f32::INFINITY).contains(&len2));
        let ours = Dir3::<World>::from_glam(v).unwrap().to_glam().to_array();
        let glam = v.try_normalize().unwrap().to_array();
        prop_assert_eq!(ours.map(f32::to_bits), glam.map(f32::to_bits), "{:?}", v);
    }
}

proptest! {
    #[test]
    fn dir3_is_unit_at_every_scale(
        v in prop::array::uniform3(-1.0f32..1.0),
        e in -45i32..38,
    ) {
        let v = glam::Vec3::from(v);
        prop_assume!(v.abs().max_element() > 1e-3);
        let scaled = Vec3::<World>::from_glam(v * 10f32.powi(e));
        prop_assume!(scaled.to_glam().abs().max_element() > 0.0 && scaled.is_finite());
        let d = Dir3::new(scaled).unwrap();
        prop_assert!((d.to_vec().length() - 1.0).abs() < 1e-6);
    }
}

#[test]
fn look_at_works_far_away_and_with_long_up_vectors() {
    let eye = Point3::<World>::new(2e19, 0.0, 0.0);
    let view = Mat4::look_at(eye, Point3::ORIGIN, Vec3::Y).unwrap();
    assert_eq!(view * eye, Point3::ORIGIN);
    // The target lies straight ahead, down -z.
    let ahead = view * Point3::new(1e19, 0.0, 0.0);
    assert!(
        ahead.abs_diff_eq(Point3::new(0.0, 0.0, -1e19), 1e13),
        "{ahead:?}"
    );

    let eye = Point3::<World>::new(0.0, 1.0, 3.0);
    let long = Mat4::look_at(eye, Point3::ORIGIN, Vec3::new(0.0, 1e30, 0.0)).unwrap();
    let short = Mat4::look_at(eye, Point3::ORIGIN, Vec3::Y).unwrap();
    assert!(long.abs_diff_eq(&short, 1e-6));
    let tiny = Mat4::look_at(eye, Point3::ORIGIN, Vec3::new(0.0, 1e-40, 0.0)).unwrap();
    assert!(tiny.abs_diff_eq(&short, 1e-6));
    // Everything finite, for every case.
    assert!(long.is_finite() && tiny.is_finite());
    // Degenerate inputs.
    assert!(Mat4::look_at(eye, eye, Vec3::Y).is_none());
    assert!(Mat4::look_at(Point3::<World>::ORIGIN, Point3::new(0.0, 1.0, 0.0), Vec3::Y).is_none());
    assert!(Mat4::look_at(eye, Point3::ORIGIN, Vec3::ZERO).is_none());
    assert!(Mat4::look_at(eye, Point3::new(f32::NAN, 0.0, 0.0), Vec3::Y).is_none());
}

#[test]
fn look_at_matches_glam_for_ordinary_cameras() {
    let eye = Point3::<World>::new(1.0, 2.0, 5.0);
    let target = Point3::new(-0.5, 0.3, 0.0);
    let ours = Mat4::look_at(eye, target, Vec3::Y).unwrap();
    let glam = glam::camera::rh::view::look_at_mat4(eye.to_glam(), target.to_glam(), glam::Vec3::Y);
    assert!(ours.to_glam().abs_diff_eq(glam, 1e-6));
}

/// A right triangle with legs of length `s` in the z = 0 plane, and rays
/// aimed at its inside and just outside it.
#[test]
fn ray_triangle_at_any_scale() {
    for s in [1e-30f32, 1e-15, 1e-5, 1.0, 1e5, 1e10, 1e15, 1e20, 1e30] {
        let tri = Triangle::new(
            Point3::<World>::new(0.0, 0.0, 0.0),
            Point3::new(s, 0.0, 0.0),
            Point3::new(0.0, s, 0.0),
        );
        let n = tri
            .normal()
            .unwrap_or_else(|| panic!("scale {s}: degenerate"));
        assert!(n.abs_diff_eq(Dir3::Z, 1e-6), "scale {s}");
        let inside = Ray::new(Point3::new(0.25 * s, 0.5 * s, s), Dir3::NEG_Z);
        let hit = inside
            .intersect_triangle(&tri, Culling::BackFaces)
            .unwrap_or_else(|| panic!("scale {s}: missed"));
        assert!((hit.hit.t / s - 1.0).abs() < 1e-5, "scale {s}: {hit:?}");
        assert!((hit.u - 0.25).abs() < 1e-5 && (hit.v - 0.5).abs() < 1e-5);
        let (u, v) = tri
            .barycentric(Point3::new(0.25 * s, 0.5 * s, 0.0))
            .unwrap();
        assert!(
            (u - 0.25).abs() < 1e-5 && (v - 0.5).abs() < 1e-5,
            "scale {s}"
        );
        let outside = Ray::new(Point3::new(0.6 * s, 0.6 * s, s), Dir3::NEG_Z);
        assert!(
            outside
                .intersect_triangle(&tri, Culling::DoubleSided)
                .is_none()
        );
        // Degenerate (collinear) at the same scale.
        let flat = Triangle::new(
            tri.vertices[0],
            tri.vertices[1],
            Point3::new(2.0 * s, 0.0, 0.0),
        );
        assert!(flat.normal().is_none());
        assert!(
            inside
                .intersect_triangle(&flat, Culling::DoubleSided)
                .is_none()
        );
    }
}

#[test]
fn projections_refuse_parameters_that_give_bad_matrices() {
    assert!(Mat4::perspective(rads(1e-39), 1.0, 0.1, 100.0).is_none());
    assert!(Mat4::perspective(degs(60.0), 1e-39, 0.1, 100.0).is_none());
    assert!(Mat4::perspective(degs(60.0), 1.0, 1e-45, 100.0).is_none());
    assert!(Mat4::perspective(degs(60.0), 1.0, 0.1, f32::MAX).is_some_and(|m| m.is_finite()));
    let max = f32::MAX;
    assert!(Mat4::orthographic(-max, max, -1.0, 1.0, 0.1, 10.0).is_none());
    assert!(Mat4::orthographic(-1.0, 1.0, -max, max, 0.1, 10.0).is_none());
    assert!(Mat4::orthographic(-1.0, 1.0, -1.0, 1.0, -max, max).is_none());
    // Whatever is returned is finite and invertible.
    for fov in [1e-30f32, 1e-6, 0.5, 3.1] {
        for aspect in [1e-30f32, 1e-6, 1.0, 1e6, 1e30] {
            if let Some(m) = Mat4::perspective(rads(fov), aspect, 0.01, 1000.0) {
                assert!(m.is_finite(), "fov {fov} aspect {aspect}");
                assert!(m.try_inverse().is_some(), "fov {fov} aspect {aspect}");
            }
        }
    }
    for extent in [1e-30f32, 1e-6, 1.0, 1e30, max] {
        if let Some(m) = Mat4::orthographic(-extent, extent, -1.0, 1.0, 0.1, 10.0) {
            assert!(
                m.is_finite() && m.try_inverse().is_some(),
                "extent {extent}"
            );
        }
    }
}

#[test]
fn unpremultiply_with_a_subnormal_alpha() {
    let c = Color::<PremultipliedRgba>::new(0.0, 0.0, 0.0, 1e-45);
    assert_eq!(
        c.unpremultiply(),
        Some(Color::<LinearRgba>::new(0.0, 0.0, 0.0, 1e-45))
    );
    let c = Color::<PremultipliedRgba>::new(1e-45, 0.0, 1e-45, 1e-45);
    assert_eq!(c.unpremultiply().map(|c| c.r()), Some(1.0));
    // Out of gamut over a subnormal alpha overflows: refused, not infinite.
    let c = Color::<PremultipliedRgba>::new(0.5, 0.0, 0.0, 1e-45);
    assert_eq!(c.unpremultiply(), None);
    assert!(c.unpremultiply_or_transparent().is_finite());
}

#[test]
fn directions_stay_unit_under_a_million_rotations() {
    let r = Rotation::<World>::about(Dir3::new(Vec3::new(0.3, 1.0, -0.2)).unwrap(), degs(0.37));
    let pose: Rigid<World, World> = Rigid::rotate(r);
    let mut by_rotation = Dir3::<World>::new(Vec3::new(1.0, 0.2, 0.5)).unwrap();
    let mut by_rigid = by_rotation;
    let mut reflected = by_rotation;
    for _ in 0..1_000_000 {
        by_rotation = r * by_rotation;
        by_rigid = pose * by_rigid;
        reflected = reflected.reflect(by_rotation);
    }
    for d in [by_rotation, by_rigid, reflected] {
        let err = (d.to_vec().length() - 1.0).abs();
        assert!(err < 1e-6, "{d:?}: |len - 1| = {err}");
    }
    // An orientation's axes are unit too.
    let o = Orientation::<World>::IDENTITY + r;
    assert!((o.forward().to_vec().length() - 1.0).abs() < 1e-6);
}
