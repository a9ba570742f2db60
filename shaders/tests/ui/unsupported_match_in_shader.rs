// `match` is outside the shader subset: the error points at it and says
// what is supported.
shaders::shader! {
    pub fn pick(i: u32) -> f32 {
        match i {
            0 => 1.0,
            _ => 0.0,
        }
    }
}

fn main() {}
