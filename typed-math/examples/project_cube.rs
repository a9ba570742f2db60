//! Projects the corners of a spinning cube to pixel coordinates and draws
//! them as ASCII art: the whole typed pipeline Model → World → View → Clip →
//! Ndc → Screen, with every frame checked by the compiler.
//!
//! Run with `cargo run -p typed-math --example project_cube`.

use typed_math::prelude::*;

const WIDTH: usize = 64;
const HEIGHT: usize = 24;

fn main() {
    let camera: Mat4<World, View> =
        Mat4::look_at(Point3::new(2.5, 2.0, 4.0), Point3::ORIGIN, Vec3::Y).expect("valid camera");
    let projection =
        Mat4::perspective(degs(50.0), WIDTH as f32 / (2.0 * HEIGHT as f32), 0.1, 100.0)
            .expect("valid projection");
    // Terminal cells are about twice as tall as wide, hence the aspect ratio above.
    let viewport = Mat4::viewport(WIDTH as f32, HEIGHT as f32);

    // Frame-generic builders: no intermediate frame is spelled out.
    let model: Mat4<Model, World> = Mat4::rotate_y(degs(30.0)).then_rotate_x(degs(10.0));
    let model_to_clip = model.then(camera).then(projection);

    let mut canvas = vec![vec![b' '; WIDTH]; HEIGHT];
    let corners = (0..8).map(|i| {
        let s = |bit: usize| if i & bit == 0 { -1.0 } else { 1.0 };
        Point3::<Model>::new(s(1), s(2), s(4))
    });
    for (i, corner) in corners.enumerate() {
        let clip: ClipPoint = model_to_clip * corner;
        let Some(ndc) = clip.perspective_divide() else {
            println!("corner {i} is on the camera plane");
            continue;
        };
        let pixel: Point3<Screen> = viewport * ndc;
        println!(
            "corner {i}: model {corner:?} -> screen ({:.1}, {:.1}), depth {:.3}",
            pixel.x(),
            pixel.y(),
            pixel.z()
        );
        let (x, y) = (pixel.x() as usize, pixel.y() as usize);
        if x < WIDTH && y < HEIGHT {
            canvas[y][x] = b'0' + i as u8;
        }
    }
    for row in canvas {
        println!("|{}|", String::from_utf8_lossy(&row));
    }
}
