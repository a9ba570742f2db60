//! A Whitted-style ray tracer written twice: once the obvious way with
//! typed-math, once as the same algorithm in plain glam. Spheres and a
//! checkered floor, a point light with hard shadows, mirror reflection and
//! glass refraction (with total internal reflection). Shared by
//! `tests/whitted.rs` (identical images) and `benches/whitted.rs` (cost).
//!
//! The glam twin performs exactly the arithmetic typed-math performs inside
//! (sphere and plane intersection, normalization, reflection and refraction
//! with their renormalization step), so the images are bit-identical and the
//! benchmark compares the cost of the types alone.

#![allow(dead_code)]

/// What a surface does with light.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Material {
    /// Lambertian, with this linear albedo.
    Diffuse([f32; 3]),
    /// A perfect mirror that reflects 90 %.
    Mirror,
    /// Clear glass of this index of refraction.
    Glass(f32),
}

/// The scene as plain numbers: `(center, radius, material)` per sphere.
pub const SPHERES: [([f32; 3], f32, Material); 4] = [
    ([-1.2, 0.6, -0.4], 0.6, Material::Diffuse([0.8, 0.2, 0.15])),
    ([0.1, 0.7, -1.3], 0.7, Material::Mirror),
    ([1.1, 0.5, 0.2], 0.5, Material::Glass(1.5)),
    ([0.0, 0.25, 0.9], 0.25, Material::Diffuse([0.2, 0.5, 0.9])),
];
/// The point light.
pub const LIGHT: [f32; 3] = [3.0, 5.0, 3.0];
/// The camera.
pub const EYE: [f32; 3] = [0.0, 1.3, 4.0];
/// Where the camera looks.
pub const TARGET: [f32; 3] = [0.0, 0.5, 0.0];
/// Reflection/refraction bounces after the primary ray.
pub const MAX_DEPTH: u32 = 5;
/// Offset of secondary-ray origins along the normal.
pub const EPS: f32 = 1e-3;

/// The typed renderer.
pub mod typed {
    use super::{EPS, MAX_DEPTH, Material};
    use typed_math::prelude::*;
    use typed_math::{Hit, srgb8_encode};

    type Rgb = Color<LinearRgb>;

    /// The scene in world space.
    pub struct Scene {
        spheres: Vec<(Sphere<World>, Material)>,
        floor: Plane<World>,
        light: Point3<World>,
        eye: Point3<World>,
        forward: Dir3<World>,
        right: Vec3<World>,
        up: Vec3<World>,
    }

    impl Scene {
        /// The scene of [`super::SPHERES`].
        pub fn new() -> Self {
            let p = |a: [f32; 3]| Point3::<World>::new(a[0], a[1], a[2]);
            let eye = p(super::EYE);
            let forward = (p(super::TARGET) - eye).normalize().unwrap();
            let right = forward
                .to_vec()
                .cross(Vec3::Y)
                .normalize()
                .unwrap()
                .to_vec();
            let up = right.cross(forward.to_vec());
            Self {
                spheres: super::SPHERES
                    .iter()
                    .map(|&(c, r, m)| (Sphere::new(p(c), r), m))
                    .collect(),
                floor: Plane::new(Dir3::Y, 0.0),
                light: p(super::LIGHT),
                eye,
                forward,
                right,
                up,
            }
        }

        /// The nearest hit and what was hit.
        fn nearest(&self, ray: &Ray<World>) -> Option<(Hit<World>, Material)> {
            let mut best = ray
                .intersect_plane(&self.floor)
                .map(|h| (h, Material::Diffuse([0.0; 3])));
            for (sphere, material) in &self.spheres {
                if let Some(h) = ray.intersect_sphere(sphere)
                    && best.is_none_or(|(b, _)| h.t < b.t)
                {
                    best = Some((h, *material));
                }
            }
            best
        }

        fn in_shadow(&self, p: Point3<World>, to_light: Dir3<World>, distance: f32) -> bool {
            let ray = Ray::new(p, to_light);
            self.nearest(&ray).is_some_and(|(h, _)| h.t < distance)
        }

        fn sky(dir: Dir3<World>) -> Rgb {
            let t = 0.5 * (dir.y() + 1.0);
            lerp(Color::WHITE, Rgb::new(0.5, 0.7, 1.0), t)
        }

        fn floor_albedo(p: Point3<World>) -> Rgb {
            let checker = (p.x().floor() + p.z().floor()) as i64 & 1;
            if checker == 0 {
                Rgb::splat(0.8)
            } else {
                Rgb::splat(0.3)
            }
        }

        /// The light arriving along `ray`.
        pub fn trace(&self, ray: Ray<World>, depth: u32) -> Rgb {
            let Some((hit, material)) = self.nearest(&ray) else {
                return Self::sky(ray.dir);
            };
            let n = if hit.is_front_face(&ray) {
                hit.normal
            } else {
                -hit.normal
            };
            match material {
                Material::Diffuse(albedo) => {
                    let albedo = if hit.normal == self.floor.normal && hit.point.y() == 0.0 {
                        Self::floor_albedo(hit.point)
                    } else {
                        Rgb::from_array(albedo)
                    };
                    let to_light = self.light - hit.point;
                    let distance = to_light.length();
                    let l = to_light.normalize_or(Dir3::Y);
                    let origin = hit.point + EPS * n;
                    let lit = if self.in_shadow(origin, l, distance) {
                        0.0
                    } else {
                        n.dot(l).max(0.0)
                    };
                    albedo * (0.1 + 0.9 * lit)
                }
                Material::Mirror if depth < MAX_DEPTH => {
                    let r = ray.dir.reflect(n);
                    self.trace(Ray::new(hit.point + EPS * n, r), depth + 1) * 0.9
                }
                Material::Glass(ior) if depth < MAX_DEPTH => {
                    let eta = if hit.is_front_face(&ray) {
                        1.0 / ior
                    } else {
                        ior
                    };
                    match ray.dir.refract(n, eta) {
                        Some(t) => self.trace(Ray::new(hit.point - EPS * n, t), depth + 1),
                        None => {
                            let r = ray.dir.reflect(n);
                            self.trace(Ray::new(hit.point + EPS * n, r), depth + 1)
                        }
                    }
                }
                Material::Mirror | Material::Glass(_) => Rgb::BLACK,
            }
        }

        /// Renders `width × height` sRGB8 pixels, row-major from the top.
        pub fn render(&self, width: u32, height: u32) -> Vec<[u8; 3]> {
            let aspect = width as f32 / height as f32;
            let mut out = Vec::with_capacity((width * height) as usize);
            for y in 0..height {
                for x in 0..width {
                    let u = ((x as f32 + 0.5) / width as f32 * 2.0 - 1.0) * aspect;
                    let v = 1.0 - (y as f32 + 0.5) / height as f32 * 2.0;
                    let dir = (self.forward.to_vec() + u * self.right + v * self.up)
                        .normalize_or(self.forward);
                    let c = self.trace(Ray::new(self.eye, dir), 0);
                    out.push(c.to_array().map(srgb8_encode));
                }
            }
            out
        }
    }
}

/// The same algorithm in plain glam.
pub mod glam_twin {
    use super::{EPS, MAX_DEPTH, Material};
    use glam::Vec3;
    use typed_math::srgb8_encode;

    #[derive(Clone, Copy)]
    struct Hit {
        t: f32,
        point: Vec3,
        normal: Vec3,
    }

    /// The scene in world space.
    pub struct Scene {
        spheres: Vec<(Vec3, f32, Material)>,
        light: Vec3,
        eye: Vec3,
        forward: Vec3,
        right: Vec3,
        up: Vec3,
    }

    fn normalize(v: Vec3) -> Option<Vec3> {
        let len2 = v.length_squared();
        (f32::MIN_POSITIVE..f32::INFINITY)
            .contains(&len2)
            .then(|| v * (1.0 / len2.sqrt()))
    }
    fn renormalized(v: Vec3) -> Vec3 {
        v * (1.5 - 0.5 * v.length_squared())
    }
    fn reflect(d: Vec3, n: Vec3) -> Vec3 {
        renormalized(d - 2.0 * d.dot(n) * n)
    }
    fn refract(i: Vec3, n: Vec3, eta: f32) -> Option<Vec3> {
        if !(eta > 0.0 && eta < f32::INFINITY) {
            return None;
        }
        let cos_i = n.dot(i);
        let k = 1.0 - eta * eta * (1.0 - cos_i * cos_i);
        let transmits = k >= 0.0;
        if !transmits {
            return None;
        }
        Some(renormalized(eta * i - (eta * cos_i + k.sqrt()) * n))
    }
    fn hit_distance(t: f32) -> bool {
        (0.0..f32::INFINITY).contains(&t)
    }

    fn intersect_sphere(origin: Vec3, dir: Vec3, center: Vec3, r: f32) -> Option<Hit> {
        if !(r > 0.0 && r < f32::INFINITY) {
            return None;
        }
        let oc = origin - center;
        let b = oc.dot(dir);
        let closest = oc - dir * b;
        let disc = r * r - closest.length_squared();
        if disc.is_nan() || disc < 0.0 {
            return None;
        }
        let h = disc.sqrt();
        let q = if b > 0.0 { -b - h } else { -b + h };
        let c = oc.length_squared() - r * r;
        let (t0, t1) = if q == 0.0 { (0.0, 0.0) } else { (c / q, q) };
        let (near, far) = if t0 <= t1 { (t0, t1) } else { (t1, t0) };
        let t = if near >= 0.0 { near } else { far };
        if !hit_distance(t) {
            return None;
        }
        let point = origin + dir * t;
        let normal = normalize(point - center)?;
        Some(Hit { t, point, normal })
    }

    fn intersect_floor(origin: Vec3, dir: Vec3) -> Option<Hit> {
        let n = Vec3::Y;
        let denom = n.dot(dir);
        if denom == 0.0 || !origin.is_finite() {
            return None;
        }
        let t = -(origin.dot(n) - 0.0) / denom;
        if !hit_distance(t) {
            return None;
        }
        Some(Hit {
            t,
            point: origin + dir * t,
            normal: n,
        })
    }

    impl Scene {
        /// The scene of [`super::SPHERES`].
        pub fn new() -> Self {
            let eye = Vec3::from(super::EYE);
            let forward = normalize(Vec3::from(super::TARGET) - eye).unwrap();
            let right = normalize(forward.cross(Vec3::Y)).unwrap();
            let up = right.cross(forward);
            Self {
                spheres: super::SPHERES
                    .iter()
                    .map(|&(c, r, m)| (Vec3::from(c), r, m))
                    .collect(),
                light: Vec3::from(super::LIGHT),
                eye,
                forward,
                right,
                up,
            }
        }

        fn nearest(&self, origin: Vec3, dir: Vec3) -> Option<(Hit, Material)> {
            let mut best = intersect_floor(origin, dir).map(|h| (h, Material::Diffuse([0.0; 3])));
            for &(center, r, material) in &self.spheres {
                if let Some(h) = intersect_sphere(origin, dir, center, r)
                    && best.is_none_or(|(b, _)| h.t < b.t)
                {
                    best = Some((h, material));
                }
            }
            best
        }

        fn sky(dir: Vec3) -> Vec3 {
            let t = 0.5 * (dir.y + 1.0);
            Vec3::ONE + (Vec3::new(0.5, 0.7, 1.0) - Vec3::ONE) * t
        }

        fn floor_albedo(p: Vec3) -> Vec3 {
            let checker = (p.x.floor() + p.z.floor()) as i64 & 1;
            if checker == 0 {
                Vec3::splat(0.8)
            } else {
                Vec3::splat(0.3)
            }
        }

        /// The light arriving along the ray.
        pub fn trace(&self, origin: Vec3, dir: Vec3, depth: u32) -> Vec3 {
            let Some((hit, material)) = self.nearest(origin, dir) else {
                return Self::sky(dir);
            };
            let front = hit.normal.dot(dir) < 0.0;
            let n = if front { hit.normal } else { -hit.normal };
            match material {
                Material::Diffuse(albedo) => {
                    let albedo = if hit.normal == Vec3::Y && hit.point.y == 0.0 {
                        Self::floor_albedo(hit.point)
                    } else {
                        Vec3::from(albedo)
                    };
                    let to_light = self.light - hit.point;
                    let distance = to_light.length();
                    let l = normalize(to_light).unwrap_or(Vec3::Y);
                    let o = hit.point + EPS * n;
                    let shadow = self.nearest(o, l).is_some_and(|(h, _)| h.t < distance);
                    let lit = if shadow { 0.0 } else { n.dot(l).max(0.0) };
                    albedo * (0.1 + 0.9 * lit)
                }
                Material::Mirror if depth < MAX_DEPTH => {
                    let r = reflect(dir, n);
                    self.trace(hit.point + EPS * n, r, depth + 1) * 0.9
                }
                Material::Glass(ior) if depth < MAX_DEPTH => {
                    let eta = if front { 1.0 / ior } else { ior };
                    match refract(dir, n, eta) {
                        Some(t) => self.trace(hit.point - EPS * n, t, depth + 1),
                        None => self.trace(hit.point + EPS * n, reflect(dir, n), depth + 1),
                    }
                }
                Material::Mirror | Material::Glass(_) => Vec3::ZERO,
            }
        }

        /// Renders `width × height` sRGB8 pixels, row-major from the top.
        pub fn render(&self, width: u32, height: u32) -> Vec<[u8; 3]> {
            let aspect = width as f32 / height as f32;
            let mut out = Vec::with_capacity((width * height) as usize);
            for y in 0..height {
                for x in 0..width {
                    let u = ((x as f32 + 0.5) / width as f32 * 2.0 - 1.0) * aspect;
                    let v = 1.0 - (y as f32 + 0.5) / height as f32 * 2.0;
                    let dir = normalize(self.forward + u * self.right + v * self.up)
                        .unwrap_or(self.forward);
                    let c = self.trace(self.eye, dir, 0);
                    out.push(c.to_array().map(srgb8_encode));
                }
            }
            out
        }
    }
}
