//! Edge-function rasterization of one triangle within one tile, with
//! interpolation, early depth test, fragment shading and output merge.

use typed_math::{Affine, Color, LinearRgba, Point2, Screen, barycentric};

use crate::merge::{merge_linear, merge_srgb8};
use crate::setup::{HALF, ONE, TriSetup};
use crate::state::{Interpolation, PipelineState};
use crate::target::{ColorTileMut, TileMut, in_tile};

/// What a fragment shader sees.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fragment<V> {
    /// The pixel centre, in framebuffer pixels (origin top-left).
    pub position: Point2<Screen>,
    /// Depth in [0, 1] (the value the depth test uses).
    pub depth: f32,
    /// Whether the primitive faces the camera (per the front-face winding).
    pub front_facing: bool,
    /// The interpolated varyings.
    pub varyings: V,
}

/// Counters from one tile.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct TileCounts {
    pub shaded: u64,
    pub discarded: u64,
    pub written: u64,
}

/// Rasterizes `t` (vertex varyings `v`) into `tile`.
#[inline]
pub(crate) fn rasterize_in_tile<V, FS>(
    t: &TriSetup,
    v: [&V; 3],
    tile: &mut TileMut<'_>,
    state: &PipelineState,
    fs: &FS,
    counts: &mut TileCounts,
) where
    V: Affine,
    FS: Fn(&Fragment<V>) -> Option<Color<LinearRgba>>,
{
    let x0 = t.min_x.max(tile.x0);
    let x1 = t.max_x.min(tile.x1 - 1);
    let y0 = t.min_y.max(tile.y0);
    let y1 = t.max_y.min(tile.y1 - 1);
    if x0 > x1 || y0 > y1 {
        return;
    }
    let sx = x0 as i64 * ONE + HALF;
    for y in y0..=y1 {
        let sy = y as i64 * ONE + HALF;
        let mut e: [i64; 3] = core::array::from_fn(|i| t.a[i] * sx + t.b[i] * sy + t.c[i]);
        let step = [t.a[0] * ONE, t.a[1] * ONE, t.a[2] * ONE];
        for x in x0..=x1 {
            if (e[0] + t.bias[0]) | (e[1] + t.bias[1]) | (e[2] + t.bias[2]) >= 0 {
                shade_pixel(t, v, tile, state, fs, counts, x, y, e);
            }
            e[0] += step[0];
            e[1] += step[1];
            e[2] += step[2];
        }
    }
}

#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn shade_pixel<V, FS>(
    t: &TriSetup,
    v: [&V; 3],
    tile: &mut TileMut<'_>,
    state: &PipelineState,
    fs: &FS,
    counts: &mut TileCounts,
    x: u32,
    y: u32,
    e: [i64; 3],
) where
    V: Affine,
    FS: Fn(&Fragment<V>) -> Option<Color<LinearRgba>>,
{
    // Screen-space barycentrics from the exact edge values.
    let l1 = e[1] as f32 * t.inv_area;
    let l2 = e[2] as f32 * t.inv_area;
    let l0 = 1.0 - l1 - l2;
    let depth = (l0 * t.z[0] + l1 * t.z[1] + l2 * t.z[2]).clamp(0.0, 1.0);
    let i = in_tile(x, y);
    if !state.depth_compare.passes(depth, tile.depth[i]) {
        return;
    }
    let varyings = match state.interpolation {
        Interpolation::Perspective => {
            let q0 = l0 * t.inv_w[0];
            let q1 = l1 * t.inv_w[1];
            let q2 = l2 * t.inv_w[2];
            let s = 1.0 / (q0 + q1 + q2);
            barycentric(*v[0], *v[1], *v[2], q1 * s, q2 * s)
        }
        Interpolation::Linear => barycentric(*v[0], *v[1], *v[2], l1, l2),
        Interpolation::Flat => *v[0],
    };
    let fragment = Fragment {
        position: Point2::new(x as f32 + 0.5, y as f32 + 0.5),
        depth,
        front_facing: t.front_facing,
        varyings,
    };
    counts.shaded += 1;
    let Some(color) = fs(&fragment) else {
        counts.discarded += 1;
        return;
    };
    if state.depth_write {
        tile.depth[i] = depth;
    }
    match &mut tile.color {
        ColorTileMut::Srgb8(px) => merge_srgb8(state.blend, color, &mut px[i]),
        ColorTileMut::Linear(px) => merge_linear(state.blend, color, &mut px[i]),
    }
    counts.written += 1;
}
