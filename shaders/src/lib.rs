//! # shaders
//!
//! The contract both backends implement: the [`Scene`] description, meshes
//! and their generators and OBJ reader and writer, the RGBA8 sRGB [`Image`],
//! textures with sampler settings, the [`Backend`] trait, and shader
//! [`Program`]s written once in Rust over typed-math with [`shader!`]: the
//! CPU runs the Rust, the GPU the WGSL translated from it at compile time
//! (start at [`writing_shaders`]). The built-in models ([`shading`]) are
//! written that way, and so are [`sprites`], [`text`] and [`lines`]. Host and
//! shader structs are declared once ([`layout`]); the size limits every
//! backend enforces are in one table, [`limits`].
//!
//! A scene is plain data — a camera, lights, and instances of meshes with
//! materials — validated once and rendered by any [`Backend`]: here the CPU
//! one from the `soft-raster` crate (`gpu_backend::GpuBackend` is used the
//! same way).
//!
//! ```
//! use std::sync::Arc;
//! use shaders::{generate, Backend, Camera, Instance, Light, Material, Scene, Shading};
//! use typed_math::{degs, linear_rgb, linear_rgba, Dir3, Mat4, Point3, Vec3};
//!
//! // A 160×120 camera three units in front of the origin, looking at it.
//! let camera = Camera::look_at(Point3::new(0.0, 0.0, 3.0), Point3::ORIGIN, degs(45.0), 160, 120)?;
//! let mut scene = Scene::new(camera);
//! scene.add_light(Light::Directional {
//!     direction: Dir3::new(Vec3::new(-1.0, -1.0, -1.0)).unwrap(),
//!     color: linear_rgb(1.0, 1.0, 1.0),
//!     intensity: 1.0,
//! });
//! scene.add(Instance {
//!     mesh: Arc::new(generate::uv_sphere(1.0, 32, 16)?),
//!     transform: Mat4::IDENTITY,
//!     material: Material::new(Shading::Lambert, linear_rgba(0.8, 0.3, 0.2, 1.0)),
//! });
//! scene.validate()?;
//!
//! let image = soft_raster::SoftBackend::new().render(&scene)?;
//! assert_eq!((image.width(), image.height()), (160, 120));
//! // The sphere is in the middle, the clear colour in the corner.
//! assert_ne!(image.pixel(80, 60), image.pixel(0, 0));
//! // image.save_png("sphere.png")?;
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
#![warn(missing_docs)]

// `shader!` expands to `::shaders::` paths, here too.
extern crate self as shaders;

/// bytemuck, re-exported for the code `wgsl_struct!` and `varyings!` generate.
pub use bytemuck;
pub use shader_macros::shader;
/// typed-math, re-exported for the code `shader!` generates.
pub use typed_math;

pub mod backend;
pub mod cpu;
pub mod cubemap;
pub mod derivatives;
pub mod error;
mod id;
pub mod image;
pub mod layout;
pub mod limits;
pub mod lines;
pub mod mesh;
pub mod mipmap;
pub mod program;
pub mod raster_state;
pub mod scene;
pub mod shader_ops;
pub mod shading;
pub mod shadow;
pub mod sky;
pub mod sprites;
pub mod text;
pub mod texture;
pub mod tone;
pub mod uniforms;
pub mod wide;
pub mod writing_shaders;

pub use backend::Backend;
pub use derivatives::QuadNeighbours;
pub use error::{ImageError, MeshError, ObjError, RenderError, SceneError, SizeProblem};
pub use image::Image;
pub use limits::DecodeLimits;
pub use mesh::{Mesh, MeshId, generate, load_obj, parse_obj, save_obj, smooth_normals, write_obj};
pub use program::{DynProgram, FragmentInput, NoParams, Program, VaryingBlock};
pub use raster_state::{CullMode, DepthCompare, FrontFace, RasterState};
pub use scene::{Blend, Camera, Instance, Light, Material, Projection, Scene, Shading};
pub use shadow::{LightClip, LightView, ShadowMaps, Shadows};
pub use texture::{AddressMode, FilterMode, Texture, TextureId};
pub use tone::ToneMapping;
pub use uniforms::{FrameUniforms, InstanceUniforms, LightUniform, MAX_LIGHTS, Vertex};

typed_math::frame! {
    /// Texture-coordinate space: (0, 0) at the top-left texel corner of the
    /// image, (1, 1) at the bottom-right; outside [0, 1] the texture's
    /// address mode applies.
    pub struct Uv;
}
