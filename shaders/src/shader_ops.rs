//! The operations of the shader subset whose WGSL form depends on the
//! operand types, made explicit so that the `shader!` translation, which
//! sees syntax, always emits valid WGSL:
//!
//! - `a * b` in a shader is checked by [`ShaderMul`]: products of scalars,
//!   vectors, normals and linear colours (component-wise), `Mat4 * Mat4`
//!   (composition) and `GpuNormalMatrix * Normal3`. A matrix applied to a
//!   point or vector with `*` does not compile inside a shader;
//! - [`MatrixOps::transform_point`], [`MatrixOps::transform_vector`] and
//!   [`Projection::project`] apply a `Mat4` (w = 1, w = 0, and to clip space).
//!
//! All of them compile to the same code as the typed-math operators they
//! call.

use core::ops::Mul;

use typed_math::{AffineFrame, ClipOf, ClipPointOf, Color, LinearRgb, LinearRgba, Mat4, Transform};
use typed_math::{Dir3, Normal3, Point2, Point3, Vec2, Vec3};

use crate::layout::GpuNormalMatrix;

/// Values whose `*` is component-wise (or scalar) in WGSL as in Rust.
pub trait Componentwise {}
impl Componentwise for f32 {}
impl Componentwise for u32 {}
impl Componentwise for i32 {}
impl<F> Componentwise for Vec2<F> {}
impl<F> Componentwise for Vec3<F> {}
impl<F> Componentwise for Point2<F> {}
impl<F> Componentwise for Point3<F> {}
impl<F> Componentwise for Normal3<F> {}
impl<F> Componentwise for Dir3<F> {}
impl Componentwise for Color<LinearRgb> {}
impl Componentwise for Color<LinearRgba> {}

/// A product a shader may compute with `*`.
#[diagnostic::on_unimplemented(
    message = "`{Self} * {Rhs}` is not supported in shaders",
    label = "no WGSL product for these operand types",
    note = "apply a `Mat4` to a point with `m.transform_point(p)`, to a vector with \
            `m.transform_vector(v)`, and project a point with `m.project(p)`",
    note = "`*` in shaders multiplies scalars, vectors, normals and linear colours component-wise, \
            composes `Mat4`s, and applies a `GpuNormalMatrix` to a `Normal3`"
)]
pub trait ShaderMul<Rhs> {
    /// The product's type.
    type Output;
    /// The product.
    fn mul(self, rhs: Rhs) -> Self::Output;
}

impl<A: Componentwise + Mul<B>, B: Componentwise> ShaderMul<B> for A {
    type Output = <A as Mul<B>>::Output;
    #[inline(always)]
    fn mul(self, rhs: B) -> Self::Output {
        self * rhs
    }
}

impl<S, D, T: MatrixOperand<S, D>> ShaderMul<T> for Mat4<S, D> {
    type Output = T::Product;
    #[inline(always)]
    fn mul(self, rhs: T) -> Self::Output {
        rhs.premultiply(self)
    }
}

/// What a shader may multiply a `Mat4<S, D>` by with `*`: another matrix.
#[diagnostic::on_unimplemented(
    message = "`Mat4<{S}, {D}> * {Self}` is not supported in shaders",
    label = "`*` on a Mat4 in a shader composes matrices only",
    note = "apply a `Mat4` to a point with `m.transform_point(p)`, to a vector with \
            `m.transform_vector(v)`, and project a point with `m.project(p)`"
)]
pub trait MatrixOperand<S, D> {
    /// The product's type.
    type Product;
    /// `m * self`.
    fn premultiply(self, m: Mat4<S, D>) -> Self::Product;
}

impl<R, S, D> MatrixOperand<S, D> for Mat4<R, S>
where
    Mat4<S, D>: Mul<Mat4<R, S>>,
{
    type Product = <Mat4<S, D> as Mul<Mat4<R, S>>>::Output;
    #[inline(always)]
    fn premultiply(self, m: Mat4<S, D>) -> Self::Product {
        m * self
    }
}

impl<S, D, T: NormalOperand<S>> ShaderMul<T> for GpuNormalMatrix<S, D> {
    type Output = Normal3<D>;
    #[inline(always)]
    fn mul(self, n: T) -> Normal3<D> {
        self.transform_normal(n.into_normal())
    }
}

/// What a normal matrix applies to in a shader: normals of its source frame.
#[diagnostic::on_unimplemented(
    message = "a normal matrix from `{S}` cannot transform `{Self}`",
    label = "normal matrices transform normals (`Normal3`) of their source frame",
    note = "positions and vectors transform with the model matrix: `m.transform_point(p)`, \
            `m.transform_vector(v)`"
)]
pub trait NormalOperand<S> {
    /// The normal.
    fn into_normal(self) -> Normal3<S>;
}

impl<S> NormalOperand<S> for Normal3<S> {
    #[inline(always)]
    fn into_normal(self) -> Normal3<S> {
        self
    }
}

/// `a * b` as a shader computes it (what `shader!` turns `*` into).
#[inline(always)]
pub fn mul<A: ShaderMul<B>, B>(a: A, b: B) -> A::Output {
    a.mul(b)
}

/// Applying an affine `Mat4` in a shader.
pub trait MatrixOps<S, D> {
    /// The point `p` (w = 1) in the destination frame.
    fn transform_point(self, p: Point3<S>) -> Point3<D>;
    /// The vector `v` (w = 0) in the destination frame.
    fn transform_vector(self, v: Vec3<S>) -> Vec3<D>;
}

impl<S: AffineFrame, D: AffineFrame> MatrixOps<S, D> for Mat4<S, D> {
    #[inline(always)]
    fn transform_point(self, p: Point3<S>) -> Point3<D> {
        self.transform(p)
    }
    #[inline(always)]
    fn transform_vector(self, v: Vec3<S>) -> Vec3<D> {
        self.transform(v)
    }
}

/// Projecting with a `Mat4<S, ClipOf<V>>` in a shader: into the clip space
/// of the camera whose view frame is `V` (the main camera's `Clip`, or a
/// shadow-casting light's [`LightClip`](crate::shadow::LightClip)).
/// `P` is the point: a `Point3<S>`, or in a `#![wide]` module's lanes a
/// `Wide<Point3<S>>`.
pub trait Projection<P> {
    /// The clip-space point type of the camera.
    type Clip;
    /// The point `p` in homogeneous clip space.
    fn project(self, p: P) -> Self::Clip;
}

impl<S: AffineFrame, V> Projection<Point3<S>> for Mat4<S, ClipOf<V>> {
    type Clip = ClipPointOf<V>;
    #[inline(always)]
    fn project(self, p: Point3<S>) -> ClipPointOf<V> {
        self.transform(p)
    }
}

/// Component access in shaders (WGSL `.x`, `.y`, `.z`).
pub trait Components {
    /// The x component.
    fn x(self) -> f32;
    /// The y component.
    fn y(self) -> f32;
}

/// The z component in shaders (WGSL `.z`).
pub trait Components3: Components {
    /// The z component.
    fn z(self) -> f32;
}

macro_rules! components {
    ($($ty:ident: $($c:ident)*;)*) => {$(
        impl<F> Components for $ty<F> {
            #[inline(always)]
            fn x(self) -> f32 {
                self.to_glam().x
            }
            #[inline(always)]
            fn y(self) -> f32 {
                self.to_glam().y
            }
        }
        $(impl<F> Components3 for $ty<F> {
            #[inline(always)]
            fn $c(self) -> f32 {
                self.to_glam().z
            }
        })*
    )*};
}

components! {
    Vec2: ;
    Point2: ;
    Vec3: z;
    Point3: z;
    Normal3: z;
}

/// A normal's components as a vector, for dot products with light
/// directions in the same frame (WGSL: the same `vec3`).
pub trait NormalToVec<F> {
    /// The normal as a vector (not a transform: normals and vectors
    /// transform differently, so convert after transforming).
    fn to_vec(self) -> Vec3<F>;
}

impl<F> NormalToVec<F> for Normal3<F> {
    #[inline(always)]
    fn to_vec(self) -> Vec3<F> {
        Vec3::from_glam(self.to_glam())
    }
}

/// How many of the frame's lights to loop over: `frame.light_count`,
/// at most [`MAX_LIGHTS`](crate::uniforms::MAX_LIGHTS).
///
/// The GPU backend compiles each pipeline for the light count of the
/// scene it draws, and this call is where that count enters the shader:
/// in WGSL it is `min(frame.light_count, SPEC_LIGHT_COUNT)`, with
/// `SPEC_LIGHT_COUNT` a pipeline-overridable constant set to the scene's
/// count, so the driver knows the trip count of the light loop. The value
/// is the same on both backends.
#[inline(always)]
pub fn scene_light_count(frame: &crate::FrameUniforms) -> u32 {
    frame.light_count.min(crate::uniforms::MAX_LIGHTS as u32)
}

/// How many shadow maps the frame has: `frame.shadow_count`, at most
/// [`MAX_SHADOW_MAPS`](crate::shadow::MAX_SHADOW_MAPS).
///
/// As [`scene_light_count`]: in WGSL `min(frame.shadow_count,
/// SPEC_SHADOW_COUNT)`, the constant set per pipeline to the scene's count,
/// so that a scene without shadows compiles no shadow lookup at all (a
/// software rasterizer such as lavapipe otherwise runs the lookup's
/// texture sampling under a lane mask for every fragment).
#[inline(always)]
pub fn scene_shadow_count(frame: &crate::FrameUniforms) -> u32 {
    frame
        .shadow_count
        .min(crate::shadow::MAX_SHADOW_MAPS as u32)
}

/// Whether a light of `kind` (a `LIGHT_*` code) is in use in the frame.
///
/// Guard the code of one light kind with it (`scene_has_light_kind(frame,
/// LIGHT_SPOT) && light.kind == LIGHT_SPOT`): the result is the same, and
/// the GPU backend, which compiles each pipeline for the kinds the scene
/// has (`SPEC_LIGHT_KINDS`, a pipeline-overridable constant), then
/// compiles no code for the kinds it lacks.
#[inline(always)]
pub fn scene_has_light_kind(frame: &crate::FrameUniforms, kind: u32) -> bool {
    frame.light_kinds.checked_shr(kind).unwrap_or(0) & 1 != 0
}

/// The frame's tone curve, a `TONE_*` code of [`crate::tone`]:
/// `frame.tone_mapping`.
///
/// As [`scene_light_count`]: the GPU backend compiles each pipeline for the
/// curve of the scene it draws (`SPEC_TONE_MAPPING`), so that the driver
/// compiles that curve alone instead of running every curve under a lane
/// mask for each fragment. The value is the same on both backends.
#[inline(always)]
pub fn scene_tone_mapping(frame: &crate::FrameUniforms) -> u32 {
    frame.tone_mapping
}

/// What shader modules import: the explicit matrix operations, component
/// access and the scene values the GPU specializes pipelines on.
pub mod prelude {
    pub use super::{
        Components, Components3, MatrixOps, NormalToVec, Projection, scene_has_light_kind,
        scene_light_count, scene_shadow_count, scene_tone_mapping,
    };
}
