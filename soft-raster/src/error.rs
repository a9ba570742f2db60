//! The rasterizer's errors.

use std::fmt;

/// Why a draw call or target could not be made. Non-finite or degenerate
/// geometry is not an error: it is culled and counted in [`Stats`](crate::Stats).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum DrawError {
    /// A target side is zero or too large.
    InvalidTargetSize {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
    },
    /// A sample count other than 1 or 4.
    InvalidSamples {
        /// Requested samples per pixel.
        samples: u32,
    },
    /// The index buffer's length is not a multiple of the primitive size.
    IndexCount {
        /// Number of indices.
        count: usize,
        /// Indices per primitive (3 for triangles, 2 for lines).
        per_primitive: usize,
    },
    /// An index refers past the end of the vertex buffer.
    IndexOutOfRange {
        /// Position in the index buffer.
        position: usize,
        /// The index.
        index: u32,
        /// Number of vertices.
        vertex_count: usize,
    },
    /// There is not enough memory for a target of this size.
    OutOfMemory {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
    },
    /// A thread pool could not be built.
    ThreadPool(String),
    /// A batch vertex shader appended another number of vertices than it
    /// was given.
    VertexShaderOutput {
        /// Vertices in the batch.
        expected: usize,
        /// Vertices appended.
        got: usize,
    },
}

impl fmt::Display for DrawError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::InvalidTargetSize { width, height } if *width == 0 || *height == 0 => write!(
                f,
                "invalid render target size {width}×{height}: both sides must be at least 1"
            ),
            Self::InvalidTargetSize { width, height } => write!(
                f,
                "render target size {width}×{height} is too large: sides may be at most {} pixels (MAX_IMAGE_SIDE)",
                shaders::image::MAX_IMAGE_SIDE
            ),
            Self::InvalidSamples { samples } => write!(
                f,
                "a render target cannot have {samples} samples per pixel: 1 or 4 are supported"
            ),
            Self::IndexCount {
                count,
                per_primitive,
            } => write!(
                f,
                "{count} indices do not form whole primitives of {per_primitive} indices"
            ),
            Self::IndexOutOfRange {
                position,
                index,
                vertex_count,
            } => write!(
                f,
                "index {index} at position {position} is out of range: the vertex buffer has {vertex_count} vertices"
            ),
            Self::OutOfMemory { width, height } => {
                write!(f, "not enough memory for a {width}×{height} render target")
            }
            Self::ThreadPool(msg) => write!(f, "cannot create the rasterizer's thread pool: {msg}"),
            Self::VertexShaderOutput { expected, got } => write!(
                f,
                "the vertex shader returned {got} vertices for a batch of {expected}"
            ),
        }
    }
}

impl std::error::Error for DrawError {}

impl From<DrawError> for shaders::RenderError {
    fn from(e: DrawError) -> Self {
        shaders::RenderError::Backend {
            backend: "soft-raster",
            message: e.to_string(),
        }
    }
}
