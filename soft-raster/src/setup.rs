//! Perspective divide, viewport, face culling and fixed-point triangle
//! setup (8 sub-pixel bits, edge functions with the top-left rule). The
//! divide, viewport and snapping follow lavapipe's arithmetic (see
//! [`crate::viewport`]), the depth plane its setup (see
//! [`crate::depth_plane`]).

use typed_math::ClipPoint;

use crate::depth_plane::{DepthPlane, lavapipe_order};
use crate::state::{CullMode, FrontFace};
use crate::viewport::Viewport;

/// Sub-pixel precision: 8 bits, as in the DESIGN conventions.
pub(crate) const SUBPIXEL_BITS: u32 = 8;
/// One pixel in fixed-point units.
pub(crate) const ONE: i64 = 1 << SUBPIXEL_BITS;
/// Offset of a pixel centre in fixed-point units.
pub(crate) const HALF: i64 = ONE / 2;

/// Largest |screen coordinate| in pixels the guard band allows: with 8
/// sub-pixel bits, edge-function products stay below 2^60.
pub(crate) const MAX_SCREEN: f32 = (1 << 20) as f32;

/// The guard band in NDC units for a `width × height` viewport.
pub(crate) fn guard_band(width: u32, height: u32) -> f32 {
    2.0 * MAX_SCREEN / width.max(height) as f32 - 1.0
}

/// A triangle ready for rasterization, kept small (it is written once and
/// read once per tile it touches): the edge functions are derived from the
/// snapped vertices where the triangle is rasterized, see [`Edges`].
#[derive(Clone, Copy, Debug)]
pub(crate) struct TriSetup {
    /// Fixed-point screen positions, in positive orientation.
    pub fx: [i32; 3],
    pub fy: [i32; 3],
    /// Inclusive pixel bounding box, clamped to the target.
    pub min_x: u32,
    pub min_y: u32,
    pub max_x: u32,
    pub max_y: u32,
    /// 1 / (twice the signed area), for barycentrics.
    pub inv_area: f32,
    /// Depth as a plane through the unsnapped vertices.
    pub depth: DepthPlane,
    pub inv_w: [f32; 3],
    /// Vertex references: below the shaded-vertex count they index the
    /// vertex stage's output, above it the chunk's clipped vertices.
    pub verts: [u32; 3],
    pub front_facing: bool,
}

/// The edge functions of a [`TriSetup`]. Edge i (opposite vertex i):
/// `E(X, Y) = a·X + b·Y + c` in fixed point; inside when `E + bias ≥ 0`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Edges {
    pub a: [i64; 3],
    pub b: [i64; 3],
    pub c: [i64; 3],
    pub bias: [i64; 3],
}

impl TriSetup {
    #[inline(always)]
    pub(crate) fn edges(&self) -> Edges {
        let fx = self.fx.map(i64::from);
        let fy = self.fy.map(i64::from);
        let mut a = [0i64; 3];
        let mut b = [0i64; 3];
        let mut c = [0i64; 3];
        let mut bias = [0i64; 3];
        for i in 0..3 {
            // Edge i runs from vertex i+1 to vertex i+2.
            let (j, k) = ((i + 1) % 3, (i + 2) % 3);
            let (dx, dy) = (fx[k] - fx[j], fy[k] - fy[j]);
            a[i] = -dy;
            b[i] = dx;
            c[i] = dy * fx[j] - dx * fy[j];
            // Top-left rule (+y down, positive orientation): left edges go
            // up, top edges are horizontal going right. Others exclude
            // their pixels.
            let top_left = dy < 0 || (dy == 0 && dx > 0);
            bias[i] = if top_left { 0 } else { -1 };
        }
        Edges { a, b, c, bias }
    }
}

/// Why setup produced no triangle.
pub(crate) enum Rejected {
    Facing,
    Degenerate,
    Outside,
}

/// A vertex after the perspective divide and viewport: fixed-point and
/// unsnapped screen position, depth and 1/w.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Projected {
    /// Within the guard band |coordinate| < 2^29 (see [`MAX_SCREEN`]).
    pub fx: i32,
    pub fy: i32,
    /// The unsnapped screen position, for the depth plane.
    pub x: f32,
    pub y: f32,
    pub z: f32,
    pub inv_w: f32,
}

/// Sets up the clipped triangle `p` (clip positions, all with w > 0 and
/// inside the guard band) with vertex references `verts`.
#[inline]
pub(crate) fn setup(
    p: [ClipPoint; 3],
    verts: [u32; 3],
    viewport: &Viewport,
    size: (u32, u32),
    cull: CullMode,
    front_face: FrontFace,
    samples: u32,
) -> Result<TriSetup, Rejected> {
    let mut q = [None; 3];
    for i in 0..3 {
        q[i] = Some(viewport.project(p[i]).ok_or(Rejected::Degenerate)?);
    }
    setup_projected(q, verts, size, cull, front_face, true, samples)
}

/// Sets up a triangle from its projected vertices (`None`: the divide
/// failed, a degenerate triangle); `clipped` when they come from clipping
/// (see [`DepthPlane::exact`]); `samples` per pixel, 1 or 4 (see
/// [`crate::msaa`]). Always inlined: it is the per-triangle hot path.
#[inline(always)]
pub(crate) fn setup_projected(
    q: [Option<Projected>; 3],
    mut verts: [u32; 3],
    (width, height): (u32, u32),
    cull: CullMode,
    front_face: FrontFace,
    clipped: bool,
    samples: u32,
) -> Result<TriSetup, Rejected> {
    let mut fx = [0i64; 3];
    let mut fy = [0i64; 3];
    let mut screen = [[0f32; 3]; 3];
    let mut inv_w = [0f32; 3];
    for i in 0..3 {
        let q = q[i].ok_or(Rejected::Degenerate)?;
        fx[i] = i64::from(q.fx);
        fy[i] = i64::from(q.fy);
        screen[i] = [q.x, q.y, q.z];
        inv_w[i] = q.inv_w;
    }
    // Twice the signed area in screen space (+y down): negative for
    // triangles counter-clockwise in NDC (+y up).
    let area = (fx[1] - fx[0]) * (fy[2] - fy[0]) - (fy[1] - fy[0]) * (fx[2] - fx[0]);
    if area == 0 {
        return Err(Rejected::Degenerate);
    }
    let front_facing = match front_face {
        FrontFace::Ccw => area < 0,
        FrontFace::Cw => area > 0,
    };
    match cull {
        CullMode::Back if !front_facing => return Err(Rejected::Facing),
        CullMode::Front if front_facing => return Err(Rejected::Facing),
        _ => {}
    }
    let (fx_submitted, fy_submitted) = (fx, fy);
    let area = if area < 0 {
        // Rasterize with positive orientation: swap vertices 1 and 2.
        fx.swap(1, 2);
        fy.swap(1, 2);
        inv_w.swap(1, 2);
        verts.swap(1, 2);
        -area
    } else {
        area
    };

    let min_x = fx.iter().min().copied().unwrap_or(0);
    let max_x = fx.iter().max().copied().unwrap_or(0);
    let min_y = fy.iter().min().copied().unwrap_or(0);
    let max_y = fy.iter().max().copied().unwrap_or(0);
    // Pixels whose centre (i + 0.5), or one of whose samples, can lie
    // inside [min, max].
    let (lo, hi) = if samples == 1 {
        (HALF, HALF)
    } else {
        crate::msaa::SAMPLE_SPAN
    };
    let px0 = ((min_x - hi + ONE - 1) >> SUBPIXEL_BITS).max(0);
    let py0 = ((min_y - hi + ONE - 1) >> SUBPIXEL_BITS).max(0);
    let px1 = ((max_x - lo) >> SUBPIXEL_BITS).min(width as i64 - 1);
    let py1 = ((max_y - lo) >> SUBPIXEL_BITS).min(height as i64 - 1);
    if px0 > px1 || py0 > py1 {
        return Err(Rejected::Outside);
    }
    // The setup's grid: pixel centres (pixel i at x = i) for one sample,
    // pixel corners for multisampling, as in llvmpipe.
    let origin = if samples == 1 { 0.5 } else { 0.0 };
    let (depth, inv_area) = if clipped {
        let z = screen.map(|s| s[2]);
        let plane = DepthPlane::exact(
            fx_submitted,
            fy_submitted,
            z,
            origin,
            (px0 as u32, py0 as u32),
        );
        (plane, 1.0 / area as f32)
    } else {
        let v = lavapipe_order(area).map(|i| screen[i]);
        DepthPlane::with_reciprocal(v, origin, area as f32)
    };

    Ok(TriSetup {
        // Within the guard band |coordinate| < 2^29 (see `MAX_SCREEN`).
        fx: fx.map(|v| v as i32),
        fy: fy.map(|v| v as i32),
        min_x: px0 as u32,
        min_y: py0 as u32,
        max_x: px1 as u32,
        max_y: py1 as u32,
        inv_area,
        depth,
        inv_w,
        verts,
        front_facing,
    })
}
