//! 4× multisampling with the Vulkan standard sample locations, as a GPU
//! without sample shading does it: coverage and depth per sample, the
//! fragment shaded once per pixel and triangle (at the pixel centre, where
//! its varyings and depth input are interpolated), its colour written to
//! the samples it covers and passes the depth test at, and the pixel
//! resolved as the average of its samples in linear light.
//!
//! Coverage uses the same fixed-point edge functions and top-left rule as
//! one sample per pixel, evaluated at the samples (exact integers: the
//! locations are multiples of 1/8 pixel). Depth follows llvmpipe's
//! multisample setup: the plane refers to the pixel corner and is
//! evaluated at `x + sₓ`, `y + s_y`.

use typed_math::Affine;

use shaders::cpu::Arithmetic;

use crate::merge::{Srgb8Encoder, merge_linear, merge_srgb8, replace_srgb8};
use crate::quad::BatchShader;
use crate::raster::{
    Batch, Interp, MAX_BATCH, TileCounts, depth_test4, push_fragment, shade_batch,
};
use crate::setup::{HALF, ONE, TriSetup};
use crate::state::{Blend, PipelineState};
use crate::target::{ColorTileMut, TileMut, in_tile};

/// The Vulkan standard locations of 4 samples within a pixel, in sample
/// order (Vulkan spec, "Multisampling": `standardSampleLocations`).
pub const SAMPLE_LOCATIONS_4X: [[f32; 2]; 4] = [
    [0.375, 0.125],
    [0.875, 0.375],
    [0.125, 0.625],
    [0.625, 0.875],
];

/// The sample locations relative to the pixel centre, in fixed point.
const OFFSET_X: [i64; 4] = [-32, 96, -96, 32];
const OFFSET_Y: [i64; 4] = [-96, -32, 32, 96];
const _: () = {
    let mut s = 0;
    while s < 4 {
        assert!(OFFSET_X[s] + HALF == (SAMPLE_LOCATIONS_4X[s][0] * ONE as f32) as i64);
        assert!(OFFSET_Y[s] + HALF == (SAMPLE_LOCATIONS_4X[s][1] * ONE as f32) as i64);
        s += 1;
    }
};

/// Fixed-point offsets, from the first pixel corner, of the lowest and
/// highest sample coordinates: setup's bounding box keeps every pixel a
/// sample of which may be covered.
pub(crate) const SAMPLE_SPAN: (i64, i64) = (32, 224);

/// The average of `n` samples in linear light, added in sample order and
/// scaled by `1/n` (the GPU's resolve pass does the same operations); one
/// sample is returned unchanged.
#[inline]
pub(crate) fn resolve(samples: impl Iterator<Item = [f32; 4]>, n: usize) -> [f32; 4] {
    let mut samples = samples;
    let first = samples.next().unwrap_or([0.0; 4]);
    if n <= 1 {
        return first;
    }
    let sum = samples.fold(first, |a, b| core::array::from_fn(|c| a[c] + b[c]));
    let k = 1.0 / n as f32;
    sum.map(|v| v * k)
}

/// A [`Batch`] whose fragments carry the samples they write and those
/// samples' depths.
pub(crate) struct SampleBatch<V> {
    batch: Batch<V>,
    masks: [u8; MAX_BATCH],
    depths: [glam::Vec4; MAX_BATCH],
}

impl<V: Copy> SampleBatch<V> {
    fn new(fill: V) -> Self {
        Self {
            batch: Batch::new(fill),
            masks: [0; MAX_BATCH],
            depths: [glam::Vec4::ONE; MAX_BATCH],
        }
    }
}

/// [`rasterize_in_tile`](crate::raster::rasterize_in_tile) for a 4-sample
/// tile: every pixel of the bounding box is tested at its four samples.
///
/// Pixels go in 2 × 2 quad order (top left, top right, bottom left, bottom
/// right of each quad, quads left to right, pairs of rows top to bottom),
/// and a batch is flushed only between quads: a fragment stage that takes
/// derivatives then records each quad once for its four pixels (see
/// [`shaders::derivatives`]), where row order shared a record between
/// two. The fragments are distinct pixels of one triangle, so the order
/// they merge in changes nothing.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(crate) fn rasterize_in_tile_4x<A, V, FS>(
    t: &TriSetup,
    v: [&V; 3],
    tile: &mut TileMut<'_>,
    state: &PipelineState,
    fs: &FS,
    enc: Srgb8Encoder,
    counts: &mut TileCounts,
    batch: &mut Option<SampleBatch<V>>,
) where
    A: Arithmetic,
    V: Affine,
    FS: BatchShader<V>,
{
    let x0 = t.min_x.max(tile.x0);
    let x1 = t.max_x.min(tile.x1 - 1);
    let y0 = t.min_y.max(tile.y0);
    let y1 = t.max_y.min(tile.y1 - 1);
    if x0 > x1 || y0 > y1 {
        return;
    }
    let mut interp: Option<Interp<V>> = None;
    let ed = t.edges();
    let step_x: [i64; 3] = core::array::from_fn(|i| ed.a[i] * ONE);
    let step_y: [i64; 3] = core::array::from_fn(|i| ed.b[i] * ONE);
    // Per edge and sample: the offset of the edge value from the pixel
    // centre's, with the fill-rule bias.
    let off: [[i64; 4]; 3] = core::array::from_fn(|i| {
        core::array::from_fn(|s| ed.a[i] * OFFSET_X[s] + ed.b[i] * OFFSET_Y[s] + ed.bias[i])
    });
    let lx = glam::Vec4::from_array(SAMPLE_LOCATIONS_4X.map(|p| p[0]));
    let ly = glam::Vec4::from_array(SAMPLE_LOCATIONS_4X.map(|p| p[1]));
    // Quads are aligned to even pixels; the tile's bounds are even, the
    // triangle's need not be.
    let (qx0, qy0) = (x0 & !1, y0 & !1);
    let sx = qx0 as i64 * ONE + HALF;
    for qy in (qy0..=y1).step_by(2) {
        let sy = qy as i64 * ONE + HALF;
        // The edge values at the centre of the quad's top-left pixel.
        let mut e: [i64; 3] = core::array::from_fn(|i| ed.a[i] * sx + ed.b[i] * sy + ed.c[i]);
        for qx in (qx0..=x1).step_by(2) {
            if let Some(b) = batch.as_mut()
                && b.batch.len + 4 > MAX_BATCH
            {
                flush_4x(b, t, interp.as_ref(), tile, state, fs, enc, counts);
            }
            for (dx, dy) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
                let (x, y) = (qx + dx, qy + dy);
                if x < x0 || x > x1 || y > y1 || y < y0 {
                    continue;
                }
                let e: [i64; 3] = core::array::from_fn(|i| {
                    e[i] + i64::from(dx) * step_x[i] + i64::from(dy) * step_y[i]
                });
                // One sign per sample, of the three edges' values or'ed.
                let signs: [i64; 4] = core::array::from_fn(|s| {
                    (e[0] + off[0][s]) | (e[1] + off[1][s]) | (e[2] + off[2][s])
                });
                let cover = (0..4).fold(0u32, |m, s| m | u32::from(signs[s] >= 0) << s);
                if cover == 0 {
                    continue;
                }
                let depth = t
                    .depth
                    .at_points_with::<A>(
                        glam::Vec4::splat(x as f32) + lx,
                        glam::Vec4::splat(y as f32) + ly,
                    )
                    .clamp(glam::Vec4::ZERO, glam::Vec4::ONE);
                let i = in_tile(x, y) * 4;
                let stored = glam::Vec4::from_slice(&tile.depth[i..i + 4]);
                let pass = depth_test4(state, depth, stored).bitmask() & cover;
                if pass == 0 {
                    continue;
                }
                let interp = interp.get_or_insert_with(|| Interp::new(v));
                let b = batch.get_or_insert_with(|| SampleBatch::new(*v[0]));
                // Shaded at the pixel centre, even where it is outside.
                let l = e.map(|e| e as f32 * t.inv_area);
                let centre = t
                    .depth
                    .at_with::<A>(x as f32 + 0.5, y as f32 + 0.5)
                    .clamp(0.0, 1.0);
                let n = b.batch.len;
                push_fragment(t, interp, state, &mut b.batch, x, y, l, centre);
                b.masks[n] = pass as u8;
                b.depths[n] = depth;
            }
            for (ei, si) in e.iter_mut().zip(step_x) {
                *ei += 2 * si;
            }
        }
    }
    if let Some(b) = batch {
        flush_4x(b, t, interp.as_ref(), tile, state, fs, enc, counts);
    }
}

/// Shades the batch with one call of `fs` and merges each kept fragment
/// into its samples (depth write, then blend), leaving it empty. The
/// batch's fragments are of triangle `t`, whose interpolation `interp`
/// gives the quad neighbours of a shader that wants them (taken at pixel
/// centres, where the fragments are shaded).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn flush_4x<V: Affine, FS>(
    b: &mut SampleBatch<V>,
    t: &TriSetup,
    interp: Option<&Interp<V>>,
    tile: &mut TileMut<'_>,
    state: &PipelineState,
    fs: &FS,
    enc: Srgb8Encoder,
    counts: &mut TileCounts,
) where
    FS: BatchShader<V>,
{
    let batch = &mut b.batch;
    let (n, discard) = shade_batch(batch, interp.map(|i| (t, i)), state, fs, counts);
    for k in 0..n {
        if discard >> k & 1 != 0 {
            continue;
        }
        let base = batch.index[k] as usize * 4;
        let mask = b.masks[k];
        if state.depth_write {
            // Branch-free: the samples not written keep their depth.
            let keep =
                glam::BVec4A::new(mask & 1 != 0, mask & 2 != 0, mask & 4 != 0, mask & 8 != 0);
            let depth = &mut tile.depth[base..base + 4];
            glam::Vec4::select(keep, b.depths[k], glam::Vec4::from_slice(depth))
                .write_to_slice(depth);
        }
        let color = batch.colors[k];
        match &mut tile.color {
            ColorTileMut::Srgb8(px) if state.blend == Blend::Replace => {
                // One code for every sample the fragment writes.
                let code = replace_srgb8(enc, color);
                for s in 0..4 {
                    if mask >> s & 1 != 0 {
                        px[base + s] = code;
                    }
                }
            }
            ColorTileMut::Srgb8(px) => {
                for s in 0..4 {
                    if mask >> s & 1 != 0 {
                        merge_srgb8(enc, state.blend, color, &mut px[base + s]);
                    }
                }
            }
            ColorTileMut::Linear(px) => {
                for s in 0..4 {
                    if mask >> s & 1 != 0 {
                        merge_linear(state.blend, color, &mut px[base + s]);
                    }
                }
            }
            ColorTileMut::None => {}
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resolve_averages_in_sample_order_and_keeps_one_sample() {
        let one = [[0.25, 0.5, 0.75, 1.0]];
        assert_eq!(resolve(one.into_iter(), 1), one[0]);
        let four = [
            [1.0, 0.0, 0.0, 1.0],
            [0.0, 1.0, 0.0, 1.0],
            [0.0, 0.0, 1.0, 1.0],
            [1.0, 1.0, 1.0, 1.0],
        ];
        assert_eq!(resolve(four.into_iter(), 4), [0.5, 0.5, 0.5, 1.0]);
    }
}
