//! The methods shader code calls, on wide values: each runs the scalar
//! method on every lane (so it rounds exactly as the scalar code does) and
//! takes uniform or wide arguments alike ([`Lanes`]).

use typed_math::{
    Color, DotOperand, LinearRgb, LinearRgba, Normal3, Point2, Point3, TangentOperand, Vec2, Vec3,
};

use super::lanes::{Lanes, Wide};

impl Wide<f32> {
    /// Square root per lane.
    #[inline(always)]
    pub fn sqrt(self) -> Self {
        self.map(f32::sqrt)
    }
    /// Absolute value per lane.
    #[inline(always)]
    pub fn abs(self) -> Self {
        self.map(f32::abs)
    }
    /// `floor` per lane.
    #[inline(always)]
    pub fn floor(self) -> Self {
        self.map(f32::floor)
    }
    /// `ceil` per lane.
    #[inline(always)]
    pub fn ceil(self) -> Self {
        self.map(f32::ceil)
    }
    /// `exp` per lane.
    #[inline(always)]
    pub fn exp(self) -> Self {
        self.map(f32::exp)
    }
    /// `f32::max` per lane (a NaN operand gives the other).
    #[inline(always)]
    pub fn max<R: Lanes<Item = f32>>(self, other: R) -> Self {
        Wide::from_fn(|k| self.lane(k).max(other.lane(k)))
    }
    /// `f32::min` per lane.
    #[inline(always)]
    pub fn min<R: Lanes<Item = f32>>(self, other: R) -> Self {
        Wide::from_fn(|k| self.lane(k).min(other.lane(k)))
    }
    /// `f32::powf` per lane.
    #[inline(always)]
    pub fn powf<R: Lanes<Item = f32>>(self, exponent: R) -> Self {
        Wide::from_fn(|k| self.lane(k).powf(exponent.lane(k)))
    }
    /// `f32::clamp` per lane (the bounds are those of the scalar code,
    /// with its requirements).
    #[inline(always)]
    pub fn clamp<A: Lanes<Item = f32>, B: Lanes<Item = f32>>(self, min: A, max: B) -> Self {
        Wide::from_fn(|k| self.lane(k).clamp(min.lane(k), max.lane(k)))
    }
}

macro_rules! component_access {
    ($($ty:ident: $($c:ident $j:literal)*;)*) => {$(
        impl<F: 'static> Wide<$ty<F>> {
            $(
                #[doc = concat!("The ", stringify!($c), " component of every lane.")]
                #[inline(always)]
                pub fn $c(self) -> Wide<f32> {
                    let mut c = [[0.0; super::LANES]; 4];
                    c[0] = self.component($j);
                    Wide::from_component_lanes(c)
                }
            )*
        }
    )*};
}

component_access! {
    Vec2: x 0 y 1;
    Point2: x 0 y 1;
    Vec3: x 0 y 1 z 2;
    Point3: x 0 y 1 z 2;
    Normal3: x 0 y 1 z 2;
}

impl<F: 'static> Wide<Vec3<F>> {
    /// Dot product per lane, with a vector, direction or normal.
    #[inline(always)]
    pub fn dot<R: Lanes>(self, other: R) -> Wide<f32>
    where
        R::Item: DotOperand<F>,
    {
        Wide::from_fn(|k| self.lane(k).dot(other.lane(k)))
    }
    /// Cross product per lane.
    #[inline(always)]
    pub fn cross<R: Lanes<Item = Vec3<F>>>(self, other: R) -> Self {
        Wide::from_fn(|k| self.lane(k).cross(other.lane(k)))
    }
    /// Length per lane.
    #[inline(always)]
    pub fn length(self) -> Wide<f32> {
        self.map(Vec3::length)
    }
    /// Squared length per lane.
    #[inline(always)]
    pub fn length_squared(self) -> Wide<f32> {
        self.map(Vec3::length_squared)
    }
}

impl<F: 'static> Wide<Vec2<F>> {
    /// Dot product per lane.
    #[inline(always)]
    pub fn dot<R: Lanes<Item = Vec2<F>>>(self, other: R) -> Wide<f32> {
        Wide::from_fn(|k| self.lane(k).dot(other.lane(k)))
    }
    /// Length per lane.
    #[inline(always)]
    pub fn length(self) -> Wide<f32> {
        self.map(Vec2::length)
    }
}

impl<F: 'static> Wide<Normal3<F>> {
    /// Dot product per lane with a tangent-space operand (a vector or
    /// direction).
    #[inline(always)]
    pub fn dot<R: Lanes>(self, other: R) -> Wide<f32>
    where
        R::Item: TangentOperand<F>,
    {
        Wide::from_fn(|k| self.lane(k).dot(other.lane(k)))
    }
    /// Length per lane.
    #[inline(always)]
    pub fn length(self) -> Wide<f32> {
        self.map(Normal3::length)
    }
    /// The normals' components as vectors ([`NormalToVec`](crate::shader_ops::NormalToVec)).
    #[inline(always)]
    pub fn to_vec(self) -> Wide<Vec3<F>> {
        self.map(|n| Vec3::from_glam(n.to_glam()))
    }
}

impl<F: 'static> Wide<Point3<F>> {
    /// The points' offsets from the origin.
    #[inline(always)]
    pub fn to_vec(self) -> Wide<Vec3<F>> {
        self.map(Point3::to_vec)
    }
    /// Distance per lane.
    #[inline(always)]
    pub fn distance<R: Lanes<Item = Point3<F>>>(self, other: R) -> Wide<f32> {
        Wide::from_fn(|k| self.lane(k).distance(other.lane(k)))
    }
}

impl<F: 'static> Wide<Point2<F>> {
    /// The points' offsets from the origin.
    #[inline(always)]
    pub fn to_vec(self) -> Wide<Vec2<F>> {
        self.map(Point2::to_vec)
    }
}

impl Wide<Color<LinearRgba>> {
    /// The colours without alpha.
    #[inline(always)]
    pub fn without_alpha(self) -> Wide<Color<LinearRgb>> {
        self.map(|c| c.without_alpha())
    }
    /// Alpha per lane.
    #[inline(always)]
    pub fn a(self) -> Wide<f32> {
        self.map(|c| c.a())
    }
    /// Red per lane.
    #[inline(always)]
    pub fn r(self) -> Wide<f32> {
        self.map(|c| c.r())
    }
    /// Green per lane.
    #[inline(always)]
    pub fn g(self) -> Wide<f32> {
        self.map(|c| c.g())
    }
    /// Blue per lane.
    #[inline(always)]
    pub fn b(self) -> Wide<f32> {
        self.map(|c| c.b())
    }
}

impl Wide<Color<LinearRgb>> {
    /// The colours with alpha `a`.
    #[inline(always)]
    pub fn with_alpha<R: Lanes<Item = f32>>(self, a: R) -> Wide<Color<LinearRgba>> {
        Wide::from_fn(|k| self.lane(k).with_alpha(a.lane(k)))
    }
    /// Red per lane.
    #[inline(always)]
    pub fn r(self) -> Wide<f32> {
        self.map(|c| c.r())
    }
    /// Green per lane.
    #[inline(always)]
    pub fn g(self) -> Wide<f32> {
        self.map(|c| c.g())
    }
    /// Blue per lane.
    #[inline(always)]
    pub fn b(self) -> Wide<f32> {
        self.map(|c| c.b())
    }
}
