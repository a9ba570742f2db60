//! The one place that implements what every frame-tagged value type shares:
//! `Copy`, equality, `Debug` with the short type name, the byte-level traits
//! (see [`GpuField`](crate::GpuField) for why not `Pod`), the glam escape
//! hatches, zero-copy slice casts, retagging, and the optional mint/serde
//! conversions.

/// Implements the common surface of a `#[repr(transparent)]` wrapper
/// `$ty<F>(glam type, PhantomData<fn() -> F>)`.
macro_rules! impl_tagged_value {
    ($ty:ident, $glam:ty, $mint:ty) => {
        impl<F> Clone for $ty<F> {
            #[inline(always)]
            fn clone(&self) -> Self {
                *self
            }
        }
        impl<F> Copy for $ty<F> {}
        impl<F> PartialEq for $ty<F> {
            #[inline]
            fn eq(&self, other: &Self) -> bool {
                self.0 == other.0
            }
        }
        impl<F: $crate::Frame> core::fmt::Debug for $ty<F> {
            fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                write!(f, "{}<{}>{:?}", stringify!($ty), F::NAME, self.0.to_array())
            }
        }

        // SAFETY: `$ty<F>` is `#[repr(transparent)]` over `$glam`, which is
        // `Zeroable`; the only other field is a zero-sized `PhantomData`.
        unsafe impl<F: 'static> bytemuck::Zeroable for $ty<F> {}
        // SAFETY: `#[repr(transparent)]` over `$glam`, which is `Pod` (no
        // padding, no uninitialized bytes, no interior mutability);
        // `PhantomData<fn() -> F>` is zero-sized, `Copy` and `'static`
        // whenever `F: 'static`.
        unsafe impl<F: 'static> bytemuck::NoUninit for $ty<F> {}
        // SAFETY: `#[repr(transparent)]` over `$glam`, with `$glam` as the
        // only non-zero-sized field.
        unsafe impl<F> bytemuck::TransparentWrapper<$glam> for $ty<F> {}
        // SAFETY: every bit pattern of `$glam` is a valid `$ty<F>` (the
        // wrapper adds no invariant) and there is no padding.
        unsafe impl<F: 'static> $crate::GpuField for $ty<F> {}

        const _: () = {
            assert!(core::mem::size_of::<$ty<$crate::World>>() == core::mem::size_of::<$glam>());
            assert!(core::mem::align_of::<$ty<$crate::World>>() == core::mem::align_of::<$glam>());
        };

        impl<F> $ty<F> {
            /// Wraps a plain glam value, asserting that it is in frame `F`.
            #[inline(always)]
            pub const fn from_glam(v: $glam) -> Self {
                Self(v, core::marker::PhantomData)
            }
            /// The underlying glam value, frame forgotten.
            #[inline(always)]
            pub const fn to_glam(self) -> $glam {
                self.0
            }
            /// Reinterprets the value as being in frame `G`, without changing
            /// its coordinates. An explicit, greppable escape hatch.
            #[inline(always)]
            pub const fn retag<G>(self) -> $ty<G> {
                $ty(self.0, core::marker::PhantomData)
            }
            /// True if no coordinate is NaN or infinite.
            #[inline]
            pub fn is_finite(self) -> bool {
                self.0.is_finite()
            }
            /// True if every coordinate differs from `other`'s by at most
            /// `max_abs_diff`.
            #[inline]
            pub fn abs_diff_eq(self, other: Self, max_abs_diff: f32) -> bool {
                self.0.abs_diff_eq(other.0, max_abs_diff)
            }
        }

        impl<F> $ty<F> {
            /// Views a slice of glam values as values in frame `F`, zero-copy.
            #[inline]
            pub fn slice_from_glam(values: &[$glam]) -> &[Self] {
                <Self as bytemuck::TransparentWrapper<$glam>>::wrap_slice(values)
            }
            /// Views a mutable slice of glam values as values in frame `F`.
            #[inline]
            pub fn slice_from_glam_mut(values: &mut [$glam]) -> &mut [Self] {
                <Self as bytemuck::TransparentWrapper<$glam>>::wrap_slice_mut(values)
            }
            /// Views a slice of tagged values as plain glam values, zero-copy.
            #[inline]
            pub fn slice_to_glam(values: &[Self]) -> &[$glam] {
                <Self as bytemuck::TransparentWrapper<$glam>>::peel_slice(values)
            }
            /// Views a mutable slice of tagged values as plain glam values.
            #[inline]
            pub fn slice_to_glam_mut(values: &mut [Self]) -> &mut [$glam] {
                <Self as bytemuck::TransparentWrapper<$glam>>::peel_slice_mut(values)
            }
        }

        /// A mint value read as being in frame `F`, like
        /// [`from_glam`](Self::from_glam). A named constructor rather than
        /// `From`, so that a round trip through mint never retags silently.
        #[cfg(feature = "mint")]
        impl<F> $ty<F> {
            /// Wraps a mint value, asserting that it is in frame `F`.
            #[inline]
            pub fn from_mint(v: $mint) -> Self {
                Self::from_glam(v.into())
            }
        }
        #[cfg(feature = "mint")]
        impl<F> From<$ty<F>> for $mint {
            fn from(v: $ty<F>) -> Self {
                v.0.into()
            }
        }

        #[cfg(feature = "serde")]
        impl<F> serde::Serialize for $ty<F> {
            fn serialize<Ser: serde::Serializer>(&self, s: Ser) -> Result<Ser::Ok, Ser::Error> {
                self.0.serialize(s)
            }
        }
        #[cfg(feature = "serde")]
        impl<'de, F> serde::Deserialize<'de> for $ty<F> {
            fn deserialize<De: serde::Deserializer<'de>>(d: De) -> Result<Self, De::Error> {
                <$glam>::deserialize(d).map(Self::from_glam)
            }
        }
    };
}

/// Implements vector-space arithmetic (`+`, `-`, negation, scaling by `f32`)
/// and [`Linear`](crate::Linear) for a tagged type whose frames must match.
macro_rules! impl_linear_ops {
    ($ty:ident, $glam:ty) => {
        impl<F> core::ops::Add for $ty<F> {
            type Output = Self;
            #[inline(always)]
            fn add(self, rhs: Self) -> Self {
                Self::from_glam(self.0 + rhs.0)
            }
        }
        impl<F> core::ops::Sub for $ty<F> {
            type Output = Self;
            #[inline(always)]
            fn sub(self, rhs: Self) -> Self {
                Self::from_glam(self.0 - rhs.0)
            }
        }
        impl<F> core::ops::AddAssign for $ty<F> {
            #[inline(always)]
            fn add_assign(&mut self, rhs: Self) {
                self.0 += rhs.0;
            }
        }
        impl<F> core::ops::SubAssign for $ty<F> {
            #[inline(always)]
            fn sub_assign(&mut self, rhs: Self) {
                self.0 -= rhs.0;
            }
        }
        impl<F> core::ops::Neg for $ty<F> {
            type Output = Self;
            #[inline(always)]
            fn neg(self) -> Self {
                Self::from_glam(-self.0)
            }
        }
        impl<F> core::ops::Mul<f32> for $ty<F> {
            type Output = Self;
            #[inline(always)]
            fn mul(self, rhs: f32) -> Self {
                Self::from_glam(self.0 * rhs)
            }
        }
        impl<F> core::ops::Mul<$ty<F>> for f32 {
            type Output = $ty<F>;
            #[inline(always)]
            fn mul(self, rhs: $ty<F>) -> $ty<F> {
                $ty::from_glam(self * rhs.0)
            }
        }
        impl<F> core::ops::MulAssign<f32> for $ty<F> {
            #[inline(always)]
            fn mul_assign(&mut self, rhs: f32) {
                self.0 *= rhs;
            }
        }
        impl<F> core::ops::Div<f32> for $ty<F> {
            type Output = Self;
            #[inline(always)]
            fn div(self, rhs: f32) -> Self {
                Self::from_glam(self.0 / rhs)
            }
        }
        impl<F> core::iter::Sum for $ty<F> {
            fn sum<I: Iterator<Item = Self>>(iter: I) -> Self {
                iter.fold(Self::from_glam(<$glam>::ZERO), |a, b| a + b)
            }
        }
        $crate::impl_affine_for_linear!($ty<F>, [F]);
        impl<F> $crate::Linear for $ty<F> {
            const ZERO: Self = Self::from_glam(<$glam>::ZERO);
            #[inline(always)]
            fn add(self, other: Self) -> Self {
                self + other
            }
            #[inline(always)]
            fn scale(self, s: f32) -> Self {
                self * s
            }
        }
    };
}

/// Implements component accessors and, with `new`, the component
/// constructor, for a wrapper over a glam vector type.
macro_rules! impl_components {
    ($ty:ident, $glam:ty, new, $($c:ident),+) => {
        impl<F> $ty<F> {
            #[doc = concat!("A `", stringify!($ty), "` from its components.")]
            #[inline(always)]
            pub const fn new($($c: f32),+) -> Self {
                Self::from_glam(<$glam>::new($($c),+))
            }
        }
        $crate::value::impl_components!($ty, $glam, $($c),+);
    };
    ($ty:ident, $glam:ty, $($c:ident),+) => {
        impl<F> $ty<F> {
            $(
                #[doc = concat!("The ", stringify!($c), " component.")]
                #[inline(always)]
                pub const fn $c(self) -> f32 {
                    self.0.$c
                }
            )+
        }
    };
}

pub(crate) use {impl_components, impl_linear_ops, impl_tagged_value};
