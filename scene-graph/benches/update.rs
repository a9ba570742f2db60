//! What the cached world transforms save: after one edit, `update`
//! recomputes only the edited subtree, against recomputing every node's
//! world transform from the locals along its path (the chain of `then`s a
//! user writes without a hierarchy).
//!
//! The tree: 10 000 nodes, each node `i > 0` a child of `(i - 1) / 4`
//! (a 4-ary tree, 7 levels deep), every local a rigid motion.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use scene_graph::{NodeHandle, SceneGraph};
use typed_math::{Dir3, Mat4, Rigid, Rotation, Vec3, World, degs, frame};

frame!(
    pub struct N;
);

const NODES: usize = 10_000;

fn local(i: usize) -> Mat4<N, N> {
    Rigid::new(
        Rotation::about(Dir3::Y, degs(i as f32 * 7.0)),
        Vec3::new(1.0, 0.1 * (i % 5) as f32, 0.0),
    )
    .to_mat4()
}

/// The graph, its handles, and the same tree as plain parent links and
/// local matrices.
fn build() -> (SceneGraph, Vec<NodeHandle<N>>, Vec<usize>, Vec<glam::Mat4>) {
    let mut graph = SceneGraph::new();
    let first = graph
        .add_child(graph.root(), Mat4::<N, World>::IDENTITY)
        .unwrap();
    let mut handles = vec![first];
    let mut parents = vec![usize::MAX];
    let mut locals = vec![glam::Mat4::IDENTITY];
    for i in 1..NODES {
        let p = (i - 1) / 4;
        handles.push(graph.add_child(handles[p], local(i)).unwrap());
        parents.push(p);
        locals.push(local(i).to_glam());
    }
    graph.update();
    (graph, handles, parents, locals)
}

fn bench(c: &mut Criterion) {
    let (mut graph, handles, parents, locals) = build();
    let leaf = handles[NODES - 1];
    let branch = handles[1]; // a quarter of the tree
    let mut flip = false;
    let mut edit = |graph: &mut SceneGraph, h: NodeHandle<N>| {
        flip = !flip;
        let angle = if flip { 10.0 } else { 20.0 };
        graph
            .set_local(h, Mat4::<N, N>::rotate_y(degs(angle)))
            .unwrap();
    };
    let mut group = c.benchmark_group("scene_graph_update_10k");
    group.bench_function("edit_leaf_then_update", |b| {
        b.iter(|| {
            edit(&mut graph, leaf);
            black_box(graph.update())
        })
    });
    group.bench_function("edit_quarter_then_update", |b| {
        b.iter(|| {
            edit(&mut graph, branch);
            black_box(graph.update())
        })
    });
    group.bench_function("every_world_from_its_path", |b| {
        let mut worlds = vec![glam::Mat4::IDENTITY; NODES];
        b.iter(|| {
            for (i, w) in worlds.iter_mut().enumerate() {
                let mut m = locals[i];
                let mut j = parents[i];
                while j != usize::MAX {
                    m = locals[j] * m;
                    j = parents[j];
                }
                *w = m;
            }
            black_box(&worlds);
        })
    });
    group.bench_function("every_world_top_down", |b| {
        // The best a full recompute can do: parents before children.
        let mut worlds = vec![glam::Mat4::IDENTITY; NODES];
        b.iter(|| {
            worlds[0] = locals[0];
            for i in 1..NODES {
                worlds[i] = worlds[parents[i]] * locals[i];
            }
            black_box(&worlds);
        })
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
