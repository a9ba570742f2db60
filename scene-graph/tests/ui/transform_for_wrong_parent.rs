// A wheel's local transform is typed `Wheel -> Body`, but it is attached
// under the steering knuckle, whose frame is `Steering`.
use scene_graph::SceneGraph;
use typed_math::{Rigid, World, frame};

frame!(pub struct Body; pub struct Steering; pub struct Wheel;);

fn main() {
    let mut graph = SceneGraph::new();
    let body = graph.add_child(graph.root(), Rigid::<Body, World>::IDENTITY).unwrap();
    let steering = graph.add_child(body, Rigid::<Steering, Body>::IDENTITY).unwrap();
    let _wheel = graph.add_child(steering, Rigid::<Wheel, Body>::IDENTITY);
}
