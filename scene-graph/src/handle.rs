//! Handles to nodes: typed by the node's frame, checked by generation.

use core::fmt;
use core::marker::PhantomData;

use typed_math::Frame;

/// The untyped identity of a node: which graph, which slot, which
/// occupant of the slot.
///
/// A slot's generation grows each time its node is removed, so an old
/// handle never reaches the node that later reuses the slot; the graph
/// number keeps handles of one graph out of another.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct NodeId {
    pub(crate) graph: u32,
    pub(crate) index: u32,
    pub(crate) generation: u32,
}

impl NodeId {
    /// The slot number, for diagnostics and for keying side tables.
    pub fn index(self) -> u32 {
        self.index
    }
}

impl fmt::Display for NodeId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "#{}.{}", self.index, self.generation)
    }
}

/// A node of a [`SceneGraph`](crate::SceneGraph) whose own frame is `F`:
/// its world transform is a `Mat4<F, World>`, its children's local
/// transforms map into `F`.
///
/// The tag names the *kind* of frame; several nodes may share one (the two
/// rear wheels of a car are both `Wheel` frames). Handles are `Copy` and
/// cheap; a handle outlives its node harmlessly: every use then answers
/// [`GraphError::StaleHandle`](crate::GraphError::StaleHandle).
pub struct NodeHandle<F> {
    pub(crate) id: NodeId,
    pub(crate) frame: PhantomData<fn() -> F>,
}

impl<F> NodeHandle<F> {
    pub(crate) fn new(id: NodeId) -> Self {
        Self {
            id,
            frame: PhantomData,
        }
    }
    /// The untyped identity.
    pub fn id(self) -> NodeId {
        self.id
    }
}

impl<F> Clone for NodeHandle<F> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<F> Copy for NodeHandle<F> {}
impl<F> PartialEq for NodeHandle<F> {
    fn eq(&self, other: &Self) -> bool {
        self.id == other.id
    }
}
impl<F> Eq for NodeHandle<F> {}
impl<F> core::hash::Hash for NodeHandle<F> {
    fn hash<H: core::hash::Hasher>(&self, state: &mut H) {
        self.id.hash(state);
    }
}
impl<F: Frame> fmt::Debug for NodeHandle<F> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "NodeHandle<{}>({})", F::NAME, self.id)
    }
}
