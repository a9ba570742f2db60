//! A node's local transform animated by translation, rotation and scale
//! tracks.

use typed_math::{AffineFrame, Mat4, Orientation, Point3};

use crate::{AnimationError, Keyframes, Playback};

/// The local transform `C → P` of a node over time: scale along `C`'s
/// axes, then rotation to an orientation in `P`, then translation of `C`'s
/// origin to a point of `P`. Missing parts are the identity.
///
/// ```
/// use scene_graph::{Interpolation, Keyframes, Playback, TransformTrack};
/// use typed_math::{frame, Point3, World};
/// frame!(pub struct Ball;);
///
/// let bounce = Keyframes::new(
///     [(0.0, Point3::new(0.0, 0.0, 0.0)), (0.5, Point3::new(0.0, 1.0, 0.0)), (1.0, Point3::new(0.0, 0.0, 0.0))],
///     Interpolation::CatmullRom,
/// )?;
/// let track = TransformTrack::<Ball, World>::new(Playback::Loop).with_translation(bounce);
/// let top = track.sample(2.5)? * Point3::<Ball>::ORIGIN; // looped: 2.5 s is 0.5 s
/// assert!(top.abs_diff_eq(Point3::new(0.0, 1.0, 0.0), 1e-5));
/// # Ok::<(), scene_graph::AnimationError>(())
/// ```
#[derive(Clone, PartialEq)]
pub struct TransformTrack<C, P> {
    /// Where `C`'s origin is in `P`.
    pub translation: Option<Keyframes<Point3<P>>>,
    /// How `C`'s axes are turned in `P`.
    pub rotation: Option<Keyframes<Orientation<P>>>,
    /// Scale factors along `C`'s own axes (frame-less numbers).
    pub scale: Option<Keyframes<glam::Vec3>>,
    /// What happens outside the keys' time range.
    pub playback: Playback,
    frames: core::marker::PhantomData<fn() -> C>,
}

impl<C: typed_math::Frame, P: typed_math::Frame> core::fmt::Debug for TransformTrack<C, P> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(f, "TransformTrack<{}, {}>", C::NAME, P::NAME)?;
        f.debug_struct("")
            .field("translation", &self.translation)
            .field("rotation", &self.rotation)
            .field("scale", &self.scale)
            .field("playback", &self.playback)
            .finish()
    }
}

impl<C: AffineFrame, P: AffineFrame> TransformTrack<C, P> {
    /// A track with no parts yet (the identity at every time).
    pub fn new(playback: Playback) -> Self {
        Self {
            translation: None,
            rotation: None,
            scale: None,
            playback,
            frames: core::marker::PhantomData,
        }
    }

    /// With a translation track.
    pub fn with_translation(mut self, keys: Keyframes<Point3<P>>) -> Self {
        self.translation = Some(keys);
        self
    }

    /// With a rotation track (slerped when linear).
    pub fn with_rotation(mut self, keys: Keyframes<Orientation<P>>) -> Self {
        self.rotation = Some(keys);
        self
    }

    /// With a scale track.
    pub fn with_scale(mut self, keys: Keyframes<glam::Vec3>) -> Self {
        self.scale = Some(keys);
        self
    }

    /// The latest key time of any part (0 for an empty track).
    pub fn duration(&self) -> f32 {
        let ends = [
            self.translation.as_ref().map(Keyframes::end),
            self.rotation.as_ref().map(Keyframes::end),
            self.scale.as_ref().map(Keyframes::end),
        ];
        ends.into_iter().flatten().fold(0.0, f32::max)
    }

    /// The local transform at `t` seconds; an error for a non-finite `t`.
    pub fn sample(&self, t: f32) -> Result<Mat4<C, P>, AnimationError> {
        if !t.is_finite() {
            return Err(AnimationError::NotFiniteSample { at: t });
        }
        let position = match &self.translation {
            Some(k) => k.sample(t, self.playback)?.to_glam(),
            None => glam::Vec3::ZERO,
        };
        let rotation = match &self.rotation {
            Some(k) => k.sample(t, self.playback)?.to_glam(),
            None => glam::Quat::IDENTITY,
        };
        let scale = match &self.scale {
            Some(k) => k.sample(t, self.playback)?,
            None => glam::Vec3::ONE,
        };
        Ok(Mat4::from_glam(
            glam::Mat4::from_scale_rotation_translation(scale, rotation, position),
        ))
    }
}
