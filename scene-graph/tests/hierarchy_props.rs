//! Property tests: for random trees under random edits, every node's world
//! transform equals the explicit product of the local transforms along its
//! path from the root (computed independently, in f64), reparenting while
//! keeping the world pose keeps it, stale handles answer errors, and only
//! changed subtrees are recomputed.

use glam::{Mat4 as GMat4, Quat, Vec3 as GVec3};
use proptest::prelude::*;
use scene_graph::{GraphError, NodeHandle, SceneGraph};
use typed_math::{Mat4, World, frame};

frame!(
    pub struct N;
);

/// A column-major 4×4 matrix in f64: the reference products are computed
/// apart from glam's f32 arithmetic.
#[derive(Clone, Copy, Debug)]
struct DMat4([f64; 16]);

impl DMat4 {
    const IDENTITY: Self = Self([
        1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
    ]);
    fn from_f32(m: GMat4) -> Self {
        Self(m.to_cols_array().map(f64::from))
    }
    fn mul(self, o: Self) -> Self {
        let mut r = [0.0; 16];
        for c in 0..4 {
            for row in 0..4 {
                r[c * 4 + row] = (0..4).map(|k| self.0[k * 4 + row] * o.0[c * 4 + k]).sum();
            }
        }
        Self(r)
    }
}

/// A random affine local transform: non-uniform scale, rotation,
/// translation; scales near 1 so that deep products stay well conditioned.
fn local() -> impl Strategy<Value = GMat4> {
    (
        (0.8f32..1.25, 0.8f32..1.25, 0.8f32..1.25),
        (-1.0f32..1.0, -1.0f32..1.0, -1.0f32..1.0, 0.0f32..6.3),
        (-2.0f32..2.0, -2.0f32..2.0, -2.0f32..2.0),
    )
        .prop_map(|((sx, sy, sz), (ax, ay, az, angle), (tx, ty, tz))| {
            let axis = GVec3::new(ax, ay, az).try_normalize().unwrap_or(GVec3::Y);
            GMat4::from_scale_rotation_translation(
                GVec3::new(sx, sy, sz),
                Quat::from_axis_angle(axis, angle),
                GVec3::new(tx, ty, tz),
            )
        })
}

#[derive(Clone, Debug)]
enum Op {
    Add {
        parent: usize,
        local: GMat4,
    },
    SetLocal {
        node: usize,
        local: GMat4,
    },
    Remove {
        node: usize,
    },
    Reparent {
        node: usize,
        parent: usize,
        keep_world: bool,
        local: GMat4,
    },
    Read {
        node: usize,
    },
    Update,
}

fn op() -> impl Strategy<Value = Op> {
    prop_oneof![
        4 => (any::<usize>(), local()).prop_map(|(parent, local)| Op::Add { parent, local }),
        2 => (any::<usize>(), local()).prop_map(|(node, local)| Op::SetLocal { node, local }),
        1 => any::<usize>().prop_map(|node| Op::Remove { node }),
        2 => (any::<usize>(), any::<usize>(), any::<bool>(), local())
            .prop_map(|(node, parent, keep_world, local)| Op::Reparent { node, parent, keep_world, local }),
        2 => any::<usize>().prop_map(|node| Op::Read { node }),
        1 => Just(Op::Update),
    ]
}

/// The independent model: parent links and locals, nothing cached.
struct Shadow {
    /// `None` at 0: the root.
    nodes: Vec<Option<ShadowNode>>,
}

#[derive(Clone, Copy)]
struct ShadowNode {
    handle: NodeHandle<N>,
    parent: usize,
    local: GMat4,
}

impl Shadow {
    fn live(&self) -> Vec<usize> {
        (1..self.nodes.len())
            .filter(|&i| self.nodes[i].is_some())
            .collect()
    }
    fn world(&self, mut i: usize) -> DMat4 {
        let mut m = DMat4::IDENTITY;
        while i != 0 {
            let n = self.nodes[i].expect("live");
            m = DMat4::from_f32(n.local).mul(m);
            i = n.parent;
        }
        m
    }
    fn is_ancestor_or_self(&self, ancestor: usize, mut i: usize) -> bool {
        loop {
            if i == ancestor {
                return true;
            }
            if i == 0 {
                return false;
            }
            i = self.nodes[i].expect("live").parent;
        }
    }
    fn subtree(&self, root: usize) -> Vec<usize> {
        self.live()
            .into_iter()
            .filter(|&i| self.is_ancestor_or_self(root, i))
            .collect()
    }
}

fn close(a: GMat4, b: DMat4) -> bool {
    let scale = b.0.iter().fold(1.0f64, |m, v| m.max(v.abs()));
    let a = DMat4::from_f32(a);
    a.0.iter()
        .zip(&b.0)
        .all(|(x, y)| (x - y).abs() <= 2e-4 * scale)
}

fn add(graph: &mut SceneGraph, shadow: &Shadow, parent: usize, local: GMat4) -> NodeHandle<N> {
    let r = if parent == 0 {
        graph.add_child(graph.root(), Mat4::<N, World>::from_glam(local))
    } else {
        let p = shadow.nodes[parent].expect("live").handle;
        graph.add_child(p, Mat4::<N, N>::from_glam(local))
    };
    r.expect("add to a live parent")
}

fn world(graph: &mut SceneGraph, h: NodeHandle<N>) -> GMat4 {
    graph.world(h).expect("live node").to_glam()
}

/// Applies `op` to both the graph and the model, checking each result.
fn apply(graph: &mut SceneGraph, shadow: &mut Shadow, dead: &mut Vec<NodeHandle<N>>, op: Op) {
    let live = shadow.live();
    let pick = |k: usize| live[k % live.len()];
    let pick_or_root = |k: usize| {
        let all = live.len() + 1;
        match k % all {
            0 => 0,
            j => live[j - 1],
        }
    };
    match op {
        Op::Add { parent, local } => {
            let parent = pick_or_root(parent);
            let handle = add(graph, shadow, parent, local);
            shadow.nodes.push(Some(ShadowNode {
                handle,
                parent,
                local,
            }));
        }
        Op::SetLocal { node, local } if !live.is_empty() => {
            let i = pick(node);
            let n = shadow.nodes[i].as_mut().expect("live");
            let h = n.handle;
            // A transform into the wrong parent frame is refused at run time.
            if n.parent == 0 {
                assert!(matches!(
                    graph.set_local(h, Mat4::<N, N>::from_glam(local)),
                    Err(GraphError::WrongParentFrame { .. })
                ));
                graph
                    .set_local(h, Mat4::<N, World>::from_glam(local))
                    .unwrap();
            } else {
                assert!(matches!(
                    graph.set_local(h, Mat4::<N, World>::from_glam(local)),
                    Err(GraphError::WrongParentFrame { .. })
                ));
                graph.set_local(h, Mat4::<N, N>::from_glam(local)).unwrap();
            }
            n.local = local;
        }
        Op::Remove { node } if !live.is_empty() => {
            let i = pick(node);
            let h = shadow.nodes[i].expect("live").handle;
            let gone = shadow.subtree(i);
            assert_eq!(graph.remove(h).unwrap(), gone.len());
            for j in gone {
                dead.push(shadow.nodes[j].take().expect("live").handle);
            }
        }
        Op::Reparent {
            node,
            parent,
            keep_world,
            local,
        } if !live.is_empty() => {
            let i = pick(node);
            let p = pick_or_root(parent);
            let h = shadow.nodes[i].expect("live").handle;
            let before = world(graph, h);
            let result: Result<GMat4, GraphError> = match (p, keep_world) {
                (0, true) => graph
                    .reparent_keeping_world(h, graph.root())
                    .map(Mat4::to_glam),
                (0, false) => graph
                    .reparent(h, graph.root(), Mat4::<N, World>::from_glam(local))
                    .map(|()| local),
                (_, true) => {
                    let ph = shadow.nodes[p].expect("live").handle;
                    graph.reparent_keeping_world(h, ph).map(Mat4::to_glam)
                }
                (_, false) => {
                    let ph = shadow.nodes[p].expect("live").handle;
                    graph
                        .reparent(h, ph, Mat4::<N, N>::from_glam(local))
                        .map(|()| local)
                }
            };
            if shadow.is_ancestor_or_self(i, p) {
                assert!(
                    matches!(result, Err(GraphError::Cycle { .. })),
                    "{result:?}"
                );
            } else {
                let new_local = result.expect("reparent");
                let n = shadow.nodes[i].as_mut().expect("live");
                n.parent = p;
                n.local = new_local;
                if keep_world {
                    let after = world(graph, h);
                    assert!(
                        close(after, DMat4::from_f32(before)),
                        "world pose moved: {before} -> {after}"
                    );
                }
            }
        }
        Op::Read { node } if !live.is_empty() => {
            let i = pick(node);
            let h = shadow.nodes[i].expect("live").handle;
            let w = world(graph, h);
            assert!(close(w, shadow.world(i)));
        }
        Op::Update => {
            graph.update();
        }
        _ => {}
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn world_is_the_product_along_the_path(ops in prop::collection::vec(op(), 1..80)) {
        let mut graph = SceneGraph::new();
        let mut shadow = Shadow { nodes: vec![None] };
        let mut dead = Vec::new();
        for op in ops {
            apply(&mut graph, &mut shadow, &mut dead, op);
        }
        prop_assert_eq!(graph.len(), shadow.live().len() + 1);
        for i in shadow.live() {
            let h = shadow.nodes[i].unwrap().handle;
            let w = world(&mut graph, h);
            prop_assert!(close(w, shadow.world(i)), "node {}: {} vs {:?}", i, w, shadow.world(i));
            // The parent link agrees with the model.
            let parent = graph.parent(h.id()).unwrap().unwrap();
            let expected = if shadow.nodes[i].unwrap().parent == 0 {
                graph.root().id()
            } else {
                shadow.nodes[shadow.nodes[i].unwrap().parent].unwrap().handle.id()
            };
            prop_assert_eq!(parent, expected);
        }
        for h in dead {
            let stale = matches!(graph.world(h), Err(GraphError::StaleHandle { .. }));
            prop_assert!(stale);
            prop_assert!(graph.remove(h).is_err());
            prop_assert!(graph.set_local(h, Mat4::<N, N>::IDENTITY).is_err());
        }
    }

    #[test]
    fn only_the_changed_subtree_is_recomputed(
        parents in prop::collection::vec(any::<usize>(), 1..60),
        locals in prop::collection::vec(local(), 60),
        pick in any::<usize>(),
        new_local in local(),
    ) {
        let mut graph = SceneGraph::new();
        let mut shadow = Shadow { nodes: vec![None] };
        for (k, &p) in parents.iter().enumerate() {
            let parent = p % shadow.nodes.len();
            let handle = add(&mut graph, &shadow, parent, locals[k]);
            shadow.nodes.push(Some(ShadowNode { handle, parent, local: locals[k] }));
        }
        prop_assert_eq!(graph.update(), parents.len());
        prop_assert_eq!(graph.update(), 0);
        let i = 1 + pick % parents.len();
        let n = shadow.nodes[i].unwrap();
        if n.parent == 0 {
            graph.set_local(n.handle, Mat4::<N, World>::from_glam(new_local)).unwrap();
        } else {
            graph.set_local(n.handle, Mat4::<N, N>::from_glam(new_local)).unwrap();
        }
        shadow.nodes[i].as_mut().unwrap().local = new_local;
        prop_assert_eq!(graph.update(), shadow.subtree(i).len());
        for j in shadow.live() {
            let w = world(&mut graph, shadow.nodes[j].unwrap().handle);
            prop_assert!(close(w, shadow.world(j)));
        }
        // Reads after an update are lookups.
        let before = graph.recomputed();
        for j in shadow.live() {
            world(&mut graph, shadow.nodes[j].unwrap().handle);
        }
        prop_assert_eq!(graph.recomputed(), before);
    }
}

#[test]
fn deep_chains_do_not_overflow_the_stack() {
    let mut graph = SceneGraph::new();
    let step = Mat4::<N, N>::translate(typed_math::Vec3::new(0.0, 0.001, 0.0));
    let first = graph
        .add_child(graph.root(), Mat4::<N, World>::IDENTITY)
        .unwrap();
    let mut last = first;
    for _ in 0..100_000 {
        last = graph.add_child(last, step).unwrap();
    }
    let top = graph.world(last).unwrap() * typed_math::Point3::<N>::ORIGIN;
    assert!((top.y() - 100.0).abs() < 0.05, "{top:?}");
    assert_eq!(graph.remove(first).unwrap(), 100_001);
    assert_eq!(graph.len(), 1);
}

#[test]
fn errors_say_what_went_wrong() {
    let mut graph = SceneGraph::new();
    let a = graph
        .add_child(graph.root(), Mat4::<N, World>::IDENTITY)
        .unwrap();
    let b = graph.add_child(a, Mat4::<N, N>::IDENTITY).unwrap();
    let cycle = graph.reparent(a, b, Mat4::<N, N>::IDENTITY).unwrap_err();
    assert!(cycle.to_string().contains("cycle"), "{cycle}");
    let nan = graph
        .add_child(a, Mat4::<N, N>::uniform_scale(f32::NAN))
        .unwrap_err();
    assert!(matches!(nan, GraphError::NotFinite { .. }), "{nan}");
    let root = graph.root();
    assert_eq!(graph.remove(root), Err(GraphError::RootIsFixed));
    graph.remove(a).unwrap();
    let stale = graph.world(b).unwrap_err();
    assert!(
        stale.to_string().contains("no longer in the graph"),
        "{stale}"
    );
    // A new node reusing the slot is not reached by the old handle.
    let c = graph
        .add_child(graph.root(), Mat4::<N, World>::IDENTITY)
        .unwrap();
    assert!([a.id().index(), b.id().index()].contains(&c.id().index()));
    assert!(graph.world(a).is_err() && graph.world(b).is_err() && graph.world(c).is_ok());
    // Handles of another graph are refused.
    let mut other = SceneGraph::new();
    assert!(other.world(c).is_err());
    // A singular parent cannot be kept-world reparented under.
    let flat = graph
        .add_child(graph.root(), Mat4::<N, World>::scale(1.0, 0.0, 1.0))
        .unwrap();
    assert!(matches!(
        graph.reparent_keeping_world(c, flat),
        Err(GraphError::Singular { .. })
    ));
}

#[test]
fn update_cleans_what_a_read_left_dirty() {
    // A read cleans only its own path; `update` must still reach the
    // siblings left dirty below the same edited node.
    let mut graph = SceneGraph::new();
    let top = graph
        .add_child(graph.root(), Mat4::<N, World>::IDENTITY)
        .unwrap();
    let a = graph.add_child(top, Mat4::<N, N>::IDENTITY).unwrap();
    let b = graph.add_child(top, Mat4::<N, N>::IDENTITY).unwrap();
    graph.update();
    graph
        .set_local(top, Mat4::<N, World>::uniform_scale(2.0))
        .unwrap();
    graph.world(a).unwrap(); // cleans top and a
    assert_eq!(graph.update(), 1); // b
    let before = graph.recomputed();
    graph.world(b).unwrap();
    assert_eq!(graph.recomputed(), before, "b was left dirty by update");
}
