//! Affine transforms and projections between frames, as 4×4 matrices.

use core::marker::PhantomData;

use crate::transform::impl_tagged_matrix;
use crate::{
    AffineFrame, Angle, Clip, ClipOf, ClipPointOf, Dir3, Mat3, Ndc, NdcOf, NormalMatrix, Point3,
    Screen, ScreenOf, Transform, Vec3, View,
};

/// A transform from frame `S` to frame `D`, stored as a column-major 4×4
/// matrix (column vectors, `M * v`).
///
/// For an affine destination frame it is an affine map: points move,
/// vectors ignore the translation, and normals go through
/// [`normal_matrix`](Mat4::normal_matrix). With `D = Clip` it is a
/// projection, which applies to points only and yields a [`ClipPointOf`](crate::ClipPointOf).
///
/// Frame-generic constructors and the `then_*` builder methods let a chain of
/// steps be typed once, at the end, with no intermediate frame spelled out:
///
/// ```
/// use typed_math::prelude::*;
/// let camera: Mat4<World, View> =
///     Mat4::look_at(Point3::new(0.0, 0.0, 5.0), Point3::ORIGIN, Vec3::Y).unwrap();
/// let model_view: Mat4<Model, View> = Mat4::rotate_z(degs(90.0))
///     .then_translate(Vec3::new(1.0, 0.0, 0.0))
///     .then(camera);
/// let p = model_view * Point3::<Model>::new(1.0, 0.0, 0.0);
/// assert!(p.abs_diff_eq(Point3::new(1.0, 1.0, -5.0), 1e-5));
/// ```
#[repr(transparent)]
pub struct Mat4<S, D>(
    pub(crate) glam::Mat4,
    pub(crate) PhantomData<fn() -> (S, D)>,
);

impl_tagged_matrix!(Mat4, glam::Mat4);

impl<S, D> Mat4<S, D> {
    /// A translation by `v`, expressed in the destination frame.
    #[inline]
    pub fn translate(v: Vec3<D>) -> Self {
        Self::from_glam(glam::Mat4::from_translation(v.0))
    }
    /// A scale along the axes.
    #[inline]
    pub fn scale(x: f32, y: f32, z: f32) -> Self {
        Self::from_glam(glam::Mat4::from_scale(glam::Vec3::new(x, y, z)))
    }
    /// The same scale along every axis.
    #[inline]
    pub fn uniform_scale(s: f32) -> Self {
        Self::scale(s, s, s)
    }
    /// A rotation about the x axis (counter-clockwise looking down the axis
    /// towards the origin).
    #[inline]
    pub fn rotate_x(angle: Angle) -> Self {
        Self::from_glam(glam::Mat4::from_rotation_x(angle.as_rads()))
    }
    /// A rotation about the y axis.
    #[inline]
    pub fn rotate_y(angle: Angle) -> Self {
        Self::from_glam(glam::Mat4::from_rotation_y(angle.as_rads()))
    }
    /// A rotation about the z axis.
    #[inline]
    pub fn rotate_z(angle: Angle) -> Self {
        Self::from_glam(glam::Mat4::from_rotation_z(angle.as_rads()))
    }
    /// A rotation about a unit axis through the origin.
    #[inline]
    pub fn rotate(axis: Dir3<D>, angle: Angle) -> Self {
        Self::from_glam(glam::Mat4::from_axis_angle(axis.0, angle.as_rads()))
    }
    /// A rotation from Euler angles applied in the explicit `order`
    /// (see [`EulerOrder`](crate::EulerOrder)).
    #[inline]
    pub fn from_euler(order: crate::EulerOrder, a: Angle, b: Angle, c: Angle) -> Self {
        Self::from_glam(glam::Mat4::from_euler(
            order,
            a.as_rads(),
            b.as_rads(),
            c.as_rads(),
        ))
    }
    /// The affine map `v ↦ linear * v + translation`.
    #[inline]
    pub fn from_linear(linear: Mat3<S, D>, translation: Vec3<D>) -> Self {
        let mut m = glam::Mat4::from_mat3(linear.0);
        m.w_axis = translation.0.extend(1.0);
        Self::from_glam(m)
    }
    /// The linear (upper-left 3×3) part.
    #[inline]
    pub fn linear(&self) -> Mat3<S, D>
    where
        D: AffineFrame,
    {
        Mat3::from_glam(glam::Mat3::from_mat4(self.0))
    }
    /// Follows `self` with a translation by `v` in the destination frame.
    #[inline]
    pub fn then_translate(self, v: Vec3<D>) -> Self {
        Self::from_glam(glam::Mat4::from_translation(v.0) * self.0)
    }
    /// Follows `self` with a scale along the destination frame's axes.
    #[inline]
    pub fn then_scale(self, x: f32, y: f32, z: f32) -> Self {
        Self::from_glam(glam::Mat4::from_scale(glam::Vec3::new(x, y, z)) * self.0)
    }
    /// Follows `self` with a rotation about the destination frame's x axis.
    #[inline]
    pub fn then_rotate_x(self, angle: Angle) -> Self {
        Self::from_glam(glam::Mat4::from_rotation_x(angle.as_rads()) * self.0)
    }
    /// Follows `self` with a rotation about the destination frame's y axis.
    #[inline]
    pub fn then_rotate_y(self, angle: Angle) -> Self {
        Self::from_glam(glam::Mat4::from_rotation_y(angle.as_rads()) * self.0)
    }
    /// Follows `self` with a rotation about the destination frame's z axis.
    #[inline]
    pub fn then_rotate_z(self, angle: Angle) -> Self {
        Self::from_glam(glam::Mat4::from_rotation_z(angle.as_rads()) * self.0)
    }
    /// Follows `self` with a rotation about a unit axis of the destination
    /// frame.
    #[inline]
    pub fn then_rotate(self, axis: Dir3<D>, angle: Angle) -> Self {
        Self::from_glam(glam::Mat4::from_axis_angle(axis.0, angle.as_rads()) * self.0)
    }
    /// Determinant of the matrix.
    #[inline]
    pub fn determinant(&self) -> f32 {
        self.0.determinant()
    }
    /// The inverse transform `D → S`, or `None` if the matrix is singular
    /// or not finite.
    ///
    /// Singularity is judged relative to the scale of each column: every
    /// column is scaled to a largest magnitude of one, and the matrix is
    /// singular when those columns span less than 10⁻⁶ of the volume that
    /// columns of their lengths can span. So any uniform or per-axis scale
    /// whose inverse `f32` can represent is invertible, and a matrix with
    /// (nearly) linearly dependent columns is not, whatever its determinant
    /// rounds to.
    ///
    /// ```
    /// use typed_math::{Mat4, Model, Point3, Vec3, World};
    /// let m: Mat4<Model, World> = Mat4::translate(Vec3::new(1.0, 2.0, 3.0));
    /// let back: Mat4<World, Model> = m.try_inverse().unwrap();
    /// assert_eq!(back * Point3::new(1.0, 2.0, 3.0), Point3::ORIGIN);
    /// assert!(Mat4::<Model, World>::scale(1.0, 0.0, 1.0).try_inverse().is_none());
    /// assert!(Mat4::<Model, World>::uniform_scale(1e-20).try_inverse().is_some());
    /// ```
    #[inline]
    pub fn try_inverse(&self) -> Option<Mat4<D, S>> {
        crate::inverse::inverse_mat4(self.0).map(Mat4::from_glam)
    }
    /// The inverse-transpose of the linear part, which carries normals from
    /// `S` to `D`; `None` if the linear part is singular.
    #[inline]
    pub fn normal_matrix(&self) -> Option<NormalMatrix<S, D>>
    where
        S: crate::AffineFrame,
        D: crate::AffineFrame,
    {
        self.linear().normal_matrix()
    }
}

/// Smallest sine of the angle between `up` and the view direction that
/// [`Mat4::look_at`] accepts.
const LOOK_AT_MIN_SIN: f32 = 1e-6;

impl<S, V: AffineFrame> Mat4<S, V> {
    /// The view transform of a camera whose view frame is `V` (any frame
    /// declared with [`frame!`](crate::frame), e.g. a light's `LightView`):
    /// at `eye`, looking at `target`, with `up` roughly up (right-handed:
    /// the camera looks down -z of `V`). [`look_at`](Mat4::look_at) is this
    /// for the default camera's [`View`]. `None` if `eye == target`, `up` is parallel to the view
    /// direction (the sine of the angle between them below 10⁻⁶), or any
    /// input is not finite.
    ///
    /// Works at any finite scale: an eye far from the origin or an `up`
    /// vector of any non-zero length.
    ///
    /// ```
    /// use typed_math::{frame, Mat4, Point3, Vec3, World};
    /// frame!(pub struct LightView;);
    /// let light = Point3::<World>::new(0.0, 10.0, 0.0);
    /// let light_view: Mat4<World, LightView> =
    ///     Mat4::camera_look_at(light, Point3::ORIGIN, Vec3::Z).unwrap();
    /// assert!((light_view * Point3::ORIGIN).abs_diff_eq(Point3::new(0.0, 0.0, -10.0), 1e-5));
    /// ```
    #[inline]
    pub fn camera_look_at(eye: Point3<S>, target: Point3<S>, up: Vec3<S>) -> Option<Self> {
        if !(eye.is_finite() && target.is_finite()) {
            return None;
        }
        // Every step goes through `Dir3::new`, which normalizes over the
        // whole finite range (glam's `look_at` squares the inputs first).
        let f = (target - eye).normalize()?;
        let up = up.normalize()?;
        let side = f.to_vec().cross(up.to_vec());
        let not_parallel = side.length_squared() >= LOOK_AT_MIN_SIN * LOOK_AT_MIN_SIN;
        if !not_parallel {
            return None;
        }
        let s = side.normalize()?;
        let u = s.to_vec().cross(f.to_vec());
        let (s, u, f) = (s.0, u.0, f.0);
        let e = eye.0;
        let m = glam::Mat4::from_cols(
            glam::Vec4::new(s.x, u.x, -f.x, 0.0),
            glam::Vec4::new(s.y, u.y, -f.y, 0.0),
            glam::Vec4::new(s.z, u.z, -f.z, 0.0),
            glam::Vec4::new(-s.dot(e), -u.dot(e), f.dot(e), 1.0),
        );
        m.is_finite().then(|| Self::from_glam(m))
    }
}

impl<S> Mat4<S, View> {
    /// The view transform of the default camera at `eye` looking at
    /// `target`, with `up` roughly up (right-handed: the camera looks down
    /// -z of [`View`]). `None` if `eye == target`, `up` is (nearly)
    /// parallel to the view direction, or any input is not finite; see
    /// [`camera_look_at`](Mat4::camera_look_at) for other cameras.
    ///
    /// Works at any finite scale: an eye far from the origin or an `up`
    /// vector of any non-zero length.
    ///
    /// ```
    /// use typed_math::{Mat4, Point3, Vec3, World};
    /// let eye = Point3::<World>::new(2e19, 0.0, 0.0);
    /// let view = Mat4::look_at(eye, Point3::ORIGIN, Vec3::new(0.0, 1e30, 0.0)).unwrap();
    /// assert_eq!(view * eye, Point3::ORIGIN);
    /// assert!(Mat4::look_at(eye, Point3::ORIGIN, Vec3::X).is_none());
    /// ```
    #[inline]
    pub fn look_at(eye: Point3<S>, target: Point3<S>, up: Vec3<S>) -> Option<Self> {
        Self::camera_look_at(eye, target, up)
    }
}

impl<V: AffineFrame> Mat4<V, ClipOf<V>> {
    /// Right-handed perspective projection of the camera whose view frame is
    /// `V`, into that camera's own clip space, with depth in [0, 1]
    /// (near → 0, far → 1). `None` unless `0 < fov_y < 180°`,
    /// `aspect > 0` and `0 < near < far`, all finite, and the matrix they
    /// give is finite and invertible in `f32` (a field of view or an aspect
    /// ratio so small that `1 / tan(fov / 2) / aspect` overflows is
    /// refused, never returned as infinities).
    ///
    /// ```
    /// use typed_math::{rads, degs, Mat4};
    /// assert!(Mat4::perspective(degs(60.0), 16.0 / 9.0, 0.1, 100.0).is_some());
    /// assert!(Mat4::perspective(rads(1e-39), 1.0, 0.1, 100.0).is_none());
    /// assert!(Mat4::perspective(degs(60.0), 1e-39, 0.1, 100.0).is_none());
    /// ```
    #[inline]
    pub fn camera_perspective(fov_y: Angle, aspect: f32, near: f32, far: f32) -> Option<Self> {
        let fov = fov_y.as_rads();
        let ok = fov > 0.0
            && fov < core::f32::consts::PI
            && aspect > 0.0
            && aspect.is_finite()
            && near > 0.0
            && far > near
            && far.is_finite();
        if !ok {
            return None;
        }
        let m = glam::camera::rh::proj::directx::perspective(fov, aspect, near, far);
        // x and y scales, depth scale and depth offset: each must be a
        // normal number, or the projection is singular or imprecise.
        let key = [m.x_axis.x, m.y_axis.y, m.z_axis.z, m.w_axis.z];
        key.iter()
            .all(|v| v.is_normal())
            .then(|| Self::from_glam(m))
    }
    /// Right-handed orthographic projection of the camera whose view frame
    /// is `V`, into that camera's own clip space, with depth in [0, 1], of
    /// the box
    /// `[left, right] × [bottom, top] × [-far, -near]` in view space.
    /// `None` for empty or non-finite boxes, and for boxes whose extent
    /// overflows or underflows `f32` (`orthographic(-f32::MAX, f32::MAX,
    /// ...)` would be a singular matrix).
    ///
    /// ```
    /// use typed_math::Mat4;
    /// assert!(Mat4::orthographic(-2.0, 2.0, -1.0, 1.0, 0.1, 10.0).is_some());
    /// assert!(Mat4::orthographic(-f32::MAX, f32::MAX, -1.0, 1.0, 0.1, 10.0).is_none());
    /// ```
    #[inline]
    pub fn camera_orthographic(
        left: f32,
        right: f32,
        bottom: f32,
        top: f32,
        near: f32,
        far: f32,
    ) -> Option<Self> {
        let finite = [left, right, bottom, top, near, far]
            .iter()
            .all(|v| v.is_finite());
        let ok = finite && right > left && top > bottom && far > near;
        if !ok {
            return None;
        }
        let m = glam::camera::rh::proj::directx::orthographic(left, right, bottom, top, near, far);
        // The three scales must be normal numbers (an extent that overflows
        // gives a zero scale), and the offsets finite.
        let scales_ok = [m.x_axis.x, m.y_axis.y, m.z_axis.z]
            .iter()
            .all(|v| v.is_normal());
        (scales_ok && m.is_finite()).then(|| Self::from_glam(m))
    }
}

impl Mat4<View, Clip> {
    /// [`camera_perspective`](Mat4::camera_perspective) for the default
    /// camera: `View` to `Clip`.
    ///
    /// ```
    /// use typed_math::{degs, Mat4};
    /// assert!(Mat4::perspective(degs(60.0), 16.0 / 9.0, 0.1, 100.0).is_some());
    /// assert!(Mat4::perspective(degs(180.0), 1.0, 0.1, 100.0).is_none());
    /// ```
    #[inline]
    pub fn perspective(fov_y: Angle, aspect: f32, near: f32, far: f32) -> Option<Self> {
        Self::camera_perspective(fov_y, aspect, near, far)
    }
    /// [`camera_orthographic`](Mat4::camera_orthographic) for the default
    /// camera: `View` to `Clip`.
    #[inline]
    pub fn orthographic(
        left: f32,
        right: f32,
        bottom: f32,
        top: f32,
        near: f32,
        far: f32,
    ) -> Option<Self> {
        Self::camera_orthographic(left, right, bottom, top, near, far)
    }
}

impl<S: AffineFrame, V> Mat4<S, ClipOf<V>> {
    /// The point of frame `S` that this projection maps to `ndc` (depth
    /// included): the inverse projection followed by the divide, for picking
    /// and for rays through pixels. `None` if the projection is singular or
    /// the point is at infinity. Inverts the matrix on every call.
    ///
    /// ```
    /// use typed_math::{degs, Mat4, Point3, View};
    /// let proj = Mat4::perspective(degs(60.0), 1.5, 0.1, 100.0).unwrap();
    /// let p = Point3::<View>::new(0.3, -0.2, -2.0);
    /// let ndc = (proj * p).perspective_divide().unwrap();
    /// assert!(proj.unproject(ndc).unwrap().abs_diff_eq(p, 1e-4));
    /// ```
    pub fn unproject(&self, ndc: Point3<NdcOf<V>>) -> Option<Point3<S>> {
        let h = crate::inverse::inverse_mat4(self.0)? * ndc.0.extend(1.0);
        let p = h.truncate() / h.w;
        (h.w != 0.0 && p.is_finite()).then(|| Point3::from_glam(p))
    }
}

impl Mat4<Ndc, Screen> {
    /// The viewport transform of a `width × height` framebuffer:
    /// `x = (ndc.x + 1) / 2 · width`, `y = (1 − ndc.y) / 2 · height`,
    /// `z = ndc.z`, with the origin at the top-left corner. For the default
    /// camera; [`camera_viewport`](Mat4::camera_viewport) for another.
    ///
    /// ```
    /// use typed_math::{Mat4, Point3};
    /// let vp = Mat4::viewport(640.0, 480.0);
    /// assert_eq!(vp * Point3::new(-1.0, 1.0, 0.25), Point3::new(0.0, 0.0, 0.25));
    /// assert_eq!(vp * Point3::new(1.0, -1.0, 1.0), Point3::new(640.0, 480.0, 1.0));
    /// ```
    #[inline]
    pub fn viewport(width: f32, height: f32) -> Self {
        Self::camera_viewport(width, height)
    }
    /// The viewport transform of the `width × height` rectangle whose
    /// top-left corner is at `(x, y)` pixels.
    #[inline]
    pub fn viewport_at(x: f32, y: f32, width: f32, height: f32) -> Self {
        Self::camera_viewport_at(x, y, width, height)
    }
}

impl<V> Mat4<NdcOf<V>, ScreenOf<V>> {
    /// [`viewport`](Mat4::viewport) for the camera whose view frame is `V`
    /// (a shadow map's texels, a second viewport): its pixels are
    /// `Point3<ScreenOf<V>>` and do not mix with the main camera's.
    ///
    /// ```
    /// use typed_math::{frame, Mat4, NdcOf, Point3, ScreenOf};
    /// frame!(pub struct LightView;);
    /// let texels = Mat4::<NdcOf<LightView>, ScreenOf<LightView>>::camera_viewport(1024.0, 1024.0);
    /// let centre: Point3<ScreenOf<LightView>> = texels * Point3::new(0.0, 0.0, 0.5);
    /// assert_eq!(centre, Point3::new(512.0, 512.0, 0.5));
    /// ```
    #[inline]
    pub fn camera_viewport(width: f32, height: f32) -> Self {
        Self::camera_viewport_at(0.0, 0.0, width, height)
    }
    /// [`viewport_at`](Mat4::viewport_at) for the camera whose view frame is `V`.
    #[inline]
    pub fn camera_viewport_at(x: f32, y: f32, width: f32, height: f32) -> Self {
        let (hw, hh) = (0.5 * width, 0.5 * height);
        Self::from_glam(glam::Mat4::from_cols(
            glam::Vec4::new(hw, 0.0, 0.0, 0.0),
            glam::Vec4::new(0.0, -hh, 0.0, 0.0),
            glam::Vec4::new(0.0, 0.0, 1.0, 0.0),
            glam::Vec4::new(x + hw, y + hh, 0.0, 1.0),
        ))
    }
}

impl<S: AffineFrame, D: AffineFrame> Transform<Point3<S>> for Mat4<S, D> {
    type Output = Point3<D>;
    #[inline(always)]
    fn transform(&self, p: Point3<S>) -> Point3<D> {
        Point3::from_glam(self.0.transform_point3(p.0))
    }
}

impl<S: AffineFrame, D: AffineFrame> Transform<Vec3<S>> for Mat4<S, D> {
    type Output = Vec3<D>;
    #[inline(always)]
    fn transform(&self, v: Vec3<S>) -> Vec3<D> {
        Vec3::from_glam(self.0.transform_vector3(v.0))
    }
}

impl<S: AffineFrame, V> Transform<Point3<S>> for Mat4<S, ClipOf<V>> {
    type Output = ClipPointOf<V>;
    #[inline(always)]
    fn transform(&self, p: Point3<S>) -> ClipPointOf<V> {
        ClipPointOf::from_glam(self.0 * p.0.extend(1.0))
    }
}

/// Composition, glam-style: `b * a` applies `a` first.
impl<R, S: AffineFrame, D> Transform<Mat4<R, S>> for Mat4<S, D> {
    type Output = Mat4<R, D>;
    #[inline(always)]
    fn transform(&self, first: Mat4<R, S>) -> Mat4<R, D> {
        self.compose(first)
    }
}
