// With the prelude: the idioms a ray tracer writes first all compile,
// including scalar × direction and colour constants without a turbofish.
use typed_math::prelude::*;

fn main() {
    let ray = Ray::new(Point3::<World>::new(0.0, 1.0, 5.0), Dir3::NEG_Z);
    let ball = Sphere::new(Point3::ORIGIN, 1.0);
    let hit = ray.intersect_sphere(&ball).unwrap();
    let offset = hit.point + 1e-3 * hit.normal;
    let reflected = ray.dir.reflect(hit.normal);
    let _bounce = Ray::new(offset, reflected);
    let _lambert = hit.normal.dot(Vec3::new(0.0, 1.0, 1.0)).max(0.0);
    // Where the space is known from the context (a binding's type, a
    // parameter), the constants need no turbofish.
    let background: Color<LinearRgb> = Color::BLACK;
    let white: Color<LinearRgb> = Color::WHITE;
    let _lit = background + white * 0.5;
    // In arithmetic the other operand's space is enough.
    let tint = Color::<LinearRgb>::new(0.2, 0.4, 0.8);
    let _brighter = tint + Color::WHITE;
    let _inverted = Color::WHITE - tint;
    let _half = tint + Color::WHITE * 0.5;
    let _masked = tint * Color::BLACK;
}
