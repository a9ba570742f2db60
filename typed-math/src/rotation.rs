//! Rotations (changes of orientation) and orientations (where a thing
//! faces), kept apart for the same reason as vectors and points.

use core::marker::PhantomData;
use core::ops::{Add, Mul, Sub};

use crate::{Affine, AffineFrame, Angle, Dir3, Linear, Mat4, Normal3, Transform, Vec3};

/// Order of Euler-angle rotations, as in glam (`YXZ` = yaw, pitch, roll;
/// the `…Ex` variants are extrinsic).
pub use glam::EulerRot as EulerOrder;

/// A rotation about the origin of frame `F`: a *change* of orientation,
/// stored as a unit quaternion (kept unit, hence not `Pod`).
///
/// Rotations are "linear like vectors": they compose (written `+` through
/// [`Linear`], **not commutative**), invert, and scale by a fraction along
/// the shortest arc (`r.scale(0.5)` of a 90° turn is 45° about the same
/// axis; of a 270° turn it is 45° the other way, since 270° one way is 90°
/// the other). [`angle`](Rotation::angle) is likewise in [0°, 180°].
///
/// ```
/// use typed_math::{degs, Dir3, Rotation, Vec3, World};
/// let quarter = Rotation::<World>::about(Dir3::Y, degs(90.0));
/// let v = quarter * Vec3::<World>::X;
/// assert!(v.abs_diff_eq(Vec3::new(0.0, 0.0, -1.0), 1e-6));
/// assert!((quarter.angle().as_degs() - 90.0).abs() < 1e-3);
/// ```
#[repr(transparent)]
pub struct Rotation<F>(pub(crate) glam::Quat, pub(crate) PhantomData<fn() -> F>);

/// Where an object in frame `F` faces: its attitude relative to `F`'s
/// axes. Orientations are "affine like points": the difference of two is a
/// [`Rotation`], an orientation plus a rotation is an orientation, and two
/// orientations cannot be added.
///
/// ```
/// use typed_math::{degs, lerp, Dir3, Orientation, Rotation, World};
/// let a = Orientation::<World>::IDENTITY;
/// let b = a + Rotation::about(Dir3::Z, degs(90.0));
/// let mid = lerp(a, b, 0.5); // slerp
/// assert!(((mid - a).angle().as_degs() - 45.0).abs() < 1e-3);
/// ```
#[repr(transparent)]
pub struct Orientation<F>(pub(crate) glam::Quat, pub(crate) PhantomData<fn() -> F>);

/// The rotation angle of a unit quaternion in [0, π], accurate near zero
/// (`2·atan2(|xyz|, |w|)` rather than an `acos`), either sign of `q`.
#[inline]
fn quat_angle(q: glam::Quat) -> f32 {
    2.0 * crate::math::atan2(q.xyz().length(), q.w.abs())
}

macro_rules! quat_common {
    ($ty:ident) => {
        impl<F> Clone for $ty<F> {
            #[inline(always)]
            fn clone(&self) -> Self {
                *self
            }
        }
        impl<F> Copy for $ty<F> {}
        impl<F> PartialEq for $ty<F> {
            #[inline]
            fn eq(&self, o: &Self) -> bool {
                self.0 == o.0
            }
        }
        impl<F: crate::Frame> core::fmt::Debug for $ty<F> {
            fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                write!(f, "{}<{}>{:?}", stringify!($ty), F::NAME, self.0.to_array())
            }
        }
        const _: () = assert!(
            core::mem::size_of::<$ty<crate::World>>() == core::mem::size_of::<glam::Quat>()
                && core::mem::align_of::<$ty<crate::World>>()
                    == core::mem::align_of::<glam::Quat>()
        );
        impl<F> $ty<F> {
            /// No rotation.
            pub const IDENTITY: Self = Self(glam::Quat::IDENTITY, PhantomData);
            /// Wraps a glam quaternion; `None` unless it is finite and of
            /// (nearly) unit length, in which case it is renormalized.
            #[inline]
            pub fn from_glam(q: glam::Quat) -> Option<Self> {
                (q.is_finite() && (q.length_squared() - 1.0).abs() < 1e-3)
                    .then(|| Self(q.normalize(), PhantomData))
            }
            /// The unit quaternion, frame forgotten.
            #[inline(always)]
            pub const fn to_glam(self) -> glam::Quat {
                self.0
            }
            /// Reinterprets the value in frame `G`.
            #[inline(always)]
            pub const fn retag<G>(self) -> $ty<G> {
                $ty(self.0, PhantomData)
            }
            /// True if the two differ by at most `max_angle` (either
            /// quaternion sign counts as the same).
            #[inline]
            pub fn abs_diff_eq(self, other: Self, max_angle: Angle) -> bool {
                quat_angle(self.0 * other.0.conjugate()) <= max_angle.as_rads()
            }
        }
    };
}
quat_common!(Rotation);
quat_common!(Orientation);

impl<F> Rotation<F> {
    /// A rotation by `angle` about the unit `axis` (right-hand rule).
    #[inline]
    pub fn about(axis: Dir3<F>, angle: Angle) -> Self {
        Self(
            glam::Quat::from_axis_angle(axis.0, angle.as_rads()),
            PhantomData,
        )
    }
    /// Rotation about x.
    #[inline]
    pub fn x(angle: Angle) -> Self {
        Self(glam::Quat::from_rotation_x(angle.as_rads()), PhantomData)
    }
    /// Rotation about y.
    #[inline]
    pub fn y(angle: Angle) -> Self {
        Self(glam::Quat::from_rotation_y(angle.as_rads()), PhantomData)
    }
    /// Rotation about z.
    #[inline]
    pub fn z(angle: Angle) -> Self {
        Self(glam::Quat::from_rotation_z(angle.as_rads()), PhantomData)
    }
    /// Euler angles applied in the explicit `order`.
    #[inline]
    pub fn from_euler(order: EulerOrder, a: Angle, b: Angle, c: Angle) -> Self {
        Self(
            glam::Quat::from_euler(order, a.as_rads(), b.as_rads(), c.as_rads()),
            PhantomData,
        )
    }
    /// The Euler angles of this rotation in `order`.
    #[inline]
    pub fn to_euler(self, order: EulerOrder) -> (Angle, Angle, Angle) {
        let (a, b, c) = self.0.to_euler(order);
        (Angle::rads(a), Angle::rads(b), Angle::rads(c))
    }
    /// The shortest rotation taking direction `from` to direction `to`.
    #[inline]
    pub fn between(from: Dir3<F>, to: Dir3<F>) -> Self {
        Self(glam::Quat::from_rotation_arc(from.0, to.0), PhantomData)
    }
    /// The rotation angle in [0°, 180°].
    #[inline]
    pub fn angle(self) -> Angle {
        Angle::rads(quat_angle(self.0))
    }
    /// The opposite rotation.
    #[inline(always)]
    pub fn inverse(self) -> Self {
        Self(self.0.conjugate(), PhantomData)
    }
    /// `self` followed by `next`.
    #[inline(always)]
    pub fn then(self, next: Self) -> Self {
        Self((next.0 * self.0).normalize(), PhantomData)
    }
    /// As a 4×4 matrix within frame `F`.
    #[inline]
    pub fn to_mat4(self) -> Mat4<F, F> {
        Mat4::from_glam(glam::Mat4::from_quat(self.0))
    }
}

crate::impl_affine_for_linear!(Rotation<F>, [F]);
impl<F> Linear for Rotation<F> {
    const ZERO: Self = Self::IDENTITY;
    /// Composition: `self` then `other` (not commutative).
    #[inline(always)]
    fn add(self, other: Self) -> Self {
        self.then(other)
    }
    /// The fraction `s` of the rotation, along the shortest arc.
    #[inline]
    fn scale(self, s: f32) -> Self {
        Self(glam::Quat::IDENTITY.slerp(self.0, s), PhantomData)
    }
    #[inline(always)]
    fn sub(self, other: Self) -> Self {
        self.then(other.inverse())
    }
}

impl<F: AffineFrame> Transform<Vec3<F>> for Rotation<F> {
    type Output = Vec3<F>;
    #[inline(always)]
    fn transform(&self, v: Vec3<F>) -> Vec3<F> {
        Vec3::from_glam(self.0 * v.0)
    }
}
impl<F: AffineFrame> Transform<Dir3<F>> for Rotation<F> {
    type Output = Dir3<F>;
    #[inline(always)]
    fn transform(&self, d: Dir3<F>) -> Dir3<F> {
        // Renormalized so that a direction rotated again and again stays
        // unit (a quaternion is unit only up to rounding).
        crate::dir::renormalized(self.0 * d.0)
    }
}
/// Rotations are orthogonal, so normals rotate like vectors.
impl<F: AffineFrame> Transform<Normal3<F>> for Rotation<F> {
    type Output = Normal3<F>;
    #[inline(always)]
    fn transform(&self, n: Normal3<F>) -> Normal3<F> {
        Normal3::from_glam(self.0 * n.0)
    }
}
impl<F, T> Mul<T> for Rotation<F>
where
    Rotation<F>: Transform<T>,
{
    type Output = <Rotation<F> as Transform<T>>::Output;
    #[inline(always)]
    fn mul(self, value: T) -> Self::Output {
        self.transform(value)
    }
}

impl<F> Orientation<F> {
    /// The orientation reached from `F`'s axes by `rotation`.
    #[inline(always)]
    pub fn from_rotation(rotation: Rotation<F>) -> Self {
        Self(rotation.0, PhantomData)
    }
    /// The orientation whose forward (-z) axis points along `forward`, with
    /// +y as close to `up` as possible; `None` if they are parallel.
    #[inline]
    pub fn looking(forward: Dir3<F>, up: Dir3<F>) -> Option<Self> {
        let right = Dir3::new(forward.to_vec().cross(up.to_vec()))?;
        let up = forward.to_vec().cross(right.to_vec()) * -1.0;
        let m = glam::Mat3::from_cols(right.0, up.0, -forward.0);
        Some(Self(glam::Quat::from_mat3(&m).normalize(), PhantomData))
    }
    /// The rotation from `F`'s axes to this orientation.
    #[inline(always)]
    pub fn to_rotation(self) -> Rotation<F> {
        Rotation(self.0, PhantomData)
    }
    /// The object's forward direction (its local -z) in `F`.
    #[inline]
    pub fn forward(self) -> Dir3<F> {
        Dir3(self.0 * glam::Vec3::NEG_Z, PhantomData)
    }
    /// The object's up direction (its local +y) in `F`.
    #[inline]
    pub fn up(self) -> Dir3<F> {
        Dir3(self.0 * glam::Vec3::Y, PhantomData)
    }
    /// The object's right direction (its local +x) in `F`.
    #[inline]
    pub fn right(self) -> Dir3<F> {
        Dir3(self.0 * glam::Vec3::X, PhantomData)
    }
}

/// Turning an orientation by a rotation (applied in `F`).
impl<F> Add<Rotation<F>> for Orientation<F> {
    type Output = Self;
    // Turning is quaternion multiplication.
    #[inline(always)]
    #[allow(clippy::suspicious_arithmetic_impl)] // quaternion product = composition
    fn add(self, r: Rotation<F>) -> Self {
        Self((r.0 * self.0).normalize(), PhantomData)
    }
}
/// The rotation that turns `other` into `self`.
impl<F> Sub for Orientation<F> {
    type Output = Rotation<F>;
    // The difference of orientations is a quaternion quotient.
    #[inline(always)]
    #[allow(clippy::suspicious_arithmetic_impl)] // quaternion product = composition
    fn sub(self, other: Self) -> Rotation<F> {
        Rotation((self.0 * other.0.conjugate()).normalize(), PhantomData)
    }
}
impl<F> Affine for Orientation<F> {
    type Diff = Rotation<F>;
    #[inline(always)]
    fn diff(self, other: Self) -> Rotation<F> {
        self - other
    }
    #[inline(always)]
    fn offset(self, d: Rotation<F>) -> Self {
        self + d
    }
}
