//! Sprites and particles: camera-facing textured quads sized in world
//! units, and a particle system typed in world space that produces them.
//!
//! The quads are built on the host, facing the camera and sorted back to
//! front, into one [`Mesh`] drawn with [`Material::sprites`] (unlit,
//! texture × colour, blended "over", depth tested but not written), so both
//! backends draw them with the ordinary pipeline.
//!
//! ```
//! use std::sync::Arc;
//! use shaders::sprites::{disc_texture, sprite_mesh, Sprite};
//! use shaders::{Camera, Instance, Material, Scene};
//! use typed_math::{degs, linear_rgba, Mat4, Point3};
//!
//! let camera = Camera::look_at(Point3::new(0.0, 0.0, 5.0), Point3::ORIGIN, degs(45.0), 64, 48)?;
//! let sprites: Vec<Sprite> = (0..10)
//!     .map(|i| Sprite { center: Point3::new(i as f32 * 0.2 - 1.0, 0.0, 0.0), size: 0.3, color: linear_rgba(1.0, 0.5, 0.2, 1.0) })
//!     .collect();
//! let mut scene = Scene::new(camera);
//! scene.add(Instance {
//!     mesh: Arc::new(sprite_mesh(&camera, &sprites)?),
//!     transform: Mat4::IDENTITY,
//!     material: Material::sprites(Arc::new(disc_texture(32)?)),
//! });
//! assert!(scene.validate().is_ok());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use std::sync::Arc;

use typed_math::{Color, LinearRgba, Point2, Point3, Srgba8, Vec3, View, World};

use crate::error::{ImageError, MeshError};
use crate::image::Image;
use crate::mesh::Mesh;
use crate::scene::{Blend, Camera, Material};
use crate::texture::{AddressMode, FilterMode, Texture};

/// One camera-facing square.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sprite {
    /// Centre in world space.
    pub center: Point3<World>,
    /// Side length in world units.
    pub size: f32,
    /// Colour (linear, straight alpha), multiplied with the texture.
    pub color: Color<LinearRgba>,
}

/// The quads of `sprites` facing `camera`, sorted back to front (farthest
/// from the eye first) so that "over" blending composes them correctly.
///
/// The mesh is in world space: draw it with an identity transform. Sprites
/// with a non-finite centre, size or colour, or a size ≤ 0, are skipped (no
/// sprite left gives an empty mesh, which backends skip).
pub fn sprite_mesh(camera: &Camera, sprites: &[Sprite]) -> Result<Mesh, MeshError> {
    let to_world = camera.view.try_inverse().ok_or_else(|| {
        MeshError::InvalidParameter(
            "the camera's view transform is singular: sprites cannot face it".into(),
        )
    })?;
    let right = to_world * Vec3::<View>::X;
    let up = to_world * Vec3::<View>::Y;
    let eye = camera.position;
    let mut order: Vec<(f32, &Sprite)> = sprites
        .iter()
        .filter(|s| {
            s.center.is_finite() && s.size.is_finite() && s.size > 0.0 && s.color.is_finite()
        })
        .map(|s| (s.center.distance_squared(eye), s))
        .collect();
    order.sort_by(|a, b| b.0.total_cmp(&a.0));

    let n = order.len();
    let mut positions = Vec::with_capacity(4 * n);
    let mut uvs = Vec::with_capacity(4 * n);
    let mut colors = Vec::with_capacity(4 * n);
    let mut triangles = Vec::with_capacity(2 * n);
    for (i, (_, s)) in order.iter().enumerate() {
        let (r, u) = (right * (0.5 * s.size), up * (0.5 * s.size));
        // Counter-clockwise seen from the camera: bottom-left, bottom-right,
        // top-right, top-left; texel (0, 0) at the top-left corner.
        let corners = [
            (s.center - r - u, Point2::new(0.0, 1.0)),
            (s.center + r - u, Point2::new(1.0, 1.0)),
            (s.center + r + u, Point2::new(1.0, 0.0)),
            (s.center - r + u, Point2::new(0.0, 0.0)),
        ];
        for (p, uv) in corners {
            // World space stored as the mesh's model space: the instance
            // transform is the identity.
            positions.push(p.retag());
            uvs.push(uv);
            colors.push(s.color);
        }
        let b = 4 * i as u32;
        triangles.push([b, b + 1, b + 2]);
        triangles.push([b, b + 2, b + 3]);
    }
    let normals = vec![typed_math::Normal3::new(0.0, 0.0, 1.0); 4 * n];
    Mesh::new(positions, triangles)?
        .with_normals(normals)?
        .with_uvs(uvs)?
        .with_colors(colors)
}

/// A round, soft-edged white sprite image (`size × size`): alpha 1 inside,
/// falling smoothly to 0 at the edge.
pub fn disc_texture(size: u32) -> Result<Texture, ImageError> {
    let half = size as f32 / 2.0;
    let pixels = (0..size * size)
        .map(|i| {
            let (x, y) = (
                (i % size) as f32 + 0.5 - half,
                (i / size) as f32 + 0.5 - half,
            );
            let r = (x * x + y * y).sqrt() / half;
            let t = ((1.0 - r) / 0.35).clamp(0.0, 1.0);
            let a = t * t * (3.0 - 2.0 * t);
            Color::<LinearRgba>::new(1.0, 1.0, 1.0, a).to_srgb8()
        })
        .collect::<Vec<Color<Srgba8>>>();
    let image = Image::from_pixels(size, size, pixels)?;
    Texture::new(image, FilterMode::Bilinear, AddressMode::ClampToEdge)
}

impl Material {
    /// The material for a [`sprite_mesh`]: texture × colour, unlit, blended
    /// over what is behind (depth tested, not written).
    pub fn sprites(texture: Arc<Texture>) -> Self {
        Self::new(crate::Shading::Sprite, Color::<LinearRgba>::WHITE)
            .with_texture(texture)
            .with_blend(Blend::AlphaOver)
    }
}

/// One particle: where it is, how it moves, how long it has lived.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Particle {
    /// Position in world space.
    pub position: Point3<World>,
    /// Velocity in world units per second.
    pub velocity: Vec3<World>,
    /// Seconds since it was spawned.
    pub age: f32,
    /// Seconds it lives.
    pub lifetime: f32,
    /// Colour at birth; it fades out over the lifetime.
    pub color: Color<LinearRgba>,
    /// Sprite size in world units.
    pub size: f32,
}

/// A particle system in world space: particles spawned at a rate by an
/// emitter function, moved by semi-implicit Euler integration under a
/// constant acceleration, removed when their lifetime ends. At most
/// `capacity` particles live at once (the documented memory bound).
#[derive(Clone, Debug)]
pub struct ParticleSystem {
    particles: Vec<Particle>,
    capacity: usize,
    /// Acceleration applied to every particle (gravity, wind).
    pub acceleration: Vec3<World>,
    /// Particles spawned per second.
    pub spawn_rate: f32,
    spawn_debt: f32,
}

impl ParticleSystem {
    /// An empty system holding at most `capacity` particles.
    pub fn new(capacity: usize, spawn_rate: f32, acceleration: Vec3<World>) -> Self {
        Self {
            particles: Vec::new(),
            capacity,
            acceleration,
            spawn_rate: if spawn_rate.is_finite() {
                spawn_rate.max(0.0)
            } else {
                0.0
            },
            spawn_debt: 0.0,
        }
    }

    /// The living particles.
    pub fn particles(&self) -> &[Particle] {
        &self.particles
    }

    /// Adds `particle` if there is room; returns whether it was added.
    pub fn spawn(&mut self, particle: Particle) -> bool {
        let ok = self.particles.len() < self.capacity
            && particle.position.is_finite()
            && particle.velocity.is_finite()
            && particle.lifetime.is_finite()
            && particle.lifetime > 0.0;
        if ok {
            self.particles.push(particle);
        }
        ok
    }

    /// Advances the system by `dt` seconds: ages and moves every particle,
    /// drops the expired ones, then spawns `spawn_rate · dt` new ones from
    /// `emit` (fractions carry over to the next step). A non-finite or
    /// negative `dt` does nothing.
    pub fn update(&mut self, dt: f32, mut emit: impl FnMut() -> Particle) {
        if !dt.is_finite() || dt <= 0.0 {
            return;
        }
        let a = self.acceleration;
        for p in &mut self.particles {
            p.velocity += a * dt;
            p.position += p.velocity * dt;
            p.age += dt;
        }
        self.particles
            .retain(|p| p.age < p.lifetime && p.position.is_finite() && p.velocity.is_finite());
        self.spawn_debt += self.spawn_rate * dt;
        while self.spawn_debt >= 1.0 && self.particles.len() < self.capacity {
            self.spawn_debt -= 1.0;
            let p = emit();
            self.spawn(p);
        }
        // Room ran out: forget what could not be spawned.
        self.spawn_debt = self.spawn_debt.min(1.0);
    }

    /// The particles as sprites, fading out linearly over their lifetime.
    pub fn sprites(&self) -> Vec<Sprite> {
        self.particles
            .iter()
            .map(|p| {
                let fade = (1.0 - p.age / p.lifetime).clamp(0.0, 1.0);
                Sprite {
                    center: p.position,
                    size: p.size,
                    color: p.color.with_alpha(p.color.a() * fade),
                }
            })
            .collect()
    }
}
