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
//! - [`GpuField`]: the plain-bits promise that GPU structs made of them
//!   inherit (without becoming `Pod` themselves).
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
/// [`bytemuck::Pod`] promises — implemented by the scalar and glam types,
/// by arrays of `GpuField`s, and by the tagged values of this crate, which
/// are deliberately not `Pod` (see the module docs: `Pod` would let
/// `bytemuck::cast` retag them).
///
/// A `#[repr(C)]` struct whose fields are all `GpuField` and which has no
/// padding is `GpuField` itself; the `shaders` crate's `wgsl_struct!`
/// declares exactly that, checking both conditions at compile time, and
/// keeps the struct non-`Pod` too, so two GPU structs of the same layout
/// (say, one with `Point3<World>` fields and one with `Point3<Model>`) do
/// not cast into each other.
///
/// # Safety
///
/// Implementors must satisfy every requirement of [`bytemuck::Pod`]
/// (except being `Pod`): `Copy + 'static`, no padding bytes, every bit
/// pattern a valid value, no interior mutability, and a layout fixed by
/// `#[repr(C)]` or `#[repr(transparent)]`. (Not a subtrait of
/// [`bytemuck::NoUninit`], which bytemuck gives arrays only of `Pod`
/// elements; the tagged values and `wgsl_struct!` structs implement
/// `NoUninit` themselves.)
pub unsafe trait GpuField: Copy + bytemuck::Zeroable + 'static {}

/// Implements [`GpuField`] for `Pod` types (no blanket impl over `Pod`, so
/// that a struct of `GpuField`s can be `GpuField` without being `Pod`, and
/// arrays of such structs can be too).
macro_rules! gpu_field_for_pod {
    ($($ty:ty),* $(,)?) => {$(
        // SAFETY: the type is `Pod`, which is exactly the promise `GpuField`
        // makes.
        unsafe impl GpuField for $ty {}
    )*};
}

gpu_field_for_pod!(
    u8,
    i8,
    u16,
    i16,
    u32,
    i32,
    u64,
    i64,
    f32,
    f64,
    glam::Vec2,
    glam::Vec3,
    glam::Vec4,
    glam::Mat2,
    glam::Mat3,
    glam::Mat4,
    glam::Quat,
);

// SAFETY: an array of `GpuField`s has no padding between its elements (the
// stride of `T` is its size), every bit pattern of every element is valid,
// and arrays are `Copy + 'static` with a fixed layout when `T` is.
unsafe impl<T: GpuField, const N: usize> GpuField for [T; N] {}
