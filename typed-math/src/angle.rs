//! Angles with explicit units: no API of this crate takes a bare `f32` angle.

use core::f32::consts::{PI, TAU};
use core::ops::{Add, AddAssign, Div, Mul, Neg, Sub, SubAssign};

use crate::math;

/// A plane angle. Stored in radians; built and read in any unit. Not `Pod`:
/// a cast from bytes would be a bare-`f32` angle without a unit.
///
/// ```
/// use typed_math::{degs, turns, Angle};
/// let right = degs(90.0);
/// assert!((right.as_rads() - core::f32::consts::FRAC_PI_2).abs() < 1e-6);
/// assert!((turns(0.25) - right).as_degs().abs() < 1e-4);
/// assert!((right.sin() - 1.0).abs() < 1e-6);
/// assert!((degs(270.0).wrap_signed().as_degs() + 90.0).abs() < 1e-4);
/// ```
#[repr(transparent)]
///
/// With the `serde` feature an angle is written with its unit
/// (`{"rad": 1.05}`, `{"deg": 60}`, `"60deg"`); a bare number is refused.
#[derive(Clone, Copy, PartialEq, PartialOrd, Default)]
pub struct Angle(f32);

/// An angle in degrees.
#[inline(always)]
pub const fn degs(a: f32) -> Angle {
    Angle::degs(a)
}
/// An angle in radians.
#[inline(always)]
pub const fn rads(a: f32) -> Angle {
    Angle::rads(a)
}
/// An angle in turns (1 turn = 360°).
#[inline(always)]
pub const fn turns(a: f32) -> Angle {
    Angle::turns(a)
}

impl Angle {
    /// The zero angle.
    pub const ZERO: Self = Self(0.0);
    /// A right angle (90°).
    pub const RIGHT: Self = Self(PI / 2.0);
    /// A straight angle (180°).
    pub const STRAIGHT: Self = Self(PI);
    /// A full turn (360°).
    pub const FULL: Self = Self(TAU);

    /// An angle in degrees.
    #[inline(always)]
    pub const fn degs(a: f32) -> Self {
        Self(a * (PI / 180.0))
    }
    /// An angle in radians.
    #[inline(always)]
    pub const fn rads(a: f32) -> Self {
        Self(a)
    }
    /// An angle in turns.
    #[inline(always)]
    pub const fn turns(a: f32) -> Self {
        Self(a * TAU)
    }
    /// The angle in degrees.
    #[inline(always)]
    pub const fn as_degs(self) -> f32 {
        self.0 * (180.0 / PI)
    }
    /// The angle in radians.
    #[inline(always)]
    pub const fn as_rads(self) -> f32 {
        self.0
    }
    /// The angle in turns.
    #[inline(always)]
    pub const fn as_turns(self) -> f32 {
        self.0 / TAU
    }
    /// Sine.
    #[inline(always)]
    pub fn sin(self) -> f32 {
        math::sin(self.0)
    }
    /// Cosine.
    #[inline(always)]
    pub fn cos(self) -> f32 {
        math::cos(self.0)
    }
    /// Sine and cosine together.
    #[inline(always)]
    pub fn sin_cos(self) -> (f32, f32) {
        (self.sin(), self.cos())
    }
    /// Tangent.
    #[inline(always)]
    pub fn tan(self) -> f32 {
        math::tan(self.0)
    }
    /// Arcsine, in [-90°, 90°]; NaN outside [-1, 1] (check with `is_finite`).
    #[inline(always)]
    pub fn asin(x: f32) -> Self {
        Self(math::asin(x))
    }
    /// Arccosine, in [0°, 180°]; NaN outside [-1, 1].
    #[inline(always)]
    pub fn acos(x: f32) -> Self {
        Self(math::acos(x))
    }
    /// The angle of the vector (x, y) from +x, in (-180°, 180°].
    #[inline(always)]
    pub fn atan2(y: f32, x: f32) -> Self {
        Self(math::atan2(y, x))
    }
    /// The equivalent angle in [0°, 360°).
    ///
    /// The reduction is exact modulo the `f32` value of τ, so an angle
    /// already in range is returned unchanged. Beyond about 2^24 rad
    /// consecutive `f32` values are more than a turn apart and the result,
    /// while still in range, carries no useful direction. NaN or infinite
    /// input gives NaN.
    #[inline]
    pub fn wrap_positive(self) -> Self {
        // `fmod` is exact: `r` is in (-τ, τ) with the sign of the input.
        let r = math::fmod(self.0, TAU);
        let r = if r < 0.0 { r + TAU } else { r };
        // Rounding lands exactly on τ for tiny negative inputs; `+ 0.0`
        // turns a `-0.0` input into `+0.0`.
        Self(if r >= TAU { 0.0 } else { r + 0.0 })
    }
    /// The equivalent angle in [-180°, 180°).
    ///
    /// Exact modulo the `f32` value of τ, like
    /// [`wrap_positive`](Self::wrap_positive): small angles keep their full
    /// precision.
    #[inline]
    pub fn wrap_signed(self) -> Self {
        let r = math::fmod(self.0, TAU);
        // Both corrections are exact (Sterbenz): |r| is within a factor of
        // two of τ whenever one applies.
        Self(if r >= PI {
            r - TAU
        } else if r < -PI {
            r + TAU
        } else {
            r
        })
    }
    /// The smaller of two angles.
    #[inline]
    pub fn min(self, other: Self) -> Self {
        Self(self.0.min(other.0))
    }
    /// The larger of two angles.
    #[inline]
    pub fn max(self, other: Self) -> Self {
        Self(self.0.max(other.0))
    }
    /// Clamped between `lo` and `hi`.
    ///
    /// # Panics
    ///
    /// If `lo > hi` or either is NaN, like [`f32::clamp`].
    #[inline]
    pub fn clamp(self, lo: Self, hi: Self) -> Self {
        Self(self.0.clamp(lo.0, hi.0))
    }
    /// Absolute value.
    #[inline]
    pub fn abs(self) -> Self {
        Self(self.0.abs())
    }
    /// True unless NaN or infinite.
    #[inline]
    pub fn is_finite(self) -> bool {
        self.0.is_finite()
    }
}

impl core::fmt::Debug for Angle {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(f, "{:?}°", self.as_degs())
    }
}

impl Add for Angle {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Self(self.0 + o.0)
    }
}
impl Sub for Angle {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Self(self.0 - o.0)
    }
}
impl AddAssign for Angle {
    #[inline(always)]
    fn add_assign(&mut self, o: Self) {
        self.0 += o.0;
    }
}
impl SubAssign for Angle {
    #[inline(always)]
    fn sub_assign(&mut self, o: Self) {
        self.0 -= o.0;
    }
}
impl Neg for Angle {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Self(-self.0)
    }
}
impl Mul<f32> for Angle {
    type Output = Self;
    #[inline(always)]
    fn mul(self, s: f32) -> Self {
        Self(self.0 * s)
    }
}
impl Mul<Angle> for f32 {
    type Output = Angle;
    #[inline(always)]
    fn mul(self, a: Angle) -> Angle {
        Angle(self * a.0)
    }
}
impl Div<f32> for Angle {
    type Output = Self;
    #[inline(always)]
    fn div(self, s: f32) -> Self {
        Self(self.0 / s)
    }
}
/// The ratio of two angles.
impl Div for Angle {
    type Output = f32;
    #[inline(always)]
    fn div(self, o: Self) -> f32 {
        self.0 / o.0
    }
}
impl crate::Linear for Angle {
    const ZERO: Self = Self(0.0);
    #[inline(always)]
    fn add(self, other: Self) -> Self {
        self + other
    }
    #[inline(always)]
    fn scale(self, s: f32) -> Self {
        self * s
    }
}
crate::impl_affine_for_linear!(Angle);
