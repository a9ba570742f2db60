// Building a unit direction from an arbitrary vector without normalizing.
// (`Dir3::from_glam` normalizes too and returns an `Option`.)
use core::marker::PhantomData;
use typed_math::{Dir3, Vec3, World};

fn main() {
    let v = Vec3::<World>::new(0.0, 0.0, -5.0);
    let _raw = Dir3::<World>(v.to_glam(), PhantomData);
    let _ignoring_none: Dir3<World> = Dir3::new(v);
    let _from_vec: Dir3<World> = v;
}
