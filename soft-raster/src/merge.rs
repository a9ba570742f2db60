//! Output merge: blending in linear light and writing the target's
//! encoding.

use std::sync::LazyLock;

use typed_math::{Color, LinearRgba, srgb_decode, srgb8_decode};

use crate::state::Blend;

/// `THRESHOLDS[k]` is the smallest linear value that encodes to sRGB code
/// `k + 1`: the decoded midpoint between codes `k` and `k + 1`. Encoding is
/// then a binary search that rounds to nearest exactly, with no `powf` per
/// pixel.
static THRESHOLDS: LazyLock<[f32; 255]> =
    LazyLock::new(|| core::array::from_fn(|k| srgb_decode((k as f32 + 0.5) / 255.0)));

/// Linear value → 8-bit sRGB code, rounded to nearest; clamps, NaN → 0.
#[inline]
pub fn encode_srgb8(linear: f32) -> u8 {
    if linear.is_nan() || linear <= 0.0 {
        return 0;
    }
    THRESHOLDS.partition_point(|&t| t <= linear) as u8
}

/// Linear alpha → 8-bit unorm, rounded to nearest; clamps, NaN → 0.
#[inline(always)]
fn encode_unorm8(a: f32) -> u8 {
    if a.is_nan() {
        return 0;
    }
    (a.clamp(0.0, 1.0) * 255.0 + 0.5) as u8
}

#[inline(always)]
fn blend(mode: Blend, src: [f32; 4], dst: [f32; 4]) -> [f32; 4] {
    let [r, g, b, a] = src;
    match mode {
        Blend::Replace => src,
        Blend::AlphaOver => {
            let k = 1.0 - a;
            [
                r * a + dst[0] * k,
                g * a + dst[1] * k,
                b * a + dst[2] * k,
                a + dst[3] * k,
            ]
        }
        Blend::Additive => [r * a + dst[0], g * a + dst[1], b * a + dst[2], a + dst[3]],
    }
}

/// Blends `src` over an sRGB RGBA8 pixel. As for a UNORM attachment, the
/// source is clamped to [0, 1] before blending.
#[inline(always)]
pub(crate) fn merge_srgb8(mode: Blend, src: Color<LinearRgba>, dst: &mut [u8; 4]) {
    let src = src
        .to_array()
        .map(|c| if c.is_nan() { 0.0 } else { c.clamp(0.0, 1.0) });
    let out = match mode {
        Blend::Replace => src,
        _ => {
            let [r, g, b, a] = *dst;
            let d = [
                srgb8_decode(r),
                srgb8_decode(g),
                srgb8_decode(b),
                a as f32 / 255.0,
            ];
            blend(mode, src, d)
        }
    };
    *dst = [
        encode_srgb8(out[0]),
        encode_srgb8(out[1]),
        encode_srgb8(out[2]),
        encode_unorm8(out[3]),
    ];
}

/// Blends `src` over a linear float pixel (no clamping, as for a float
/// attachment).
#[inline(always)]
pub(crate) fn merge_linear(mode: Blend, src: Color<LinearRgba>, dst: &mut [f32; 4]) {
    *dst = blend(mode, src.to_array(), *dst);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn threshold_encoding_matches_the_exact_encoder() {
        // Every code's decoded value, the midpoints and a dense sweep.
        for c in 0..=255u8 {
            assert_eq!(encode_srgb8(srgb8_decode(c)), c);
        }
        let mut mismatches = 0;
        for i in 0..=200_000u32 {
            let v = i as f32 / 200_000.0;
            if encode_srgb8(v) != typed_math::srgb8_encode(v) {
                mismatches += 1;
                // Only where v sits within float rounding of a midpoint.
                let k = encode_srgb8(v).max(typed_math::srgb8_encode(v)) as usize - 1;
                assert!(
                    (THRESHOLDS[k] - v).abs() <= 2.0 * f32::EPSILON * v,
                    "at {v}"
                );
            }
        }
        assert!(mismatches <= 2, "{mismatches} mismatches");
        assert_eq!(encode_srgb8(f32::NAN), 0);
        assert_eq!(encode_srgb8(-1.0), 0);
        assert_eq!(encode_srgb8(7.0), 255);
    }

    #[test]
    fn blending_in_linear_light() {
        let mut px = [0u8, 0, 0, 255];
        // Half-transparent white over black: half the light, not code 128.
        merge_srgb8(
            Blend::AlphaOver,
            Color::<LinearRgba>::new(1.0, 1.0, 1.0, 0.5),
            &mut px,
        );
        assert_eq!(px, [188, 188, 188, 255]);
        let mut f = [0.25f32, 0.0, 0.0, 1.0];
        merge_linear(
            Blend::Additive,
            Color::<LinearRgba>::new(0.5, 0.5, 0.0, 0.5),
            &mut f,
        );
        assert_eq!(f, [0.5, 0.25, 0.0, 1.5]);
        merge_linear(
            Blend::Replace,
            Color::<LinearRgba>::new(0.1, 0.2, 0.3, 0.4),
            &mut f,
        );
        assert_eq!(f, [0.1, 0.2, 0.3, 0.4]);
    }
}
