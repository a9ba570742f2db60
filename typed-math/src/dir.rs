//! Unit directions: vectors of length one, guaranteed by construction.

use core::marker::PhantomData;

use crate::value::impl_components;
use crate::{Frame, Normal3, Vec3};

/// A unit-length direction in frame `F` (light directions, view directions,
/// unit normals).
///
/// The only constructors normalize and return `None` on zero length or
/// non-finite input, so a `Dir3` is always unit length. For the same reason
/// it is not `Pod`/`Zeroable` (zero bytes are no direction): store
/// [`to_vec`](Dir3::to_vec) in GPU structs.
///
/// ```
/// use typed_math::{Dir3, Vec3, World};
/// let d = Dir3::<World>::new(Vec3::new(0.0, 0.0, -5.0)).unwrap();
/// assert_eq!(d.to_vec(), Vec3::new(0.0, 0.0, -1.0));
/// assert!(Dir3::<World>::new(Vec3::ZERO).is_none());
/// ```
#[repr(transparent)]
pub struct Dir3<F>(pub(crate) glam::Vec3, pub(crate) PhantomData<fn() -> F>);

impl<F> Clone for Dir3<F> {
    #[inline(always)]
    fn clone(&self) -> Self {
        *self
    }
}
impl<F> Copy for Dir3<F> {}
impl<F> PartialEq for Dir3<F> {
    #[inline]
    fn eq(&self, other: &Self) -> bool {
        self.0 == other.0
    }
}
impl<F: Frame> core::fmt::Debug for Dir3<F> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(f, "Dir3<{}>{:?}", F::NAME, self.0.to_array())
    }
}
const _: () = {
    assert!(core::mem::size_of::<Dir3<crate::World>>() == core::mem::size_of::<glam::Vec3>());
    assert!(core::mem::align_of::<Dir3<crate::World>>() == core::mem::align_of::<glam::Vec3>());
};

impl_components!(Dir3, glam::Vec3, x, y, z);

#[cfg(feature = "mint")]
impl<F> From<Dir3<F>> for mint::Vector3<f32> {
    fn from(d: Dir3<F>) -> Self {
        d.0.into()
    }
}
#[cfg(feature = "serde")]
impl<F> serde::Serialize for Dir3<F> {
    fn serialize<Ser: serde::Serializer>(&self, s: Ser) -> Result<Ser::Ok, Ser::Error> {
        self.0.serialize(s)
    }
}
/// Deserializing normalizes, and fails on zero or non-finite vectors.
#[cfg(feature = "serde")]
impl<'de, F> serde::Deserialize<'de> for Dir3<F> {
    fn deserialize<De: serde::Deserializer<'de>>(d: De) -> Result<Self, De::Error> {
        let v = glam::Vec3::deserialize(d)?;
        Self::from_glam(v)
            .ok_or_else(|| serde::de::Error::custom("a direction must be finite and non-zero"))
    }
}

impl<F> Dir3<F> {
    /// +x.
    pub const X: Self = Self(glam::Vec3::X, PhantomData);
    /// +y.
    pub const Y: Self = Self(glam::Vec3::Y, PhantomData);
    /// +z.
    pub const Z: Self = Self(glam::Vec3::Z, PhantomData);
    /// -x.
    pub const NEG_X: Self = Self(glam::Vec3::NEG_X, PhantomData);
    /// -y.
    pub const NEG_Y: Self = Self(glam::Vec3::NEG_Y, PhantomData);
    /// -z (the view direction in [`View`](crate::View) space).
    pub const NEG_Z: Self = Self(glam::Vec3::NEG_Z, PhantomData);

    /// The direction of `v`, or `None` if `v` is zero or not finite.
    #[inline]
    pub fn new(v: Vec3<F>) -> Option<Self> {
        v.0.try_normalize().map(|u| Self(u, PhantomData))
    }
    /// Wraps a vector the caller knows to be unit length (checked in debug
    /// builds).
    #[inline(always)]
    pub fn new_unchecked(v: Vec3<F>) -> Self {
        debug_assert!(
            v.0.is_normalized(),
            "Dir3::new_unchecked: {:?} is not unit length",
            v.0
        );
        Self(v.0, PhantomData)
    }
    /// The direction of a plain glam vector (normalized), or `None` if it is
    /// zero or not finite.
    #[inline]
    pub fn from_glam(v: glam::Vec3) -> Option<Self> {
        Self::new(Vec3::from_glam(v))
    }
    /// The unit vector as plain glam, frame forgotten.
    #[inline(always)]
    pub const fn to_glam(self) -> glam::Vec3 {
        self.0
    }
    /// Reinterprets the direction as being in frame `G`.
    #[inline(always)]
    pub const fn retag<G>(self) -> Dir3<G> {
        Dir3(self.0, PhantomData)
    }
    /// Always true (kept for symmetry with the other value types).
    #[inline(always)]
    pub fn is_finite(self) -> bool {
        self.0.is_finite()
    }
    /// True if every component differs from `other`'s by at most
    /// `max_abs_diff`.
    #[inline]
    pub fn abs_diff_eq(self, other: Self, max_abs_diff: f32) -> bool {
        self.0.abs_diff_eq(other.0, max_abs_diff)
    }
    /// The direction as a unit vector.
    #[inline(always)]
    pub const fn to_vec(self) -> Vec3<F> {
        Vec3::from_glam(self.0)
    }
    /// The direction as a (unit) surface normal.
    #[inline(always)]
    pub const fn to_normal(self) -> Normal3<F> {
        Normal3::from_glam(self.0)
    }
    /// Cosine of the angle between two directions.
    #[inline(always)]
    pub fn dot(self, other: Self) -> f32 {
        self.0.dot(other.0)
    }
}

impl<F> core::ops::Neg for Dir3<F> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Self(-self.0, PhantomData)
    }
}

impl<F> core::ops::Mul<f32> for Dir3<F> {
    type Output = Vec3<F>;
    /// Scaling a direction gives a vector of that length.
    #[inline(always)]
    fn mul(self, s: f32) -> Vec3<F> {
        Vec3::from_glam(self.0 * s)
    }
}
