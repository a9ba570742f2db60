//! From the graph to the renderer: meshes attached to nodes become the
//! [`Instance`]s of a [`Scene`], placed by the nodes' world transforms, so
//! both backends draw a graph unchanged.
//!
//! This is the only part of the crate that knows about rendering (it needs
//! the `render` feature, on by default).

use std::sync::Arc;

use shaders::{Instance, Material, Mesh, Scene};
use typed_math::{AffineFrame, Mat4, Model};

use crate::{GraphError, NodeHandle, NodeId, SceneGraph};

struct Drawable {
    node: NodeId,
    frame: &'static str,
    mesh: Arc<Mesh>,
    /// Model → the node's frame.
    offset: glam::Mat4,
    material: Material,
}

/// Meshes attached to nodes of a [`SceneGraph`].
///
/// ```
/// use std::sync::Arc;
/// use scene_graph::{Drawables, SceneGraph};
/// use shaders::{generate, Material, Shading};
/// use typed_math::{frame, linear_rgba, Mat4, Model, Point3, Rigid, Vec3, World};
/// frame!(pub struct Lamp;);
///
/// let mut graph = SceneGraph::new();
/// let lamp = graph.add_child(graph.root(), Rigid::<Lamp, World>::translate(Vec3::new(0.0, 2.0, 0.0)))?;
/// let mut drawables = Drawables::new();
/// let bulb = Arc::new(generate::uv_sphere(0.2, 16, 8).unwrap());
/// let offset: Mat4<Model, Lamp> = Mat4::translate(Vec3::new(0.0, -0.3, 0.0));
/// drawables.attach(lamp, bulb, offset, Material::new(Shading::Unlit, linear_rgba(1.0, 0.9, 0.6, 1.0)));
///
/// let instances = drawables.instances(&mut graph)?;
/// let centre = instances[0].transform * Point3::<Model>::ORIGIN;
/// assert!(centre.abs_diff_eq(Point3::new(0.0, 1.7, 0.0), 1e-6));
/// # Ok::<(), scene_graph::GraphError>(())
/// ```
#[derive(Default)]
pub struct Drawables {
    items: Vec<Drawable>,
}

impl Drawables {
    /// No meshes.
    pub fn new() -> Self {
        Self::default()
    }

    /// The number of attached meshes.
    pub fn len(&self) -> usize {
        self.items.len()
    }

    /// True if nothing is attached.
    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }

    /// Attaches `mesh` to `node`, placed in the node's frame by `offset`
    /// (`Model → F`: the mesh's own size and placement on the node).
    pub fn attach<F: AffineFrame>(
        &mut self,
        node: NodeHandle<F>,
        mesh: Arc<Mesh>,
        offset: Mat4<Model, F>,
        material: Material,
    ) -> &mut Self {
        self.items.push(Drawable {
            node: node.id(),
            frame: F::NAME,
            mesh,
            offset: offset.to_glam(),
            material,
        });
        self
    }

    /// Drops the meshes of nodes no longer in `graph`; returns how many.
    pub fn prune(&mut self, graph: &SceneGraph) -> usize {
        let before = self.items.len();
        self.items.retain(|d| graph.contains(d.node));
        before - self.items.len()
    }

    /// One instance per attached mesh, in attachment order, placed by
    /// `offset` then the node's world transform (recomputed only where the
    /// graph changed). A mesh on a removed node is an error
    /// ([`prune`](Self::prune) first when removing nodes).
    pub fn instances(&self, graph: &mut SceneGraph) -> Result<Vec<Instance>, GraphError> {
        graph.update();
        self.items
            .iter()
            .map(|d| {
                let world = graph.world_of(d.node).ok_or(GraphError::StaleHandle {
                    node: d.node,
                    frame: d.frame,
                })?;
                Ok(Instance {
                    mesh: d.mesh.clone(),
                    transform: Mat4::from_glam(world * d.offset),
                    material: d.material.clone(),
                })
            })
            .collect()
    }

    /// Appends [`instances`](Self::instances) to `scene`.
    pub fn add_to(&self, graph: &mut SceneGraph, scene: &mut Scene) -> Result<(), GraphError> {
        scene.instances.extend(self.instances(graph)?);
        Ok(())
    }
}
