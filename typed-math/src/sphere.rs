//! Spheres and ray–sphere intersection.

use crate::ray::impl_geometry_value;
use crate::{Aabb, Dir3, Hit, Point3, Ray, Vec3};

/// A solid ball in frame `F`: the points within `radius` of `center`.
///
/// Spheres are the cheapest bounding volume and the classic ray-tracing
/// primitive. A sphere with a radius that is not positive and finite is
/// degenerate: rays never hit it, and [`contains`](Sphere::contains) and
/// [`signed_distance`](Sphere::signed_distance) then describe the
/// point-distance test literally (a radius-0 sphere contains only its
/// centre; a negative radius contains nothing).
///
/// ```
/// use typed_math::{Point3, Sphere, World};
/// let ball = Sphere::new(Point3::<World>::new(0.0, 1.0, 0.0), 2.0);
/// assert!(ball.contains(Point3::new(0.0, 2.5, 0.0)));
/// assert!(!ball.contains(Point3::new(0.0, 3.5, 0.0)));
/// assert_eq!(ball.signed_distance(Point3::new(0.0, 4.0, 0.0)), 1.0);
/// ```
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(bound = "")
)]
pub struct Sphere<F> {
    /// The centre.
    pub center: Point3<F>,
    /// The radius; positive for a sphere that can be hit.
    pub radius: f32,
}

impl_geometry_value!(Sphere { center, radius });

impl<F> Sphere<F> {
    /// The sphere of `radius` around `center`.
    #[inline(always)]
    pub const fn new(center: Point3<F>, radius: f32) -> Self {
        Self { center, radius }
    }

    /// True if `p` lies inside or on the sphere.
    #[inline]
    pub fn contains(&self, p: Point3<F>) -> bool {
        self.radius >= 0.0 && p.distance_squared(self.center) <= self.radius * self.radius
    }

    /// Distance from the surface: positive outside, negative inside.
    #[inline]
    pub fn signed_distance(&self, p: Point3<F>) -> f32 {
        p.distance(self.center) - self.radius
    }

    /// The smallest axis-aligned box around the sphere.
    ///
    /// ```
    /// use typed_math::{Point3, Sphere, World};
    /// let b = Sphere::new(Point3::<World>::new(1.0, 0.0, 0.0), 1.0).aabb();
    /// assert_eq!((b.min, b.max), (Point3::new(0.0, -1.0, -1.0), Point3::new(2.0, 1.0, 1.0)));
    /// ```
    #[inline]
    pub fn aabb(&self) -> Aabb<F> {
        let r = Vec3::new(self.radius, self.radius, self.radius);
        Aabb::new(self.center - r, self.center + r)
    }
}

impl<F> Ray<F> {
    /// The nearest point at `t ≥ 0` where the ray meets the sphere's
    /// surface: the entry point from outside, the exit point when the origin
    /// is inside. A ray that just grazes the sphere hits it once. `None` on a
    /// miss, a sphere entirely behind the origin, a degenerate sphere, or NaN
    /// input.
    ///
    /// The hit normal points out of the sphere.
    ///
    /// ```
    /// use typed_math::{Dir3, Point3, Ray, Sphere, World};
    /// let ball = Sphere::new(Point3::<World>::ORIGIN, 1.0);
    /// // From inside, the ray hits the far wall.
    /// let hit = Ray::new(Point3::ORIGIN, Dir3::X).intersect_sphere(&ball).unwrap();
    /// assert_eq!((hit.t, hit.normal), (1.0, Dir3::X));
    /// assert!(!hit.is_front_face(&Ray::new(Point3::ORIGIN, Dir3::X)));
    /// // A sphere behind the ray is missed.
    /// assert!(Ray::new(Point3::new(3.0, 0.0, 0.0), Dir3::X).intersect_sphere(&ball).is_none());
    /// ```
    pub fn intersect_sphere(&self, sphere: &Sphere<F>) -> Option<Hit<F>> {
        let r = sphere.radius;
        if !(r > 0.0 && r < f32::INFINITY) {
            return None;
        }
        // With a unit direction the quadratic is t² + 2bt + c = 0. The
        // discriminant is computed as r² minus the squared distance of the
        // closest approach, which keeps its precision for far-away spheres
        // (Ray Tracing Gems, ch. 7).
        let oc = self.origin - sphere.center;
        let b = oc.dot(self.dir.to_vec());
        let closest = oc - self.dir * b;
        let disc = r * r - closest.length_squared();
        if disc.is_nan() || disc < 0.0 {
            return None;
        }
        let h = crate::math::sqrt(disc);
        // The root of larger magnitude is computed without cancellation, the
        // other from Vieta's formula t₀·t₁ = c.
        let q = if b > 0.0 { -b - h } else { -b + h };
        let c = oc.length_squared() - r * r;
        let (t0, t1) = if q == 0.0 { (0.0, 0.0) } else { (c / q, q) };
        let (near, far) = if t0 <= t1 { (t0, t1) } else { (t1, t0) };
        let t = if near >= 0.0 { near } else { far };
        if !crate::ray::is_hit_distance(t) {
            return None;
        }
        let point = self.at(t);
        // At a grazing or tiny hit the rounded point may sit off the surface;
        // the direction from the centre is still the right normal.
        let normal = Dir3::new(point - sphere.center)?;
        Some(Hit { t, point, normal })
    }
}
