//! The transforms a node may be placed by: anything that maps the child's
//! frame into its parent's.

use typed_math::{AffineFrame, Mat4, Rigid};

/// A transform from a child's frame `C` into its parent's frame `P`: a
/// rigid motion or an affine matrix.
///
/// The bound on `P` is what makes a transform given to the wrong parent a
/// compile error: adding a child under a `NodeHandle<Steering>` needs a
/// `LocalTransform<_, Steering>`.
#[diagnostic::on_unimplemented(
    message = "`{Self}` does not place a child in the parent's frame `{P}`",
    label = "this transform maps into another frame than the parent node's",
    note = "a child of a `NodeHandle<{P}>` needs a local transform typed `Child -> {P}` \
            (`Rigid<Child, {P}>` or `Mat4<Child, {P}>`)"
)]
pub trait LocalTransform<C, P> {
    /// The transform as a matrix.
    fn to_local_mat4(&self) -> Mat4<C, P>;
}

impl<C: AffineFrame, P: AffineFrame> LocalTransform<C, P> for Mat4<C, P> {
    #[inline]
    fn to_local_mat4(&self) -> Mat4<C, P> {
        *self
    }
}

impl<C: AffineFrame, P: AffineFrame> LocalTransform<C, P> for Rigid<C, P> {
    #[inline]
    fn to_local_mat4(&self) -> Mat4<C, P> {
        self.to_mat4()
    }
}
