//! The viewport transform and sub-pixel snapping with lavapipe's
//! arithmetic, so that on-screen triangles cover the same pixels as on the
//! reference GPU driver (Mesa llvmpipe/lavapipe):
//!
//! - the perspective divide multiplies by `1 / w` (Mesa's draw module
//!   stores `1 / w` and multiplies each coordinate by it);
//! - the viewport is one fused multiply-add per axis:
//!   `x = fma(ndc.x, w / 2, w / 2)`, `y = fma(ndc.y, −h / 2, h / 2)`
//!   (wgpu flips y with a negative viewport height; lavapipe's scale is
//!   `height / 2` and its translation `y + height / 2`);
//! - the fixed-point position is `(x − 0.5) · 256` rounded to nearest with
//!   ties to even (SSE `cvtps2dq`), measured from the first pixel centre.
//!
//! Vulkan allows other roundings; matching these makes coverage identical.

use shaders::cpu::{Arithmetic, Portable};
use typed_math::ClipPoint;

use crate::setup::{HALF, ONE, Projected};

/// The fixed-point coordinate of a screen coordinate `s` in pixels, in the
/// rasterizer's convention (pixel centre `i + 0.5` at `i · ONE + HALF`):
/// lavapipe's `round_even((s − 0.5) · 256)`, moved back by the half pixel
/// (an exact integer addition).
#[inline(always)]
pub(crate) fn snap<A: Arithmetic>(s: f32) -> i64 {
    A::round_ties_even((s - 0.5) * ONE as f32) + HALF
}

/// The viewport of a `width × height` target, as lavapipe stores it for
/// wgpu's flipped viewport: scale `(w/2, −h/2)`, translation `(w/2, h/2)`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Viewport {
    half_width: f32,
    half_height: f32,
}

impl Viewport {
    pub(crate) fn new(width: u32, height: u32) -> Self {
        Self {
            half_width: 0.5 * width as f32,
            half_height: 0.5 * height as f32,
        }
    }

    /// Screen x, y and depth of a clip position, and `1 / w`; `None` when
    /// `w ≤ 0` or a result is not finite.
    #[inline(always)]
    pub(crate) fn screen<A: Arithmetic>(&self, p: ClipPoint) -> Option<([f32; 3], f32)> {
        let w = p.w();
        if w.is_nan() || w <= 0.0 {
            return None;
        }
        let inv_w = 1.0 / w;
        let sx = A::fma(p.x() * inv_w, self.half_width, self.half_width);
        let sy = A::fma(p.y() * inv_w, -self.half_height, self.half_height);
        // The depth scale is 1 and the translation 0: fma is the product.
        let sz = p.z() * inv_w;
        (sx.is_finite() && sy.is_finite() && sz.is_finite() && inv_w.is_finite())
            .then_some(([sx, sy, sz], inv_w))
    }

    /// Projects one clip position (inside the guard band): divide,
    /// viewport and snap.
    #[inline(always)]
    pub(crate) fn project(&self, p: ClipPoint) -> Option<Projected> {
        self.project_with::<Portable>(p)
    }

    /// [`project`](Viewport::project) with the arithmetic of `A`.
    #[inline(always)]
    pub(crate) fn project_with<A: Arithmetic>(&self, p: ClipPoint) -> Option<Projected> {
        let ([sx, sy, sz], inv_w) = self.screen::<A>(p)?;
        Some(Projected {
            fx: snap::<A>(sx) as i32,
            fy: snap::<A>(sy) as i32,
            x: sx,
            y: sy,
            z: sz,
            inv_w,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn snapping_rounds_ties_to_even_from_the_pixel_centre() {
        // (s − 0.5) · 256 = 0.5 → 0 (even), 1.5 → 2, −0.5 → 0.
        assert_eq!(snap::<Portable>(0.5 + 0.5 / 256.0), HALF);
        assert_eq!(snap::<Portable>(0.5 + 1.5 / 256.0), HALF + 2);
        assert_eq!(snap::<Portable>(0.5 - 0.5 / 256.0), HALF);
        assert_eq!(snap::<Portable>(3.25), 3 * ONE + ONE / 4);
    }
}
