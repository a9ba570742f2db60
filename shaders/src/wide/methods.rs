//! The methods shader code calls, on wide values, taking uniform or wide
//! arguments alike ([`Lanes`]). Each computes what the scalar method
//! computes on every lane: most run the scalar method per lane; those that
//! only move components (`to_vec`, `without_alpha`, `a`, `x`) move them,
//! and the dot product is written in glam's order of operations,
//! `(x·x' + y·y') + z·z'` (the `wide` test checks both against the scalar
//! code bit for bit).

use typed_math::{
    ClipOf, ClipPointOf, Color, DotOperand, LinearRgb, LinearRgba, Mat4, Normal3, Point2, Point3,
    TangentOperand, Vec2, Vec3,
};

use super::lanes::{F32x8, Lanes, Scalar, Wide};

/// The scalar `f` of each lane of one-component operands.
#[inline(always)]
fn lanewise<const M: usize>(args: [F32x8; M], f: impl Fn([f32; M]) -> f32) -> Wide<f32> {
    Wide::from_soa([F32x8::map_lanes(args, f)])
}

impl Wide<f32> {
    /// Square root per lane.
    #[inline(always)]
    pub fn sqrt(self) -> Self {
        lanewise([self.component(0)], |[x]| x.sqrt())
    }
    /// Absolute value per lane.
    #[inline(always)]
    pub fn abs(self) -> Self {
        lanewise([self.component(0)], |[x]| x.abs())
    }
    /// `floor` per lane.
    #[inline(always)]
    pub fn floor(self) -> Self {
        lanewise([self.component(0)], |[x]| x.floor())
    }
    /// `ceil` per lane.
    #[inline(always)]
    pub fn ceil(self) -> Self {
        lanewise([self.component(0)], |[x]| x.ceil())
    }
    /// `exp` per lane.
    #[inline(always)]
    pub fn exp(self) -> Self {
        lanewise([self.component(0)], |[x]| x.exp())
    }
    /// `atan2` per lane (`self` is y).
    #[inline(always)]
    pub fn atan2<R: Lanes<Item = f32>>(self, x: R) -> Self {
        lanewise([self.component(0), x.components(0)], |[y, x]| y.atan2(x))
    }
    /// `f32::max` per lane (a NaN operand gives the other).
    #[inline(always)]
    pub fn max<R: Lanes<Item = f32>>(self, other: R) -> Self {
        lanewise([self.component(0), other.components(0)], |[x, y]| x.max(y))
    }
    /// `f32::min` per lane.
    #[inline(always)]
    pub fn min<R: Lanes<Item = f32>>(self, other: R) -> Self {
        lanewise([self.component(0), other.components(0)], |[x, y]| x.min(y))
    }
    /// `f32::powf` per lane.
    #[inline(always)]
    pub fn powf<R: Lanes<Item = f32>>(self, exponent: R) -> Self {
        lanewise([self.component(0), exponent.components(0)], |[x, y]| {
            x.powf(y)
        })
    }
    /// `f32::clamp` per lane (the bounds are those of the scalar code,
    /// with its requirements).
    #[inline(always)]
    pub fn clamp<A: Lanes<Item = f32>, B: Lanes<Item = f32>>(self, min: A, max: B) -> Self {
        lanewise(
            [self.component(0), min.components(0), max.components(0)],
            |[x, lo, hi]| x.clamp(lo, hi),
        )
    }
}

macro_rules! unary_f32 {
    ($($name:ident)*) => {
        impl Wide<f32> {
            $(
                #[doc = concat!("`f32::", stringify!($name), "` per lane.")]
                #[inline(always)]
                pub fn $name(self) -> Self {
                    lanewise([self.component(0)], |[x]| x.$name())
                }
            )*
        }
    };
}

unary_f32!(exp2 ln log2 sin cos tan asin acos atan trunc fract recip);

macro_rules! component_access {
    ($($ty:ident: $($c:ident $j:literal)*;)*) => {$(
        impl<F: 'static> Wide<$ty<F>> {
            $(
                #[doc = concat!("The ", stringify!($c), " component of every lane.")]
                #[inline(always)]
                pub fn $c(self) -> Wide<f32> {
                    Wide::from_soa([self.component($j)])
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
    ClipPointOf: x 0 y 1 z 2 w 3;
}

macro_rules! channel_access {
    ($($space:ident)*) => {$(
        impl Wide<Color<$space>> {
            /// Red per lane.
            #[inline(always)]
            pub fn r(self) -> Wide<f32> {
                Wide::from_soa([self.component(0)])
            }
            /// Green per lane.
            #[inline(always)]
            pub fn g(self) -> Wide<f32> {
                Wide::from_soa([self.component(1)])
            }
            /// Blue per lane.
            #[inline(always)]
            pub fn b(self) -> Wide<f32> {
                Wide::from_soa([self.component(2)])
            }
        }
    )*};
}

channel_access!(LinearRgb LinearRgba);

/// glam's `Vec3::dot`, `(x·x' + y·y') + z·z'`, on each lane.
#[inline(always)]
fn dot3(a: &[F32x8; 3], b: [F32x8; 3]) -> Wide<f32> {
    let products: [F32x8; 3] = core::array::from_fn(|j| a[j].zip(b[j], |x, y| x * y));
    Wide::from_soa([products[0]
        .zip(products[1], |x, y| x + y)
        .zip(products[2], |x, y| x + y)])
}

/// The three components of every lane of `r`.
#[inline(always)]
fn three<R: Lanes>(r: &R) -> [F32x8; 3]
where
    R::Item: Scalar,
{
    [r.components(0), r.components(1), r.components(2)]
}

impl<F: 'static> Wide<Vec3<F>> {
    /// Dot product per lane, with a vector or normal.
    #[inline(always)]
    pub fn dot<R: Lanes>(self, other: R) -> Wide<f32>
    where
        R::Item: DotOperand<F> + Scalar,
    {
        dot3(self.soa(), three(&other))
    }
    /// Cross product per lane.
    #[inline(always)]
    pub fn cross<R: Lanes<Item = Vec3<F>>>(self, other: R) -> Self {
        Wide::from_fn(|k| self.lane(k).cross(other.lane(k)))
    }
    /// Length per lane (`sqrt(v·v)`, as glam).
    #[inline(always)]
    pub fn length(self) -> Wide<f32> {
        self.length_squared().sqrt()
    }
    /// Squared length per lane.
    #[inline(always)]
    pub fn length_squared(self) -> Wide<f32> {
        dot3(self.soa(), *self.soa())
    }
    /// Component-wise product per lane.
    #[inline(always)]
    pub fn mul_elements<R: Lanes<Item = Vec3<F>>>(self, other: R) -> Self {
        Wide::from_fn(|k| self.lane(k).mul_elements(other.lane(k)))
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
    /// Dot product per lane with a tangent-space operand (a vector).
    #[inline(always)]
    pub fn dot<R: Lanes>(self, other: R) -> Wide<f32>
    where
        R::Item: TangentOperand<F> + Scalar,
    {
        dot3(self.soa(), three(&other))
    }
    /// Length per lane.
    #[inline(always)]
    pub fn length(self) -> Wide<f32> {
        dot3(self.soa(), *self.soa()).sqrt()
    }
    /// The normals' components as vectors ([`NormalToVec`](crate::shader_ops::NormalToVec)).
    #[inline(always)]
    pub fn to_vec(self) -> Wide<Vec3<F>> {
        Wide::from_soa(*self.soa())
    }
}

impl<F: 'static> Wide<Point3<F>> {
    /// The points' offsets from the origin.
    #[inline(always)]
    pub fn to_vec(self) -> Wide<Vec3<F>> {
        Wide::from_soa(*self.soa())
    }
    /// Distance per lane.
    #[inline(always)]
    pub fn distance<R: Lanes<Item = Point3<F>>>(self, other: R) -> Wide<f32> {
        Wide::from_fn(|k| self.lane(k).distance(other.lane(k)))
    }
    /// Squared distance per lane.
    #[inline(always)]
    pub fn distance_squared<R: Lanes<Item = Point3<F>>>(self, other: R) -> Wide<f32> {
        Wide::from_fn(|k| self.lane(k).distance_squared(other.lane(k)))
    }
}

impl<F: 'static> Wide<Point2<F>> {
    /// The points' offsets from the origin.
    #[inline(always)]
    pub fn to_vec(self) -> Wide<Vec2<F>> {
        Wide::from_soa(*self.soa())
    }
}

impl Wide<Color<LinearRgba>> {
    /// The colours with alpha replaced by `a`.
    #[inline(always)]
    pub fn with_alpha<R: Lanes<Item = f32>>(self, a: R) -> Self {
        let [r, g, b, _] = *self.soa();
        Wide::from_soa([r, g, b, a.components(0)])
    }
    /// The colours without alpha.
    #[inline(always)]
    pub fn without_alpha(self) -> Wide<Color<LinearRgb>> {
        let [r, g, b, _] = *self.soa();
        Wide::from_soa([r, g, b])
    }
    /// Alpha per lane.
    #[inline(always)]
    pub fn a(self) -> Wide<f32> {
        Wide::from_soa([self.component(3)])
    }
}

impl Wide<Color<LinearRgb>> {
    /// The colours with alpha `a`.
    #[inline(always)]
    pub fn with_alpha<R: Lanes<Item = f32>>(self, a: R) -> Wide<Color<LinearRgba>> {
        let [r, g, b] = *self.soa();
        Wide::from_soa([r, g, b, a.components(0)])
    }
}

/// A point of every lane into a camera's clip space, in glam's order of
/// operations for `Mat4 * Vec4` with `w = 1`: `((c₀·x + c₁·y) + c₂·z) + c₃`
/// per component (the scalar `project`'s bits).
impl<S: typed_math::AffineFrame + 'static, V: 'static>
    crate::shader_ops::Projection<Wide<Point3<S>>> for Mat4<S, ClipOf<V>>
{
    type Clip = Wide<ClipPointOf<V>>;
    #[inline(always)]
    fn project(self, p: Wide<Point3<S>>) -> Wide<ClipPointOf<V>> {
        let m = self.to_glam();
        let (x, y, z) = (p.component(0), p.component(1), p.component(2));
        let axis = |a: glam::Vec4, j: usize| F32x8::splat(a.to_array()[j]);
        let row = |j: usize| {
            let xy = x
                .zip(axis(m.x_axis, j), |a, b| b * a)
                .zip(y.zip(axis(m.y_axis, j), |a, b| b * a), |a, b| a + b);
            let xyz = xy.zip(z.zip(axis(m.z_axis, j), |a, b| b * a), |a, b| a + b);
            xyz.zip(axis(m.w_axis, j), |a, b| a + b)
        };
        Wide::from_soa([row(0), row(1), row(2), row(3)])
    }
}
