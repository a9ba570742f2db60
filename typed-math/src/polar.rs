//! 2D polar coordinates of vectors: a length and an azimuth, in a frame.

use core::marker::PhantomData;

use crate::{Angle, Frame, Vec2};

/// A 2D vector of frame `F` in polar form: length `r` and azimuth `az`,
/// measured from +x counter-clockwise (toward +y).
///
/// `Polar` describes a displacement (a direction and a length), so it
/// converts to and from [`Vec2<F>`], never to a point. It is plain data:
/// any `r` and `az` are accepted, a negative `r` points the opposite way,
/// and [`to_cartesian`](Self::to_cartesian) is linear in `r`. Equality
/// (`==`) compares the stored fields, not the directions: 0° and 360°
/// differ.
///
/// ```
/// use typed_math::{degs, Polar, Vec2, World};
///
/// let up = Polar::<World>::new(2.0, degs(90.0)).to_cartesian();
/// assert!(up.abs_diff_eq(Vec2::new(0.0, 2.0), 1e-6));
///
/// let p = Vec2::<World>::new(-1.0, -1.0).to_polar();
/// assert!((p.r() - 2f32.sqrt()).abs() < 1e-6);
/// assert!((p.az().as_degs() + 135.0).abs() < 1e-4);
/// ```
#[repr(C)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(bound = "")
)]
pub struct Polar<F> {
    r: f32,
    az: Angle,
    #[cfg_attr(feature = "serde", serde(skip))]
    frame: PhantomData<fn() -> F>,
}

impl<F> Polar<F> {
    /// The zero vector: length 0, azimuth 0.
    pub const ZERO: Self = Self::new(0.0, Angle::ZERO);

    /// A vector of length `r` at azimuth `az` from +x, counter-clockwise.
    #[inline(always)]
    pub const fn new(r: f32, az: Angle) -> Self {
        Self {
            r,
            az,
            frame: PhantomData,
        }
    }
    /// The unit vector at azimuth `az`.
    #[inline(always)]
    pub const fn unit(az: Angle) -> Self {
        Self::new(1.0, az)
    }
    /// The length (radius).
    #[inline(always)]
    pub const fn r(self) -> f32 {
        self.r
    }
    /// The azimuth, from +x counter-clockwise.
    #[inline(always)]
    pub const fn az(self) -> Angle {
        self.az
    }
    /// The same vector's Cartesian components: `(r cos az, r sin az)`.
    #[inline]
    pub fn to_cartesian(self) -> Vec2<F> {
        let (s, c) = self.az.sin_cos();
        Vec2::new(self.r * c, self.r * s)
    }
    /// The polar form of `v`: `r = |v|` and `az` in (-180°, 180°].
    ///
    /// The zero vector (either sign of zero) gets azimuth 0. A negative
    /// zero component counts as positive, so `(-1, -0.0)` has azimuth
    /// +180°, not -180°. Non-finite input gives non-finite output.
    #[inline]
    pub fn from_cartesian(v: Vec2<F>) -> Self {
        // `+ 0.0` maps -0.0 to +0.0: atan2(+0, +0) = 0 and atan2(+0, x < 0)
        // = +π, which gives the documented zero vector and range.
        // A tiny negative y with x < 0 rounds atan2 to exactly -π: report +π.
        let az = wrap_azimuth(Angle::atan2(v.y() + 0.0, v.x() + 0.0));
        Self::new(v.length(), az)
    }
    /// The same vector with a non-negative `r` and the azimuth in
    /// (-180°, 180°], the range [`from_cartesian`](Self::from_cartesian)
    /// returns. A negative `r` is made positive by turning half a turn.
    ///
    /// ```
    /// use typed_math::{degs, Polar, World};
    /// let p = Polar::<World>::new(-2.0, degs(450.0)).canonical();
    /// assert_eq!(p.r(), 2.0);
    /// assert!((p.az().as_degs() + 90.0).abs() < 1e-4);
    /// ```
    #[inline]
    pub fn canonical(self) -> Self {
        if self.r < 0.0 {
            Self::new(-self.r, wrap_azimuth(self.az + Angle::STRAIGHT))
        } else {
            Self::new(self.r, wrap_azimuth(self.az))
        }
    }
    /// Reinterprets the vector as being in frame `G`, without changing its
    /// coordinates. An explicit, greppable escape hatch.
    #[inline(always)]
    pub const fn retag<G>(self) -> Polar<G> {
        Polar::new(self.r, self.az)
    }
    /// True if neither the length nor the azimuth is NaN or infinite.
    #[inline]
    pub fn is_finite(self) -> bool {
        self.r.is_finite() && self.az.is_finite()
    }
}

/// `a` wrapped into (-180°, 180°], the range of `atan2`.
#[inline]
pub(crate) fn wrap_azimuth(a: Angle) -> Angle {
    let w = a.wrap_signed();
    if w == -Angle::STRAIGHT {
        Angle::STRAIGHT
    } else {
        w
    }
}

impl<F> Vec2<F> {
    /// This vector in polar form: see [`Polar::from_cartesian`].
    ///
    /// ```
    /// use typed_math::{Vec2, World};
    /// let p = Vec2::<World>::new(0.0, 3.0).to_polar();
    /// assert_eq!(p.r(), 3.0);
    /// assert!((p.az().as_degs() - 90.0).abs() < 1e-4);
    /// assert_eq!(Vec2::<World>::ZERO.to_polar().az().as_degs(), 0.0);
    /// ```
    #[inline]
    pub fn to_polar(self) -> Polar<F> {
        Polar::from_cartesian(self)
    }
}

impl<F> From<Polar<F>> for Vec2<F> {
    #[inline]
    fn from(p: Polar<F>) -> Self {
        p.to_cartesian()
    }
}

impl<F> From<Vec2<F>> for Polar<F> {
    #[inline]
    fn from(v: Vec2<F>) -> Self {
        Polar::from_cartesian(v)
    }
}

impl<F> Clone for Polar<F> {
    #[inline(always)]
    fn clone(&self) -> Self {
        *self
    }
}
impl<F> Copy for Polar<F> {}
impl<F> PartialEq for Polar<F> {
    #[inline]
    fn eq(&self, other: &Self) -> bool {
        self.r == other.r && self.az == other.az
    }
}
impl<F> Default for Polar<F> {
    #[inline]
    fn default() -> Self {
        Self::ZERO
    }
}
impl<F: Frame> core::fmt::Debug for Polar<F> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(
            f,
            "Polar<{}>{{ r: {:?}, az: {:?} }}",
            F::NAME,
            self.r,
            self.az
        )
    }
}

// SAFETY: `#[repr(C)]` over two `f32`-sized `Zeroable` fields (`f32`,
// `Angle`) and a zero-sized `PhantomData`: all-zero bits are valid.
unsafe impl<F: 'static> bytemuck::Zeroable for Polar<F> {}
// SAFETY: `#[repr(C)]` over two `f32`-sized fields (`f32` and the
// `#[repr(transparent)]` `Angle`) of equal alignment, so no padding and no
// uninitialized bytes, no interior mutability, and a zero-sized
// `PhantomData<fn() -> F>` that is `Copy + 'static` whenever `F: 'static`:
// the value may be viewed as bytes (radians for the angles).
unsafe impl<F: 'static> bytemuck::NoUninit for Polar<F> {}
// Deliberately not `Pod`: `Angle` is not `Pod` (a bare number has no
// unit), so neither is a struct holding one; `bytemuck::cast` from
// `[f32; N]` would read the number as radians.

const _: () = assert!(core::mem::size_of::<Polar<crate::World>>() == 8);
