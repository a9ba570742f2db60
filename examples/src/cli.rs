//! What the example programs' command lines share: image sizes, the
//! backend to render on, and output names that say which backend made
//! them (so a CPU run and a GPU run never overwrite each other).

use std::fmt;
use std::path::PathBuf;
use std::str::FromStr;

use shaders::{Backend, Image, RenderError, Scene};

/// An image size written `WIDTHxHEIGHT` (e.g. `1280x720`), both sides at
/// least 1.
///
/// ```
/// use examples::cli::Size;
/// let s: Size = "1280x720".parse().unwrap();
/// assert_eq!((s.width, s.height), (1280, 720));
/// assert!("1280".parse::<Size>().is_err());
/// assert!("0x5".parse::<Size>().is_err());
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Size {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
}

impl FromStr for Size {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        let parsed = s
            .split_once(['x', 'X'])
            .and_then(|(w, h)| Some((w.trim().parse().ok()?, h.trim().parse().ok()?)));
        match parsed {
            Some((width, height)) if width > 0 && height > 0 => Ok(Self { width, height }),
            _ => Err(format!(
                "expected WIDTHxHEIGHT with both sides at least 1 (e.g. 1280x720), got {s:?}"
            )),
        }
    }
}

impl fmt::Display for Size {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}x{}", self.width, self.height)
    }
}

/// The backend a program renders on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum BackendChoice {
    /// The CPU rasterizer (soft-raster; the `soft` cargo feature, on by
    /// default).
    Cpu,
    /// The GPU through wgpu on Vulkan (the `gpu` cargo feature).
    Gpu,
}

impl BackendChoice {
    /// What the cargo features select: GPU when `gpu` is on, else CPU (as
    /// [`SelectedBackend`](crate::SelectedBackend)).
    pub const BUILT_DEFAULT: Self = if cfg!(feature = "gpu") {
        Self::Gpu
    } else {
        Self::Cpu
    };

    /// `"cpu"` or `"gpu"`: the tag in default output names.
    pub fn tag(self) -> &'static str {
        match self {
            Self::Cpu => "cpu",
            Self::Gpu => "gpu",
        }
    }

    /// `STEM-TAG.png`, e.g. `showcase-cpu.png`: the default output of a
    /// program that renders on this backend.
    pub fn output_name(self, stem: &str) -> PathBuf {
        PathBuf::from(format!("{stem}-{}.png", self.tag()))
    }

    /// Renders `scene` on this backend; returns the image and a
    /// description of what rendered it (for the program's log).
    pub fn render(self, scene: &Scene) -> Result<(Image, String), RenderError> {
        match self {
            #[cfg(feature = "soft")]
            Self::Cpu => {
                let mut soft = soft_raster::SoftBackend::new();
                let image = soft.render(scene)?;
                Ok((image, format!("the CPU backend ({})", soft.name())))
            }
            #[cfg(feature = "gpu")]
            Self::Gpu => {
                let mut gpu = gpu_backend::GpuBackend::new()?;
                let image = gpu.render(scene)?;
                let adapter = gpu.context().adapter_name();
                Ok((
                    image,
                    format!("the GPU backend ({}, {adapter})", gpu.name()),
                ))
            }
            #[allow(unreachable_patterns)]
            missing => Err(RenderError::Backend {
                backend: missing.tag(),
                message: format!(
                    "this build has no {} backend: build with `--features {}`",
                    missing.tag(),
                    if missing == Self::Cpu { "soft" } else { "gpu" }
                ),
            }),
        }
    }
}
