//! Colours typed by their colour space.
//!
//! A [`Color<S>`] is a plain glam vector or byte array tagged with its
//! [`ColorSpace`] `S`. Linear-light colours ([`LinearRgb`], [`LinearRgba`],
//! [`PremultipliedRgba`]) form a vector space: they add, scale, multiply
//! channel-wise and interpolate with [`lerp`](crate::lerp). Encoded colours
//! ([`Srgb`], [`Srgba`], [`Srgb8`], [`Srgba8`], [`Hsl`]) are for storage,
//! display and picking; blending them is the classic "dark fringes" bug, so it
//! does not compile. Every conversion is an explicit method.
//!
//! Alpha is coverage: it is never gamma-encoded, in any space.

use core::fmt;
use core::marker::PhantomData;
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Sub, SubAssign};

use crate::Linear;

mod hsl;
mod rgb;
mod space;
mod transfer;

pub use rgb::{hsl, linear_rgb, linear_rgba, srgb, srgb8, srgba, srgba8};
pub use space::{
    AlphaColorSpace, ColorSpace, Hsl, LinearColorSpace, LinearRgb, LinearRgba, PremultipliedRgba,
    Srgb, Srgb8, Srgba, Srgba8,
};
pub use transfer::{srgb_decode, srgb_encode, srgb8_decode, srgb8_encode};

/// A colour in the colour space `S`, stored exactly as `S::Storage`
/// (`#[repr(transparent)]`; [`bytemuck::TransparentWrapper`] of the
/// storage and [`GpuField`](crate::GpuField), deliberately not
/// [`bytemuck::Pod`], so that no cast reinterprets one space as another).
///
/// ```
/// use typed_math::{lerp, Color, LinearRgb, Srgb8};
///
/// // Decode what the texture stores, shade in linear light, encode for the
/// // framebuffer.
/// let albedo = Color::<Srgb8>::new(200, 120, 40).to_linear();
/// let light = Color::<LinearRgb>::new(1.0, 0.9, 0.8) * 0.8;
/// let ambient = Color::<LinearRgb>::new(0.05, 0.05, 0.08);
/// let lit = albedo * light + albedo * ambient;
/// let out: Color<Srgb8> = lit.to_srgb8();
/// assert_eq!(format!("{out:?}"), "Color<Srgb8>[186, 106, 33]");
///
/// // Halfway between black and white, in linear light, is not code 128.
/// let grey = lerp(Color::<LinearRgb>::BLACK, Color::<LinearRgb>::WHITE, 0.5);
/// assert_eq!(grey.to_srgb8(), Color::<Srgb8>::new(188, 188, 188));
/// ```
#[repr(transparent)]
pub struct Color<S: ColorSpace>(pub(crate) S::Storage, pub(crate) PhantomData<fn() -> S>);

impl<S: ColorSpace> Clone for Color<S> {
    #[inline(always)]
    fn clone(&self) -> Self {
        *self
    }
}
impl<S: ColorSpace> Copy for Color<S> {}
impl<S: ColorSpace> PartialEq for Color<S> {
    #[inline]
    fn eq(&self, other: &Self) -> bool {
        self.0 == other.0
    }
}
impl Eq for Color<Srgb8> {}
impl Eq for Color<Srgba8> {}
impl core::hash::Hash for Color<Srgb8> {
    fn hash<H: core::hash::Hasher>(&self, state: &mut H) {
        self.0.hash(state);
    }
}
impl core::hash::Hash for Color<Srgba8> {
    fn hash<H: core::hash::Hasher>(&self, state: &mut H) {
        self.0.hash(state);
    }
}

/// Prints `Color<Space>[channels]`, honouring the formatter's options (e.g.
/// `{:.3?}`).
impl<S: ColorSpace> fmt::Debug for Color<S> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("Color<")?;
        f.write_str(S::NAME)?;
        f.write_str(">")?;
        S::fmt_channels(&self.0, f)
    }
}

// SAFETY: `Color<S>` is `#[repr(transparent)]` over `S::Storage`, which the
// `ColorSpace` trait requires to be `Pod` (hence `Zeroable`); the only other
// field is a zero-sized, alignment-1 `PhantomData`. So `Color<S>` has exactly
// the size, alignment, absence of padding and valid bit patterns of
// `S::Storage` (also asserted at compile time for every space).
unsafe impl<S: ColorSpace> bytemuck::Zeroable for Color<S> {}
// SAFETY: as above, `S::Storage` is `Pod`: no padding, no uninitialized
// bytes, no interior mutability; `Color<S>` is `Copy`, and `'static` because
// `S: 'static` (a `ColorSpace` bound) and `S::Storage: 'static` (`Pod`).
unsafe impl<S: ColorSpace> bytemuck::NoUninit for Color<S> {}
// SAFETY: `#[repr(transparent)]` over `S::Storage`, its only
// non-zero-sized field.
unsafe impl<S: ColorSpace> bytemuck::TransparentWrapper<S::Storage> for Color<S> {}
// SAFETY: every bit pattern of `S::Storage` is a valid colour of space `S`
// (the wrapper adds no invariant) and there is no padding.
unsafe impl<S: ColorSpace> crate::GpuField for Color<S> {}

impl<S: ColorSpace> Color<S> {
    /// Wraps a raw storage value, asserting that it is in space `S`.
    #[inline(always)]
    pub const fn from_storage(s: S::Storage) -> Self {
        Self(s, PhantomData)
    }
    /// The raw storage value, space forgotten.
    #[inline(always)]
    pub const fn to_storage(self) -> S::Storage {
        self.0
    }
    /// Views a slice of raw storage values (e.g. `[[u8; 4]]` pixels) as
    /// colours in space `S`, zero-copy.
    #[inline]
    pub fn slice_from_storage(values: &[S::Storage]) -> &[Self] {
        <Self as bytemuck::TransparentWrapper<S::Storage>>::wrap_slice(values)
    }
    /// Views a mutable slice of raw storage values as colours in space `S`.
    #[inline]
    pub fn slice_from_storage_mut(values: &mut [S::Storage]) -> &mut [Self] {
        <Self as bytemuck::TransparentWrapper<S::Storage>>::wrap_slice_mut(values)
    }
    /// Views a slice of colours as their raw storage values, zero-copy.
    #[inline]
    pub fn slice_to_storage(values: &[Self]) -> &[S::Storage] {
        <Self as bytemuck::TransparentWrapper<S::Storage>>::peel_slice(values)
    }
    /// Views a mutable slice of colours as their raw storage values.
    #[inline]
    pub fn slice_to_storage_mut(values: &mut [Self]) -> &mut [S::Storage] {
        <Self as bytemuck::TransparentWrapper<S::Storage>>::peel_slice_mut(values)
    }
}

/// The constants every space shares, in one generic impl so that
/// `Color::WHITE` needs no turbofish where the space is known.
///
/// ```
/// use typed_math::{Color, LinearRgb, LinearRgba, Srgba8};
/// let background: Color<LinearRgb> = Color::BLACK;
/// let clear: Color<Srgba8> = Color::TRANSPARENT;
/// fn tint(c: Color<LinearRgba>) -> f32 { c.r() }
/// assert_eq!(tint(Color::WHITE), 1.0);
/// assert_eq!((background, clear.a()), (Color::<LinearRgb>::new(0.0, 0.0, 0.0), 0));
/// ```
impl<S: ColorSpace> Color<S> {
    /// Black: no light (opaque where the space has alpha).
    pub const BLACK: Self = Self::from_storage(S::BLACK_STORAGE);
    /// Reference white (opaque where the space has alpha).
    pub const WHITE: Self = Self::from_storage(S::WHITE_STORAGE);
}

impl<S: AlphaColorSpace> Color<S> {
    /// Transparent black, `(0, 0, 0, 0)`.
    pub const TRANSPARENT: Self = Self::from_storage(S::TRANSPARENT_STORAGE);
}

impl<S: LinearColorSpace> Color<S> {
    /// Channel-wise product (also `self * other`): a surface colour filtering
    /// light, a tint.
    #[inline(always)]
    pub fn mul_elements(self, other: Self) -> Self {
        Self::from_storage(S::mul(self.0, other.0))
    }
}

/// What may be added to or subtracted from a `Color<S>`: a colour of the
/// same space, when that space is linear.
///
/// Keyed on the right-hand side so that the compiler explains a refused
/// operation instead of only saying that `+` does not apply. The only
/// implementation is `Color<S>` itself, so a constant whose space is not
/// written takes the space of the other operand:
///
/// ```
/// use typed_math::{linear_rgb, Color};
/// let c = linear_rgb(0.25, 0.5, 0.0);
/// assert_eq!(c + Color::WHITE, linear_rgb(1.25, 1.5, 1.0));
/// assert_eq!(Color::WHITE - c, linear_rgb(0.75, 0.5, 1.0));
/// assert_eq!(c * Color::BLACK, Color::BLACK);
/// ```
///
/// Colours of two spaces do not combine:
///
/// ```compile_fail
/// use typed_math::{linear_rgb, srgb};
/// let _ = linear_rgb(0.5, 0.5, 0.5) + srgb(0.5, 0.5, 0.5);
/// ```
#[diagnostic::on_unimplemented(
    message = "cannot combine a `Color<{S}>` with a `{Self}`",
    label = "expected a `Color<{S}>` here",
    note = "colours of different spaces never mix implicitly; convert one explicitly first \
            (`.to_linear()`, `.premultiply()`, `.with_alpha(a)`, `.without_alpha()`)",
    note = "only colours of one linear space add: `LinearRgb`, `LinearRgba` or `PremultipliedRgba`"
)]
pub trait ColorTerm<S: ColorSpace>: Copy + operand::Sealed {
    #[doc(hidden)]
    fn add_to(self, c: Color<S>) -> Color<S>;
    #[doc(hidden)]
    fn sub_from(self, c: Color<S>) -> Color<S>;
}

mod operand {
    /// Keeps the colour-operand traits closed: only this crate decides what
    /// a colour may be combined with.
    pub trait Sealed {}
}
impl<T: ColorSpace> operand::Sealed for Color<T> {}
impl operand::Sealed for f32 {}

impl<S: LinearColorSpace> ColorTerm<S> for Color<S> {
    #[inline(always)]
    fn add_to(self, c: Color<S>) -> Color<S> {
        Color::from_storage(S::add(c.0, self.0))
    }
    #[inline(always)]
    fn sub_from(self, c: Color<S>) -> Color<S> {
        Color::from_storage(S::sub(c.0, self.0))
    }
}

/// What a `Color<S>` may be multiplied or divided by, when `S` is linear: an
/// `f32` (scaling) or a colour of the same space (channel-wise product or
/// quotient).
#[diagnostic::on_unimplemented(
    message = "cannot multiply or divide `Color<{S}>` by `{Self}`",
    label = "not an `f32` or a colour of the same linear space",
    note = "a linear colour scales by an `f32` and multiplies channel-wise with a colour \
            of its own space; convert a colour of another space explicitly first \
            (`.to_linear()`, `.premultiply()`, `.with_alpha(a)`, `.without_alpha()`)"
)]
pub trait ColorFactor<S: ColorSpace>: Copy + operand::Sealed {
    #[doc(hidden)]
    fn mul_into(self, c: Color<S>) -> Color<S>;
    #[doc(hidden)]
    fn div_into(self, c: Color<S>) -> Color<S>;
}

impl<S: LinearColorSpace> ColorFactor<S> for f32 {
    #[inline(always)]
    fn mul_into(self, c: Color<S>) -> Color<S> {
        Color::from_storage(S::scale(c.0, self))
    }
    #[inline(always)]
    fn div_into(self, c: Color<S>) -> Color<S> {
        Color::from_storage(S::div_scalar(c.0, self))
    }
}

impl<S: LinearColorSpace> ColorFactor<S> for Color<S> {
    #[inline(always)]
    fn mul_into(self, c: Color<S>) -> Color<S> {
        Color::from_storage(S::mul(c.0, self.0))
    }
    #[inline(always)]
    fn div_into(self, c: Color<S>) -> Color<S> {
        Color::from_storage(S::div(c.0, self.0))
    }
}

impl<S: ColorSpace, R: ColorTerm<S>> Add<R> for Color<S> {
    type Output = Self;
    #[inline(always)]
    fn add(self, rhs: R) -> Self {
        rhs.add_to(self)
    }
}
impl<S: ColorSpace, R: ColorTerm<S>> Sub<R> for Color<S> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, rhs: R) -> Self {
        rhs.sub_from(self)
    }
}
impl<S: ColorSpace, R: ColorTerm<S>> AddAssign<R> for Color<S> {
    #[inline(always)]
    fn add_assign(&mut self, rhs: R) {
        *self = rhs.add_to(*self);
    }
}
impl<S: ColorSpace, R: ColorTerm<S>> SubAssign<R> for Color<S> {
    #[inline(always)]
    fn sub_assign(&mut self, rhs: R) {
        *self = rhs.sub_from(*self);
    }
}
/// Scaling by an `f32`, or the channel-wise product with a colour of the
/// same space (as [`Color::mul_elements`]).
impl<S: ColorSpace, R: ColorFactor<S>> Mul<R> for Color<S> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, rhs: R) -> Self {
        rhs.mul_into(self)
    }
}
/// Division by an `f32`, or the channel-wise quotient by a colour of the
/// same space.
impl<S: ColorSpace, R: ColorFactor<S>> Div<R> for Color<S> {
    type Output = Self;
    #[inline(always)]
    fn div(self, rhs: R) -> Self {
        rhs.div_into(self)
    }
}
impl<S: ColorSpace, R: ColorFactor<S>> MulAssign<R> for Color<S> {
    #[inline(always)]
    fn mul_assign(&mut self, rhs: R) {
        *self = rhs.mul_into(*self);
    }
}
impl<S: ColorSpace, R: ColorFactor<S>> DivAssign<R> for Color<S> {
    #[inline(always)]
    fn div_assign(&mut self, rhs: R) {
        *self = rhs.div_into(*self);
    }
}
impl<S: LinearColorSpace> Mul<Color<S>> for f32 {
    type Output = Color<S>;
    #[inline(always)]
    fn mul(self, rhs: Color<S>) -> Color<S> {
        self.mul_into(rhs)
    }
}
impl<S: LinearColorSpace> core::iter::Sum for Color<S> {
    fn sum<I: Iterator<Item = Self>>(iter: I) -> Self {
        iter.fold(Self::from_storage(S::ZERO), |a, b| a + b)
    }
}
crate::impl_affine_for_linear!(Color<S>, [S: LinearColorSpace]);
impl<S: LinearColorSpace> Linear for Color<S> {
    const ZERO: Self = Self::from_storage(S::ZERO);
    #[inline(always)]
    fn add(self, other: Self) -> Self {
        self + other
    }
    #[inline(always)]
    fn scale(self, s: f32) -> Self {
        self * s
    }
}

#[cfg(feature = "serde")]
impl<S: ColorSpace> serde::Serialize for Color<S>
where
    S::Storage: serde::Serialize,
{
    fn serialize<Ser: serde::Serializer>(&self, s: Ser) -> Result<Ser::Ok, Ser::Error> {
        self.0.serialize(s)
    }
}
#[cfg(feature = "serde")]
impl<'de, S: ColorSpace> serde::Deserialize<'de> for Color<S>
where
    S::Storage: serde::Deserialize<'de>,
{
    fn deserialize<De: serde::Deserializer<'de>>(d: De) -> Result<Self, De::Error> {
        S::Storage::deserialize(d).map(Self::from_storage)
    }
}
