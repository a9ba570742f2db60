//! The GPU backend's errors.

use std::fmt;

use shaders::{ImageError, RenderError, SceneError};

/// What can go wrong on the GPU. Nothing here panics or hangs: wgpu
/// validation and out-of-memory errors are caught with error scopes, a lost
/// device is reported by its callback, and waits have a timeout.
#[derive(Debug)]
pub enum GpuError {
    /// No adapter: there is no GPU driver on this machine.
    NoAdapter(String),
    /// The adapter refused to create a device.
    RequestDevice(String),
    /// wgpu reported a validation error (a bug in this backend or bad input
    /// that slipped through the scene checks).
    Validation(String),
    /// The GPU ran out of memory.
    OutOfMemory(String),
    /// The device was lost (driver reset, GPU removed).
    DeviceLost(String),
    /// Waiting for the GPU failed or timed out.
    Timeout(String),
    /// Reading the rendered image back failed.
    Readback(String),
    /// A window surface could not be created, configured or acquired.
    Surface(String),
    /// A shader program cannot run on the GPU: its WGSL does not compile,
    /// does not fit the binding model, or it is over the binding limits.
    Shader {
        /// The program's [`name`](shaders::DynProgram::name).
        program: &'static str,
        /// What is wrong, with the compiler's diagnostic.
        message: String,
    },
    /// The scene is invalid.
    Scene(SceneError),
    /// The output image could not be built.
    Image(ImageError),
}

impl GpuError {
    /// The message for a machine without a usable adapter.
    pub(crate) fn no_adapter(detail: impl fmt::Display) -> Self {
        Self::NoAdapter(format!(
            "no GPU adapter found ({detail}). Install a Vulkan driver — on Debian/Ubuntu \
             `apt-get install mesa-vulkan-drivers` provides lavapipe, a CPU implementation — \
             or render with the CPU backend (soft-raster)"
        ))
    }
}

impl fmt::Display for GpuError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NoAdapter(m) => f.write_str(m),
            Self::RequestDevice(m) => write!(f, "cannot create a GPU device: {m}"),
            Self::Validation(m) => write!(f, "GPU validation error: {m}"),
            Self::OutOfMemory(m) => write!(f, "GPU out of memory: {m}"),
            Self::DeviceLost(m) => write!(f, "GPU device lost: {m}"),
            Self::Timeout(m) => write!(f, "waiting for the GPU failed: {m}"),
            Self::Readback(m) => write!(f, "reading the image back from the GPU failed: {m}"),
            Self::Surface(m) => write!(f, "window surface error: {m}"),
            Self::Shader { program, message } => {
                write!(f, "shader program `{program}`: {message}")
            }
            Self::Scene(e) => e.fmt(f),
            Self::Image(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for GpuError {}

impl From<SceneError> for GpuError {
    fn from(e: SceneError) -> Self {
        Self::Scene(e)
    }
}
impl From<ImageError> for GpuError {
    fn from(e: ImageError) -> Self {
        Self::Image(e)
    }
}
impl From<GpuError> for RenderError {
    fn from(e: GpuError) -> Self {
        match e {
            GpuError::Scene(e) => RenderError::Scene(e),
            GpuError::Image(e) => RenderError::Image(e),
            other => RenderError::Backend {
                backend: "wgpu",
                message: other.to_string(),
            },
        }
    }
}
