//! [`Wide<T>`]: eight values of a scalar shader type, stored by component
//! (structure of arrays), and its component-wise arithmetic.

use core::marker::PhantomData;
use core::ops::{Add, Div, Mul, Neg, Sub};

use typed_math::{ClipPointOf, Color, LinearRgb, LinearRgba, Normal3, Point2, Point3, Vec2, Vec3};

use glam::Vec4;

use super::LANES;
use super::control::{Collect, ToWide};

/// Eight `f32` lanes as two glam `Vec4`s. SSE vectors are what the
/// compiler keeps in registers and operates on whole; an `[f32; 8]` would be
/// split into eight scalars once the loops over it are unrolled, and
/// rarely put back together.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct F32x8(pub(crate) [Vec4; 2]);

impl F32x8 {
    /// `x` in every lane.
    #[inline(always)]
    pub fn splat(x: f32) -> Self {
        Self([Vec4::splat(x); 2])
    }
    /// The lanes of `a`.
    #[inline(always)]
    pub fn from_array(a: [f32; LANES]) -> Self {
        Self([
            Vec4::new(a[0], a[1], a[2], a[3]),
            Vec4::new(a[4], a[5], a[6], a[7]),
        ])
    }
    /// The lanes in order.
    #[inline(always)]
    pub fn to_array(self) -> [f32; LANES] {
        let ([a, b, c, d], [e, f, g, h]) = (self.0[0].to_array(), self.0[1].to_array());
        [a, b, c, d, e, f, g, h]
    }
    /// Lane `k % LANES`.
    #[inline(always)]
    pub fn get(self, k: usize) -> f32 {
        self.to_array()[k % LANES]
    }
    /// `f` on both halves: a lane-wise glam operation.
    #[inline(always)]
    pub(crate) fn zip(self, o: Self, f: impl Fn(Vec4, Vec4) -> Vec4) -> Self {
        Self([f(self.0[0], o.0[0]), f(self.0[1], o.0[1])])
    }
    /// The scalar `f` on each lane.
    #[inline(always)]
    pub(crate) fn map_lanes<const M: usize>(args: [Self; M], f: impl Fn([f32; M]) -> f32) -> Self {
        let lanes = args.map(Self::to_array);
        Self::from_array(core::array::from_fn(|k| {
            f(core::array::from_fn(|i| lanes[i][k]))
        }))
    }
}

/// A shader value made of up to four `f32` components, which [`Wide`]
/// stores lane by lane. Its arithmetic operators must be component-wise
/// (with an `f32` operand broadcast), as those of typed-math's vectors,
/// points, normals and linear colours are.
pub trait Scalar: Copy + 'static {
    /// The number of `f32` components (1 to 4).
    const N: usize;
    /// [`N`](Scalar::N) components of [`LANES`] lanes: `[F32x8; N]`.
    type Soa: Copy + Default + AsRef<[F32x8]> + AsMut<[F32x8]> + 'static;
    /// The components, unused ones zero.
    fn to_components(self) -> [f32; 4];
    /// The value of the first [`N`](Scalar::N) components.
    fn from_components(c: [f32; 4]) -> Self;
}

impl Scalar for f32 {
    const N: usize = 1;
    type Soa = [F32x8; 1];
    #[inline(always)]
    fn to_components(self) -> [f32; 4] {
        [self, 0.0, 0.0, 0.0]
    }
    #[inline(always)]
    fn from_components(c: [f32; 4]) -> Self {
        c[0]
    }
}

macro_rules! tagged_scalar {
    ($($ty:ident: $n:literal, $glam:ident;)*) => {$(
        impl<F: 'static> Scalar for $ty<F> {
            const N: usize = $n;
            type Soa = [F32x8; $n];
            #[inline(always)]
            fn to_components(self) -> [f32; 4] {
                let mut c = [0.0; 4];
                c[..$n].copy_from_slice(&self.to_glam().to_array());
                c
            }
            #[inline(always)]
            fn from_components(c: [f32; 4]) -> Self {
                let [x, y, z, w] = c;
                let _ = (z, w);
                Self::from_glam(tagged_scalar!(@glam $glam, x, y, z, w))
            }
        }
    )*};
    (@glam Vec2, $x:ident, $y:ident, $z:ident, $w:ident) => { glam::Vec2::new($x, $y) };
    (@glam Vec3, $x:ident, $y:ident, $z:ident, $w:ident) => { glam::Vec3::new($x, $y, $z) };
}

tagged_scalar! {
    Vec2: 2, Vec2;
    Point2: 2, Vec2;
    Vec3: 3, Vec3;
    Point3: 3, Vec3;
    Normal3: 3, Vec3;
}

impl<V: 'static> Scalar for ClipPointOf<V> {
    const N: usize = 4;
    type Soa = [F32x8; 4];
    #[inline(always)]
    fn to_components(self) -> [f32; 4] {
        self.to_glam().to_array()
    }
    #[inline(always)]
    fn from_components(c: [f32; 4]) -> Self {
        Self::from_glam(glam::Vec4::from_array(c))
    }
}

impl Scalar for Color<LinearRgb> {
    const N: usize = 3;
    type Soa = [F32x8; 3];
    #[inline(always)]
    fn to_components(self) -> [f32; 4] {
        let [r, g, b] = self.to_array();
        [r, g, b, 0.0]
    }
    #[inline(always)]
    fn from_components(c: [f32; 4]) -> Self {
        Self::from_array([c[0], c[1], c[2]])
    }
}

impl Scalar for Color<LinearRgba> {
    const N: usize = 4;
    type Soa = [F32x8; 4];
    #[inline(always)]
    fn to_components(self) -> [f32; 4] {
        self.to_array()
    }
    #[inline(always)]
    fn from_components(c: [f32; 4]) -> Self {
        Self::from_array(c)
    }
}

/// The uniform impls of one scalar type: [`Lanes`] (the value in every
/// lane), [`ToWide`] and [`Collect`]. Not blanket impls over [`Scalar`],
/// which would overlap those of references.
macro_rules! scalar_uniform {
    ($($ty:ty $([$($g:tt)*])?),*) => {$(
        impl$(<$($g)*>)? Lanes for $ty {
            type Item = $ty;
            #[inline(always)]
            fn lane(&self, _: usize) -> $ty {
                *self
            }
            #[inline(always)]
            fn components(&self, j: usize) -> F32x8 {
                F32x8::splat(self.to_components()[j % 4])
            }
        }
        impl$(<$($g)*>)? ToWide for $ty {
            type Wide = Wide<$ty>;
            #[inline(always)]
            fn to_wide(self) -> Wide<$ty> {
                Wide::splat(self)
            }
        }
        impl$(<$($g)*>)? Collect for $ty {
            #[inline(always)]
            fn collect(f: impl FnMut(usize) -> $ty) -> Wide<$ty> {
                Wide::from_fn(f)
            }
        }
    )*};
}

scalar_uniform!(
    f32,
    Vec2<F> [F: 'static],
    Point2<F> [F: 'static],
    Vec3<F> [F: 'static],
    Point3<F> [F: 'static],
    Normal3<F> [F: 'static],
    ClipPointOf<V> [V: 'static],
    Color<LinearRgb>,
    Color<LinearRgba>
);

/// [`LANES`] values of `T`, component `j` of lane `k` at `c[j][k]`, so
/// that an operation on one component of all lanes is one vector
/// instruction.
#[repr(C, align(32))]
pub struct Wide<T: Scalar> {
    c: T::Soa,
    _t: PhantomData<fn() -> T>,
}

impl<T: Scalar> Clone for Wide<T> {
    #[inline(always)]
    fn clone(&self) -> Self {
        *self
    }
}

impl<T: Scalar> Copy for Wide<T> {}

impl<T: Scalar> core::fmt::Debug for Wide<T> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_list()
            .entries((0..LANES).map(|k| self.lane(k).to_components()[..T::N].to_vec()))
            .finish()
    }
}

impl<T: Scalar> Wide<T> {
    /// `v` in every lane.
    #[inline(always)]
    pub fn splat(v: T) -> Self {
        let s = v.to_components();
        let mut c = T::Soa::default();
        for (j, component) in c.as_mut().iter_mut().enumerate() {
            *component = F32x8::splat(s[j % 4]);
        }
        Self::from_soa(c)
    }

    /// Lane `k` is `f(k)`.
    #[inline(always)]
    pub fn from_fn(mut f: impl FnMut(usize) -> T) -> Self {
        let values: [[f32; 4]; LANES] = core::array::from_fn(|k| f(k).to_components());
        let mut c = T::Soa::default();
        for (j, component) in c.as_mut().iter_mut().enumerate() {
            *component = F32x8::from_array(core::array::from_fn(|k| values[k][j % 4]));
        }
        Self::from_soa(c)
    }

    /// The value in lane `k` (`k < LANES`; a larger `k` reads lane
    /// `k % LANES`).
    #[inline(always)]
    pub fn lane(&self, k: usize) -> T {
        let k = k % LANES;
        let mut s = [0.0; 4];
        for (x, component) in s.iter_mut().zip(self.c.as_ref()) {
            *x = component.get(k);
        }
        T::from_components(s)
    }

    /// The lanes in order.
    #[inline(always)]
    pub fn to_array(self) -> [T; LANES] {
        core::array::from_fn(|k| self.lane(k))
    }

    /// `f` applied to each lane: the scalar operation, lane by lane.
    #[inline(always)]
    pub fn map<U: Scalar>(self, mut f: impl FnMut(T) -> U) -> Wide<U> {
        Wide::from_fn(|k| f(self.lane(k)))
    }

    /// Component `j` of every lane (zero past [`Scalar::N`]).
    #[inline(always)]
    pub(crate) fn component(&self, j: usize) -> F32x8 {
        self.c.as_ref().get(j).copied().unwrap_or_default()
    }

    /// The components of every lane.
    #[inline(always)]
    pub(crate) fn soa(&self) -> &T::Soa {
        &self.c
    }

    /// The value with these components.
    #[inline(always)]
    pub(crate) fn from_soa(c: T::Soa) -> Self {
        Self { c, _t: PhantomData }
    }
}

/// A value with one scalar per lane: a [`Wide`] value, or a uniform one
/// (the same in every lane: a scalar shader value, an integer, a `bool`, a
/// binding).
pub trait Lanes: Copy {
    /// The scalar type of one lane.
    type Item: Copy;
    /// Lane `k`'s value.
    fn lane(&self, k: usize) -> Self::Item;
    /// Component `j` of every lane (for [`Scalar`] items).
    #[inline(always)]
    fn components(&self, j: usize) -> F32x8
    where
        Self::Item: Scalar,
    {
        F32x8::from_array(core::array::from_fn(|k| {
            self.lane(k).to_components()[j % 4]
        }))
    }
}

impl<T: Scalar> Lanes for Wide<T> {
    type Item = T;
    #[inline(always)]
    fn lane(&self, k: usize) -> T {
        Wide::lane(self, k)
    }
    #[inline(always)]
    fn components(&self, j: usize) -> F32x8 {
        self.component(j)
    }
}

macro_rules! uniform_lanes {
    ($($ty:ty),*) => {$(
        impl Lanes for $ty {
            type Item = $ty;
            #[inline(always)]
            fn lane(&self, _: usize) -> $ty {
                *self
            }
        }
    )*};
}
uniform_lanes!(u32, i32, usize, bool);

impl<T: ?Sized> Lanes for &T {
    type Item = Self;
    #[inline(always)]
    fn lane(&self, _: usize) -> Self {
        self
    }
}

/// `a op b` for each component and lane, an operand with one component
/// broadcast over the other's.
#[inline(always)]
fn componentwise<A, B, C>(a: A, b: B, f: impl Fn(Vec4, Vec4) -> Vec4) -> Wide<C>
where
    A: Lanes,
    B: Lanes,
    A::Item: Scalar,
    B::Item: Scalar,
    C: Scalar,
{
    let (na, nb) = (<A::Item as Scalar>::N, <B::Item as Scalar>::N);
    const {
        let (na, nb, nc) = (<A::Item as Scalar>::N, <B::Item as Scalar>::N, C::N);
        assert!(
            (na == nb || na == 1 || nb == 1) && nc == if na > nb { na } else { nb },
            "a wide operator needs component-wise operands"
        );
    }
    let mut c = C::Soa::default();
    for (j, out) in c.as_mut().iter_mut().enumerate() {
        let x = a.components(if na == 1 { 0 } else { j });
        let y = b.components(if nb == 1 { 0 } else { j });
        *out = x.zip(y, &f);
    }
    Wide::from_soa(c)
}

macro_rules! binary_op {
    ($($trait:ident $method:ident $op:tt, $wide:ident $f:ident $doc:literal;)*) => {$(
        impl<A: Scalar, R: Lanes> $trait<R> for Wide<A>
        where
            R::Item: Scalar,
            A: $trait<R::Item>,
            <A as $trait<R::Item>>::Output: Scalar,
        {
            type Output = Wide<<A as $trait<R::Item>>::Output>;
            #[inline(always)]
            fn $method(self, rhs: R) -> Self::Output {
                componentwise(self, rhs, |x, y| x $op y)
            }
        }

        #[doc = concat!("`", $doc, "` in `#![wide]` shader code (`shader!` writes the operator as [`", stringify!($f), "`]): ")]
        /// the scalar operator between uniform operands, the component-wise
        /// wide one when either is [`Wide`]. A trait of this module rather
        /// than `std::ops` impls on typed-math's types, which would make the
        /// scalar operators' inference ambiguous.
        pub trait $wide<R> {
            /// The result, uniform or wide.
            type Output;
            #[doc = concat!("`", $doc, "`.")]
            fn $f(self, r: R) -> Self::Output;
        }

        impl<A: Scalar + $trait<B>, B: Scalar> $wide<B> for A {
            type Output = <A as $trait<B>>::Output;
            #[inline(always)]
            fn $f(self, r: B) -> Self::Output {
                self $op r
            }
        }

        impl<A: Scalar, R: Lanes> $wide<R> for Wide<A>
        where
            Wide<A>: $trait<R>,
        {
            type Output = <Wide<A> as $trait<R>>::Output;
            #[inline(always)]
            fn $f(self, r: R) -> Self::Output {
                $trait::$method(self, r)
            }
        }

        impl<A: Scalar + Lanes<Item = A> + $trait<B>, B: Scalar> $wide<Wide<B>> for A
        where
            <A as $trait<B>>::Output: Scalar,
        {
            type Output = Wide<<A as $trait<B>>::Output>;
            #[inline(always)]
            fn $f(self, r: Wide<B>) -> Self::Output {
                componentwise(self, r, |x, y| x $op y)
            }
        }

        impl $wide<u32> for u32 {
            type Output = u32;
            #[inline(always)]
            fn $f(self, r: u32) -> u32 {
                self $op r
            }
        }

        impl $wide<i32> for i32 {
            type Output = i32;
            #[inline(always)]
            fn $f(self, r: i32) -> i32 {
                self $op r
            }
        }

        #[doc = concat!("`", $doc, "` for uniform and wide operands ([`", stringify!($wide), "`]).")]
        #[inline(always)]
        pub fn $f<A: $wide<B>, B>(a: A, b: B) -> A::Output {
            a.$f(b)
        }
    )*};
}

binary_op! {
    Add add +, WideAdd add "a + b";
    Sub sub -, WideSub sub "a - b";
    Mul mul *, WideMul mul "a * b";
    Div div /, WideDiv div "a / b";
}

impl<A: Scalar + Neg> Neg for Wide<A>
where
    <A as Neg>::Output: Scalar,
{
    type Output = Wide<<A as Neg>::Output>;
    #[inline(always)]
    fn neg(self) -> Self::Output {
        const {
            assert!(
                <A as Neg>::Output::N == A::N,
                "a wide negation is component-wise"
            )
        };
        let mut c = <<A as Neg>::Output as Scalar>::Soa::default();
        for (j, out) in c.as_mut().iter_mut().enumerate() {
            *out = self.component(j).zip(F32x8::default(), |x, _| -x);
        }
        Wide::from_soa(c)
    }
}
