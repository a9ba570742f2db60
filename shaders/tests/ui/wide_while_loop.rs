// A `#![wide]` module runs each function on eight fragments at once; a
// loop whose trip count could differ per fragment has no such form, and
// the error says which loops are supported.
shaders::shader! {
    #![wide]
    pub fn halve_until_small(x: f32) -> f32 {
        let mut y = x;
        while y > 1.0 {
            y = y * 0.5;
        }
        y
    }
}

fn main() {}
