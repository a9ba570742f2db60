// Chaining transforms whose frames do not meet: Model -> World then View -> Clip.
use typed_math::{Clip, Mat4, Model, View, World};

fn main() {
    let model: Mat4<Model, World> = Mat4::IDENTITY;
    let proj: Mat4<View, Clip> = Mat4::IDENTITY;
    let _then = model.then(proj);
    let _mul = proj * model;
}
