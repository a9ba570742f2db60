//! The 2 × 2 quads of fragments a GPU shades together, for fragment
//! stages that need derivatives (trilinear texture sampling): the varyings
//! and inputs of the rest of a fragment's quad, interpolated from its
//! triangle exactly as a covered pixel's (helper pixels outside the
//! triangle extrapolate its planes, as on a GPU). Only draws through
//! [`Rasterizer::draw_batched_quads`](crate::Rasterizer::draw_batched_quads)
//! compute them; the other draws never do.

use shaders::{FragmentInput, QuadNeighbours};
use typed_math::{Affine, Color, LinearRgba, Point2};

use crate::raster::{DiscardMask, Interp, interpolate};
use crate::setup::{HALF, ONE, TriSetup};
use crate::state::PipelineState;

/// A batch fragment shader as the tile rasterizer calls it: with the quad
/// neighbours of each fragment when it [wants them](BatchShader::wants_quads),
/// an empty slice otherwise.
pub(crate) trait BatchShader<V> {
    /// Whether `shade` needs the quad neighbours (a constant per type, so
    /// the rasterizer's test folds away).
    fn wants_quads(&self) -> bool;
    /// Whether `shade` may discard fragments (a constant per type). One
    /// that never does lets the rasterizer write depth at the depth test
    /// and collect the fragments of several triangles in one batch.
    fn may_discard(&self) -> bool {
        true
    }
    /// Whether there is a fragment stage at all (a constant per type): a
    /// depth pass has none, and its fragments are never batched.
    fn shades(&self) -> bool {
        true
    }
    fn shade(
        &self,
        inputs: &[FragmentInput],
        varyings: &[V],
        quads: &[QuadNeighbours<V>],
        out: &mut [Color<LinearRgba>],
    ) -> DiscardMask;
}

/// A batch shader without quads (`draw`, `draw_batched`).
pub(crate) struct Plain<F>(pub F);

impl<V, F> BatchShader<V> for Plain<F>
where
    F: Fn(&[FragmentInput], &[V], &mut [Color<LinearRgba>]) -> DiscardMask,
{
    #[inline(always)]
    fn wants_quads(&self) -> bool {
        false
    }
    #[inline(always)]
    fn shade(
        &self,
        inputs: &[FragmentInput],
        varyings: &[V],
        _quads: &[QuadNeighbours<V>],
        out: &mut [Color<LinearRgba>],
    ) -> DiscardMask {
        (self.0)(inputs, varyings, out)
    }
}

/// A batch shader that keeps every fragment (`draw_batched_no_discard`).
pub(crate) struct NoDiscard<F>(pub F);

impl<V, F> BatchShader<V> for NoDiscard<F>
where
    F: Fn(&[FragmentInput], &[V], &mut [Color<LinearRgba>]),
{
    #[inline(always)]
    fn wants_quads(&self) -> bool {
        false
    }
    #[inline(always)]
    fn may_discard(&self) -> bool {
        false
    }
    #[inline(always)]
    fn shade(
        &self,
        inputs: &[FragmentInput],
        varyings: &[V],
        _quads: &[QuadNeighbours<V>],
        out: &mut [Color<LinearRgba>],
    ) -> DiscardMask {
        (self.0)(inputs, varyings, out);
        0
    }
}

/// No fragment stage: a depth pass (`draw_depth`).
pub(crate) struct DepthPass;

impl<V> BatchShader<V> for DepthPass {
    #[inline(always)]
    fn wants_quads(&self) -> bool {
        false
    }
    #[inline(always)]
    fn may_discard(&self) -> bool {
        false
    }
    #[inline(always)]
    fn shades(&self) -> bool {
        false
    }
    #[inline(always)]
    fn shade(
        &self,
        _inputs: &[FragmentInput],
        _varyings: &[V],
        _quads: &[QuadNeighbours<V>],
        _out: &mut [Color<LinearRgba>],
    ) -> DiscardMask {
        // Never called: the rasterizer batches no fragment of a depth pass.
        0
    }
}

/// A batch shader that gets each fragment's quad neighbours
/// (`draw_batched_quads`).
pub(crate) struct WithQuads<F>(pub F);

impl<V, F> BatchShader<V> for WithQuads<F>
where
    F: Fn(&[FragmentInput], &[V], &[QuadNeighbours<V>], &mut [Color<LinearRgba>]) -> DiscardMask,
{
    #[inline(always)]
    fn wants_quads(&self) -> bool {
        true
    }
    #[inline(always)]
    fn shade(
        &self,
        inputs: &[FragmentInput],
        varyings: &[V],
        quads: &[QuadNeighbours<V>],
        out: &mut [Color<LinearRgba>],
    ) -> DiscardMask {
        (self.0)(inputs, varyings, quads, out)
    }
}

/// The top-left, top-right and bottom-left pixels of the quad of the
/// fragment at pixel `(x, y)` of triangle `t`: barycentrics from the exact
/// edge values at their centres, then depth and varyings as for a covered
/// pixel (the same function, so a covered neighbour gets the bits its own
/// fragment gets).
pub(crate) fn neighbours<V: Affine>(
    t: &TriSetup,
    interp: &Interp<V>,
    state: &PipelineState,
    x: u32,
    y: u32,
) -> QuadNeighbours<V> {
    let ed = t.edges();
    let (qx, qy) = (i64::from(x & !1), i64::from(y & !1));
    let pixel = |px: i64, py: i64| {
        let (sx, sy) = (px * ONE + HALF, py * ONE + HALF);
        let l: [f32; 3] =
            core::array::from_fn(|i| (ed.a[i] * sx + ed.b[i] * sy + ed.c[i]) as f32 * t.inv_area);
        let depth = t.depth.at(px as f32, py as f32).clamp(0.0, 1.0);
        let input = FragmentInput {
            position: Point2::new(px as f32 + 0.5, py as f32 + 0.5),
            depth,
            front_facing: t.front_facing,
        };
        (input, interpolate(t, interp, state, l))
    };
    let [a, b, c] = [pixel(qx, qy), pixel(qx + 1, qy), pixel(qx, qy + 1)];
    QuadNeighbours {
        inputs: [a.0, b.0, c.0],
        varyings: [a.1, b.1, c.1],
    }
}
