//! The matrix that carries normals: the inverse-transpose of a linear map.

use core::marker::PhantomData;

use crate::transform::impl_tagged_matrix;
use crate::{AffineFrame, Normal3, Transform};

/// Carries surface normals from frame `S` to frame `D`.
///
/// Obtained from [`Mat4::normal_matrix`](crate::Mat4::normal_matrix) or
/// [`Mat3::normal_matrix`](crate::Mat3::normal_matrix) as the
/// inverse-transpose of the linear part, which keeps normals perpendicular to
/// the surface under non-uniform scale. The result is not renormalized.
///
/// ```
/// use typed_math::{Mat4, Model, Normal3, Vec3, World};
/// let squash: Mat4<Model, World> = Mat4::scale(1.0, 0.5, 1.0);
/// let n = Normal3::<Model>::new(1.0, 1.0, 0.0);
/// let t = Vec3::<Model>::new(1.0, -1.0, 0.0); // tangent: n · t = 0
/// let n2 = squash.normal_matrix().unwrap() * n;
/// assert!(n2.dot(squash * t).abs() < 1e-6);
/// ```
#[repr(transparent)]
pub struct NormalMatrix<S, D>(
    pub(crate) glam::Mat3,
    pub(crate) PhantomData<fn() -> (S, D)>,
);

impl_tagged_matrix!(NormalMatrix, glam::Mat3);

impl<S: AffineFrame, D: AffineFrame> Transform<Normal3<S>> for NormalMatrix<S, D> {
    type Output = Normal3<D>;
    #[inline(always)]
    fn transform(&self, n: Normal3<S>) -> Normal3<D> {
        Normal3::from_glam(self.0 * n.0)
    }
}

/// Composition, glam-style: `b * a` applies `a` first.
impl<R, S: AffineFrame, D> Transform<NormalMatrix<R, S>> for NormalMatrix<S, D> {
    type Output = NormalMatrix<R, D>;
    #[inline(always)]
    fn transform(&self, first: NormalMatrix<R, S>) -> NormalMatrix<R, D> {
        self.compose(first)
    }
}
