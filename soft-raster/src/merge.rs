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

/// Bits of an f32 dropped to index [`START`]: 128 buckets per octave.
const START_SHIFT: u32 = 16;
/// One bucket past that of 1.0: every value ≥ 1 encodes to 255.
const START_LEN: usize = (1.0f32.to_bits() >> START_SHIFT) as usize + 1;
/// [`START`]'s length, padded with code 255 to a power of two: the bucket
/// of a value in `[0, 1]` then indexes it through a mask, with no bounds
/// test.
const START_PADDED: usize = START_LEN.next_power_of_two();

/// `START[b]` is the code of the smallest non-negative f32 whose bits
/// shifted right by [`START_SHIFT`] are `b` (the number of thresholds at or
/// below it). Codes are monotonic in the bits of non-negative floats, so
/// the code of any value in bucket `b` is `START[b]` or `START[b] + 1`:
/// buckets are narrower than the spacing of the thresholds (checked when
/// the table is built).
static START: LazyLock<Box<[u8; START_PADDED]>> = LazyLock::new(|| {
    let count = |v: f32| THRESHOLDS.partition_point(|&t| t <= v);
    let mut start = Box::new([255u8; START_PADDED]);
    for (b, s) in start.iter_mut().enumerate().take(START_LEN) {
        let lowest = f32::from_bits((b as u32) << START_SHIFT);
        let highest = f32::from_bits((((b as u32) + 1) << START_SHIFT) - 1);
        assert!(count(highest) <= count(lowest) + 1, "bucket {b}");
        *s = count(lowest) as u8;
    }
    start
});

/// The thresholds followed by +∞, so that a code of 255 can be looked up.
static PADDED: LazyLock<[f32; 256]> =
    LazyLock::new(|| core::array::from_fn(|k| THRESHOLDS.get(k).copied().unwrap_or(f32::INFINITY)));

/// The two tables, fetched once (each [`LazyLock`] access is an atomic
/// load).
#[derive(Clone, Copy)]
pub(crate) struct Srgb8Encoder {
    thresholds: &'static [f32; 256],
    start: &'static [u8; START_PADDED],
}

impl Srgb8Encoder {
    #[inline]
    pub(crate) fn get() -> Self {
        Self {
            thresholds: &PADDED,
            start: &START,
        }
    }

    /// [`encode_srgb8`]: a table lookup on the float's bits, then one
    /// branch-free step past the next threshold if the value reaches it:
    /// the same count of thresholds `≤ linear` as the binary search, so the
    /// same code.
    #[inline(always)]
    pub(crate) fn encode(self, linear: f32) -> u8 {
        if linear.is_nan() || linear <= 0.0 {
            return 0;
        }
        self.encode_non_negative(linear)
    }

    /// [`encode`](Self::encode) of `+0` or a positive value (not NaN, not
    /// `−0`): the same code without the range tests.
    #[inline(always)]
    fn encode_non_negative(self, linear: f32) -> u8 {
        // Every value ≥ 1 is in the last bucket (that of 1.0), whose code
        // is 255 with +∞ after it.
        let bucket = ((linear.to_bits() >> START_SHIFT) as usize).min(START_LEN - 1);
        let code = self.start[bucket];
        code.saturating_add(u8::from(self.thresholds[code as usize] <= linear))
    }

    /// [`encode`](Self::encode) of a value in `[+0, 1]`: the same code,
    /// with neither a clamp of the bucket (it is at most that of 1.0) nor
    /// a saturating step (code 255's threshold is +∞, never reached).
    #[inline(always)]
    fn encode_unit(self, linear: f32) -> u8 {
        let bucket = (linear.to_bits() >> START_SHIFT) as usize & (START_PADDED - 1);
        let code = self.start[bucket];
        code.wrapping_add(u8::from(self.thresholds[code as usize] <= linear))
    }
}

/// Linear value → 8-bit sRGB code, rounded to nearest; clamps, NaN → 0.
#[inline]
pub fn encode_srgb8(linear: f32) -> u8 {
    Srgb8Encoder::get().encode(linear)
}

/// The reference encoder: a binary search over the thresholds.
#[cfg(test)]
fn encode_srgb8_search(linear: f32) -> u8 {
    if linear.is_nan() || linear <= 0.0 {
        return 0;
    }
    THRESHOLDS.partition_point(|&t| t <= linear) as u8
}

/// Linear alpha → 8-bit unorm, rounded to nearest; clamps, NaN → 0.
#[inline(always)]
pub(crate) fn encode_unorm8(a: f32) -> u8 {
    if a.is_nan() {
        return 0;
    }
    unorm8_of_unit(a.clamp(0.0, 1.0))
}

/// [`encode_unorm8`] of a value already in `[0, 1]`.
#[inline(always)]
fn unorm8_of_unit(a: f32) -> u8 {
    (a * 255.0 + 0.5) as u8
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

/// The stored code of `src` replacing an sRGB RGBA8 pixel (the common
/// case of [`merge_srgb8`]; one code for all the samples a multisampled
/// fragment writes). Branch-free: clamp in SIMD lanes (`max` with 0 first
/// maps NaN to +0, and −0 to +0, whose codes are those of the scalar
/// clamp of the other modes), then table lookups.
#[inline(always)]
pub(crate) fn replace_srgb8(enc: Srgb8Encoder, src: Color<LinearRgba>) -> [u8; 4] {
    let c = glam::Vec4::from_array(src.to_array())
        .max(glam::Vec4::ZERO)
        .min(glam::Vec4::ONE);
    [
        enc.encode_unit(c.x),
        enc.encode_unit(c.y),
        enc.encode_unit(c.z),
        unorm8_of_unit(c.w),
    ]
}

/// Blends `src` over an sRGB RGBA8 pixel. As for a UNORM attachment, the
/// source is clamped to [0, 1] before blending.
#[inline(always)]
pub(crate) fn merge_srgb8(
    enc: Srgb8Encoder,
    mode: Blend,
    src: Color<LinearRgba>,
    dst: &mut [u8; 4],
) {
    if mode == Blend::Replace {
        *dst = replace_srgb8(enc, src);
        return;
    }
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
        enc.encode(out[0]),
        enc.encode(out[1]),
        enc.encode(out[2]),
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
    fn table_encoding_matches_the_binary_search_exactly() {
        // Every float in [0, 1] with its low 8 bits at a few values, every
        // threshold and its neighbours, and values above 1.
        let enc = Srgb8Encoder::get();
        let check = |v: f32| {
            let want = encode_srgb8_search(v);
            assert_eq!(encode_srgb8(v), want, "at {v:e}");
            if (0.0..=1.0).contains(&v) && v.is_sign_positive() {
                assert_eq!(enc.encode_unit(v), want, "unit at {v:e}");
            }
        };
        for hi in 0..=(1.0f32.to_bits() >> 8) {
            for lo in [0, 1, 0x7f, 0x80, 0xfe, 0xff] {
                check(f32::from_bits(hi << 8 | lo));
            }
        }
        for &t in THRESHOLDS.iter() {
            check(t);
            check(f32::from_bits(t.to_bits() - 1));
            check(f32::from_bits(t.to_bits() + 1));
        }
        for v in [
            1.0,
            1.0000001,
            2.0,
            1e30,
            f32::INFINITY,
            f32::MAX,
            -0.0,
            -1e-30,
        ] {
            check(v);
        }
    }

    #[test]
    fn replacing_gives_the_codes_of_the_clamped_encoders() {
        let enc = Srgb8Encoder::get();
        let values = [
            f32::NAN,
            -f32::NAN,
            f32::NEG_INFINITY,
            -1.0,
            -0.0,
            0.0,
            1e-40,
            THRESHOLDS[0],
            THRESHOLDS[127],
            0.5,
            THRESHOLDS[254],
            0.999_999_9,
            1.0,
            1.000_000_1,
            3.0,
            f32::INFINITY,
        ];
        for &v in &values {
            for &a in &values {
                let mut px = [9u8; 4];
                merge_srgb8(
                    enc,
                    Blend::Replace,
                    Color::<LinearRgba>::new(v, v, v, a),
                    &mut px,
                );
                let code = encode_srgb8(v);
                assert_eq!(
                    px,
                    [code, code, code, encode_unorm8(a)],
                    "at {v:e}, alpha {a:e}"
                );
            }
        }
    }

    #[test]
    fn blending_in_linear_light() {
        let mut px = [0u8, 0, 0, 255];
        // Half-transparent white over black: half the light, not code 128.
        merge_srgb8(
            Srgb8Encoder::get(),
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
