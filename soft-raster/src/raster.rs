//! Edge-function rasterization of one triangle within one tile, with
//! interpolation, early depth test, batched fragment shading and output
//! merge.
//!
//! The fragments of one triangle in one tile that pass the depth test are
//! collected, row after row, into a buffer of at most [`MAX_BATCH`] and
//! shaded by one call of the batch fragment shader whenever the next row
//! might not fit (and at the end of the triangle), then merged in order.
//! A triangle's fragments are distinct pixels, so merging a few rows later
//! gives the same image. A shader that never discards gets its depth
//! written at the test instead, and its batch spans the tile's triangles
//! (see [`rasterize_in_tile`]). A dynamically dispatched shader (a
//! `DynProgram`) therefore costs one virtual call per batch, not per
//! fragment, row or (small) triangle. A depth pass (`draw_depth`) has no
//! fragment stage and no batches.

use shaders::cpu::Arithmetic;
use shaders::{FragmentInput, QuadNeighbours};
use typed_math::{Affine, Color, Linear, LinearRgba, Point2, Screen};

use crate::depth_plane::DepthColumns;
use crate::merge::{Srgb8Encoder, merge_linear, merge_srgb8};
use crate::quad::{BatchShader, neighbours};
use crate::setup::{HALF, ONE, TriSetup};
use crate::state::{Interpolation, PipelineState};
use crate::target::{ColorTileMut, TILE, TileMut, in_tile};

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

/// Which fragments of a batch a batch fragment shader discards: bit `i` set
/// means fragment `i` is dropped (no depth or colour write). Batches hold at
/// most [`TILE`] ≤ 64 fragments; bits at or past the batch length are
/// ignored.
pub type DiscardMask = u64;

/// Most fragments in one batch: one row of one tile (a batch holds one row
/// or more of one triangle).
pub const MAX_BATCH: usize = TILE as usize;
const _: () = assert!(MAX_BATCH <= DiscardMask::BITS as usize);
// In-tile pixel indices fit the batch's `u16`s.
const _: () = assert!(TILE * TILE <= 1 << 16);

/// The fragments (of one triangle, or of several for a shader that never
/// discards) that passed the depth test, in structure
/// of arrays: the batch shader reads `inputs[..len]` and `varyings[..len]`
/// and writes `colors[..len]`; `index` is where each goes in the tile.
pub(crate) struct Batch<V> {
    pub(crate) len: usize,
    pub(crate) index: [u16; MAX_BATCH],
    pub(crate) inputs: [FragmentInput; MAX_BATCH],
    pub(crate) varyings: [V; MAX_BATCH],
    pub(crate) colors: [Color<LinearRgba>; MAX_BATCH],
    /// The quad neighbours of the fragments, for shaders that want them
    /// (empty, never allocated, for the others).
    pub(crate) quads: Vec<QuadNeighbours<V>>,
}

impl<V: Copy> Batch<V> {
    /// An empty batch; `fill` only initializes the unused slots.
    #[inline]
    pub(crate) fn new(fill: V) -> Self {
        Self {
            len: 0,
            index: [0; MAX_BATCH],
            inputs: [FragmentInput {
                position: Point2::new(0.0, 0.0),
                depth: 0.0,
                front_facing: false,
            }; MAX_BATCH],
            varyings: [fill; MAX_BATCH],
            colors: [Color::<LinearRgba>::TRANSPARENT; MAX_BATCH],
            quads: Vec::new(),
        }
    }
}

/// Counters from one tile.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct TileCounts {
    pub shaded: u64,
    pub discarded: u64,
    pub written: u64,
}

/// Rasterizes `t` (vertex varyings `v`) into `tile`, shading through
/// `batch` (created at the first covered pixel of the tile).
///
/// A shader that may discard gets the batch flushed at the end of the
/// triangle (depth is written at the merge, for the fragments it keeps).
/// One that never discards gets depth written at the depth test instead,
/// and the batch goes on with the tile's next triangles until it is full
/// or the tile ends ([`finish_tile`]): a later triangle's depth test then
/// sees the earlier one's depth, as if merged in order, and colours still
/// merge in submission order, so the image is the same, while tiny
/// triangles no longer cost a shader call each.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(crate) fn rasterize_in_tile<A, V, FS>(
    t: &TriSetup,
    v: [&V; 3],
    tile: &mut TileMut<'_>,
    state: &PipelineState,
    fs: &FS,
    enc: Srgb8Encoder,
    counts: &mut TileCounts,
    batch: &mut Option<Batch<V>>,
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
    let early_depth = !fs.may_discard();
    // A depth pass has no fragment stage: its fragments are depth-tested
    // and written, never batched.
    let shade = fs.shades();
    // Per-triangle constants of the interpolation, computed at the first
    // covered pixel (many small triangles cover none).
    let mut interp: Option<Interp<V>> = None;
    // Wide spans only, and only where an FMA is not one instruction (see
    // `DepthColumns`).
    let mut columns: Option<DepthColumns> = None;
    let ed = t.edges();
    let step = [ed.a[0] * ONE, ed.a[1] * ONE, ed.a[2] * ONE];
    // Inside the triangle each edge value lies between about zero and
    // their sum, twice the fixed-point area (the same at every point, `c`'s
    // sum). Below 2^52 the covered pixels' edge values and their sums in
    // f64 are exact, and f64 → f32 rounds them as i64 → f32 does: the four
    // lanes' values then cost one f64 addition and one conversion per edge,
    // not four scalar conversions.
    let exact_f64 = (ed.c[0] + ed.c[1] + ed.c[2]).unsigned_abs() < EdgeLanes::EXACT;
    let sx = x0 as i64 * ONE + HALF;
    let width = (x1 - x0 + 1) as i64;
    for y in y0..=y1 {
        let sy = y as i64 * ONE + HALF;
        let e: [i64; 3] = core::array::from_fn(|i| ed.a[i] * sx + ed.b[i] * sy + ed.c[i]);
        // One batch holds the rows of this triangle in this tile until the
        // next row might not fit: its fragments are distinct pixels, so
        // merging them a few rows later changes nothing, and small
        // triangles cost one shader call instead of one per row.
        if let Some(b) = batch.as_mut()
            && b.len + width as usize > MAX_BATCH
        {
            flush(b, t, interp.as_ref(), tile, state, fs, enc, counts);
        }
        if width <= NARROW {
            // Few pixels: test each.
            let mut e = e;
            for x in x0..=x1 {
                if (e[0] + ed.bias[0]) | (e[1] + ed.bias[1]) | (e[2] + ed.bias[2]) >= 0 {
                    let interp = interp.get_or_insert_with(|| Interp::new(v));
                    let batch = batch.get_or_insert_with(|| Batch::new(*v[0]));
                    if test_pixel::<A, V>(
                        t,
                        interp,
                        tile,
                        state,
                        batch,
                        x,
                        y,
                        e,
                        early_depth,
                        shade,
                    ) && !shade
                    {
                        counts.written += 1;
                    }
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
        let batch = batch.get_or_insert_with(|| Batch::new(*v[0]));
        if !A::FUSED && columns.is_none() {
            columns = Some(t.depth.columns(x0, x1));
        }
        let row = t.depth.row(y);
        let (mut x, last) = (x0 + k0 as u32, x0 + k1 as u32);
        // Four pixels at a time: barycentrics, depth and the depth test in
        // glam's SIMD `Vec4` lanes (the same f32 operations as the scalar
        // path, so the same bits), then interpolation for the lanes that
        // passed. The four pixels are adjacent in the tile's row-major
        // storage. The batch's length is kept in a register meanwhile: in
        // memory, each lane's write of it and the next lane's read made a
        // chain of store-to-load forwards.
        let mut n = batch.len;
        let mut lanes_f64 = EdgeLanes::new(e, step);
        while x + 3 <= last {
            let lanes = |i: usize| {
                let exact = if exact_f64 {
                    lanes_f64.at(i)
                } else {
                    glam::Vec4::new(
                        e[i] as f32,
                        (e[i] + step[i]) as f32,
                        (e[i] + 2 * step[i]) as f32,
                        (e[i] + 3 * step[i]) as f32,
                    )
                };
                exact * t.inv_area
            };
            let (l0, l1, l2) = (lanes(0), lanes(1), lanes(2));
            // `columns` exist only where the FMA is emulated.
            let depth = match &columns {
                Some(columns) => columns.at4(row, x),
                None => t.depth.at4_with::<A>(x, y),
            }
            .clamp(glam::Vec4::ZERO, glam::Vec4::ONE);
            let i = in_tile(x, y);
            let stored = glam::Vec4::from_slice(&tile.depth[i..i + 4]);
            let passed = depth_test4(state, depth, stored);
            let pass = passed.bitmask();
            if early_depth && state.depth_write {
                // Branch-free: the pixels that failed keep their depth.
                glam::Vec4::select(passed, depth, stored).write_to_slice(&mut tile.depth[i..i + 4]);
            }
            if !shade {
                counts.written += u64::from(pass.count_ones());
            } else if pass != 0 {
                // The interpolation weights of the four lanes at once (one
                // `divps` for the perspective divide of four pixels).
                let (u, w) = weights4(t, state, [l0, l1, l2]);
                // Lanes read from arrays: glam's `Vec4` index is a jump
                // table.
                let (u, w, depth) = (u.to_array(), w.to_array(), depth.to_array());
                // Branch-free: every lane is written at the batch's end,
                // which moves on past the lanes that passed only (most
                // groups pass whole; a branch per lane mispredicts at the
                // edges of what passes). The slot written is never past
                // the row's pixels, for which the batch has room.
                for k in 0..4 {
                    let varyings = weighted(interp, state, u[k], w[k]);
                    write_slot(t, batch, n, x + k as u32, y, varyings, depth[k]);
                    n += (pass >> k & 1) as usize;
                }
            }
            for (ei, si) in e.iter_mut().zip(step) {
                *ei += 4 * si;
            }
            lanes_f64.advance();
            x += 4;
        }
        batch.len = n;
        while x <= last {
            if test_pixel::<A, V>(t, interp, tile, state, batch, x, y, e, early_depth, shade)
                && !shade
            {
                counts.written += 1;
            }
            e[0] += step[0];
            e[1] += step[1];
            e[2] += step[2];
            x += 1;
        }
    }
    if !early_depth && let Some(batch) = batch {
        flush(batch, t, interp.as_ref(), tile, state, fs, enc, counts);
    }
}

/// Shades and merges what the tile's batch still holds once its last
/// triangle is rasterized (fragments of a shader that never discards wait
/// there for the next triangles).
#[inline(always)]
pub(crate) fn finish_tile<V, FS>(
    tile: &mut TileMut<'_>,
    state: &PipelineState,
    fs: &FS,
    enc: Srgb8Encoder,
    counts: &mut TileCounts,
    batch: &mut Option<Batch<V>>,
) where
    V: Affine,
    FS: BatchShader<V>,
{
    if let Some(b) = batch
        && b.len > 0
    {
        // Such a shader wants no quads: no triangle is needed.
        let (n, discard) = shade_batch(b, None, state, fs, counts);
        merge_batch(b, n, discard, tile, state, fs, enc);
    }
}

/// The depth test of four adjacent pixels, as a lane mask (lane k: pixel
/// k passes), with exactly the comparisons of [`DepthCompare::passes`].
#[inline(always)]
pub(crate) fn depth_test4(
    state: &PipelineState,
    depth: glam::Vec4,
    stored: glam::Vec4,
) -> glam::BVec4A {
    use shaders::DepthCompare as C;
    match state.depth_compare {
        C::Never => glam::BVec4A::FALSE,
        C::Less => depth.cmplt(stored),
        C::LessEqual => depth.cmple(stored),
        C::Equal => depth.cmpeq(stored),
        C::GreaterEqual => depth.cmpge(stored),
        C::Greater => depth.cmpgt(stored),
        C::Always => glam::BVec4A::TRUE,
    }
}

/// The edge values of four adjacent pixels in f64, stepped four pixels at
/// a time: exact while every value stays below [`EdgeLanes::EXACT`] in
/// magnitude, as the covered pixels' do for a triangle of smaller area.
struct EdgeLanes {
    lanes: [[f64; 4]; 3],
    step4: [f64; 3],
}

impl EdgeLanes {
    /// A bound below f64's 2^53 integers, with room for the steps.
    const EXACT: u64 = 1 << 52;

    /// The lanes at edge values `e` of the first pixel, `step` per pixel.
    #[inline(always)]
    fn new(e: [i64; 3], step: [i64; 3]) -> Self {
        Self {
            lanes: core::array::from_fn(|i| {
                core::array::from_fn(|k| (e[i] + k as i64 * step[i]) as f64)
            }),
            step4: step.map(|s| (4 * s) as f64),
        }
    }

    /// Edge `i`'s values as f32: the rounding of the exact integers, as
    /// `i64 as f32` gives.
    #[inline(always)]
    fn at(&self, i: usize) -> glam::Vec4 {
        glam::Vec4::from_array(self.lanes[i].map(|v| v as f32))
    }

    /// Four pixels on.
    #[inline(always)]
    fn advance(&mut self) {
        for (lanes, s) in self.lanes.iter_mut().zip(self.step4) {
            for v in lanes {
                *v += s;
            }
        }
    }
}

/// Rows at most this wide are rasterized by testing every pixel; wider ones
/// by solving for the covered span first.
const NARROW: i64 = 4;

/// Vertex 0's varyings and the differences of vertices 1 and 2 to it.
pub(crate) struct Interp<V: Affine> {
    v0: V,
    d1: V::Diff,
    d2: V::Diff,
}

impl<V: Affine> Interp<V> {
    /// The differences `barycentric` computes per call.
    #[inline(always)]
    pub(crate) fn new(v: [&V; 3]) -> Self {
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

/// The depth test of one pixel from its edge values `e`; a passing
/// fragment joins the batch (when it is to be shaded). Whether it passed.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn test_pixel<A: Arithmetic, V: Affine>(
    t: &TriSetup,
    interp: &Interp<V>,
    tile: &mut TileMut<'_>,
    state: &PipelineState,
    batch: &mut Batch<V>,
    x: u32,
    y: u32,
    e: [i64; 3],
    early_depth: bool,
    shade: bool,
) -> bool {
    // Screen-space barycentrics from the exact edge values; the third from
    // its own edge value, not 1 − l1 − l2, so it is never negative inside.
    let l = [
        e[0] as f32 * t.inv_area,
        e[1] as f32 * t.inv_area,
        e[2] as f32 * t.inv_area,
    ];
    let depth = t.depth.at_with::<A>(x as f32, y as f32).clamp(0.0, 1.0);
    let stored = &mut tile.depth[in_tile(x, y)];
    if !state.depth_compare.passes(depth, *stored) {
        return false;
    }
    if early_depth && state.depth_write {
        *stored = depth;
    }
    if shade {
        push_fragment(t, interp, state, batch, x, y, l, depth);
    }
    true
}

/// Interpolates the varyings of a fragment that passed the depth test,
/// from its screen-space barycentrics `l`, and appends it to the batch.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(crate) fn push_fragment<V: Affine>(
    t: &TriSetup,
    interp: &Interp<V>,
    state: &PipelineState,
    batch: &mut Batch<V>,
    x: u32,
    y: u32,
    [l0, l1, l2]: [f32; 3],
    depth: f32,
) {
    let varyings = interpolate(t, interp, state, [l0, l1, l2]);
    push_interpolated(t, batch, x, y, varyings, depth);
}

/// Appends the fragment at pixel `(x, y)` of `t` with its varyings and
/// depth to the batch.
#[inline(always)]
fn push_interpolated<V>(
    t: &TriSetup,
    batch: &mut Batch<V>,
    x: u32,
    y: u32,
    varyings: V,
    depth: f32,
) {
    // The batch is flushed before a row that might not fit: never more
    // than MAX_BATCH.
    let n = batch.len;
    write_slot(t, batch, n, x, y, varyings, depth);
    batch.len = n + 1;
}

/// Writes the fragment at pixel `(x, y)` into slot `n` of the batch.
#[inline(always)]
fn write_slot<V>(
    t: &TriSetup,
    batch: &mut Batch<V>,
    n: usize,
    x: u32,
    y: u32,
    varyings: V,
    depth: f32,
) {
    batch.index[n] = in_tile(x, y) as u16;
    batch.inputs[n] = FragmentInput {
        position: Point2::new(x as f32 + 0.5, y as f32 + 0.5),
        depth,
        front_facing: t.front_facing,
    };
    batch.varyings[n] = varyings;
}

/// [`interpolate`]'s weights of vertices 1 and 2 for four pixels'
/// barycentrics `l` (lane by lane the same operations, so the same bits).
#[inline(always)]
fn weights4(
    t: &TriSetup,
    state: &PipelineState,
    [l0, l1, l2]: [glam::Vec4; 3],
) -> (glam::Vec4, glam::Vec4) {
    match state.interpolation {
        Interpolation::Perspective => {
            let q0 = l0 * t.inv_w[0];
            let q1 = l1 * t.inv_w[1];
            let q2 = l2 * t.inv_w[2];
            let s = glam::Vec4::ONE / (q0 + q1 + q2);
            (q1 * s, q2 * s)
        }
        Interpolation::Linear => (l1, l2),
        Interpolation::Flat => (glam::Vec4::ZERO, glam::Vec4::ZERO),
    }
}

/// The varyings at weights `(u, w)` of vertices 1 and 2 (see [`weights4`]).
#[inline(always)]
fn weighted<V: Affine>(interp: &Interp<V>, state: &PipelineState, u: f32, w: f32) -> V {
    match state.interpolation {
        Interpolation::Flat => interp.v0,
        _ => interp.at(u, w),
    }
}

/// The varyings at screen-space barycentrics `l` of `t`, as the state's
/// interpolation asks (for covered pixels and quad neighbours alike).
#[inline(always)]
pub(crate) fn interpolate<V: Affine>(
    t: &TriSetup,
    interp: &Interp<V>,
    state: &PipelineState,
    [l0, l1, l2]: [f32; 3],
) -> V {
    match state.interpolation {
        Interpolation::Perspective => {
            let q0 = l0 * t.inv_w[0];
            let q1 = l1 * t.inv_w[1];
            let q2 = l2 * t.inv_w[2];
            let s = 1.0 / (q0 + q1 + q2);
            interp.at(q1 * s, q2 * s)
        }
        Interpolation::Linear => interp.at(l1, l2),
        Interpolation::Flat => interp.v0,
    }
}

/// Shades the `n` fragments of the batch with one call of `fs` (with
/// their quad neighbours when `fs` wants them, from triangle `t`'s
/// interpolation `interp`), counts them, and empties the batch; returns
/// `n` and the mask of the fragments `fs` discarded. The merge that
/// follows is the caller's (one sample or four).
#[inline(always)]
pub(crate) fn shade_batch<V: Affine, FS: BatchShader<V>>(
    batch: &mut Batch<V>,
    triangle: Option<(&TriSetup, &Interp<V>)>,
    state: &PipelineState,
    fs: &FS,
    counts: &mut TileCounts,
) -> (usize, DiscardMask) {
    let n = batch.len;
    if n == 0 {
        return (0, 0);
    }
    batch.len = 0;
    batch.quads.clear();
    if fs.wants_quads()
        && let Some((t, interp)) = triangle
    {
        // Consecutive fragments of one quad (its pixels, where the tile
        // pass goes in quad order) share its neighbours.
        let mut last = None;
        for input in &batch.inputs[..n] {
            let (x, y) = (input.position.x() as u32, input.position.y() as u32);
            let quad = match (last, batch.quads.last()) {
                (Some(key), Some(q)) if key == (x >> 1, y >> 1) => *q,
                _ => neighbours(t, interp, state, x, y),
            };
            last = Some((x >> 1, y >> 1));
            batch.quads.push(quad);
        }
    }
    let discard = fs.shade(
        &batch.inputs[..n],
        &batch.varyings[..n],
        &batch.quads,
        &mut batch.colors[..n],
    ) & (DiscardMask::MAX >> (DiscardMask::BITS as usize - n));
    let discarded = u64::from(discard.count_ones());
    counts.shaded += n as u64;
    counts.discarded += discarded;
    counts.written += n as u64 - discarded;
    (n, discard)
}

/// Shades the batch with one call of `fs` and merges the fragments it kept
/// into the tile in order (depth write, then blend), leaving it empty.
/// A shader that wants quad neighbours gets them from `t`'s interpolation
/// `interp`: its batches hold one triangle's fragments (they are flushed
/// at the end of each triangle; only shaders that never discard, and want
/// no quads, share batches across triangles).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn flush<V: Affine, FS>(
    batch: &mut Batch<V>,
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
    let (n, discard) = shade_batch(batch, interp.map(|i| (t, i)), state, fs, counts);
    merge_batch(batch, n, discard, tile, state, fs, enc);
}

/// Merges the first `n` fragments of a shaded batch that `discard` keeps
/// into the tile, in order: depth (unless the shader never discards, whose
/// depth was written at the test), then colour.
#[inline(always)]
fn merge_batch<V, FS: BatchShader<V>>(
    batch: &Batch<V>,
    n: usize,
    discard: DiscardMask,
    tile: &mut TileMut<'_>,
    state: &PipelineState,
    fs: &FS,
    enc: Srgb8Encoder,
) {
    let write_depth = state.depth_write && fs.may_discard();
    for k in 0..n {
        if discard >> k & 1 != 0 {
            continue;
        }
        let i = batch.index[k] as usize;
        if write_depth {
            tile.depth[i] = batch.inputs[k].depth;
        }
        let color = batch.colors[k];
        match &mut tile.color {
            ColorTileMut::Srgb8(px) => merge_srgb8(enc, state.blend, color, &mut px[i]),
            ColorTileMut::Linear(px) => merge_linear(state.blend, color, &mut px[i]),
            ColorTileMut::None => {}
        }
    }
}

#[cfg(test)]
mod tests {
    use super::EdgeLanes;

    #[test]
    fn f64_edge_lanes_round_as_the_integers_do() {
        let mut v = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = move || {
            v ^= v << 13;
            v ^= v >> 7;
            v ^= v << 17;
            v
        };
        let bound = EdgeLanes::EXACT as i64;
        for round in 0..20_000 {
            // Magnitudes up to the bound, and odd values near it, where
            // f32 rounds (ties included: low bits of 0x..8000_0000 shape).
            let scale = 1i64 << (round % 52);
            let e: [i64; 3] = core::array::from_fn(|_| (next() as i64).rem_euclid(scale));
            let step: [i64; 3] = core::array::from_fn(|_| {
                let s = (next() as i64).rem_euclid(1 << 30) - (1 << 29);
                s * 256
            });
            let mut lanes = EdgeLanes::new(e, step);
            for group in 0..16i64 {
                for i in 0..3 {
                    let got = lanes.at(i).to_array();
                    for (k, got) in got.into_iter().enumerate() {
                        let exact = e[i] + (4 * group + k as i64) * step[i];
                        if exact.abs() < bound {
                            assert_eq!(got.to_bits(), (exact as f32).to_bits(), "{exact}");
                        }
                    }
                }
                lanes.advance();
            }
        }
    }
}
