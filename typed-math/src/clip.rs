//! Homogeneous clip-space points: the only output of a projection.

use core::marker::PhantomData;

use crate::{ClipOf, Linear, Mat4, NdcOf, Point3, Transform, View};

/// A point in the homogeneous clip space of the camera whose view frame is
/// `V` (x, y in [-w, w], z in [0, w] when visible). Produced only by
/// applying a projection (`Mat4<_, ClipOf<V>>`) to a point; reaching
/// [`NdcOf<V>`] takes an explicit
/// [`perspective_divide`](ClipPointOf::perspective_divide).
///
/// Clip coordinates interpolate linearly (that is what clipping does), so
/// `ClipPointOf` is [`Linear`](crate::Linear) — within one camera: clip
/// points of two cameras do not mix.
#[repr(transparent)]
pub struct ClipPointOf<V>(glam::Vec4, PhantomData<fn() -> V>);

/// A clip-space point of the default camera ([`View`]).
pub type ClipPoint = ClipPointOf<View>;

const _: () = assert!(
    core::mem::size_of::<ClipPoint>() == core::mem::size_of::<glam::Vec4>()
        && core::mem::align_of::<ClipPoint>() == core::mem::align_of::<glam::Vec4>()
);

impl<V> Clone for ClipPointOf<V> {
    #[inline(always)]
    fn clone(&self) -> Self {
        *self
    }
}
impl<V> Copy for ClipPointOf<V> {}
impl<V> PartialEq for ClipPointOf<V> {
    #[inline]
    fn eq(&self, other: &Self) -> bool {
        self.0 == other.0
    }
}
impl<V> Default for ClipPointOf<V> {
    fn default() -> Self {
        Self(glam::Vec4::ZERO, PhantomData)
    }
}
impl<V> core::fmt::Debug for ClipPointOf<V> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_tuple("ClipPoint").field(&self.0).finish()
    }
}

// SAFETY: `#[repr(transparent)]` over `glam::Vec4` (`Zeroable`); the other
// field is a zero-sized `PhantomData`.
unsafe impl<V: 'static> bytemuck::Zeroable for ClipPointOf<V> {}
// SAFETY: `#[repr(transparent)]` over `glam::Vec4`, which is `Pod`; the
// `PhantomData<fn() -> V>` is zero-sized, `Copy` and `'static` for
// `V: 'static`.
unsafe impl<V: 'static> bytemuck::NoUninit for ClipPointOf<V> {}
// SAFETY: `#[repr(transparent)]` over `glam::Vec4`, its only
// non-zero-sized field.
unsafe impl<V> bytemuck::TransparentWrapper<glam::Vec4> for ClipPointOf<V> {}
// SAFETY: every bit pattern of `glam::Vec4` is a valid `ClipPointOf<V>`, with
// no padding.
unsafe impl<V: 'static> crate::GpuField for ClipPointOf<V> {}

#[cfg(feature = "serde")]
impl<V> serde::Serialize for ClipPointOf<V> {
    fn serialize<Ser: serde::Serializer>(&self, s: Ser) -> Result<Ser::Ok, Ser::Error> {
        self.0.serialize(s)
    }
}
#[cfg(feature = "serde")]
impl<'de, V> serde::Deserialize<'de> for ClipPointOf<V> {
    fn deserialize<De: serde::Deserializer<'de>>(d: De) -> Result<Self, De::Error> {
        glam::Vec4::deserialize(d).map(Self::from_glam)
    }
}

impl<V> core::ops::Add for ClipPointOf<V> {
    type Output = Self;
    #[inline(always)]
    fn add(self, rhs: Self) -> Self {
        Self::from_glam(self.0 + rhs.0)
    }
}
impl<V> core::ops::Sub for ClipPointOf<V> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, rhs: Self) -> Self {
        Self::from_glam(self.0 - rhs.0)
    }
}
impl<V> core::ops::Mul<f32> for ClipPointOf<V> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, rhs: f32) -> Self {
        Self::from_glam(self.0 * rhs)
    }
}
impl<V> Linear for ClipPointOf<V> {
    const ZERO: Self = Self(glam::Vec4::ZERO, PhantomData);
    #[inline(always)]
    fn add(self, other: Self) -> Self {
        self + other
    }
    #[inline(always)]
    fn scale(self, s: f32) -> Self {
        self * s
    }
}

impl<V> ClipPointOf<V> {
    /// A clip-space point from its homogeneous coordinates.
    #[inline(always)]
    pub const fn new(x: f32, y: f32, z: f32, w: f32) -> Self {
        Self::from_glam(glam::Vec4::new(x, y, z, w))
    }
    /// Wraps a plain glam `Vec4` as clip coordinates.
    #[inline(always)]
    pub const fn from_glam(v: glam::Vec4) -> Self {
        Self(v, PhantomData)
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
    pub fn perspective_divide(self) -> Option<Point3<NdcOf<V>>> {
        let p = self.0.truncate() / self.0.w;
        (self.0.w > 0.0 && p.is_finite()).then(|| Point3::from_glam(p))
    }
}
crate::impl_affine_for_linear!(ClipPointOf<V>, [V]);

mod sealed {
    /// Keeps [`TransformClipPoint`](super::TransformClipPoint) unimplementable.
    pub trait Sealed {}
}

/// Never implemented: it exists to explain why no matrix applies to a clip
/// point (`viewport * clip`, `inverse_projection * clip`).
///
/// A clip point is homogeneous: its meaning depends on `w`, so it must be
/// divided first. The bound sits on the clip point so that rustc reports
/// this trait's message rather than a bare "cannot multiply".
#[diagnostic::on_unimplemented(
    message = "`{Self}` is a homogeneous clip-space point: `{M}` cannot transform it",
    label = "divide by w first",
    note = "reach NDC with `clip.perspective_divide()`, then apply the viewport: \
            `Mat4::viewport(w, h) * ndc`",
    note = "to go back from NDC to the projection's source frame, use \
            `projection.unproject(ndc)`, which includes the divide"
)]
pub trait TransformClipPoint<M>: sealed::Sealed {}

/// Never implemented: it exists to explain why an inverse projection
/// (`Mat4<ClipOf<V>, D>`, from `projection.try_inverse()`) transforms
/// nothing directly (`inverse * clip`, `inverse * ndc`).
///
/// A clip point is homogeneous and an NDC point has lost its `w`; undoing a
/// projection needs both the divide and the `w`, which [`Mat4::unproject`]
/// handles. The bound sits on the operand, a type variable while rustc looks
/// the operator up, so that rustc reports this message instead of a bare
/// "cannot multiply".
#[diagnostic::on_unimplemented(
    message = "`{M}` is an inverse projection: it cannot transform `{Self}` directly",
    label = "undo the projection with `projection.unproject(ndc)`",
    note = "from a clip point, divide first: `projection.unproject(clip.perspective_divide()?)`",
    note = "`unproject` takes NDC and includes the divide by w that a matrix product cannot do"
)]
pub trait InverseProjectionOperand<M>: sealed::Sealed {}

impl<V, D, T> Transform<T> for Mat4<ClipOf<V>, D>
where
    T: InverseProjectionOperand<Mat4<ClipOf<V>, D>>,
{
    type Output = T;
    fn transform(&self, _: T) -> T {
        unreachable!("InverseProjectionOperand has no implementations")
    }
}

impl<S, D, V> Transform<ClipPointOf<V>> for Mat4<S, D>
where
    ClipPointOf<V>: TransformClipPoint<Mat4<S, D>>,
{
    type Output = ClipPointOf<V>;
    fn transform(&self, _: ClipPointOf<V>) -> ClipPointOf<V> {
        unreachable!("TransformClipPoint has no implementations")
    }
}
