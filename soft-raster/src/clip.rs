//! Clipping in homogeneous clip space: near and far planes exactly,
//! w > 0, and a guard band for the sides so that fixed-point screen
//! coordinates can never overflow.

use typed_math::{Affine, ClipPoint, lerp};

/// A vertex after the vertex stage.
pub(crate) type ClipVertex<V> = (ClipPoint, V);

/// Smallest w kept (clip space), so the perspective divide is finite.
const MIN_W: f32 = 1e-7;

/// The planes as `d(p) ≥ 0`; `guard` is the guard band in NDC units.
/// In f64, so that `guard · w` and the differences of huge coordinates
/// (up to f32::MAX) neither overflow nor turn into NaN.
#[inline(always)]
fn distances(p: ClipPoint, guard: f32) -> [f64; 7] {
    let (x, y, z, w) = (p.x() as f64, p.y() as f64, p.z() as f64, p.w() as f64);
    let g = guard as f64 * w;
    [z, w - z, w - MIN_W as f64, x + g, g - x, y + g, g - y]
}

/// Puts a new vertex exactly on the plane it was computed for: a lerp
/// between coordinates of 1e30 cancels to noise of ±1e23, far from the
/// guard band it should land on.
#[inline(always)]
fn onto_plane(p: ClipPoint, plane: usize, guard: f32) -> ClipPoint {
    let (x, y, z, w) = (p.x(), p.y(), p.z(), p.w());
    let g = guard * w;
    match plane {
        0 => ClipPoint::new(x, y, 0.0, w),
        1 => ClipPoint::new(x, y, w, w),
        2 => ClipPoint::new(x, y, z, MIN_W),
        3 if g.is_finite() => ClipPoint::new(-g, y, z, w),
        4 if g.is_finite() => ClipPoint::new(g, y, z, w),
        5 if g.is_finite() => ClipPoint::new(x, -g, z, w),
        6 if g.is_finite() => ClipPoint::new(x, g, z, w),
        _ => p,
    }
}

/// Outcode of the view volume proper (guard 1): bit i set when outside
/// plane i.
#[inline(always)]
pub(crate) fn outcode(p: ClipPoint, guard: f32) -> u8 {
    let d = distances(p, guard);
    let mut code = 0;
    for (i, di) in d.iter().enumerate() {
        // NaN distances count as outside.
        if di.is_nan() || *di < 0.0 {
            code |= 1 << i;
        }
    }
    code
}

/// Clips the triangle `tri` against the near, far and w planes and the
/// guard band, writing the resulting convex polygon (0 or 3..=10 vertices)
/// into `out`. `scratch` is reused storage.
pub(crate) fn clip_polygon<V: Affine>(
    tri: [ClipVertex<V>; 3],
    guard: f32,
    out: &mut Vec<ClipVertex<V>>,
    scratch: &mut Vec<ClipVertex<V>>,
) {
    out.clear();
    out.extend_from_slice(&tri);
    for plane in 0..7 {
        if out.is_empty() {
            return;
        }
        scratch.clear();
        let n = out.len();
        for i in 0..n {
            let a = out[i];
            let b = out[(i + 1) % n];
            let da = distances(a.0, guard)[plane];
            let db = distances(b.0, guard)[plane];
            if da >= 0.0 {
                scratch.push(a);
            }
            if (da >= 0.0) != (db >= 0.0) {
                // The crossing point, always from the inside vertex, so the
                // two triangles sharing an edge compute bit-identical new
                // vertices whichever way they run along it. t is in [0, 1]
                // because the signs differ.
                let (inside, outside, d_in, d_out) = if da >= 0.0 {
                    (a, b, da, db)
                } else {
                    (b, a, db, da)
                };
                let t = (d_in / (d_in - d_out)) as f32;
                let p = onto_plane(lerp(inside.0, outside.0, t), plane, guard);
                scratch.push((p, lerp(inside.1, outside.1, t)));
            }
        }
        core::mem::swap(out, scratch);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn triangle_crossing_the_near_plane_becomes_a_quad_in_front() {
        let v = |x, z, w| (ClipPoint::new(x, 0.0, z, w), 0.0f32);
        // One vertex behind the camera (z < 0, w < 0), two in front.
        let tri = [v(0.0, -1.0, -0.5), v(-1.0, 0.5, 1.0), v(1.0, 0.5, 1.0)];
        let (mut out, mut scratch) = (Vec::new(), Vec::new());
        // A wide guard band isolates the near plane: two edges cross it.
        clip_polygon(tri, 100.0, &mut out, &mut scratch);
        assert_eq!(out.len(), 4);
        for (p, _) in &out {
            assert!(p.z() >= -1e-6 && p.w() > 0.0, "{p:?}");
        }
    }

    #[test]
    fn triangle_entirely_behind_is_removed() {
        let v = |x| (ClipPoint::new(x, 0.0, -1.0, -1.0), 0.0f32);
        let (mut out, mut scratch) = (Vec::new(), Vec::new());
        clip_polygon([v(0.0), v(1.0), v(2.0)], 1.0, &mut out, &mut scratch);
        assert!(out.is_empty());
    }
}
