//! The hierarchy: a runtime tree of typed frames with cached world
//! transforms.

use core::any::TypeId;
use std::sync::atomic::{AtomicU32, Ordering};

use typed_math::{AffineFrame, Frame, Mat4, World};

use crate::{GraphError, LocalTransform, NodeHandle, NodeId};

/// The most nodes one graph holds (the root included), so that its memory
/// stays bounded: about 200 bytes a node, plus its children's indices.
pub const MAX_NODES: usize = 1 << 22;

/// Numbers graphs so that one graph's handles are refused by another.
static NEXT_GRAPH: AtomicU32 = AtomicU32::new(0);

/// A live node's structure; its transforms live in the graph's dense
/// arrays (`local`, `world`, `dirty`), indexed by slot, which is what the
/// update walks touch.
struct Node {
    frame: TypeId,
    frame_name: &'static str,
    /// `None` for the root only.
    parent: Option<u32>,
    children: Vec<u32>,
}

struct Slot {
    generation: u32,
    node: Option<Node>,
}

/// A tree of frames rooted at [`World`]. Each node is a frame `F` placed
/// in its parent's frame by a local transform `F → Parent`; the graph
/// answers world transforms `Mat4<F, World>` and transforms between any two
/// nodes, typed by both.
///
/// ```
/// use scene_graph::SceneGraph;
/// use typed_math::{degs, frame, Dir3, Mat4, Point3, Rigid, Rotation, Vec3, World};
/// frame!(pub struct Car; pub struct Wheel;);
///
/// let mut graph = SceneGraph::new();
/// let car = graph.add_child(graph.root(), Rigid::<Car, World>::translate(Vec3::new(5.0, 0.0, 0.0)))?;
/// let wheel = graph.add_child(car, Rigid::<Wheel, Car>::translate(Vec3::new(0.8, 0.3, -1.2)))?;
///
/// let to_world: Mat4<Wheel, World> = graph.world(wheel)?;
/// assert!((to_world * Point3::<Wheel>::ORIGIN).abs_diff_eq(Point3::new(5.8, 0.3, -1.2), 1e-6));
///
/// // Turn the car: the wheel follows, recomputed on the next read.
/// graph.set_local(car, Rigid::<Car, World>::rotate(Rotation::about(Dir3::Y, degs(90.0))))?;
/// let hub = graph.world(wheel)? * Point3::<Wheel>::ORIGIN;
/// assert!(hub.abs_diff_eq(Point3::new(-1.2, 0.3, -0.8), 1e-5));
///
/// // The wheel's hub, seen from the car.
/// let wheel_to_car: Mat4<Wheel, Car> = graph.between(wheel, car)?;
/// assert!((wheel_to_car * Point3::ORIGIN).abs_diff_eq(Point3::new(0.8, 0.3, -1.2), 1e-5));
///
/// graph.remove(car)?; // removes the wheel too
/// assert!(graph.world(wheel).is_err());
/// # Ok::<(), scene_graph::GraphError>(())
/// ```
pub struct SceneGraph {
    id: u32,
    slots: Vec<Slot>,
    free: Vec<u32>,
    len: usize,
    /// Each slot's local transform (child → parent).
    local: Vec<glam::Mat4>,
    /// Each slot's world transform, valid where `dirty` is false.
    world: Vec<glam::Mat4>,
    /// Invariant: a dirty node's descendants are all dirty (equivalently,
    /// a clean node's ancestors are all clean), so a clean world transform
    /// is always the product of clean ancestors' transforms.
    dirty: Vec<bool>,
    /// Nodes whose subtree was marked dirty since the last `update`
    /// (possibly stale or repeated; checked when used).
    dirty_roots: Vec<NodeId>,
    recomputed: u64,
    scratch: Vec<u32>,
}

impl Default for SceneGraph {
    fn default() -> Self {
        Self::new()
    }
}

impl SceneGraph {
    /// A graph holding only the root, the `World` frame.
    pub fn new() -> Self {
        let root = Node {
            frame: TypeId::of::<World>(),
            frame_name: World::NAME,
            parent: None,
            children: Vec::new(),
        };
        Self {
            id: NEXT_GRAPH.fetch_add(1, Ordering::Relaxed),
            slots: vec![Slot {
                generation: 0,
                node: Some(root),
            }],
            free: Vec::new(),
            len: 1,
            local: vec![glam::Mat4::IDENTITY],
            world: vec![glam::Mat4::IDENTITY],
            dirty: vec![false],
            dirty_roots: Vec::new(),
            recomputed: 0,
            scratch: Vec::new(),
        }
    }

    /// The root: the `World` frame itself, with the identity world
    /// transform.
    pub fn root(&self) -> NodeHandle<World> {
        NodeHandle::new(NodeId {
            graph: self.id,
            index: 0,
            generation: 0,
        })
    }

    /// The number of nodes, the root included.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Always false: the root is never removed.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// Whether the node behind `id` is still in this graph.
    pub fn contains(&self, id: NodeId) -> bool {
        self.node(id).is_some()
    }

    /// How many world transforms have been computed since the graph was
    /// made: each read or [`update`](Self::update) recomputes only nodes
    /// whose own or an ancestor's transform changed since it was last
    /// computed.
    pub fn recomputed(&self) -> u64 {
        self.recomputed
    }

    fn node(&self, id: NodeId) -> Option<&Node> {
        if id.graph != self.id {
            return None;
        }
        let slot = self.slots.get(id.index as usize)?;
        (slot.generation == id.generation)
            .then_some(slot.node.as_ref())
            .flatten()
    }

    /// The live node's slot index, or a [`GraphError::StaleHandle`].
    fn check<F: Frame>(&self, h: NodeHandle<F>) -> Result<u32, GraphError> {
        match self.node(h.id) {
            Some(_) => Ok(h.id.index),
            None => Err(GraphError::StaleHandle {
                node: h.id,
                frame: F::NAME,
            }),
        }
    }

    fn at(&self, index: u32) -> &Node {
        self.slots[index as usize]
            .node
            .as_ref()
            .expect("internal index of a live node")
    }

    fn at_mut(&mut self, index: u32) -> &mut Node {
        self.slots[index as usize]
            .node
            .as_mut()
            .expect("internal index of a live node")
    }

    fn id_of(&self, index: u32) -> NodeId {
        NodeId {
            graph: self.id,
            index,
            generation: self.slots[index as usize].generation,
        }
    }

    /// The parent of a node; `None` for the root.
    pub fn parent(&self, id: NodeId) -> Result<Option<NodeId>, GraphError> {
        let node = self.node(id).ok_or(GraphError::StaleHandle {
            node: id,
            frame: "(untyped id)",
        })?;
        Ok(node.parent.map(|p| self.id_of(p)))
    }

    /// The children of a node, in the order they were added.
    pub fn children(&self, id: NodeId) -> Result<Vec<NodeId>, GraphError> {
        let node = self.node(id).ok_or(GraphError::StaleHandle {
            node: id,
            frame: "(untyped id)",
        })?;
        Ok(node.children.iter().map(|&c| self.id_of(c)).collect())
    }

    /// The name of a node's frame type, e.g. `"Wheel"`.
    pub fn frame_name(&self, id: NodeId) -> Result<&'static str, GraphError> {
        self.node(id)
            .map(|n| n.frame_name)
            .ok_or(GraphError::StaleHandle {
                node: id,
                frame: "(untyped id)",
            })
    }

    /// Adds a child of frame `C` under `parent`, placed by `local`
    /// (`C → P`, rigid or affine). A transform into any other frame than
    /// the parent's does not compile.
    pub fn add_child<C: AffineFrame, P: AffineFrame>(
        &mut self,
        parent: NodeHandle<P>,
        local: impl LocalTransform<C, P>,
    ) -> Result<NodeHandle<C>, GraphError> {
        let parent_index = self.check(parent)?;
        let local = local.to_local_mat4().to_glam();
        if !local.is_finite() {
            return Err(GraphError::NotFinite {
                node: parent.id,
                what: "local transform of a new child",
            });
        }
        if self.len >= MAX_NODES {
            return Err(GraphError::TooManyNodes { limit: MAX_NODES });
        }
        let node = Node {
            frame: TypeId::of::<C>(),
            frame_name: C::NAME,
            parent: Some(parent_index),
            children: Vec::new(),
        };
        let index = match self.free.pop() {
            Some(i) => {
                self.slots[i as usize].node = Some(node);
                self.local[i as usize] = local;
                self.dirty[i as usize] = true;
                i
            }
            None => {
                // `len < MAX_NODES` and retired slots are few, so this fits.
                let i = u32::try_from(self.slots.len())
                    .map_err(|_| GraphError::TooManyNodes { limit: MAX_NODES })?;
                self.slots.push(Slot {
                    generation: 0,
                    node: Some(node),
                });
                self.local.push(local);
                self.world.push(glam::Mat4::IDENTITY);
                self.dirty.push(true);
                i
            }
        };
        self.len += 1;
        self.at_mut(parent_index).children.push(index);
        let id = self.id_of(index);
        self.push_dirty_root(id);
        Ok(NodeHandle::new(id))
    }

    /// Replaces a node's local transform. The handle carries only the
    /// node's own frame, so the parent's frame `P` is checked here, at run
    /// time ([`GraphError::WrongParentFrame`]).
    pub fn set_local<C: AffineFrame, P: AffineFrame>(
        &mut self,
        node: NodeHandle<C>,
        local: impl LocalTransform<C, P>,
    ) -> Result<(), GraphError> {
        let index = self.check(node)?;
        let parent = self.at(index).parent.ok_or(GraphError::RootIsFixed)?;
        self.check_parent_frame::<P>(node.id, parent)?;
        let local = local.to_local_mat4().to_glam();
        if !local.is_finite() {
            return Err(GraphError::NotFinite {
                node: node.id,
                what: "local transform",
            });
        }
        self.local[index as usize] = local;
        self.mark_dirty(index);
        Ok(())
    }

    /// A node's local transform, `C → P`, where `P` must be its parent's
    /// frame (checked at run time).
    pub fn local<C: AffineFrame, P: AffineFrame>(
        &self,
        node: NodeHandle<C>,
    ) -> Result<Mat4<C, P>, GraphError> {
        let index = self.check(node)?;
        let parent = self.at(index).parent.ok_or(GraphError::RootIsFixed)?;
        self.check_parent_frame::<P>(node.id, parent)?;
        Ok(Mat4::from_glam(self.local[index as usize]))
    }

    fn check_parent_frame<P: Frame>(&self, node: NodeId, parent: u32) -> Result<(), GraphError> {
        let p = self.at(parent);
        if p.frame == TypeId::of::<P>() {
            Ok(())
        } else {
            Err(GraphError::WrongParentFrame {
                node,
                expected: p.frame_name,
                given: P::NAME,
            })
        }
    }

    /// The transform from `node`'s frame to the world, recomputing the
    /// changed part of its path from the root (only nodes whose own or
    /// an ancestor's local transform changed since last computed).
    pub fn world<F: AffineFrame>(
        &mut self,
        node: NodeHandle<F>,
    ) -> Result<Mat4<F, World>, GraphError> {
        let index = self.check(node)?;
        Ok(Mat4::from_glam(self.world_at(index)))
    }

    /// The transform from `a`'s frame to `b`'s: `a` to the world, then
    /// back down to `b`. Fails if `b`'s world transform is singular.
    pub fn between<A: AffineFrame, B: AffineFrame>(
        &mut self,
        a: NodeHandle<A>,
        b: NodeHandle<B>,
    ) -> Result<Mat4<A, B>, GraphError> {
        let a_world = self.world(a)?;
        let b_world = self.world(b)?;
        let world_to_b = b_world
            .try_inverse()
            .ok_or(GraphError::Singular { node: b.id })?;
        Ok(a_world.then(world_to_b))
    }

    /// The world matrix behind an untyped id, for side tables that stored
    /// the frame's type away (the renderer's drawables).
    #[cfg(feature = "render")]
    pub(crate) fn world_of(&mut self, id: NodeId) -> Option<glam::Mat4> {
        self.node(id)?;
        Some(self.world_at(id.index))
    }

    /// Recomputes every world transform that changed; afterwards reads are
    /// plain lookups. Returns how many were recomputed.
    pub fn update(&mut self) -> usize {
        let before = self.recomputed;
        let roots = core::mem::take(&mut self.dirty_roots);
        let mut stack = core::mem::take(&mut self.scratch);
        for id in roots {
            // A clean entry may still have dirty descendants (a read cleaned
            // only its own path), so only removed nodes are skipped.
            if self.node(id).is_none() {
                continue;
            }
            // Clean the path down to this node, then everything dirty below,
            // each child from its (now clean) parent.
            self.world_at(id.index);
            stack.clear();
            stack.push(id.index);
            while let Some(i) = stack.pop() {
                let parent_world = self.world[i as usize];
                // Disjoint fields: the structure is read, the arrays written.
                let node = self.slots[i as usize].node.as_ref();
                for &c in &node.expect("internal index of a live node").children {
                    let k = c as usize;
                    if self.dirty[k] {
                        self.world[k] = parent_world * self.local[k];
                        self.dirty[k] = false;
                        self.recomputed += 1;
                    }
                    stack.push(c);
                }
            }
        }
        stack.clear();
        self.scratch = stack;
        (self.recomputed - before) as usize
    }

    /// The world matrix of a live node, cleaning its path.
    fn world_at(&mut self, index: u32) -> glam::Mat4 {
        if !self.dirty[index as usize] {
            return self.world[index as usize];
        }
        // The dirty part of the path: up to the first clean ancestor (the
        // root is always clean).
        let mut path = core::mem::take(&mut self.scratch);
        path.clear();
        let mut i = index;
        while self.dirty[i as usize] {
            path.push(i);
            i = self.at(i).parent.expect("the root is never dirty");
        }
        let mut world = self.world[i as usize];
        for &j in path.iter().rev() {
            let j = j as usize;
            world *= self.local[j];
            self.world[j] = world;
            self.dirty[j] = false;
        }
        self.recomputed += path.len() as u64;
        path.clear();
        self.scratch = path;
        world
    }

    fn push_dirty_root(&mut self, id: NodeId) {
        // Bounded: a full update empties the list when it outgrows the graph.
        if self.dirty_roots.len() > 2 * self.len + 16 {
            self.update();
        }
        self.dirty_roots.push(id);
    }

    /// Marks `index` and its whole subtree dirty.
    fn mark_dirty(&mut self, index: u32) {
        let id = self.id_of(index);
        self.push_dirty_root(id);
        if self.dirty[index as usize] {
            return; // the invariant says the subtree is dirty already
        }
        let mut stack = core::mem::take(&mut self.scratch);
        stack.clear();
        stack.push(index);
        while let Some(i) = stack.pop() {
            self.dirty[i as usize] = true;
            let node = self.slots[i as usize].node.as_ref();
            for &c in &node.expect("internal index of a live node").children {
                if !self.dirty[c as usize] {
                    stack.push(c);
                }
            }
        }
        self.scratch = stack;
    }

    /// Removes a node and its whole subtree; returns how many nodes went.
    /// Their handles become stale.
    pub fn remove<F: Frame>(&mut self, node: NodeHandle<F>) -> Result<usize, GraphError> {
        let index = self.check(node)?;
        let parent = self.at(index).parent.ok_or(GraphError::RootIsFixed)?;
        self.at_mut(parent).children.retain(|&c| c != index);
        let mut stack = vec![index];
        let mut removed = 0;
        while let Some(i) = stack.pop() {
            let slot = &mut self.slots[i as usize];
            let gone = slot.node.take().expect("internal index of a live node");
            stack.extend(gone.children);
            // A slot whose generation is used up is retired, never reused,
            // so that no old handle can ever match a new node.
            if let Some(g) = slot.generation.checked_add(1) {
                slot.generation = g;
                self.free.push(i);
            }
            removed += 1;
        }
        self.len -= removed;
        Ok(removed)
    }

    /// Moves `node` under `new_parent`, placed there by `local`
    /// (`C → Q`, typed by the new parent). Fails with
    /// [`GraphError::Cycle`] if `new_parent` is `node` or below it.
    pub fn reparent<C: AffineFrame, Q: AffineFrame>(
        &mut self,
        node: NodeHandle<C>,
        new_parent: NodeHandle<Q>,
        local: impl LocalTransform<C, Q>,
    ) -> Result<(), GraphError> {
        let index = self.check(node)?;
        let parent_index = self.check(new_parent)?;
        let old_parent = self.at(index).parent.ok_or(GraphError::RootIsFixed)?;
        let local = local.to_local_mat4().to_glam();
        if !local.is_finite() {
            return Err(GraphError::NotFinite {
                node: node.id,
                what: "local transform",
            });
        }
        let mut i = Some(parent_index);
        while let Some(j) = i {
            if j == index {
                return Err(GraphError::Cycle {
                    node: node.id,
                    new_parent: new_parent.id,
                });
            }
            i = self.at(j).parent;
        }
        self.at_mut(old_parent).children.retain(|&c| c != index);
        self.at_mut(parent_index).children.push(index);
        self.at_mut(index).parent = Some(parent_index);
        self.local[index as usize] = local;
        // Mark the subtree even if `node` was dirty already: the old
        // ancestor's pending update no longer reaches it.
        self.dirty[index as usize] = false;
        self.mark_dirty(index);
        Ok(())
    }

    /// Moves `node` under `new_parent` without moving it in the world: its
    /// new local transform is its world transform followed by the inverse
    /// of the new parent's, and is returned. Fails if the new parent's
    /// world transform is singular, or as [`reparent`](Self::reparent).
    pub fn reparent_keeping_world<C: AffineFrame, Q: AffineFrame>(
        &mut self,
        node: NodeHandle<C>,
        new_parent: NodeHandle<Q>,
    ) -> Result<Mat4<C, Q>, GraphError> {
        let world = self.world(node)?;
        let parent_world = self.world(new_parent)?;
        let to_parent = parent_world.try_inverse().ok_or(GraphError::Singular {
            node: new_parent.id,
        })?;
        let local = world.then(to_parent);
        self.reparent(node, new_parent, local)?;
        Ok(local)
    }
}
