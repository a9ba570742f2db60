//! Shader code on eight fragments at once, for the CPU backend.
//!
//! A `shader!` module marked `#![wide]` gets a submodule `wide` beside its
//! scalar code: the same functions, written once, translated by the macro
//! to run on [`LANES`] fragments in SIMD lanes. The CPU backend shades such
//! a program's fragments eight at a time ([`Program::fragment_lanes`](crate::Program::fragment_lanes)),
//! in a function compiled for AVX2 where the CPU has it
//! ([`cpu::run_wide`](crate::cpu::run_wide)), SSE2 otherwise.
//!
//! Principles, each with the reason:
//!
//! - **Bit-identical to the scalar code.** Every lane computes exactly
//!   what the scalar function computes for that fragment: arithmetic
//!   operators run component by component with the same `f32` operations
//!   (the typed operators they stand for are component-wise, checked by
//!   their trait bounds and [`Scalar::N`]), and every method runs the
//!   scalar method on each lane ([`Wide::map`]), so its order of
//!   operations is the scalar one by construction. The compiler turns
//!   those per-lane loops into vector instructions. Images, goldens and
//!   the cross-backend tolerances do not move.
//! - **Control flow becomes masks.** A branch on a per-fragment value
//!   ([`Mask`]) runs its body for all lanes when any lane takes it, and
//!   each assignment keeps the old value in the lanes that did not
//!   ([`Blend`]); a branch on a uniform value (`bool`) stays a branch.
//!   Expression `if`s evaluate only the side that some lane takes
//!   ([`select`]).
//! - **Uniforms stay scalar.** Bindings (`&FrameUniforms`, textures),
//!   integers and loop counters are the same for every lane and keep their
//!   scalar types; only values derived from the varyings are wide
//!   ([`ToWide`] maps each scalar type to its wide form).
//! - **Safe code only.** The lanes are pairs of glam `Vec4` (SSE vectors,
//!   which the compiler keeps whole; `[f32; 8]` arrays were split into
//!   scalars and were slower than the scalar code); the `unsafe` call into
//!   the AVX2 build is in [`cpu`](crate::cpu).
//!
//! ```
//! use shaders::wide::{Mask, Wide, blend, gt, widen};
//! let x = Wide::<f32>::from_fn(|k| k as f32 - 3.5);
//! let positive: Mask = gt(x, 0.0);
//! let clamped = blend(positive, x, widen(0.0f32));
//! assert_eq!(clamped.lane(0), 0.0);
//! assert_eq!(clamped.lane(7), 3.5);
//! assert_eq!(x.sqrt().lane(4), 0.5f32.sqrt());
//! ```

mod control;
mod gather;
mod lanes;
mod mask;
mod methods;

pub use control::{Blend, Collect, Condition, ToWide, and, any, blend, or, select, widen};
pub use gather::{FromFloats, colors_of, transpose_blocks, wide_colors};
pub use lanes::{
    F32x8, Lanes, Scalar, Wide, WideAdd, WideDiv, WideMul, WideSub, add, div, mul, sub,
};
pub use mask::{Compare, Logic, Mask, eq, ge, gt, le, lt, ne};

/// How many fragments a wide shader shades at once: one AVX2 register of
/// `f32`.
pub const LANES: usize = 8;
