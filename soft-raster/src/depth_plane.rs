//! The depth of a triangle as a plane in screen space, set up as lavapipe
//! (Mesa llvmpipe's `lp_state_setup.c`) does: from the *unsnapped* screen
//! positions, referred to the first vertex, evaluated with two fused
//! multiply-adds. Same inputs, same operations, same order: the same bits,
//! so near-coplanar surfaces are ordered as on the reference driver.
//!
//! Clipped triangles can have vertices at the guard band (2^20 pixels),
//! where f32 positions are too coarse for that setup; their plane comes
//! from the exact fixed-point positions in f64 instead, referred to a pixel
//! of the triangle's clamped bounding box ([`DepthPlane::exact`]).

use crate::target::TILE;
use shaders::cpu::{Arithmetic, Portable, fma, rounds_once};

/// `z(x, y) = fma(dzdy, y − oy, fma(dzdx, x − ox, a0))`, with `(x, y)` on
/// the setup's grid: pixel centres for one sample per pixel (pixel `i` at
/// `x = i`), pixel corners for multisampling (sample `s` of pixel `i` at
/// `x = i + sₓ`), as llvmpipe's half-pixel offset does. `(ox, oy)` is
/// `(0, 0)` for lavapipe's planes (subtracting zero is exact: the same
/// bits) and a pixel near the triangle for [`DepthPlane::exact`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct DepthPlane {
    pub a0: f32,
    pub dzdx: f32,
    pub dzdy: f32,
    pub ox: f32,
    pub oy: f32,
}

impl DepthPlane {
    /// The plane alone (tests).
    #[cfg(test)]
    pub(crate) fn new(v: [[f32; 3]; 3], origin: f32) -> Self {
        Self::with_reciprocal(v, origin, 1.0).0
    }

    /// The plane through the screen positions `v` (x, y, depth) in
    /// lavapipe's vertex order, for a pixel grid offset by `origin`
    /// (0.5: pixel centres, 0: pixel corners), and `1 / other` from the same (SIMD) division:
    /// setup needs both reciprocals, and a division's latency is most of
    /// a small triangle's setup. Each lane is an IEEE division: the same
    /// bits as two.
    #[inline(always)]
    pub(crate) fn with_reciprocal(v: [[f32; 3]; 3], origin: f32, other: f32) -> (Self, f32) {
        let [[x0, y0, z0], [x1, y1, z1], [x2, y2, z2]] = v;
        let (x0c, y0c) = (x0 - origin, y0 - origin);
        let (dx01, dy01) = (x0 - x1, y0 - y1);
        let (dx20, dy20) = (x2 - x0, y2 - y0);
        let r = glam::Vec4::ONE / glam::Vec4::new(dx01 * dy20 - dy01 * dx20, other, 1.0, 1.0);
        let ooa = r.x;
        let (dx20, dy20, dx01, dy01) = (dx20 * ooa, dy20 * ooa, dx01 * ooa, dy01 * ooa);
        let (dz01, dz20) = (z0 - z1, z2 - z0);
        let dzdx = dz01 * dy20 - dz20 * dy01;
        let dzdy = dz20 * dx01 - dz01 * dx20;
        let a0 = z0 - (dzdx * x0c + dzdy * y0c);
        let plane = Self {
            a0,
            dzdx,
            dzdy,
            ox: 0.0,
            oy: 0.0,
        };
        (plane, r.y)
    }

    /// The plane through the fixed-point positions `(fx, fy)` (see
    /// [`crate::setup`]) with depths `z`, computed in f64 from the exact
    /// integers and referred to the grid point `(ox, oy)` (a pixel of the
    /// triangle): for clipped triangles, whose vertices may lie far
    /// outside the target. `origin` as in
    /// [`with_reciprocal`](Self::with_reciprocal), in pixels.
    /// Out of line: clipping is rare, and setup's hot path stays small.
    #[cold]
    #[inline(never)]
    pub(crate) fn exact(
        fx: [i64; 3],
        fy: [i64; 3],
        z: [f32; 3],
        origin: f32,
        (ox, oy): (u32, u32),
    ) -> Self {
        let one = crate::setup::ONE as f64;
        let off = f64::from(origin) - 0.5;
        let x = fx.map(|v| (v - crate::setup::HALF) as f64 / one - off);
        let y = fy.map(|v| (v - crate::setup::HALF) as f64 / one - off);
        let z = z.map(f64::from);
        let (dx1, dy1, dz1) = (x[1] - x[0], y[1] - y[0], z[1] - z[0]);
        let (dx2, dy2, dz2) = (x[2] - x[0], y[2] - y[0], z[2] - z[0]);
        let area = dx1 * dy2 - dy1 * dx2;
        let dzdx = (dz1 * dy2 - dz2 * dy1) / area;
        let dzdy = (dx1 * dz2 - dx2 * dz1) / area;
        let (ox, oy) = (f64::from(ox), f64::from(oy));
        let a0 = z[0] + dzdx * (ox - x[0]) + dzdy * (oy - y[0]);
        Self {
            a0: a0 as f32,
            dzdx: dzdx as f32,
            dzdy: dzdy as f32,
            ox: ox as f32,
            oy: oy as f32,
        }
    }

    /// The depth at `(x, y)` on the setup's grid.
    #[inline(always)]
    pub(crate) fn at(&self, x: f32, y: f32) -> f32 {
        self.at_with::<Portable>(x, y)
    }

    /// [`at`](Self::at) with arithmetic `A` (the same bits).
    #[inline(always)]
    pub(crate) fn at_with<A: Arithmetic>(&self, x: f32, y: f32) -> f32 {
        A::fma(
            self.dzdy,
            y - self.oy,
            A::fma(self.dzdx, x - self.ox, self.a0),
        )
    }

    /// [`at`](Self::at) at columns `x .. x + 4` of row `y`, with arithmetic
    /// `A`: where `A`'s FMA is one instruction this is cheaper than
    /// [`DepthColumns`] (the same bits).
    #[inline(always)]
    pub(crate) fn at4_with<A: Arithmetic>(&self, x: u32, y: u32) -> glam::Vec4 {
        let xs = glam::Vec4::new(x as f32, (x + 1) as f32, (x + 2) as f32, (x + 3) as f32);
        A::fma4(
            glam::Vec4::splat(self.dzdy),
            glam::Vec4::splat(y as f32 - self.oy),
            A::fma4(
                glam::Vec4::splat(self.dzdx),
                xs - glam::Vec4::splat(self.ox),
                glam::Vec4::splat(self.a0),
            ),
        )
    }

    /// [`at`](Self::at) at four points (multisampling: a pixel's
    /// samples), with arithmetic `A` (the same bits).
    #[inline(always)]
    pub(crate) fn at_points_with<A: Arithmetic>(&self, x: glam::Vec4, y: glam::Vec4) -> glam::Vec4 {
        A::fma4(
            glam::Vec4::splat(self.dzdy),
            y - glam::Vec4::splat(self.oy),
            A::fma4(
                glam::Vec4::splat(self.dzdx),
                x - glam::Vec4::splat(self.ox),
                glam::Vec4::splat(self.a0),
            ),
        )
    }

    /// [`at`](Self::at) at four x positions on one row (tests: the
    /// reference of [`DepthColumns::at4`]).
    #[cfg(test)]
    pub(crate) fn at4(&self, x: glam::Vec4, y: f32) -> glam::Vec4 {
        shaders::cpu::fma4(
            glam::Vec4::splat(self.dzdy),
            glam::Vec4::splat(y - self.oy),
            shaders::cpu::fma4(
                glam::Vec4::splat(self.dzdx),
                x - glam::Vec4::splat(self.ox),
                glam::Vec4::splat(self.a0),
            ),
        )
    }
}

/// A plane's inner FMA, `fma(dzdx, x − ox, a0)`, for the columns of one
/// triangle's span in one tile (wide spans only: it is 512 bytes), so that
/// each pixel needs one more rounding: `fma(dzdy, y − oy, u)`, done as the
/// exact f64 product plus `u` rounded once (see [`rounds_once`]), with
/// [`fma`] where that cannot tell. The same bits as [`DepthPlane::at`].
pub(crate) struct DepthColumns {
    x0: u32,
    u: [f64; TILE as usize],
}

/// A plane's row term: `dzdy · (y − oy)`, exact in f64.
#[derive(Clone, Copy)]
pub(crate) struct DepthRow {
    dzdy: f32,
    y: f32,
    v: f64,
}

impl DepthPlane {
    /// The columns `x0..=x1` (within one tile: at most [`TILE`]).
    #[inline]
    pub(crate) fn columns(&self, x0: u32, x1: u32) -> DepthColumns {
        let mut u = [0.0; TILE as usize];
        for (k, u) in u.iter_mut().enumerate().take((x1 - x0 + 1) as usize) {
            *u = f64::from(fma(self.dzdx, (x0 + k as u32) as f32 - self.ox, self.a0));
        }
        DepthColumns { x0, u }
    }

    /// The row term of row `y`.
    #[inline(always)]
    pub(crate) fn row(&self, y: u32) -> DepthRow {
        let y = y as f32 - self.oy;
        DepthRow {
            dzdy: self.dzdy,
            y,
            v: f64::from(self.dzdy) * f64::from(y),
        }
    }
}

impl DepthColumns {
    /// [`DepthPlane::at`] at column `x` of `row`: the same bits (tests).
    #[cfg(test)]
    pub(crate) fn at(&self, row: DepthRow, x: u32) -> f32 {
        let u = self.u[(x - self.x0) as usize];
        let s = row.v + u;
        if rounds_once(s) {
            s as f32
        } else {
            fma(row.dzdy, row.y, u as f32)
        }
    }

    /// [`at`](Self::at) at columns `x .. x + 4`.
    #[inline(always)]
    pub(crate) fn at4(&self, row: DepthRow, x: u32) -> glam::Vec4 {
        let k = (x - self.x0) as usize;
        let u: [f64; 4] = self.u[k..k + 4].try_into().expect("four columns");
        let s = u.map(|u| row.v + u);
        if s.iter().fold(true, |ok, &s| ok & rounds_once(s)) {
            glam::Vec4::from_array(s.map(|s| s as f32))
        } else {
            glam::Vec4::from_array(u.map(|u| fma(row.dzdy, row.y, u as f32)))
        }
    }
}

/// Lavapipe's vertex order for a triangle submitted as `0, 1, 2` whose
/// fixed-point area in this rasterizer's convention is `area`: llvmpipe
/// keeps the order when its own area (the opposite sign) is positive and
/// swaps the last two vertices otherwise (the provoking vertex first, as
/// in Vulkan).
#[inline(always)]
pub(crate) fn lavapipe_order(area: i64) -> [usize; 3] {
    if area < 0 { [0, 1, 2] } else { [0, 2, 1] }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_plane_passes_through_the_vertices() {
        let v = [[10.25, 3.5, 0.25], [40.0, 7.75, 0.5], [12.0, 30.0, 0.75]];
        let p = DepthPlane::new(v, 0.5);
        for [x, y, z] in v {
            assert!((p.at(x - 0.5, y - 0.5) - z).abs() < 1e-6);
        }
        let q = DepthPlane::new(v, 0.0);
        for [x, y, z] in v {
            assert!((q.at(x, y) - z).abs() < 1e-6);
        }
        // The exact plane agrees (the vertices lie on the 1/256 grid).
        let fixed = |v: f32| (v * 256.0) as i64;
        let e = DepthPlane::exact(
            v.map(|p| fixed(p[0])),
            v.map(|p| fixed(p[1])),
            v.map(|p| p[2]),
            0.5,
            (10, 3),
        );
        for [x, y, z] in v {
            assert!((e.at(x - 0.5, y - 0.5) - z).abs() < 1e-6);
        }
        let (cols, row) = (p.columns(1, 5), p.row(9));
        let four = cols.at4(row, 1);
        for x in 1..=5u32 {
            let at = p.at(x as f32, 9.0);
            assert_eq!(cols.at(row, x).to_bits(), at.to_bits());
            if x <= 4 {
                assert_eq!(four[x as usize - 1].to_bits(), at.to_bits());
            }
        }
        // The fused span, with either arithmetic.
        let fused = p.at4_with::<shaders::cpu::FmaSse41>(1, 9);
        assert_eq!(
            fused.to_array().map(f32::to_bits),
            four.to_array().map(f32::to_bits)
        );
        let portable = p.at4_with::<Portable>(1, 9);
        assert_eq!(
            portable.to_array().map(f32::to_bits),
            four.to_array().map(f32::to_bits)
        );
        let four = p.at4(glam::Vec4::new(1.0, 2.0, 3.0, 4.0), 9.0);
        for (k, x) in [1.0, 2.0, 3.0, 4.0].into_iter().enumerate() {
            assert_eq!(four[k].to_bits(), p.at(x, 9.0).to_bits());
        }
    }

    #[test]
    fn every_span_evaluation_gives_the_bits_of_the_plane() {
        let mut v = 0x2545_f491u32;
        let mut next = move || {
            v ^= v << 13;
            v ^= v >> 17;
            v ^= v << 5;
            v as f32 / u32::MAX as f32
        };
        for _ in 0..2000 {
            let plane = DepthPlane {
                a0: next() * 2.0 - 0.5,
                dzdx: (next() - 0.5) * 1e-2,
                dzdy: (next() - 0.5) * 1e-2,
                ox: (next() * 4096.0).floor(),
                oy: (next() * 4096.0).floor(),
            };
            let (x0, y) = ((next() * 4000.0) as u32, (next() * 4000.0) as u32);
            let columns = plane.columns(x0, x0 + TILE - 1);
            let row = plane.row(y);
            for x in (x0..x0 + TILE - 4).step_by(3) {
                let want = core::array::from_fn::<u32, 4, _>(|k| {
                    plane.at((x + k as u32) as f32, y as f32).to_bits()
                });
                let bits = |v: glam::Vec4| v.to_array().map(f32::to_bits);
                assert_eq!(bits(columns.at4(row, x)), want);
                assert_eq!(bits(plane.at4_with::<Portable>(x, y)), want);
                assert_eq!(bits(plane.at4_with::<shaders::cpu::FmaSse41>(x, y)), want);
            }
        }
    }
}
