//! Rays and the typed hit records that ray intersections return.
//!
//! The intersection routines themselves live next to each shape
//! ([`Plane`](crate::Plane), [`Sphere`](crate::Sphere), [`Aabb`](crate::Aabb),
//! [`Triangle`](crate::Triangle)) as methods on [`Ray`]. Every one of them
//! returns `None` rather than panicking on NaN or infinite input.

use crate::{AffineFrame, Dir3, Mat4, Point3, Rigid, Transform};

/// Implements `Clone`, `Copy`, `PartialEq` and a frame-aware `Debug` for a
/// plain struct generic over a frame `F`, whose fields are all `Copy`.
///
/// `derive` would demand `F: Clone`, `F: PartialEq`, ... of the zero-sized
/// frame tag, which the frame never needs.
macro_rules! impl_geometry_value {
    ($ty:ident { $($field:ident),+ $(,)? }) => {
        impl<F> Clone for $ty<F> {
            #[inline(always)]
            fn clone(&self) -> Self {
                *self
            }
        }
        impl<F> Copy for $ty<F> {}
        impl<F> PartialEq for $ty<F> {
            #[inline]
            fn eq(&self, other: &Self) -> bool {
                true $(&& self.$field == other.$field)+
            }
        }
        impl<F: $crate::Frame> core::fmt::Debug for $ty<F> {
            fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                f.debug_struct(stringify!($ty))
                    $(.field(stringify!($field), &self.$field))+
                    .finish()
            }
        }
    };
}
pub(crate) use impl_geometry_value;

/// A half-line in frame `F`: the points `origin + t·dir` for `t ≥ 0`.
///
/// The direction is a [`Dir3`], so it is unit length by construction and the
/// ray parameter `t` of every hit is a true distance from the origin.
///
/// ```
/// use typed_math::{Dir3, Point3, Ray, World};
/// let ray = Ray::new(Point3::<World>::new(0.0, 1.0, 0.0), Dir3::X);
/// assert_eq!(ray.at(2.0), Point3::new(2.0, 1.0, 0.0));
/// ```
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(bound = "")
)]
pub struct Ray<F> {
    /// Where the ray starts.
    pub origin: Point3<F>,
    /// The unit direction the ray travels in.
    pub dir: Dir3<F>,
}

impl_geometry_value!(Ray { origin, dir });

impl<F> Ray<F> {
    /// A ray from `origin` travelling along `dir`.
    #[inline(always)]
    pub const fn new(origin: Point3<F>, dir: Dir3<F>) -> Self {
        Self { origin, dir }
    }

    /// The ray from `from` through `to` (a camera ray through a pixel, a
    /// shadow ray towards a light), or `None` if the points coincide or are
    /// not finite.
    ///
    /// ```
    /// use typed_math::{Point3, Ray, Vec3, World};
    /// let ray = Ray::through(Point3::<World>::ORIGIN, Point3::new(0.0, 0.0, -4.0)).unwrap();
    /// assert_eq!(ray.dir.to_vec(), Vec3::new(0.0, 0.0, -1.0));
    /// assert!(Ray::through(Point3::<World>::ORIGIN, Point3::ORIGIN).is_none());
    /// ```
    #[inline]
    pub fn through(from: Point3<F>, to: Point3<F>) -> Option<Self> {
        if !from.is_finite() {
            return None;
        }
        Some(Self::new(from, Dir3::new(to - from)?))
    }

    /// The point at distance `t` along the ray.
    #[inline(always)]
    pub fn at(&self, t: f32) -> Point3<F> {
        self.origin + self.dir * t
    }
}

/// Where a ray meets a surface.
///
/// `normal` is the surface's own outward (for closed shapes) or geometric
/// (for planes and triangles) unit normal; it is *not* flipped towards the
/// ray, so `normal.dot(ray.dir) < 0.0` tells a front-face hit from a
/// back-face or inside hit.
///
/// ```
/// use typed_math::{Dir3, Point3, Ray, Sphere, World};
/// let ray = Ray::new(Point3::<World>::new(0.0, 0.0, 5.0), Dir3::NEG_Z);
/// let hit = ray.intersect_sphere(&Sphere::new(Point3::ORIGIN, 1.0)).unwrap();
/// assert_eq!(hit.t, 4.0);
/// assert_eq!(hit.point, Point3::new(0.0, 0.0, 1.0));
/// assert_eq!(hit.normal, Dir3::Z);
/// assert!(hit.is_front_face(&ray));
/// ```
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(bound = "")
)]
pub struct Hit<F> {
    /// Distance along the ray: `ray.at(t) == point` up to rounding; `t ≥ 0`.
    pub t: f32,
    /// The hit position.
    pub point: Point3<F>,
    /// The surface's unit normal at `point`.
    pub normal: Dir3<F>,
}

impl_geometry_value!(Hit { t, point, normal });

/// True for a usable hit distance: finite and `≥ 0` (false for NaN).
#[inline(always)]
pub(crate) fn is_hit_distance(t: f32) -> bool {
    (0.0..f32::INFINITY).contains(&t)
}

impl<F> Hit<F> {
    /// True if the ray arrived against the normal (it hit the outside or
    /// front of the surface), which shading and refraction need to know.
    #[inline]
    pub fn is_front_face(&self, ray: &Ray<F>) -> bool {
        self.normal.dot(ray.dir) < 0.0
    }
}

impl<F> Hit<F> {
    /// The nearer of two hits (smaller `t`; `self` on a tie).
    ///
    /// ```
    /// use typed_math::{Dir3, Point3, Ray, Sphere, World};
    /// let ray = Ray::new(Point3::<World>::ORIGIN, Dir3::Z);
    /// let near = ray.intersect_sphere(&Sphere::new(Point3::new(0.0, 0.0, 3.0), 1.0)).unwrap();
    /// let far = ray.intersect_sphere(&Sphere::new(Point3::new(0.0, 0.0, 9.0), 1.0)).unwrap();
    /// assert_eq!(far.nearer(near), near);
    /// ```
    #[inline]
    pub fn nearer(self, other: Self) -> Self {
        if other.t < self.t { other } else { self }
    }
    /// The nearest of any number of hits, or `None` if there are none:
    /// closest-hit search over a scene without sorting or allocating.
    ///
    /// ```
    /// use typed_math::{Dir3, Hit, Point3, Ray, Sphere, World};
    /// let ray = Ray::new(Point3::<World>::ORIGIN, Dir3::Z);
    /// let spheres = [9.0, 3.0, -5.0].map(|z| Sphere::new(Point3::new(0.0, 0.0, z), 1.0));
    /// let hit = Hit::nearest(spheres.iter().filter_map(|s| ray.intersect_sphere(s))).unwrap();
    /// assert_eq!(hit.t, 2.0);
    /// ```
    #[inline]
    pub fn nearest<I: IntoIterator<Item = Self>>(hits: I) -> Option<Self> {
        hits.into_iter().reduce(Self::nearer)
    }
}

/// A rigid motion moves a ray without changing distances along it.
///
/// ```
/// use typed_math::{Dir3, Model, Point3, Ray, Rigid, Vec3, World};
/// let pose: Rigid<Model, World> = Rigid::translate(Vec3::new(0.0, 0.0, 5.0));
/// let ray = pose * Ray::new(Point3::<Model>::ORIGIN, Dir3::X);
/// assert_eq!(ray, Ray::new(Point3::new(0.0, 0.0, 5.0), Dir3::X));
/// ```
impl<S: AffineFrame, D: AffineFrame> Transform<Ray<S>> for Rigid<S, D> {
    type Output = Ray<D>;
    #[inline(always)]
    fn transform(&self, ray: Ray<S>) -> Ray<D> {
        Ray::new(self.transform(ray.origin), self.transform(ray.dir))
    }
}

/// An affine matrix moves a ray's origin and turns its direction, which is
/// renormalized: under a scale, distances along the new ray differ from
/// those along the old one by the scale factor. `None` if the matrix maps
/// the direction to zero or to a non-finite vector.
///
/// ```
/// use typed_math::{Dir3, Mat4, Model, Point3, Ray, World};
/// let m: Mat4<Model, World> = Mat4::scale(2.0, 2.0, 2.0);
/// let ray = (m * Ray::new(Point3::<Model>::new(1.0, 0.0, 0.0), Dir3::Y)).unwrap();
/// assert_eq!(ray, Ray::new(Point3::new(2.0, 0.0, 0.0), Dir3::Y));
/// assert!((Mat4::<Model, World>::scale(1.0, 0.0, 1.0) * Ray::new(Point3::ORIGIN, Dir3::Y)).is_none());
/// ```
impl<S: AffineFrame, D: AffineFrame> Transform<Ray<S>> for Mat4<S, D> {
    type Output = Option<Ray<D>>;
    #[inline]
    fn transform(&self, ray: Ray<S>) -> Option<Ray<D>> {
        let origin = self.transform(ray.origin);
        Some(Ray::new(
            origin,
            self.transform(ray.dir.to_vec()).normalize()?,
        ))
    }
}
