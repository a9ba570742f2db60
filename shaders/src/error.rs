//! Error types: one per concern, all convertible into [`RenderError`].

use std::fmt;
use std::path::PathBuf;

/// A mesh whose data is inconsistent.
#[derive(Clone, Debug, PartialEq)]
pub enum MeshError {
    /// A triangle refers to a vertex that does not exist.
    IndexOutOfRange {
        /// Triangle number.
        triangle: usize,
        /// The offending index.
        index: u32,
        /// Number of vertices in the mesh.
        vertex_count: usize,
    },
    /// A position is NaN or infinite.
    NonFinitePosition {
        /// Vertex number.
        vertex: usize,
    },
    /// A normal, texture coordinate or colour is NaN or infinite.
    NonFiniteAttribute {
        /// Which attribute.
        attribute: &'static str,
        /// Vertex number.
        vertex: usize,
    },
    /// An attribute array does not have one entry per vertex.
    AttributeLength {
        /// Which attribute.
        attribute: &'static str,
        /// Its length.
        len: usize,
        /// Number of vertices.
        vertex_count: usize,
    },
    /// Generator parameters that describe no surface.
    InvalidParameter(String),
}

impl fmt::Display for MeshError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::IndexOutOfRange {
                triangle,
                index,
                vertex_count,
            } => write!(
                f,
                "triangle {triangle} uses vertex index {index}, but the mesh has only {vertex_count} vertices"
            ),
            Self::NonFinitePosition { vertex } => {
                write!(f, "vertex {vertex} has a NaN or infinite position")
            }
            Self::NonFiniteAttribute { attribute, vertex } => {
                write!(
                    f,
                    "vertex {vertex} has a NaN or infinite value in {attribute}"
                )
            }
            Self::AttributeLength {
                attribute,
                len,
                vertex_count,
            } => write!(
                f,
                "{attribute} has {len} entries but the mesh has {vertex_count} vertices"
            ),
            Self::InvalidParameter(msg) => write!(f, "invalid mesh parameters: {msg}"),
        }
    }
}
impl std::error::Error for MeshError {}

/// A Wavefront OBJ file that could not be loaded.
#[derive(Debug)]
pub struct ObjError {
    /// The file, or `<memory>` for parsed strings.
    pub path: PathBuf,
    /// 1-based line of the problem, when it can be located.
    pub line: Option<usize>,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for ObjError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(line) => write!(f, "{}:{line}: {}", self.path.display(), self.message),
            None => write!(f, "{}: {}", self.path.display(), self.message),
        }
    }
}
impl std::error::Error for ObjError {}

/// What is wrong with an image, texture or target size (see the
/// [limit table](crate::limits)).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SizeProblem {
    /// A side is zero.
    ZeroSide,
    /// A side is longer than `max`.
    SideTooLong {
        /// The longest side allowed.
        max: u32,
        /// Which limit (e.g. `"MAX_TEXTURE_SIDE"`).
        limit: &'static str,
    },
    /// More pixels than `max`.
    TooManyPixels {
        /// The most pixels allowed.
        max: u64,
        /// Which limit (e.g. `"DecodeLimits::max_pixels"`).
        limit: &'static str,
    },
    /// A cube-map face that is not a square of the first face's size.
    CubeFace {
        /// Which face (0 to 5).
        face: u8,
        /// The first face's side.
        side: u32,
    },
}

/// An image that could not be created, read or written.
#[derive(Debug)]
pub enum ImageError {
    /// Width or height is zero, or above a [limit](crate::limits).
    InvalidSize {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
        /// What is wrong with it.
        problem: SizeProblem,
    },
    /// The memory for an image or texture of this size could not be
    /// allocated.
    OutOfMemory {
        /// Width.
        width: u32,
        /// Height.
        height: u32,
        /// The bytes that were asked for.
        bytes: u64,
    },
    /// The pixel buffer does not match the size.
    BufferLength {
        /// Expected number of pixels.
        expected: usize,
        /// Actual number.
        actual: usize,
    },
    /// A PNG could not be decoded or encoded.
    Png {
        /// The file, if any.
        path: Option<PathBuf>,
        /// The codec's message.
        message: String,
    },
    /// The file could not be opened or written.
    Io {
        /// The file.
        path: PathBuf,
        /// The operating system's error.
        source: std::io::Error,
    },
}

impl fmt::Display for ImageError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::InvalidSize {
                width,
                height,
                problem,
            } => match problem {
                SizeProblem::ZeroSide => write!(
                    f,
                    "invalid image size {width}×{height}: both sides must be at least 1"
                ),
                SizeProblem::SideTooLong { max, limit } => write!(
                    f,
                    "image size {width}×{height} is too large: sides may be at most {max} pixels ({limit})"
                ),
                SizeProblem::TooManyPixels { max, limit } => write!(
                    f,
                    "image size {width}×{height} has {} pixels, too many: at most {max} are allowed ({limit})",
                    *width as u64 * *height as u64
                ),
                SizeProblem::CubeFace { face, side } => write!(
                    f,
                    "cube face {face} is {width}×{height}: the six faces of a cube map must be squares of one size ({side}×{side}, the first face's)"
                ),
            },
            Self::OutOfMemory {
                width,
                height,
                bytes,
            } => write!(
                f,
                "not enough memory for a {width}×{height} image ({bytes} bytes)"
            ),
            Self::BufferLength { expected, actual } => {
                write!(f, "pixel buffer has {actual} pixels, expected {expected}")
            }
            Self::Png {
                path: Some(p),
                message,
            } => write!(f, "{}: PNG error: {message}", p.display()),
            Self::Png {
                path: None,
                message,
            } => write!(f, "PNG error: {message}"),
            Self::Io { path, source } => write!(f, "{}: {source}", path.display()),
        }
    }
}
impl std::error::Error for ImageError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Self::Io { source, .. } => Some(source),
            _ => None,
        }
    }
}

/// A scene that no backend can render.
#[derive(Clone, Debug, PartialEq)]
pub enum SceneError {
    /// The camera's viewport has a zero side.
    EmptyViewport {
        /// Width in pixels.
        width: u32,
        /// Height in pixels.
        height: u32,
    },
    /// The camera's viewport is larger than any backend supports.
    ViewportTooLarge {
        /// Width in pixels.
        width: u32,
        /// Height in pixels.
        height: u32,
        /// The largest side, [`MAX_VIEWPORT_SIDE`](crate::limits::MAX_VIEWPORT_SIDE).
        max: u32,
    },
    /// The ambient light or the clear colour is NaN, infinite or negative.
    InvalidColor {
        /// Which colour (`"ambient"` or `"clear_color"`).
        what: &'static str,
    },
    /// The camera's view or projection is degenerate (e.g. eye at target,
    /// near ≥ far, fov outside (0°, 180°)).
    InvalidCamera(String),
    /// A sample count other than 1 or 4 (see [`Scene::samples`](crate::Scene::samples)).
    InvalidSamples {
        /// The scene's sample count.
        samples: u32,
    },
    /// More lights than the shaders support.
    TooManyLights {
        /// Lights in the scene.
        count: usize,
        /// The limit, [`MAX_LIGHTS`](crate::MAX_LIGHTS).
        max: usize,
    },
    /// An exposure that is not finite or beyond
    /// ±[`MAX_EXPOSURE_EV`](crate::tone::MAX_EXPOSURE_EV).
    InvalidExposure {
        /// The exposure in EV.
        ev: f32,
    },
    /// Shadow settings that the scene cannot use (see
    /// [`Shadows`](crate::shadow::Shadows)): too many maps, a size beyond
    /// [`MAX_SHADOW_MAP_SIZE`](crate::shadow::MAX_SHADOW_MAP_SIZE), a bad
    /// bias, a point light or a missing light.
    InvalidShadows(String),
    /// A light with a non-finite or negative parameter.
    InvalidLight {
        /// Light number.
        light: usize,
    },
    /// An instance whose transform is singular or not finite.
    InvalidTransform {
        /// Instance number.
        instance: usize,
    },
    /// A material with a NaN, infinite or negative colour or shininess.
    InvalidMaterial {
        /// Instance number.
        instance: usize,
    },
    /// A program that binds more textures than [`MAX_TEXTURES`](crate::program::MAX_TEXTURES)
    /// or has a uniform block over [`MAX_PARAMS_SIZE`](crate::program::MAX_PARAMS_SIZE)
    /// bytes (both backends refuse it alike).
    ProgramTooLarge {
        /// Instance number.
        instance: usize,
        /// The program's name.
        program: &'static str,
        /// Textures it binds.
        textures: usize,
        /// Size of its uniform block in bytes.
        params_size: usize,
    },
    /// A material whose texture count differs from what its program binds
    /// (for example [`Shading::Textured`](crate::Shading::Textured) without
    /// a texture).
    TextureCount {
        /// Instance number.
        instance: usize,
        /// The program's name.
        program: &'static str,
        /// Textures the program binds.
        expected: usize,
        /// Textures the material has.
        got: usize,
    },
    /// A material's texture is not of the kind its program's slot declares
    /// (a 2D texture where a cube map is sampled, or the reverse).
    TextureKind {
        /// Instance number.
        instance: usize,
        /// The program's name.
        program: &'static str,
        /// The texture slot.
        slot: usize,
        /// What the program samples there.
        expected: crate::cubemap::TextureKind,
    },
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::EmptyViewport { width, height } => {
                write!(
                    f,
                    "camera viewport is {width}×{height}: both sides must be at least 1 pixel"
                )
            }
            Self::ViewportTooLarge { width, height, max } => {
                write!(
                    f,
                    "camera viewport is {width}×{height}: sides may be at most {max} pixels"
                )
            }
            Self::InvalidColor { what } => {
                write!(f, "the scene's {what} is NaN, infinite or negative")
            }
            Self::InvalidCamera(msg) => write!(f, "invalid camera: {msg}"),
            Self::InvalidSamples { samples } => write!(
                f,
                "the scene asks for {samples} samples per pixel: 1 or 4 are supported"
            ),
            Self::TooManyLights { count, max } => {
                write!(
                    f,
                    "scene has {count} lights; the shaders support at most {max}"
                )
            }
            Self::InvalidExposure { ev } => write!(
                f,
                "exposure {ev} EV is not finite or beyond ±{} EV",
                crate::tone::MAX_EXPOSURE_EV
            ),
            Self::InvalidShadows(msg) => write!(f, "invalid shadow settings: {msg}"),
            Self::InvalidLight { light } => {
                write!(
                    f,
                    "light {light} has a NaN, infinite or negative parameter, or a spot cone \
                     outside 0 ≤ inner ≤ outer ≤ {}°",
                    crate::scene::MAX_SPOT_ANGLE_DEGS
                )
            }
            Self::InvalidTransform { instance } => {
                write!(
                    f,
                    "instance {instance} has a singular or non-finite model transform"
                )
            }
            Self::InvalidMaterial { instance } => write!(
                f,
                "instance {instance} has a material with a NaN, infinite or negative colour or shininess"
            ),
            Self::ProgramTooLarge {
                instance,
                program,
                textures,
                params_size,
            } => write!(
                f,
                "instance {instance}: program `{program}` binds {textures} texture(s) and a \
                 {params_size}-byte uniform block; the limits are {} textures and {} bytes",
                crate::program::MAX_TEXTURES,
                crate::program::MAX_PARAMS_SIZE
            ),
            Self::TextureCount {
                instance,
                program,
                expected,
                got,
            } => {
                write!(
                    f,
                    "instance {instance}: program `{program}` binds {expected} texture(s) but its material has {got}"
                )
            }
            Self::TextureKind {
                instance,
                program,
                slot,
                expected,
            } => write!(
                f,
                "instance {instance}: program `{program}` samples texture {slot} as a {expected}, but the material's texture {slot} is not one"
            ),
        }
    }
}
impl std::error::Error for SceneError {}

/// The error every backend's error converts into.
#[derive(Debug)]
pub enum RenderError {
    /// The scene is invalid whatever the backend.
    Scene(SceneError),
    /// The output image could not be produced.
    Image(ImageError),
    /// A backend-specific failure (no adapter, device lost, ...).
    Backend {
        /// Which backend.
        backend: &'static str,
        /// What went wrong and, where known, how to fix it.
        message: String,
    },
}

impl fmt::Display for RenderError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Scene(e) => e.fmt(f),
            Self::Image(e) => e.fmt(f),
            Self::Backend { backend, message } => write!(f, "{backend} backend: {message}"),
        }
    }
}
impl std::error::Error for RenderError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Self::Scene(e) => Some(e),
            Self::Image(e) => Some(e),
            Self::Backend { .. } => None,
        }
    }
}
impl From<SceneError> for RenderError {
    fn from(e: SceneError) -> Self {
        Self::Scene(e)
    }
}
impl From<ImageError> for RenderError {
    fn from(e: ImageError) -> Self {
        Self::Image(e)
    }
}
