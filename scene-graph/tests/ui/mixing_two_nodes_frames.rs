// A point of the wheel's frame is put through the body's world transform.
use scene_graph::SceneGraph;
use typed_math::{Point3, Rigid, World, frame};

frame!(pub struct Body; pub struct Wheel;);

fn main() {
    let mut graph = SceneGraph::new();
    let body = graph.add_child(graph.root(), Rigid::<Body, World>::IDENTITY).unwrap();
    let wheel = graph.add_child(body, Rigid::<Wheel, Body>::IDENTITY).unwrap();
    let hub = Point3::<Wheel>::ORIGIN;
    let _ = graph.world(body).unwrap() * hub;
    let _ = wheel;
}
