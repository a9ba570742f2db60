// `between(a, b)` maps a's frame to b's; using it the other way round is
// a frame mismatch.
use scene_graph::SceneGraph;
use typed_math::{Mat4, Rigid, World, frame};

frame!(pub struct Body; pub struct Wheel;);

fn main() {
    let mut graph = SceneGraph::new();
    let body = graph.add_child(graph.root(), Rigid::<Body, World>::IDENTITY).unwrap();
    let wheel = graph.add_child(body, Rigid::<Wheel, Body>::IDENTITY).unwrap();
    let _body_to_wheel: Mat4<Body, Wheel> = graph.between(wheel, body).unwrap();
}
