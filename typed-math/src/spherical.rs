//! 3D spherical coordinates of vectors: a length, an azimuth about +y and
//! an elevation above the xz-plane, in a frame.

use core::marker::PhantomData;

use crate::{Angle, Frame, Vec3, math};

/// A 3D vector of frame `F` in spherical form: length `r`, azimuth `az` and
/// elevation `el`, for the crate's right-handed, y-up frames.
///
/// The convention:
///
/// - **Azimuth** is the angle about +y, measured in the xz-plane **from +z
///   toward +x**: 0° is +z, 90° is +x, 180° is -z, -90° is -x. This is the
///   right-handed (counter-clockwise seen from +y) rotation about +y, so
///   `Spherical::new(r, az, Angle::ZERO)` is +z·r rotated by `az` about +y.
/// - **Elevation** (altitude) is measured from the xz-plane **toward +y**:
///   0° lies in the plane, 90° is +y, -90° is -y.
///
/// ```text
/// x = r · cos(el) · sin(az)
/// y = r · sin(el)
/// z = r · cos(el) · cos(az)
/// ```
///
/// A camera looking down -z (like [`View`](crate::View)) faces azimuth 180°.
///
/// `Spherical` describes a displacement (a direction and a length), so it
/// converts to and from [`Vec3<F>`], never to a point. It is plain data: any
/// values are accepted, and [`to_cartesian`](Self::to_cartesian) is linear
/// in `r`. Equality (`==`) compares the stored fields, not the directions.
///
/// ```
/// use typed_math::{degs, Spherical, Vec3, World};
///
/// let x = Spherical::<World>::new(1.0, degs(90.0), degs(0.0)).to_cartesian();
/// assert!(x.abs_diff_eq(Vec3::X, 1e-6));
/// let up = Spherical::<World>::new(2.0, degs(0.0), degs(90.0)).to_cartesian();
/// assert!(up.abs_diff_eq(Vec3::new(0.0, 2.0, 0.0), 1e-6));
///
/// let s = Vec3::<World>::new(0.0, 1.0, -1.0).to_spherical();
/// assert!((s.r() - 2f32.sqrt()).abs() < 1e-6);
/// assert!((s.az().as_degs() - 180.0).abs() < 1e-4);
/// assert!((s.el().as_degs() - 45.0).abs() < 1e-4);
/// ```
#[repr(C)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(bound = "")
)]
pub struct Spherical<F> {
    r: f32,
    az: Angle,
    el: Angle,
    #[cfg_attr(feature = "serde", serde(skip))]
    frame: PhantomData<fn() -> F>,
}

impl<F> Spherical<F> {
    /// The zero vector: length 0, azimuth 0, elevation 0.
    pub const ZERO: Self = Self::new(0.0, Angle::ZERO, Angle::ZERO);

    /// A vector of length `r` at azimuth `az` (about +y, from +z toward +x)
    /// and elevation `el` (from the xz-plane toward +y).
    #[inline(always)]
    pub const fn new(r: f32, az: Angle, el: Angle) -> Self {
        Self {
            r,
            az,
            el,
            frame: PhantomData,
        }
    }
    /// The unit vector at azimuth `az` and elevation `el`.
    #[inline(always)]
    pub const fn unit(az: Angle, el: Angle) -> Self {
        Self::new(1.0, az, el)
    }
    /// The length (radius).
    #[inline(always)]
    pub const fn r(self) -> f32 {
        self.r
    }
    /// The azimuth: about +y, from +z toward +x.
    #[inline(always)]
    pub const fn az(self) -> Angle {
        self.az
    }
    /// The elevation: from the xz-plane toward +y.
    #[inline(always)]
    pub const fn el(self) -> Angle {
        self.el
    }
    /// The same vector's Cartesian components:
    /// `(r cos el sin az, r sin el, r cos el cos az)`.
    #[inline]
    pub fn to_cartesian(self) -> Vec3<F> {
        let (sa, ca) = self.az.sin_cos();
        let (se, ce) = self.el.sin_cos();
        let h = self.r * ce;
        Vec3::new(h * sa, self.r * se, h * ca)
    }
    /// The spherical form of `v`: `r = |v|`, `az` in (-180°, 180°] and `el`
    /// in [-90°, 90°].
    ///
    /// The zero vector gets azimuth 0 and elevation 0; a vector along ±y
    /// gets azimuth 0 and elevation ±90°. Negative zero components count as
    /// positive, so `(-0.0, 0, -1)` has azimuth +180°, not -180°. Non-finite
    /// input gives non-finite output.
    #[inline]
    pub fn from_cartesian(v: Vec3<F>) -> Self {
        // `+ 0.0` maps -0.0 to +0.0: atan2(+0, +0) = 0, which gives the
        // documented azimuth and elevation of the zero vector and the poles.
        let (x, y, z) = (v.x() + 0.0, v.y() + 0.0, v.z() + 0.0);
        let h = math::sqrt(x * x + z * z);
        // atan2 rather than asin(y / r): accurate near the poles, and no
        // division by a zero length.
        let az = crate::polar::wrap_azimuth(Angle::atan2(x, z));
        Self::new(v.length(), az, Angle::atan2(y, h))
    }
    /// The same vector with a non-negative `r`, elevation in [-90°, 90°]
    /// and azimuth in (-180°, 180°], the ranges
    /// [`from_cartesian`](Self::from_cartesian) returns.
    ///
    /// A negative `r` flips the direction; an elevation beyond the poles
    /// continues over them (adding half a turn to the azimuth). At the
    /// poles the azimuth is kept (wrapped), not reset.
    ///
    /// ```
    /// use typed_math::{degs, Spherical, World};
    /// // 120° up from +z goes over the pole to 60° up, facing -z.
    /// let s = Spherical::<World>::new(1.0, degs(0.0), degs(120.0)).canonical();
    /// assert!((s.el().as_degs() - 60.0).abs() < 1e-4);
    /// assert!((s.az().as_degs() - 180.0).abs() < 1e-4);
    /// ```
    #[inline]
    pub fn canonical(self) -> Self {
        let (mut r, mut az, mut el) = (self.r, self.az, self.el);
        if r < 0.0 {
            r = -r;
            az += Angle::STRAIGHT;
            el = -el;
        }
        el = el.wrap_signed();
        if el > Angle::RIGHT {
            el = Angle::STRAIGHT - el;
            az += Angle::STRAIGHT;
        } else if el < -Angle::RIGHT {
            el = -Angle::STRAIGHT - el;
            az += Angle::STRAIGHT;
        }
        Self::new(r, crate::polar::wrap_azimuth(az), el)
    }
    /// Reinterprets the vector as being in frame `G`, without changing its
    /// coordinates. An explicit, greppable escape hatch.
    #[inline(always)]
    pub const fn retag<G>(self) -> Spherical<G> {
        Spherical::new(self.r, self.az, self.el)
    }
    /// True if no field is NaN or infinite.
    #[inline]
    pub fn is_finite(self) -> bool {
        self.r.is_finite() && self.az.is_finite() && self.el.is_finite()
    }
}

impl<F> Vec3<F> {
    /// This vector in spherical form: see [`Spherical`] for the convention
    /// and [`Spherical::from_cartesian`] for the ranges.
    ///
    /// ```
    /// use typed_math::{Vec3, World};
    /// let s = Vec3::<World>::new(2.0, 0.0, 0.0).to_spherical();
    /// assert_eq!(s.r(), 2.0);
    /// assert!((s.az().as_degs() - 90.0).abs() < 1e-4);
    /// assert_eq!(s.el().as_degs(), 0.0);
    /// ```
    #[inline]
    pub fn to_spherical(self) -> Spherical<F> {
        Spherical::from_cartesian(self)
    }
}

impl<F> From<Spherical<F>> for Vec3<F> {
    #[inline]
    fn from(s: Spherical<F>) -> Self {
        s.to_cartesian()
    }
}

impl<F> From<Vec3<F>> for Spherical<F> {
    #[inline]
    fn from(v: Vec3<F>) -> Self {
        Spherical::from_cartesian(v)
    }
}

impl<F> Clone for Spherical<F> {
    #[inline(always)]
    fn clone(&self) -> Self {
        *self
    }
}
impl<F> Copy for Spherical<F> {}
impl<F> PartialEq for Spherical<F> {
    #[inline]
    fn eq(&self, other: &Self) -> bool {
        self.r == other.r && self.az == other.az && self.el == other.el
    }
}
impl<F> Default for Spherical<F> {
    #[inline]
    fn default() -> Self {
        Self::ZERO
    }
}
impl<F: Frame> core::fmt::Debug for Spherical<F> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(
            f,
            "Spherical<{}>{{ r: {:?}, az: {:?}, el: {:?} }}",
            F::NAME,
            self.r,
            self.az,
            self.el
        )
    }
}

// SAFETY: `#[repr(C)]` over three `f32`-sized `Zeroable` fields (`f32`,
// `Angle`, `Angle`) and a zero-sized `PhantomData`: all-zero bits are valid.
unsafe impl<F: 'static> bytemuck::Zeroable for Spherical<F> {}
// SAFETY: `#[repr(C)]` over three `f32`-sized fields (`f32` and the
// `#[repr(transparent)]` `Angle`) of equal alignment, so no padding and no
// uninitialized bytes, no interior mutability, and a zero-sized
// `PhantomData<fn() -> F>` that is `Copy + 'static` whenever `F: 'static`:
// the value may be viewed as bytes (radians for the angles).
unsafe impl<F: 'static> bytemuck::NoUninit for Spherical<F> {}
// Deliberately not `Pod`: `Angle` is not `Pod` (a bare number has no
// unit), so neither is a struct holding one; `bytemuck::cast` from
// `[f32; N]` would read the number as radians.

const _: () = assert!(core::mem::size_of::<Spherical<crate::World>>() == 12);
