//! # scene-graph
//!
//! A hierarchy of typed frames. Every node is a coordinate frame `F`
//! placed in its parent's frame by a local transform `F → Parent`; the
//! graph keeps the tree (any depth, add, remove, reparent), caches world
//! transforms and recomputes only the subtrees that changed, and answers
//! with typed matrices:
//!
//! - [`SceneGraph::add_child`] takes a `Rigid<C, P>` or `Mat4<C, P>` for a
//!   parent `NodeHandle<P>` and returns a `NodeHandle<C>`; a transform into
//!   another frame than the parent's does not compile;
//! - [`SceneGraph::world`] gives `Mat4<F, World>`,
//!   [`SceneGraph::between`] gives `Mat4<A, B>`;
//! - removed nodes leave stale handles that answer [`GraphError`]s, never
//!   panics; a reparent that would make a cycle is refused.
//!
//! Animation: [`Keyframes`] (step, linear — slerp for orientations —, or
//! Catmull–Rom; clamp or loop), [`TransformTrack`] (translation, rotation,
//! scale of one node), [`SplinePath`] (a path walked by distance, poses
//! facing along the tangent), and [`Animation`] to bind them to nodes.
//!
//! Rendering ([`Drawables`], feature `render`, on by default) turns meshes
//! attached to nodes into `shaders::Instance`s; nothing else in the crate
//! knows about rendering.
//!
//! ```
//! use scene_graph::SceneGraph;
//! use typed_math::{degs, frame, Dir3, Mat4, Point3, Rigid, Rotation, Vec3, World};
//! frame!(pub struct Arm; pub struct Hand;);
//!
//! let mut graph = SceneGraph::new();
//! let arm = graph.add_child(graph.root(), Rigid::<Arm, World>::rotate(Rotation::about(Dir3::Z, degs(90.0))))?;
//! let hand = graph.add_child(arm, Rigid::<Hand, Arm>::translate(Vec3::new(1.0, 0.0, 0.0)))?;
//! let fingertip = graph.world(hand)? * Point3::<Hand>::new(0.2, 0.0, 0.0);
//! assert!(fingertip.abs_diff_eq(Point3::new(0.0, 1.2, 0.0), 1e-6));
//! # Ok::<(), scene_graph::GraphError>(())
//! ```
#![warn(missing_docs)]

mod animation;
mod error;
mod graph;
mod handle;
mod keyframes;
mod local;
mod path;
#[cfg(feature = "render")]
mod render;
mod track;

pub use animation::Animation;
pub use error::{AnimationError, GraphError};
pub use graph::{MAX_NODES, SceneGraph};
pub use handle::{NodeHandle, NodeId};
pub use keyframes::{Interpolation, Keyable, Keyframes, MAX_KEYS, Playback};
pub use local::LocalTransform;
pub use path::{MAX_PATH_POINTS, SplinePath};
#[cfg(feature = "render")]
pub use render::Drawables;
pub use track::TransformTrack;
