//! Triangles and Möller–Trumbore ray–triangle intersection.

use crate::ray::impl_geometry_value;
use crate::{Aabb, Dir3, Hit, Plane, Point3, Ray, Vec3};

/// A triangle in frame `F`, wound counter-clockwise when seen from the side
/// its [`normal`](Triangle::normal) points to.
///
/// A triangle whose vertices are (nearly) collinear or coincide — the sine
/// of the angle at `a` below 10⁻⁶, or an area that underflows `f32` — is
/// degenerate: it has no normal, no barycentric coordinates and is never hit.
///
/// ```
/// use typed_math::{Dir3, Point3, Triangle, World};
/// let tri = Triangle::new(
///     Point3::<World>::new(0.0, 0.0, 0.0),
///     Point3::new(2.0, 0.0, 0.0),
///     Point3::new(0.0, 2.0, 0.0),
/// );
/// assert_eq!(tri.normal(), Some(Dir3::Z));
/// assert_eq!(tri.area(), 2.0);
/// assert_eq!(tri.barycentric(Point3::new(1.0, 0.5, 0.0)), Some((0.5, 0.25)));
/// assert_eq!(tri.point_at(0.5, 0.25), Point3::new(1.0, 0.5, 0.0));
/// ```
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(bound = "")
)]
pub struct Triangle<F> {
    /// The corners `a, b, c`, in winding order.
    pub vertices: [Point3<F>; 3],
}

impl_geometry_value!(Triangle { vertices });

/// Smallest `sin²` of the angle between the two edges at `a` for a triangle
/// to count as non-degenerate. Below it the normal's direction is dominated
/// by rounding error.
const DEGENERATE_SIN2: f32 = 1e-12;

/// The edges of a triangle scaled by `k` (a power of two), and their cross
/// product; see [`Triangle::frame`].
struct TriangleFrame<F> {
    e1: Vec3<F>,
    e2: Vec3<F>,
    n: Vec3<F>,
    k: f32,
    /// `1 / k`, exact.
    inv_k: f32,
}

/// A power of two `k` with `m · k` in `[1, 2)` (clamped to the normal range
/// of `f32`), for a finite `m > 0`: multiplying by it is exact.
#[inline]
fn pow2_reciprocal(m: f32) -> f32 {
    let exponent = (m.to_bits() >> 23) & 0xff;
    f32::from_bits((254u32.saturating_sub(exponent)).clamp(1, 254) << 23)
}

impl<F> Triangle<F> {
    /// The triangle with corners `a, b, c`.
    #[inline(always)]
    pub const fn new(a: Point3<F>, b: Point3<F>, c: Point3<F>) -> Self {
        Self {
            vertices: [a, b, c],
        }
    }

    /// The edges `b - a`, `c - a` multiplied by a power of two `k`, their
    /// cross product, and `k` itself; `None` if the triangle is degenerate
    /// or not finite.
    ///
    /// `k` is one unless the squared lengths of the edges would overflow or
    /// underflow `f32` (sides beyond about 10⁹ or below about 10⁻⁹); then the
    /// edges are rescaled to about unit length first, exactly, so every
    /// triangle with finite edges is handled at its own scale. Lengths
    /// computed from the scaled edges are divided by `k` again.
    #[inline]
    fn frame(&self) -> Option<TriangleFrame<F>> {
        let [a, b, c] = self.vertices;
        let (e1, e2) = (b - a, c - a);
        let n = e1.cross(e2);
        let scale = e1.length_squared() * e2.length_squared();
        if (f32::MIN_POSITIVE..f32::INFINITY).contains(&scale) {
            // `!(... > ...)` also rejects NaN.
            let n2 = n.length_squared();
            if !(n2 > DEGENERATE_SIN2 * scale && n2 < f32::INFINITY) {
                return None;
            }
            return Some(TriangleFrame {
                e1,
                e2,
                n,
                k: 1.0,
                inv_k: 1.0,
            });
        }
        Self::frame_rescaled(e1, e2)
    }

    /// The slow path of [`frame`](Self::frame), for edges whose squared
    /// lengths leave the normal range of `f32`. Inlined rather than a
    /// `#[cold]` call: the call alone cost ray–triangle 2.3× the time of a
    /// plain glam Möller–Trumbore, inlined 1.2–1.3× (`zero_cost` bench,
    /// `ray_triangle_256k`).
    #[inline(always)]
    fn frame_rescaled(e1: Vec3<F>, e2: Vec3<F>) -> Option<TriangleFrame<F>> {
        if !(e1.is_finite() && e2.is_finite()) {
            return None;
        }
        let m = e1.0.abs().max_element().max(e2.0.abs().max_element());
        if m == 0.0 {
            return None;
        }
        let k = pow2_reciprocal(m);
        let (e1, e2) = (e1 * k, e2 * k);
        let n = e1.cross(e2);
        let n2 = n.length_squared();
        let scale = e1.length_squared() * e2.length_squared();
        let not_degenerate = n2 > DEGENERATE_SIN2 * scale;
        if !not_degenerate {
            return None;
        }
        Some(TriangleFrame {
            e1,
            e2,
            n,
            k,
            inv_k: 1.0 / k,
        })
    }

    /// The unit normal by the right-hand rule, `(b - a) × (c - a)`
    /// normalized; `None` if the triangle is degenerate.
    #[inline]
    pub fn normal(&self) -> Option<Dir3<F>> {
        Dir3::new(self.frame()?.n)
    }

    /// The plane the triangle lies in, oriented like [`normal`](Self::normal).
    #[inline]
    pub fn plane(&self) -> Option<Plane<F>> {
        Some(Plane::from_point_normal(self.vertices[0], self.normal()?))
    }

    /// The area (half the cross product's length): zero when the vertices
    /// are collinear, tiny for the slivers that [`normal`](Triangle::normal)
    /// already treats as degenerate.
    #[inline]
    pub fn area(&self) -> f32 {
        let [a, b, c] = self.vertices;
        0.5 * (b - a).cross(c - a).length()
    }

    /// The centre of mass, the average of the three corners.
    #[inline]
    pub fn centroid(&self) -> Point3<F> {
        self.point_at(1.0 / 3.0, 1.0 / 3.0)
    }

    /// The point with barycentric coordinates `(1 - u - v, u, v)`, i.e.
    /// `a + u·(b - a) + v·(c - a)`; see [`barycentric`](crate::barycentric).
    #[inline]
    pub fn point_at(&self, u: f32, v: f32) -> Point3<F> {
        let [a, b, c] = self.vertices;
        crate::barycentric(a, b, c, u, v)
    }

    /// The barycentric coordinates `(u, v)` of `p` projected onto the
    /// triangle's plane, in the convention of [`point_at`](Self::point_at):
    /// the weight of `b` and of `c`; the weight of `a` is `1 - u - v`. The
    /// point is inside the triangle when `u ≥ 0`, `v ≥ 0` and `u + v ≤ 1`.
    /// `None` for a degenerate triangle or a non-finite result.
    ///
    /// Interpolate vertex attributes with the crate-level
    /// [`barycentric`](crate::barycentric) and these `(u, v)`.
    #[inline]
    pub fn barycentric(&self, p: Point3<F>) -> Option<(f32, f32)> {
        let TriangleFrame { e1, e2, n, k, .. } = self.frame()?;
        let ap = (p - self.vertices[0]) * k;
        let inv = 1.0 / n.length_squared();
        // ap = u·e1 + v·e2 (+ a normal part), so ap × e2 = u·n and
        // e1 × ap = v·n.
        let u = ap.cross(e2).dot(n) * inv;
        let v = e1.cross(ap).dot(n) * inv;
        (u.is_finite() && v.is_finite()).then_some((u, v))
    }

    /// The smallest axis-aligned box around the triangle.
    #[inline]
    pub fn aabb(&self) -> Aabb<F> {
        Aabb::from_points(self.vertices)
    }
}

/// A ray–triangle hit together with the barycentric coordinates of the hit
/// point, which interpolate per-vertex attributes (normals, UVs, colours).
///
/// ```
/// use typed_math::{barycentric, Culling, Dir3, Point3, Ray, Triangle, Vec3, World};
/// let tri = Triangle::new(Point3::<World>::ORIGIN, Point3::new(1.0, 0.0, 0.0), Point3::new(0.0, 1.0, 0.0));
/// let ray = Ray::new(Point3::new(0.25, 0.5, 1.0), Dir3::NEG_Z);
/// let hit = ray.intersect_triangle(&tri, Culling::BackFaces).unwrap();
/// assert_eq!((hit.u, hit.v), (0.25, 0.5));
/// // Interpolate a per-vertex colour (a linear type) at the hit.
/// let [ca, cb, cc] = [Vec3::<World>::X, Vec3::Y, Vec3::Z];
/// assert_eq!(barycentric(ca, cb, cc, hit.u, hit.v), Vec3::new(0.25, 0.25, 0.5));
/// ```
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(bound = "")
)]
pub struct TriangleHit<F> {
    /// Where and at what distance the ray met the triangle, with the
    /// triangle's geometric normal.
    pub hit: Hit<F>,
    /// Barycentric weight of the second vertex `b`.
    pub u: f32,
    /// Barycentric weight of the third vertex `c`.
    pub v: f32,
}

impl_geometry_value!(TriangleHit { hit, u, v });

/// Whether a ray–triangle test sees triangles from behind.
///
/// ```
/// use typed_math::{Culling, Dir3, Point3, Ray, Triangle, World};
/// // Counter-clockwise seen from +z, so its front faces +z.
/// let tri = Triangle::new(Point3::<World>::ORIGIN, Point3::new(1.0, 0.0, 0.0), Point3::new(0.0, 1.0, 0.0));
/// let from_front = Ray::new(Point3::new(0.2, 0.2, 1.0), Dir3::NEG_Z);
/// let from_back = Ray::new(Point3::new(0.2, 0.2, -1.0), Dir3::Z);
/// assert!(from_front.intersect_triangle(&tri, Culling::BackFaces).is_some());
/// assert!(from_back.intersect_triangle(&tri, Culling::BackFaces).is_none());
/// assert!(from_back.intersect_triangle(&tri, Culling::DoubleSided).is_some());
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Culling {
    /// Both sides of a triangle are hit (glass, foliage, shadow rays through
    /// open meshes).
    DoubleSided,
    /// Only front faces — counter-clockwise as seen from the ray origin —
    /// are hit; closed meshes skip about half their triangles.
    BackFaces,
}

/// Smallest `|cos|` of the angle between the ray and the triangle's plane
/// normal for a hit; below it the ray runs (nearly) inside the plane.
const PARALLEL_COS: f32 = 1e-7;

impl<F> Ray<F> {
    /// Möller–Trumbore ray–triangle intersection: the hit at `t ≥ 0` with
    /// its barycentric coordinates, edges and corners included.
    ///
    /// `None` on a miss, a triangle behind the origin, a ray parallel to the
    /// triangle's plane, a back face under [`Culling::BackFaces`], a
    /// degenerate triangle, or NaN input. The hit normal is the geometric
    /// normal [`Triangle::normal`], whichever side was hit.
    ///
    /// ```
    /// use typed_math::{Culling, Dir3, Point3, Ray, Triangle, World};
    /// let tri = Triangle::new(Point3::<World>::ORIGIN, Point3::new(1.0, 0.0, 0.0), Point3::new(0.0, 1.0, 0.0));
    /// let from_below = Ray::new(Point3::new(0.2, 0.2, -1.0), Dir3::Z);
    /// assert!(from_below.intersect_triangle(&tri, Culling::BackFaces).is_none());
    /// let hit = from_below.intersect_triangle(&tri, Culling::DoubleSided).unwrap();
    /// assert_eq!((hit.hit.t, hit.hit.normal), (1.0, Dir3::Z));
    /// ```
    pub fn intersect_triangle(
        &self,
        triangle: &Triangle<F>,
        culling: Culling,
    ) -> Option<TriangleHit<F>> {
        let TriangleFrame {
            e1,
            e2,
            n,
            k,
            inv_k,
        } = triangle.frame()?;
        let d = self.dir.to_vec();
        let p = d.cross(e2);
        // det = e1 · (d × e2) = -d · n: positive for a front face.
        let det = e1.dot(p);
        let threshold = PARALLEL_COS * n.length();
        let facing = match culling {
            Culling::BackFaces => det > threshold,
            Culling::DoubleSided => det.abs() > threshold,
        };
        if !facing {
            return None;
        }
        let inv = 1.0 / det;
        // Scaled like the edges, so u and v are unchanged and t comes out
        // multiplied by k.
        let s = (self.origin - triangle.vertices[0]) * k;
        let u = s.dot(p) * inv;
        if !(0.0..=1.0).contains(&u) {
            return None;
        }
        let q = s.cross(e1);
        let v = d.dot(q) * inv;
        if !(v >= 0.0 && u + v <= 1.0) {
            return None;
        }
        let t = e2.dot(q) * inv * inv_k;
        if !crate::ray::is_hit_distance(t) {
            return None;
        }
        Some(TriangleHit {
            hit: Hit {
                t,
                point: self.at(t),
                normal: Dir3::new(n)?,
            },
            u,
            v,
        })
    }
}
