//! Line rasterization, for wireframes and debug drawing.
//!
//! The rule, documented because Vulkan leaves the choice of line algorithm
//! open: a segment is clipped to the near, far and w planes and the guard
//! band, then walked along its major axis. Along that axis every pixel
//! whose centre coordinate `c` lies in the half-open interval from the
//! start point (included) to the end point (excluded) gets one fragment, in
//! the row (or column) containing the segment at `c`. Polylines therefore
//! cover each joint exactly once, and a segment one pixel long covers one
//! pixel. Endpoints are first snapped to the 8-bit sub-pixel grid. Varyings are interpolated perspective-correctly (or linearly, or
//! flat: the start vertex), depth linearly in screen space; there is no
//! culling.

use typed_math::{Affine, ClipPoint, Color, LinearRgba, Point2, Point3, Screen, lerp};

use crate::clip::ClipVertex;
use crate::merge::{Srgb8Encoder, merge_linear, merge_srgb8};
use crate::raster::Fragment;
use crate::setup::{MAX_SCREEN, ONE, guard_band};
use crate::state::{Interpolation, PipelineState};
use crate::stats::Stats;
use crate::target::{ColorTiles, Target};

/// Clips the segment `a`–`b` to `d(p) ≥ 0` for each plane; `None` if
/// nothing remains.
fn clip_segment<V: Affine>(
    mut a: ClipVertex<V>,
    mut b: ClipVertex<V>,
    guard: f32,
) -> Option<(ClipVertex<V>, ClipVertex<V>)> {
    let planes = |p: ClipPoint| {
        let g = guard * p.w();
        [
            p.z(),
            p.w() - p.z(),
            p.w() - 1e-7,
            p.x() + g,
            g - p.x(),
            p.y() + g,
            g - p.y(),
        ]
    };
    for i in 0..7 {
        let (da, db) = (planes(a.0)[i], planes(b.0)[i]);
        if da.is_nan() || db.is_nan() || (da < 0.0 && db < 0.0) {
            return None;
        }
        if da < 0.0 || db < 0.0 {
            let t = da / (da - db);
            let m = (lerp(a.0, b.0, t), lerp(a.1, b.1, t));
            if da < 0.0 {
                a = m;
            } else {
                b = m;
            }
        }
    }
    Some((a, b))
}

pub(crate) fn draw_lines<V, FS>(
    target: &mut Target,
    state: &PipelineState,
    shaded: &[ClipVertex<V>],
    indices: &[u32],
    fs: &FS,
) -> Stats
where
    V: Affine,
    FS: Fn(&Fragment<V>) -> Option<Color<LinearRgba>>,
{
    let (w, h) = (target.width(), target.height());
    let viewport = typed_math::Mat4::viewport(w as f32, h as f32);
    let guard = guard_band(w, h);
    let mut stats = Stats::default();
    for pair in indices.chunks_exact(2) {
        stats.triangles_submitted += 1;
        let (a, b) = (shaded[pair[0] as usize], shaded[pair[1] as usize]);
        if !a.0.is_finite() || !b.0.is_finite() {
            stats.culled_non_finite += 1;
            continue;
        }
        let Some((a, b)) = clip_segment(a, b, guard) else {
            stats.culled_outside += 1;
            continue;
        };
        // Snap to the sub-pixel grid, as for triangles.
        let snap = |v: f32| (v * ONE as f32).round() / ONE as f32;
        let to_screen = |p: ClipPoint| {
            p.perspective_divide()
                .map(|ndc| viewport * ndc)
                .map(|s| Point3::<Screen>::new(snap(s.x()), snap(s.y()), s.z()))
        };
        let (Some(sa), Some(sb)) = (to_screen(a.0), to_screen(b.0)) else {
            stats.culled_degenerate += 1;
            continue;
        };
        stats.triangles_rasterized += 1;
        let (dx, dy) = (sb.x() - sa.x(), sb.y() - sa.y());
        let x_major = dx.abs() >= dy.abs();
        let (major_a, major_b) = if x_major {
            (sa.x(), sb.x())
        } else {
            (sa.y(), sb.y())
        };
        let extent = if x_major { w } else { h };
        // Pixel indices i whose centre i + 0.5 lies in [start, end) (or
        // (end, start] going backwards).
        let (first, last) = if major_b > major_a {
            ((major_a - 0.5).ceil(), (major_b - 0.5).ceil() - 1.0)
        } else {
            ((major_b - 0.5).floor() + 1.0, (major_a - 0.5).floor())
        };
        let first = first.clamp(0.0, extent as f32) as i64;
        let last = last.clamp(-1.0, extent as f32 - 1.0).min(MAX_SCREEN) as i64;
        for i in first..=last {
            let c = i as f32 + 0.5;
            let t = (c - major_a) / (major_b - major_a);
            let minor = if x_major {
                sa.y() + t * dy
            } else {
                sa.x() + t * dx
            };
            let j = minor.floor();
            let limit = if x_major { h } else { w };
            if !(j >= 0.0 && j < limit as f32) {
                continue;
            }
            let (x, y) = if x_major {
                (i as u32, j as u32)
            } else {
                (j as u32, i as u32)
            };
            let depth = (sa.z() + t * (sb.z() - sa.z())).clamp(0.0, 1.0);
            shade(target, state, fs, &mut stats, (x, y), depth, (a, b, t));
        }
    }
    stats
}

#[allow(clippy::too_many_arguments)]
fn shade<V, FS>(
    target: &mut Target,
    state: &PipelineState,
    fs: &FS,
    stats: &mut Stats,
    (x, y): (u32, u32),
    depth: f32,
    (a, b, t): (ClipVertex<V>, ClipVertex<V>, f32),
) where
    V: Affine,
    FS: Fn(&Fragment<V>) -> Option<Color<LinearRgba>>,
{
    // A multisampled target: the line covers every sample of its pixels,
    // each depth-tested; the fragment is shaded once.
    let first = target.offset(x, y);
    let samples = first..first + target.samples() as usize;
    let passing = samples
        .clone()
        .filter(|&i| state.depth_compare.passes(depth, target.depth[i]))
        .fold(0u32, |m, i| m | 1 << (i - first));
    if passing == 0 {
        return;
    }
    let varyings = match state.interpolation {
        Interpolation::Perspective => {
            let (qa, qb) = ((1.0 - t) / a.0.w(), t / b.0.w());
            lerp(a.1, b.1, qb / (qa + qb))
        }
        Interpolation::Linear => lerp(a.1, b.1, t),
        Interpolation::Flat => a.1,
    };
    let fragment = Fragment {
        position: Point2::new(x as f32 + 0.5, y as f32 + 0.5),
        depth,
        front_facing: true,
        varyings,
    };
    stats.fragments_shaded += 1;
    let Some(color) = fs(&fragment) else {
        stats.fragments_discarded += 1;
        return;
    };
    for i in samples.filter(|&i| passing >> (i - first) & 1 != 0) {
        if state.depth_write {
            target.depth[i] = depth;
        }
        match &mut target.color {
            ColorTiles::Srgb8(px) => {
                merge_srgb8(Srgb8Encoder::get(), state.blend, color, &mut px[i])
            }
            ColorTiles::Linear(px) => merge_linear(state.blend, color, &mut px[i]),
            ColorTiles::None => {}
        }
    }
    stats.fragments_written += 1;
}

#[cfg(test)]
mod tests {
    use crate::{Blend, ColorFormat, CullMode, DepthCompare, PipelineState, Rasterizer, Target};
    use typed_math::{ClipPoint, linear_rgba};

    /// A clip-space point for pixel coordinates (x, y) of a w × h target.
    fn px(x: f32, y: f32, (w, h): (f32, f32)) -> ClipPoint {
        ClipPoint::new(2.0 * x / w - 1.0, 1.0 - 2.0 * y / h, 0.5, 1.0)
    }

    fn counting_state() -> PipelineState {
        PipelineState {
            cull: CullMode::None,
            depth_compare: DepthCompare::Always,
            depth_write: false,
            blend: Blend::Additive,
            ..PipelineState::default()
        }
    }

    fn coverage(t: &Target) -> Vec<Vec<u32>> {
        (0..t.height())
            .map(|y| {
                (0..t.width())
                    .map(|x| t.color_at(x, y).unwrap().r() as u32)
                    .collect()
            })
            .collect()
    }

    #[test]
    fn start_included_end_excluded() {
        let size = (8.0, 5.0);
        let mut t = Target::new(8, 5, ColorFormat::Rgba32Float).unwrap();
        let v = [px(0.5, 2.5, size), px(4.5, 2.5, size)];
        let stats = Rasterizer::new()
            .draw_lines(
                &mut t,
                &counting_state(),
                &v,
                &[0, 1],
                |p| (*p, 0.0f32),
                |_| Some(linear_rgba(1.0, 0.0, 0.0, 1.0)),
            )
            .unwrap();
        assert_eq!(stats.fragments_written, 4);
        assert_eq!(coverage(&t)[2], vec![1, 1, 1, 1, 0, 0, 0, 0]);
    }

    #[test]
    fn polyline_joints_are_covered_once_and_steep_lines_walk_rows() {
        let size = (9.0, 9.0);
        let mut t = Target::new(9, 9, ColorFormat::Rgba32Float).unwrap();
        let v = [
            px(1.5, 1.5, size),
            px(7.5, 1.5, size),
            px(7.5, 7.5, size),
            px(1.5, 1.5, size),
        ];
        Rasterizer::new()
            .draw_lines(
                &mut t,
                &counting_state(),
                &v,
                &[0, 1, 1, 2, 2, 3],
                |p| (*p, 0.0f32),
                |_| Some(linear_rgba(1.0, 0.0, 0.0, 1.0)),
            )
            .unwrap();
        let c = coverage(&t);
        // The closed triangle outline: no pixel twice.
        assert!(c.iter().flatten().all(|&n| n <= 1), "{c:?}");
        assert_eq!(c[1][1..8], [1, 1, 1, 1, 1, 1, 1]);
        assert!((1..8).all(|y| c[y][7] == 1));
    }

    #[test]
    fn lines_behind_the_camera_or_non_finite_are_culled() {
        let mut t = Target::new(4, 4, ColorFormat::Rgba8Srgb).unwrap();
        let v = [
            ClipPoint::new(0.0, 0.0, -1.0, -1.0),
            ClipPoint::new(1.0, 0.0, -2.0, -1.0),
            ClipPoint::new(f32::NAN, 0.0, 0.5, 1.0),
        ];
        let stats = Rasterizer::new()
            .draw_lines(
                &mut t,
                &PipelineState::default(),
                &v,
                &[0, 1, 1, 2],
                |p| (*p, 0.0f32),
                |_| Some(linear_rgba(1.0, 1.0, 1.0, 1.0)),
            )
            .unwrap();
        assert_eq!(
            (
                stats.culled_outside,
                stats.culled_non_finite,
                stats.fragments_written
            ),
            (1, 1, 0)
        );
        assert!(
            Rasterizer::<f32>::new()
                .draw_lines(
                    &mut t,
                    &PipelineState::default(),
                    &v,
                    &[0, 1, 2],
                    |p| (*p, 0.0f32),
                    |_| None
                )
                .is_err()
        );
    }
}
