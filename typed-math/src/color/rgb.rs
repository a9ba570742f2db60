//! Constructors, channels and conversions of the RGB spaces.

use super::transfer::{
    saturate, srgb_decode, srgb_encode, srgb8_decode, srgb8_encode, unorm8, unorm8_to_f32,
};
use super::{Color, Hsl, LinearRgb, LinearRgba, PremultipliedRgba, Srgb, Srgb8, Srgba, Srgba8};
use crate::Angle;

/// What every `f32` RGB(A) space has: glam and array escape hatches,
/// finiteness, approximate equality, clamping.
macro_rules! float_rgb_common {
    ($space:ident, $glam:ty, $n:literal) => {
        impl Color<$space> {
            /// Wraps a plain glam vector, asserting that it is in this space.
            #[inline(always)]
            pub const fn from_glam(v: $glam) -> Self {
                Self::from_storage(v)
            }
            /// The underlying glam vector, space forgotten.
            #[inline(always)]
            pub const fn to_glam(self) -> $glam {
                self.0
            }
            /// A colour from its channels, in order.
            #[inline(always)]
            pub const fn from_array(a: [f32; $n]) -> Self {
                Self::from_glam(<$glam>::from_array(a))
            }
            /// The channels, in order.
            #[inline(always)]
            pub const fn to_array(self) -> [f32; $n] {
                self.0.to_array()
            }
            /// The red channel.
            #[inline(always)]
            pub const fn r(self) -> f32 {
                self.to_array()[0]
            }
            /// The green channel.
            #[inline(always)]
            pub const fn g(self) -> f32 {
                self.to_array()[1]
            }
            /// The blue channel.
            #[inline(always)]
            pub const fn b(self) -> f32 {
                self.to_array()[2]
            }
            /// True if no channel is NaN or infinite.
            #[inline]
            pub fn is_finite(self) -> bool {
                self.0.is_finite()
            }
            /// True if every channel differs from `other`'s by at most
            /// `max_abs_diff`.
            #[inline]
            pub fn abs_diff_eq(self, other: Self, max_abs_diff: f32) -> bool {
                self.0.abs_diff_eq(other.0, max_abs_diff)
            }
            /// Each channel clamped between the matching channels of `min`
            /// and `max` (which must satisfy `min <= max`).
            #[inline]
            pub fn clamp(self, min: Self, max: Self) -> Self {
                Self::from_glam(self.0.clamp(min.0, max.0))
            }
        }
    };
}

/// `saturate` for straight-alpha and alpha-less spaces: every channel in
/// [0, 1].
macro_rules! float_rgb_saturate {
    ($space:ident, $n:literal) => {
        impl Color<$space> {
            /// Every channel clamped to [0, 1]; NaN channels become 0.
            #[inline]
            pub fn saturate(self) -> Self {
                Self::from_array(self.to_array().map(saturate))
            }
        }
    };
}

/// The alpha channel and its replacement, for `f32` spaces with alpha.
macro_rules! float_alpha {
    ($space:ident) => {
        impl Color<$space> {
            /// The alpha channel (coverage, never gamma-encoded).
            #[inline(always)]
            pub const fn a(self) -> f32 {
                self.to_array()[3]
            }
        }
    };
}

float_rgb_common!(LinearRgb, glam::Vec3, 3);
float_rgb_common!(LinearRgba, glam::Vec4, 4);
float_rgb_common!(PremultipliedRgba, glam::Vec4, 4);
float_rgb_common!(Srgb, glam::Vec3, 3);
float_rgb_common!(Srgba, glam::Vec4, 4);
float_rgb_saturate!(LinearRgb, 3);
float_rgb_saturate!(LinearRgba, 4);
float_rgb_saturate!(Srgb, 3);
float_rgb_saturate!(Srgba, 4);
float_alpha!(LinearRgba);
float_alpha!(PremultipliedRgba);
float_alpha!(Srgba);

/// Channels of an 8-bit space.
macro_rules! u8_common {
    ($space:ident, $n:literal) => {
        impl Color<$space> {
            /// A colour from its 8-bit codes, in order.
            #[inline(always)]
            pub const fn from_array(a: [u8; $n]) -> Self {
                Self::from_storage(a)
            }
            /// The 8-bit codes, in order.
            #[inline(always)]
            pub const fn to_array(self) -> [u8; $n] {
                self.0
            }
            /// The red code.
            #[inline(always)]
            pub const fn r(self) -> u8 {
                self.0[0]
            }
            /// The green code.
            #[inline(always)]
            pub const fn g(self) -> u8 {
                self.0[1]
            }
            /// The blue code.
            #[inline(always)]
            pub const fn b(self) -> u8 {
                self.0[2]
            }
        }
    };
}
u8_common!(Srgb8, 3);
u8_common!(Srgba8, 4);

/// Linear-light luminance of RGB channels (Rec. 709 / sRGB primaries).
#[inline(always)]
fn luminance(r: f32, g: f32, b: f32) -> f32 {
    0.2126 * r + 0.7152 * g + 0.0722 * b
}

impl Color<LinearRgb> {
    /// A linear-light colour from its channels.
    #[inline(always)]
    pub const fn new(r: f32, g: f32, b: f32) -> Self {
        Self::from_glam(glam::Vec3::new(r, g, b))
    }
    /// A grey of linear intensity `v` in every channel.
    #[inline(always)]
    pub const fn splat(v: f32) -> Self {
        Self::new(v, v, v)
    }
    /// Relative luminance `Y` (Rec. 709 weights 0.2126, 0.7152, 0.0722).
    ///
    /// ```
    /// use typed_math::{Color, LinearRgb};
    /// assert!((Color::<LinearRgb>::WHITE.luminance() - 1.0).abs() < 1e-6);
    /// assert_eq!(Color::<LinearRgb>::new(0.0, 1.0, 0.0).luminance(), 0.7152);
    /// ```
    #[inline]
    pub fn luminance(self) -> f32 {
        luminance(self.r(), self.g(), self.b())
    }
    /// sRGB-encodes every channel ([`srgb_encode`](crate::srgb_encode)).
    #[inline]
    pub fn to_srgb(self) -> Color<Srgb> {
        Color::<Srgb>::from_array(self.to_array().map(srgb_encode))
    }
    /// Encodes to 8-bit sRGB ([`srgb8_encode`](crate::srgb8_encode):
    /// clamped to [0, 1], NaN to 0, rounded to nearest).
    #[inline]
    pub fn to_srgb8(self) -> Color<Srgb8> {
        Color::<Srgb8>::from_array(self.to_array().map(srgb8_encode))
    }
    /// The HSL coordinates of the sRGB encoding of this colour.
    #[inline]
    pub fn to_hsl(self) -> Color<Hsl> {
        self.to_srgb().to_hsl()
    }
    /// Adds a straight alpha channel.
    #[inline(always)]
    pub const fn with_alpha(self, a: f32) -> Color<LinearRgba> {
        Color::<LinearRgba>::new(self.r(), self.g(), self.b(), a)
    }
}

impl Color<LinearRgba> {
    /// A linear-light colour from its channels and straight alpha.
    #[inline(always)]
    pub const fn new(r: f32, g: f32, b: f32, a: f32) -> Self {
        Self::from_glam(glam::Vec4::new(r, g, b, a))
    }
    /// Relative luminance `Y` of the colour channels (alpha ignored).
    #[inline]
    pub fn luminance(self) -> f32 {
        luminance(self.r(), self.g(), self.b())
    }
    /// The same colour with alpha replaced by `a`.
    #[inline(always)]
    pub const fn with_alpha(self, a: f32) -> Self {
        Self::new(self.r(), self.g(), self.b(), a)
    }
    /// The colour channels, alpha dropped.
    #[inline(always)]
    pub const fn without_alpha(self) -> Color<LinearRgb> {
        Color::<LinearRgb>::new(self.r(), self.g(), self.b())
    }
    /// Multiplies the colour channels by alpha: `(r·a, g·a, b·a, a)`.
    ///
    /// ```
    /// use typed_math::{Color, LinearRgba, PremultipliedRgba};
    /// let c = Color::<LinearRgba>::new(1.0, 0.5, 0.0, 0.5);
    /// assert_eq!(c.premultiply(), Color::<PremultipliedRgba>::new(0.5, 0.25, 0.0, 0.5));
    /// assert_eq!(c.premultiply().unpremultiply(), Some(c));
    /// ```
    #[inline]
    pub fn premultiply(self) -> Color<PremultipliedRgba> {
        let a = self.a();
        Color::<PremultipliedRgba>::from_glam(self.0 * glam::Vec4::new(a, a, a, 1.0))
    }
    /// sRGB-encodes the colour channels; alpha is kept as is.
    #[inline]
    pub fn to_srgb(self) -> Color<Srgba> {
        self.without_alpha().to_srgb().with_alpha(self.a())
    }
    /// Encodes to 8-bit sRGB with 8-bit linear alpha (all channels clamped
    /// to [0, 1], NaN to 0, rounded to nearest).
    #[inline]
    pub fn to_srgb8(self) -> Color<Srgba8> {
        self.without_alpha().to_srgb8().with_alpha(unorm8(self.a()))
    }
}

impl Color<PremultipliedRgba> {
    /// A premultiplied colour from channels that are already multiplied by
    /// `a`.
    #[inline(always)]
    pub const fn new(r: f32, g: f32, b: f32, a: f32) -> Self {
        Self::from_glam(glam::Vec4::new(r, g, b, a))
    }
    /// Divides the colour channels by alpha, recovering the straight-alpha
    /// colour.
    ///
    /// Returns `None` when alpha is not positive (zero, negative or NaN):
    /// a fully transparent pixel has no colour to recover; also when a
    /// channel is not finite or overflows in the division (an out-of-gamut
    /// colour over a subnormal alpha). Any in-gamut colour (`r, g, b ≤ a`)
    /// with positive alpha, however small, unpremultiplies:
    ///
    /// ```
    /// use typed_math::{Color, LinearRgba, PremultipliedRgba};
    /// let faint = Color::<PremultipliedRgba>::new(0.0, 1e-45, 0.0, 1e-45);
    /// assert_eq!(faint.unpremultiply(), Some(Color::<LinearRgba>::new(0.0, 1.0, 0.0, 1e-45)));
    /// ```
    ///
    /// Use
    /// [`unpremultiply_or_transparent`](Self::unpremultiply_or_transparent)
    /// to map the refused cases to [`TRANSPARENT`](Color::TRANSPARENT)
    /// instead.
    #[inline]
    pub fn unpremultiply(self) -> Option<Color<LinearRgba>> {
        let a = self.a();
        let positive = a > 0.0;
        if !positive {
            return None;
        }
        // Divide rather than multiply by `1 / a`: the reciprocal of a tiny
        // alpha overflows, and `0 · ∞` is NaN.
        let c = self.0 / glam::Vec4::new(a, a, a, 1.0);
        c.is_finite().then(|| Color::<LinearRgba>::from_glam(c))
    }
    /// As [`unpremultiply`](Self::unpremultiply), but a colour it refuses
    /// (alpha not positive, or a channel that overflows) becomes transparent
    /// black `(0, 0, 0, 0)`.
    ///
    /// ```
    /// use typed_math::{Color, LinearRgba, PremultipliedRgba};
    /// let clear = Color::<PremultipliedRgba>::TRANSPARENT;
    /// assert_eq!(clear.unpremultiply(), None);
    /// assert_eq!(clear.unpremultiply_or_transparent(), Color::<LinearRgba>::TRANSPARENT);
    /// ```
    #[inline]
    pub fn unpremultiply_or_transparent(self) -> Color<LinearRgba> {
        self.unpremultiply()
            .unwrap_or(Color::<LinearRgba>::TRANSPARENT)
    }
    /// Porter–Duff "source over destination": `self + dst·(1 − self.a)`.
    ///
    /// ```
    /// use typed_math::{Color, LinearRgba};
    /// let red = Color::<LinearRgba>::new(1.0, 0.0, 0.0, 0.5).premultiply();
    /// let blue = Color::<LinearRgba>::new(0.0, 0.0, 1.0, 1.0).premultiply();
    /// let out = red.over(blue).unpremultiply().unwrap();
    /// assert_eq!(out, Color::<LinearRgba>::new(0.5, 0.0, 0.5, 1.0));
    /// ```
    #[inline]
    pub fn over(self, dst: Self) -> Self {
        self + dst * (1.0 - self.a())
    }
    /// Clamps alpha to [0, 1] and then each colour channel to [0, alpha],
    /// the valid range of a premultiplied colour; NaN channels become 0.
    #[inline]
    pub fn saturate(self) -> Self {
        let a = saturate(self.a());
        let c = |x: f32| if x >= 0.0 { x.min(a) } else { 0.0 };
        Self::new(c(self.r()), c(self.g()), c(self.b()), a)
    }
}

impl Color<Srgb> {
    /// An sRGB-encoded colour from its encoded channels (nominally in
    /// [0, 1]).
    #[inline(always)]
    pub const fn new(r: f32, g: f32, b: f32) -> Self {
        Self::from_glam(glam::Vec3::new(r, g, b))
    }
    /// Decodes every channel to linear light
    /// ([`srgb_decode`](crate::srgb_decode)).
    ///
    /// ```
    /// use typed_math::{Color, Srgb};
    /// let mid = Color::<Srgb>::new(0.5, 0.5, 0.5).to_linear();
    /// assert!((mid.r() - 0.214041).abs() < 1e-6);
    /// ```
    #[inline]
    pub fn to_linear(self) -> Color<LinearRgb> {
        Color::<LinearRgb>::from_array(self.to_array().map(srgb_decode))
    }
    /// Quantises to 8 bits per channel (clamped to [0, 1], NaN to 0, rounded
    /// to nearest).
    #[inline]
    pub fn to_srgb8(self) -> Color<Srgb8> {
        Color::<Srgb8>::from_array(self.to_array().map(unorm8))
    }
    /// Adds a straight alpha channel (linear coverage, not encoded).
    #[inline(always)]
    pub const fn with_alpha(self, a: f32) -> Color<Srgba> {
        Color::<Srgba>::new(self.r(), self.g(), self.b(), a)
    }
}

impl Color<Srgba> {
    /// An sRGB-encoded colour from its encoded channels and straight
    /// (linear) alpha.
    #[inline(always)]
    pub const fn new(r: f32, g: f32, b: f32, a: f32) -> Self {
        Self::from_glam(glam::Vec4::new(r, g, b, a))
    }
    /// The same colour with alpha replaced by `a`.
    #[inline(always)]
    pub const fn with_alpha(self, a: f32) -> Self {
        Self::new(self.r(), self.g(), self.b(), a)
    }
    /// The colour channels, alpha dropped.
    #[inline(always)]
    pub const fn without_alpha(self) -> Color<Srgb> {
        Color::<Srgb>::new(self.r(), self.g(), self.b())
    }
    /// Decodes the colour channels to linear light; alpha is kept as is.
    #[inline]
    pub fn to_linear(self) -> Color<LinearRgba> {
        self.without_alpha().to_linear().with_alpha(self.a())
    }
    /// Quantises to 8 bits per channel, alpha included (clamped to [0, 1],
    /// NaN to 0, rounded to nearest).
    #[inline]
    pub fn to_srgb8(self) -> Color<Srgba8> {
        Color::<Srgba8>::from_array(self.to_array().map(unorm8))
    }
}

impl Color<Srgb8> {
    /// A colour from its 8-bit sRGB codes.
    #[inline(always)]
    pub const fn new(r: u8, g: u8, b: u8) -> Self {
        Self::from_storage([r, g, b])
    }
    /// A colour from a `0xRRGGBB` literal (the top byte is ignored).
    ///
    /// ```
    /// use typed_math::{Color, Srgb8};
    /// assert_eq!(Color::<Srgb8>::from_hex(0xff8000), Color::<Srgb8>::new(255, 128, 0));
    /// assert_eq!(Color::<Srgb8>::new(255, 128, 0).to_hex(), 0xff8000);
    /// ```
    #[inline(always)]
    pub const fn from_hex(rgb: u32) -> Self {
        let [_, r, g, b] = rgb.to_be_bytes();
        Self::new(r, g, b)
    }
    /// The colour as a `0xRRGGBB` value.
    #[inline(always)]
    pub const fn to_hex(self) -> u32 {
        u32::from_be_bytes([0, self.0[0], self.0[1], self.0[2]])
    }
    /// Decodes to linear light, exactly (a compile-time table, see
    /// [`srgb8_decode`](crate::srgb8_decode)).
    ///
    /// `c.to_linear().to_srgb8() == c` for every colour `c`.
    #[inline]
    pub fn to_linear(self) -> Color<LinearRgb> {
        Color::<LinearRgb>::from_array(self.0.map(srgb8_decode))
    }
    /// The encoded values as `f32` in [0, 1] (`code / 255`), still
    /// sRGB-encoded.
    #[inline]
    pub fn to_srgb(self) -> Color<Srgb> {
        Color::<Srgb>::from_array(self.0.map(unorm8_to_f32))
    }
    /// The HSL coordinates of this colour.
    #[inline]
    pub fn to_hsl(self) -> Color<Hsl> {
        self.to_srgb().to_hsl()
    }
    /// Adds an 8-bit alpha channel.
    #[inline(always)]
    pub const fn with_alpha(self, a: u8) -> Color<Srgba8> {
        Color::<Srgba8>::new(self.0[0], self.0[1], self.0[2], a)
    }
}

impl Color<Srgba8> {
    /// A colour from its 8-bit sRGB codes and 8-bit linear alpha.
    #[inline(always)]
    pub const fn new(r: u8, g: u8, b: u8, a: u8) -> Self {
        Self::from_storage([r, g, b, a])
    }
    /// A colour from a `0xRRGGBBAA` literal.
    ///
    /// ```
    /// use typed_math::{Color, Srgba8};
    /// assert_eq!(Color::<Srgba8>::from_hex(0xff800040), Color::<Srgba8>::new(255, 128, 0, 64));
    /// assert_eq!(Color::<Srgba8>::new(255, 128, 0, 64).to_hex(), 0xff800040);
    /// ```
    #[inline(always)]
    pub const fn from_hex(rgba: u32) -> Self {
        Self::from_storage(rgba.to_be_bytes())
    }
    /// The colour as a `0xRRGGBBAA` value.
    #[inline(always)]
    pub const fn to_hex(self) -> u32 {
        u32::from_be_bytes(self.0)
    }
    /// The alpha code (linear: coverage is `a / 255`).
    #[inline(always)]
    pub const fn a(self) -> u8 {
        self.0[3]
    }
    /// The same colour with alpha replaced by `a`.
    #[inline(always)]
    pub const fn with_alpha(self, a: u8) -> Self {
        Self::new(self.0[0], self.0[1], self.0[2], a)
    }
    /// The colour codes, alpha dropped.
    #[inline(always)]
    pub const fn without_alpha(self) -> Color<Srgb8> {
        Color::<Srgb8>::new(self.0[0], self.0[1], self.0[2])
    }
    /// Decodes the colour channels to linear light (exactly, by table) and
    /// alpha to `a / 255`.
    ///
    /// `c.to_linear().to_srgb8() == c` for every colour `c`.
    #[inline]
    pub fn to_linear(self) -> Color<LinearRgba> {
        self.without_alpha()
            .to_linear()
            .with_alpha(unorm8_to_f32(self.a()))
    }
    /// The codes as `f32` in [0, 1] (`code / 255`), colour still
    /// sRGB-encoded.
    #[inline]
    pub fn to_srgb(self) -> Color<Srgba> {
        Color::<Srgba>::from_array(self.0.map(unorm8_to_f32))
    }
    /// Decodes to linear light and premultiplies: the usual first step when
    /// sampling an RGBA8 sRGB texture for filtering or compositing.
    #[inline]
    pub fn premultiply(self) -> Color<PremultipliedRgba> {
        self.to_linear().premultiply()
    }
}

/// A linear-light RGB colour: `Color::<LinearRgb>::new(r, g, b)`.
#[inline(always)]
pub const fn linear_rgb(r: f32, g: f32, b: f32) -> Color<LinearRgb> {
    Color::<LinearRgb>::new(r, g, b)
}
/// A linear-light RGB colour with straight alpha:
/// `Color::<LinearRgba>::new(r, g, b, a)`.
#[inline(always)]
pub const fn linear_rgba(r: f32, g: f32, b: f32, a: f32) -> Color<LinearRgba> {
    Color::<LinearRgba>::new(r, g, b, a)
}
/// An sRGB-encoded colour with `f32` channels: `Color::<Srgb>::new(r, g, b)`.
#[inline(always)]
pub const fn srgb(r: f32, g: f32, b: f32) -> Color<Srgb> {
    Color::<Srgb>::new(r, g, b)
}
/// An sRGB-encoded colour with `f32` channels and straight alpha:
/// `Color::<Srgba>::new(r, g, b, a)`.
#[inline(always)]
pub const fn srgba(r: f32, g: f32, b: f32, a: f32) -> Color<Srgba> {
    Color::<Srgba>::new(r, g, b, a)
}
/// An 8-bit sRGB colour: `Color::<Srgb8>::new(r, g, b)`.
///
/// ```
/// use typed_math::{srgb8, linear_rgb};
/// let orange = srgb8(255, 128, 0).to_linear();
/// assert!(orange.abs_diff_eq(linear_rgb(1.0, 0.2158605, 0.0), 1e-6));
/// ```
#[inline(always)]
pub const fn srgb8(r: u8, g: u8, b: u8) -> Color<Srgb8> {
    Color::<Srgb8>::new(r, g, b)
}
/// An 8-bit sRGB colour with 8-bit alpha: `Color::<Srgba8>::new(r, g, b, a)`.
#[inline(always)]
pub const fn srgba8(r: u8, g: u8, b: u8, a: u8) -> Color<Srgba8> {
    Color::<Srgba8>::new(r, g, b, a)
}
/// An HSL colour (over sRGB-encoded values): `Color::<Hsl>::new(hue, s, l)`.
///
/// ```
/// use typed_math::{degs, hsl, srgb8};
/// assert_eq!(hsl(degs(120.0), 1.0, 0.25).to_srgb8(), srgb8(0, 128, 0));
/// ```
#[inline(always)]
pub const fn hsl(hue: Angle, saturation: f32, lightness: f32) -> Color<Hsl> {
    Color::<Hsl>::new(hue, saturation, lightness)
}
