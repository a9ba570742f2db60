//! Host ↔ shader data layouts with one source of truth.
//!
//! Every struct shared with WGSL is declared once, in Rust, through
//! [`wgsl_struct!`](crate::wgsl_struct) (uniforms) or
//! [`wgsl_vertex!`](crate::wgsl_vertex) (vertex inputs). The macros emit a
//! `#[repr(C)]`, `Pod` Rust struct *and* its WGSL declaration; the shader
//! sources are assembled as "generated declarations + hand-written code", so
//! the two sides cannot drift. Tests additionally parse every shader with
//! naga and compare naga's computed offsets and sizes with `offset_of!`.

use std::fmt::Write as _;

use typed_math::{Color, LinearRgb, LinearRgba, Mat4, Normal3, NormalMatrix, Point2, Point3, Vec3};

/// Re-exported for [`wgsl_struct!`](crate::wgsl_struct): the field types a
/// shared struct may hold.
pub use typed_math::GpuField;

/// `T` from exactly `size_of::<T>()` bytes at any alignment, `None` for
/// another length: how the CPU backend reads a material block or a
/// varying block back into the program's own struct type.
///
/// Crate-private on purpose: bytemuck has no bytes-to-`T` path for
/// `GpuField` types (that is what keeps them from retagging), and this is
/// used only where the type is the program's own declaration.
pub(crate) fn read_plain<T: GpuField>(bytes: &[u8]) -> Option<T> {
    if bytes.len() != core::mem::size_of::<T>() {
        return None;
    }
    let mut value = T::zeroed();
    // SAFETY: `value` is a live, exclusively borrowed `T` of exactly
    // `bytes.len()` bytes, and `bytes` cannot overlap it. `GpuField`
    // promises that every bit pattern of `T` is a valid value and that `T`
    // has no padding, so any bytes written over it leave a valid `T`.
    unsafe {
        core::ptr::copy_nonoverlapping(
            bytes.as_ptr(),
            (&mut value as *mut T).cast::<u8>(),
            bytes.len(),
        );
    }
    Some(value)
}

/// A Rust type with a known WGSL spelling and an identical memory layout
/// when placed at a correctly aligned offset.
///
/// Plain bits ([`GpuField`]), not necessarily `Pod`: typed-math's tagged
/// values are deliberately not `Pod`, so that `bytemuck::cast` cannot retag
/// them.
pub trait WgslType: GpuField {
    /// The vertex attribute format of this type, if it can be one.
    const VERTEX_FORMAT: Option<VertexFormat> = None;
    /// WGSL's `AlignOf` for this type.
    const ALIGN: usize;
    /// WGSL's `SizeOf` for this type.
    const SIZE: usize;
    /// Whether the type is a struct or an array (aligned to 16 bytes in the
    /// uniform address space).
    const COMPOSITE: bool = false;
    /// The WGSL type, e.g. `vec4<f32>`.
    fn wgsl_type() -> String;
}

macro_rules! wgsl_scalar_types {
    ($($ty:ty => $wgsl:literal ($align:literal, $size:literal) $(as $format:ident)?),* $(,)?) => {$(
        impl WgslType for $ty {
            $(const VERTEX_FORMAT: Option<VertexFormat> = Some(VertexFormat::$format);)?
            const ALIGN: usize = $align;
            const SIZE: usize = $size;
            fn wgsl_type() -> String {
                $wgsl.to_owned()
            }
        }
    )*};
}

wgsl_scalar_types! {
    f32 => "f32" (4, 4),
    u32 => "u32" (4, 4),
    i32 => "i32" (4, 4),
    glam::Vec2 => "vec2<f32>" (8, 8) as Float32x2,
    glam::Vec3 => "vec3<f32>" (16, 12) as Float32x3,
    glam::Vec4 => "vec4<f32>" (16, 16) as Float32x4,
    glam::Mat4 => "mat4x4<f32>" (16, 64),
    Color<LinearRgb> => "vec3<f32>" (16, 12) as Float32x3,
    Color<LinearRgba> => "vec4<f32>" (16, 16) as Float32x4,
}

impl<F: 'static> WgslType for Point2<F> {
    const VERTEX_FORMAT: Option<VertexFormat> = Some(VertexFormat::Float32x2);
    const ALIGN: usize = 8;
    const SIZE: usize = 8;
    fn wgsl_type() -> String {
        "vec2<f32>".to_owned()
    }
}
impl<F: 'static> WgslType for Point3<F> {
    const VERTEX_FORMAT: Option<VertexFormat> = Some(VertexFormat::Float32x3);
    const ALIGN: usize = 16;
    const SIZE: usize = 12;
    fn wgsl_type() -> String {
        "vec3<f32>".to_owned()
    }
}
impl<F: 'static> WgslType for Vec3<F> {
    const VERTEX_FORMAT: Option<VertexFormat> = Some(VertexFormat::Float32x3);
    const ALIGN: usize = 16;
    const SIZE: usize = 12;
    fn wgsl_type() -> String {
        "vec3<f32>".to_owned()
    }
}
impl<F: 'static> WgslType for Normal3<F> {
    const VERTEX_FORMAT: Option<VertexFormat> = Some(VertexFormat::Float32x3);
    const ALIGN: usize = 16;
    const SIZE: usize = 12;
    fn wgsl_type() -> String {
        "vec3<f32>".to_owned()
    }
}
impl<S: 'static, D: 'static> WgslType for Mat4<S, D> {
    const ALIGN: usize = 16;
    const SIZE: usize = 64;
    fn wgsl_type() -> String {
        "mat4x4<f32>".to_owned()
    }
}
impl<T: WgslType, const N: usize> WgslType for [T; N]
where
    [T; N]: GpuField,
{
    const ALIGN: usize = T::ALIGN;
    const SIZE: usize = N * round_up(T::ALIGN, T::SIZE);
    const COMPOSITE: bool = true;
    fn wgsl_type() -> String {
        format!("array<{}, {N}>", T::wgsl_type())
    }
}

/// A normal matrix laid out as WGSL's `mat3x3<f32>`: three columns, each
/// padded to 16 bytes.
#[repr(C)]
pub struct GpuNormalMatrix<S, D> {
    columns: [[f32; 4]; 3],
    frames: core::marker::PhantomData<fn() -> (S, D)>,
}

// SAFETY: `#[repr(C)]` of `[[f32; 4]; 3]` (Pod, no padding) and a zero-sized
// PhantomData; every bit pattern is a valid value.
unsafe impl<S: 'static, D: 'static> bytemuck::Zeroable for GpuNormalMatrix<S, D> {}
// SAFETY: as above: no padding, no uninitialized bytes, no interior
// mutability; `PhantomData<fn() -> (S, D)>` is `Copy + 'static`. Not `Pod`,
// like typed-math's matrices, so that no cast swaps its frames.
unsafe impl<S: 'static, D: 'static> bytemuck::NoUninit for GpuNormalMatrix<S, D> {}
// SAFETY: as above, and every bit pattern is a valid value.
unsafe impl<S: 'static, D: 'static> GpuField for GpuNormalMatrix<S, D> {}

impl<S, D> Clone for GpuNormalMatrix<S, D> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<S, D> Copy for GpuNormalMatrix<S, D> {}
impl<S, D> PartialEq for GpuNormalMatrix<S, D> {
    fn eq(&self, other: &Self) -> bool {
        self.columns == other.columns
    }
}
impl<S, D> core::fmt::Debug for GpuNormalMatrix<S, D> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("GpuNormalMatrix")
            .field("columns", &self.columns)
            .finish()
    }
}

impl<S, D> From<NormalMatrix<S, D>> for GpuNormalMatrix<S, D> {
    fn from(m: NormalMatrix<S, D>) -> Self {
        let c = m.to_glam().to_cols_array_2d();
        Self {
            columns: c.map(|[x, y, z]| [x, y, z, 0.0]),
            frames: core::marker::PhantomData,
        }
    }
}

impl<S, D> GpuNormalMatrix<S, D> {
    /// `n` in the destination frame: the columns scaled by `n`'s
    /// components and summed, as glam's `Mat3 * Vec3` does (the same bits as
    /// unpacking the matrix first, without the unpacking).
    #[inline(always)]
    pub fn transform_normal(&self, n: Normal3<S>) -> Normal3<D> {
        let [c0, c1, c2] = self.columns.map(|[x, y, z, _]| glam::Vec3::new(x, y, z));
        let v = n.to_glam();
        Normal3::from_glam(c0 * v.x + c1 * v.y + c2 * v.z)
    }

    /// The matrix back in its typed CPU form (what the CPU shaders use).
    pub fn to_normal_matrix(&self) -> NormalMatrix<S, D> {
        let c = self.columns.map(|[x, y, z, _]| glam::Vec3::new(x, y, z));
        NormalMatrix::from_glam(glam::Mat3::from_cols(c[0], c[1], c[2]))
    }
}

impl<S: 'static, D: 'static> WgslType for GpuNormalMatrix<S, D> {
    const ALIGN: usize = 16;
    const SIZE: usize = 48;
    fn wgsl_type() -> String {
        "mat3x3<f32>".to_owned()
    }
}

/// `n` rounded up to a multiple of `align` (WGSL's `roundUp`).
pub const fn round_up(align: usize, n: usize) -> usize {
    n.div_ceil(align) * align
}

/// Where a member of type `T` starts in WGSL's uniform address space when
/// the previous member ends at `end`: structs and arrays align to 16 there.
pub const fn uniform_offset<T: WgslType>(end: usize) -> usize {
    let align = if T::COMPOSITE {
        round_up(16, T::ALIGN)
    } else {
        T::ALIGN
    };
    round_up(align, end)
}

/// One field of a shared struct as Rust lays it out.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct WgslMember {
    /// Field name, identical on both sides.
    pub name: &'static str,
    /// WGSL type of the field.
    pub wgsl_type: String,
    /// Byte offset in the Rust struct (`offset_of!`).
    pub offset: usize,
    /// Vertex attribute location, for vertex-input structs.
    pub location: Option<u32>,
    /// The field's vertex attribute format, if its type has one.
    pub vertex_format: Option<VertexFormat>,
}

/// A Rust struct mirrored by a generated WGSL struct declaration.
pub trait WgslStruct: WgslType {
    /// The struct's name on both sides.
    const NAME: &'static str;
    /// The fields in declaration order.
    fn members() -> Vec<WgslMember>;
    /// The WGSL declaration of this struct.
    fn declaration() -> String {
        let mut s = format!("struct {} {{\n", Self::NAME);
        for m in Self::members() {
            let loc = m
                .location
                .map(|l| format!("@location({l}) "))
                .unwrap_or_default();
            let _ = writeln!(s, "    {loc}{}: {},", m.name, m.wgsl_type);
        }
        s.push_str("}\n");
        s
    }
}

/// Declares a uniform struct shared with WGSL: a `#[repr(C)]` Rust struct
/// of plain bits plus its [`WgslStruct`] declaration. Padding must be
/// explicit (the macro refuses implicit padding at compile time); the naga
/// layout test checks the rest.
///
/// The struct is [`GpuField`] (checked at compile time: every field is a
/// `GpuField` and the fields fill the struct without padding), so it can be
/// uploaded (`bytemuck::bytes_of`), zeroed, and nested in other such
/// structs. It is not `Pod`, like the typed-math values it holds: bytemuck
/// can view it as bytes but cannot produce it from bytes, so two structs of
/// the same layout do not cast into each other (which would retag every
/// field):
///
/// ```compile_fail
/// use typed_math::{Model, Point3, World};
/// shaders::wgsl_struct! {
///     /// A light in world space.
///     pub struct WorldLight { pub position: Point3<World>, pub intensity: f32 }
/// }
/// shaders::wgsl_struct! {
///     /// The same layout in model space.
///     pub struct ModelLight { pub position: Point3<Model>, pub intensity: f32 }
/// }
/// let light = WorldLight { position: Point3::ORIGIN, intensity: 1.0 };
/// let _retagged: ModelLight = bytemuck::cast(light);
/// ```
///
/// ```compile_fail
/// shaders::wgsl_struct! {
///     /// Implicit padding after `a`: refused.
///     pub struct Padded { pub a: f32, pub b: glam::Vec4 }
/// }
/// ```
#[macro_export]
macro_rules! wgsl_struct {
    ($($item:tt)*) => {
        $crate::__wgsl_struct!(false, true, $($item)*);
    };
}

/// Declares a vertex-input struct shared with WGSL: like
/// [`wgsl_struct!`](crate::wgsl_struct), with `@location(i)` attributes
/// numbered in field order, and a [`VertexLayout`] for the GPU pipeline.
///
/// ```
/// use shaders::layout::{VertexLayout, WgslStruct};
/// shaders::wgsl_vertex! {
///     /// A textured 2D vertex.
///     pub struct Vertex2d { pub position: glam::Vec2, pub uv: glam::Vec2 }
/// }
/// assert!(Vertex2d::declaration().contains("@location(1) uv: vec2<f32>,"));
/// assert_eq!(Vertex2d::attributes().len(), 2);
/// ```
///
/// A field that cannot be a vertex attribute is a compile error:
///
/// ```compile_fail
/// shaders::wgsl_vertex! {
///     /// Not a vertex: a `u32` has no float vertex format here.
///     pub struct Bad { pub position: glam::Vec3, pub id: u32 }
/// }
/// ```
#[macro_export]
macro_rules! wgsl_vertex {
    ($(#[$meta:meta])* pub struct $name:ident {
        $($(#[$fmeta:meta])* pub $field:ident : $ty:ty),* $(,)?
    }) => {
        $crate::__wgsl_struct!(true, false, $(#[$meta])* pub struct $name { $($(#[$fmeta])* pub $field: $ty),* });
        impl $crate::layout::VertexLayout for $name {}
        // Every field must be a vertex attribute type: checked at compile time.
        const _: () = {$(
            assert!(
                <$ty as $crate::layout::WgslType>::VERTEX_FORMAT.is_some(),
                concat!("vertex field `", stringify!($field), "` has no vertex attribute format")
            );
        )*};
    };
}

/// The body of [`wgsl_struct!`](crate::wgsl_struct) and
/// [`wgsl_vertex!`](crate::wgsl_vertex); `$numbered` gives fields locations.
#[doc(hidden)]
#[macro_export]
macro_rules! __wgsl_struct {
    ($numbered:literal, $uniform:literal, $(#[$meta:meta])* pub struct $name:ident {
        $($(#[$fmeta:meta])* pub $field:ident : $ty:ty),* $(,)?
    }) => {
        $(#[$meta])*
        #[repr(C)]
        #[derive(Clone, Copy, Debug, PartialEq, $crate::bytemuck::Zeroable)]
        // The derive names bytemuck through this crate, so user crates need
        // no bytemuck dependency of their own.
        #[bytemuck(crate = "::shaders::bytemuck")]
        pub struct $name { $($(#[$fmeta])* pub $field: $ty),* }

        // Every field is plain bits...
        const _: fn() = || {
            fn gpu_field<T: $crate::layout::GpuField>() {}
            $(gpu_field::<$ty>();)*
        };
        const _: () = {
            // ...and the fields fill the struct: no padding.
            assert!(
                core::mem::size_of::<$name>() == 0 $(+ core::mem::size_of::<$ty>())*,
                concat!("`", stringify!($name), "` has implicit padding: add explicit `_pad` fields")
            );
        };
        // SAFETY: `#[repr(C)]`, every field is `GpuField` (checked above:
        // `Copy + 'static`, no padding, every bit pattern valid, no interior
        // mutability), and the field sizes add up to the struct's size
        // (asserted above), so the struct has no padding either: it has no
        // uninitialized bytes, and every requirement of `GpuField` holds.
        // Deliberately not `Pod`: `bytemuck::cast` between two structs of
        // the same layout would retag every field (see `GpuField`).
        unsafe impl $crate::bytemuck::NoUninit for $name {}
        // SAFETY: as above.
        unsafe impl $crate::layout::GpuField for $name {}

        impl $crate::layout::WgslType for $name {
            const ALIGN: usize = {
                let mut align = 1;
                $(if <$ty as $crate::layout::WgslType>::ALIGN > align {
                    align = <$ty as $crate::layout::WgslType>::ALIGN;
                })*
                align
            };
            const SIZE: usize = {
                let mut end = 0;
                $(end = $crate::layout::uniform_offset::<$ty>(end) + <$ty as $crate::layout::WgslType>::SIZE;)*
                $crate::layout::round_up(<Self as $crate::layout::WgslType>::ALIGN, end)
            };
            const COMPOSITE: bool = true;
            fn wgsl_type() -> String {
                stringify!($name).to_owned()
            }
        }
        // A uniform block must have WGSL's uniform layout: every field where
        // WGSL puts it, and the same size, checked at compile time.
        const _: () = if $uniform {
            let mut end = 0;
            $(
                let offset = $crate::layout::uniform_offset::<$ty>(end);
                assert!(
                    offset == core::mem::offset_of!($name, $field),
                    concat!(
                        "field `", stringify!($field), "` of `", stringify!($name),
                        "` is not where WGSL's uniform layout puts it: add explicit padding \
                         fields before it (WGSL aligns vec3 and vec4 to 16 bytes, structs and arrays to 16)"
                    )
                );
                end = offset + <$ty as $crate::layout::WgslType>::SIZE;
            )*
            assert!(
                $crate::layout::round_up(<$name as $crate::layout::WgslType>::ALIGN, end)
                    == core::mem::size_of::<$name>(),
                concat!(
                    "`", stringify!($name), "` has a different size in WGSL's uniform layout: \
                     add explicit padding fields at its end to a multiple of its largest alignment"
                )
            );
        };
        impl $crate::layout::WgslStruct for $name {
            const NAME: &'static str = stringify!($name);
            fn members() -> Vec<$crate::layout::WgslMember> {
                let mut members = vec![$($crate::layout::WgslMember {
                    name: stringify!($field),
                    wgsl_type: <$ty as $crate::layout::WgslType>::wgsl_type(),
                    offset: core::mem::offset_of!($name, $field),
                    location: None,
                    vertex_format: <$ty as $crate::layout::WgslType>::VERTEX_FORMAT,
                }),*];
                if $numbered {
                    for (location, m) in members.iter_mut().enumerate() {
                        m.location = Some(location as u32);
                    }
                }
                members
            }
        }
    };
}

/// The WGSL vertex formats this project uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VertexFormat {
    /// `vec2<f32>`
    Float32x2,
    /// `vec3<f32>`
    Float32x3,
    /// `vec4<f32>`
    Float32x4,
}

/// One vertex attribute as a GPU pipeline needs it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct VertexAttribute {
    /// Shader location.
    pub location: u32,
    /// Attribute format.
    pub format: VertexFormat,
    /// Byte offset in the vertex.
    pub offset: u64,
}

/// A vertex struct usable as a vertex buffer element.
pub trait VertexLayout: WgslStruct {
    /// Bytes between consecutive vertices.
    fn stride() -> u64 {
        core::mem::size_of::<Self>() as u64
    }
    /// The attributes, derived from the same declaration as the WGSL.
    fn attributes() -> Vec<VertexAttribute> {
        Self::members()
            .into_iter()
            // `wgsl_vertex!` numbers every field and checks at compile time
            // that each has a format, so nothing is filtered out.
            .filter_map(|m| {
                Some(VertexAttribute {
                    location: m.location?,
                    format: m.vertex_format?,
                    offset: m.offset as u64,
                })
            })
            .collect()
    }
}
