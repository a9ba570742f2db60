//! Colour-space tags and the traits that say what each space allows.

use core::fmt;

use crate::Angle;

mod sealed {
    pub trait Sealed {}
}

/// A colour space: how the numbers inside a [`Color`](crate::Color) are to be
/// read.
///
/// The set of spaces is closed (the trait is sealed) so that every space has
/// audited storage, conversions and arithmetic rules.
#[diagnostic::on_unimplemented(
    message = "`{Self}` is not a colour space",
    label = "not a colour space",
    note = "the colour spaces are `LinearRgb`, `LinearRgba`, `PremultipliedRgba`, \
            `Srgb`, `Srgba`, `Srgb8`, `Srgba8` and `Hsl`"
)]
pub trait ColorSpace: sealed::Sealed + 'static {
    /// The plain value a `Color<Self>` wraps: a glam vector for `f32`
    /// spaces, a byte array for 8-bit spaces.
    type Storage: Copy + PartialEq + bytemuck::Pod;
    /// Short name used by `Debug` output, e.g. `"LinearRgb"`.
    const NAME: &'static str;
    /// Black (opaque where the space has alpha), as this space stores it.
    #[doc(hidden)]
    const BLACK_STORAGE: Self::Storage;
    /// Reference white (opaque where the space has alpha).
    #[doc(hidden)]
    const WHITE_STORAGE: Self::Storage;
    #[doc(hidden)]
    fn fmt_channels(s: &Self::Storage, f: &mut fmt::Formatter<'_>) -> fmt::Result;
}

/// A colour space in linear light, where colours form a vector space: they
/// add, scale, multiply channel-wise and interpolate
/// ([`Linear`](crate::Linear)).
///
/// Implemented by [`LinearRgb`], [`LinearRgba`] and [`PremultipliedRgba`]
/// only. Blending encoded values does not compile:
///
/// ```compile_fail
/// use typed_math::{lerp, srgb};
/// let _ = lerp(srgb(1.0, 0.0, 0.0), srgb(0.0, 0.0, 1.0), 0.5);
/// ```
///
/// ```compile_fail
/// use typed_math::srgb8;
/// let _ = srgb8(255, 0, 0) + srgb8(0, 0, 255);
/// ```
///
/// Decode first:
///
/// ```
/// use typed_math::{lerp, srgb8};
/// let purple = lerp(srgb8(255, 0, 0).to_linear(), srgb8(0, 0, 255).to_linear(), 0.5);
/// assert_eq!(purple.to_srgb8(), srgb8(188, 0, 188));
/// ```
#[diagnostic::on_unimplemented(
    message = "`Color<{Self}>` cannot be added, scaled or blended",
    label = "sRGB-encoded colours cannot be added or blended; convert with `.to_linear()` first",
    note = "colour arithmetic and `lerp` are defined only in linear light: \
            `LinearRgb`, `LinearRgba` and `PremultipliedRgba`",
    note = "`Srgb`, `Srgba`, `Srgb8`, `Srgba8` and `Hsl` are encodings for storage and display; \
            each converts with `.to_linear()`"
)]
pub trait LinearColorSpace: ColorSpace {
    #[doc(hidden)]
    const ZERO: Self::Storage;
    #[doc(hidden)]
    fn add(a: Self::Storage, b: Self::Storage) -> Self::Storage;
    #[doc(hidden)]
    fn sub(a: Self::Storage, b: Self::Storage) -> Self::Storage;
    #[doc(hidden)]
    fn mul(a: Self::Storage, b: Self::Storage) -> Self::Storage;
    #[doc(hidden)]
    fn scale(a: Self::Storage, s: f32) -> Self::Storage;
    #[doc(hidden)]
    fn div(a: Self::Storage, b: Self::Storage) -> Self::Storage;
    #[doc(hidden)]
    fn div_scalar(a: Self::Storage, s: f32) -> Self::Storage;
}

/// A colour space with an alpha channel (coverage): the spaces that have a
/// [`Color::TRANSPARENT`](crate::Color::TRANSPARENT).
#[diagnostic::on_unimplemented(
    message = "`{Self}` has no alpha channel",
    label = "no alpha channel",
    note = "the spaces with alpha are `LinearRgba`, `PremultipliedRgba`, `Srgba` and `Srgba8`; \
            add one with `.with_alpha(a)`"
)]
pub trait AlphaColorSpace: ColorSpace {
    /// Transparent black `(0, 0, 0, 0)`, as this space stores it.
    #[doc(hidden)]
    const TRANSPARENT_STORAGE: Self::Storage;
}

macro_rules! space {
    ($(#[$meta:meta])* $name:ident, $storage:ty, black: $black:expr, white: $white:expr,
     |$s:ident, $f:ident| $fmt:expr) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
        pub struct $name;
        impl sealed::Sealed for $name {}
        impl ColorSpace for $name {
            type Storage = $storage;
            const NAME: &'static str = stringify!($name);
            const BLACK_STORAGE: $storage = $black;
            const WHITE_STORAGE: $storage = $white;
            fn fmt_channels($s: &$storage, $f: &mut fmt::Formatter<'_>) -> fmt::Result {
                $fmt
            }
        }
        const _: () = {
            assert!(core::mem::size_of::<crate::Color<$name>>() == core::mem::size_of::<$storage>());
            assert!(core::mem::align_of::<crate::Color<$name>>() == core::mem::align_of::<$storage>());
        };
    };
}

macro_rules! linear_space {
    ($name:ident, $glam:ty) => {
        impl LinearColorSpace for $name {
            const ZERO: $glam = <$glam>::ZERO;
            #[inline(always)]
            fn add(a: $glam, b: $glam) -> $glam {
                a + b
            }
            #[inline(always)]
            fn sub(a: $glam, b: $glam) -> $glam {
                a - b
            }
            #[inline(always)]
            fn mul(a: $glam, b: $glam) -> $glam {
                a * b
            }
            #[inline(always)]
            fn scale(a: $glam, s: f32) -> $glam {
                a * s
            }
            #[inline(always)]
            fn div(a: $glam, b: $glam) -> $glam {
                a / b
            }
            #[inline(always)]
            fn div_scalar(a: $glam, s: f32) -> $glam {
                a / s
            }
        }
    };
}

space!(
    /// Linear-light RGB with Rec. 709 / sRGB primaries, `f32` channels
    /// (1.0 = reference white; values above 1 are valid HDR light).
    ///
    /// Stored as [`glam::Vec3`]. The space for lighting and shading.
    LinearRgb, glam::Vec3, black: glam::Vec3::ZERO, white: glam::Vec3::ONE,
    |s, f| fmt::Debug::fmt(&s.to_array(), f)
);
space!(
    /// Linear-light RGB with straight (unassociated) alpha, `f32` channels.
    ///
    /// Stored as [`glam::Vec4`]. Arithmetic treats the four channels
    /// independently; for compositing or filtering colours of varying alpha,
    /// [`premultiply`](crate::Color::premultiply) first.
    LinearRgba, glam::Vec4, black: glam::Vec4::W, white: glam::Vec4::ONE,
    |s, f| fmt::Debug::fmt(&s.to_array(), f)
);
space!(
    /// Linear-light RGB with premultiplied (associated) alpha: the colour
    /// channels are already multiplied by alpha, so `r, g, b <= a` for
    /// in-gamut colours.
    ///
    /// Stored as [`glam::Vec4`]. The space where blending, filtering and the
    /// Porter–Duff [`over`](crate::Color::over) operator are plain linear
    /// arithmetic.
    PremultipliedRgba, glam::Vec4, black: glam::Vec4::W, white: glam::Vec4::ONE,
    |s, f| fmt::Debug::fmt(&s.to_array(), f)
);
space!(
    /// sRGB-encoded RGB (IEC 61966-2-1 transfer function), `f32` channels in
    /// [0, 1]: what colour pickers, CSS and image files mean by "RGB".
    ///
    /// Stored as [`glam::Vec3`]. Encoded values are not proportional to light,
    /// so they do not add, scale or blend; convert with
    /// [`to_linear`](crate::Color::to_linear) first.
    Srgb, glam::Vec3, black: glam::Vec3::ZERO, white: glam::Vec3::ONE,
    |s, f| fmt::Debug::fmt(&s.to_array(), f)
);
space!(
    /// sRGB-encoded RGB with straight alpha, `f32` channels. Alpha is
    /// coverage and is never gamma-encoded.
    ///
    /// Stored as [`glam::Vec4`].
    Srgba, glam::Vec4, black: glam::Vec4::W, white: glam::Vec4::ONE,
    |s, f| fmt::Debug::fmt(&s.to_array(), f)
);
space!(
    /// sRGB-encoded RGB, 8 bits per channel: what an `*_SRGB` RGB8 texture or
    /// a 24-bit image stores.
    ///
    /// Stored as `[u8; 3]`.
    Srgb8, [u8; 3], black: [0, 0, 0], white: [255, 255, 255],
    |s, f| fmt::Debug::fmt(s, f)
);
space!(
    /// sRGB-encoded RGB with straight alpha, 8 bits per channel: what an
    /// RGBA8 sRGB framebuffer (`Rgba8UnormSrgb`, `VK_FORMAT_R8G8B8A8_SRGB`)
    /// stores. Alpha is linear (`a / 255`).
    ///
    /// Stored as `[u8; 4]`, so a slice of pixels casts to and from bytes with
    /// [`bytemuck`].
    Srgba8, [u8; 4], black: [0, 0, 0, 255], white: [255, 255, 255, 255],
    |s, f| fmt::Debug::fmt(s, f)
);
space!(
    /// Hue, saturation, lightness over **sRGB-encoded** RGB (the CSS
    /// `hsl()` convention, so `hsl(h, 1, 0.5)` is the fully saturated sRGB
    /// hue `h`).
    ///
    /// Stored as [`glam::Vec3`] `(hue in radians, saturation, lightness)`;
    /// read the hue as an [`Angle`](crate::Angle) with
    /// [`hue`](crate::Color::hue). HSL is a picking and editing model: it
    /// does not add or blend; convert with
    /// [`to_linear`](crate::Color::to_linear) first.
    Hsl, glam::Vec3, black: glam::Vec3::ZERO, white: glam::Vec3::Z,
    |s, f| {
        struct Hue(f32);
        impl fmt::Debug for Hue {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                fmt::Debug::fmt(&self.0, f)?;
                f.write_str("°")
            }
        }
        f.debug_list()
            .entry(&Hue(Angle::rads(s.x).as_degs()))
            .entry(&s.y)
            .entry(&s.z)
            .finish()
    }
);

linear_space!(LinearRgb, glam::Vec3);
linear_space!(LinearRgba, glam::Vec4);
linear_space!(PremultipliedRgba, glam::Vec4);

impl AlphaColorSpace for LinearRgba {
    const TRANSPARENT_STORAGE: glam::Vec4 = glam::Vec4::ZERO;
}
impl AlphaColorSpace for PremultipliedRgba {
    const TRANSPARENT_STORAGE: glam::Vec4 = glam::Vec4::ZERO;
}
impl AlphaColorSpace for Srgba {
    const TRANSPARENT_STORAGE: glam::Vec4 = glam::Vec4::ZERO;
}
impl AlphaColorSpace for Srgba8 {
    const TRANSPARENT_STORAGE: [u8; 4] = [0; 4];
}
