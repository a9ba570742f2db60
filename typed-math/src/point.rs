//! Positions: affine points with a frame.

use core::marker::PhantomData;
use core::ops::{Add, AddAssign, Div, Mul, Sub, SubAssign};

use crate::value::{impl_components, impl_tagged_value};
use crate::{Affine, Normal3, Vec2, Vec3};

/// A 2D position in frame `F` (pixel positions, texture coordinates, ...).
#[repr(transparent)]
pub struct Point2<F>(pub(crate) glam::Vec2, pub(crate) PhantomData<fn() -> F>);

/// A 3D position in frame `F`.
///
/// Points are affine: `point - point` is a [`Vec3`], `point ± vector` is a
/// point, and points neither add nor scale.
///
/// ```
/// use typed_math::{Point3, Vec3, World};
/// let a = Point3::<World>::new(1.0, 2.0, 3.0);
/// let b = a + Vec3::new(1.0, 0.0, 0.0);
/// assert_eq!(b - a, Vec3::X);
/// ```
#[repr(transparent)]
pub struct Point3<F>(pub(crate) glam::Vec3, pub(crate) PhantomData<fn() -> F>);

impl_tagged_value!(Point2, glam::Vec2, mint::Point2<f32>);
impl_tagged_value!(Point3, glam::Vec3, mint::Point3<f32>);
impl_components!(Point2, glam::Vec2, new, x, y);
impl_components!(Point3, glam::Vec3, new, x, y, z);

mod sealed {
    /// Keeps the point-operator traits closed: only this crate decides what
    /// may be added to, subtracted from or multiplied with a point.
    pub trait Sealed {}
}

/// Implemented by what may be added to (or subtracted from) the point type
/// `P`: only the vector of the same dimension and frame.
#[diagnostic::on_unimplemented(
    message = "cannot add or subtract `{Self}` to or from `{P}`",
    label = "a point accepts only a vector of its own frame here",
    note = "points cannot be added: subtract two points to get a vector (`p - q`), \
            or add a vector (`p + v`); to average points use `lerp` or `barycentric`",
    note = "values of different frames never mix: transform one into the other's frame first"
)]
pub trait PointOffset<P>: Copy + sealed::Sealed {
    #[doc(hidden)]
    fn add_to(self, p: P) -> P;
    #[doc(hidden)]
    fn sub_from(self, p: P) -> P;
}

/// Never implemented: it exists to explain why a point cannot be scaled.
///
/// `S: ScalePoint<P>` would mean "the scalar `S` scales the point type `P`".
/// The bound sits on the scalar rather than on the point so that `p * 2.0`,
/// `2.0 * p` and `p / 2.0` all report this trait's message (a bound on the
/// left operand of an operator is reported by rustc as a bare E0369).
#[diagnostic::on_unimplemented(
    message = "cannot scale the point `{P}` by `{Self}`",
    label = "points cannot be scaled",
    note = "scaling a point depends on the origin: scale the vector from an origin \
            (`origin + (p - origin) * s`), or apply a scale transform (`Mat4::scale`)",
    note = "to average points use `lerp`, `barycentric` or `affine_combination`"
)]
pub trait ScalePoint<P>: sealed::Sealed {}

macro_rules! point_ops {
    ($point:ident, $vec:ident) => {
        impl<F> PointOffset<$point<F>> for $vec<F> {
            #[inline(always)]
            fn add_to(self, p: $point<F>) -> $point<F> {
                $point::from_glam(p.0 + self.0)
            }
            #[inline(always)]
            fn sub_from(self, p: $point<F>) -> $point<F> {
                $point::from_glam(p.0 - self.0)
            }
        }
        impl<F, V: PointOffset<$point<F>>> Add<V> for $point<F> {
            type Output = Self;
            #[inline(always)]
            fn add(self, v: V) -> Self {
                v.add_to(self)
            }
        }
        impl<F, V: PointOffset<$point<F>>> AddAssign<V> for $point<F> {
            #[inline(always)]
            fn add_assign(&mut self, v: V) {
                *self = v.add_to(*self);
            }
        }
        impl<F, V: PointOffset<$point<F>>> SubAssign<V> for $point<F> {
            #[inline(always)]
            fn sub_assign(&mut self, v: V) {
                *self = v.sub_from(*self);
            }
        }
        /// `point - point = vector`, `point - vector = point`.
        impl<F, R: PointSub<$point<F>>> Sub<R> for $point<F> {
            type Output = R::Output;
            #[inline(always)]
            fn sub(self, rhs: R) -> R::Output {
                rhs.sub_from_point(self)
            }
        }
        impl<F> PointSub<$point<F>> for $point<F> {
            type Output = $vec<F>;
            #[inline(always)]
            fn sub_from_point(self, p: $point<F>) -> $vec<F> {
                $vec::from_glam(p.0 - self.0)
            }
        }
        impl<F> PointSub<$point<F>> for $vec<F> {
            type Output = $point<F>;
            #[inline(always)]
            fn sub_from_point(self, p: $point<F>) -> $point<F> {
                self.sub_from(p)
            }
        }
        impl<F, S> Mul<S> for $point<F>
        where
            S: ScalePoint<$point<F>>,
        {
            type Output = Self;
            fn mul(self, _: S) -> Self {
                unreachable!("ScalePoint has no implementations")
            }
        }
        impl<F> Mul<$point<F>> for f32
        where
            f32: ScalePoint<$point<F>>,
        {
            type Output = $point<F>;
            fn mul(self, _: $point<F>) -> $point<F> {
                unreachable!("ScalePoint has no implementations")
            }
        }
        impl<F, S> Div<S> for $point<F>
        where
            S: ScalePoint<$point<F>>,
        {
            type Output = Self;
            fn div(self, _: S) -> Self {
                unreachable!("ScalePoint has no implementations")
            }
        }
        impl<F> Affine for $point<F> {
            type Diff = $vec<F>;
            #[inline(always)]
            fn diff(self, other: Self) -> $vec<F> {
                self - other
            }
            #[inline(always)]
            fn offset(self, d: $vec<F>) -> Self {
                self + d
            }
        }
    };
}

/// Implemented by what may be subtracted from the point type `P`: a point of
/// the same frame (giving a vector) or a vector of the same frame (giving a
/// point).
#[diagnostic::on_unimplemented(
    message = "cannot subtract `{Self}` from `{P}`",
    label = "only a point or a vector of the same frame can be subtracted here",
    note = "values of different frames never mix: transform one into the other's frame first"
)]
pub trait PointSub<P>: Copy + sealed::Sealed {
    /// `Vec` for point − point, the point type for point − vector.
    type Output;
    #[doc(hidden)]
    fn sub_from_point(self, p: P) -> Self::Output;
}

point_ops!(Point2, Vec2);
point_ops!(Point3, Vec3);

/// Never implemented: it exists to explain why a normal does not move a
/// point (`p + n`, `p - n`, `p += n`, `p -= n`), with a headline of its own
/// rather than the general "cannot add" of [`PointOffset`].
///
/// The bound sits on [`PointMovedBy`], a type of its own, because rustc
/// reports the message of the outermost bound whose self type matches the
/// failing one's (here that would be [`PointOffset`]'s, keyed on the normal).
#[diagnostic::on_unimplemented(
    message = "cannot move the point `{P}` by the normal `{N}`",
    label = "a normal is a surface orientation, not a displacement",
    note = "to move along a normal, add a direction times a distance: \
            `p + n.normalize_or(fallback) * d`",
    note = "a normal also transforms differently from a vector (by the inverse transpose), \
            which is why the two are separate types"
)]
pub trait DisplaceByNormal<P, N>: sealed::Sealed {}

/// The subject of [`DisplaceByNormal`]'s refusal: moving a `P` by an `N`.
/// Never constructed.
pub struct PointMovedBy<P, N>(PhantomData<fn() -> (P, N)>);

impl<P, N> sealed::Sealed for PointMovedBy<P, N> {}
impl<F> sealed::Sealed for Normal3<F> {}

// A normal is offered as a point offset only so that the refusal reports
// `DisplaceByNormal`'s message; the bound never holds.
impl<F, G> PointOffset<Point3<F>> for Normal3<G>
where
    PointMovedBy<Point3<F>, Normal3<G>>: DisplaceByNormal<Point3<F>, Normal3<G>>,
{
    fn add_to(self, _: Point3<F>) -> Point3<F> {
        unreachable!("DisplaceByNormal has no implementations")
    }
    fn sub_from(self, _: Point3<F>) -> Point3<F> {
        unreachable!("DisplaceByNormal has no implementations")
    }
}
impl<F, G> PointSub<Point3<F>> for Normal3<G>
where
    PointMovedBy<Point3<F>, Normal3<G>>: DisplaceByNormal<Point3<F>, Normal3<G>>,
{
    type Output = Point3<F>;
    fn sub_from_point(self, _: Point3<F>) -> Point3<F> {
        unreachable!("DisplaceByNormal has no implementations")
    }
}
impl<F> sealed::Sealed for Point2<F> {}
impl<F> sealed::Sealed for Point3<F> {}
impl<F> sealed::Sealed for Vec2<F> {}
impl<F> sealed::Sealed for Vec3<F> {}
// Scalars appear in `ScalePoint` bounds, which are never satisfied.
impl sealed::Sealed for f32 {}

impl<F> Point2<F> {
    /// The origin of frame `F`.
    pub const ORIGIN: Self = Self::from_glam(glam::Vec2::ZERO);

    /// Distance to another point.
    #[inline(always)]
    pub fn distance(self, other: Self) -> f32 {
        self.0.distance(other.0)
    }
    /// The vector from the origin of `F` to this point.
    #[inline(always)]
    pub const fn to_vec(self) -> Vec2<F> {
        Vec2::from_glam(self.0)
    }
}

impl<F> Point3<F> {
    /// The origin of frame `F`.
    pub const ORIGIN: Self = Self::from_glam(glam::Vec3::ZERO);

    /// Distance to another point.
    #[inline(always)]
    pub fn distance(self, other: Self) -> f32 {
        self.0.distance(other.0)
    }
    /// Squared distance to another point.
    #[inline(always)]
    pub fn distance_squared(self, other: Self) -> f32 {
        self.0.distance_squared(other.0)
    }
    /// The vector from the origin of `F` to this point.
    #[inline(always)]
    pub const fn to_vec(self) -> Vec3<F> {
        Vec3::from_glam(self.0)
    }
    /// Component-wise minimum (corner of a bounding box).
    #[inline(always)]
    pub fn min(self, other: Self) -> Self {
        Self::from_glam(self.0.min(other.0))
    }
    /// Component-wise maximum (corner of a bounding box).
    #[inline(always)]
    pub fn max(self, other: Self) -> Self {
        Self::from_glam(self.0.max(other.0))
    }
    /// Drops the z coordinate.
    #[inline(always)]
    pub fn truncate(self) -> Point2<F> {
        Point2::from_glam(self.0.truncate())
    }
}
