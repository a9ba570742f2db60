//! Homogeneous clip-space points: the only output of a projection.

use crate::{Linear, Ndc, Point3};

/// A point in homogeneous clip space (x, y in [-w, w], z in [0, w] when
/// visible). Produced only by applying a projection (`Mat4<_, Clip>`) to a
/// point; reaching [`Ndc`] takes an explicit
/// [`perspective_divide`](ClipPoint::perspective_divide).
///
/// Clip coordinates interpolate linearly (that is what clipping does), so
/// `ClipPoint` is [`Linear`](crate::Linear).
#[repr(transparent)]
#[derive(Clone, Copy, PartialEq, Debug, Default, bytemuck::Zeroable, bytemuck::NoUninit)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ClipPoint(glam::Vec4);

// SAFETY: `#[repr(transparent)]` over `glam::Vec4`, its only field.
unsafe impl bytemuck::TransparentWrapper<glam::Vec4> for ClipPoint {}
// SAFETY: every bit pattern of `glam::Vec4` is a valid `ClipPoint`, with no
// padding.
unsafe impl crate::GpuField for ClipPoint {}

const _: () = assert!(
    core::mem::size_of::<ClipPoint>() == core::mem::size_of::<glam::Vec4>()
        && core::mem::align_of::<ClipPoint>() == core::mem::align_of::<glam::Vec4>()
);

impl core::ops::Add for ClipPoint {
    type Output = Self;
    #[inline(always)]
    fn add(self, rhs: Self) -> Self {
        Self(self.0 + rhs.0)
    }
}
impl core::ops::Sub for ClipPoint {
    type Output = Self;
    #[inline(always)]
    fn sub(self, rhs: Self) -> Self {
        Self(self.0 - rhs.0)
    }
}
impl core::ops::Mul<f32> for ClipPoint {
    type Output = Self;
    #[inline(always)]
    fn mul(self, rhs: f32) -> Self {
        Self(self.0 * rhs)
    }
}
impl Linear for ClipPoint {
    const ZERO: Self = Self(glam::Vec4::ZERO);
    #[inline(always)]
    fn add(self, other: Self) -> Self {
        self + other
    }
    #[inline(always)]
    fn scale(self, s: f32) -> Self {
        self * s
    }
}

impl ClipPoint {
    /// A clip-space point from its homogeneous coordinates.
    #[inline(always)]
    pub const fn new(x: f32, y: f32, z: f32, w: f32) -> Self {
        Self(glam::Vec4::new(x, y, z, w))
    }
    /// Wraps a plain glam `Vec4` as clip coordinates.
    #[inline(always)]
    pub const fn from_glam(v: glam::Vec4) -> Self {
        Self(v)
    }
    /// The homogeneous coordinates as a glam `Vec4`.
    #[inline(always)]
    pub const fn to_glam(self) -> glam::Vec4 {
        self.0
    }
    /// True if no coordinate is NaN or infinite.
    #[inline]
    pub fn is_finite(self) -> bool {
        self.0.is_finite()
    }
    /// The x coordinate.
    #[inline(always)]
    pub fn x(self) -> f32 {
        self.0.x
    }
    /// The y coordinate.
    #[inline(always)]
    pub fn y(self) -> f32 {
        self.0.y
    }
    /// The z (depth) coordinate.
    #[inline(always)]
    pub fn z(self) -> f32 {
        self.0.z
    }
    /// The homogeneous w coordinate (view-space distance for perspective).
    #[inline(always)]
    pub fn w(self) -> f32 {
        self.0.w
    }
    /// True if the point is inside the view volume
    /// (`-w ≤ x, y ≤ w`, `0 ≤ z ≤ w`).
    #[inline]
    pub fn is_in_view_volume(self) -> bool {
        let v = self.0;
        v.w > 0.0 && v.x.abs() <= v.w && v.y.abs() <= v.w && v.z >= 0.0 && v.z <= v.w
    }
    /// Divides by w to reach normalized device coordinates. `None` unless
    /// `w > 0` and the result is finite: a point with `w ≤ 0` is on or
    /// behind the camera plane, where the divide would mirror it (clip
    /// against `w > 0` first).
    ///
    /// ```
    /// use typed_math::{ClipPoint, Point3};
    /// let c = ClipPoint::new(1.0, -2.0, 1.0, 2.0);
    /// assert_eq!(c.perspective_divide(), Some(Point3::new(0.5, -1.0, 0.5)));
    /// assert_eq!(ClipPoint::new(1.0, 1.0, 1.0, 0.0).perspective_divide(), None);
    /// assert_eq!(ClipPoint::new(1.0, 1.0, 1.0, -1.0).perspective_divide(), None);
    /// ```
    #[inline]
    pub fn perspective_divide(self) -> Option<Point3<Ndc>> {
        let p = self.0.truncate() / self.0.w;
        (self.0.w > 0.0 && p.is_finite()).then(|| Point3::from_glam(p))
    }
}
crate::impl_affine_for_linear!(ClipPoint);
