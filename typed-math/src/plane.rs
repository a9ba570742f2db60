//! Infinite planes and ray–plane intersection.

use crate::ray::impl_geometry_value;
use crate::{Dir3, Hit, Point3, Ray};

/// The plane `{ p : normal · p = offset }` in frame `F`, with a unit normal.
///
/// A unit normal makes [`signed_distance`](Plane::signed_distance) a true
/// distance, positive on the side the normal points to.
///
/// ```
/// use typed_math::{Dir3, Plane, Point3, World};
/// let floor = Plane::from_point_normal(Point3::<World>::new(0.0, 1.0, 0.0), Dir3::Y);
/// assert_eq!(floor.signed_distance(Point3::new(5.0, 3.0, -2.0)), 2.0);
/// assert_eq!(floor.project(Point3::new(5.0, 3.0, -2.0)), Point3::new(5.0, 1.0, -2.0));
/// ```
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(bound = "")
)]
pub struct Plane<F> {
    /// The unit normal; it points to the positive side.
    pub normal: Dir3<F>,
    /// Signed distance of the plane from the origin of `F`, along `normal`.
    pub offset: f32,
}

impl_geometry_value!(Plane { normal, offset });

impl<F> Plane<F> {
    /// The plane with the given unit normal at signed distance `offset` from
    /// the origin.
    #[inline(always)]
    pub const fn new(normal: Dir3<F>, offset: f32) -> Self {
        Self { normal, offset }
    }

    /// The plane through `point` perpendicular to `normal`.
    #[inline]
    pub fn from_point_normal(point: Point3<F>, normal: Dir3<F>) -> Self {
        Self::new(normal, point.to_vec().dot(normal.to_vec()))
    }

    /// The plane through three points, with the normal given by the
    /// right-hand rule (counter-clockwise `a, b, c` seen from the positive
    /// side); `None` if the points are collinear, coincide or are not finite.
    ///
    /// ```
    /// use typed_math::{Dir3, Plane, Point3, World};
    /// let [a, b, c] = [(0.0, 0.0, 2.0), (1.0, 0.0, 2.0), (0.0, 1.0, 2.0)].map(|(x, y, z)| Point3::<World>::new(x, y, z));
    /// let plane = Plane::from_points(a, b, c).unwrap();
    /// assert_eq!(plane.normal, Dir3::Z);
    /// assert_eq!(plane.offset, 2.0);
    /// assert!(Plane::from_points(a, a, c).is_none());
    /// ```
    #[inline]
    pub fn from_points(a: Point3<F>, b: Point3<F>, c: Point3<F>) -> Option<Self> {
        let normal = crate::Triangle::new(a, b, c).normal()?;
        Some(Self::from_point_normal(a, normal))
    }

    /// Signed distance from the plane: positive on the side `normal` points
    /// to, negative behind, zero on the plane.
    #[inline]
    pub fn signed_distance(&self, p: Point3<F>) -> f32 {
        p.to_vec().dot(self.normal.to_vec()) - self.offset
    }

    /// The point of the plane closest to `p` (orthogonal projection).
    #[inline]
    pub fn project(&self, p: Point3<F>) -> Point3<F> {
        p - self.normal * self.signed_distance(p)
    }

    /// The same plane with the opposite orientation (the sides swap).
    #[inline]
    pub fn flip(&self) -> Self {
        Self::new(-self.normal, -self.offset)
    }
}

impl<F> Ray<F> {
    /// Where the ray crosses `plane`, from either side; `None` if the ray is
    /// parallel to the plane (including lying in it), points away from it,
    /// or any input is NaN or infinite.
    ///
    /// The hit normal is the plane's own normal, not flipped towards the ray.
    ///
    /// ```
    /// use typed_math::{Dir3, Plane, Point3, Ray, World};
    /// let floor = Plane::<World>::new(Dir3::Y, 0.0);
    /// let down = Ray::new(Point3::new(1.0, 2.0, 3.0), Dir3::NEG_Y);
    /// let hit = down.intersect_plane(&floor).unwrap();
    /// assert_eq!((hit.t, hit.point), (2.0, Point3::new(1.0, 0.0, 3.0)));
    /// assert!(Ray::new(Point3::new(1.0, 2.0, 3.0), Dir3::Y).intersect_plane(&floor).is_none());
    /// assert!(Ray::new(Point3::new(1.0, 2.0, 3.0), Dir3::X).intersect_plane(&floor).is_none());
    /// ```
    pub fn intersect_plane(&self, plane: &Plane<F>) -> Option<Hit<F>> {
        let denom = plane.normal.dot(self.dir);
        if denom == 0.0 || !self.origin.is_finite() {
            return None;
        }
        let t = -plane.signed_distance(self.origin) / denom;
        // Also rejects NaN (from a NaN offset) and infinity (a denominator
        // that underflowed).
        if !crate::ray::is_hit_distance(t) {
            return None;
        }
        Some(Hit {
            t,
            point: self.at(t),
            normal: plane.normal,
        })
    }
}
