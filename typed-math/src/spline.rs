//! Cubic curves over any [`Affine`] space: Bézier, Hermite, Catmull–Rom and
//! uniform B-spline segments.
//!
//! Every curve is evaluated as an affine combination — a base point moved by
//! a weighted sum of differences, with weights that sum to one — so the same
//! code animates [`Point3`](crate::Point3)s, [`Point2`](crate::Point2)s,
//! vectors and linear colours, and never adds or scales a point. Tangents
//! are derivatives with respect to the curve parameter and live in
//! `T::Diff`.

use crate::{Affine, Linear, lerp};

/// A parametric curve in the affine space `T`.
///
/// Implemented by every curve in this module, so code that samples or
/// flattens curves can take any of them.
///
/// ```
/// use typed_math::{CubicBezier, Curve, Point2, Screen};
/// fn polyline<C: Curve<Point2<Screen>>>(c: &C, n: usize) -> Vec<Point2<Screen>> {
///     (0..=n).map(|i| c.eval(i as f32 / n as f32)).collect()
/// }
/// let [a, b, c, d] = [(0.0, 0.0), (0.0, 1.0), (1.0, 1.0), (1.0, 0.0)].map(|(x, y)| Point2::new(x, y));
/// let line = polyline(&CubicBezier::new(a, b, c, d), 4);
/// assert_eq!((line[0], line[4]), (a, d));
/// ```
pub trait Curve<T: Affine> {
    /// The point at parameter `t` (`0 ≤ t ≤ 1` spans the segment).
    fn eval(&self, t: f32) -> T;
    /// The derivative `d eval / dt` at `t`.
    fn tangent(&self, t: f32) -> T::Diff;
}

/// `base + Σ wᵢ·(pᵢ - base)`: the affine combination with weight
/// `1 - Σ wᵢ` on `base`.
#[inline(always)]
fn combine<T: Affine, const N: usize>(base: T, terms: [(f32, T); N]) -> T {
    base.offset(weighted_diffs(base, terms))
}

/// `Σ wᵢ·(pᵢ - base)`: a displacement, e.g. a derivative whose weights sum
/// to zero.
#[inline(always)]
fn weighted_diffs<T: Affine, const N: usize>(base: T, terms: [(f32, T); N]) -> T::Diff {
    terms
        .into_iter()
        .fold(T::Diff::ZERO, |acc, (w, p)| acc.add(p.diff(base).scale(w)))
}

/// A cubic Bézier segment: it starts at `points[0]`, ends at `points[3]`,
/// and is pulled towards the two inner control points.
///
/// The standard curve of vector graphics, font outlines and animation
/// easing. Evaluated by de Casteljau's algorithm (repeated [`lerp`]).
///
/// ```
/// use typed_math::{CubicBezier, Point3, Vec3, World};
/// let [p0, p1, p2, p3] = [0.0, 1.0, 2.0, 3.0].map(|x| Point3::<World>::new(x, 0.0, 0.0));
/// let curve = CubicBezier::new(p0, p1, p2, p3);
/// assert_eq!(curve.eval(0.5), Point3::new(1.5, 0.0, 0.0));
/// assert_eq!(curve.tangent(0.0), Vec3::new(3.0, 0.0, 0.0)); // 3·(P1 - P0)
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct CubicBezier<T> {
    /// The control points `P0..P3`.
    pub points: [T; 4],
}

impl<T: Affine> CubicBezier<T> {
    /// The curve with control points `p0, p1, p2, p3`.
    #[inline(always)]
    pub const fn new(p0: T, p1: T, p2: T, p3: T) -> Self {
        Self {
            points: [p0, p1, p2, p3],
        }
    }

    /// The point at `t`: `P0` at `t = 0`, `P3` at `t = 1`.
    #[inline]
    pub fn eval(&self, t: f32) -> T {
        let [p0, p1, p2, p3] = self.points;
        let (a, b, c) = (lerp(p0, p1, t), lerp(p1, p2, t), lerp(p2, p3, t));
        let (d, e) = (lerp(a, b, t), lerp(b, c, t));
        lerp(d, e, t)
    }

    /// The derivative at `t`: `3·(P1 - P0)` at the start, `3·(P3 - P2)` at
    /// the end.
    #[inline]
    pub fn tangent(&self, t: f32) -> T::Diff {
        let [p0, p1, p2, p3] = self.points;
        let s = 1.0 - t;
        let d0 = p1.diff(p0).scale(3.0 * s * s);
        let d1 = p2.diff(p1).scale(6.0 * s * t);
        let d2 = p3.diff(p2).scale(3.0 * t * t);
        d0.add(d1).add(d2)
    }

    /// Splits the curve at `t` into the two Bézier segments covering
    /// `[0, t]` and `[t, 1]`, for subdivision and adaptive flattening.
    ///
    /// ```
    /// use typed_math::{CubicBezier, Point2, Screen};
    /// let [a, b, c, d] = [(0.0, 0.0), (0.0, 2.0), (2.0, 2.0), (2.0, 0.0)].map(|(x, y)| Point2::<Screen>::new(x, y));
    /// let curve = CubicBezier::new(a, b, c, d);
    /// let (left, right) = curve.split(0.5);
    /// assert_eq!(left.points[3], curve.eval(0.5));
    /// assert_eq!(right.eval(0.5), curve.eval(0.75));
    /// ```
    pub fn split(&self, t: f32) -> (Self, Self) {
        let [p0, p1, p2, p3] = self.points;
        let (a, b, c) = (lerp(p0, p1, t), lerp(p1, p2, t), lerp(p2, p3, t));
        let (d, e) = (lerp(a, b, t), lerp(b, c, t));
        let m = lerp(d, e, t);
        (Self::new(p0, a, d, m), Self::new(m, e, c, p3))
    }
}

impl<T: Affine> Curve<T> for CubicBezier<T> {
    #[inline]
    fn eval(&self, t: f32) -> T {
        CubicBezier::eval(self, t)
    }
    #[inline]
    fn tangent(&self, t: f32) -> T::Diff {
        CubicBezier::tangent(self, t)
    }
}

/// A cubic Hermite segment: from `p0` to `p1`, leaving `p0` with velocity
/// `m0` and arriving at `p1` with velocity `m1`.
///
/// The natural form for keyframe animation, where each key stores a value
/// and a tangent; [`CatmullRom`] is a Hermite segment with tangents taken
/// from the neighbouring points.
///
/// ```
/// use typed_math::{Hermite, Point3, Vec3, World};
/// let h = Hermite::new(Point3::<World>::ORIGIN, Vec3::X, Point3::new(1.0, 1.0, 0.0), Vec3::Y);
/// assert_eq!(h.eval(0.0), Point3::ORIGIN);
/// assert_eq!(h.eval(1.0), Point3::new(1.0, 1.0, 0.0));
/// assert_eq!(h.tangent(0.0), Vec3::X);
/// assert_eq!(h.tangent(1.0), Vec3::Y);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Hermite<T: Affine> {
    /// The start point.
    pub p0: T,
    /// The derivative at the start.
    pub m0: T::Diff,
    /// The end point.
    pub p1: T,
    /// The derivative at the end.
    pub m1: T::Diff,
}

impl<T: Affine> Hermite<T> {
    /// The segment from `p0` (with tangent `m0`) to `p1` (with tangent `m1`).
    #[inline(always)]
    pub const fn new(p0: T, m0: T::Diff, p1: T, m1: T::Diff) -> Self {
        Self { p0, m0, p1, m1 }
    }

    /// The point at `t`: `p0` at `t = 0`, `p1` at `t = 1`.
    #[inline]
    pub fn eval(&self, t: f32) -> T {
        let (t2, t3) = (t * t, t * t * t);
        // h00 + h01 = 1, so `p0 + h01·(p1 - p0)` carries both point weights.
        let h10 = t3 - 2.0 * t2 + t;
        let h01 = -2.0 * t3 + 3.0 * t2;
        let h11 = t3 - t2;
        let d = self
            .p1
            .diff(self.p0)
            .scale(h01)
            .add(self.m0.scale(h10))
            .add(self.m1.scale(h11));
        self.p0.offset(d)
    }

    /// The derivative at `t`: `m0` at `t = 0`, `m1` at `t = 1`.
    #[inline]
    pub fn tangent(&self, t: f32) -> T::Diff {
        let t2 = t * t;
        let dh10 = 3.0 * t2 - 4.0 * t + 1.0;
        let dh01 = 6.0 * t - 6.0 * t2;
        let dh11 = 3.0 * t2 - 2.0 * t;
        self.p1
            .diff(self.p0)
            .scale(dh01)
            .add(self.m0.scale(dh10))
            .add(self.m1.scale(dh11))
    }

    /// The same curve as a [`CubicBezier`], whose inner control points are
    /// `p0 + m0/3` and `p1 - m1/3` (for renderers that only draw Béziers).
    ///
    /// ```
    /// use typed_math::{Hermite, Vec2, Screen};
    /// let h = Hermite::new(Vec2::<Screen>::ZERO, Vec2::new(3.0, 0.0), Vec2::new(1.0, 1.0), Vec2::new(0.0, 3.0));
    /// let b = h.to_bezier();
    /// assert_eq!(b.points[1], Vec2::new(1.0, 0.0));
    /// assert!(b.eval(0.3).abs_diff_eq(h.eval(0.3), 1e-6));
    /// ```
    #[inline]
    pub fn to_bezier(&self) -> CubicBezier<T> {
        let third = 1.0 / 3.0;
        CubicBezier::new(
            self.p0,
            self.p0.offset(self.m0.scale(third)),
            self.p1.offset(self.m1.scale(-third)),
            self.p1,
        )
    }
}

impl<T: Affine> Curve<T> for Hermite<T> {
    #[inline]
    fn eval(&self, t: f32) -> T {
        Hermite::eval(self, t)
    }
    #[inline]
    fn tangent(&self, t: f32) -> T::Diff {
        Hermite::tangent(self, t)
    }
}

/// A uniform Catmull–Rom segment: it runs from `points[1]` to `points[2]`,
/// with tangents `(P2 - P0)/2` and `(P3 - P1)/2`.
///
/// Catmull–Rom splines interpolate their control points, which makes them
/// the usual choice for camera paths and animation through given positions;
/// [`CatmullRomSpline`] chains segments through a whole slice.
///
/// ```
/// use typed_math::{CatmullRom, Point3, Vec3, World};
/// let [p0, p1, p2, p3] = [0.0, 1.0, 2.0, 3.0].map(|x| Point3::<World>::new(x, 0.0, 0.0));
/// let seg = CatmullRom::new(p0, p1, p2, p3);
/// assert_eq!(seg.eval(0.0), p1);
/// assert_eq!(seg.eval(1.0), p2);
/// assert_eq!(seg.tangent(0.0), Vec3::X);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct CatmullRom<T> {
    /// The control points; the segment interpolates `points[1]` and
    /// `points[2]`.
    pub points: [T; 4],
}

impl<T: Affine> CatmullRom<T> {
    /// The segment from `p1` to `p2`, shaped by the neighbours `p0` and `p3`.
    #[inline(always)]
    pub const fn new(p0: T, p1: T, p2: T, p3: T) -> Self {
        Self {
            points: [p0, p1, p2, p3],
        }
    }

    /// The equivalent [`Hermite`] segment.
    #[inline]
    pub fn to_hermite(&self) -> Hermite<T> {
        let [p0, p1, p2, p3] = self.points;
        Hermite::new(p1, p2.diff(p0).scale(0.5), p2, p3.diff(p1).scale(0.5))
    }

    /// The point at `t`: `P1` at `t = 0`, `P2` at `t = 1`.
    #[inline]
    pub fn eval(&self, t: f32) -> T {
        self.to_hermite().eval(t)
    }

    /// The derivative at `t`.
    #[inline]
    pub fn tangent(&self, t: f32) -> T::Diff {
        self.to_hermite().tangent(t)
    }
}

impl<T: Affine> Curve<T> for CatmullRom<T> {
    #[inline]
    fn eval(&self, t: f32) -> T {
        CatmullRom::eval(self, t)
    }
    #[inline]
    fn tangent(&self, t: f32) -> T::Diff {
        CatmullRom::tangent(self, t)
    }
}

/// A uniform Catmull–Rom spline through every point of a slice, with the
/// parameter `s` in `[0, len - 1]` passing through `points[i]` at `s = i`.
///
/// The missing neighbours at the two ends are reflections
/// (`P₋₁ = P₀ + (P₀ - P₁)`), so the curve starts and ends moving straight
/// at its neighbour.
///
/// ```
/// use typed_math::{CatmullRomSpline, Point2, Screen};
/// let pts = [(0.0, 0.0), (1.0, 2.0), (3.0, 2.0), (4.0, 0.0)].map(|(x, y)| Point2::<Screen>::new(x, y));
/// let path = CatmullRomSpline::new(&pts).unwrap();
/// assert_eq!(path.segment_count(), 3);
/// assert_eq!(path.eval(0.0), Some(pts[0]));
/// assert_eq!(path.eval(2.0), Some(pts[2]));
/// assert_eq!(path.eval(3.0), Some(pts[3]));
/// assert_eq!(path.eval(10.0), Some(pts[3])); // clamped
/// assert!(path.eval(f32::NAN).is_none());
/// assert!(CatmullRomSpline::<Point2<Screen>>::new(&[]).is_none());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CatmullRomSpline<'a, T> {
    points: &'a [T],
}

impl<'a, T: Affine> CatmullRomSpline<'a, T> {
    /// The spline through `points`, or `None` if the slice is empty.
    #[inline]
    pub fn new(points: &'a [T]) -> Option<Self> {
        (!points.is_empty()).then_some(Self { points })
    }

    /// The points the spline passes through.
    #[inline]
    pub fn points(&self) -> &'a [T] {
        self.points
    }

    /// The number of segments, `len - 1` (zero for a single point).
    #[inline]
    pub fn segment_count(&self) -> usize {
        self.points.len() - 1
    }

    /// Segment `i`, from `points[i]` to `points[i + 1]`, with reflected
    /// neighbours at the ends; `None` if `i` is out of range. A single-point
    /// spline has the one constant segment 0.
    pub fn segment(&self, i: usize) -> Option<CatmullRom<T>> {
        let pts = self.points;
        let n = pts.len();
        if i >= self.segment_count().max(1) {
            return None;
        }
        let p1 = pts[i];
        let p2 = pts[(i + 1).min(n - 1)];
        let p0 = match i.checked_sub(1) {
            Some(j) => pts[j],
            None => p1.offset(p1.diff(p2)),
        };
        let p3 = match pts.get(i + 2) {
            Some(&p) => p,
            None => p2.offset(p2.diff(p1)),
        };
        Some(CatmullRom::new(p0, p1, p2, p3))
    }

    /// The segment containing the global parameter `s` (clamped to
    /// `[0, len - 1]`) and the local parameter within it; `None` for NaN.
    fn locate(&self, s: f32) -> Option<(CatmullRom<T>, f32)> {
        if s.is_nan() {
            return None;
        }
        let last = self.segment_count().max(1) - 1;
        let s = s.clamp(0.0, self.segment_count() as f32);
        // `as` saturates, and the clamp keeps the index in range.
        let i = (s as usize).min(last);
        Some((self.segment(i)?, s - i as f32))
    }

    /// The point at global parameter `s`, which is clamped to
    /// `[0, len - 1]`; `None` if `s` is NaN.
    #[inline]
    pub fn eval(&self, s: f32) -> Option<T> {
        let (seg, t) = self.locate(s)?;
        Some(seg.eval(t))
    }

    /// The derivative with respect to the global parameter at `s` (clamped
    /// like [`eval`](Self::eval)); at an interior knot it is that of the
    /// following segment, which the spline's C¹ continuity makes equal to
    /// the preceding one's. `None` if `s` is NaN.
    #[inline]
    pub fn tangent(&self, s: f32) -> Option<T::Diff> {
        let (seg, t) = self.locate(s)?;
        Some(seg.tangent(t))
    }
}

/// A uniform cubic B-spline segment with control points `points`.
///
/// B-splines are C² continuous but approximate rather than interpolate their
/// control points, which suits smooth camera motion and subdivision-like
/// smoothing. The segment runs from `(P0 + 4P1 + P2)/6` to `(P1 + 4P2 + P3)/6`;
/// chain segments by sliding a window of four over a control polygon.
///
/// ```
/// use typed_math::{BSpline, Point3, World};
/// let [p0, p1, p2, p3] = [0.0, 6.0, 12.0, 18.0].map(|x| Point3::<World>::new(x, 0.0, 0.0));
/// let seg = BSpline::new(p0, p1, p2, p3);
/// assert_eq!(seg.eval(0.0), Point3::new(6.0, 0.0, 0.0));
/// assert_eq!(seg.eval(1.0), Point3::new(12.0, 0.0, 0.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct BSpline<T> {
    /// The control points `P0..P3`.
    pub points: [T; 4],
}

impl<T: Affine> BSpline<T> {
    /// The segment with control points `p0, p1, p2, p3`.
    #[inline(always)]
    pub const fn new(p0: T, p1: T, p2: T, p3: T) -> Self {
        Self {
            points: [p0, p1, p2, p3],
        }
    }

    /// The point at `t` in `[0, 1]`.
    #[inline]
    pub fn eval(&self, t: f32) -> T {
        let [p0, p1, p2, p3] = self.points;
        let s = 1.0 - t;
        let (t2, t3) = (t * t, t * t * t);
        let w0 = s * s * s / 6.0;
        let w2 = (-3.0 * t3 + 3.0 * t2 + 3.0 * t + 1.0) / 6.0;
        let w3 = t3 / 6.0;
        // The weight of P1, (3t³ - 6t² + 4)/6, is what remains.
        combine(p1, [(w0, p0), (w2, p2), (w3, p3)])
    }

    /// The derivative at `t`.
    #[inline]
    pub fn tangent(&self, t: f32) -> T::Diff {
        let [p0, p1, p2, p3] = self.points;
        let s = 1.0 - t;
        let d0 = -0.5 * s * s;
        let d2 = (-3.0 * t * t + 2.0 * t + 1.0) / 2.0;
        let d3 = 0.5 * t * t;
        weighted_diffs(p1, [(d0, p0), (d2, p2), (d3, p3)])
    }

    /// The same segment as a [`CubicBezier`]: the inner Bézier points are at
    /// thirds of `P1P2`, the ends at the B-spline's endpoints.
    #[inline]
    pub fn to_bezier(&self) -> CubicBezier<T> {
        let [p0, p1, p2, p3] = self.points;
        let (b1, b2) = (lerp(p1, p2, 1.0 / 3.0), lerp(p1, p2, 2.0 / 3.0));
        let start = lerp(lerp(p0, p1, 2.0 / 3.0), b1, 0.5);
        let end = lerp(b2, lerp(p2, p3, 1.0 / 3.0), 0.5);
        CubicBezier::new(start, b1, b2, end)
    }
}

impl<T: Affine> Curve<T> for BSpline<T> {
    #[inline]
    fn eval(&self, t: f32) -> T {
        BSpline::eval(self, t)
    }
    #[inline]
    fn tangent(&self, t: f32) -> T::Diff {
        BSpline::tangent(self, t)
    }
}
