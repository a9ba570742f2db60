//! Plain bits for GPU-facing structs, without a retagging cast.
//!
//! Every tagged value is, byte for byte, its glam value, so it can be
//! uploaded and stored in `#[repr(C)]` uniform and vertex structs. But if it
//! were [`bytemuck::Pod`], `bytemuck::cast` and `cast_slice` would convert
//! between any two tags of the same size: `Point3<World>` to
//! `Point3<Model>`, a point to a vector, `Mat4<Model, World>` to
//! `Mat4<World, Model>`, sRGB to linear. So tagged values implement only:
//!
//! - [`bytemuck::NoUninit`] and [`bytemuck::Zeroable`]: they can be viewed
//!   as bytes ([`bytemuck::bytes_of`], `cast_slice::<_, u8>`) and zeroed, but
//!   not produced from bytes, so no cast ends in a tagged type;
//! - [`bytemuck::TransparentWrapper`] of their glam value: zero-copy
//!   conversion between glam and one tagged type the caller names
//!   (`Point3::<Model>::slice_from_glam`, `wrap_slice`, `peel_slice`), which
//!   cannot change the tag by itself;
//! - [`GpuField`]: the promise that lets a GPU struct made of them be `Pod`.
//!
//! ```compile_fail
//! use typed_math::{Model, Point3, World};
//! let p = Point3::<World>::new(1.0, 2.0, 3.0);
//! let _: Point3<Model> = bytemuck::cast(p);
//! ```
//!
//! ```
//! use bytemuck::TransparentWrapper;
//! use typed_math::{Model, Point3};
//! let raw = [glam::Vec3::ZERO, glam::Vec3::X];
//! let typed: &[Point3<Model>] = Point3::wrap_slice(&raw);
//! assert_eq!(typed[1], Point3::new(1.0, 0.0, 0.0));
//! assert_eq!(bytemuck::cast_slice::<_, u8>(typed).len(), 24);
//! ```

/// A type whose every bit pattern is a valid value, with no padding, no
/// uninitialized bytes and no interior mutability — what
/// [`bytemuck::Pod`] promises — implemented by every `Pod` type and by
/// the tagged values of this crate, which are deliberately not `Pod` (see
/// the module docs: `Pod` would let `bytemuck::cast` retag them).
///
/// A `#[repr(C)]` struct whose fields are all `GpuField` and which has no
/// padding may soundly be declared `Pod` by hand; the `shaders` crate's
/// `wgsl_struct!` does exactly that, checking both conditions at compile
/// time. Such a struct can then be cast to another struct of the same
/// layout: the tags of its fields are part of its declaration, so a GPU
/// struct should be declared once, with the frames its shader expects.
///
/// # Safety
///
/// Implementors must satisfy every requirement of [`bytemuck::Pod`]
/// (except being `Pod`): `Copy + 'static`, no padding bytes, every bit
/// pattern a valid value, no interior mutability, and a layout fixed by
/// `#[repr(C)]` or `#[repr(transparent)]`.
pub unsafe trait GpuField: bytemuck::NoUninit + bytemuck::Zeroable {}

// SAFETY: `Pod` is exactly the promise `GpuField` makes.
unsafe impl<T: bytemuck::Pod> GpuField for T {}
