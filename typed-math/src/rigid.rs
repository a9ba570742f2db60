//! Rigid motions: rotation then translation, with a cheap exact inverse.

use core::marker::PhantomData;
use core::ops::Mul;

use crate::{AffineFrame, Dir3, Mat4, Normal3, Orientation, Point3, Rotation, Transform, Vec3};

/// A rigid motion from frame `S` to frame `D` (rotation, then translation):
/// the pose of a camera or of an unscaled object. Cheaper to invert and
/// compose than a [`Mat4`], and normals need no separate matrix.
///
/// ```
/// use typed_math::{degs, Dir3, Model, Orientation, Point3, Rigid, Rotation, World};
/// let pose: Rigid<Model, World> = Rigid::from_pose(
///     Point3::new(1.0, 0.0, 0.0),
///     Orientation::from_rotation(Rotation::about(Dir3::Z, degs(90.0))),
/// );
/// let p = pose * Point3::<Model>::new(1.0, 0.0, 0.0);
/// assert!(p.abs_diff_eq(Point3::new(1.0, 1.0, 0.0), 1e-6));
/// assert!((pose.inverse() * p).abs_diff_eq(Point3::new(1.0, 0.0, 0.0), 1e-6));
/// ```
#[repr(C)]
pub struct Rigid<S, D> {
    rotation: glam::Quat,
    translation: glam::Vec3,
    frames: PhantomData<fn() -> (S, D)>,
}

impl<S, D> Clone for Rigid<S, D> {
    #[inline(always)]
    fn clone(&self) -> Self {
        *self
    }
}
impl<S, D> Copy for Rigid<S, D> {}
impl<S, D> PartialEq for Rigid<S, D> {
    fn eq(&self, o: &Self) -> bool {
        self.rotation == o.rotation && self.translation == o.translation
    }
}
impl<S: crate::Frame, D: crate::Frame> core::fmt::Debug for Rigid<S, D> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(
            f,
            "Rigid<{}, {}> {{ rotation: {:?}, translation: {:?} }}",
            S::NAME,
            D::NAME,
            self.rotation.to_array(),
            self.translation.to_array()
        )
    }
}

impl<S, D> Rigid<S, D> {
    /// No motion: frames `S` and `D` coincide.
    pub const IDENTITY: Self = Self::new(Rotation::IDENTITY, Vec3::ZERO);

    /// Rotation `rotation` (about `D`'s origin), then translation.
    #[inline(always)]
    pub const fn new(rotation: Rotation<D>, translation: Vec3<D>) -> Self {
        Self {
            rotation: rotation.0,
            translation: translation.0,
            frames: PhantomData,
        }
    }
    /// The motion that places `S`'s origin at `position` with `S`'s axes
    /// turned to `orientation`: an object's model-to-world transform.
    #[inline(always)]
    pub const fn from_pose(position: Point3<D>, orientation: Orientation<D>) -> Self {
        Self {
            rotation: orientation.0,
            translation: position.0,
            frames: PhantomData,
        }
    }
    /// A pure translation.
    #[inline(always)]
    pub const fn translate(v: Vec3<D>) -> Self {
        Self::new(Rotation::IDENTITY, v)
    }
    /// A pure rotation.
    #[inline(always)]
    pub const fn rotate(r: Rotation<D>) -> Self {
        Self::new(r, Vec3::ZERO)
    }
    /// The rotation part.
    #[inline(always)]
    pub fn rotation(&self) -> Rotation<D> {
        Rotation(self.rotation, PhantomData)
    }
    /// The translation part: where `S`'s origin lands in `D`.
    #[inline(always)]
    pub fn translation(&self) -> Vec3<D> {
        Vec3::from_glam(self.translation)
    }
    /// The exact inverse `D → S` (always exists).
    #[inline]
    pub fn inverse(&self) -> Rigid<D, S> {
        let inv = self.rotation.conjugate();
        Rigid {
            rotation: inv,
            translation: -(inv * self.translation),
            frames: PhantomData,
        }
    }
    /// Applies `self`, then `next`.
    #[inline]
    pub fn then<E>(&self, next: Rigid<D, E>) -> Rigid<S, E>
    where
        D: AffineFrame,
    {
        Rigid {
            rotation: (next.rotation * self.rotation).normalize(),
            translation: next.rotation * self.translation + next.translation,
            frames: PhantomData,
        }
    }
    /// Applies `first`, then `self`.
    #[inline]
    pub fn compose<R>(&self, first: Rigid<R, S>) -> Rigid<R, D>
    where
        S: AffineFrame,
    {
        first.then(*self)
    }
    /// As a 4×4 affine matrix.
    #[inline]
    pub fn to_mat4(&self) -> Mat4<S, D> {
        Mat4::from_glam(glam::Mat4::from_rotation_translation(
            self.rotation,
            self.translation,
        ))
    }
    /// Reinterprets the motion as mapping `S2` to `D2`.
    #[inline(always)]
    pub const fn retag<S2, D2>(self) -> Rigid<S2, D2> {
        Rigid {
            rotation: self.rotation,
            translation: self.translation,
            frames: PhantomData,
        }
    }
}

impl<S: AffineFrame, D: AffineFrame> Transform<Point3<S>> for Rigid<S, D> {
    type Output = Point3<D>;
    #[inline(always)]
    fn transform(&self, p: Point3<S>) -> Point3<D> {
        Point3::from_glam(self.rotation * p.0 + self.translation)
    }
}
impl<S: AffineFrame, D: AffineFrame> Transform<Vec3<S>> for Rigid<S, D> {
    type Output = Vec3<D>;
    #[inline(always)]
    fn transform(&self, v: Vec3<S>) -> Vec3<D> {
        Vec3::from_glam(self.rotation * v.0)
    }
}
impl<S: AffineFrame, D: AffineFrame> Transform<Dir3<S>> for Rigid<S, D> {
    type Output = Dir3<D>;
    #[inline(always)]
    fn transform(&self, d: Dir3<S>) -> Dir3<D> {
        // Renormalized like `Rotation * Dir3`, so repeated motions stay unit.
        crate::dir::renormalized(self.rotation * d.0)
    }
}
/// Rigid motions preserve angles, so normals rotate like vectors.
impl<S: AffineFrame, D: AffineFrame> Transform<Normal3<S>> for Rigid<S, D> {
    type Output = Normal3<D>;
    #[inline(always)]
    fn transform(&self, n: Normal3<S>) -> Normal3<D> {
        Normal3::from_glam(self.rotation * n.0)
    }
}
impl<R, S: AffineFrame, D> Transform<Rigid<R, S>> for Rigid<S, D> {
    type Output = Rigid<R, D>;
    #[inline(always)]
    fn transform(&self, first: Rigid<R, S>) -> Rigid<R, D> {
        self.compose(first)
    }
}
impl<S, D, T> Mul<T> for Rigid<S, D>
where
    Rigid<S, D>: Transform<T>,
{
    type Output = <Rigid<S, D> as Transform<T>>::Output;
    #[inline(always)]
    fn mul(self, value: T) -> Self::Output {
        self.transform(value)
    }
}
