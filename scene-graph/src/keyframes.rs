//! Keyframe tracks: values at times, sampled between the keys.

use typed_math::{Affine, Angle, CatmullRom, Orientation, Point3, Vec3, lerp};

use crate::AnimationError;

/// The most keys one track holds, so that a track's memory is bounded.
pub const MAX_KEYS: usize = 1 << 20;

/// What happens outside a track's time range.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Playback {
    /// Hold the first value before the first key and the last after the last.
    #[default]
    Clamp,
    /// Repeat the track with its duration as period (a looping track
    /// should end on the value it starts with).
    Loop,
}

/// How a track moves between two keys.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Interpolation {
    /// Hold each key's value until the next key.
    Step,
    /// Straight from key to key: `lerp`, which is slerp for orientations.
    #[default]
    Linear,
    /// A uniform Catmull–Rom spline through the keys (C¹ in the key index;
    /// the neighbours at the ends are reflected, or wrapped when the track
    /// loops). With unevenly spaced key times the speed jumps at keys.
    CatmullRom,
}

/// A value that keyframes can hold: affine (so it interpolates) and
/// checkable for NaN and infinity.
pub trait Keyable: Affine {
    /// True if no component is NaN or infinite.
    fn is_finite_value(&self) -> bool;
}

impl<F> Keyable for Point3<F> {
    fn is_finite_value(&self) -> bool {
        self.is_finite()
    }
}
impl<F> Keyable for Vec3<F> {
    fn is_finite_value(&self) -> bool {
        self.is_finite()
    }
}
/// Orientations are unit quaternions by construction; they interpolate by
/// slerp.
impl<F> Keyable for Orientation<F> {
    fn is_finite_value(&self) -> bool {
        true
    }
}
/// Plain glam vectors, e.g. per-axis scale factors (which belong to no
/// frame).
impl Keyable for glam::Vec3 {
    fn is_finite_value(&self) -> bool {
        self.is_finite()
    }
}
impl Keyable for f32 {
    fn is_finite_value(&self) -> bool {
        f32::is_finite(*self)
    }
}
impl Keyable for Angle {
    fn is_finite_value(&self) -> bool {
        self.as_rads().is_finite()
    }
}

/// Values of type `T` at strictly increasing times in seconds.
///
/// ```
/// use scene_graph::{Interpolation, Keyframes, Playback};
/// use typed_math::{degs, lerp, Dir3, Orientation, Rotation, World};
///
/// let a = Orientation::<World>::IDENTITY;
/// let b = a + Rotation::about(Dir3::Y, degs(90.0));
/// let turn = Keyframes::new([(0.0, a), (2.0, b)], Interpolation::Linear)?;
/// let half = turn.sample(1.0, Playback::Clamp)?; // slerp
/// assert!(half.abs_diff_eq(lerp(a, b, 0.5), degs(1e-3)));
/// assert!(turn.sample(5.0, Playback::Clamp)?.abs_diff_eq(b, degs(1e-3)));
/// assert!(turn.sample(f32::NAN, Playback::Loop).is_err());
/// # Ok::<(), scene_graph::AnimationError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Keyframes<T> {
    times: Vec<f32>,
    values: Vec<T>,
    interpolation: Interpolation,
}

impl<T: Keyable> Keyframes<T> {
    /// A track from `(time, value)` keys: at least one, times finite and
    /// strictly increasing, values finite, at most [`MAX_KEYS`].
    pub fn new(
        keys: impl IntoIterator<Item = (f32, T)>,
        interpolation: Interpolation,
    ) -> Result<Self, AnimationError> {
        let mut times = Vec::new();
        let mut values = Vec::new();
        for (index, (time, value)) in keys.into_iter().enumerate() {
            if index >= MAX_KEYS {
                return Err(AnimationError::TooLong {
                    what: "keys",
                    len: index + 1,
                    limit: MAX_KEYS,
                });
            }
            if !time.is_finite() {
                return Err(AnimationError::NotFiniteTime { index });
            }
            if let Some(&previous) = times.last()
                && time <= previous
            {
                return Err(AnimationError::NotIncreasing {
                    index,
                    time,
                    previous,
                });
            }
            if !value.is_finite_value() {
                return Err(AnimationError::NotFiniteValue { what: "key", index });
            }
            times.push(time);
            values.push(value);
        }
        if times.is_empty() {
            return Err(AnimationError::Empty {
                what: "keyframe track",
            });
        }
        Ok(Self {
            times,
            values,
            interpolation,
        })
    }

    /// A track that holds one value forever.
    pub fn constant(value: T) -> Result<Self, AnimationError> {
        Self::new([(0.0, value)], Interpolation::Step)
    }

    /// The time of the first key.
    pub fn start(&self) -> f32 {
        self.times[0]
    }

    /// The time of the last key.
    pub fn end(&self) -> f32 {
        self.times[self.times.len() - 1]
    }

    /// The number of keys.
    pub fn len(&self) -> usize {
        self.times.len()
    }

    /// Always false: a track has at least one key.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The value at time `t` seconds; an error only for a NaN or infinite
    /// `t`.
    pub fn sample(&self, t: f32, playback: Playback) -> Result<T, AnimationError> {
        if !t.is_finite() {
            return Err(AnimationError::NotFiniteSample { at: t });
        }
        let (start, end) = (self.start(), self.end());
        let t = match playback {
            Playback::Loop if end > start => start + (t - start).rem_euclid(end - start),
            _ => t.clamp(start, end),
        };
        let n = self.times.len();
        // The last key at or before `t`.
        let i = self.times.partition_point(|&k| k <= t).saturating_sub(1);
        if i + 1 >= n {
            return Ok(self.values[n - 1]);
        }
        let (t0, t1) = (self.times[i], self.times[i + 1]);
        let u = ((t - t0) / (t1 - t0)).clamp(0.0, 1.0);
        let (p1, p2) = (self.values[i], self.values[i + 1]);
        Ok(match self.interpolation {
            Interpolation::Step => p1,
            Interpolation::Linear => lerp(p1, p2, u),
            Interpolation::CatmullRom => {
                let looped = playback == Playback::Loop && n >= 3;
                let p0 = match i.checked_sub(1) {
                    Some(j) => self.values[j],
                    // The last key repeats the first, so wrap to the one before it.
                    None if looped => self.values[n - 2],
                    None => p1.offset(p1.diff(p2)),
                };
                let p3 = match self.values.get(i + 2) {
                    Some(&p) => p,
                    None if looped => self.values[1],
                    None => p2.offset(p2.diff(p1)),
                };
                CatmullRom::new(p0, p1, p2, p3).eval(u)
            }
        })
    }
}
