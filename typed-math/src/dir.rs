//! Unit directions: vectors of length one, guaranteed by construction.

use core::marker::PhantomData;

use crate::value::impl_tagged_value;
use crate::{Normal3, Vec3};

/// A unit-length direction in frame `F` (light directions, view directions,
/// unit normals).
///
/// The only constructors normalize and return `None` on zero length or
/// non-finite input, so a `Dir3` is always unit length.
///
/// ```
/// use typed_math::{Dir3, Vec3, World};
/// let d = Dir3::<World>::new(Vec3::new(0.0, 0.0, -5.0)).unwrap();
/// assert_eq!(d.to_vec(), Vec3::new(0.0, 0.0, -1.0));
/// assert!(Dir3::<World>::new(Vec3::ZERO).is_none());
/// ```
#[repr(transparent)]
pub struct Dir3<F>(pub(crate) glam::Vec3, pub(crate) PhantomData<fn() -> F>);

impl_tagged_value!(Dir3, glam::Vec3, mint::Vector3<f32>);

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
    /// The x component.
    #[inline(always)]
    pub const fn x(self) -> f32 {
        self.0.x
    }
    /// The y component.
    #[inline(always)]
    pub const fn y(self) -> f32 {
        self.0.y
    }
    /// The z component.
    #[inline(always)]
    pub const fn z(self) -> f32 {
        self.0.z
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
