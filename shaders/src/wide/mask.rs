//! [`Mask`]: a `bool` per lane, and the comparisons and logic that make
//! masks from wide values while uniform operands keep giving `bool`.

use core::ops::Not;

use glam::{BVec4A, Vec4};

use super::LANES;
use super::lanes::{F32x8, Lanes, Wide};

/// A `bool` per lane, as two glam `BVec4A` (SSE compare results, which
/// a blend reads directly).
#[derive(Clone, Copy, PartialEq, Eq)]
pub struct Mask([BVec4A; 2]);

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
    pub fn from_fn(f: impl FnMut(usize) -> bool) -> Self {
        let b: [bool; LANES] = core::array::from_fn(f);
        Self([
            BVec4A::new(b[0], b[1], b[2], b[3]),
            BVec4A::new(b[4], b[5], b[6], b[7]),
        ])
    }
    /// `b` in every lane.
    #[inline(always)]
    pub fn splat(b: bool) -> Self {
        Self([BVec4A::splat(b); 2])
    }
    /// Lane `k` (`k % LANES`).
    #[inline(always)]
    pub fn lane(&self, k: usize) -> bool {
        let k = k % LANES;
        self.0[k / 4].bitmask() >> (k % 4) & 1 != 0
    }
    /// Whether any lane is set.
    #[inline(always)]
    pub fn any(self) -> bool {
        (self.0[0] | self.0[1]).any()
    }
    /// Whether every lane is set.
    #[inline(always)]
    pub fn all(self) -> bool {
        (self.0[0] & self.0[1]).all()
    }
    /// `if lane set { a } else { b }` for each lane.
    #[inline(always)]
    pub(crate) fn select_words(self, a: F32x8, b: F32x8) -> F32x8 {
        F32x8([
            Vec4::select(self.0[0], a.0[0], b.0[0]),
            Vec4::select(self.0[1], a.0[1], b.0[1]),
        ])
    }
    /// The mask of lane-wise glam comparison `f`.
    #[inline(always)]
    fn compare(a: F32x8, b: F32x8, f: impl Fn(Vec4, Vec4) -> BVec4A) -> Self {
        Self([f(a.0[0], b.0[0]), f(a.0[1], b.0[1])])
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
        Mask([!self.0[0], !self.0[1]])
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
        Mask([self.0[0] & r.0[0], self.0[1] & r.0[1]])
    }
    #[inline(always)]
    fn or(self, r: R) -> Mask {
        let r = r.into();
        Mask([self.0[0] | r.0[0], self.0[1] | r.0[1]])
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

/// Wide comparisons with glam's SSE compares, which order NaN as the
/// scalar operators do: `<`, `<=`, `>`, `>=`, `==` are false with a NaN
/// operand, `!=` true.
macro_rules! lane_compare {
    ($($method:ident $glam:ident),*) => {
        impl<R: Lanes<Item = f32>> Compare<R> for Wide<f32> {
            type Output = Mask;
            $(
                #[inline(always)]
                fn $method(self, r: R) -> Mask {
                    Mask::compare(self.component(0), r.components(0), Vec4::$glam)
                }
            )*
        }
        impl Compare<Wide<f32>> for f32 {
            type Output = Mask;
            $(
                #[inline(always)]
                fn $method(self, r: Wide<f32>) -> Mask {
                    Mask::compare(F32x8::splat(self), r.component(0), Vec4::$glam)
                }
            )*
        }
    };
}
lane_compare!(lt cmplt, le cmple, gt cmpgt, ge cmpge, eq cmpeq, ne cmpne);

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
