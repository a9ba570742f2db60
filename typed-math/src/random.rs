//! Random typed values through [`rand`] (feature `rand`): each sampler is a
//! [`rand::distr::Distribution`] of a typed value, so the frame of what comes
//! out is the frame of what went in.
//!
//! ```
//! use rand::distr::Distribution;
//! use rand::SeedableRng;
//! use typed_math::random::{InSphere, UnitDirections};
//! use typed_math::{Dir3, Point3, Sphere, World};
//!
//! let mut rng = rand::rngs::StdRng::seed_from_u64(7);
//! let ball = InSphere(Sphere { center: Point3::<World>::new(0.0, 1.0, 0.0), radius: 2.0 });
//! let p: Point3<World> = ball.sample(&mut rng);
//! assert!(p.distance(Point3::new(0.0, 1.0, 0.0)) <= 2.0);
//! let d: Dir3<World> = UnitDirections.sample(&mut rng);
//! assert!((d.to_vec().length() - 1.0).abs() < 1e-6);
//! ```

use rand::distr::Distribution;
use rand::{Rng, RngExt};

use crate::math as F;
use crate::{Aabb, Color, Dir3, LinearRgb, Point3, Rotation, Sphere, Vec3};

const TAU: f32 = core::f32::consts::TAU;

/// Uniform in [0, 1).
fn unit<R: Rng + ?Sized>(rng: &mut R) -> f32 {
    rng.random::<f32>()
}

/// A uniformly random unit vector: z uniform in [−1, 1] and the azimuth
/// uniform (Archimedes' hat-box theorem), so no rejection loop.
fn unit_vector<R: Rng + ?Sized>(rng: &mut R) -> glam::Vec3 {
    let z = 1.0 - 2.0 * unit(rng);
    let phi = TAU * unit(rng);
    let r = F::sqrt((1.0 - z * z).max(0.0));
    glam::Vec3::new(r * F::cos(phi), r * F::sin(phi), z)
}

/// Points uniformly distributed in an axis-aligned box (an empty box gives
/// its `min` corner).
#[derive(Clone, Copy)]
pub struct InBox<F>(pub Aabb<F>);

impl<Fr> Distribution<Point3<Fr>> for InBox<Fr> {
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> Point3<Fr> {
        let (min, max) = (self.0.min.to_glam(), self.0.max.to_glam());
        let size = (max - min).max(glam::Vec3::ZERO);
        let t = glam::Vec3::new(unit(rng), unit(rng), unit(rng));
        Point3::from_glam(min + size * t)
    }
}

/// Points uniformly distributed in the volume of a ball: a uniform
/// direction at radius `R·∛u`, so that the density is the same everywhere.
#[derive(Clone, Copy)]
pub struct InSphere<F>(pub Sphere<F>);

impl<Fr> Distribution<Point3<Fr>> for InSphere<Fr> {
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> Point3<Fr> {
        let r = self.0.radius.max(0.0) * F::powf(unit(rng), 1.0 / 3.0);
        self.0.center + Vec3::from_glam(unit_vector(rng) * r)
    }
}

/// Points uniformly distributed on the surface of a sphere.
#[derive(Clone, Copy)]
pub struct OnSphere<F>(pub Sphere<F>);

impl<Fr> Distribution<Point3<Fr>> for OnSphere<Fr> {
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> Point3<Fr> {
        self.0.center + Vec3::from_glam(unit_vector(rng) * self.0.radius.max(0.0))
    }
}

/// Unit directions uniformly distributed over the sphere of directions.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct UnitDirections;

impl<Fr> Distribution<Dir3<Fr>> for UnitDirections {
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> Dir3<Fr> {
        // Never `None`: the vector has unit length up to rounding.
        Dir3::from_glam(unit_vector(rng)).unwrap_or(Dir3::Z)
    }
}

/// Rotations uniformly distributed over SO(3) (Haar measure), by
/// Shoemake's method of uniform unit quaternions.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct UniformRotations;

impl<Fr> Distribution<Rotation<Fr>> for UniformRotations {
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> Rotation<Fr> {
        let (u1, u2, u3) = (unit(rng), unit(rng), unit(rng));
        let (a, b) = (F::sqrt(1.0 - u1), F::sqrt(u1));
        let q = glam::Quat::from_xyzw(
            a * F::sin(TAU * u2),
            a * F::cos(TAU * u2),
            b * F::sin(TAU * u3),
            b * F::cos(TAU * u3),
        );
        Rotation::from_glam(q).unwrap_or(Rotation::IDENTITY)
    }
}

/// Linear colours with each channel uniform in [0, 1).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct UniformColors;

impl Distribution<Color<LinearRgb>> for UniformColors {
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> Color<LinearRgb> {
        Color::<LinearRgb>::new(unit(rng), unit(rng), unit(rng))
    }
}

macro_rules! debug_sampler {
    ($($name:ident),*) => {$(
        impl<Fr: crate::Frame> core::fmt::Debug for $name<Fr> {
            fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                f.debug_tuple(stringify!($name)).field(&self.0).finish()
            }
        }
    )*};
}
debug_sampler!(InBox, InSphere, OnSphere);
