//! Edge-function rasterization of one triangle within one tile, with
//! interpolation, early depth test, fragment shading and output merge.

use typed_math::{Affine, Color, Linear, LinearRgba, Point2, Screen};

use crate::merge::{Srgb8Encoder, merge_linear, merge_srgb8};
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
    enc: Srgb8Encoder,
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
    // Per-triangle constants of the interpolation, computed at the first
    // covered pixel (many small triangles cover none).
    let mut interp: Option<Interp<V>> = None;
    let ed = t.edges();
    let step = [ed.a[0] * ONE, ed.a[1] * ONE, ed.a[2] * ONE];
    let sx = x0 as i64 * ONE + HALF;
    let width = (x1 - x0 + 1) as i64;
    for y in y0..=y1 {
        let sy = y as i64 * ONE + HALF;
        let e: [i64; 3] = core::array::from_fn(|i| ed.a[i] * sx + ed.b[i] * sy + ed.c[i]);
        if width <= NARROW {
            // Few pixels: test each.
            let mut e = e;
            for x in x0..=x1 {
                if (e[0] + ed.bias[0]) | (e[1] + ed.bias[1]) | (e[2] + ed.bias[2]) >= 0 {
                    let interp = interp.get_or_insert_with(|| Interp::new(v));
                    shade_pixel(t, interp, tile, state, fs, enc, counts, x, y, e);
                }
                e[0] += step[0];
                e[1] += step[1];
                e[2] += step[2];
            }
            continue;
        }
        // The covered span of the row, solved exactly from the edge
        // equations: pixel x0 + k is inside edge i iff
        // e[i] + bias[i] + k · step[i] ≥ 0.
        let (mut k0, mut k1) = (0i64, width - 1);
        for i in 0..3 {
            let f = e[i] + ed.bias[i];
            let s = step[i];
            if s > 0 {
                if f < 0 {
                    k0 = k0.max((-f + s - 1) / s);
                }
            } else if s < 0 {
                if f < 0 {
                    k1 = -1;
                } else {
                    k1 = k1.min(f / -s);
                }
            } else if f < 0 {
                k1 = -1;
            }
        }
        if k0 > k1 {
            continue;
        }
        let mut e = [
            e[0] + k0 * step[0],
            e[1] + k0 * step[1],
            e[2] + k0 * step[2],
        ];
        let interp = interp.get_or_insert_with(|| Interp::new(v));
        let (mut x, last) = (x0 + k0 as u32, x0 + k1 as u32);
        // Four pixels at a time: barycentrics, depth and the depth test in
        // glam's SIMD `Vec4` lanes (the same f32 operations as the scalar
        // path, so the same bits), then shading for the lanes that passed.
        // The four pixels are adjacent in the tile's row-major storage.
        while x + 3 <= last {
            let lanes = |i: usize| {
                glam::Vec4::new(
                    e[i] as f32,
                    (e[i] + step[i]) as f32,
                    (e[i] + 2 * step[i]) as f32,
                    (e[i] + 3 * step[i]) as f32,
                ) * t.inv_area
            };
            let (l0, l1, l2) = (lanes(0), lanes(1), lanes(2));
            let depth =
                (l0 * t.z[0] + l1 * t.z[1] + l2 * t.z[2]).clamp(glam::Vec4::ZERO, glam::Vec4::ONE);
            let i = in_tile(x, y);
            let stored = glam::Vec4::from_slice(&tile.depth[i..i + 4]);
            let mut pass = depth_test4(state, depth, stored);
            while pass != 0 {
                let k = pass.trailing_zeros() as usize;
                pass &= pass - 1;
                let l = [l0[k], l1[k], l2[k]];
                shade_fragment(
                    t,
                    interp,
                    tile,
                    state,
                    fs,
                    enc,
                    counts,
                    x + k as u32,
                    y,
                    l,
                    depth[k],
                );
            }
            for (ei, si) in e.iter_mut().zip(step) {
                *ei += 4 * si;
            }
            x += 4;
        }
        while x <= last {
            shade_pixel(t, interp, tile, state, fs, enc, counts, x, y, e);
            e[0] += step[0];
            e[1] += step[1];
            e[2] += step[2];
            x += 1;
        }
    }
}

/// The depth test of four adjacent pixels, as a bit mask (bit k: pixel k
/// passes), with exactly the comparisons of [`DepthCompare::passes`].
#[inline(always)]
fn depth_test4(state: &PipelineState, depth: glam::Vec4, stored: glam::Vec4) -> u32 {
    use shaders::DepthCompare as C;
    match state.depth_compare {
        C::Never => 0,
        C::Less => depth.cmplt(stored).bitmask(),
        C::LessEqual => depth.cmple(stored).bitmask(),
        C::Equal => depth.cmpeq(stored).bitmask(),
        C::GreaterEqual => depth.cmpge(stored).bitmask(),
        C::Greater => depth.cmpgt(stored).bitmask(),
        C::Always => 0b1111,
    }
}

/// Rows at most this wide are rasterized by testing every pixel; wider ones
/// by solving for the covered span first.
const NARROW: i64 = 4;

/// Vertex 0's varyings and the differences of vertices 1 and 2 to it.
struct Interp<V: Affine> {
    v0: V,
    d1: V::Diff,
    d2: V::Diff,
}

impl<V: Affine> Interp<V> {
    /// The differences `barycentric` computes per call.
    #[inline(always)]
    fn new(v: [&V; 3]) -> Self {
        Self {
            v0: *v[0],
            d1: v[1].diff(*v[0]),
            d2: v[2].diff(*v[0]),
        }
    }

    /// `barycentric(v0, v1, v2, u, w)`, with the differences precomputed
    /// (the same operations on the same values: bit-identical).
    #[inline(always)]
    fn at(&self, u: f32, w: f32) -> V {
        self.v0
            .offset(Linear::add(self.d1.scale(u), self.d2.scale(w)))
    }
}

#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn shade_pixel<V, FS>(
    t: &TriSetup,
    interp: &Interp<V>,
    tile: &mut TileMut<'_>,
    state: &PipelineState,
    fs: &FS,
    enc: Srgb8Encoder,
    counts: &mut TileCounts,
    x: u32,
    y: u32,
    e: [i64; 3],
) where
    V: Affine,
    FS: Fn(&Fragment<V>) -> Option<Color<LinearRgba>>,
{
    // Screen-space barycentrics from the exact edge values; the third from
    // its own edge value, not 1 − l1 − l2, so it is never negative inside.
    let l = [
        e[0] as f32 * t.inv_area,
        e[1] as f32 * t.inv_area,
        e[2] as f32 * t.inv_area,
    ];
    let depth = (l[0] * t.z[0] + l[1] * t.z[1] + l[2] * t.z[2]).clamp(0.0, 1.0);
    if !state.depth_compare.passes(depth, tile.depth[in_tile(x, y)]) {
        return;
    }
    shade_fragment(t, interp, tile, state, fs, enc, counts, x, y, l, depth);
}

/// Shades a fragment that passed the depth test, from its screen-space
/// barycentrics `l` and depth, and merges it into the tile.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn shade_fragment<V, FS>(
    t: &TriSetup,
    interp: &Interp<V>,
    tile: &mut TileMut<'_>,
    state: &PipelineState,
    fs: &FS,
    enc: Srgb8Encoder,
    counts: &mut TileCounts,
    x: u32,
    y: u32,
    [l0, l1, l2]: [f32; 3],
    depth: f32,
) where
    V: Affine,
    FS: Fn(&Fragment<V>) -> Option<Color<LinearRgba>>,
{
    let i = in_tile(x, y);
    let varyings = match state.interpolation {
        Interpolation::Perspective => {
            let q0 = l0 * t.inv_w[0];
            let q1 = l1 * t.inv_w[1];
            let q2 = l2 * t.inv_w[2];
            let s = 1.0 / (q0 + q1 + q2);
            interp.at(q1 * s, q2 * s)
        }
        Interpolation::Linear => interp.at(l1, l2),
        Interpolation::Flat => interp.v0,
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
        ColorTileMut::Srgb8(px) => merge_srgb8(enc, state.blend, color, &mut px[i]),
        ColorTileMut::Linear(px) => merge_linear(state.blend, color, &mut px[i]),
    }
    counts.written += 1;
}
