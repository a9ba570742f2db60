//! The draw call: vertex shading → primitive assembly → clipping →
//! setup and binning → parallel tile rasterization. Each stage lives in the
//! file named after it; this one wires them together and owns the buffers
//! reused from frame to frame.

use std::sync::{Mutex, TryLockError};

use rayon::prelude::*;
use shaders::FragmentInput;
use typed_math::{Affine, ClipPoint, Color, LinearRgba};

use crate::clip::{ClipVertex, clip_polygon, outcode};
use crate::error::DrawError;
use crate::merge::Srgb8Encoder;
use crate::msaa::{SampleBatch, rasterize_in_tile_4x};
use crate::quad::{BatchShader, DepthPass, NoDiscard, Plain, WithQuads};
use crate::raster::{Batch, DiscardMask, Fragment, TileCounts, finish_tile, rasterize_in_tile};
use crate::setup::{Projected, Rejected, TriSetup, guard_band, setup, setup_projected};
use crate::state::{Interpolation, PipelineState};
use crate::stats::Stats;
use crate::target::{TILE, Target, TileMut};
use crate::viewport::Viewport;
use shaders::cpu as dispatch;
use shaders::cpu::{Arithmetic, Kernel, Portable, run_wide};

/// Triangles per setup task; the number of tasks is independent of the
/// triangle count only up to [`MAX_CHUNKS`].
const MIN_CHUNK: usize = 1024;
/// Upper bound on setup tasks, so that per-draw bookkeeping is bounded.
const MAX_CHUNKS: usize = 64;

/// Per-setup-task storage, reused across draws.
struct Chunk<V> {
    tris: Vec<TriSetup>,
    /// Vertices created by clipping, referenced past the shaded vertices.
    extra: Vec<ClipVertex<V>>,
    /// For each tile, indices into `tris`, in submission order.
    bins: Vec<Vec<u32>>,
    poly: Vec<ClipVertex<V>>,
    scratch: Vec<ClipVertex<V>>,
    stats: Stats,
}

impl<V> Chunk<V> {
    fn new() -> Self {
        Self {
            tris: Vec::new(),
            extra: Vec::new(),
            bins: Vec::new(),
            poly: Vec::new(),
            scratch: Vec::new(),
            stats: Stats::default(),
        }
    }
}

/// A reusable rasterizer for varyings of type `V`: it keeps its buffers
/// between draws, so steady-state drawing allocates a constant number of
/// times per call whatever the triangle count.
///
/// ```
/// use soft_raster::{ColorFormat, PipelineState, Rasterizer, Target};
/// use typed_math::{linear_rgba, ClipPoint, Color, LinearRgb};
///
/// // The hello triangle: positions already in clip space, colours as varyings.
/// let vertices = [
///     (ClipPoint::new(-0.8, -0.8, 0.5, 1.0), linear_rgba(1.0, 0.0, 0.0, 1.0)),
///     (ClipPoint::new(0.8, -0.8, 0.5, 1.0), linear_rgba(0.0, 1.0, 0.0, 1.0)),
///     (ClipPoint::new(0.0, 0.8, 0.5, 1.0), linear_rgba(0.0, 0.0, 1.0, 1.0)),
/// ];
/// let mut target = Target::new(64, 64, ColorFormat::Rgba8Srgb).unwrap();
/// let mut raster = Rasterizer::new();
/// let stats = raster
///     .draw(&mut target, &PipelineState::default(), &vertices, &[0, 1, 2], |v| *v, |f| Some(f.varyings))
///     .unwrap();
/// assert_eq!(stats.triangles_rasterized, 1);
/// assert!(target.color_at(32, 32).unwrap().a() > 0.99);
/// ```
pub struct Rasterizer<V> {
    pool: Option<std::sync::Arc<rayon::ThreadPool>>,
    shaded: Vec<ClipVertex<V>>,
    /// Per shaded vertex: outcodes and, inside the guard band, the
    /// projection that setup would otherwise redo for every triangle using
    /// the vertex.
    projected: Vec<VertexInfo>,
    chunks: Vec<Chunk<V>>,
    /// Per worker thread: the output of one batch vertex shader call
    /// ([`VERTEX_BATCH`] vertices), copied into `shaded` from there.
    vertex_scratch: Vec<Mutex<Vec<ClipVertex<V>>>>,
}

/// Vertices per call of a batch vertex shader
/// ([`Rasterizer::draw_batched`]).
pub const VERTEX_BATCH: usize = 1024;

impl<V: Affine + Send + Sync> Default for Rasterizer<V> {
    fn default() -> Self {
        Self::new()
    }
}

impl<V: Affine + Send + Sync> Rasterizer<V> {
    /// A rasterizer on rayon's global thread pool (all cores).
    pub fn new() -> Self {
        Self {
            pool: None,
            shaded: Vec::new(),
            projected: Vec::new(),
            chunks: Vec::new(),
            vertex_scratch: Vec::new(),
        }
    }

    /// A rasterizer with its own pool of `threads` threads, each pinned to
    /// a CPU (on Linux; see [`with_pool`](Self::with_pool) for a pool of
    /// your own). The output is bit-identical whatever the thread count.
    ///
    /// Pinned, the workers start each frame on distinct CPUs: unpinned,
    /// Linux often wakes both of a two-thread pool on one CPU, and frames
    /// that follow other work took up to twice as long.
    pub fn with_threads(threads: usize) -> Result<Self, DrawError> {
        Ok(Self::with_pool(std::sync::Arc::new(
            crate::pool::pinned_pool(threads)?,
        )))
    }

    /// A rasterizer drawing on `pool` (built as you like: thread count,
    /// names, no pinning), which it may share with other work.
    pub fn with_pool(pool: std::sync::Arc<rayon::ThreadPool>) -> Self {
        Self {
            pool: Some(pool),
            shaded: Vec::new(),
            projected: Vec::new(),
            chunks: Vec::new(),
            vertex_scratch: Vec::new(),
        }
    }

    /// Runs `f` on this rasterizer's pool (rayon's global pool for
    /// [`new`](Self::new)), so that its parallel iterators use those
    /// threads.
    pub fn install<R: Send>(&self, f: impl FnOnce() -> R + Send) -> R {
        match &self.pool {
            Some(pool) => pool.install(f),
            None => f(),
        }
    }

    fn threads(&self) -> usize {
        self.pool
            .as_ref()
            .map_or_else(rayon::current_num_threads, |p| p.current_num_threads())
    }

    /// Draws indexed triangles (three indices each) into `target`.
    ///
    /// `vertex_shader` maps each vertex to a clip-space position and
    /// varyings; `fragment_shader` maps interpolated varyings to a linear
    /// colour, or `None` to discard. Index errors are `Err`; non-finite,
    /// degenerate, back-facing and off-screen triangles are culled and
    /// counted in the returned [`Stats`].
    ///
    /// Fragments go through the batch path of
    /// [`draw_batched`](Rasterizer::draw_batched): the closure is called
    /// for each fragment of a batch in a loop the compiler sees whole.
    pub fn draw<I, VS, FS>(
        &mut self,
        target: &mut Target,
        state: &PipelineState,
        vertices: &[I],
        indices: &[u32],
        vertex_shader: VS,
        fragment_shader: FS,
    ) -> Result<Stats, DrawError>
    where
        I: Sync,
        VS: Fn(&I) -> (ClipPoint, V) + Sync + Send,
        FS: Fn(&Fragment<V>) -> Option<Color<LinearRgba>> + Sync + Send,
    {
        check_indices(indices, vertices.len(), 3)?;
        let batch_shader =
            |inputs: &[FragmentInput], varyings: &[V], out: &mut [Color<LinearRgba>]| {
                let mut discard: DiscardMask = 0;
                for (k, ((input, v), o)) in inputs.iter().zip(varyings).zip(out).enumerate() {
                    let fragment = Fragment {
                        position: input.position,
                        depth: input.depth,
                        front_facing: input.front_facing,
                        varyings: *v,
                    };
                    match fragment_shader(&fragment) {
                        Some(color) => *o = color,
                        None => discard |= 1 << k,
                    }
                }
                discard
            };
        let threads = self.threads();
        // A clone of the handle: a panicking shader cannot lose the pool.
        let pool = self.pool.clone();
        let mut run = || {
            let ctx = SetupContext::new(target, state);
            // Vertex stage, in parallel, into the reused buffers: shading,
            // then the per-vertex half of setup (outcodes, divide,
            // viewport, snap).
            vertices
                .par_iter()
                .map(|v| {
                    let shaded = vertex_shader(v);
                    let info = VertexInfo::new(shaded.0, &ctx);
                    (shaded, info)
                })
                .unzip_into_vecs(&mut self.shaded, &mut self.projected);
            draw_triangles(
                target,
                &ctx,
                &self.shaded,
                &self.projected,
                &mut self.chunks,
                threads,
                indices,
                &Plain(batch_shader),
            )
        };
        Ok(match pool {
            Some(pool) => pool.install(run),
            None => run(),
        })
    }

    /// Draws indexed triangles with a batch vertex shader and a batch
    /// fragment shader.
    ///
    /// `vertex_shader(vertices, out)` appends the clip-space position and
    /// varyings of each of `vertices` (at most [`VERTEX_BATCH`], in order)
    /// to `out`; the calls run in parallel. Appending another number of
    /// vertices is [`DrawError::VertexShaderOutput`].
    ///
    /// `fragment_shader(inputs, varyings, colors)` shades a batch of
    /// fragments: all three slices have the same length (1 to
    /// [`MAX_BATCH`](crate::MAX_BATCH)); it writes `colors[i]` for the
    /// fragment with `inputs[i]` and `varyings[i]` and returns the
    /// [`DiscardMask`] of the fragments to drop (0 to keep all). A batch
    /// holds fragments of one triangle in one tile that passed the depth
    /// test, row by row and in increasing x within a row (not necessarily
    /// adjacent), so a wide shader can take them several at a time.
    ///
    /// A dynamically dispatched shader (such as a `shaders::DynProgram`)
    /// therefore costs one virtual call per [`VERTEX_BATCH`] vertices and
    /// one per fragment batch, never one per vertex or fragment. Errors and
    /// culling as in [`draw`](Rasterizer::draw).
    ///
    /// ```
    /// use shaders::FragmentInput;
    /// use soft_raster::{ColorFormat, PipelineState, Rasterizer, Target};
    /// use typed_math::{linear_rgba, ClipPoint, Color, LinearRgba};
    ///
    /// // One triangle covering the target; the varying is 1 at its right corner.
    /// let vertices = [
    ///     (ClipPoint::new(-1.0, -1.0, 0.5, 1.0), 0.0f32),
    ///     (ClipPoint::new(3.0, -1.0, 0.5, 1.0), 1.0),
    ///     (ClipPoint::new(-1.0, 3.0, 0.5, 1.0), 0.0),
    /// ];
    /// let mut target = Target::new(8, 8, ColorFormat::Rgba8Srgb).unwrap();
    /// let stats = Rasterizer::new()
    ///     .draw_batched(&mut target, &PipelineState::default(), &vertices, &[0, 1, 2],
    ///         |batch: &[(ClipPoint, f32)], out: &mut Vec<(ClipPoint, f32)>| out.extend_from_slice(batch),
    ///         |inputs: &[FragmentInput], v: &[f32], out: &mut [Color<LinearRgba>]| {
    ///             for (o, v) in out.iter_mut().zip(v) {
    ///                 *o = linear_rgba(1.0, *v, 0.0, 1.0);
    ///             }
    ///             // Discard the left half.
    ///             inputs.iter().enumerate()
    ///                 .filter(|(_, f)| f.position.x() < 4.0)
    ///                 .fold(0, |mask, (i, _)| mask | 1 << i)
    ///         })
    ///     .unwrap();
    /// assert_eq!((stats.fragments_shaded, stats.fragments_written), (64, 32));
    /// assert_eq!(target.color_at(1, 1).unwrap().a(), 0.0);
    /// assert!(target.color_at(7, 1).unwrap().r() > 0.99);
    /// ```
    pub fn draw_batched<I, VS, FS>(
        &mut self,
        target: &mut Target,
        state: &PipelineState,
        vertices: &[I],
        indices: &[u32],
        vertex_shader: VS,
        fragment_shader: FS,
    ) -> Result<Stats, DrawError>
    where
        I: Sync,
        VS: Fn(&[I], &mut Vec<(ClipPoint, V)>) + Sync + Send,
        FS: Fn(&[FragmentInput], &[V], &mut [Color<LinearRgba>]) -> DiscardMask + Sync + Send,
    {
        self.draw_batched_with(
            target,
            state,
            vertices,
            indices,
            vertex_shader,
            Plain(fragment_shader),
        )
    }

    /// [`draw_batched`](Rasterizer::draw_batched) for a fragment shader that
    /// never discards (`fragment_shader(inputs, varyings, colors)` returns
    /// nothing): the same image as `draw_batched` with a shader that
    /// returns 0, faster for small triangles. Depth is written at the
    /// depth test, so one batch collects the fragments of several
    /// triangles and the shader is called once per up to
    /// [`MAX_BATCH`](crate::MAX_BATCH) fragments, not at least once per
    /// triangle and tile. [`SoftBackend`](crate::SoftBackend) draws its
    /// programs through it.
    ///
    /// ```
    /// use soft_raster::{ColorFormat, PipelineState, Rasterizer, Target};
    /// use typed_math::{ClipPoint, Color, LinearRgba, linear_rgba};
    ///
    /// let mut target = Target::new(8, 8, ColorFormat::Rgba8Srgb).unwrap();
    /// let quad = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
    ///     .map(|(x, y)| ClipPoint::new(x, y, 0.5, 1.0));
    /// let green = linear_rgba(0.0, 1.0, 0.0, 1.0);
    /// let stats = Rasterizer::<Color<LinearRgba>>::new()
    ///     .draw_batched_no_discard(
    ///         &mut target,
    ///         &PipelineState::default(),
    ///         &quad,
    ///         &[0, 1, 2, 0, 2, 3],
    ///         |batch: &[ClipPoint], out: &mut Vec<(ClipPoint, Color<LinearRgba>)>| {
    ///             out.extend(batch.iter().map(|&p| (p, green)))
    ///         },
    ///         |_inputs, varyings, colors: &mut [Color<LinearRgba>]| {
    ///             colors.copy_from_slice(varyings)
    ///         },
    ///     )
    ///     .unwrap();
    /// assert_eq!(stats.fragments_written, 64);
    /// assert_eq!(target.depth_at(3, 3), Some(0.5));
    /// ```
    pub fn draw_batched_no_discard<I, VS, FS>(
        &mut self,
        target: &mut Target,
        state: &PipelineState,
        vertices: &[I],
        indices: &[u32],
        vertex_shader: VS,
        fragment_shader: FS,
    ) -> Result<Stats, DrawError>
    where
        I: Sync,
        VS: Fn(&[I], &mut Vec<(ClipPoint, V)>) + Sync + Send,
        FS: Fn(&[FragmentInput], &[V], &mut [Color<LinearRgba>]) + Sync + Send,
    {
        self.draw_batched_with(
            target,
            state,
            vertices,
            indices,
            vertex_shader,
            NoDiscard(fragment_shader),
        )
    }

    /// A depth pass: the triangles' depth tested and written as by
    /// [`draw_batched`](Rasterizer::draw_batched), with no fragment stage
    /// and no colour written (what a shadow map needs; draw into a
    /// [`ColorFormat::DepthOnly`](crate::ColorFormat::DepthOnly) target to
    /// have no colour buffer at all). The varyings are not interpolated.
    ///
    /// ```
    /// use soft_raster::{ColorFormat, PipelineState, Rasterizer, Target};
    /// use typed_math::ClipPoint;
    ///
    /// let mut target = Target::new(8, 8, ColorFormat::DepthOnly).unwrap();
    /// let quad = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
    ///     .map(|(x, y)| ClipPoint::new(x, y, 0.25, 1.0));
    /// let stats = Rasterizer::<f32>::new()
    ///     .draw_depth(
    ///         &mut target,
    ///         &PipelineState::default(),
    ///         &quad,
    ///         &[0, 1, 2, 0, 2, 3],
    ///         |batch: &[ClipPoint], out: &mut Vec<(ClipPoint, f32)>| {
    ///             out.extend(batch.iter().map(|&p| (p, 0.0)))
    ///         },
    ///     )
    ///     .unwrap();
    /// assert_eq!((stats.fragments_shaded, stats.fragments_written), (0, 64));
    /// assert_eq!(target.depth_at(3, 3), Some(0.25));
    /// ```
    pub fn draw_depth<I, VS>(
        &mut self,
        target: &mut Target,
        state: &PipelineState,
        vertices: &[I],
        indices: &[u32],
        vertex_shader: VS,
    ) -> Result<Stats, DrawError>
    where
        I: Sync,
        VS: Fn(&[I], &mut Vec<(ClipPoint, V)>) + Sync + Send,
    {
        let state = PipelineState {
            // Nothing varies: no interpolation per fragment.
            interpolation: Interpolation::Flat,
            ..*state
        };
        self.draw_batched_with(target, &state, vertices, indices, vertex_shader, DepthPass)
    }

    /// [`draw_batched`](Rasterizer::draw_batched) for a fragment shader that
    /// needs derivatives: `fragment_shader(inputs, varyings, quads, colors)`
    /// also gets `quads[i]`, the top-left, top-right and bottom-left pixels
    /// of fragment `i`'s 2 × 2 quad (`(x & !1, y & !1)` and its right and
    /// lower neighbours), their varyings interpolated from the fragment's
    /// triangle whether it covers them or not, as a GPU's helper pixels
    /// (see `shaders::derivatives`). A fragment of a quad may itself be one
    /// of them and gets the same bits. The neighbours cost three
    /// interpolations per fragment, paid only by draws through this method.
    pub fn draw_batched_quads<I, VS, FS>(
        &mut self,
        target: &mut Target,
        state: &PipelineState,
        vertices: &[I],
        indices: &[u32],
        vertex_shader: VS,
        fragment_shader: FS,
    ) -> Result<Stats, DrawError>
    where
        I: Sync,
        VS: Fn(&[I], &mut Vec<(ClipPoint, V)>) + Sync + Send,
        FS: Fn(
                &[FragmentInput],
                &[V],
                &[shaders::QuadNeighbours<V>],
                &mut [Color<LinearRgba>],
            ) -> DiscardMask
            + Sync
            + Send,
    {
        self.draw_batched_with(
            target,
            state,
            vertices,
            indices,
            vertex_shader,
            WithQuads(fragment_shader),
        )
    }

    fn draw_batched_with<I, VS, FS>(
        &mut self,
        target: &mut Target,
        state: &PipelineState,
        vertices: &[I],
        indices: &[u32],
        vertex_shader: VS,
        fragment_shader: FS,
    ) -> Result<Stats, DrawError>
    where
        I: Sync,
        VS: Fn(&[I], &mut Vec<(ClipPoint, V)>) + Sync + Send,
        FS: BatchShader<V> + Sync + Send,
    {
        check_indices(indices, vertices.len(), 3)?;
        let threads = self.threads();
        let pool = self.pool.clone();
        let mut run = || {
            let ctx = SetupContext::new(target, state);
            let n = vertices.len();
            self.shade_batched(vertices, &vertex_shader, threads, &ctx)?;
            let shaded = &self.shaded[..n];
            Ok(draw_triangles(
                target,
                &ctx,
                shaded,
                &self.projected,
                &mut self.chunks,
                threads,
                indices,
                &fragment_shader,
            ))
        };
        match pool {
            Some(pool) => pool.install(run),
            None => run(),
        }
    }

    /// Runs the batch vertex shader over `vertices` into
    /// `self.shaded[..vertices.len()]` and their [`VertexInfo`] into
    /// `self.projected`: in parallel through the per-thread scratch buffers
    /// once `shaded` is long enough (it never shrinks), on this thread
    /// straight into it the first time.
    fn shade_batched<I, VS>(
        &mut self,
        vertices: &[I],
        vs: &VS,
        threads: usize,
        ctx: &SetupContext,
    ) -> Result<(), DrawError>
    where
        I: Sync,
        VS: Fn(&[I], &mut Vec<(ClipPoint, V)>) + Sync + Send,
    {
        let check = |expected: usize, got: usize| {
            if expected == got {
                Ok(())
            } else {
                Err(DrawError::VertexShaderOutput { expected, got })
            }
        };
        if self.shaded.len() < vertices.len() {
            self.shaded.clear();
            for batch in vertices.chunks(VERTEX_BATCH) {
                let before = self.shaded.len();
                vs(batch, &mut self.shaded);
                check(batch.len(), self.shaded.len() - before)?;
            }
            self.projected.resize(self.shaded.len(), VertexInfo::NONE);
            self.shaded
                .par_chunks(VERTEX_BATCH)
                .zip(self.projected.par_chunks_mut(VERTEX_BATCH))
                .for_each(|(shaded, info)| {
                    dispatch::run(ProjectVertices { shaded, info, ctx });
                });
            return Ok(());
        }
        // Overwritten below, like `shaded`.
        self.projected.resize(vertices.len(), VertexInfo::NONE);
        while self.vertex_scratch.len() < threads {
            self.vertex_scratch
                .push(Mutex::new(Vec::with_capacity(VERTEX_BATCH)));
        }
        let scratch = &self.vertex_scratch;
        self.shaded[..vertices.len()]
            .par_chunks_mut(VERTEX_BATCH)
            .zip(self.projected.par_chunks_mut(VERTEX_BATCH))
            .zip(vertices.par_chunks(VERTEX_BATCH))
            .try_for_each(|((out, info), batch)| {
                let mut local = Vec::new();
                // Each worker has its own buffer. `try_lock`: a shader that
                // runs rayon itself may make its worker take another batch
                // while the buffer is held; that batch, and a thread outside
                // the pool, get a fresh one.
                let mut guard = rayon::current_thread_index()
                    .and_then(|i| scratch.get(i))
                    .and_then(|m| match m.try_lock() {
                        Ok(g) => Some(g),
                        Err(TryLockError::Poisoned(p)) => Some(p.into_inner()),
                        Err(TryLockError::WouldBlock) => None,
                    });
                let buf = guard.as_deref_mut().unwrap_or(&mut local);
                buf.clear();
                vs(batch, buf);
                check(batch.len(), buf.len())?;
                out.copy_from_slice(buf);
                dispatch::run(ProjectVertices {
                    shaded: out,
                    info,
                    ctx,
                });
                Ok(())
            })
    }

    /// Draws indexed line segments (two indices each) into `target`, with
    /// the rule documented in the `line` module: each pixel centre along
    /// the major axis from the start (included) to the end (excluded) gets
    /// one fragment. Lines are not culled; they run on the calling thread.
    pub fn draw_lines<I, VS, FS>(
        &mut self,
        target: &mut Target,
        state: &PipelineState,
        vertices: &[I],
        indices: &[u32],
        vertex_shader: VS,
        fragment_shader: FS,
    ) -> Result<Stats, DrawError>
    where
        I: Sync,
        VS: Fn(&I) -> (ClipPoint, V) + Sync + Send,
        FS: Fn(&Fragment<V>) -> Option<Color<LinearRgba>> + Sync + Send,
    {
        check_indices(indices, vertices.len(), 2)?;
        self.shaded.clear();
        self.shaded.extend(vertices.iter().map(&vertex_shader));
        // Lines write the target's buffers directly.
        target.settle();
        let mut stats =
            crate::line::draw_lines(target, state, &self.shaded, indices, &fragment_shader);
        stats.vertices_shaded = vertices.len() as u64;
        Ok(stats)
    }
}

/// Primitive assembly, clipping, setup, binning and tile rasterization of
/// `indices` over the shaded vertices (`projected`: their [`VertexInfo`]).
#[allow(clippy::too_many_arguments)]
fn draw_triangles<V, FS>(
    target: &mut Target,
    ctx: &SetupContext,
    shaded: &[ClipVertex<V>],
    projected: &[VertexInfo],
    chunks: &mut Vec<Chunk<V>>,
    threads: usize,
    indices: &[u32],
    fs: &FS,
) -> Stats
where
    V: Affine + Send + Sync,
    FS: BatchShader<V> + Sync + Send,
{
    let tiles = target.tile_count();
    let state = &ctx.state;
    // Primitive assembly, clipping and setup, in parallel chunks.
    let triangles = indices.len() / 3;
    let n_chunks = triangles
        .div_ceil(MIN_CHUNK)
        .clamp(1, MAX_CHUNKS.min(4 * threads));
    let per_chunk = triangles.div_ceil(n_chunks).max(1);
    while chunks.len() < n_chunks {
        chunks.push(Chunk::new());
    }
    chunks[..n_chunks]
        .par_iter_mut()
        .enumerate()
        .for_each(|(c, chunk)| {
            let start = (c * per_chunk).min(triangles);
            let end = ((c + 1) * per_chunk).min(triangles);
            chunk.setup_range(&indices[3 * start..3 * end], shaded, projected, tiles, ctx);
        });

    // Rasterization: tiles in parallel, each drawing its triangles in
    // submission order (chunks are contiguous, in order), by the one- or
    // the four-sample path (each monomorphized on its own).
    let chunks = &chunks[..n_chunks];
    let enc = Srgb8Encoder::get();
    let stages = DrawStages { state, fs, enc };
    let counts = if ctx.samples == 1 {
        raster_tiles(target, chunks, shaded, &OneSample(stages))
    } else {
        raster_tiles(target, chunks, shaded, &FourSamples(stages))
    };

    let mut stats = Stats {
        vertices_shaded: shaded.len() as u64,
        ..Stats::default()
    };
    for chunk in chunks {
        stats.accumulate(&chunk.stats);
    }
    stats.fragments_shaded = counts.shaded;
    stats.fragments_discarded = counts.discarded;
    stats.fragments_written = counts.written;
    stats
}

/// The work of one draw in one tile, generic over the exact arithmetic so
/// that a whole tile runs inside code compiled for the CPU's features
/// ([`shaders::cpu::run_wide`]): the depth planes' FMAs are then single
/// instructions, and the fragment batches' loops may use AVX2.
pub(crate) trait TilePass<V>: Sync {
    /// The fragments waiting to be shaded in one tile.
    type Batch: Send;
    /// Rasterizes triangle `t` (vertex varyings `v`) into `tile`.
    fn raster<A: Arithmetic>(
        &self,
        t: &TriSetup,
        v: [&V; 3],
        tile: &mut TileMut<'_>,
        counts: &mut TileCounts,
        batch: &mut Option<Self::Batch>,
    );
    /// Shades and merges what `batch` still holds after the tile's last
    /// triangle (nothing, for a pass that flushes every triangle's batch).
    fn finish(
        &self,
        tile: &mut TileMut<'_>,
        counts: &mut TileCounts,
        batch: &mut Option<Self::Batch>,
    ) {
        let _ = (tile, counts, batch);
    }
}

/// What a draw's tile pass needs besides the tile and its triangles.
struct DrawStages<'a, FS> {
    state: &'a PipelineState,
    fs: &'a FS,
    enc: Srgb8Encoder,
}

/// The one-sample tile pass ([`rasterize_in_tile`], [`finish_tile`]).
struct OneSample<'a, FS>(DrawStages<'a, FS>);

/// The four-sample tile pass ([`rasterize_in_tile_4x`]), which flushes
/// every triangle's batch itself.
struct FourSamples<'a, FS>(DrawStages<'a, FS>);

impl<V, FS> TilePass<V> for OneSample<'_, FS>
where
    V: Affine + Send,
    FS: BatchShader<V> + Sync,
{
    type Batch = Batch<V>;
    #[inline(always)]
    fn raster<A: Arithmetic>(
        &self,
        t: &TriSetup,
        v: [&V; 3],
        tile: &mut TileMut<'_>,
        counts: &mut TileCounts,
        batch: &mut Option<Batch<V>>,
    ) {
        let DrawStages { state, fs, enc } = self.0;
        rasterize_in_tile::<A, V, FS>(t, v, tile, state, fs, enc, counts, batch)
    }
    #[inline(always)]
    fn finish(
        &self,
        tile: &mut TileMut<'_>,
        counts: &mut TileCounts,
        batch: &mut Option<Batch<V>>,
    ) {
        let DrawStages { state, fs, enc } = self.0;
        finish_tile(tile, state, fs, enc, counts, batch)
    }
}

impl<V, FS> TilePass<V> for FourSamples<'_, FS>
where
    V: Affine + Send,
    FS: BatchShader<V> + Sync,
{
    type Batch = SampleBatch<V>;
    #[inline(always)]
    fn raster<A: Arithmetic>(
        &self,
        t: &TriSetup,
        v: [&V; 3],
        tile: &mut TileMut<'_>,
        counts: &mut TileCounts,
        batch: &mut Option<SampleBatch<V>>,
    ) {
        let DrawStages { state, fs, enc } = self.0;
        rasterize_in_tile_4x::<A, V, FS>(t, v, tile, state, fs, enc, counts, batch)
    }
}

/// One tile's share of a draw: its binned triangles in submission order,
/// through `pass`, with one batch, then [`TilePass::finish`].
struct TileWork<'a, 't, V, P> {
    pass: &'a P,
    chunks: &'a [Chunk<V>],
    shaded: &'a [ClipVertex<V>],
    tile: TileMut<'t>,
    index: usize,
}

impl<V: Affine, P: TilePass<V>> Kernel for TileWork<'_, '_, V, P> {
    type Output = TileCounts;
    #[inline(always)]
    fn run<A: Arithmetic>(mut self) -> TileCounts {
        // The frame's clear, on the thread that draws the tile.
        self.tile.settle();
        let mut counts = TileCounts::default();
        let mut batch = None;
        for chunk in self.chunks {
            for &tri in &chunk.bins[self.index] {
                let setup = &chunk.tris[tri as usize];
                let v = setup.verts.map(|r| {
                    let r = r as usize;
                    if r < self.shaded.len() {
                        &self.shaded[r].1
                    } else {
                        &chunk.extra[r - self.shaded.len()].1
                    }
                });
                self.pass
                    .raster::<A>(setup, v, &mut self.tile, &mut counts, &mut batch);
            }
        }
        self.pass.finish(&mut self.tile, &mut counts, &mut batch);
        counts
    }
}

/// Runs `pass` over every tile in parallel and sums the tiles' counters.
fn raster_tiles<V, P>(
    target: &mut Target,
    chunks: &[Chunk<V>],
    shaded: &[ClipVertex<V>],
    pass: &P,
) -> TileCounts
where
    V: Affine + Send + Sync,
    P: TilePass<V>,
{
    let drawn = |t: usize| chunks.iter().any(|chunk| !chunk.bins[t].is_empty());
    target
        .tiles_mut_where(drawn)
        .into_par_iter()
        .enumerate()
        .filter(|&(index, _)| drawn(index))
        .map(|(index, tile)| {
            run_wide(TileWork {
                pass,
                chunks,
                shaded,
                tile,
                index,
            })
        })
        .reduce(TileCounts::default, |a, b| TileCounts {
            shaded: a.shaded + b.shaded,
            discarded: a.discarded + b.discarded,
            written: a.written + b.written,
        })
}

/// What setup needs of a vertex, computed once per vertex.
#[derive(Clone, Copy)]
struct VertexInfo {
    finite: bool,
    /// Outcodes against the view volume and the guard band.
    view: u8,
    guard: u8,
    /// The projection, when inside the guard band (`None` there: the
    /// divide failed).
    projected: Option<Projected>,
}

impl VertexInfo {
    /// A placeholder, overwritten before use.
    const NONE: Self = Self {
        finite: false,
        view: 0,
        guard: 0,
        projected: None,
    };

    #[inline(always)]
    fn new(p: ClipPoint, ctx: &SetupContext) -> Self {
        Self::new_with::<Portable>(p, ctx)
    }

    /// [`new`](VertexInfo::new) with the arithmetic of `A`.
    #[inline(always)]
    fn new_with<A: Arithmetic>(p: ClipPoint, ctx: &SetupContext) -> Self {
        let finite = p.is_finite();
        let view = outcode(p, 1.0);
        let guard = outcode(p, ctx.guard);
        Self {
            finite,
            view,
            guard,
            projected: if finite && guard == 0 {
                ctx.viewport.project_with::<A>(p)
            } else {
                None
            },
        }
    }
}

/// The per-vertex half of setup over a batch of shaded vertices, with the
/// fastest exact arithmetic of the CPU (see [`shaders::cpu`]).
struct ProjectVertices<'a, V> {
    shaded: &'a [ClipVertex<V>],
    info: &'a mut [VertexInfo],
    ctx: &'a SetupContext,
}

impl<V> dispatch::Kernel for ProjectVertices<'_, V> {
    type Output = ();
    #[inline(always)]
    fn run<A: Arithmetic>(self) {
        for (i, v) in self.info.iter_mut().zip(self.shaded) {
            *i = VertexInfo::new_with::<A>(v.0, self.ctx);
        }
    }
}

struct SetupContext {
    viewport: Viewport,
    size: (u32, u32),
    tiles_x: u32,
    guard: f32,
    state: PipelineState,
    samples: u32,
}

impl SetupContext {
    fn new(target: &Target, state: &PipelineState) -> Self {
        Self {
            viewport: Viewport::new(target.width(), target.height()),
            size: (target.width(), target.height()),
            tiles_x: target.tiles_x(),
            guard: guard_band(target.width(), target.height()),
            state: *state,
            samples: target.samples(),
        }
    }
}

impl<V: Affine> Chunk<V> {
    fn setup_range(
        &mut self,
        indices: &[u32],
        shaded: &[ClipVertex<V>],
        projected: &[VertexInfo],
        tiles: usize,
        ctx: &SetupContext,
    ) {
        self.tris.clear();
        self.extra.clear();
        self.stats = Stats::default();
        if self.bins.len() != tiles {
            self.bins.resize_with(tiles, Vec::new);
        }
        for bin in &mut self.bins {
            bin.clear();
        }
        let base = shaded.len() as u32;
        for tri in indices.chunks_exact(3) {
            self.stats.triangles_submitted += 1;
            let refs = [tri[0], tri[1], tri[2]];
            let info = refs.map(|i| projected[i as usize]);
            if info.iter().any(|v| !v.finite) {
                self.stats.culled_non_finite += 1;
                continue;
            }
            // Trivial reject against the view volume, trivial accept
            // against the guard band.
            if info[0].view & info[1].view & info[2].view != 0 {
                self.stats.culled_outside += 1;
                continue;
            }
            if info[0].guard | info[1].guard | info[2].guard == 0 {
                let q = info.map(|v| v.projected);
                let result = self.emit(
                    setup_projected(
                        q,
                        refs,
                        ctx.size,
                        ctx.state.cull,
                        ctx.state.front_face,
                        false,
                        ctx.samples,
                    ),
                    ctx,
                );
                self.count(result);
                continue;
            }
            let verts = refs.map(|i| shaded[i as usize]);
            // Needs clipping: a convex polygon, fanned into triangles whose
            // new vertices go to `extra`.
            self.stats.triangles_clipped += 1;
            let mut verts = verts;
            if ctx.state.interpolation == Interpolation::Flat {
                let provoking = verts[0].1;
                for v in &mut verts {
                    v.1 = provoking;
                }
            }
            clip_polygon(verts, ctx.guard, &mut self.poly, &mut self.scratch);
            if self.poly.len() < 3 {
                self.stats.culled_outside += 1;
                continue;
            }
            let first = base + self.extra.len() as u32;
            self.extra.extend_from_slice(&self.poly);
            let poly = core::mem::take(&mut self.poly);
            // The submitted triangle counts once: rasterized if any piece
            // is, else culled for the most telling reason among its pieces.
            let mut result = Err(Rejected::Degenerate);
            for k in 1..poly.len() - 1 {
                let p = [poly[0].0, poly[k].0, poly[k + 1].0];
                let refs = [first, first + k as u32, first + k as u32 + 1];
                let piece = self.emit(
                    setup(
                        p,
                        refs,
                        &ctx.viewport,
                        ctx.size,
                        ctx.state.cull,
                        ctx.state.front_face,
                        ctx.samples,
                    ),
                    ctx,
                );
                result = match (result, piece) {
                    (Ok(()), _) | (_, Ok(())) => Ok(()),
                    (Err(Rejected::Facing), _) | (_, Err(Rejected::Facing)) => {
                        Err(Rejected::Facing)
                    }
                    (Err(Rejected::Outside), _) | (_, Err(Rejected::Outside)) => {
                        Err(Rejected::Outside)
                    }
                    _ => Err(Rejected::Degenerate),
                };
            }
            self.count(result);
            self.poly = poly;
        }
    }

    fn count(&mut self, result: Result<(), Rejected>) {
        match result {
            Ok(()) => self.stats.triangles_rasterized += 1,
            Err(Rejected::Facing) => self.stats.culled_facing += 1,
            Err(Rejected::Degenerate) => self.stats.culled_degenerate += 1,
            Err(Rejected::Outside) => self.stats.culled_outside += 1,
        }
    }

    /// Bins one set-up (possibly clipped) triangle.
    #[inline(always)]
    fn emit(
        &mut self,
        setup: Result<TriSetup, Rejected>,
        ctx: &SetupContext,
    ) -> Result<(), Rejected> {
        let t = setup?;
        let index = self.tris.len() as u32;
        let (tx0, tx1) = (t.min_x / TILE, t.max_x / TILE);
        let (ty0, ty1) = (t.min_y / TILE, t.max_y / TILE);
        for ty in ty0..=ty1 {
            for tx in tx0..=tx1 {
                self.bins[(ty * ctx.tiles_x + tx) as usize].push(index);
            }
        }
        self.tris.push(t);
        Ok(())
    }
}

/// Checks that `indices` forms whole primitives of `per_primitive` indices
/// and that every index is in range.
pub(crate) fn check_indices(
    indices: &[u32],
    vertex_count: usize,
    per_primitive: usize,
) -> Result<(), DrawError> {
    if !indices.len().is_multiple_of(per_primitive) {
        return Err(DrawError::IndexCount {
            count: indices.len(),
            per_primitive,
        });
    }
    // A branch-free scan first (it vectorizes); the position only on error.
    let limit = u32::try_from(vertex_count).unwrap_or(u32::MAX);
    let all_in_range = vertex_count > u32::MAX as usize
        || indices
            .chunks(4096)
            .all(|c| c.iter().fold(true, |ok, &i| ok & (i < limit)));
    if all_in_range {
        return Ok(());
    }
    match indices.iter().position(|&i| i as usize >= vertex_count) {
        Some(position) => Err(DrawError::IndexOutOfRange {
            position,
            index: indices[position],
            vertex_count,
        }),
        None => Ok(()),
    }
}
