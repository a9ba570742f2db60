//! Particles on both backends: ten thousand sprites placed at random in a
//! ball (the picture Retrofire shows), and a fountain simulated by
//! [`shaders::sprites::ParticleSystem`] to a given time. Seeded, so every
//! run and both backends see the same particles.

use std::sync::Arc;

use rand::SeedableRng;
use rand::distr::Distribution;
use rand::rngs::StdRng;
use shaders::sprites::{Particle, ParticleSystem, Sprite, disc_texture, sprite_mesh};
use shaders::{Camera, Instance, Material, RenderError, Scene};
use typed_math::random::{InSphere, UnitDirections};
use typed_math::{Dir3, Mat4, Point3, Sphere, Vec3, World, degs, linear_rgba};

fn sprites_scene(camera: Camera, sprites: &[Sprite]) -> Result<Scene, RenderError> {
    let mesh_err = |e: shaders::MeshError| RenderError::Backend {
        backend: "scene",
        message: e.to_string(),
    };
    let texture = disc_texture(32).map_err(RenderError::Image)?;
    let mut scene = Scene::new(camera);
    scene.clear_color = linear_rgba(0.01, 0.01, 0.02, 1.0);
    scene.add(Instance {
        mesh: Arc::new(sprite_mesh(&camera, sprites).map_err(mesh_err)?),
        transform: Mat4::IDENTITY,
        material: Material::sprites(Arc::new(texture)),
    });
    Ok(scene)
}

/// `count` sprites uniformly distributed in a ball of radius 1.5, coloured
/// by where they are.
pub fn particle_ball(width: u32, height: u32, count: usize) -> Result<Scene, RenderError> {
    let camera = Camera::look_at(
        Point3::new(0.0, 0.8, 4.5),
        Point3::ORIGIN,
        degs(45.0),
        width,
        height,
    )?;
    let ball = InSphere(Sphere {
        center: Point3::<World>::ORIGIN,
        radius: 1.5,
    });
    let mut rng = StdRng::seed_from_u64(10_000);
    let sprites: Vec<Sprite> = (0..count)
        .map(|_| {
            let p: Point3<World> = ball.sample(&mut rng);
            let g = p.to_glam() / 3.0 + glam::Vec3::splat(0.5);
            Sprite {
                center: p,
                size: 0.06,
                color: linear_rgba(g.x, 0.3 + 0.5 * g.y, 1.0 - g.x, 0.8),
            }
        })
        .collect();
    sprites_scene(camera, &sprites)
}

/// A fountain: particles leave the origin upwards in a cone at 40 per
/// second, fall under gravity and fade over 2.5 s; simulated in steps of
/// 1/60 s up to `time`.
pub fn fountain(width: u32, height: u32, time: f32) -> Result<Scene, RenderError> {
    let camera = Camera::look_at(
        Point3::new(0.0, 1.5, 6.0),
        Point3::new(0.0, 1.2, 0.0),
        degs(45.0),
        width,
        height,
    )?;
    let mut system = ParticleSystem::new(2_000, 400.0, Vec3::new(0.0, -9.81, 0.0));
    let mut rng = StdRng::seed_from_u64(42);
    let mut emit = || {
        let d: Dir3<World> = UnitDirections.sample(&mut rng);
        let spread = d.to_vec() * 0.8;
        Particle {
            position: Point3::ORIGIN,
            velocity: Vec3::new(spread.to_glam().x, 6.0, spread.to_glam().z),
            age: 0.0,
            lifetime: 2.5,
            color: linear_rgba(0.3, 0.6, 1.0, 0.9),
            size: 0.08,
        }
    };
    let steps = (time.max(0.0) * 60.0).min(60.0 * 60.0) as usize;
    for _ in 0..steps {
        system.update(1.0 / 60.0, &mut emit);
    }
    sprites_scene(camera, &system.sprites())
}
