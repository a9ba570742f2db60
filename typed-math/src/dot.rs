//! Dot products between the vector-like values of one frame: vectors,
//! unit directions and normals pair with each other as a ray tracer needs
//! (`v.dot(dir)`, `n.dot(light_dir)`), and never across frames.

use crate::{Dir3, Normal3, Vec3};

mod sealed {
    /// Keeps the operand traits closed: only this crate decides what pairs.
    pub trait Sealed {}
}
impl<F> sealed::Sealed for Vec3<F> {}
impl<F> sealed::Sealed for Dir3<F> {}
impl<F> sealed::Sealed for Normal3<F> {}

/// What a [`Vec3<F>`] or [`Dir3<F>`] may be dotted with: a [`Vec3`], a
/// [`Dir3`] or a [`Normal3`] of the same frame `F`.
///
/// ```
/// use typed_math::{Dir3, Normal3, Vec3, World};
/// let v = Vec3::<World>::new(0.0, 3.0, 4.0);
/// assert_eq!(v.dot(Dir3::Y), 3.0);
/// assert_eq!(v.dot(Normal3::new(0.0, 0.0, 2.0)), 8.0);
/// assert_eq!(Dir3::<World>::Z.dot(v), 4.0);
/// ```
#[diagnostic::on_unimplemented(
    message = "cannot take the dot product with `{Self}` here",
    label = "expected a `Vec3`, `Dir3` or `Normal3` of frame `{F}`",
    note = "dot products pair vectors, directions and normals of one frame; \
            transform one operand into the other's frame first"
)]
pub trait DotOperand<F>: Copy + sealed::Sealed {
    #[doc(hidden)]
    fn dot_glam(self) -> glam::Vec3;
}

/// What a [`Normal3<F>`] may be paired with: a tangent [`Vec3`] or
/// [`Dir3`] of the same frame `F` (a normal is a covector: pairing two
/// normals has no frame-independent meaning).
///
/// ```
/// use typed_math::{Dir3, Normal3, World};
/// let n = Normal3::<World>::new(0.0, 2.0, 0.0);
/// assert_eq!(n.dot(Dir3::Y), 2.0);
/// ```
#[diagnostic::on_unimplemented(
    message = "cannot pair the normal `Normal3<{F}>` with `{Self}`",
    label = "expected a `Vec3` or `Dir3` of frame `{F}`",
    note = "a normal pairs with vectors and directions of its own frame; \
            to compare two normals, normalize both (`.normalize()`) and dot the `Dir3`s"
)]
pub trait TangentOperand<F>: DotOperand<F> {}

impl<F> DotOperand<F> for Vec3<F> {
    #[inline(always)]
    fn dot_glam(self) -> glam::Vec3 {
        self.0
    }
}
impl<F> DotOperand<F> for Dir3<F> {
    #[inline(always)]
    fn dot_glam(self) -> glam::Vec3 {
        self.0
    }
}
impl<F> DotOperand<F> for Normal3<F> {
    #[inline(always)]
    fn dot_glam(self) -> glam::Vec3 {
        self.0
    }
}
impl<F> TangentOperand<F> for Vec3<F> {}
impl<F> TangentOperand<F> for Dir3<F> {}
