//! Property tests for the transform algebra.
//!
//! Tolerances are derived from f32 rounding (`EPS = f32::EPSILON`, about
//! 1.2e-7), scaled by the magnitudes involved and, for inverses, by the
//! condition number of the matrix. Random affine matrices are built from a
//! rotation, a non-uniform scale with |s| in [0.25, 4] (so the condition
//! number is at most 16) and a translation in [-10, 10]³.

use glam::Vec3 as GVec3;
use proptest::prelude::*;
use typed_math::prelude::*;

typed_math::frame! {
    struct A;
    struct B;
    struct C;
    struct D;
}

const EPS: f32 = f32::EPSILON;
const SCALE_MIN: f32 = 0.25;
const SCALE_MAX: f32 = 4.0;
const TRANSLATION_MAX: f32 = 10.0;

// ---------------------------------------------------------------------------
// Strategies.

fn coord(max: f32) -> impl Strategy<Value = f32> {
    -max..=max
}

fn gvec3(max: f32) -> impl Strategy<Value = GVec3> {
    (coord(max), coord(max), coord(max)).prop_map(|(x, y, z)| GVec3::new(x, y, z))
}

fn point<F: Frame>(max: f32) -> impl Strategy<Value = Point3<F>> {
    gvec3(max).prop_map(Point3::from_glam)
}

fn vector<F: Frame>(max: f32) -> impl Strategy<Value = Vec3<F>> {
    gvec3(max).prop_map(Vec3::from_glam)
}

/// A unit direction, uniform enough for testing (rejects near-zero draws).
fn dir<F: Frame>() -> impl Strategy<Value = Dir3<F>> {
    gvec3(1.0)
        .prop_filter("too short to normalize reliably", |v| v.length() > 0.1)
        .prop_map(|v| Dir3::new(Vec3::from_glam(v)).unwrap())
}

fn angle() -> impl Strategy<Value = Angle> {
    (-core::f32::consts::PI..=core::f32::consts::PI).prop_map(rads)
}

fn rotation<F: Frame>() -> impl Strategy<Value = Rotation<F>> {
    (dir::<F>(), angle()).prop_map(|(axis, a)| Rotation::about(axis, a))
}

fn orientation<F: Frame>() -> impl Strategy<Value = Orientation<F>> {
    rotation::<F>().prop_map(Orientation::from_rotation)
}

/// A scale factor with |s| in [SCALE_MIN, SCALE_MAX] and either sign.
fn scale_factor() -> impl Strategy<Value = f32> {
    (SCALE_MIN..=SCALE_MAX, any::<bool>()).prop_map(|(s, neg)| if neg { -s } else { s })
}

/// A well-conditioned affine map: non-uniform scale, then rotation, then
/// translation. Condition number of the linear part ≤ SCALE_MAX / SCALE_MIN.
fn affine<S: Frame, T: Frame>() -> impl Strategy<Value = Mat4<S, T>> {
    (
        (scale_factor(), scale_factor(), scale_factor()),
        dir::<T>(),
        angle(),
        vector::<T>(TRANSLATION_MAX),
    )
        .prop_map(|((sx, sy, sz), axis, a, t)| {
            Mat4::scale(sx, sy, sz)
                .then_rotate(axis, a)
                .then_translate(t)
        })
}

fn rigid<S: Frame, T: Frame>() -> impl Strategy<Value = Rigid<S, T>> {
    (rotation::<T>(), vector::<T>(TRANSLATION_MAX)).prop_map(|(r, t)| Rigid::new(r, t))
}

// ---------------------------------------------------------------------------
// Comparison helpers.

const CONDITION: f32 = SCALE_MAX / SCALE_MIN;

/// Element-wise |a - b| ≤ tol.
fn assert_mat_close(a: glam::Mat4, b: glam::Mat4, tol: f32) -> Result<(), TestCaseError> {
    let worst = (a - b)
        .to_cols_array()
        .iter()
        .fold(0.0f32, |m, d| m.max(d.abs()));
    prop_assert!(
        worst <= tol,
        "max element difference {worst:e} > {tol:e}\n{a:?}\n{b:?}"
    );
    Ok(())
}

fn abs_mat(m: glam::Mat4) -> glam::Mat4 {
    glam::Mat4::from_cols_array(&m.to_cols_array().map(f32::abs))
}

/// Component-wise |a - b| ≤ tol.
fn assert_vec_close(a: GVec3, b: GVec3, tol: f32) -> Result<(), TestCaseError> {
    let worst = (a - b).abs().max_element();
    prop_assert!(
        worst <= tol,
        "{a:?} vs {b:?}: difference {worst:e} > {tol:e}"
    );
    Ok(())
}

/// Quaternions equal up to sign, component-wise within tol.
fn assert_quat_close(a: glam::Quat, b: glam::Quat, tol: f32) -> Result<(), TestCaseError> {
    let d = (a - b).length().min((a + b).length());
    prop_assert!(d <= tol, "{a:?} vs {b:?}: distance {d:e} > {tol:e}");
    Ok(())
}

// ---------------------------------------------------------------------------
// Properties.

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    /// `m.then(m⁻¹)` and `m⁻¹.then(m)` are the identity. The linear part of
    /// an inverse is accurate to about κ·EPS; the translation column of the
    /// products is a sum of terms of size κ·|t|, hence the (1 + |t|) factor.
    #[test]
    fn inverse_composed_with_matrix_is_identity(m in affine::<A, B>()) {
        let inv = m.try_inverse().expect("well-conditioned matrix must invert");
        let t = m.to_glam().w_axis.truncate().abs().max_element();
        let tol = 4.0 * CONDITION * EPS * (1.0 + t);
        assert_mat_close(m.then(inv).to_glam(), glam::Mat4::IDENTITY, tol)?;
        assert_mat_close(inv.then(m).to_glam(), glam::Mat4::IDENTITY, tol)?;
    }

    /// Matrix products associate up to rounding: each element of a product
    /// of three 4×4 matrices has error ≤ ~2·4·EPS·(|a||b||c|)ᵢⱼ.
    #[test]
    fn composition_is_associative(
        a in affine::<A, B>(),
        b in affine::<B, C>(),
        c in affine::<C, D>(),
    ) {
        let left = a.then(b).then(c).to_glam();
        let right = a.then(b.then(c)).to_glam();
        let bound = abs_mat(c.to_glam()) * abs_mat(b.to_glam()) * abs_mat(a.to_glam());
        let l = left.to_cols_array();
        let r = right.to_cols_array();
        let e = bound.to_cols_array();
        for i in 0..16 {
            let tol = 16.0 * EPS * e[i];
            prop_assert!(
                (l[i] - r[i]).abs() <= tol,
                "element {i}: {} vs {} (tol {tol:e})", l[i], r[i]
            );
        }
        // `then`, `compose` and `*` are the same operation.
        prop_assert_eq!(a.then(b), b.compose(a));
        prop_assert_eq!(a.then(b), b * a);
    }

    /// `(p + v) - p ≈ v`: two roundings, each ≤ EPS/2 of |p| + |v|.
    #[test]
    fn point_plus_vector_minus_point_is_vector(
        p in point::<World>(1.0e4),
        v in vector::<World>(1.0e4),
    ) {
        let back = (p + v) - p;
        let tol = (p.to_glam().abs() + v.to_glam().abs()) * EPS;
        let err = (back - v).to_glam().abs();
        prop_assert!(err.cmple(tol).all(), "{back:?} vs {v:?}, err {err:?} > {tol:?}");
        // `p + (q - p)` comes back to q in the same way.
        let q = p + v;
        let err = ((p + (q - p)) - q).to_glam().abs();
        let tol = (p.to_glam().abs() + q.to_glam().abs()) * EPS;
        prop_assert!(err.cmple(tol).all());
    }

    /// Under a non-uniform scale the normal matrix keeps normals
    /// perpendicular to tangents (while the point matrix would not): the
    /// cosine of the angle between the transformed normal and the
    /// transformed tangent stays at rounding level (∝ κ·EPS).
    #[test]
    fn normal_matrix_keeps_normals_perpendicular(
        m in affine::<Model, World>(),
        n in dir::<Model>(),
        w in dir::<Model>(),
    ) {
        let tangent = n.to_vec().cross(w.to_vec());
        prop_assume!(tangent.length() > 0.1);
        let nm = m.normal_matrix().expect("invertible");
        let n2 = nm * n.to_normal();
        let t2 = m * tangent;
        let cos = n2.dot(t2) / (n2.length() * t2.length());
        prop_assert!(cos.abs() <= 4.0 * CONDITION * EPS, "cos = {cos:e}");
    }

    /// `Rigid` agrees with its `Mat4`: inverse, composition, and application
    /// to points.
    #[test]
    fn rigid_matches_mat4(
        r in rigid::<A, B>(),
        s in rigid::<B, C>(),
        p in point::<A>(10.0),
    ) {
        let scale = 1.0 + 2.0 * TRANSLATION_MAX + 10.0;
        let tol = 16.0 * EPS * scale;
        let inv_mat = r.to_mat4().try_inverse().unwrap();
        assert_mat_close(r.inverse().to_mat4().to_glam(), inv_mat.to_glam(), tol)?;
        let composed = r.then(s);
        assert_mat_close(
            composed.to_mat4().to_glam(),
            r.to_mat4().then(s.to_mat4()).to_glam(),
            tol,
        )?;
        prop_assert_eq!(s.compose(r), composed);
        prop_assert_eq!(s * r, composed);
        // Applied to a point.
        assert_vec_close((composed * p).to_glam(), (s * (r * p)).to_glam(), tol)?;
        assert_vec_close((composed * p).to_glam(), (r.to_mat4().then(s.to_mat4()) * p).to_glam(), tol)?;
        assert_vec_close((r.inverse() * (r * p)).to_glam(), p.to_glam(), tol)?;
        assert_vec_close((r.to_mat4() * p).to_glam(), (r * p).to_glam(), tol)?;
    }

    /// `o + (p - o) == p` for orientations (up to quaternion sign and
    /// rounding) and for points (up to rounding of |o| + |p|).
    #[test]
    fn difference_then_offset_round_trips(
        o in orientation::<World>(),
        p in orientation::<World>(),
        a in point::<World>(100.0),
        b in point::<World>(100.0),
    ) {
        assert_quat_close((o + (p - o)).to_glam(), p.to_glam(), 8.0 * EPS)?;
        // Rotation composition inverts too: (r - q) + q == r.
        let (r, q) = (p - o, o - p);
        assert_quat_close(Linear::add(Linear::sub(r, q), q).to_glam(), r.to_glam(), 16.0 * EPS)?;
        let tol = 2.0 * EPS * (a.to_glam().abs() + b.to_glam().abs()).max_element();
        assert_vec_close((a + (b - a)).to_glam(), b.to_glam(), tol)?;
    }

    /// `lerp(a, b, 0) == a` exactly and `lerp(a, b, 1) ≈ b`, for points,
    /// vectors and orientations (slerp).
    #[test]
    fn lerp_endpoints(
        a in point::<World>(100.0),
        b in point::<World>(100.0),
        u in vector::<World>(100.0),
        v in vector::<World>(100.0),
        o in orientation::<World>(),
        q in orientation::<World>(),
    ) {
        prop_assert_eq!(lerp(a, b, 0.0), a);
        let tol = 2.0 * EPS * (a.to_glam().abs() + b.to_glam().abs()).max_element();
        assert_vec_close(lerp(a, b, 1.0).to_glam(), b.to_glam(), tol)?;

        // Vector lerp goes through `Linear::sub` (= a + (b + a·(-1))·t).
        prop_assert_eq!(lerp(u, v, 0.0), u);
        let tol = 2.0 * EPS * (u.to_glam().abs() + v.to_glam().abs()).max_element();
        assert_vec_close(lerp(u, v, 1.0).to_glam(), v.to_glam(), tol)?;

        assert_quat_close(lerp(o, q, 0.0).to_glam(), o.to_glam(), 8.0 * EPS)?;
        // slerp at t = 1 recomputes the full rotation through sin/acos.
        assert_quat_close(lerp(o, q, 1.0).to_glam(), q.to_glam(), 1.0e-5)?;
    }

    /// `look_at` maps the eye to the origin, the target onto the -z axis at
    /// its distance, and the up vector into the upper half of the y-z plane.
    #[test]
    fn look_at_maps_eye_and_target(
        eye in point::<World>(100.0),
        offset in vector::<World>(100.0),
        up in dir::<World>(),
    ) {
        let dist = offset.length();
        prop_assume!(dist > 1.0e-2);
        // Keep `up` at least ~6° away from the view direction.
        prop_assume!(offset.cross(up.to_vec()).length() > 0.1 * dist);
        let target = eye + offset;
        let view: Mat4<World, View> = Mat4::look_at(eye, target, up.to_vec()).unwrap();
        let scale = eye.to_glam().abs().max_element() + target.to_glam().abs().max_element();
        let tol = 16.0 * EPS * scale;
        assert_vec_close((view * eye).to_glam(), GVec3::ZERO, tol)?;
        assert_vec_close((view * target).to_glam(), GVec3::new(0.0, 0.0, -dist), tol)?;
        let up_view = view * up.to_vec();
        prop_assert!(up_view.x().abs() <= 16.0 * EPS, "up.x = {}", up_view.x());
        prop_assert!(up_view.y() > 0.0);
    }

    /// `perspective` maps the near plane to depth 0 and the far plane to 1,
    /// and a point at the frustum's (u, v) fraction of the half extents to
    /// NDC (u, v).
    #[test]
    fn perspective_maps_near_to_0_and_far_to_1(
        fov_degs in 10.0f32..170.0,
        aspect in 0.25f32..4.0,
        near in 0.01f32..10.0,
        ratio in 1.5f32..1000.0,
        u in -1.0f32..=1.0,
        v in -1.0f32..=1.0,
    ) {
        let far = near * ratio;
        let proj = Mat4::perspective(degs(fov_degs), aspect, near, far).unwrap();
        let half_h = (degs(fov_degs) * 0.5).tan();
        for (depth, expected) in [(near, 0.0), (far, 1.0)] {
            let p = Point3::<View>::new(u * depth * half_h * aspect, v * depth * half_h, -depth);
            let clip = proj * p;
            prop_assert!((clip.w() - depth).abs() <= 4.0 * EPS * depth);
            let ndc = clip.perspective_divide().unwrap();
            // Depth: A·z + B over w, with |A|, |B/w| ≲ far/(far - near).
            let depth_tol = 16.0 * EPS * ratio / (ratio - 1.0);
            prop_assert!(
                (ndc.z() - expected).abs() <= depth_tol,
                "depth {} at {depth} (near {near}, far {far})", ndc.z()
            );
            prop_assert!((ndc.x() - u).abs() <= 16.0 * EPS, "x {} vs {u}", ndc.x());
            prop_assert!((ndc.y() - v).abs() <= 16.0 * EPS, "y {} vs {v}", ndc.y());
        }
    }

    /// The viewport maps NDC to pixels with x = (ndc.x + 1)/2·w,
    /// y = (1 − ndc.y)/2·h, z unchanged: NDC corners land on pixel corners.
    #[test]
    fn viewport_maps_ndc_to_pixels(
        w in 1.0f32..8192.0,
        h in 1.0f32..8192.0,
        x in -1.0f32..=1.0,
        y in -1.0f32..=1.0,
        z in 0.0f32..=1.0,
    ) {
        let vp = Mat4::viewport(w, h);
        let tol = 4.0 * EPS * w.max(h);
        for (ndc, pixel) in [
            ((-1.0, 1.0), (0.0, 0.0)),
            ((1.0, 1.0), (w, 0.0)),
            ((-1.0, -1.0), (0.0, h)),
            ((1.0, -1.0), (w, h)),
        ] {
            let s = vp * Point3::<Ndc>::new(ndc.0, ndc.1, z);
            assert_vec_close(s.to_glam(), GVec3::new(pixel.0, pixel.1, z), tol)?;
        }
        let s = vp * Point3::<Ndc>::new(x, y, z);
        let expected = GVec3::new((x + 1.0) / 2.0 * w, (1.0 - y) / 2.0 * h, z);
        assert_vec_close(s.to_glam(), expected, tol)?;
    }
}

/// The point matrix does tilt normals under non-uniform scale, so the
/// normal-matrix property above is not vacuous.
#[test]
fn point_matrix_would_tilt_normals() {
    let squash: Mat4<Model, World> = Mat4::scale(1.0, 0.25, 1.0);
    let n = Vec3::<Model>::new(1.0, 1.0, 0.0);
    let t = Vec3::<Model>::new(1.0, -1.0, 0.0);
    assert!((squash * n).dot(squash * t).abs() > 0.5);
    let n2 = squash.normal_matrix().unwrap() * n.to_normal();
    assert!(n2.dot(squash * t).abs() < 1e-6);
}

#[test]
fn rotation_angles_are_accurate_near_zero_and_unproject_inverts_projection() {
    use typed_math::{Dir3, Rotation, World, degs};
    for deg in [1e-3f32, 0.01, 0.1, 1.0, 90.0, 179.0] {
        let r = Rotation::<World>::about(Dir3::Z, degs(deg));
        let got = r.angle().as_degs();
        assert!(
            (got - deg).abs() <= 1e-3 * deg.max(1.0),
            "{deg}° reported as {got}°"
        );
        assert!(!r.abs_diff_eq(Rotation::IDENTITY, degs(deg * 0.5)));
        assert!(r.abs_diff_eq(Rotation::IDENTITY, degs(deg * 1.01)));
    }
    // A projection cannot be inverted into something that skips the divide,
    // but unproject recovers view-space points exactly enough.
    let proj = typed_math::Mat4::perspective(degs(50.0), 1.3, 0.1, 100.0).unwrap();
    for p in [
        typed_math::Point3::<typed_math::View>::new(0.0, 0.0, -0.2),
        typed_math::Point3::new(3.0, -1.0, -40.0),
    ] {
        let ndc = (proj * p).perspective_divide().unwrap();
        let back = proj.unproject(ndc).unwrap();
        assert!(
            back.abs_diff_eq(p, 1e-3 * p.to_vec().length()),
            "{p:?} -> {back:?}"
        );
    }
}
