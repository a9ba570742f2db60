//! Axis-aligned bounding boxes and the ray–box slab test.

use crate::ray::impl_geometry_value;
use crate::{Dir3, Hit, Point3, Ray, Vec3};

/// An axis-aligned box in frame `F`, the points `p` with
/// `min ≤ p ≤ max` component-wise.
///
/// The box with `min > max` on some axis contains nothing; [`Aabb::EMPTY`] is
/// the identity of [`union`](Aabb::union), so bounds of a point set are
/// accumulated by folding from it. Boxes bound meshes, culling volumes and
/// BVH nodes.
///
/// ```
/// use typed_math::{Aabb, Point3, Vec3, World};
/// let pts = [(1.0, 5.0, 0.0), (-1.0, 2.0, 3.0), (0.0, 0.0, 1.0)].map(|(x, y, z)| Point3::<World>::new(x, y, z));
/// let b = Aabb::from_points(pts);
/// assert_eq!((b.min, b.max), (Point3::new(-1.0, 0.0, 0.0), Point3::new(1.0, 5.0, 3.0)));
/// assert_eq!(b.extents(), Vec3::new(2.0, 5.0, 3.0));
/// assert_eq!(b.center(), Some(Point3::new(0.0, 2.5, 1.5)));
/// assert!(b.contains(Point3::new(0.5, 0.5, 0.5)));
/// assert!(Aabb::<World>::from_points([]).is_empty());
/// ```
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(bound = "")
)]
pub struct Aabb<F> {
    /// The corner with the smallest coordinates.
    pub min: Point3<F>,
    /// The corner with the largest coordinates.
    pub max: Point3<F>,
}

impl_geometry_value!(Aabb { min, max });

impl<F> Aabb<F> {
    /// The box that contains nothing: `min = +∞`, `max = -∞`. It is the
    /// identity of [`union`](Self::union) and [`include`](Self::include).
    pub const EMPTY: Self = Self {
        min: Point3::new(f32::INFINITY, f32::INFINITY, f32::INFINITY),
        max: Point3::new(f32::NEG_INFINITY, f32::NEG_INFINITY, f32::NEG_INFINITY),
    };

    /// The box spanned by two opposite corners, in any order.
    #[inline]
    pub fn new(a: Point3<F>, b: Point3<F>) -> Self {
        Self {
            min: a.min(b),
            max: a.max(b),
        }
    }

    /// The tightest box around `points`; [`EMPTY`](Self::EMPTY) if there are
    /// none. NaN coordinates are ignored.
    pub fn from_points<I: IntoIterator<Item = Point3<F>>>(points: I) -> Self {
        points.into_iter().fold(Self::EMPTY, Self::include)
    }

    /// True if the box contains no point (`min > max` on some axis, or a NaN
    /// corner).
    #[inline]
    pub fn is_empty(&self) -> bool {
        let (lo, hi) = (self.min.to_glam(), self.max.to_glam());
        !(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z)
    }

    /// True if `p` lies inside the box or on its boundary.
    #[inline]
    pub fn contains(&self, p: Point3<F>) -> bool {
        let (lo, hi, p) = (self.min.to_glam(), self.max.to_glam(), p.to_glam());
        lo.cmple(p).all() && p.cmple(hi).all()
    }

    /// The smallest box containing both boxes; an empty operand contributes
    /// nothing.
    ///
    /// ```
    /// use typed_math::{Aabb, Point3, World};
    /// let a = Aabb::new(Point3::<World>::ORIGIN, Point3::new(1.0, 1.0, 1.0));
    /// let b = Aabb::new(Point3::new(2.0, 0.0, 0.0), Point3::new(3.0, 1.0, 1.0));
    /// assert_eq!(a.union(&b), Aabb::new(Point3::ORIGIN, Point3::new(3.0, 1.0, 1.0)));
    /// assert_eq!(a.union(&Aabb::EMPTY), a);
    /// ```
    #[inline]
    pub fn union(&self, other: &Self) -> Self {
        if self.is_empty() {
            return *other;
        }
        if other.is_empty() {
            return *self;
        }
        Self {
            min: self.min.min(other.min),
            max: self.max.max(other.max),
        }
    }

    /// The box grown just enough to contain `p` (unchanged for a NaN point).
    #[inline]
    pub fn include(self, p: Point3<F>) -> Self {
        Self {
            min: self.min.min(p),
            max: self.max.max(p),
        }
    }

    /// The centre of the box, or `None` if it is empty.
    #[inline]
    pub fn center(&self) -> Option<Point3<F>> {
        if self.is_empty() {
            None
        } else {
            Some(crate::lerp(self.min, self.max, 0.5))
        }
    }

    /// The full size `max - min` along each axis; zero for an empty box.
    #[inline]
    pub fn extents(&self) -> Vec3<F> {
        if self.is_empty() {
            Vec3::ZERO
        } else {
            self.max - self.min
        }
    }

    /// Half the size along each axis: the "radius" of the box, as used by
    /// centre/half-extent box representations.
    #[inline]
    pub fn half_extents(&self) -> Vec3<F> {
        self.extents() * 0.5
    }
}

impl<F> FromIterator<Point3<F>> for Aabb<F> {
    /// Same as [`Aabb::from_points`].
    fn from_iter<I: IntoIterator<Item = Point3<F>>>(points: I) -> Self {
        Self::from_points(points)
    }
}

/// A ray's passage through an [`Aabb`]: the parameter interval inside the box
/// and the surface hit.
///
/// `t_enter` is negative when the ray starts inside the box; `hit` is then
/// the exit point, otherwise the entry point.
///
/// ```
/// use typed_math::{Aabb, Dir3, Point3, Ray, World};
/// let cube = Aabb::new(Point3::<World>::new(-1.0, -1.0, -1.0), Point3::new(1.0, 1.0, 1.0));
/// let span = Ray::new(Point3::new(-3.0, 0.0, 0.0), Dir3::X).intersect_aabb(&cube).unwrap();
/// assert_eq!((span.t_enter, span.t_exit), (2.0, 4.0));
/// assert_eq!((span.hit.point, span.hit.normal), (Point3::new(-1.0, 0.0, 0.0), Dir3::NEG_X));
/// ```
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(bound = "")
)]
pub struct AabbHit<F> {
    /// Ray parameter where the ray's line enters the box (may be negative).
    pub t_enter: f32,
    /// Ray parameter where the ray leaves the box (`≥ t_enter`, `≥ 0`).
    pub t_exit: f32,
    /// The first surface point at `t ≥ 0`, with the outward face normal.
    pub hit: Hit<F>,
}

impl_geometry_value!(AabbHit {
    t_enter,
    t_exit,
    hit
});

impl<F> Ray<F> {
    /// The slab test: where the ray enters and leaves `aabb`, or `None` if it
    /// misses, the box is behind the origin or empty, or any input is NaN.
    ///
    /// Axis-parallel rays are handled exactly: an axis the ray does not move
    /// along is either always inside its slab or never, and never produces
    /// `0 · ∞`. Rays touching an edge or face count as hits. Boxes may be
    /// unbounded on the far side; a hit point at infinity is a miss.
    ///
    /// ```
    /// use typed_math::{Aabb, Dir3, Point3, Ray, World};
    /// let cube = Aabb::new(Point3::<World>::ORIGIN, Point3::new(1.0, 1.0, 1.0));
    /// // Axis-parallel ray sliding along the top face.
    /// let span = Ray::new(Point3::new(-1.0, 1.0, 0.5), Dir3::X).intersect_aabb(&cube).unwrap();
    /// assert_eq!((span.t_enter, span.t_exit), (1.0, 2.0));
    /// // Origin inside: the hit is the exit face.
    /// let inside = Ray::new(Point3::new(0.5, 0.5, 0.5), Dir3::Y).intersect_aabb(&cube).unwrap();
    /// assert_eq!((inside.hit.t, inside.hit.normal), (0.5, Dir3::Y));
    /// assert!(Ray::new(Point3::new(-1.0, 2.0, 0.5), Dir3::X).intersect_aabb(&cube).is_none());
    /// ```
    pub fn intersect_aabb(&self, aabb: &Aabb<F>) -> Option<AabbHit<F>> {
        if aabb.is_empty() || !self.origin.is_finite() {
            return None;
        }
        let o = self.origin.to_glam().to_array();
        let d = self.dir.to_glam().to_array();
        let lo = aabb.min.to_glam().to_array();
        let hi = aabb.max.to_glam().to_array();
        let (mut t_enter, mut t_exit) = (f32::NEG_INFINITY, f32::INFINITY);
        let (mut enter_axis, mut exit_axis) = (None, None);
        for axis in 0..3 {
            let inv = 1.0 / d[axis];
            if inv.is_infinite() {
                // Parallel to this slab (a zero or subnormal component): no
                // constraint on t, but the origin must already be between
                // the planes.
                if !(lo[axis] <= o[axis] && o[axis] <= hi[axis]) {
                    return None;
                }
                continue;
            }
            let (mut near, mut far) = ((lo[axis] - o[axis]) * inv, (hi[axis] - o[axis]) * inv);
            // NaN comes only from NaN input: `0 · ∞` is excluded above.
            if near.is_nan() || far.is_nan() {
                return None;
            }
            if near > far {
                core::mem::swap(&mut near, &mut far);
            }
            if near > t_enter {
                t_enter = near;
                enter_axis = Some(axis);
            }
            if far < t_exit {
                t_exit = far;
                exit_axis = Some(axis);
            }
        }
        if !(t_enter <= t_exit && t_exit >= 0.0) {
            return None;
        }
        let (t, axis, sign) = if t_enter >= 0.0 {
            (t_enter, enter_axis?, -1.0)
        } else {
            (t_exit, exit_axis?, 1.0)
        };
        if !crate::ray::is_hit_distance(t) {
            return None;
        }
        let normal = axis_dir(axis, sign * d[axis]);
        Some(AabbHit {
            t_enter,
            t_exit,
            hit: Hit {
                t,
                point: self.at(t),
                normal,
            },
        })
    }
}

/// The unit axis `axis` pointing with the sign of `s`.
#[inline]
fn axis_dir<F>(axis: usize, s: f32) -> Dir3<F> {
    match (axis, s > 0.0) {
        (0, true) => Dir3::X,
        (0, false) => Dir3::NEG_X,
        (1, true) => Dir3::Y,
        (1, false) => Dir3::NEG_Y,
        (2, true) => Dir3::Z,
        _ => Dir3::NEG_Z,
    }
}
