//! Unit directions: vectors of length one, guaranteed by construction.

use core::marker::PhantomData;

use crate::value::impl_components;
use crate::{DotOperand, Frame, Normal3, Vec3};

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
/// Deserializing normalizes, and fails on zero or non-finite vectors. A
/// vector already unit up to rounding (`|len² − 1| ≤ 10⁻⁶`, what
/// serializing a `Dir3` writes) is kept bit for bit, so a round trip is
/// exact.
#[cfg(feature = "serde")]
impl<'de, F> serde::Deserialize<'de> for Dir3<F> {
    fn deserialize<De: serde::Deserializer<'de>>(d: De) -> Result<Self, De::Error> {
        let v = glam::Vec3::deserialize(d)?;
        if v.is_finite() && (v.length_squared() - 1.0).abs() <= 1e-6 {
            return Ok(Self(v, PhantomData));
        }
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
    ///
    /// Every finite non-zero vector has a direction, including those whose
    /// squared length underflows or overflows `f32`:
    ///
    /// ```
    /// use typed_math::{Dir3, Vec3, World};
    /// assert_eq!(Dir3::<World>::new(Vec3::new(1e-40, 0.0, 0.0)), Some(Dir3::X));
    /// assert_eq!(Dir3::<World>::new(Vec3::new(0.0, -1e30, 0.0)), Some(Dir3::NEG_Y));
    /// assert_eq!(Dir3::<World>::new(Vec3::new(f32::NAN, 1.0, 0.0)), None);
    /// ```
    ///
    /// Where the squared length is a normal `f32` (a length between about
    /// 1.1·10⁻¹⁹ and 1.8·10¹⁹), the result is glam's `try_normalize`, bit
    /// for bit. Otherwise `v` is first scaled by 2¹²⁶ or 2⁻¹²⁶ (exact: a
    /// power of two), which brings the squared length back into range.
    ///
    /// Cost: in scalar code the common case is glam's instruction sequence
    /// behind one well-predicted branch (the rescale is inline, marked
    /// `cold_path`). In a loop that LLVM vectorizes, every lane also
    /// computes the rescale and a select picks the result: about 1.3–1.5×
    /// glam's vectorized `try_normalize` (`benches/zero_cost.rs`; see
    /// BENCHMARKS.md for the forms that were measured and why this one).
    #[inline]
    pub fn new(v: Vec3<F>) -> Option<Self> {
        let v = v.0;
        let len2 = v.length_squared();
        let (w, l) = if (f32::MIN_POSITIVE..f32::INFINITY).contains(&len2) {
            (v, len2)
        } else {
            // Inline rather than a `#[cold]` call: a call keeps LLVM from
            // vectorizing a loop over `new`. Every factor is 1 for a lane in
            // range, so a vectorized loop that computes this for all lanes
            // makes no subnormals (which cost a microcode assist each).
            core::hint::cold_path();
            let s = if len2 < f32::MIN_POSITIVE {
                TWO_POW_126
            } else if len2 == f32::INFINITY {
                1.0 / TWO_POW_126
            } else {
                1.0
            };
            let w = v * s;
            (w, w.length_squared())
        };
        // The same range test as above, written as one unsigned compare of
        // the bits: LLVM's class test takes seven vector instructions, this
        // three. (For the first test the integer form measured 2.5% slower in
        // the scalar Whitted bench, so that one stays glam's spelling.)
        if is_normal_positive(l) {
            Some(Self(w * (1.0 / crate::math::sqrt(l)), PhantomData))
        } else {
            None
        }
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
    /// Dot product with a direction (the cosine of the angle between
    /// them), a vector or a normal of the same frame.
    #[inline(always)]
    pub fn dot<R: DotOperand<F>>(self, other: R) -> f32 {
        self.0.dot(other.dot_glam())
    }
    /// The mirror direction about the surface with unit normal `normal`:
    /// `d − 2(d·n)n`. Either side of the normal works.
    ///
    /// ```
    /// use typed_math::{Dir3, Vec3, World};
    /// let down_right = Dir3::<World>::new(Vec3::new(1.0, -1.0, 0.0)).unwrap();
    /// let up_right = down_right.reflect(Dir3::Y);
    /// assert!(up_right.abs_diff_eq(Dir3::new(Vec3::new(1.0, 1.0, 0.0)).unwrap(), 1e-6));
    /// ```
    #[inline]
    pub fn reflect(self, normal: Dir3<F>) -> Dir3<F> {
        let d = self.0;
        let n = normal.0;
        renormalized(d - 2.0 * d.dot(n) * n)
    }
    /// The refracted direction through a surface with unit normal `normal`
    /// (pointing to the side the ray comes from, so `self.dot(normal) ≤ 0`)
    /// and relative index of refraction `eta = n_from / n_to` (Snell's law);
    /// `None` on total internal reflection, or if `eta` is not finite and
    /// positive.
    ///
    /// ```
    /// use typed_math::{Dir3, Vec3, World};
    /// // Straight through at normal incidence.
    /// assert_eq!(Dir3::<World>::NEG_Y.refract(Dir3::Y, 1.0 / 1.5), Some(Dir3::NEG_Y));
    /// // Leaving glass at a grazing angle: totally reflected.
    /// let grazing = Dir3::<World>::new(Vec3::new(1.0, -0.2, 0.0)).unwrap();
    /// assert_eq!(grazing.refract(Dir3::Y, 1.5), None);
    /// ```
    #[inline]
    pub fn refract(self, normal: Dir3<F>, eta: f32) -> Option<Dir3<F>> {
        if !(eta > 0.0 && eta < f32::INFINITY) {
            return None;
        }
        let (i, n) = (self.0, normal.0);
        let cos_i = n.dot(i);
        let k = 1.0 - eta * eta * (1.0 - cos_i * cos_i);
        // Also false for NaN.
        let transmits = k >= 0.0;
        if !transmits {
            return None;
        }
        let t = eta * i - (eta * cos_i + crate::math::sqrt(k)) * n;
        Some(renormalized(t))
    }
}

impl<F> core::ops::Mul<Dir3<F>> for f32 {
    type Output = Vec3<F>;
    /// Scaling a direction gives a vector of that length.
    #[inline(always)]
    fn mul(self, d: Dir3<F>) -> Vec3<F> {
        Vec3::from_glam(self * d.0)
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

/// 2¹²⁶: scales a vector whose squared length underflows (its inverse, one
/// whose squared length overflows) exactly, since it is a power of two.
const TWO_POW_126: f32 = f32::from_bits((127 + 126) << 23);

/// `x` in `[f32::MIN_POSITIVE, ∞)`, as one unsigned compare of the bits.
#[inline(always)]
fn is_normal_positive(x: f32) -> bool {
    const MIN: u32 = f32::MIN_POSITIVE.to_bits();
    x.to_bits().wrapping_sub(MIN) < f32::INFINITY.to_bits() - MIN
}

/// `v` pulled back to unit length by one Newton step of `1/√(v·v)`: for a
/// `v` already within rounding of unit length (the output of a rotation or
/// a reflection of a unit vector) it removes the drift without a square
/// root or a division, so repeated rotations stay unit.
///
/// A free function rather than an associated one, so that rustc never
/// suggests it as a `Dir3` constructor.
#[inline(always)]
pub(crate) fn renormalized<F>(v: glam::Vec3) -> Dir3<F> {
    Dir3(v * (1.5 - 0.5 * v.length_squared()), PhantomData)
}
