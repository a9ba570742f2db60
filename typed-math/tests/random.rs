//! The random samplers are unbiased: means, radius distributions and
//! histograms that a biased sampler would fail, with fixed seeds and
//! tolerances of several standard errors.
#![cfg(feature = "rand")]

use rand::SeedableRng;
use rand::distr::Distribution;
use rand::rngs::StdRng;
use typed_math::random::{
    InBox, InSphere, OnSphere, UniformColors, UniformRotations, UnitDirections,
};
use typed_math::{Aabb, Color, Dir3, LinearRgb, Point3, Rotation, Sphere, Vec3, World};

const N: usize = 40_000;

fn rng() -> StdRng {
    StdRng::seed_from_u64(20261216)
}

/// Counts of `values` (in [0, 1)) in `bins` equal bins, each checked to be
/// within 5 standard errors of N / bins.
fn assert_uniform(values: impl Iterator<Item = f32>, bins: usize, what: &str) {
    let mut counts = vec![0usize; bins];
    let mut n = 0;
    for v in values {
        assert!((0.0..=1.0).contains(&v), "{what}: {v} outside [0, 1]");
        counts[((v * bins as f32) as usize).min(bins - 1)] += 1;
        n += 1;
    }
    let p = 1.0 / bins as f64;
    let expected = n as f64 * p;
    let sigma = (n as f64 * p * (1.0 - p)).sqrt();
    for (i, &c) in counts.iter().enumerate() {
        assert!(
            (c as f64 - expected).abs() < 5.0 * sigma,
            "{what}: bin {i} has {c}, expected {expected:.0} ± {:.0}",
            5.0 * sigma
        );
    }
}

#[test]
fn points_in_a_box_are_uniform_in_each_axis() {
    let bounds = Aabb::new(
        Point3::<World>::new(-1.0, 2.0, 10.0),
        Point3::new(3.0, 2.5, 30.0),
    );
    let points: Vec<_> = InBox(bounds).sample_iter(rng()).take(N).collect();
    assert!(points.iter().all(|p| bounds.contains(*p)));
    let (min, size) = (bounds.min.to_glam(), bounds.extents().to_glam());
    for axis in 0..3 {
        assert_uniform(
            points
                .iter()
                .map(|p| (p.to_glam()[axis] - min[axis]) / size[axis]),
            10,
            "box axis",
        );
    }
}

#[test]
fn points_in_a_ball_have_the_volume_radius_law() {
    // Uniform in volume: P(r < R·s) = s³, so (r/R)³ is uniform in [0, 1];
    // a sampler that took r uniform would pile points near the centre.
    let ball = Sphere {
        center: Point3::<World>::new(1.0, -2.0, 0.5),
        radius: 3.0,
    };
    let points: Vec<_> = InSphere(ball).sample_iter(rng()).take(N).collect();
    assert_uniform(
        points
            .iter()
            .map(|p| (p.distance(ball.center) / ball.radius).powi(3)),
        10,
        "ball radius³",
    );
    // Direction uniform: the mean offset vanishes, cos θ is uniform.
    let mean = points
        .iter()
        .fold(Vec3::<World>::ZERO, |acc, p| acc + (*p - ball.center))
        / N as f32;
    assert!(mean.length() < 0.05, "mean offset {mean:?}");
    assert_uniform(
        points.iter().map(|p| {
            let d = (*p - ball.center).to_glam();
            (d.z / d.length() + 1.0) / 2.0
        }),
        10,
        "ball cos θ",
    );
}

#[test]
fn points_on_a_sphere_lie_on_it_uniformly() {
    let s = Sphere {
        center: Point3::<World>::new(0.0, 0.0, -4.0),
        radius: 0.5,
    };
    let points: Vec<_> = OnSphere(s).sample_iter(rng()).take(N).collect();
    assert!(
        points
            .iter()
            .all(|p| (p.distance(s.center) - 0.5).abs() < 1e-5)
    );
    for axis in 0..3 {
        assert_uniform(
            points
                .iter()
                .map(|p| ((*p - s.center).to_glam()[axis] / 0.5 + 1.0) / 2.0),
            10,
            "sphere coordinate",
        );
    }
}

#[test]
fn unit_directions_are_unit_and_uniform() {
    let dirs: Vec<Dir3<World>> = UnitDirections.sample_iter(rng()).take(N).collect();
    assert!(
        dirs.iter()
            .all(|d| (d.to_vec().length() - 1.0).abs() < 1e-6)
    );
    // Archimedes: each coordinate of a uniform unit vector is uniform in [−1, 1].
    for axis in 0..3 {
        assert_uniform(
            dirs.iter().map(|d| (d.to_glam()[axis] + 1.0) / 2.0),
            10,
            "direction",
        );
    }
}

#[test]
fn rotations_are_uniform() {
    // A uniform rotation takes a fixed vector to a uniform direction, and
    // its angle θ has density (1 − cos θ)/π: (θ − sin θ)/π is uniform.
    let rotations: Vec<Rotation<World>> = UniformRotations.sample_iter(rng()).take(N).collect();
    for axis in 0..3 {
        assert_uniform(
            rotations
                .iter()
                .map(|r| ((*r * Vec3::<World>::X).to_glam()[axis] + 1.0) / 2.0),
            10,
            "rotated x",
        );
    }
    assert_uniform(
        rotations.iter().map(|r| {
            let t = r.angle().as_rads();
            (t - t.sin()) / core::f32::consts::PI
        }),
        10,
        "rotation angle",
    );
}

#[test]
fn colours_are_uniform_per_channel() {
    let colours: Vec<Color<LinearRgb>> = UniformColors.sample_iter(rng()).take(N).collect();
    for c in 0..3 {
        assert_uniform(colours.iter().map(|x| x.to_array()[c]), 10, "channel");
    }
}
