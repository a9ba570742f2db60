//! From the rasterizer's per-fragment varying blocks to wide varyings: one
//! transpose of the blocks (glam's 4 × 4 SSE transposes), then each field
//! read at its offset, instead of gathering every float of every field
//! lane by lane.

use crate::program::{MAX_VARYING_FLOATS, VaryingBlock};

use super::LANES;
use super::lanes::{Scalar, Wide};

/// The floats of [`LANES`] varying blocks by float: `t[i][k]` is float `i`
/// of block `k`.
#[inline(always)]
pub fn transpose_blocks(blocks: &[VaryingBlock; LANES]) -> [[f32; LANES]; MAX_VARYING_FLOATS] {
    let mut t = [[0.0; LANES]; MAX_VARYING_FLOATS];
    for chunk in 0..MAX_VARYING_FLOATS / 4 {
        for half in 0..LANES / 4 {
            let b = |i: usize| blocks[half * 4 + i].0[chunk];
            let m = glam::Mat4::from_cols(b(0), b(1), b(2), b(3)).transpose();
            for (c, row) in m.to_cols_array_2d().iter().enumerate() {
                t[chunk * 4 + c][half * 4..half * 4 + 4].copy_from_slice(row);
            }
        }
    }
    t
}

/// A wide value read from transposed varying floats ([`transpose_blocks`])
/// at a float offset: implemented for [`Wide`] values and, by `shader!`,
/// for the wide form of every `varyings!` struct of a `#![wide]` module.
pub trait FromFloats: Sized {
    /// The value whose first component is `floats[0]`, the next
    /// `floats[1]`, and so on (zero past the end).
    fn from_floats(floats: &[[f32; LANES]]) -> Self;
}

impl<T: Scalar> FromFloats for Wide<T> {
    #[inline(always)]
    fn from_floats(floats: &[[f32; LANES]]) -> Self {
        let mut c = T::Soa::default();
        for (j, component) in c.as_mut().iter_mut().enumerate() {
            *component = floats.get(j).copied().unwrap_or([0.0; LANES]);
        }
        Wide::from_soa(c)
    }
}
