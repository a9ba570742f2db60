//! Helpers shared by the integration tests: seeded random numbers, screen
//! ↔ clip conversions, coverage rendering and an exact coverage reference.
#![allow(dead_code)]

use soft_raster::{
    Blend, ColorFormat, CullMode, DepthCompare, PipelineState, Rasterizer, Stats, Target,
};
use typed_math::{ClipPoint, Color, LinearRgba};

/// SplitMix64: small, seeded, good enough for test geometry.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f32, hi: f32) -> f32 {
        let u = (self.next_u64() >> 40) as f32 / (1u64 << 24) as f32;
        lo + (hi - lo) * u
    }
}

/// Sub-pixel units per pixel (8 sub-pixel bits).
pub const SUB: f32 = 256.0;

/// Rounds a screen coordinate to the 8-bit sub-pixel grid, so that the
/// rasterizer's own snapping reproduces it exactly.
pub fn quantize(v: f32) -> f32 {
    (v * SUB).round() / SUB
}

/// The clip point that lands on screen position (x, y) (pixels, origin
/// top-left, +y down) with NDC depth `z` and homogeneous `w`.
pub fn screen_to_clip(x: f32, y: f32, z: f32, w: f32, width: u32, height: u32) -> ClipPoint {
    let nx = 2.0 * x / width as f32 - 1.0;
    let ny = 1.0 - 2.0 * y / height as f32;
    ClipPoint::new(nx * w, ny * w, z * w, w)
}

/// State for coverage counting: additive, no culling, no depth test.
pub fn counting_state() -> PipelineState {
    PipelineState {
        cull: CullMode::None,
        depth_compare: DepthCompare::Always,
        depth_write: false,
        blend: Blend::Additive,
        ..PipelineState::default()
    }
}

pub fn red() -> Color<LinearRgba> {
    Color::<LinearRgba>::new(1.0, 0.0, 0.0, 1.0)
}

/// Renders indexed triangles (positions given in clip space) with
/// additive (1, 0, 0, 1) into an `Rgba32Float` target and returns the red
/// channel, row-major, and the stats.
pub fn coverage(
    width: u32,
    height: u32,
    clip: &[ClipPoint],
    indices: &[u32],
    threads: usize,
) -> (Vec<f32>, Stats) {
    let mut target = Target::new(width, height, ColorFormat::Rgba32Float).unwrap();
    let mut raster = Rasterizer::<f32>::with_threads(threads).unwrap();
    let stats = raster
        .draw(
            &mut target,
            &counting_state(),
            clip,
            indices,
            |p| (*p, 0.0),
            |_| Some(red()),
        )
        .unwrap();
    (red_channel(&target), stats)
}

pub fn red_channel(target: &Target) -> Vec<f32> {
    let mut out = Vec::with_capacity((target.width() * target.height()) as usize);
    for y in 0..target.height() {
        for x in 0..target.width() {
            out.push(target.color_at(x, y).unwrap().r());
        }
    }
    out
}

/// Every submitted triangle is rasterized or culled exactly once.
pub fn assert_partition(s: &Stats) {
    assert_eq!(
        s.triangles_submitted,
        s.triangles_rasterized
            + s.culled_facing
            + s.culled_degenerate
            + s.culled_outside
            + s.culled_non_finite,
        "stats do not partition the submitted triangles: {s:?}"
    );
    assert!(
        s.triangles_clipped
            <= s.triangles_rasterized + s.culled_outside + s.culled_facing + s.culled_degenerate
    );
    assert_eq!(
        s.fragments_shaded,
        s.fragments_discarded + s.fragments_written,
        "{s:?}"
    );
}

/// Where a pixel centre lies relative to a union of triangles.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Place {
    /// Inside the union, not on its boundary: must be covered exactly once.
    Inside,
    /// Outside every triangle: must not be covered.
    Outside,
    /// Exactly on a boundary edge of the union: the fill rule decides.
    Boundary,
}

/// Exact reference, in 1/256-pixel integer units, of where each pixel centre
/// of a `width × height` target lies relative to the union of the screen
/// triangles `tris` (vertex positions on the sub-pixel grid). Boundary edges
/// are the edges used by exactly one triangle (shared edges must reuse the
/// same vertex positions).
pub fn reference(width: u32, height: u32, tris: &[[(f32, f32); 3]]) -> Vec<Place> {
    let snap = |(x, y): (f32, f32)| ((x * SUB).round() as i64, (y * SUB).round() as i64);
    let tris: Vec<[(i64, i64); 3]> = tris.iter().map(|t| t.map(snap)).collect();
    let mut edges = std::collections::HashMap::<((i64, i64), (i64, i64)), u32>::new();
    for t in &tris {
        for i in 0..3 {
            let (a, b) = (t[i], t[(i + 1) % 3]);
            *edges
                .entry(if a < b { (a, b) } else { (b, a) })
                .or_default() += 1;
        }
    }
    let boundary: Vec<_> = edges
        .into_iter()
        .filter(|&(_, n)| n == 1)
        .map(|(e, _)| e)
        .collect();
    let cross = |a: (i64, i64), b: (i64, i64), p: (i64, i64)| {
        (b.0 - a.0) * (p.1 - a.1) - (b.1 - a.1) * (p.0 - a.0)
    };
    let mut out = Vec::with_capacity((width * height) as usize);
    for py in 0..height as i64 {
        for px in 0..width as i64 {
            let p = (px * 256 + 128, py * 256 + 128);
            let on_boundary = boundary.iter().any(|&(a, b)| {
                cross(a, b, p) == 0
                    && p.0 >= a.0.min(b.0)
                    && p.0 <= a.0.max(b.0)
                    && p.1 >= a.1.min(b.1)
                    && p.1 <= a.1.max(b.1)
            });
            let inside = tris.iter().any(|t| {
                let area = cross(t[0], t[1], t[2]);
                if area == 0 {
                    return false;
                }
                let s = area.signum();
                (0..3).all(|i| s * cross(t[i], t[(i + 1) % 3], p) >= 0)
            });
            out.push(if on_boundary {
                Place::Boundary
            } else if inside {
                Place::Inside
            } else {
                Place::Outside
            });
        }
    }
    out
}

/// Checks a coverage image against the reference: inside exactly 1,
/// outside 0, boundary 0 or 1. Returns the number of covered pixels.
pub fn check_coverage(width: u32, cov: &[f32], reference: &[Place]) -> usize {
    let mut covered = 0;
    for (i, (&c, &place)) in cov.iter().zip(reference).enumerate() {
        let (x, y) = (i as u32 % width, i as u32 / width);
        match place {
            Place::Inside => assert_eq!(
                c, 1.0,
                "pixel ({x}, {y}) inside the union covered {c} times"
            ),
            Place::Outside => assert_eq!(
                c, 0.0,
                "pixel ({x}, {y}) outside the union covered {c} times"
            ),
            Place::Boundary => assert!(
                c == 0.0 || c == 1.0,
                "boundary pixel ({x}, {y}) covered {c} times"
            ),
        }
        if c > 0.0 {
            covered += 1;
        }
    }
    covered
}
