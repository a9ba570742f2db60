// Zero-copy glam <-> typed conversion through bytemuck's TransparentWrapper:
// the caller names the one tagged type, so nothing is retagged by itself;
// tagged values still view as bytes for uploads.
use bytemuck::TransparentWrapper;
use typed_math::{Color, LinearRgba, Mat4, Model, Point3, Srgba8, World};

fn main() {
    let raw = vec![glam::Vec3::new(1.0, 2.0, 3.0), glam::Vec3::ZERO];
    let typed: &[Point3<Model>] = Point3::wrap_slice(&raw);
    assert_eq!(typed[0], Point3::new(1.0, 2.0, 3.0));
    let back: &[glam::Vec3] = Point3::peel_slice(typed);
    assert_eq!(back.as_ptr(), raw.as_ptr());

    let m: Mat4<Model, World> = Mat4::wrap(glam::Mat4::IDENTITY);
    assert_eq!(bytemuck::bytes_of(&m).len(), 64);

    let pixels = [[255u8, 0, 0, 255], [0, 0, 255, 128]];
    let colours: &[Color<Srgba8>] = Color::wrap_slice(&pixels);
    assert_eq!(colours[1].a(), 128);
    assert_eq!(bytemuck::cast_slice::<_, u8>(colours).len(), 8);
    let zero: Color<LinearRgba> = bytemuck::Zeroable::zeroed();
    assert_eq!(zero, Color::TRANSPARENT);
}
