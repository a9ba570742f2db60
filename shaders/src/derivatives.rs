//! Screen-space derivatives for texture sampling on the CPU, per 2 × 2
//! quad as a GPU takes them, and the level of detail computed from them as
//! lavapipe (Mesa's llvmpipe) computes it.
//!
//! A GPU shades fragments in 2 × 2 quads (pixels `(2i, 2j)` to
//! `(2i + 1, 2j + 1)`), running pixels the triangle does not cover as
//! helpers with the varyings extrapolated from the triangle's plane. The
//! implicit derivatives of a `textureSample` coordinate are differences
//! between the quad's lanes at that call: lavapipe takes them coarse, one
//! pair per quad, `ddx = c(top right) − c(top left)` and
//! `ddy = c(bottom left) − c(top left)` (gallivm's
//! `lp_build_packed_ddx_ddy_twocoord`).
//!
//! A CPU fragment stage is scalar Rust, so `sample(uv)` cannot see its
//! neighbours. The CPU backend therefore runs a program whose textures use
//! mipmaps ([`Texture::uses_mipmaps`](crate::Texture::uses_mipmaps)) in two
//! steps per quad ([`DynProgram::shade_fragments_quads`](crate::DynProgram::shade_fragments_quads)):
//!
//! 1. **record**: the fragment stage runs on the quad's top-left, top-right
//!    and bottom-left pixels (helpers included; the rasterizer supplies
//!    their varyings and [`FragmentInput`]s in a [`QuadNeighbours`]), and
//!    every trilinear `sample` call logs its coordinate by call index and
//!    returns the base level;
//! 2. **replay**: the fragment stage runs on the fragment itself, and call
//!    `k` gets the derivatives of call `k`'s coordinates across the quad.
//!
//! This gives the GPU's result for any expression that reaches `sample`
//! (the finite differences are of the very values the shader computes),
//! with three documented differences: a coordinate that depends on an
//! earlier sample (a dependent read) sees the base level in the record
//! step rather than the filtered value; one computed from a shadow lookup
//! sees every light lit (the record step runs without shadow maps, whose
//! lookups it would otherwise pay for nothing); and a call that one lane
//! of the quad does not reach (non-uniform control flow, undefined on a
//! GPU) gets zero derivatives, i.e. the base level. The record step costs
//! three extra runs of the fragment stage per quad (shared by the quad's
//! pixels in a batch: the CPU rasterizer hands them out in quad order);
//! programs without mipmapped textures never pay it, nor do those whose
//! every lookup is `texture.sample(v.field)` of a varyings field, run once
//! per invocation ([`Program::DIRECT_SAMPLES`](crate::Program::DIRECT_SAMPLES),
//! found by `shader!`): the recorded coordinates would be that field at
//! the three pixels, which the quad's varyings already hold, so their
//! differences are taken directly ([`set_quad`]).
//!
//! [`FragmentInput`]: crate::FragmentInput

use std::cell::RefCell;

use typed_math::Point2;

use crate::Uv;
use crate::program::FragmentInput;

/// What a fragment's 2 × 2 quad holds besides the fragment itself: the
/// inputs and varyings of its top-left, top-right and bottom-left pixels,
/// interpolated from the fragment's triangle whether it covers them or not
/// (as a GPU's helper pixels).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct QuadNeighbours<V> {
    /// Top-left, top-right, bottom-left.
    pub inputs: [FragmentInput; 3],
    /// Top-left, top-right, bottom-left.
    pub varyings: [V; 3],
}

/// The quad a pixel centre belongs to: `(floor(x) / 2, floor(y) / 2)`.
pub fn quad_of(position: Point2<typed_math::Screen>) -> (i64, i64) {
    (
        (position.x().floor() as i64).div_euclid(2),
        (position.y().floor() as i64).div_euclid(2),
    )
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Mode {
    /// No derivatives: `sample` gets zero (the base level).
    Off,
    /// Logging coordinates for lane 0, 1 or 2 (top left, top right,
    /// bottom left).
    Record(usize),
    /// Handing out the derivatives of the recorded quad.
    Replay,
}

struct State {
    mode: Mode,
    /// Calls so far in this replay.
    calls: usize,
    lanes: [Vec<glam::Vec2>; 3],
    derivs: Vec<(glam::Vec2, glam::Vec2)>,
}

thread_local! {
    static STATE: RefCell<State> = const {
        RefCell::new(State {
            mode: Mode::Off,
            calls: 0,
            lanes: [Vec::new(), Vec::new(), Vec::new()],
            derivs: Vec::new(),
        })
    };
}

/// Sets the mode back to `Off` when dropped, also when a shader panics.
struct Reset;
impl Drop for Reset {
    fn drop(&mut self) {
        let _ = STATE.try_with(|s| {
            if let Ok(mut s) = s.try_borrow_mut() {
                s.mode = Mode::Off;
            }
        });
    }
}

fn set_mode(mode: Mode) {
    STATE.with(|s| {
        let mut s = s.borrow_mut();
        s.mode = mode;
        s.calls = 0;
    });
}

/// The derivatives for the next trilinear `sample` call at `uv`: what
/// [`Texture::sample`](crate::Texture::sample) asks for.
pub(crate) fn sample_derivatives(uv: Point2<Uv>) -> (glam::Vec2, glam::Vec2) {
    STATE.with(|s| {
        let Ok(mut s) = s.try_borrow_mut() else {
            return (glam::Vec2::ZERO, glam::Vec2::ZERO);
        };
        match s.mode {
            Mode::Off => (glam::Vec2::ZERO, glam::Vec2::ZERO),
            Mode::Record(lane) => {
                s.lanes[lane].push(uv.to_glam());
                (glam::Vec2::ZERO, glam::Vec2::ZERO)
            }
            Mode::Replay => {
                let k = s.calls;
                s.calls += 1;
                s.derivs
                    .get(k)
                    .copied()
                    .unwrap_or((glam::Vec2::ZERO, glam::Vec2::ZERO))
            }
        }
    })
}

/// Records a quad: runs `lane(i)` for its top-left (0), top-right (1) and
/// bottom-left (2) pixels, logging their trilinear `sample` coordinates,
/// and keeps the per-call derivatives for [`replay`].
pub fn record_quad(mut lane: impl FnMut(usize)) {
    STATE.with(|s| {
        let mut s = s.borrow_mut();
        for l in &mut s.lanes {
            l.clear();
        }
    });
    {
        let _reset = Reset;
        for i in 0..3 {
            set_mode(Mode::Record(i));
            lane(i);
        }
    }
    STATE.with(|s| {
        let s = &mut *s.borrow_mut();
        let [tl, tr, bl] = &s.lanes;
        s.derivs.clear();
        s.derivs.extend(
            tl.iter()
                .zip(tr)
                .zip(bl)
                .map(|((tl, tr), bl)| (*tr - *tl, *bl - *tl)),
        );
    });
}

/// Keeps the derivatives of a quad whose lookups' coordinates are known
/// without recording (each call's top-right, bottom-left and top-left
/// coordinate, in call order), for [`replay`]: what [`record_quad`] keeps
/// after recording those coordinates.
pub fn set_quad(calls: impl Iterator<Item = (glam::Vec2, glam::Vec2, glam::Vec2)>) {
    STATE.with(|s| {
        let s = &mut *s.borrow_mut();
        s.derivs.clear();
        s.derivs
            .extend(calls.map(|(tr, bl, tl)| (tr - tl, bl - tl)));
    });
}

/// Runs `fragment` with the derivatives of the last [`record_quad`]: the
/// `k`-th trilinear `sample` call gets those of the `k`-th recorded call.
pub fn replay<T>(fragment: impl FnOnce() -> T) -> T {
    replay_counted(fragment).0
}

/// [`replay`], also returning how many trilinear `sample` calls asked for
/// derivatives (a check for the eight-lane replay, whose lane `k` of call
/// `c` takes entry `8c + k`).
pub fn replay_counted<T>(fragment: impl FnOnce() -> T) -> (T, usize) {
    let _reset = Reset;
    set_mode(Mode::Replay);
    let value = fragment();
    let calls = STATE.with(|s| s.try_borrow().map_or(0, |s| s.calls));
    (value, calls)
}

/// The level of detail of a texture of `size` texels sampled with
/// derivatives `dx`, `dy` (of normalized coordinates per pixel), as
/// lavapipe computes it for an implicit-lod sample (gallivm
/// `lp_build_rho` without the rho approximation, then
/// `lp_build_lod_selector`, both as Mesa configures llvmpipe by default):
///
/// `ρ² = max((∂s/∂x·w)² + (∂t/∂x·h)², (∂s/∂y·w)² + (∂t/∂y·h)²)` and
/// `λ = ½ · fast_log2(ρ²)`, where `fast_log2` is Mesa's piecewise-linear
/// logarithm (exact at powers of two: exponent − 1 + mantissa in [1, 2)).
///
/// ```
/// use shaders::derivatives::lod;
/// use glam::Vec2;
/// let size = Vec2::new(256.0, 256.0);
/// // One texel per pixel: level 0; four: level 2.
/// assert_eq!(lod(Vec2::new(1.0 / 256.0, 0.0), Vec2::new(0.0, 1.0 / 256.0), size), 0.0);
/// assert_eq!(lod(Vec2::new(4.0 / 256.0, 0.0), Vec2::new(0.0, 1.0 / 256.0), size), 2.0);
/// ```
pub fn lod(dx: glam::Vec2, dy: glam::Vec2, size: glam::Vec2) -> f32 {
    let (sx, sy) = (dx.x * size.x, dy.x * size.x);
    let (tx, ty) = (dx.y * size.y, dy.y * size.y);
    let rho2 = (sx * sx + tx * tx).max(sy * sy + ty * ty);
    fast_log2(rho2) * 0.5
}

/// Mesa's `lp_build_fast_log2`: `floor(log2 x) − 1 + x / 2^floor(log2 x)`
/// from the bits of `x` (exponent field and mantissa), so exact at powers
/// of two and piecewise linear between them; 0 gives −127, infinity 128.
pub fn fast_log2(x: f32) -> f32 {
    let bits = x.to_bits();
    let exponent = ((bits >> 23) & 0xff) as i32 - 128;
    let mantissa = f32::from_bits((bits & 0x007f_ffff) | 0x3f80_0000);
    exponent as f32 + mantissa
}

/// The two levels trilinear filtering reads at level of detail `lod` and
/// the weight of the second, for a chain whose last level is `last`: as
/// gallivm's `lp_build_linear_mip_levels`, the integer part clamped to
/// `[0, last]` with the weight zeroed at both ends.
///
/// ```
/// use shaders::derivatives::linear_mip_levels;
/// assert_eq!(linear_mip_levels(-0.5, 4), (0, 0, 0.0));
/// assert_eq!(linear_mip_levels(1.25, 4), (1, 2, 0.25));
/// assert_eq!(linear_mip_levels(9.0, 4), (4, 4, 0.0));
/// ```
pub fn linear_mip_levels(lod: f32, last: u32) -> (u32, u32, f32) {
    let floor = lod.floor();
    // NaN counts as the base level; the cast saturates huge values.
    let ipart = floor as i64;
    let frac = lod - floor;
    if ipart < 0 || lod.is_nan() {
        (0, 0, 0.0)
    } else if ipart >= i64::from(last) {
        (last, last, 0.0)
    } else {
        (ipart as u32, ipart as u32 + 1, frac)
    }
}
