// Two cameras, two view frames: a light's view-space point is no camera
// view-space point, and their clip points do not mix either.
use typed_math::{Mat4, Point3, Vec3, World, degs, frame};

frame!(pub struct LightView;);

fn main() {
    let p = Point3::<World>::new(0.0, 1.0, 0.0);
    let camera_view = Mat4::look_at(Point3::new(0.0, 2.0, 5.0), Point3::ORIGIN, Vec3::Y).unwrap();
    let light_view: Mat4<World, LightView> =
        Mat4::camera_look_at(Point3::new(5.0, 10.0, 0.0), Point3::ORIGIN, Vec3::Y).unwrap();
    let _mixed = light_view * p - camera_view * p;

    let camera_clip = camera_view.then(Mat4::perspective(degs(60.0), 1.0, 0.1, 100.0).unwrap());
    let light_clip =
        light_view.then(Mat4::camera_orthographic(-5.0, 5.0, -5.0, 5.0, 0.1, 50.0).unwrap());
    let _blend = camera_clip * p + light_clip * p;
}
