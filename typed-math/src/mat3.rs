//! Linear maps between frames (no translation).

use core::marker::PhantomData;

use crate::transform::impl_tagged_matrix;
use crate::{AffineFrame, Angle, Dir3, NormalMatrix, Transform, Vec3};

/// A linear map taking vectors in frame `S` to vectors in frame `D`:
/// rotations, scales, shears. Points need an affine [`Mat4`](crate::Mat4).
///
/// ```
/// use typed_math::{degs, Mat3, Model, Vec3, World};
/// let m: Mat3<Model, World> = Mat3::rotate_z(degs(90.0)).then_scale(2.0, 2.0, 2.0);
/// assert!((m * Vec3::<Model>::X).abs_diff_eq(Vec3::new(0.0, 2.0, 0.0), 1e-6));
/// ```
#[repr(transparent)]
pub struct Mat3<S, D>(
    pub(crate) glam::Mat3,
    pub(crate) PhantomData<fn() -> (S, D)>,
);

impl_tagged_matrix!(Mat3, glam::Mat3);

impl<S, D> Mat3<S, D> {
    /// Rotation about the x axis (counter-clockwise looking down the axis).
    #[inline]
    pub fn rotate_x(angle: Angle) -> Self {
        Self::from_glam(glam::Mat3::from_rotation_x(angle.as_rads()))
    }
    /// Rotation about the y axis.
    #[inline]
    pub fn rotate_y(angle: Angle) -> Self {
        Self::from_glam(glam::Mat3::from_rotation_y(angle.as_rads()))
    }
    /// Rotation about the z axis.
    #[inline]
    pub fn rotate_z(angle: Angle) -> Self {
        Self::from_glam(glam::Mat3::from_rotation_z(angle.as_rads()))
    }
    /// Rotation about a unit axis.
    #[inline]
    pub fn rotate(axis: Dir3<D>, angle: Angle) -> Self {
        Self::from_glam(glam::Mat3::from_axis_angle(axis.0, angle.as_rads()))
    }
    /// Scale along the axes.
    #[inline]
    pub fn scale(x: f32, y: f32, z: f32) -> Self {
        Self::from_glam(glam::Mat3::from_diagonal(glam::Vec3::new(x, y, z)))
    }
    /// Follows `self` with a rotation about x, in the destination frame.
    #[inline]
    pub fn then_rotate_x(self, angle: Angle) -> Self {
        Self::from_glam(glam::Mat3::from_rotation_x(angle.as_rads()) * self.0)
    }
    /// Follows `self` with a rotation about y, in the destination frame.
    #[inline]
    pub fn then_rotate_y(self, angle: Angle) -> Self {
        Self::from_glam(glam::Mat3::from_rotation_y(angle.as_rads()) * self.0)
    }
    /// Follows `self` with a rotation about z, in the destination frame.
    #[inline]
    pub fn then_rotate_z(self, angle: Angle) -> Self {
        Self::from_glam(glam::Mat3::from_rotation_z(angle.as_rads()) * self.0)
    }
    /// Follows `self` with a scale along the destination frame's axes.
    #[inline]
    pub fn then_scale(self, x: f32, y: f32, z: f32) -> Self {
        Self::from_glam(glam::Mat3::from_diagonal(glam::Vec3::new(x, y, z)) * self.0)
    }
    /// Determinant: volume scale factor, negative for reflections.
    #[inline]
    pub fn determinant(&self) -> f32 {
        self.0.determinant()
    }
    /// The inverse map `D → S`, or `None` if the matrix is singular or not
    /// finite; singularity is judged relative to each column's scale, as in
    /// [`Mat4::try_inverse`](crate::Mat4::try_inverse).
    #[inline]
    pub fn try_inverse(&self) -> Option<Mat3<D, S>> {
        crate::inverse::inverse_mat3(self.0).map(Mat3::from_glam)
    }
    /// The inverse-transpose that carries normals from `S` to `D`, or
    /// `None` if the matrix is singular.
    #[inline]
    pub fn normal_matrix(&self) -> Option<NormalMatrix<S, D>>
    where
        S: crate::AffineFrame,
        D: crate::AffineFrame,
    {
        self.try_inverse()
            .map(|inv| NormalMatrix::from_glam(inv.0.transpose()))
    }
}

impl<S: AffineFrame, D: AffineFrame> Transform<Vec3<S>> for Mat3<S, D> {
    type Output = Vec3<D>;
    #[inline(always)]
    fn transform(&self, v: Vec3<S>) -> Vec3<D> {
        Vec3::from_glam(self.0 * v.0)
    }
}

/// Composition, glam-style: `b * a` applies `a` first.
impl<R, S: AffineFrame, D> Transform<Mat3<R, S>> for Mat3<S, D> {
    type Output = Mat3<R, D>;
    #[inline(always)]
    fn transform(&self, first: Mat3<R, S>) -> Mat3<R, D> {
        self.compose(first)
    }
}
