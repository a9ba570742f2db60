// Using clip space as if it were affine: composing through it, taking the
// linear part of a projection, or transforming a hand-made `Point3<Clip>`.
use typed_math::{Clip, Mat4, Point3, World, degs};

fn main() {
    let proj = Mat4::perspective(degs(60.0), 1.0, 0.1, 10.0).unwrap();
    let _through_clip = proj.then(Mat4::<Clip, World>::IDENTITY);
    let _linear = proj.linear();
    let unproject = proj.try_inverse().unwrap();
    let _skipped_divide = unproject * Point3::<Clip>::new(0.0, 0.0, 0.5);
}
