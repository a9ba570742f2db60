//! Surface normals: covectors that transform with the inverse-transpose.

use core::marker::PhantomData;

use crate::value::{impl_components, impl_linear_ops, impl_tagged_value};
use crate::{Dir3, TangentOperand, Vec3};

/// A surface normal in frame `F`, not necessarily unit length.
///
/// A normal is perpendicular to a surface's tangents. Under a non-uniform
/// scale the point matrix would tilt it off the surface, so normals only
/// transform through a [`NormalMatrix`](crate::NormalMatrix).
///
/// ```
/// use typed_math::{Normal3, Vec3, Model};
/// let n = Normal3::<Model>::new(0.0, 2.0, 0.0);
/// assert_eq!(n.dot(Vec3::new(1.0, 0.0, 0.0)), 0.0);
/// assert_eq!(n.normalize().unwrap().to_vec(), Vec3::Y);
/// ```
#[repr(transparent)]
pub struct Normal3<F>(pub(crate) glam::Vec3, pub(crate) PhantomData<fn() -> F>);

impl_tagged_value!(Normal3, glam::Vec3, mint::Vector3<f32>);
// Sums and scalings of normals stay normals: smooth vertex normals are the
// (weighted) sum of face normals.
impl_linear_ops!(Normal3, glam::Vec3);
impl_components!(Normal3, glam::Vec3, new, x, y, z);

impl<F> Normal3<F> {
    /// Pairing with a tangent vector: zero when the vector lies in the
    /// surface.
    #[inline(always)]
    pub fn dot<V: TangentOperand<F>>(self, v: V) -> f32 {
        self.0.dot(v.dot_glam())
    }
    /// Euclidean length.
    #[inline(always)]
    pub fn length(self) -> f32 {
        self.0.length()
    }
    /// The unit direction of this normal, or `None` for zero or non-finite
    /// normals.
    #[inline]
    pub fn normalize(self) -> Option<Dir3<F>> {
        Dir3::new(Vec3::from_glam(self.0))
    }
    /// The unit direction of this normal, or `fallback` for zero or
    /// non-finite normals.
    ///
    /// ```
    /// use typed_math::{Dir3, Normal3, World};
    /// assert_eq!(Normal3::<World>::new(0.0, 3.0, 0.0).normalize_or(Dir3::Z), Dir3::Y);
    /// assert_eq!(Normal3::<World>::new(0.0, 0.0, 0.0).normalize_or(Dir3::Z), Dir3::Z);
    /// ```
    #[inline]
    pub fn normalize_or(self, fallback: Dir3<F>) -> Dir3<F> {
        Dir3::new(Vec3::from_glam(self.0)).unwrap_or(fallback)
    }
}
