//! Displacement vectors: differences of points, with a frame.

use core::marker::PhantomData;

use crate::value::{impl_components, impl_linear_ops, impl_tagged_value};
use crate::{Dir3, DotOperand, Normal3};

/// A 2D displacement in frame `F`.
#[repr(transparent)]
pub struct Vec2<F>(pub(crate) glam::Vec2, pub(crate) PhantomData<fn() -> F>);

/// A 3D displacement in frame `F`: the difference of two `Point3<F>`.
///
/// Vectors of one frame form a vector space; vectors of different frames do
/// not mix.
///
/// ```
/// use typed_math::{Vec3, World};
/// let v = Vec3::<World>::new(3.0, 0.0, 4.0);
/// assert_eq!(v.length(), 5.0);
/// assert_eq!((v + v) * 0.5, v);
/// ```
#[repr(transparent)]
pub struct Vec3<F>(pub(crate) glam::Vec3, pub(crate) PhantomData<fn() -> F>);

impl_tagged_value!(Vec2, glam::Vec2, mint::Vector2<f32>);
impl_tagged_value!(Vec3, glam::Vec3, mint::Vector3<f32>);
impl_linear_ops!(Vec2, glam::Vec2);
impl_linear_ops!(Vec3, glam::Vec3);
impl_components!(Vec2, glam::Vec2, new, x, y);
impl_components!(Vec3, glam::Vec3, new, x, y, z);

impl<F> Vec2<F> {
    /// The zero vector.
    pub const ZERO: Self = Self::from_glam(glam::Vec2::ZERO);
    /// Unit x.
    pub const X: Self = Self::from_glam(glam::Vec2::X);
    /// Unit y.
    pub const Y: Self = Self::from_glam(glam::Vec2::Y);

    /// Dot product.
    #[inline(always)]
    pub fn dot(self, other: Self) -> f32 {
        self.0.dot(other.0)
    }
    /// The z component of the 3D cross product: twice the signed area of the
    /// triangle (0, self, other), positive when counter-clockwise.
    #[inline(always)]
    pub fn perp_dot(self, other: Self) -> f32 {
        self.0.perp_dot(other.0)
    }
    /// Euclidean length.
    #[inline(always)]
    pub fn length(self) -> f32 {
        self.0.length()
    }
    /// Squared length (no square root).
    #[inline(always)]
    pub fn length_squared(self) -> f32 {
        self.0.length_squared()
    }
    /// The vector scaled to unit length, or `None` for zero or non-finite
    /// vectors.
    #[inline]
    pub fn try_normalize(self) -> Option<Self> {
        self.0.try_normalize().map(Self::from_glam)
    }
    /// Component-wise product (non-uniform scaling along the frame's axes).
    #[inline(always)]
    pub fn mul_elements(self, other: Self) -> Self {
        Self::from_glam(self.0 * other.0)
    }
}

impl<F> Vec3<F> {
    /// The zero vector.
    pub const ZERO: Self = Self::from_glam(glam::Vec3::ZERO);
    /// Unit x.
    pub const X: Self = Self::from_glam(glam::Vec3::X);
    /// Unit y.
    pub const Y: Self = Self::from_glam(glam::Vec3::Y);
    /// Unit z.
    pub const Z: Self = Self::from_glam(glam::Vec3::Z);

    /// Dot product with a vector, direction or normal of the same frame.
    ///
    /// ```
    /// use typed_math::{Dir3, Vec3, World};
    /// let v = Vec3::<World>::new(1.0, 2.0, 3.0);
    /// assert_eq!(v.dot(v), 14.0);
    /// assert_eq!(v.dot(Dir3::Z), 3.0);
    /// ```
    #[inline(always)]
    pub fn dot<R: DotOperand<F>>(self, other: R) -> f32 {
        self.0.dot(other.dot_glam())
    }
    /// Right-handed cross product.
    #[inline(always)]
    pub fn cross(self, other: Self) -> Self {
        Self::from_glam(self.0.cross(other.0))
    }
    /// Euclidean length.
    #[inline(always)]
    pub fn length(self) -> f32 {
        self.0.length()
    }
    /// Squared length (no square root).
    #[inline(always)]
    pub fn length_squared(self) -> f32 {
        self.0.length_squared()
    }
    /// The unit direction of this vector, or `None` for zero or non-finite
    /// vectors.
    #[inline]
    pub fn normalize(self) -> Option<Dir3<F>> {
        Dir3::new(self)
    }
    /// The unit direction of this vector, or `fallback` for zero or
    /// non-finite vectors: the branch-light form for hot loops.
    ///
    /// ```
    /// use typed_math::{Dir3, Vec3, World};
    /// assert_eq!(Vec3::<World>::new(0.0, 0.0, 2.0).normalize_or(Dir3::Y), Dir3::Z);
    /// assert_eq!(Vec3::<World>::ZERO.normalize_or(Dir3::Y), Dir3::Y);
    /// ```
    #[inline]
    pub fn normalize_or(self, fallback: Dir3<F>) -> Dir3<F> {
        Dir3::new(self).unwrap_or(fallback)
    }
    /// Component-wise product (non-uniform scaling along the frame's axes).
    #[inline(always)]
    pub fn mul_elements(self, other: Self) -> Self {
        Self::from_glam(self.0 * other.0)
    }
    /// The vector read as a surface normal (a covector) in the same frame.
    ///
    /// Only correct where the vector was computed as a normal, e.g. the
    /// cross product of two edges of a triangle in this frame.
    #[inline(always)]
    pub fn to_normal(self) -> Normal3<F> {
        Normal3::from_glam(self.0)
    }
    /// Extends with a z component.
    #[inline(always)]
    pub fn extend_from(v: Vec2<F>, z: f32) -> Self {
        Self::from_glam(v.0.extend(z))
    }
    /// Drops the z component.
    #[inline(always)]
    pub fn truncate(self) -> Vec2<F> {
        Vec2::from_glam(self.0.truncate())
    }
}
