//! # Writing a shader
//!
//! A shader is a Rust module written once, in a subset of Rust over
//! typed-math types, inside [`shader!`](crate::shader). The CPU backend runs
//! the Rust as written (rustc checks its frames and colour spaces and
//! inlines it into the rasterizer); the GPU backend runs the WGSL that
//! `shader!` translates from the same source at compile time. The built-in
//! models in [`shading`](crate::shading) are written this way.
//!
//! ## A complete material
//!
//! ```
//! mod tint {
//!     use shaders::shader_ops::prelude::*;
//!     use shaders::{FrameUniforms, InstanceUniforms, Texture, Vertex};
//!     use typed_math::{ClipPoint, Color, LinearRgb, LinearRgba, Normal3, Point2, World};
//!
//!     shaders::wgsl_struct! {
//!         /// The material's uniform block (`material` in the stages).
//!         pub struct TintParams {
//!             pub tint: Color<LinearRgb>,
//!             pub strength: f32,
//!         }
//!     }
//!
//!     shaders::shader! {
//!         #![uses(shaders::shading::lighting)]
//!         use shaders::shading::lighting::unit_normal;
//!
//!         shaders::varyings! {
//!             /// What the vertex stage hands to the fragment stage.
//!             pub struct TintVaryings {
//!                 pub world_normal: Normal3<World>,
//!                 pub uv: Point2<shaders::Uv>,
//!             }
//!         }
//!
//!         #[vertex]
//!         pub fn vertex(instance: &InstanceUniforms, v: Vertex) -> (ClipPoint, TintVaryings) {
//!             let out = TintVaryings { world_normal: instance.normal_matrix * v.normal, uv: v.uv };
//!             (instance.model_to_clip.project(v.position), out)
//!         }
//!
//!         #[fragment]
//!         pub fn fragment(
//!             frame: &FrameUniforms,
//!             material: &TintParams,
//!             pattern: &Texture,
//!             v: TintVaryings,
//!         ) -> Color<LinearRgba> {
//!             let texel = pattern.sample(v.uv);
//!             let up = unit_normal(v.world_normal).dot(typed_math::Vec3::Y).max(0.0);
//!             let rgb = texel.without_alpha() * (frame.ambient + material.tint * (material.strength * up));
//!             rgb.with_alpha(texel.a())
//!         }
//!     }
//! }
//!
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! use std::sync::Arc;
//! use shaders::{AddressMode, FilterMode, Image, Material, Program, Texture};
//! use typed_math::{Color, Srgba8, linear_rgb};
//!
//! let image = Image::new(2, 2, Color::<Srgba8>::new(200, 180, 90, 255))?;
//! let texture = Arc::new(Texture::new(image, FilterMode::Bilinear, AddressMode::Repeat)?);
//! let material = Material::custom::<tint::Shader>(tint::TintParams {
//!     tint: linear_rgb(1.0, 0.5, 0.2),
//!     strength: 2.0,
//! })
//! .with_texture(texture);
//! // Put it on an `Instance` in a `Scene`: `SoftBackend` and `GpuBackend`
//! // both render it, with no change to either.
//! assert!(material.program().name().ends_with("::tint"));
//! assert!(tint::Shader::wgsl().contains("fn fragment_("));
//! # Ok(())
//! # }
//! ```
//!
//! `shader!` keeps the items, adds `pub const WGSL` (their translation),
//! `wgsl_functions()` and `wgsl_structs()` (this module's WGSL after that of
//! the modules named in `#![uses(..)]`), and, for a module with a
//! `#[vertex]` and a `#[fragment]` function, `pub struct Shader`
//! implementing [`Program`](crate::Program). [`Material::custom`](crate::Material::custom)
//! takes the program type and its uniform block.
//!
//! ## Stages and bindings
//!
//! - The vertex stage takes its bindings and one [`Vertex`](crate::Vertex)
//!   by value, and returns `(ClipPoint, YourVaryings)`.
//! - The fragment stage takes its bindings, the varyings by value and
//!   optionally a [`FragmentInput`](crate::FragmentInput) (pixel centre,
//!   depth, facing), and returns `Color<LinearRgba>`: linear radiance,
//!   which both backends then pass through the scene's exposure and tone
//!   curve ([`tone`](crate::tone); off by default) before blending.
//! - A reference parameter is a binding, named by what it binds:
//!   `frame: &FrameUniforms` (camera, lights, ambient; group 0),
//!   `instance: &InstanceUniforms` (transforms and the standard material
//!   inputs; group 1 binding 0), `material: &YourParams` (the material's
//!   uniform block, a [`wgsl_struct!`](crate::wgsl_struct) of at most
//!   [`MAX_PARAMS_SIZE`](crate::program::MAX_PARAMS_SIZE) bytes; group 1
//!   binding 1), and `name: &Texture` for each texture, in the order of the
//!   material's [`textures`](crate::Material::textures) (group 2, texture
//!   and sampler; sampled with `name.sample(uv)`, in fragment stages only),
//!   and `shadow_maps: &ShadowMaps`, the frame's shadow maps (group 0,
//!   a `texture_depth_2d_array` and a comparison sampler; fragment stages
//!   only): pass it to [`shadow_visibility`](crate::shadow::shadow_visibility)
//!   or [`light_surface_shadowed`](crate::shading::lighting::light_surface_shadowed),
//!   or look a map up with `shadow_maps.compare(map, uv, reference)`
//!   (2×2 PCF, `textureSampleCompareLevel` in WGSL).
//!   A cube map is `name: &CubeTexture` (`texture_cube<f32>` in WGSL,
//!   sampled with `name.sample(direction)`; the material's texture comes
//!   from [`Texture::from_cube`](crate::Texture::from_cube)).
//!   Helper functions take the same bindings and pass them on by name; in
//!   WGSL they are module-scope variables.
//! - Under [`FilterMode::Trilinear`](crate::FilterMode::Trilinear),
//!   `sample` takes its level of detail from the screen-space derivatives
//!   of its coordinates on both backends, as `textureSample` does: the CPU
//!   backend records the coordinates over each 2 × 2 quad (see
//!   [`derivatives`](crate::derivatives) for how, and its two documented
//!   differences).
//! - Loops over the frame's lights and shadow maps take their bounds from
//!   [`scene_light_count(frame)`](crate::shader_ops::scene_light_count) and
//!   [`scene_shadow_count(frame)`](crate::shader_ops::scene_shadow_count),
//!   and code for one light kind is guarded with
//!   [`scene_has_light_kind(frame, LIGHT_SPOT)`](crate::shader_ops::scene_has_light_kind):
//!   the values are the frame's own on both backends, and the GPU backend
//!   compiles each pipeline for the scene's counts and kinds (pipeline
//!   constants), so a scene with one directional light and no shadows runs
//!   a loop of one and no shadow or spot-light code. The built-in lighting
//!   does this; a material that reads `frame.light_count` directly works
//!   too, without the specialization.
//! - Varyings are declared with [`varyings!`](crate::varyings): points,
//!   vectors, normals, linear colours and `f32`, at most
//!   [`MAX_VARYING_FLOATS`](crate::program::MAX_VARYING_FLOATS) lanes,
//!   interpolated perspective-correctly.
//!
//! ## The subset
//!
//! | construct | notes |
//! |---|---|
//! | types | `f32`, `u32`, `i32`, `bool`; `Point2/3`, `Vec2/3`, `Normal3`, `Dir3` of any frame; `ClipPoint`, `ClipPointOf<V>`; `Color<LinearRgb>`, `Color<LinearRgba>`; `Mat4<S, D>`; `GpuNormalMatrix<S, D>`; arrays; structs declared with `wgsl_struct!`, `varyings!` or in the module |
//! | items | `use`, `const`, structs, `varyings!`/`wgsl_struct!`, free non-generic functions |
//! | statements | `let`, `let mut`, `let x: T`, assignment and compound assignment to locals and their fields, `if`/`else`, `for i in a..b`, `while`, `break`, `continue`, `return` |
//! | expressions | literals, locals, constants (`Vec3::ZERO`, `Color::<LinearRgb>::WHITE`, `f32::consts::PI`, …), fields, indexing, `+ - * / %`, comparisons, `&& \|\| !`, `as` between `f32`/`u32`/`i32`/`usize`, struct literals, `if c { a } else { b }` on two values, calls of shader functions |
//! | constructors | `Vec3::new`, `Point3::new`, `Normal3::new`, `Vec2::new`, `Point2::new`, `ClipPoint::new`, `Color::<LinearRgb(a)>::new`, `linear_rgb`, `linear_rgba`, `lerp(a, b, t)` (as `a + (b − a)·t`), `f32::max(a, b)` and the other `f32` functions below |
//! | methods | `dot cross length length_squared distance distance_squared max min clamp abs sqrt powf exp exp2 ln log2 sin cos tan asin acos atan atan2 floor ceil trunc fract recip saturate mul_elements to_vec to_normal truncate with_alpha without_alpha r g b a x y z w` |
//! | transforms | `m.transform_point(p)` (w = 1), `m.transform_vector(v)` (w = 0), `m.project(p)` to the clip space of `m`'s camera (`ClipPoint`, or `ClipPointOf<LightView>` for a light's matrix), `Mat4 * Mat4`, `normal_matrix * normal` ([`shader_ops`](crate::shader_ops)) |
//!
//! Rust's semantics are kept where WGSL differs: `fract` keeps the sign
//! (`x − trunc(x)`), `lerp` has typed-math's operation order. Left out on
//! purpose: `round` and `signum` (their WGSL counterparts round half to
//! even and give `sign(0) = 0`), `match`, closures, references other than
//! bindings, generics, integer overflow (Rust panics in debug builds where
//! WGSL wraps).
//!
//! ## Eight fragments at once: `#![wide]`
//!
//! The CPU backend shades fragments in batches. A module marked
//! `#![wide]` gets, from the same source, a `wide` submodule whose
//! functions run on [`LANES`](crate::wide::LANES) fragments at once in
//! SIMD lanes, and its program's batches are shaded eight at a time
//! ([`Program::fragment_lanes`](crate::Program::fragment_lanes), compiled
//! for AVX2 where the CPU has it). Every lane computes the bits the scalar
//! stage computes, so images do not change; the built-in models are
//! written this way. The [`wide`](crate::wide) module explains how.
//!
//! ```
//! shaders::shader! {
//!     #![wide]
//!     /// `x` in `bands` steps, dark below −0.5.
//!     pub fn band(x: f32, bands: f32) -> f32 {
//!         let mut level = 0.0;
//!         if x > 0.0 {
//!             level = (x * bands).floor() / bands;
//!         } else if x < -0.5 {
//!             level = -0.25;
//!         }
//!         level
//!     }
//! }
//! use shaders::wide::{Wide, widen};
//! // Values become `Wide<T>` (bindings and integers stay as they are).
//! let x = Wide::<f32>::from_fn(|k| k as f32 * 0.3 - 1.0);
//! let wide = wide::band(x, widen(4.0f32));
//! for k in 0..8 {
//!     assert_eq!(wide.lane(k).to_bits(), band(x.lane(k), 4.0).to_bits());
//! }
//! ```
//!
//! Within the subset above, a `#![wide]` module may not use `while`,
//! `break`, `continue` or `return` (a loop is a `for` over a range of
//! uniform bounds, and a function ends with its value), and a fragment
//! stage that takes a [`FragmentInput`](crate::FragmentInput) stays scalar
//! for now: each is a compile error at its span, and the module then stays
//! without `#![wide]`. Texture and cube-map lookups (`texture.sample(uv)`)
//! and constructors (`Point2::new(u, v)`) run once per lane inside the
//! wide code; batches whose textures read mip levels need each 2 × 2
//! quad's derivatives ([`derivatives`](crate::derivatives)). Those are
//! cheapest when every lookup is `texture.sample(v.field)`, a varyings
//! field as it arrives, outside any branch or loop: they then come from
//! the quad's varyings and the batch is shaded in lanes, where any other
//! coordinate costs three more runs of the scalar stage per quad to
//! record, and the batch is shaded by the scalar stage
//! ([`Program::DIRECT_SAMPLES`](crate::Program::DIRECT_SAMPLES)).
//! Functions of modules the
//! module calls must be wide too: name them in `#![uses(..)]` and mark
//! those modules `#![wide]`, or `#![wide(per_lane)]`, which wraps each
//! scalar function in a loop over the lanes (any code, at scalar speed).
//!
//! ## Errors
//!
//! A frame or colour-space mistake is a type error in the Rust, as
//! anywhere else in typed-math. A construct outside the subset is an error
//! at its span that says what is supported:
//!
//! ```compile_fail
//! shaders::shader! {
//!     pub fn pick(i: u32) -> f32 {
//!         match i {
//!             0 => 1.0,
//!             _ => 0.0,
//!         }
//!     }
//! }
//! ```
//!
//! ```text
//! error: `match` is not supported in shaders; use `if`/`else`. supported: literals, locals and
//!        constants, field access, indexing, arithmetic/comparison/logical operators, …
//!  --> src/lib.rs:5:9
//!   |
//! 5 |         match i {
//!   |         ^^^^^
//! ```
//!
//! A matrix applied to a point with `*` would have two WGSL forms
//! (w = 1 or w = 0), so inside a shader it does not compile:
//!
//! ```compile_fail
//! use shaders::InstanceUniforms;
//! use typed_math::{Model, Point3, World};
//! shaders::shader! {
//!     pub fn to_world(instance: &InstanceUniforms, p: Point3<Model>) -> Point3<World> {
//!         instance.model_to_world * p
//!     }
//! }
//! ```
//!
//! ```text
//! error[E0277]: `Mat4<Model, World> * Point3<Model>` is not supported in shaders
//!   = note: apply a `Mat4` to a point with `m.transform_point(p)`, to a vector with
//!           `m.transform_vector(v)`, and project a point with `m.project(p)`
//! ```
//!
//! The `tests/ui` snapshots of this crate keep each message.
