//! The algebra that separates points from vectors.
//!
//! A [`Linear`] type is a vector space: values add and scale. An [`Affine`]
//! type is a space of positions: two positions differ by a `Linear`
//! displacement, and a displacement moves a position, but positions neither
//! add nor scale. Interpolation is an affine operation, so [`lerp`] and
//! [`barycentric`] work on both without any escape hatch.

/// A vector space over `f32`: displacements, directions of motion, colours in
/// linear light, homogeneous clip coordinates.
pub trait Linear: Copy {
    /// The additive identity.
    const ZERO: Self;
    /// Vector addition.
    fn add(self, other: Self) -> Self;
    /// Multiplication by a scalar.
    fn scale(self, s: f32) -> Self;
    /// `self - other`, derived from addition and scaling.
    #[inline(always)]
    fn sub(self, other: Self) -> Self {
        self.add(other.scale(-1.0))
    }
}

/// A space of positions whose differences live in the [`Linear`] space
/// `Diff`. Every `Linear` type of this crate is affine over itself
/// (user types opt in with [`impl_affine_for_linear!`](crate::impl_affine_for_linear)),
/// and tuples of affine values are affine.
#[diagnostic::on_unimplemented(
    message = "`{Self}` cannot be interpolated",
    label = "not an affine or linear type",
    note = "interpolation needs `Affine` (points, orientations) or `Linear` (vectors, linear colours); \
            sRGB-encoded colours must be converted to linear space first"
)]
pub trait Affine: Copy {
    /// The displacement between two values.
    type Diff: Linear;
    /// The displacement that takes `other` to `self` (`self - other`).
    fn diff(self, other: Self) -> Self::Diff;
    /// `self` moved by `d`.
    fn offset(self, d: Self::Diff) -> Self;
}

/// Makes a [`Linear`] type [`Affine`] over itself (a vector space is an
/// affine space whose differences are its own elements), so that `lerp` and
/// `barycentric` accept it.
///
/// ```
/// use typed_math::{impl_affine_for_linear, lerp, Linear};
/// #[derive(Clone, Copy, Debug, PartialEq)]
/// struct Weight(f32);
/// impl Linear for Weight {
///     const ZERO: Self = Weight(0.0);
///     fn add(self, o: Self) -> Self { Weight(self.0 + o.0) }
///     fn scale(self, s: f32) -> Self { Weight(self.0 * s) }
/// }
/// impl_affine_for_linear!(Weight);
/// assert_eq!(lerp(Weight(0.0), Weight(2.0), 0.25), Weight(0.5));
/// ```
#[macro_export]
macro_rules! impl_affine_for_linear {
    ($ty:ty) => {
        $crate::impl_affine_for_linear!($ty, []);
    };
    ($ty:ty, [$($gen:tt)*]) => {
        impl<$($gen)*> $crate::Affine for $ty {
            type Diff = Self;
            #[inline(always)]
            fn diff(self, other: Self) -> Self {
                $crate::Linear::sub(self, other)
            }
            #[inline(always)]
            fn offset(self, d: Self) -> Self {
                $crate::Linear::add(self, d)
            }
        }
    };
}

/// Scalars are a vector space.
impl Linear for f32 {
    const ZERO: Self = 0.0;
    #[inline(always)]
    fn add(self, other: Self) -> Self {
        self + other
    }
    #[inline(always)]
    fn scale(self, s: f32) -> Self {
        self * s
    }
}
impl_affine_for_linear!(f32);

macro_rules! glam_linear {
    ($($ty:ty),*) => {$(
        /// Plain glam vectors, for gradual adoption (frame-less).
        impl Linear for $ty {
            const ZERO: Self = <$ty>::ZERO;
            #[inline(always)]
            fn add(self, other: Self) -> Self {
                self + other
            }
            #[inline(always)]
            fn scale(self, s: f32) -> Self {
                self * s
            }
        }
        impl_affine_for_linear!($ty);
    )*};
}
glam_linear!(glam::Vec2, glam::Vec3, glam::Vec4);

/// Tuples of affine values are affine component-wise, so varyings can be
/// plain tuples such as `(Point3<World>, Normal3<World>, Point2<Uv>)`.
macro_rules! tuple_affine {
    ($($name:ident $idx:tt),+) => {
        impl<$($name: Linear),+> Linear for ($($name,)+) {
            const ZERO: Self = ($($name::ZERO,)+);
            #[inline(always)]
            fn add(self, other: Self) -> Self {
                ($(self.$idx.add(other.$idx),)+)
            }
            #[inline(always)]
            fn scale(self, s: f32) -> Self {
                ($(self.$idx.scale(s),)+)
            }
        }
        impl<$($name: Affine),+> Affine for ($($name,)+) {
            type Diff = ($($name::Diff,)+);
            #[inline(always)]
            fn diff(self, other: Self) -> Self::Diff {
                ($(self.$idx.diff(other.$idx),)+)
            }
            #[inline(always)]
            fn offset(self, d: Self::Diff) -> Self {
                ($(self.$idx.offset(d.$idx),)+)
            }
        }
    };
}
tuple_affine!(A 0);
tuple_affine!(A 0, B 1);
tuple_affine!(A 0, B 1, C 2);
tuple_affine!(A 0, B 1, C 2, D 3);
tuple_affine!(A 0, B 1, C 2, D 3, E 4);
tuple_affine!(A 0, B 1, C 2, D 3, E 4, G 5);

/// Linear interpolation: `a` at `t = 0`, `b` at `t = 1`.
///
/// ```
/// use typed_math::{lerp, Point3, World};
/// let a = Point3::<World>::new(0.0, 0.0, 0.0);
/// let b = Point3::<World>::new(2.0, 4.0, 0.0);
/// assert_eq!(lerp(a, b, 0.5), Point3::new(1.0, 2.0, 0.0));
/// ```
#[inline(always)]
pub fn lerp<T: Affine>(a: T, b: T, t: f32) -> T {
    a.offset(b.diff(a).scale(t))
}

/// The point with barycentric coordinates `(1 - u - v, u, v)` in the triangle
/// `a, b, c`. The weights sum to one by construction, so the result is always
/// a valid affine combination.
///
/// ```
/// use typed_math::{barycentric, Point2, Screen};
/// let [a, b, c] = [(0.0, 0.0), (3.0, 0.0), (0.0, 3.0)].map(|(x, y)| Point2::<Screen>::new(x, y));
/// assert_eq!(barycentric(a, b, c, 1.0 / 3.0, 1.0 / 3.0), Point2::new(1.0, 1.0));
/// ```
#[inline(always)]
pub fn barycentric<T: Affine>(a: T, b: T, c: T, u: f32, v: f32) -> T {
    a.offset(Linear::add(b.diff(a).scale(u), c.diff(a).scale(v)))
}

/// Largest deviation of the weight sum from one that [`affine_combination`]
/// accepts.
pub const AFFINE_WEIGHT_TOLERANCE: f32 = 1e-5;

/// `Σ wᵢ·pᵢ` for weights that sum to one (within
/// [`AFFINE_WEIGHT_TOLERANCE`]); `None` if the slices are empty, differ in
/// length, or the weights do not sum to one.
///
/// ```
/// use typed_math::{affine_combination, Point3, World};
/// let p = [Point3::<World>::new(0.0, 0.0, 0.0), Point3::new(4.0, 0.0, 0.0)];
/// assert_eq!(affine_combination(&p, &[0.75, 0.25]), Some(Point3::new(1.0, 0.0, 0.0)));
/// assert_eq!(affine_combination(&p, &[1.0, 1.0]), None);
/// ```
pub fn affine_combination<T: Affine>(points: &[T], weights: &[f32]) -> Option<T> {
    let (&first, rest) = points.split_first()?;
    if points.len() != weights.len() {
        return None;
    }
    let total: f32 = weights.iter().sum();
    // Written so that a NaN total is rejected too.
    let sums_to_one = (total - 1.0).abs() <= AFFINE_WEIGHT_TOLERANCE;
    if !sums_to_one {
        return None;
    }
    let offset = rest
        .iter()
        .zip(&weights[1..])
        .fold(T::Diff::ZERO, |acc, (&p, &w)| {
            acc.add(p.diff(first).scale(w))
        });
    Some(first.offset(offset))
}

/// The mean of `values` (the centroid of points, the average of colours),
/// without allocating; `None` if there are none.
///
/// Sums the offsets from the first value, so points far from the origin
/// lose no more precision than their spread needs.
///
/// ```
/// use typed_math::{centroid, Point3, World};
/// let corners = [(0.0, 0.0), (4.0, 0.0), (4.0, 2.0), (0.0, 2.0)]
///     .map(|(x, y)| Point3::<World>::new(x, y, 0.0));
/// assert_eq!(centroid(corners), Some(Point3::new(2.0, 1.0, 0.0)));
/// assert_eq!(centroid(core::iter::empty::<Point3<World>>()), None);
/// ```
pub fn centroid<T: Affine, I: IntoIterator<Item = T>>(values: I) -> Option<T> {
    let mut values = values.into_iter();
    let first = values.next()?;
    let (sum, count) = values.fold((T::Diff::ZERO, 1u64), |(sum, n), p| {
        (sum.add(p.diff(first)), n + 1)
    });
    Some(first.offset(sum.scale(1.0 / count as f32)))
}
