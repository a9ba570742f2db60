//! Sprites face the camera, sort back to front and keep their size;
//! particles integrate, expire, respect their capacity and spawn at their
//! rate.

use shaders::Camera;
use shaders::sprites::{Particle, ParticleSystem, Sprite, disc_texture, sprite_mesh};
use typed_math::{Point3, Vec3, World, degs, linear_rgba};

fn camera() -> Camera {
    Camera::look_at(
        Point3::new(3.0, 2.0, 6.0),
        Point3::ORIGIN,
        degs(50.0),
        64,
        48,
    )
    .unwrap()
}

fn sprite(x: f32, z: f32, size: f32) -> Sprite {
    Sprite {
        center: Point3::new(x, 0.0, z),
        size,
        color: linear_rgba(1.0, 0.5, 0.25, 0.8),
    }
}

#[test]
fn sprites_face_the_camera_sorted_back_to_front() {
    let cam = camera();
    let sprites = [
        sprite(0.0, 0.0, 0.5),
        sprite(1.0, -4.0, 0.25),
        sprite(-1.0, 2.0, 1.0),
    ];
    let mesh = sprite_mesh(&cam, &sprites).unwrap();
    assert_eq!(mesh.triangles().len(), 6);
    let p = mesh.positions();
    let mut last_distance = f32::INFINITY;
    for quad in mesh.triangles().chunks(2) {
        let [a, b, c] = quad[0].map(|i| p[i as usize].retag::<World>());
        let center = typed_math::lerp(a, c, 0.5);
        // Counter-clockwise seen from the eye: the face normal points at it.
        let normal = (b - a).cross(c - a);
        assert!(normal.dot(cam.position - center) > 0.0);
        // Square of the sprite's size, perpendicular to the view direction.
        let side = a.distance(b);
        assert!((a.distance(b) - b.distance(c)).abs() < 1e-5);
        assert!(((b - a).dot(c - b)).abs() < 1e-5);
        let original = sprites
            .iter()
            .find(|s| s.center.distance(center) < 1e-5)
            .expect("a sprite centre");
        assert!((side - original.size).abs() < 1e-5);
        // Farthest first.
        let d = center.distance(cam.position);
        assert!(d <= last_distance);
        last_distance = d;
    }
    // Colours and uvs go with the corners.
    assert!(
        mesh.colors()
            .unwrap()
            .iter()
            .all(|c| (c.a() - 0.8).abs() < 1e-6)
    );
    assert_eq!(mesh.uvs()[3], typed_math::Point2::new(0.0, 0.0));
}

#[test]
fn invalid_sprites_are_skipped() {
    let cam = camera();
    let mut bad = sprite(0.0, 0.0, f32::NAN);
    let mesh = sprite_mesh(&cam, &[bad, sprite(0.0, 0.0, 1.0), sprite(0.0, 0.0, -1.0)]).unwrap();
    assert_eq!(mesh.triangles().len(), 2);
    bad.center = Point3::new(f32::INFINITY, 0.0, 0.0);
    bad.size = 1.0;
    // Nothing left: an empty mesh, which both backends skip.
    assert!(sprite_mesh(&cam, &[bad]).unwrap().triangles().is_empty());
    assert!(sprite_mesh(&cam, &[]).unwrap().triangles().is_empty());
}

#[test]
fn the_disc_texture_is_opaque_inside_and_clear_outside() {
    let t = disc_texture(16).unwrap();
    let px = t.image().pixels();
    assert_eq!(px[8 * 16 + 8].a(), 255);
    assert_eq!(px[0].a(), 0);
    assert!(disc_texture(0).is_err());
}

fn particle(velocity: Vec3<World>) -> Particle {
    Particle {
        position: Point3::ORIGIN,
        velocity,
        age: 0.0,
        lifetime: 10.0,
        color: linear_rgba(1.0, 1.0, 1.0, 1.0),
        size: 0.1,
    }
}

#[test]
fn particles_integrate_semi_implicitly_under_constant_acceleration() {
    let g = Vec3::new(0.0, -9.81, 0.0);
    let mut sys = ParticleSystem::new(10, 0.0, g);
    let v0 = Vec3::new(1.0, 5.0, 0.0);
    assert!(sys.spawn(particle(v0)));
    let (dt, n) = (0.01_f32, 100);
    for _ in 0..n {
        sys.update(dt, || unreachable!("spawn rate is zero"));
    }
    // Semi-implicit Euler: x_n = x_0 + n·dt·v_0 + a·dt²·n(n+1)/2.
    let nf = n as f32;
    let expected = Point3::ORIGIN + v0 * (nf * dt) + g * (dt * dt * nf * (nf + 1.0) / 2.0);
    let p = sys.particles()[0];
    assert!(
        p.position.distance(expected) < 1e-3,
        "{:?} vs {expected:?}",
        p.position
    );
    assert!((p.velocity - (v0 + g * (nf * dt))).length() < 1e-4);
    assert!((p.age - 1.0).abs() < 1e-4);
}

#[test]
fn particles_expire_spawn_at_their_rate_and_stay_within_capacity() {
    let mut sys = ParticleSystem::new(50, 100.0, Vec3::ZERO);
    let mut spawned = 0;
    let mut emit = || {
        spawned += 1;
        Particle {
            lifetime: 0.25,
            ..particle(Vec3::new(0.0, 1.0, 0.0))
        }
    };
    // 100 per second for 0.2 s: 20 particles, none expired yet.
    for _ in 0..20 {
        sys.update(0.01, &mut emit);
    }
    assert_eq!(sys.particles().len(), 20);
    // After 1 s more, those have expired and at most 50 live at once.
    for _ in 0..100 {
        sys.update(0.01, &mut emit);
        assert!(sys.particles().len() <= 50);
    }
    assert!(sys.particles().iter().all(|p| p.age < p.lifetime));
    assert!(
        sys.particles().len() >= 20,
        "a steady state of about 25 live particles"
    );
    // Bad time steps change nothing.
    let before = sys.particles().to_vec();
    sys.update(f32::NAN, &mut emit);
    sys.update(-1.0, &mut emit);
    assert_eq!(sys.particles(), &before[..]);
    // Fading sprites: alpha falls with age.
    let sprites = sys.sprites();
    assert_eq!(sprites.len(), before.len());
    assert!(
        sprites
            .iter()
            .all(|s| s.color.a() <= 1.0 && s.color.a() >= 0.0)
    );
    assert!(spawned >= 100);
}
