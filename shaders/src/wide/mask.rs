//! [`Mask`]: a `bool` per lane, and the comparisons and logic that make
//! masks from wide values while uniform operands keep giving `bool`.

use core::ops::Not;

use super::LANES;
use super::lanes::{Lanes, Wide};

/// A `bool` per lane, as all-ones or zero words (what a vector compare
/// makes and a vector blend reads).
#[derive(Clone, Copy, PartialEq, Eq)]
pub struct Mask([i32; LANES]);

impl core::fmt::Debug for Mask {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_list()
            .entries((0..LANES).map(|k| self.lane(k)))
            .finish()
    }
}

impl Mask {
    /// Lane `k` is `f(k)`.
    #[inline(always)]
    pub fn from_fn(mut f: impl FnMut(usize) -> bool) -> Self {
        Self(core::array::from_fn(|k| -i32::from(f(k))))
    }
    /// `b` in every lane.
    #[inline(always)]
    pub fn splat(b: bool) -> Self {
        Self([-i32::from(b); LANES])
    }
    /// Lane `k` (`k % LANES`).
    #[inline(always)]
    pub fn lane(&self, k: usize) -> bool {
        self.0[k % LANES] != 0
    }
    /// Whether any lane is set.
    #[inline(always)]
    pub fn any(self) -> bool {
        self.0.iter().fold(0, |a, &m| a | m) != 0
    }
    /// Whether every lane is set.
    #[inline(always)]
    pub fn all(self) -> bool {
        self.0.iter().fold(-1, |a, &m| a & m) != 0
    }
    /// `if lane set { a } else { b }` for each lane's words.
    #[inline(always)]
    pub(crate) fn select_words(self, a: [f32; LANES], b: [f32; LANES]) -> [f32; LANES] {
        let mut out = [0.0; LANES];
        for k in 0..LANES {
            out[k] = if self.0[k] != 0 { a[k] } else { b[k] };
        }
        out
    }
}

impl Lanes for Mask {
    type Item = bool;
    #[inline(always)]
    fn lane(&self, k: usize) -> bool {
        Mask::lane(self, k)
    }
}

impl Not for Mask {
    type Output = Mask;
    #[inline(always)]
    fn not(self) -> Mask {
        Mask(self.0.map(|m| !m))
    }
}

/// `&&` and `||` of two conditions: `bool` for two uniform ones, a
/// [`Mask`] when either is per lane. Both sides are evaluated (shader
/// expressions have no side effects).
pub trait Logic<R> {
    /// `bool` or [`Mask`].
    type Output;
    /// Both.
    fn and(self, r: R) -> Self::Output;
    /// Either.
    fn or(self, r: R) -> Self::Output;
}

impl Logic<bool> for bool {
    type Output = bool;
    #[inline(always)]
    fn and(self, r: bool) -> bool {
        self && r
    }
    #[inline(always)]
    fn or(self, r: bool) -> bool {
        self || r
    }
}

impl<R: Into<Mask>> Logic<R> for Mask {
    type Output = Mask;
    #[inline(always)]
    fn and(self, r: R) -> Mask {
        let r = r.into();
        Mask(core::array::from_fn(|k| self.0[k] & r.0[k]))
    }
    #[inline(always)]
    fn or(self, r: R) -> Mask {
        let r = r.into();
        Mask(core::array::from_fn(|k| self.0[k] | r.0[k]))
    }
}

impl Logic<Mask> for bool {
    type Output = Mask;
    #[inline(always)]
    fn and(self, r: Mask) -> Mask {
        Mask::splat(self).and(r)
    }
    #[inline(always)]
    fn or(self, r: Mask) -> Mask {
        Mask::splat(self).or(r)
    }
}

impl From<bool> for Mask {
    #[inline(always)]
    fn from(b: bool) -> Mask {
        Mask::splat(b)
    }
}

/// The comparisons of shader code: `bool` between uniform values, a
/// [`Mask`] when either side is wide. The scalar comparison runs on each
/// lane, so NaN compares as it does in the scalar code.
pub trait Compare<R> {
    /// `bool` or [`Mask`].
    type Output;
    /// `self < r`.
    fn lt(self, r: R) -> Self::Output;
    /// `self <= r`.
    fn le(self, r: R) -> Self::Output;
    /// `self > r`.
    fn gt(self, r: R) -> Self::Output;
    /// `self >= r`.
    fn ge(self, r: R) -> Self::Output;
    /// `self == r`.
    fn eq(self, r: R) -> Self::Output;
    /// `self != r`.
    fn ne(self, r: R) -> Self::Output;
}

macro_rules! uniform_compare {
    ($($ty:ty),*) => {$(
        impl Compare<$ty> for $ty {
            type Output = bool;
            #[inline(always)] fn lt(self, r: $ty) -> bool { self < r }
            #[inline(always)] fn le(self, r: $ty) -> bool { self <= r }
            #[inline(always)] fn gt(self, r: $ty) -> bool { self > r }
            #[inline(always)] fn ge(self, r: $ty) -> bool { self >= r }
            #[inline(always)] fn eq(self, r: $ty) -> bool { self == r }
            #[inline(always)] fn ne(self, r: $ty) -> bool { self != r }
        }
    )*};
}
uniform_compare!(f32, u32, i32, bool);

macro_rules! lane_compare {
    ($($method:ident $op:tt),*) => {
        impl<R: Lanes<Item = f32>> Compare<R> for Wide<f32> {
            type Output = Mask;
            $(
                #[inline(always)]
                fn $method(self, r: R) -> Mask {
                    let (a, b) = (self.component(0), r.components(0));
                    Mask::from_fn(|k| a[k] $op b[k])
                }
            )*
        }
        impl Compare<Wide<f32>> for f32 {
            type Output = Mask;
            $(
                #[inline(always)]
                fn $method(self, r: Wide<f32>) -> Mask {
                    let b = r.component(0);
                    Mask::from_fn(|k| self $op b[k])
                }
            )*
        }
    };
}
lane_compare!(lt <, le <=, gt >, ge >=, eq ==, ne !=);

macro_rules! compare_fn {
    ($($name:ident $doc:literal),*) => {$(
        #[doc = $doc]
        #[inline(always)]
        pub fn $name<A: Compare<B>, B>(a: A, b: B) -> A::Output {
            a.$name(b)
        }
    )*};
}
compare_fn!(
    lt "`a < b` (`shader!` writes `<` in `#![wide]` modules as this).",
    le "`a <= b`.",
    gt "`a > b`.",
    ge "`a >= b`.",
    eq "`a == b`.",
    ne "`a != b`."
);
