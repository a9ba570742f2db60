// A shadow-map texel and a screen pixel are both pixels, of two cameras:
// their framebuffer spaces do not mix.
use typed_math::prelude::*;

typed_math::frame!(pub struct LightView;);

fn main() {
    let light_ndc = Point3::<NdcOf<LightView>>::new(0.0, 0.0, 0.5);
    let camera_ndc = Point3::<Ndc>::new(0.25, 0.0, 0.5);
    let texel = Mat4::camera_viewport(1024.0, 1024.0) * light_ndc;
    let pixel = Mat4::viewport(1920.0, 1080.0) * camera_ndc;
    let _offset = texel - pixel;
}
