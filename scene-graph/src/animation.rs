//! An animation: tracks bound to the nodes they move, played at a time.

use typed_math::{AffineFrame, Dir3};

use crate::{AnimationError, NodeHandle, SceneGraph, SplinePath, TransformTrack};

/// One bound track, its frames checked when it was bound.
trait Channel {
    fn apply(&self, graph: &mut SceneGraph, t: f32) -> Result<(), AnimationError>;
    fn duration(&self) -> f32;
}

struct TrackChannel<C, P> {
    node: NodeHandle<C>,
    track: TransformTrack<C, P>,
}

impl<C: AffineFrame, P: AffineFrame> Channel for TrackChannel<C, P> {
    fn apply(&self, graph: &mut SceneGraph, t: f32) -> Result<(), AnimationError> {
        graph.set_local(self.node, self.track.sample(t)?)?;
        Ok(())
    }
    fn duration(&self) -> f32 {
        self.track.duration()
    }
}

struct PathChannel<C, P> {
    node: NodeHandle<C>,
    path: SplinePath<P>,
    speed: f32,
    up: Dir3<P>,
}

impl<C: AffineFrame, P: AffineFrame> Channel for PathChannel<C, P> {
    fn apply(&self, graph: &mut SceneGraph, t: f32) -> Result<(), AnimationError> {
        let pose = self.path.pose_at::<C>(self.speed * t, self.up)?;
        graph.set_local(self.node, pose)?;
        Ok(())
    }
    fn duration(&self) -> f32 {
        if self.speed > 0.0 {
            self.path.length() / self.speed
        } else {
            0.0
        }
    }
}

/// Tracks and paths bound to nodes; [`apply`](Animation::apply) sets every
/// bound node's local transform for a time in seconds.
///
/// Binding is typed (`TransformTrack<C, P>` to a `NodeHandle<C>`); that
/// `P` is the node's parent frame is checked when applied, like
/// [`SceneGraph::set_local`].
///
/// ```
/// use scene_graph::{Animation, SceneGraph, SplinePath};
/// use typed_math::{frame, Dir3, Point3, Rigid, World};
/// frame!(pub struct Train;);
///
/// let mut graph = SceneGraph::new();
/// let train = graph.add_child(graph.root(), Rigid::<Train, World>::IDENTITY)?;
/// let track = SplinePath::<World>::open(&[Point3::new(0.0, 0.0, 0.0), Point3::new(0.0, 0.0, -10.0)])?;
/// let mut animation = Animation::new();
/// animation.follow_path(train, track, 2.0, Dir3::Y); // 2 units a second
/// animation.apply(&mut graph, 3.0)?;
/// let at = graph.world(train)? * Point3::ORIGIN;
/// assert!(at.abs_diff_eq(Point3::new(0.0, 0.0, -6.0), 1e-3));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Default)]
pub struct Animation {
    channels: Vec<Box<dyn Channel>>,
}

impl Animation {
    /// An animation that moves nothing.
    pub fn new() -> Self {
        Self::default()
    }

    /// Drives `node`'s local transform by `track`.
    pub fn bind<C: AffineFrame, P: AffineFrame>(
        &mut self,
        node: NodeHandle<C>,
        track: TransformTrack<C, P>,
    ) -> &mut Self {
        self.channels.push(Box::new(TrackChannel { node, track }));
        self
    }

    /// Moves `node` along `path` (in its parent's frame `P`) at `speed`
    /// units a second from its start, facing along the path with +y as
    /// close to `up` as possible.
    pub fn follow_path<C: AffineFrame, P: AffineFrame>(
        &mut self,
        node: NodeHandle<C>,
        path: SplinePath<P>,
        speed: f32,
        up: Dir3<P>,
    ) -> &mut Self {
        self.channels.push(Box::new(PathChannel {
            node,
            path,
            speed,
            up,
        }));
        self
    }

    /// The longest channel's duration in seconds (a path's is one walk of
    /// its length).
    pub fn duration(&self) -> f32 {
        self.channels
            .iter()
            .map(|c| c.duration())
            .fold(0.0, f32::max)
    }

    /// Sets every bound node for time `t`; stops at the first error (a
    /// removed node, a wrong parent frame, a non-finite time).
    pub fn apply(&self, graph: &mut SceneGraph, t: f32) -> Result<(), AnimationError> {
        if !t.is_finite() {
            return Err(AnimationError::NotFiniteSample { at: t });
        }
        self.channels.iter().try_for_each(|c| c.apply(graph, t))
    }
}
