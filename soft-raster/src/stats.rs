//! What a draw call did, for profiling and for tests.

/// Counters of one draw call. Every submitted triangle is either
/// rasterized (possibly as several after clipping) or counted in exactly
/// one `culled_*` field.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    /// Vertices run through the vertex shader.
    pub vertices_shaded: u64,
    /// Triangles (or lines) in the index buffer.
    pub triangles_submitted: u64,
    /// Triangles that crossed a clip plane or the guard band and were
    /// clipped.
    pub triangles_clipped: u64,
    /// Submitted triangles handed to the rasterizer, each counted once even
    /// when clipping split it into several pieces.
    pub triangles_rasterized: u64,
    /// Culled by facing (back or front, per the cull mode).
    pub culled_facing: u64,
    /// Culled for zero area after snapping to the sub-pixel grid. (A
    /// clipped triangle none of whose pieces is rasterized counts as
    /// facing, else outside, else degenerate, per its pieces.)
    pub culled_degenerate: u64,
    /// Culled for lying outside the view volume or covering no pixel centre.
    pub culled_outside: u64,
    /// Culled for a NaN or infinite clip-space coordinate.
    pub culled_non_finite: u64,
    /// Fragment shader invocations (after the early depth test). A depth
    /// pass ([`Rasterizer::draw_depth`](crate::Rasterizer::draw_depth)) has
    /// none: its fragments count as written only.
    pub fragments_shaded: u64,
    /// Fragments the shader discarded.
    pub fragments_discarded: u64,
    /// Fragments written to the target.
    pub fragments_written: u64,
}

impl Stats {
    /// Adds another draw's counters to these.
    pub fn accumulate(&mut self, other: &Stats) {
        self.vertices_shaded += other.vertices_shaded;
        self.triangles_submitted += other.triangles_submitted;
        self.triangles_clipped += other.triangles_clipped;
        self.triangles_rasterized += other.triangles_rasterized;
        self.culled_facing += other.culled_facing;
        self.culled_degenerate += other.culled_degenerate;
        self.culled_outside += other.culled_outside;
        self.culled_non_finite += other.culled_non_finite;
        self.fragments_shaded += other.fragments_shaded;
        self.fragments_discarded += other.fragments_discarded;
        self.fragments_written += other.fragments_written;
    }
}
