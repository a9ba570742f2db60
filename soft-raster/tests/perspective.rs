//! Perspective-correct interpolation of uv on a slanted quad, against
//! the analytic ray–plane intersection (with the corners where the 8-bit
//! sub-pixel snapping puts them); `Linear` measurably differs;
//! `Flat` takes the provoking (first) vertex.

use soft_raster::{ColorFormat, CullMode, Interpolation, PipelineState, Rasterizer, Target};
use typed_math::{ClipPoint, linear_rgba};

const S: u32 = 64;

/// The quad O + u·U + v·V, u, v ∈ [0, 1], in view space, slanting away.
const O: [f64; 3] = [-1.0, -1.0, -1.5];
const U: [f64; 3] = [2.0, 0.0, -4.0];
const V: [f64; 3] = [0.0, 2.0, -0.5];

fn project(p: [f64; 3]) -> ClipPoint {
    let (near, far) = (0.1f64, 100.0f64);
    let a = far / (near - far);
    ClipPoint::new(
        p[0] as f32,
        p[1] as f32,
        (a * p[2] + a * near) as f32,
        -p[2] as f32,
    )
}

fn corner(u: f64, v: f64) -> (ClipPoint, (f32, f32)) {
    let p = [0, 1, 2].map(|k| O[k] + u * U[k] + v * V[k]);
    (project(p), (u as f32, v as f32))
}

/// The corner's view-space position after the rasterizer snaps its
/// screen position to the 1/256-pixel grid (w, hence depth along the
/// ray, is unchanged).
fn snapped_corner(u: f64, v: f64) -> [f64; 3] {
    let p = [0, 1, 2].map(|k| O[k] + u * U[k] + v * V[k]);
    let w = -p[2];
    let sx = ((p[0] / w + 1.0) / 2.0 * S as f64 * 256.0).round() / 256.0;
    let sy = ((1.0 - p[1] / w) / 2.0 * S as f64 * 256.0).round() / 256.0;
    [
        (2.0 * sx / S as f64 - 1.0) * w,
        (1.0 - 2.0 * sy / S as f64) * w,
        -w,
    ]
}

fn det3(m: [[f64; 3]; 3]) -> f64 {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

/// Intersects the pixel's view ray d = (nx, ny, −1) with the plane of the
/// triangle (corners in uv) and returns the uv there, if the hit is inside
/// it by `margin` (in barycentric units).
fn ray_uv(px: u32, py: u32, tri: [(f64, f64); 3], margin: f64) -> Option<(f64, f64)> {
    let nx = 2.0 * (px as f64 + 0.5) / S as f64 - 1.0;
    let ny = 1.0 - 2.0 * (py as f64 + 0.5) / S as f64;
    let d = [nx, ny, -1.0];
    let [a, b, c] = tri.map(|(u, v)| snapped_corner(u, v));
    // a + s·(b − a) + r·(c − a) = t·d, by Cramer's rule.
    let e1 = [0, 1, 2].map(|k| b[k] - a[k]);
    let e2 = [0, 1, 2].map(|k| c[k] - a[k]);
    let m = [0, 1, 2].map(|k| [e1[k], e2[k], -d[k]]);
    let rhs = [-a[0], -a[1], -a[2]];
    let with_col = |col: usize| {
        let mut mm = m;
        for k in 0..3 {
            mm[k][col] = rhs[k];
        }
        mm
    };
    let det = det3(m);
    let (s, r) = (det3(with_col(0)) / det, det3(with_col(1)) / det);
    if s < margin || r < margin || s + r > 1.0 - margin {
        return None;
    }
    let [(u0, v0), (u1, v1), (u2, v2)] = tri;
    Some((
        u0 + s * (u1 - u0) + r * (u2 - u0),
        v0 + s * (v1 - v0) + r * (v2 - v0),
    ))
}

/// The analytic uv of a pixel centre on the quad's two triangles (0-1-2,
/// 2-3-0), if it is inside one of them by a margin.
fn analytic_uv(px: u32, py: u32) -> Option<(f64, f64)> {
    let tris = [
        [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0)],
        [(1.0, 1.0), (0.0, 1.0), (0.0, 0.0)],
    ];
    tris.iter().find_map(|&t| ray_uv(px, py, t, 0.01))
}

fn render(interpolation: Interpolation) -> Target {
    let verts = [
        corner(0.0, 0.0),
        corner(1.0, 0.0),
        corner(1.0, 1.0),
        corner(0.0, 1.0),
    ];
    let mut t = Target::new(S, S, ColorFormat::Rgba32Float).unwrap();
    let state = PipelineState {
        cull: CullMode::None,
        interpolation,
        ..PipelineState::default()
    };
    let s = Rasterizer::<(f32, f32)>::new()
        .draw(
            &mut t,
            &state,
            &verts,
            &[0, 1, 2, 2, 3, 0],
            |v| *v,
            |f| Some(linear_rgba(f.varyings.0, f.varyings.1, 0.0, 1.0)),
        )
        .unwrap();
    assert_eq!(s.triangles_rasterized, 2);
    t
}

/// Pixels whose centre is on the quad, away from the triangles' edges.
fn interior() -> Vec<(u32, u32, f64, f64)> {
    let mut out = Vec::new();
    for py in 0..S {
        for px in 0..S {
            if let Some((u, v)) = analytic_uv(px, py) {
                out.push((px, py, u, v));
            }
        }
    }
    out
}

#[test]
fn perspective_uv_matches_the_ray_plane_intersection() {
    let t = render(Interpolation::Perspective);
    let pixels = interior();
    assert!(pixels.len() > 500, "{}", pixels.len());
    let mut worst = 0.0f64;
    for &(px, py, u, v) in &pixels {
        let c = t.color_at(px, py).unwrap();
        assert_eq!(c.a(), 1.0, "({px}, {py}) not covered");
        worst = worst
            .max((c.r() as f64 - u).abs())
            .max((c.g() as f64 - v).abs());
    }
    assert!(worst < 1e-4, "worst uv error {worst}");
}

#[test]
fn linear_interpolation_differs_measurably() {
    let t = render(Interpolation::Linear);
    let mut worst = 0.0f64;
    for (px, py, u, v) in interior() {
        let c = t.color_at(px, py).unwrap();
        worst = worst
            .max((c.r() as f64 - u).abs())
            .max((c.g() as f64 - v).abs());
    }
    // Depth varies from 1.5 to 6 across the quad: screen-linear uv is off
    // by a large fraction of the texture.
    assert!(
        worst > 0.05,
        "linear interpolation too close to perspective: {worst}"
    );
}

#[test]
fn flat_uses_the_first_vertex_of_each_triangle() {
    let t = render(Interpolation::Flat);
    let (mut first, mut second) = (0, 0);
    for (px, py, u, v) in interior() {
        let c = t.color_at(px, py).unwrap();
        let (r, g) = (c.r(), c.g());
        // Triangle 0-1-2 (u > v) starts at (0, 0); triangle 2-3-0 at (1, 1).
        if u > v + 0.01 {
            assert_eq!((r, g), (0.0, 0.0), "({px}, {py})");
            first += 1;
        } else if v > u + 0.01 {
            assert_eq!((r, g), (1.0, 1.0), "({px}, {py})");
            second += 1;
        }
    }
    assert!(first > 100 && second > 300, "{first} {second}");
}
