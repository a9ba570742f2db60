//! Applying a transform to a value: the one trait behind `m * x` and
//! `m.transform(x)` for every matrix-like type, so that a wrong frame or a
//! wrong kind of value is reported once, in geometric terms.

/// A transform that can be applied to values of type `T`.
///
/// Implemented for each (transform, value) pair that is geometrically
/// meaningful: a `Mat4<S, D>` takes points and vectors in `S`, a
/// [`NormalMatrix<S, D>`](crate::NormalMatrix) takes normals in `S`, a
/// projection `Mat4<View, Clip>` takes points only. Every transform type also
/// implements `Mul<T>` through this trait, glam-style.
#[diagnostic::on_unimplemented(
    message = "`{Self}` cannot transform `{T}`",
    label = "wrong frame or wrong kind of value for this transform",
    note = "a transform `X<Src, Dst>` applies only to values in its source frame `Src` \
            (and composes only with transforms that end in `Src`)",
    note = "normals transform with `m.normal_matrix()`, never with the point matrix; \
            a projection (`Mat4<View, Clip>`) applies to points only"
)]
pub trait Transform<T> {
    /// The transformed value, in the transform's destination frame.
    type Output;
    /// Applies the transform.
    fn transform(&self, value: T) -> Self::Output;
}

/// Implements `Mul<T>` for a two-frame transform type through [`Transform`].
macro_rules! mul_via_transform {
    ($ty:ident) => {
        impl<S, D, T> core::ops::Mul<T> for $ty<S, D>
        where
            $ty<S, D>: $crate::Transform<T>,
        {
            type Output = <$ty<S, D> as $crate::Transform<T>>::Output;
            #[inline(always)]
            fn mul(self, value: T) -> Self::Output {
                $crate::Transform::transform(&self, value)
            }
        }
    };
}

/// Implements the common surface of a `#[repr(transparent)]` two-frame
/// matrix wrapper `$ty<S, D>(glam matrix, PhantomData<fn() -> (S, D)>)`.
///
/// The composition impl (`Transform<$ty<R, S>> for $ty<S, D>`) is written
/// out next to each type instead: rustc lists the candidate impls of
/// [`Transform`] when one is missing, and a macro-generated impl shows up
/// there as `$ty<S, D>` plus a macro-backtrace note.
macro_rules! impl_tagged_matrix {
    ($ty:ident, $glam:ty) => {
        impl<S, D> Clone for $ty<S, D> {
            #[inline(always)]
            fn clone(&self) -> Self {
                *self
            }
        }
        impl<S, D> Copy for $ty<S, D> {}
        impl<S, D> PartialEq for $ty<S, D> {
            #[inline]
            fn eq(&self, other: &Self) -> bool {
                self.0 == other.0
            }
        }
        impl<S: $crate::Frame, D: $crate::Frame> core::fmt::Debug for $ty<S, D> {
            fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                write!(
                    f,
                    "{}<{}, {}>{:?}",
                    stringify!($ty),
                    S::NAME,
                    D::NAME,
                    self.0.to_cols_array()
                )
            }
        }
        // SAFETY: `$ty<S, D>` is `#[repr(transparent)]` over `$glam`, which
        // is `Zeroable`; the only other field is a zero-sized `PhantomData`.
        unsafe impl<S: 'static, D: 'static> bytemuck::Zeroable for $ty<S, D> {}
        // SAFETY: `#[repr(transparent)]` over `$glam`, which is `Pod` (no
        // padding, no uninitialized bytes, no interior mutability);
        // `PhantomData<fn() -> (S, D)>` is zero-sized, `Copy` and `'static`
        // whenever `S` and `D` are.
        unsafe impl<S: 'static, D: 'static> bytemuck::NoUninit for $ty<S, D> {}
        // SAFETY: `#[repr(transparent)]` over `$glam`, its only
        // non-zero-sized field.
        unsafe impl<S, D> bytemuck::TransparentWrapper<$glam> for $ty<S, D> {}
        // SAFETY: every bit pattern of `$glam` is a valid `$ty<S, D>` (the
        // wrapper adds no invariant) and there is no padding.
        unsafe impl<S: 'static, D: 'static> $crate::GpuField for $ty<S, D> {}
        const _: () = {
            assert!(
                core::mem::size_of::<$ty<$crate::Model, $crate::World>>()
                    == core::mem::size_of::<$glam>()
            );
            assert!(
                core::mem::align_of::<$ty<$crate::Model, $crate::World>>()
                    == core::mem::align_of::<$glam>()
            );
        };
        impl<S, D> $ty<S, D> {
            /// The identity, asserting that frames `S` and `D` coincide.
            pub const IDENTITY: Self = Self(<$glam>::IDENTITY, core::marker::PhantomData);

            /// Wraps a plain glam matrix, asserting that it maps `S` to `D`.
            #[inline(always)]
            pub const fn from_glam(m: $glam) -> Self {
                Self(m, core::marker::PhantomData)
            }
            /// The underlying glam matrix, frames forgotten.
            #[inline(always)]
            pub const fn to_glam(self) -> $glam {
                self.0
            }
            /// Views a slice of glam matrices as maps from `S` to `D`,
            /// zero-copy.
            #[inline]
            pub fn slice_from_glam(values: &[$glam]) -> &[Self] {
                <Self as bytemuck::TransparentWrapper<$glam>>::wrap_slice(values)
            }
            /// Views a slice of tagged matrices as plain glam matrices,
            /// zero-copy.
            #[inline]
            pub fn slice_to_glam(values: &[Self]) -> &[$glam] {
                <Self as bytemuck::TransparentWrapper<$glam>>::peel_slice(values)
            }
            /// Reinterprets the matrix as mapping `S2` to `D2`, unchanged.
            #[inline(always)]
            pub const fn retag<S2, D2>(self) -> $ty<S2, D2> {
                $ty(self.0, core::marker::PhantomData)
            }
            /// Applies `self`, then `next`: the frames must chain
            /// (`S → D` then `D → E` gives `S → E`).
            #[inline(always)]
            pub fn then<E>(self, next: $ty<D, E>) -> $ty<S, E>
            where
                D: $crate::AffineFrame,
            {
                $ty(next.0 * self.0, core::marker::PhantomData)
            }
            /// Applies `first`, then `self`: `self ∘ first`.
            #[inline(always)]
            pub fn compose<R>(self, first: $ty<R, S>) -> $ty<R, D>
            where
                S: $crate::AffineFrame,
            {
                $ty(self.0 * first.0, core::marker::PhantomData)
            }
            /// True if no element is NaN or infinite.
            #[inline]
            pub fn is_finite(&self) -> bool {
                self.0.is_finite()
            }
            /// True if every element differs from `other`'s by at most
            /// `max_abs_diff`.
            #[inline]
            pub fn abs_diff_eq(&self, other: &Self, max_abs_diff: f32) -> bool {
                self.0.abs_diff_eq(other.0, max_abs_diff)
            }
        }
        /// Serializes as the glam matrix (column-major); the frames are not
        /// in the data.
        #[cfg(feature = "serde")]
        impl<S, D> serde::Serialize for $ty<S, D> {
            fn serialize<Ser: serde::Serializer>(&self, s: Ser) -> Result<Ser::Ok, Ser::Error> {
                self.0.serialize(s)
            }
        }
        /// Deserializes a glam matrix, asserting that it maps `S` to `D`.
        #[cfg(feature = "serde")]
        impl<'de, S, D> serde::Deserialize<'de> for $ty<S, D> {
            fn deserialize<De: serde::Deserializer<'de>>(d: De) -> Result<Self, De::Error> {
                <$glam>::deserialize(d).map(Self::from_glam)
            }
        }
        $crate::transform::mul_via_transform!($ty);
    };
}

pub(crate) use {impl_tagged_matrix, mul_via_transform};
