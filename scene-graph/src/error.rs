//! What can go wrong when editing or reading a scene graph: every mistake
//! the types cannot rule out is reported as a [`GraphError`], never a panic.

use core::fmt;

use crate::NodeId;

/// An error from a [`SceneGraph`](crate::SceneGraph) operation.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum GraphError {
    /// The handle's node was removed (or the handle belongs to another
    /// graph): its slot is gone or holds a newer node.
    StaleHandle {
        /// The stale node.
        node: NodeId,
        /// The frame its handle is typed by.
        frame: &'static str,
    },
    /// The root (the `World` frame) cannot be removed, moved or given a
    /// local transform.
    RootIsFixed,
    /// Reparenting `node` under `new_parent` would make a node its own
    /// ancestor.
    Cycle {
        /// The node being moved.
        node: NodeId,
        /// The requested parent, which is `node` or one of its descendants.
        new_parent: NodeId,
    },
    /// A transform with a NaN or infinite element was given for `node`.
    NotFinite {
        /// The node (or, for a new child, its parent).
        node: NodeId,
        /// What the transform was for.
        what: &'static str,
    },
    /// A local transform typed `Child → expected` was needed, but one into
    /// `given` was supplied (only checked at run time where the handle does
    /// not carry the parent's frame: [`set_local`](crate::SceneGraph::set_local)).
    WrongParentFrame {
        /// The node whose local transform was set.
        node: NodeId,
        /// The frame of the node's actual parent.
        expected: &'static str,
        /// The destination frame of the transform supplied.
        given: &'static str,
    },
    /// A transform that had to be inverted (a world transform, for
    /// [`between`](crate::SceneGraph::between) or keeping a world pose) is
    /// singular, e.g. a zero scale.
    Singular {
        /// The node whose world transform has no inverse.
        node: NodeId,
    },
    /// The graph already holds [`MAX_NODES`](crate::MAX_NODES) nodes.
    TooManyNodes {
        /// The limit.
        limit: usize,
    },
}

impl fmt::Display for GraphError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::StaleHandle { node, frame } => write!(
                f,
                "node {node} (frame {frame}) is no longer in the graph: it was removed, or the handle is from another graph"
            ),
            Self::RootIsFixed => write!(
                f,
                "the root node (frame World) cannot be removed, reparented or given a local transform"
            ),
            Self::Cycle { node, new_parent } => write!(
                f,
                "cannot move node {node} under node {new_parent}: that node is {node} itself or one of its descendants, which would make a cycle"
            ),
            Self::NotFinite { node, what } => {
                write!(
                    f,
                    "the {what} given for node {node} is not finite (NaN or infinite element)"
                )
            }
            Self::WrongParentFrame {
                node,
                expected,
                given,
            } => write!(
                f,
                "node {node}'s parent has frame {expected}, but the local transform given maps into {given}"
            ),
            Self::Singular { node } => write!(
                f,
                "the world transform of node {node} is singular (zero scale?) and cannot be inverted"
            ),
            Self::TooManyNodes { limit } => {
                write!(f, "the scene graph is full: at most {limit} nodes")
            }
        }
    }
}

impl std::error::Error for GraphError {}

/// An error from building or playing an animation.
#[derive(Clone, Debug, PartialEq)]
pub enum AnimationError {
    /// A keyframe track or a path was given no keys or points.
    Empty {
        /// What was empty.
        what: &'static str,
    },
    /// A key's time is NaN or infinite.
    NotFiniteTime {
        /// The key's position in the track.
        index: usize,
    },
    /// Key times must strictly increase.
    NotIncreasing {
        /// The key whose time is not after the previous key's.
        index: usize,
        /// Its time, in seconds.
        time: f32,
        /// The previous key's time.
        previous: f32,
    },
    /// A key value or path point is not finite.
    NotFiniteValue {
        /// What held the value.
        what: &'static str,
        /// Its position.
        index: usize,
    },
    /// More keys or path points than the documented limit.
    TooLong {
        /// What was too long.
        what: &'static str,
        /// How many were given.
        len: usize,
        /// The limit.
        limit: usize,
    },
    /// A sample was asked at a NaN or infinite time or distance.
    NotFiniteSample {
        /// The parameter given.
        at: f32,
    },
    /// The path has no direction at this distance (repeated points), so
    /// no orientation can follow its tangent; or the tangent is parallel to
    /// the up direction.
    NoTangent {
        /// The distance along the path.
        distance: f32,
    },
    /// Applying the animation to the graph failed.
    Graph(GraphError),
}

impl fmt::Display for AnimationError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Empty { what } => write!(f, "the {what} is empty: at least one is needed"),
            Self::NotFiniteTime { index } => {
                write!(f, "key {index} has a NaN or infinite time")
            }
            Self::NotIncreasing {
                index,
                time,
                previous,
            } => write!(
                f,
                "key {index} is at {time} s, not after the previous key at {previous} s: key times must strictly increase"
            ),
            Self::NotFiniteValue { what, index } => {
                write!(f, "{what} {index} is not finite (NaN or infinite)")
            }
            Self::TooLong { what, len, limit } => {
                write!(f, "{len} {what} given; at most {limit} are allowed")
            }
            Self::NotFiniteSample { at } => {
                write!(
                    f,
                    "cannot sample at {at}: the time or distance must be finite"
                )
            }
            Self::NoTangent { distance } => write!(
                f,
                "the path has no usable direction at distance {distance} (repeated points, or vertical against the up direction)"
            ),
            Self::Graph(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for AnimationError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Self::Graph(e) => Some(e),
            _ => None,
        }
    }
}

impl From<GraphError> for AnimationError {
    fn from(e: GraphError) -> Self {
        Self::Graph(e)
    }
}
