//! Exposure and tone mapping: the last step of every fragment, in linear
//! light, before blending and sRGB encoding (the choice and its reasons are
//! in DESIGN.md, "Exposure and tone mapping").
//!
//! With `x = c · 2^EV` per linear RGB channel (alpha untouched):
//!
//! | [`ToneMapping`] | display value |
//! |---|---|
//! | [`None`](ToneMapping::None) | `x` (clipped to 1 by the target) |
//! | [`Reinhard`](ToneMapping::Reinhard) | `x / (1 + x)` |
//! | [`AcesFitted`](ToneMapping::AcesFitted) | `clamp(x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14), 0, 1)` (Krzysztof Narkowicz's 2015 fit of the ACES reference rendering transform) |
//!
//! [`Scene::new`](crate::Scene::new) starts with `None` at 0 EV, which
//! leaves every colour bit-identical (`x · 1 = x`): existing images do not
//! change. The function is written once in [`shader!`](crate::shader): the
//! CPU backend runs [`tone_map`], the GPU the WGSL translated from it, and
//! user programs get it too because the generated fragment entry point
//! applies it after the program's fragment stage on both backends.

use crate::error::SceneError;

/// Largest exposure magnitude accepted, in EV (stops): `2^±64` stays a
/// normal `f32` whose products with any sane radiance stay finite.
pub const MAX_EXPOSURE_EV: f32 = 64.0;

/// How linear radiance is mapped to the displayable range [0, 1] (formulas
/// in the [module docs](self)).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum ToneMapping {
    /// No curve: values above 1 clip (exposure still applies).
    #[default]
    None,
    /// Reinhard's `x / (1 + x)`: never clips, desaturates highlights gently.
    Reinhard,
    /// The ACES filmic curve as fitted by Narkowicz: a toe, a shoulder, and
    /// white reached at a finite input.
    AcesFitted,
}

impl ToneMapping {
    /// The code the shaders test (`TONE_*`).
    pub fn code(self) -> u32 {
        match self {
            ToneMapping::None => TONE_NONE,
            ToneMapping::Reinhard => TONE_REINHARD,
            ToneMapping::AcesFitted => TONE_ACES_FITTED,
        }
    }
}

/// The linear scale of an exposure of `ev` stops, `2^ev`, checked: `ev`
/// finite and within ±[`MAX_EXPOSURE_EV`].
///
/// ```
/// use shaders::tone::exposure_scale;
/// assert_eq!(exposure_scale(0.0).unwrap(), 1.0);
/// assert_eq!(exposure_scale(-2.0).unwrap(), 0.25);
/// assert!(exposure_scale(f32::NAN).is_err());
/// assert!(exposure_scale(100.0).is_err());
/// ```
pub fn exposure_scale(ev: f32) -> Result<f32, SceneError> {
    if !ev.is_finite() || ev.abs() > MAX_EXPOSURE_EV {
        return Err(SceneError::InvalidExposure { ev });
    }
    Ok(ev.exp2())
}

crate::shader! {
    #![wide]
    use typed_math::{Color, LinearRgb, LinearRgba};
    use crate::shader_ops::scene_tone_mapping;
    use crate::uniforms::FrameUniforms;

    /// `FrameUniforms::tone_mapping` of [`ToneMapping::None`].
    pub const TONE_NONE: u32 = 0;
    /// `FrameUniforms::tone_mapping` of [`ToneMapping::Reinhard`].
    pub const TONE_REINHARD: u32 = 1;
    /// `FrameUniforms::tone_mapping` of [`ToneMapping::AcesFitted`].
    pub const TONE_ACES_FITTED: u32 = 2;

    /// Reinhard's curve on one channel.
    pub fn tone_reinhard(x: f32) -> f32 {
        x / (1.0 + x)
    }

    /// Narkowicz's ACES fit on one channel, clamped to [0, 1].
    pub fn tone_aces_fitted(x: f32) -> f32 {
        let y = (x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14);
        y.clamp(0.0, 1.0)
    }

    /// The frame's exposure and tone curve applied to linear colour `c`
    /// (alpha untouched).
    pub fn tone_map(frame: &FrameUniforms, c: Color<LinearRgba>) -> Color<LinearRgba> {
        let x = c.without_alpha() * frame.exposure_scale;
        let mut y = x;
        let curve = scene_tone_mapping(frame);
        if curve == TONE_REINHARD {
            y = Color::<LinearRgb>::new(tone_reinhard(x.r()), tone_reinhard(x.g()), tone_reinhard(x.b()));
        } else if curve == TONE_ACES_FITTED {
            y = Color::<LinearRgb>::new(tone_aces_fitted(x.r()), tone_aces_fitted(x.g()), tone_aces_fitted(x.b()));
        }
        y.with_alpha(c.a())
    }
}
