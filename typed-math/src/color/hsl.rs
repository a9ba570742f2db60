//! HSL over sRGB-encoded RGB (CSS Color 4 formulas).

use super::{Color, Hsl, LinearRgb, Srgb, Srgb8};
use crate::{Angle, turns};

impl Color<Hsl> {
    /// An HSL colour: `hue` (any angle; 0° red, 120° green, 240° blue),
    /// `saturation` and `lightness` nominally in [0, 1], over sRGB-encoded
    /// values.
    #[inline(always)]
    pub const fn new(hue: Angle, saturation: f32, lightness: f32) -> Self {
        Self::from_storage(glam::Vec3::new(hue.as_rads(), saturation, lightness))
    }
    /// The hue, as given to [`new`](Self::new) (in [0°, 360°) when produced
    /// by `to_hsl`).
    #[inline(always)]
    pub const fn hue(self) -> Angle {
        Angle::rads(self.0.x)
    }
    /// The saturation.
    #[inline(always)]
    pub const fn saturation(self) -> f32 {
        self.0.y
    }
    /// The lightness.
    #[inline(always)]
    pub const fn lightness(self) -> f32 {
        self.0.z
    }
    /// True if no coordinate is NaN or infinite.
    #[inline]
    pub fn is_finite(self) -> bool {
        self.0.is_finite()
    }
    /// The sRGB-encoded colour with these coordinates (CSS Color 4
    /// `hslToRgb`). In gamut whenever saturation and lightness are in
    /// [0, 1].
    ///
    /// ```
    /// use typed_math::{degs, Color, Hsl, Srgb};
    /// let c = Color::<Hsl>::new(degs(30.0), 1.0, 0.5).to_srgb();
    /// assert!(c.abs_diff_eq(Color::<Srgb>::new(1.0, 0.5, 0.0), 1e-6));
    /// ```
    pub fn to_srgb(self) -> Color<Srgb> {
        let h12 = self.hue().wrap_positive().as_turns() * 12.0;
        let (s, l) = (self.saturation(), self.lightness());
        let a = s * l.min(1.0 - l);
        let f = |n: f32| {
            let k = n + h12;
            let k = if k >= 12.0 { k - 12.0 } else { k };
            l - a * (k - 3.0).min(9.0 - k).clamp(-1.0, 1.0)
        };
        Color::<Srgb>::new(f(0.0), f(8.0), f(4.0))
    }
    /// The linear-light colour with these coordinates
    /// (`self.to_srgb().to_linear()`).
    #[inline]
    pub fn to_linear(self) -> Color<LinearRgb> {
        self.to_srgb().to_linear()
    }
    /// The 8-bit sRGB colour with these coordinates (rounded to nearest).
    #[inline]
    pub fn to_srgb8(self) -> Color<Srgb8> {
        self.to_srgb().to_srgb8()
    }
}

impl Color<Srgb> {
    /// The HSL coordinates of this sRGB-encoded colour (CSS Color 4
    /// `rgbToHsl`).
    ///
    /// The hue is in [0°, 360°); achromatic colours (`r == g == b`) get hue
    /// 0° and saturation 0. Out-of-gamut colours that would give a negative
    /// saturation get the opposite hue and a positive saturation instead.
    ///
    /// ```
    /// use typed_math::{Color, Srgb};
    /// let hsl = Color::<Srgb>::new(0.0, 0.5, 1.0).to_hsl();
    /// assert!((hsl.hue().as_degs() - 210.0).abs() < 1e-4);
    /// assert_eq!((hsl.saturation(), hsl.lightness()), (1.0, 0.5));
    /// ```
    pub fn to_hsl(self) -> Color<Hsl> {
        let [r, g, b] = self.to_array();
        let max = r.max(g).max(b);
        let min = r.min(g).min(b);
        let l = (max + min) * 0.5;
        let d = max - min;
        if d.is_nan() || d <= 0.0 {
            return Color::<Hsl>::new(Angle::ZERO, 0.0, l);
        }
        let mut s = if l == 0.0 || l == 1.0 {
            0.0
        } else {
            (max - l) / l.min(1.0 - l)
        };
        // Hue in sixths of a turn.
        let mut h6 = if max == r {
            (g - b) / d + if g < b { 6.0 } else { 0.0 }
        } else if max == g {
            (b - r) / d + 2.0
        } else {
            (r - g) / d + 4.0
        };
        if s < 0.0 {
            h6 += 3.0;
            s = -s;
        }
        Color::<Hsl>::new(turns(h6 / 6.0).wrap_positive(), s, l)
    }
}
