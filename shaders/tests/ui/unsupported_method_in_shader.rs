// A method with no WGSL counterpart in the subset.

shaders::shader! {

    pub fn pick(v: Vec3<World>) -> f32 {
        v.length().round()
    }
}

fn main() {}
