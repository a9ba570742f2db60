//! Matrix inversion with a scale-aware singularity test, shared by
//! [`Mat3`](crate::Mat3), [`Mat4`](crate::Mat4) and the inverse projection.
//!
//! A raw determinant says nothing about invertibility in floating point: a
//! uniform scale by 10⁻²⁰ has determinant 10⁻⁸⁰ (zero in `f32`) and is
//! perfectly invertible, while a rank-2 matrix rounds to a small non-zero
//! determinant. So the matrix is first equilibrated: each row, then each
//! column, is divided by its largest magnitude (`m = R·n·C` with diagonal
//! `R`, `C`, so `m⁻¹ = C⁻¹·n⁻¹·R⁻¹` and nothing is lost), which removes
//! every scale applied before or after a well-conditioned map. The matrix
//! counts as singular when the columns of `n` span less than
//! [`SINGULAR_VOLUME`] of the largest volume columns of their lengths can
//! span (Hadamard's bound).

/// Smallest ratio `|det| / Π |columnᵢ|` (after scaling every column to a
/// largest magnitude of one) for a matrix to count as invertible: about the
/// sine of the smallest angle between a column and the span of the others.
/// Below it the `f32` inverse is dominated by rounding error.
pub(crate) const SINGULAR_VOLUME: f32 = 1e-6;

/// Implements `fn $name(m: $glam) -> Option<$glam>` for one glam matrix type.
macro_rules! scale_aware_inverse {
    ($name:ident, $glam:ty, $vec:ty, [$($axis:ident $i:literal),+]) => {
        /// The inverse of `m`, or `None` if `m` is not finite, has a zero
        /// row or column, is (nearly) singular once equilibrated, or has an
        /// inverse that `f32` cannot represent.
        pub(crate) fn $name(m: $glam) -> Option<$glam> {
            if !m.is_finite() {
                return None;
            }
            // Row i's largest magnitude is the largest of the i-th
            // components of the columns. Dividing (not multiplying by a
            // reciprocal) keeps subnormal scales exact instead of
            // overflowing.
            let rows = <$vec>::ZERO $(.max(m.$axis.abs()))+;
            let no_zero_row = rows.min_element() > 0.0;
            if !no_zero_row {
                return None;
            }
            let mut n = m;
            $(n.$axis = m.$axis / rows;)+
            let cols = <$vec>::new($(n.$axis.abs().max_element()),+);
            let no_zero_column = cols.min_element() > 0.0;
            if !no_zero_column {
                return None;
            }
            let mut hadamard = 1.0f32;
            $(
                n.$axis /= cols[$i];
                hadamard *= n.$axis.length();
            )+
            let det = n.determinant();
            // Also false for a NaN determinant.
            let independent = det.abs() > SINGULAR_VOLUME * hadamard;
            if !independent {
                return None;
            }
            // m⁻¹ = C⁻¹·n⁻¹·R⁻¹: column j of n⁻¹ divided by `rows[j]`, and
            // row i divided by `cols[i]`.
            let mut inv = n.inverse();
            $(inv.$axis = inv.$axis / rows[$i] / cols;)+
            inv.is_finite().then_some(inv)
        }
    };
}

scale_aware_inverse!(inverse_mat3, glam::Mat3, glam::Vec3, [x_axis 0, y_axis 1, z_axis 2]);
scale_aware_inverse!(
    inverse_mat4,
    glam::Mat4,
    glam::Vec4,
    [x_axis 0, y_axis 1, z_axis 2, w_axis 3]
);
