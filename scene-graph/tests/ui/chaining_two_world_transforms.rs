// Two nodes' world transforms chained as if the first ended where the
// second starts: `Wheel -> World` then `Body -> World` does not compose.
use scene_graph::SceneGraph;
use typed_math::{Mat4, Rigid, World, frame};

frame!(pub struct Body; pub struct Wheel;);

fn main() {
    let mut graph = SceneGraph::new();
    let body = graph.add_child(graph.root(), Rigid::<Body, World>::IDENTITY).unwrap();
    let wheel = graph.add_child(body, Rigid::<Wheel, Body>::IDENTITY).unwrap();
    let _: Mat4<Wheel, Body> = graph.world(wheel).unwrap().then(graph.world(body).unwrap());
}
