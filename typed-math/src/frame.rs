//! Coordinate frames: zero-sized tags that say which space a value lives in.
//!
//! A frame is any type implementing [`Frame`]; the [`frame!`](crate::frame)
//! macro declares one in a single line. Frames are never instantiated at run
//! time; values carry them as `PhantomData<fn() -> F>` so a tag never changes
//! `Send`, `Sync` or variance.

/// A coordinate frame tag.
#[diagnostic::on_unimplemented(
    message = "`{Self}` is not a coordinate frame",
    label = "not declared as a frame",
    note = "declare frames with `typed_math::frame!(pub struct MyFrame;)`"
)]
pub trait Frame: 'static {
    /// Short name used by `Debug` output, e.g. `"World"`.
    const NAME: &'static str;
}

/// A frame whose points are ordinary 3D affine points (every frame but
/// [`Clip`]).
///
/// Clip space is projective: a projection maps a point to a homogeneous
/// [`ClipPoint`](crate::ClipPoint), and nothing else can be projected.
#[diagnostic::on_unimplemented(
    message = "`{Self}` is projective clip space, not an affine frame",
    label = "this needs an affine frame",
    note = "a projection (`Mat4<_, Clip>`) applies to points only and yields a `ClipPoint`; \
            vectors, normals and directions cannot be projected",
    note = "divide by w with `ClipPoint::perspective_divide` to reach `Ndc`"
)]
pub trait AffineFrame: Frame {}

/// Declares one or more affine coordinate frames in one line each.
///
/// ```
/// use typed_math::{frame, Point3, Vec3};
/// frame!(pub struct Wheel;);
/// let hub: Point3<Wheel> = Point3::new(0.0, 0.0, 0.0);
/// let rim = hub + Vec3::new(0.3, 0.0, 0.0);
/// assert_eq!((rim - hub).length(), 0.3);
/// ```
#[macro_export]
macro_rules! frame {
    ($($(#[$meta:meta])* $vis:vis struct $name:ident;)+) => {$(
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
        $vis struct $name;
        impl $crate::Frame for $name {
            const NAME: &'static str = stringify!($name);
        }
        impl $crate::AffineFrame for $name {}
    )+};
}

frame! {
    /// The local space a mesh is authored in.
    pub struct Model;
    /// The shared space of a scene.
    pub struct World;
    /// Camera space: right-handed, +x right, +y up, looking down -z.
    ///
    /// The view frame of the default camera. Another camera (a light's
    /// shadow view, a second viewport) declares its own view frame with
    /// [`frame!`](crate::frame) and gets its own clip space
    /// [`ClipOf<V>`], NDC [`NdcOf<V>`] and framebuffer space [`ScreenOf<V>`],
    /// so two cameras' values never mix.
    pub struct View;
}

/// Homogeneous clip space of the camera whose view frame is `V` (x, y in
/// [-w, w], z in [0, w]); values here are [`ClipPointOf<V>`](crate::ClipPointOf)s,
/// never points. A projection `Mat4<V, ClipOf<V>>` comes from
/// [`Mat4::camera_perspective`](crate::Mat4::camera_perspective) or
/// [`Mat4::camera_orthographic`](crate::Mat4::camera_orthographic).
///
/// Never instantiated: a type-level tag only.
pub struct ClipOf<V>(core::marker::PhantomData<fn() -> V>);

/// Normalized device coordinates of the camera whose view frame is `V`,
/// after the perspective divide: x, y in [-1, 1] (+y up), depth in [0, 1].
///
/// Never instantiated: a type-level tag only.
pub struct NdcOf<V>(core::marker::PhantomData<fn() -> V>);

/// Framebuffer space of the camera whose view frame is `V`: pixels, origin
/// top-left, +y down, z = depth. A shadow map's texels and the screen's
/// pixels are both "pixels", of different cameras, and do not mix. A
/// viewport `Mat4<NdcOf<V>, ScreenOf<V>>` comes from
/// [`Mat4::camera_viewport`](crate::Mat4::camera_viewport).
///
/// Never instantiated: a type-level tag only.
pub struct ScreenOf<V>(core::marker::PhantomData<fn() -> V>);

/// Framebuffer space of the default camera ([`View`]).
pub type Screen = ScreenOf<View>;

/// Clip space of the default camera ([`View`]).
pub type Clip = ClipOf<View>;

/// Normalized device coordinates of the default camera ([`View`]).
pub type Ndc = NdcOf<View>;

impl<V: Frame> Frame for ClipOf<V> {
    const NAME: &'static str = "Clip";
}
impl<V: Frame> Frame for NdcOf<V> {
    const NAME: &'static str = "Ndc";
}
impl<V: Frame> AffineFrame for NdcOf<V> {}
impl<V: Frame> Frame for ScreenOf<V> {
    const NAME: &'static str = "Screen";
}
impl<V: Frame> AffineFrame for ScreenOf<V> {}
