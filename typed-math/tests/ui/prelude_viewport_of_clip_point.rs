// With the prelude: the viewport (or an inverse projection) applied to a
// homogeneous clip point, without the perspective divide; and an inverse
// projection applied to an NDC point, which needs `unproject`.
use typed_math::prelude::*;

fn main() {
    let proj = Mat4::perspective(degs(60.0), 1.5, 0.1, 100.0).unwrap();
    let clip = proj * Point3::<View>::new(0.0, 0.0, -5.0);
    let _pixel = Mat4::viewport(640.0, 480.0) * clip;
    let inverse = proj.try_inverse().unwrap();
    let _back = inverse * clip;
}

fn ndc_through_inverse() {
    let proj = Mat4::perspective(degs(60.0), 1.5, 0.1, 100.0).unwrap();
    let ndc = (proj * Point3::<View>::new(0.0, 0.0, -5.0)).perspective_divide().unwrap();
    let _back = proj.try_inverse().unwrap() * ndc;
}
