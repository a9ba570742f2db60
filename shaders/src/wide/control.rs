//! What `shader!` turns control flow and assignments into in `#![wide]`
//! modules: widening uniform values, blending under masks, and `if` as a
//! selection between the two sides.

use super::lanes::{Scalar, Wide};
use super::mask::{Logic, Mask};

/// The wide form of a shader type: [`Wide<T>`] for a [`Scalar`], [`Mask`]
/// for `bool`, the type itself for integers, bindings and wide values (and
/// for a shader struct, its generated wide struct).
pub trait ToWide: Copy {
    /// The wide form.
    type Wide: Copy;
    /// `self` in every lane.
    fn to_wide(self) -> Self::Wide;
}

/// A shader type whose wide form can be gathered lane by lane.
pub trait Collect: ToWide {
    /// The wide value whose lane `k` is `f(k)`.
    fn collect(f: impl FnMut(usize) -> Self) -> Self::Wide;
}

impl<T: Scalar> ToWide for Wide<T> {
    type Wide = Wide<T>;
    #[inline(always)]
    fn to_wide(self) -> Wide<T> {
        self
    }
}

impl ToWide for bool {
    type Wide = Mask;
    #[inline(always)]
    fn to_wide(self) -> Mask {
        Mask::splat(self)
    }
}

impl Collect for bool {
    #[inline(always)]
    fn collect(f: impl FnMut(usize) -> bool) -> Mask {
        Mask::from_fn(f)
    }
}

impl ToWide for Mask {
    type Wide = Mask;
    #[inline(always)]
    fn to_wide(self) -> Mask {
        self
    }
}

macro_rules! uniform_wide {
    ($($ty:ty),*) => {$(
        impl ToWide for $ty {
            type Wide = $ty;
            #[inline(always)]
            fn to_wide(self) -> $ty {
                self
            }
        }
    )*};
}
uniform_wide!(u32, i32, usize);

impl<T: ?Sized> ToWide for &T {
    type Wide = Self;
    #[inline(always)]
    fn to_wide(self) -> Self {
        self
    }
}

/// `t` as a wide value (the identity for values already wide or uniform
/// by nature).
#[inline(always)]
pub fn widen<T: ToWide>(t: T) -> T::Wide {
    t.to_wide()
}

/// An assignment under a condition: the new value where the condition
/// holds, the old one elsewhere. A `bool` condition blends any value; a
/// [`Mask`] blends wide values lane by lane.
pub trait Blend<M>: Sized {
    /// `new` where `mask` holds, `old` elsewhere.
    fn blend(mask: M, new: Self, old: Self) -> Self;
}

impl<T> Blend<bool> for T {
    #[inline(always)]
    fn blend(mask: bool, new: T, old: T) -> T {
        if mask { new } else { old }
    }
}

impl<T: Scalar> Blend<Mask> for Wide<T> {
    #[inline(always)]
    fn blend(mask: Mask, new: Self, old: Self) -> Self {
        let mut c = T::Soa::default();
        for (j, out) in c.as_mut().iter_mut().enumerate() {
            *out = mask.select_words(new.component(j), old.component(j));
        }
        Wide::from_soa(c)
    }
}

impl Blend<Mask> for Mask {
    #[inline(always)]
    fn blend(mask: Mask, new: Mask, old: Mask) -> Mask {
        mask.and(new).or((!mask).and(old))
    }
}

/// [`Blend::blend`]: `new` where `mask` holds, `old` elsewhere.
#[inline(always)]
pub fn blend<M, T: Blend<M>>(mask: M, new: T, old: T) -> T {
    T::blend(mask, new, old)
}

/// `a && b` for uniform and per-lane conditions ([`Logic`]).
#[inline(always)]
pub fn and<A: Logic<B>, B>(a: A, b: B) -> A::Output {
    a.and(b)
}

/// `a || b` for uniform and per-lane conditions ([`Logic`]).
#[inline(always)]
pub fn or<A: Logic<B>, B>(a: A, b: B) -> A::Output {
    a.or(b)
}

/// A condition of shader code: uniform (`bool`) or per lane ([`Mask`]).
pub trait Condition: Copy {
    /// Whether any lane holds (the uniform value itself).
    fn any(self) -> bool;
    /// `if self { a() } else { b() }`, both sides widened: a uniform
    /// condition evaluates one side; a mask evaluates the sides that some
    /// lane takes and blends them.
    fn select<A: ToWide, B: ToWide<Wide = A::Wide>>(
        self,
        a: impl FnOnce() -> A,
        b: impl FnOnce() -> B,
    ) -> A::Wide
    where
        A::Wide: Blend<Mask>;
}

impl Condition for bool {
    #[inline(always)]
    fn any(self) -> bool {
        self
    }
    #[inline(always)]
    fn select<A: ToWide, B: ToWide<Wide = A::Wide>>(
        self,
        a: impl FnOnce() -> A,
        b: impl FnOnce() -> B,
    ) -> A::Wide {
        if self { a().to_wide() } else { b().to_wide() }
    }
}

impl Condition for Mask {
    #[inline(always)]
    fn any(self) -> bool {
        Mask::any(self)
    }
    #[inline(always)]
    fn select<A: ToWide, B: ToWide<Wide = A::Wide>>(
        self,
        a: impl FnOnce() -> A,
        b: impl FnOnce() -> B,
    ) -> A::Wide
    where
        A::Wide: Blend<Mask>,
    {
        if self.all() {
            a().to_wide()
        } else if !Mask::any(self) {
            b().to_wide()
        } else {
            let (a, b) = (a().to_wide(), b().to_wide());
            <A::Wide as Blend<Mask>>::blend(self, a, b)
        }
    }
}

/// Whether condition `c` holds in any lane: the guard of a wide `if`
/// statement's body.
#[inline(always)]
pub fn any<C: Condition>(c: C) -> bool {
    c.any()
}

/// `if c { a() } else { b() }` as a value ([`Condition::select`]).
#[inline(always)]
pub fn select<C: Condition, A: ToWide, B: ToWide<Wide = A::Wide>>(
    c: C,
    a: impl FnOnce() -> A,
    b: impl FnOnce() -> B,
) -> A::Wide
where
    A::Wide: Blend<Mask>,
{
    c.select(a, b)
}
