//! Shared code of the example programs and cross-backend tests: the named
//! test scenes, the showcase, image-difference metrics, the viewer's
//! cameras, the programs' command-line pieces, image labels, and the
//! backend chosen by cargo feature.
#![warn(missing_docs)]

pub mod camera;
pub mod car;
pub mod cli;
pub mod label;
pub mod materials;
pub mod metrics;
pub mod overlay;
pub mod particles;
pub mod scenes;
pub mod texture_scenes;

/// The backend the `gpu` / `soft` cargo features select: the GPU backend
/// when `gpu` is on, else the CPU backend. A user's crate can copy this
/// pattern: the scene code is the same for both.
#[cfg(feature = "gpu")]
pub type SelectedBackend = gpu_backend::GpuBackend;
/// The backend the `gpu` / `soft` cargo features select: the GPU backend
/// when `gpu` is on, else the CPU backend. A user's crate can copy this
/// pattern: the scene code is the same for both.
#[cfg(all(feature = "soft", not(feature = "gpu")))]
pub type SelectedBackend = soft_raster::SoftBackend;

/// Creates the [`SelectedBackend`].
#[cfg(feature = "gpu")]
pub fn selected_backend() -> Result<SelectedBackend, shaders::RenderError> {
    Ok(gpu_backend::GpuBackend::new()?)
}
/// Creates the [`SelectedBackend`].
#[cfg(all(feature = "soft", not(feature = "gpu")))]
pub fn selected_backend() -> Result<SelectedBackend, shaders::RenderError> {
    Ok(soft_raster::SoftBackend::new())
}

#[cfg(not(any(feature = "soft", feature = "gpu")))]
compile_error!("enable a backend: `--features soft` (default) or `--features gpu`");
