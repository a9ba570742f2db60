//! The sRGB transfer functions (IEC 61966-2-1) and 8-bit quantisation.

use crate::math;

/// Encodes a linear-light value with the exact piecewise sRGB transfer
/// function (IEC 61966-2-1): `12.92·x` up to `x = 0.0031308`, then
/// `1.055·x^(1/2.4) − 0.055`.
///
/// Defined for every input: values below the threshold (negatives included)
/// stay on the linear segment, values above 1 continue the power curve, NaN
/// stays NaN.
///
/// ```
/// use typed_math::srgb_encode;
/// assert_eq!(srgb_encode(0.0), 0.0);
/// assert!((srgb_encode(1.0) - 1.0).abs() < 1e-6);
/// assert!((srgb_encode(0.214041) - 0.5).abs() < 1e-6);
/// ```
#[inline]
pub fn srgb_encode(linear: f32) -> f32 {
    if linear <= 0.003_130_8 {
        linear * 12.92
    } else {
        1.055 * math::powf(linear, 1.0 / 2.4) - 0.055
    }
}

/// Decodes an sRGB-encoded value to linear light with the exact piecewise
/// sRGB transfer function (IEC 61966-2-1): `c / 12.92` up to `c = 0.04045`,
/// then `((c + 0.055) / 1.055)^2.4`.
///
/// The inverse of [`srgb_encode`]; defined for every input in the same way.
///
/// ```
/// use typed_math::srgb_decode;
/// assert_eq!(srgb_decode(0.0), 0.0);
/// assert!((srgb_decode(0.5) - 0.214041).abs() < 1e-6);
/// assert!((srgb_decode(0.04045) - 0.04045 / 12.92).abs() < 1e-9);
/// ```
#[inline]
pub fn srgb_decode(encoded: f32) -> f32 {
    if encoded <= 0.040_45 {
        encoded / 12.92
    } else {
        math::powf((encoded + 0.055) / 1.055, 2.4)
    }
}

/// Decodes an 8-bit sRGB value to linear light, exactly: a lookup in a
/// 256-entry table computed at compile time in `f64` and rounded to `f32`.
///
/// ```
/// use typed_math::srgb8_decode;
/// assert_eq!(srgb8_decode(0), 0.0);
/// assert_eq!(srgb8_decode(255), 1.0);
/// assert!((srgb8_decode(128) - 0.2158605).abs() < 1e-7);
/// ```
#[inline(always)]
pub const fn srgb8_decode(encoded: u8) -> f32 {
    SRGB8_TO_LINEAR[encoded as usize]
}

/// Encodes a linear-light value to 8-bit sRGB, rounding to the nearest code.
/// Inputs are clamped to [0, 1] first; NaN gives 0.
///
/// `srgb8_encode(srgb8_decode(c)) == c` for every `c`.
///
/// ```
/// use typed_math::{srgb8_decode, srgb8_encode};
/// assert_eq!(srgb8_encode(0.2158605), 128);
/// assert_eq!(srgb8_encode(2.0), 255);
/// assert_eq!(srgb8_encode(f32::NAN), 0);
/// assert!((0..=255).all(|c| srgb8_encode(srgb8_decode(c)) == c));
/// ```
#[inline]
pub fn srgb8_encode(linear: f32) -> u8 {
    unorm8(srgb_encode(saturate(linear)))
}

/// `x` clamped to [0, 1], NaN to 0.
#[inline(always)]
pub(crate) fn saturate(x: f32) -> f32 {
    if x >= 0.0 {
        if x <= 1.0 { x } else { 1.0 }
    } else {
        0.0
    }
}

/// Quantises a [0, 1] value to 8 bits, rounding to nearest (clamped; NaN
/// gives 0).
#[inline(always)]
pub(crate) fn unorm8(x: f32) -> u8 {
    // In [0.5, 255.5]: the truncating cast rounds half up, which is
    // round-to-nearest for non-negative values.
    (saturate(x) * 255.0 + 0.5) as u8
}

/// The value of an 8-bit unorm code.
#[inline(always)]
pub(crate) const fn unorm8_to_f32(c: u8) -> f32 {
    c as f32 / 255.0
}

/// `x^(1/5)` for `x` in (0, 1], by Newton's method from above (monotone and
/// quadratically convergent), in `const` context.
const fn fifth_root(x: f64) -> f64 {
    let mut y = 1.0f64;
    let mut i = 0;
    while i < 100 {
        let y2 = y * y;
        let next = (4.0 * y + x / (y2 * y2)) / 5.0;
        if next >= y {
            break;
        }
        y = next;
        i += 1;
    }
    y
}

/// [`srgb_decode`] in `f64`, in `const` context, for codes in [0, 1].
const fn srgb_decode_f64(c: f64) -> f64 {
    if c <= 0.040_45 {
        c / 12.92
    } else {
        // x^2.4 = x^2 · (x^2)^(1/5)
        let x = (c + 0.055) / 1.055;
        let x2 = x * x;
        x2 * fifth_root(x2)
    }
}

/// Linear value of each 8-bit sRGB code.
const SRGB8_TO_LINEAR: [f32; 256] = {
    let mut table = [0.0f32; 256];
    let mut i = 0;
    while i < 256 {
        table[i] = srgb_decode_f64(i as f64 / 255.0) as f32;
        i += 1;
    }
    table
};
