//! # shaders
//!
//! The contract both backends implement: the [`Scene`] description, meshes
//! and their generators and OBJ loader, the RGBA8 sRGB [`Image`], textures
//! with sampler settings, the [`Backend`] trait, and the shading models —
//! each a WGSL source for the GPU and a Rust implementation over typed-math
//! for the CPU, sharing one set of `Pod` uniform layouts declared once (see
//! [`layout`]).
#![warn(missing_docs)]

pub mod backend;
pub mod error;
mod id;
pub mod image;
pub mod layout;
pub mod limits;
pub mod mesh;
pub mod raster_state;
pub mod scene;
pub mod shading;
pub mod texture;
pub mod uniforms;

pub use backend::Backend;
pub use error::{ImageError, MeshError, ObjError, RenderError, SceneError, SizeProblem};
pub use image::Image;
pub use limits::DecodeLimits;
pub use mesh::{Mesh, MeshId, generate, load_obj, parse_obj, smooth_normals};
pub use raster_state::{CullMode, DepthCompare, FrontFace, RasterState};
pub use scene::{Blend, Camera, Instance, Light, Material, Projection, Scene, Shading};
pub use texture::{AddressMode, FilterMode, Texture, TextureId};
pub use uniforms::{FrameUniforms, InstanceUniforms, LightUniform, MAX_LIGHTS, Vertex};

typed_math::frame! {
    /// Texture-coordinate space: (0, 0) at the top-left texel corner of the
    /// image, (1, 1) at the bottom-right; outside [0, 1] the texture's
    /// address mode applies.
    pub struct Uv;
}
