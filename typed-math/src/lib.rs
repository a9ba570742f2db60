//! # typed-math
//!
//! Frame-tagged, zero-cost geometry over [glam](https://docs.rs/glam): the
//! classic 3D bugs — adding two points, mixing coordinate frames,
//! transforming a normal with the point matrix, projecting a direction,
//! passing degrees as radians, blending sRGB-encoded colours — fail to
//! compile, while the generated code is that of plain glam.
//!
//! ```
//! use typed_math::prelude::*;
//!
//! let eye = Point3::<World>::new(0.0, 1.0, 3.0);
//! let view = Mat4::look_at(eye, Point3::ORIGIN, Vec3::Y).unwrap();
//! let proj = Mat4::perspective(degs(60.0), 16.0 / 9.0, 0.1, 100.0).unwrap();
//! let model: Mat4<Model, World> = Mat4::rotate_y(degs(30.0)).then_translate(Vec3::new(0.0, 0.5, 0.0));
//!
//! // Frames line up, so this compiles: Model -> World -> View -> Clip.
//! let mvp = model.then(view).then(proj);
//! let clip = mvp * Point3::<Model>::new(0.0, 0.0, 0.0);
//! let ndc = clip.perspective_divide().unwrap();
//! let pixel = Mat4::viewport(1920.0, 1080.0) * ndc;
//! assert!(pixel.x() > 0.0 && pixel.x() < 1920.0);
//! ```
//!
//! ## Start here: which type for what
//!
//! Every geometric type carries the coordinate frame it lives in
//! ([`Model`], [`World`], [`View`], or your own from [`frame!`]); values of
//! different frames never mix.
//!
//! | you have | use | because |
//! |---|---|---|
//! | a position (vertex, eye, light position) | [`Point3<F>`] | points subtract to vectors, add vectors, and never add to each other |
//! | a displacement or offset (`b - a`, a velocity, a translation) | [`Vec3<F>`] | vectors add, scale and transform without the translation |
//! | a direction whose length must be 1 (light or view direction, an axis) | [`Dir3<F>`] | unit length by construction: [`Vec3::normalize`] returns `None` for zero |
//! | a surface normal (from a mesh or a cross product) | [`Normal3<F>`] | transforms with the inverse-transpose ([`NormalMatrix`], from [`Mat4::normal_matrix`]), so non-uniform scales keep it perpendicular |
//! | a transform from frame `S` to frame `D` | [`Mat4<S, D>`] | applying it checks the input frame; [`then`](Mat4::then) checks the middle one |
//! | a rotation or a rigid motion | [`Rotation<F>`], [`Rigid<S, D>`] | cheaper and exactly invertible |
//! | an angle | [`Angle`] via [`degs`], [`rads`], [`turns`] | no API takes a bare `f32` angle |
//! | a colour | [`Color<S>`] with a space: [`LinearRgb`], [`Srgba8`], ... | lighting and blending only in linear space; conversions are explicit |
//! | a point after projection | [`ClipPoint`], then [`Point3<Ndc>`] | the perspective divide is an explicit, fallible step |
//!
//! A normal is not a unit direction and a unit direction is not a normal:
//! [`Normal3::normalize`] gives the `Dir3` of a normal, [`Vec3::to_normal`]
//! reads a vector as a normal when you know it is one.
//!
//! ## The three escape hatches
//!
//! Each is explicit, greppable and free at run time:
//!
//! 1. **To and from glam:** `from_glam` / `to_glam` on every type (e.g.
//!    [`Point3::from_glam`]), for code that is not typed yet.
//! 2. **Reinterpreting a frame:** `retag` (e.g. [`Point3::retag`],
//!    [`Mat4::retag`]) keeps the numbers and changes the frame tag, where
//!    you know two frames coincide.
//! 3. **Zero-copy slices:** `slice_from_glam` / `slice_to_glam` (e.g.
//!    [`Point3::slice_from_glam`]) view a `&[glam::Vec3]` as
//!    `&[Point3<F>]` and back without copying (bytemuck's
//!    `TransparentWrapper`), so vertex buffers cross the boundary as they
//!    are. Tagged values are not `bytemuck::Pod`, so no `bytemuck::cast`
//!    changes a frame or a colour space; see [`GpuField`] for GPU structs.
//!
//! Existing glam code adopts the types gradually, one function at a time
//! (the `glam_interop` example in the `examples` crate walks through it).
//!
//! # Serialized data
//!
//! With the `serde` feature every value, transform and shape serializes.
//!
//! - **Frames are not in the data.** A `Point3<World>` serializes as its
//!   coordinates `[x, y, z]`, a `Mat4<Model, World>` as its 16 column-major
//!   elements, exactly as glam serializes them. The frame is asserted by the
//!   type the data is deserialized into, as with `from_glam`: a scene format
//!   fixes the frame of every field by declaring the field's type.
//! - **Colour spaces are not in the data either**: a `Color<Srgb8>` is
//!   `[r, g, b]` codes, a `Color<LinearRgb>` three linear floats. Declare
//!   the space in the type of the field (`Color<Srgb>` for colours written
//!   by hand or picked in a tool, which is what such numbers usually are).
//!   `Color<Hsl>` stores its hue as a bare number of radians, like its
//!   storage.
//! - **Angles always carry a unit.** An [`Angle`] serializes as
//!   `{"rad": 1.0471976}` and deserializes from `{"deg": 60}`,
//!   `{"rad": 1.05}`, `{"turn": 0.25}` or, in human-readable formats, a
//!   string `"60deg"`, `"1.05rad"`, `"0.25turn"`. A bare number is an error
//!   that says how to write the unit, so a scene file's `"fov": 60` is
//!   refused rather than read as 60 radians. [`Polar`] and [`Spherical`]
//!   hold angles, so their azimuths and elevations carry units too.
//! - **Invariants are checked**: a [`Dir3`] is normalized and refused if
//!   zero; a [`Rotation`], [`Orientation`] or the rotation of a [`Rigid`]
//!   (`{"rotation": [x, y, z, w], "translation": [x, y, z]}`) must be a
//!   finite, (nearly) unit quaternion.
#![cfg_attr(not(feature = "std"), no_std)]
#![warn(missing_docs)]

#[cfg(not(any(feature = "std", feature = "libm")))]
compile_error!("typed-math needs either the `std` or the `libm` feature for its float functions");

mod transform;
mod value;

mod affine;
mod angle;
mod clip;
mod color;
mod dir;
mod dot;
mod frame;
mod gpu;
mod inverse;
mod mat3;
mod mat4;
mod math;
mod normal;
mod normal_matrix;
mod point;
mod polar;
mod rigid;
mod rotation;
#[cfg(feature = "serde")]
mod serialize;
mod spherical;
mod vector;

mod aabb;
mod plane;
mod ray;
mod sphere;
mod spline;
mod triangle;

#[cfg(feature = "rand")]
pub mod random;

pub mod glam_compat;

pub use affine::{
    AFFINE_WEIGHT_TOLERANCE, Affine, Linear, affine_combination, barycentric, centroid, lerp,
};
pub use angle::{Angle, degs, rads, turns};
pub use clip::{ClipPoint, ClipPointOf, InverseProjectionOperand, TransformClipPoint};
pub use color::{
    AlphaColorSpace, Color, ColorFactor, ColorSpace, ColorTerm, Hsl, LinearColorSpace, LinearRgb,
    LinearRgba, PremultipliedRgba, Srgb, Srgb8, Srgba, Srgba8, hsl, linear_rgb, linear_rgba, srgb,
    srgb_decode, srgb_encode, srgb8, srgb8_decode, srgb8_encode, srgba, srgba8,
};
pub use dir::Dir3;
pub use dot::{DotOperand, TangentOperand};
pub use frame::{
    AffineFrame, Clip, ClipOf, Frame, Model, Ndc, NdcOf, Screen, ScreenOf, View, World,
};
pub use gpu::GpuField;
pub use mat3::Mat3;
pub use mat4::Mat4;
pub use normal::Normal3;
pub use normal_matrix::NormalMatrix;
pub use point::{
    DisplaceByNormal, Point2, Point3, PointMovedBy, PointOffset, PointSub, ScalePoint,
};
pub use polar::Polar;
pub use rigid::Rigid;
pub use rotation::{EulerOrder, Orientation, Rotation};
pub use spherical::Spherical;
pub use transform::Transform;
pub use vector::{Vec2, Vec3};

pub use aabb::{Aabb, AabbHit};
pub use plane::Plane;
pub use ray::{Hit, Ray};
pub use sphere::Sphere;
pub use spline::{BSpline, CatmullRom, CatmullRomSpline, CubicBezier, Curve, Hermite};
pub use triangle::{Culling, Triangle, TriangleHit};

/// Re-export of the glam version this crate wraps, for the escape hatches.
pub use glam;

/// Everything a typical user needs, in one import.
///
/// One cost, set by rustc rather than this crate: a name that is
/// glob-imported anywhere in a crate is printed with its full path in that
/// crate's error messages (rustc trims paths only for names that are not
/// glob-imported, rust-lang/rust#73996), so with `use typed_math::prelude::*`
/// a frame error reads `typed_math::Mat4<typed_math::Model, typed_math::World>`
/// where explicit imports (`use typed_math::{Mat4, Model, World}`) give
/// `Mat4<Model, World>`. The messages themselves are the same.
pub mod prelude {
    pub use crate::{Aabb, Culling, Curve, Hit, Plane, Ray, Sphere, Triangle};
    pub use crate::{
        Affine, AffineFrame, Angle, Clip, ClipOf, ClipPoint, ClipPointOf, Dir3, EulerOrder, Frame,
        Linear, Mat3, Mat4, Model, Ndc, NdcOf, Normal3, NormalMatrix, Orientation, Point2, Point3,
        Polar, Rigid, Rotation, Screen, ScreenOf, Spherical, Transform, Vec2, Vec3, View, World,
        barycentric, centroid, degs, lerp, rads, turns,
    };
    pub use crate::{
        Color, Hsl, LinearRgb, LinearRgba, PremultipliedRgba, Srgb, Srgb8, Srgba, Srgba8,
    };
}
