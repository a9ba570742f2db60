// Bare numbers cast into polar coordinates: the 90 would be read as
// radians, so `Polar` is not `Pod` (like `Angle`).
use typed_math::{Polar, World};

fn main() {
    let _p: Polar<World> = bytemuck::cast([2.0f32, 90.0]);
}
