//! # gpu-backend
//!
//! The [`shaders::Backend`] contract on wgpu 30: headless offscreen
//! rendering into `Rgba8UnormSrgb` + `Depth32Float` targets with readback
//! into [`shaders::Image`], one cached pipeline per shader program
//! ([`shaders::DynProgram`], built-in or user-written) and fixed-function
//! state, meshes and textures uploaded once and reused across frames, and
//! uniforms straight from the typed plain-bits structs of `shaders`.
//!
//! Bindings follow [`shaders::program::assemble_wgsl`]: group 0 the frame
//! block; group 1 the instance block and the material block (every program
//! gets both, at dynamic offsets, so one layout serves all); group 2 the
//! program's textures and samplers. A program whose WGSL does not compile
//! is a [`GpuError::Shader`] naming it. Runs on any
//! Vulkan adapter, including Mesa's lavapipe on machines without a GPU.
//!
//! With the `surface` feature, `present::Presenter` shows frames in a
//! window: the GPU backend renders straight into the surface texture
//! ([`GpuBackend::render_to_view`]) and CPU-rendered images are blitted.
//!
//! Mesa's device-select layer prints a spurious
//! `error: XDG_RUNTIME_DIR is invalid or not set in the environment.` when
//! an instance is created without a runtime dir;
//! [`quiet_mesa_device_select`] (called by [`vulkan_instance`], and best
//! called first thing in `main`) avoids it.
//!
//! Scenes with 4 samples per pixel render into 4-sample targets resolved
//! in linear light by a pass of our own (see the `multisample` module).
//!
//! Errors never panic: no adapter, validation, out-of-memory, device loss
//! and timeouts are all [`GpuError`]s.
#![warn(missing_docs)]

mod backend;
pub mod context;
mod error;
mod multisample;
mod offscreen;
mod pipelines;
#[cfg(feature = "surface")]
pub mod present;
mod resources;
mod shadow_pass;

pub use backend::GpuBackend;
pub use context::{GpuContext, quiet_mesa_device_select, vulkan_instance};
pub use error::GpuError;
pub use pipelines::{COLOR_FORMAT, DEPTH_FORMAT};
#[cfg(feature = "surface")]
pub use present::{Frame, Presenter};
/// The wgpu version this backend is built on, for callers that create
/// surfaces or pass texture views.
pub use wgpu;
