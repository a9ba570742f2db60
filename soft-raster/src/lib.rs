//! # soft-raster
//!
//! A CPU rasterizer that follows the Vulkan rasterization rules (8
//! sub-pixel bits, top-left fill rule, pixel centres at `i + 0.5`,
//! counter-clockwise front faces, depth `Less` against 1.0), with a generic
//! typed shader API: vertex shaders return a [`ClipPoint`](typed_math::ClipPoint)
//! plus any [`Affine`](typed_math::Affine) varyings, fragment shaders return
//! a linear colour, one fragment at a time ([`Rasterizer::draw`]) or a batch
//! of up to [`MAX_BATCH`] at a time ([`Rasterizer::draw_batched`], what
//! [`SoftBackend`] uses to run a `shaders::Program`). Screen tiles render in parallel (rayon) with output
//! bit-identical for any thread count.
//!
//! Stages, one file each, in pipeline order: vertex shading and assembly
//! ([`pipeline`]), `clip`, `setup` (divide, viewport, culling, fixed-point
//! edges), `raster` (edge functions, interpolation, depth, shading), `merge`
//! (blending and encoding).
#![warn(missing_docs)]

pub mod backend;
mod clip;
mod depth_plane;
mod error;
mod line;
mod merge;
pub mod msaa;
pub mod pipeline;
mod pool;
mod quad;
mod raster;
mod setup;
mod shadow_pass;
pub mod state;
mod stats;
mod target;
mod viewport;

pub use backend::SoftBackend;
pub use error::DrawError;
pub use merge::encode_srgb8;
pub use pipeline::Rasterizer;
pub use raster::{DiscardMask, Fragment, MAX_BATCH};
pub use state::{Blend, CullMode, DepthCompare, FrontFace, Interpolation, PipelineState};
pub use stats::Stats;
pub use target::{ColorFormat, TILE, Target};
