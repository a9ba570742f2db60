//! From the rasterizer's per-fragment varying blocks to wide varyings: one
//! transpose of the blocks (glam's 4 × 4 SSE transposes), then each field
//! read at its offset, instead of gathering every float of every field
//! lane by lane.

use crate::program::{MAX_VARYING_FLOATS, VaryingBlock};

use super::LANES;
use super::lanes::{F32x8, Scalar, Wide};

/// The floats of [`LANES`] varying blocks by float: lane `k` of `t[i]` is
/// float `i` of block `k`.
#[inline(always)]
pub fn transpose_blocks(blocks: &[VaryingBlock; LANES]) -> [F32x8; MAX_VARYING_FLOATS] {
    let mut t = [F32x8::default(); MAX_VARYING_FLOATS];
    for chunk in 0..MAX_VARYING_FLOATS / 4 {
        for half in 0..LANES / 4 {
            let b = |i: usize| blocks[half * 4 + i].0[chunk];
            let m = glam::Mat4::from_cols(b(0), b(1), b(2), b(3)).transpose();
            for c in 0..4 {
                t[chunk * 4 + c].0[half] = m.col(c);
            }
        }
    }
    t
}

/// The colours of the lanes of `c`, by one transpose per four lanes.
#[inline(always)]
pub fn colors_of(
    c: Wide<typed_math::Color<typed_math::LinearRgba>>,
) -> [typed_math::Color<typed_math::LinearRgba>; LANES] {
    let [r, g, b, a] = *c.soa();
    let half = |h: usize| glam::Mat4::from_cols(r.0[h], g.0[h], b.0[h], a.0[h]).transpose();
    let (lo, hi) = (half(0), half(1));
    core::array::from_fn(|k| {
        let m = if k < 4 { lo } else { hi };
        typed_math::Color::<typed_math::LinearRgba>::from_glam(m.col(k % 4))
    })
}

/// The colours `c` as one wide value, by one transpose per four lanes
/// (the inverse of [`colors_of`]).
#[inline(always)]
pub fn wide_colors(
    c: &[typed_math::Color<typed_math::LinearRgba>; LANES],
) -> Wide<typed_math::Color<typed_math::LinearRgba>> {
    let half = |h: usize| {
        let col = |i: usize| c[h * 4 + i].to_glam();
        glam::Mat4::from_cols(col(0), col(1), col(2), col(3)).transpose()
    };
    let (lo, hi) = (half(0), half(1));
    Wide::from_soa(core::array::from_fn(|j| F32x8([lo.col(j), hi.col(j)])))
}

/// A wide value read from transposed varying floats ([`transpose_blocks`])
/// at a float offset: implemented for [`Wide`] values and, by `shader!`,
/// for the wide form of every `varyings!` struct of a `#![wide]` module.
pub trait FromFloats: Sized {
    /// The value whose first component is `floats[0]`, the next
    /// `floats[1]`, and so on (zero past the end).
    fn from_floats(floats: &[F32x8]) -> Self;
}

impl<T: Scalar> FromFloats for Wide<T> {
    #[inline(always)]
    fn from_floats(floats: &[F32x8]) -> Self {
        let mut c = T::Soa::default();
        for (j, component) in c.as_mut().iter_mut().enumerate() {
            *component = floats.get(j).copied().unwrap_or_default();
        }
        Wide::from_soa(c)
    }
}
