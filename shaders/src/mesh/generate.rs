//! Procedural meshes: cube, spheres, torus, cylinder, cone, plane and
//! surfaces of revolution.
//!
//! Every generator returns a valid [`Mesh`] centred on the model-space
//! origin, with triangles counter-clockwise seen from outside, analytic unit
//! normals pointing outward, and texture coordinates in [`Uv`] (the texture
//! image's top-left at (0, 0)) laid out so that a texture seen from outside
//! is not mirrored. Parameters that describe no surface (zero, negative or
//! non-finite sizes, too few segments, more vertices than `u32` indices can
//! address) give [`MeshError::InvalidParameter`].
//!
//! Surfaces of revolution share one parametrisation about the +y axis: the
//! point at radius `r`, height `y` and angle θ is `(r sin θ, y, r cos θ)`,
//! so θ = 0 faces +z and θ grows towards +x; `u = θ / 360°` (the seam, at
//! θ = 0, has its vertices duplicated so that `u` runs from 0 to 1).

use std::collections::HashMap;
use std::f32::consts::PI;

use typed_math::{Model, Normal3, Point2, Point3, Vec3, turns};

use crate::Uv;
use crate::error::MeshError;
use crate::mesh::Mesh;

typed_math::frame! {
    /// The half-plane in which a [`lathe`] profile is drawn: `x` is the
    /// distance from the +y axis (never negative), `y` the height along it.
    pub struct Profile;
}

/// Vertex and triangle buffers that a generator fills.
#[derive(Default)]
struct Builder {
    positions: Vec<Point3<Model>>,
    normals: Vec<Normal3<Model>>,
    uvs: Vec<Point2<Uv>>,
    triangles: Vec<[u32; 3]>,
}

impl Builder {
    fn with_capacity(vertices: usize, triangles: usize) -> Self {
        Self {
            positions: Vec::with_capacity(vertices),
            normals: Vec::with_capacity(vertices),
            uvs: Vec::with_capacity(vertices),
            triangles: Vec::with_capacity(triangles),
        }
    }

    fn vertex(&mut self, position: Point3<Model>, normal: Normal3<Model>, uv: Point2<Uv>) -> u32 {
        let index = self.positions.len() as u32;
        self.positions.push(position);
        self.normals.push(normal);
        self.uvs.push(uv);
        index
    }

    fn finish(self) -> Result<Mesh, MeshError> {
        if self.triangles.is_empty() {
            return Err(invalid("the parameters describe no triangle"));
        }
        let mesh = Mesh::new(self.positions, self.triangles).map_err(|e| match e {
            MeshError::NonFinitePosition { .. } => {
                invalid("the sizes are too large: a vertex position overflows f32")
            }
            other => other,
        })?;
        mesh.with_normals(self.normals)?.with_uvs(self.uvs)
    }
}

fn invalid(message: impl Into<String>) -> MeshError {
    MeshError::InvalidParameter(message.into())
}

/// Checks that a size is finite and strictly positive.
fn check_size(name: &str, value: f32) -> Result<(), MeshError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(invalid(format!(
            "{name} must be finite and greater than 0, got {value}"
        )))
    }
}

/// Checks a segment count against its minimum.
fn check_segments(name: &str, value: u32, min: u32) -> Result<(), MeshError> {
    if value >= min {
        Ok(())
    } else {
        Err(invalid(format!(
            "{name} must be at least {min}, got {value}"
        )))
    }
}

/// Checks that `vertices` (computed in u64 so it cannot overflow) fits in
/// `u32` indices, and returns it as a `usize` for allocation.
fn check_vertex_count(vertices: u64) -> Result<usize, MeshError> {
    if vertices <= u64::from(u32::MAX) {
        Ok(vertices as usize)
    } else {
        Err(invalid(format!(
            "the mesh would have {vertices} vertices, more than 32-bit indices can address"
        )))
    }
}

/// The unit radial direction `(sin θ, cos θ)` at angle `turn` (in turns)
/// about +y. Angle 0 is exact, so the seam copies coincide bit for bit.
fn radial(turn: f32) -> (f32, f32) {
    turns(turn).sin_cos()
}

/// One ring of a surface of revolution: a profile point with its outward
/// profile normal and its texture `v`.
#[derive(Clone, Copy)]
struct Ring {
    r: f32,
    y: f32,
    nr: f32,
    ny: f32,
    v: f32,
}

/// Revolves `rings` (ordered so that the outside is on the right of the
/// direction of travel, radius drawn rightwards and y upwards) about +y.
///
/// A ring on the axis (`r == 0`) becomes `segments` pole vertices at the
/// middle of each sector, each on one triangle; any other ring becomes
/// `segments + 1` vertices, the last duplicating the first with `u = 1`.
/// Strips between coincident rings, or between two rings on the axis, are
/// skipped (a repeated profile point makes a crease).
fn revolve(b: &mut Builder, rings: &[Ring], segments: u32) {
    let mut starts = Vec::with_capacity(rings.len());
    for ring in rings {
        starts.push(b.positions.len() as u32);
        let pole = ring.r == 0.0;
        let count = if pole { segments } else { segments + 1 };
        for j in 0..count {
            let u = if pole {
                (j as f32 + 0.5) / segments as f32
            } else {
                j as f32 / segments as f32
            };
            // The seam column reuses angle 0 exactly.
            let turn = if j == segments { 0.0 } else { u };
            let (s, c) = radial(turn);
            b.vertex(
                Point3::new(ring.r * s, ring.y, ring.r * c),
                Normal3::new(ring.nr * s, ring.ny, ring.nr * c),
                Point2::new(u, ring.v),
            );
        }
    }
    for i in 0..rings.len().saturating_sub(1) {
        let (lo, hi) = (rings[i], rings[i + 1]);
        let (lo_pole, hi_pole) = (lo.r == 0.0, hi.r == 0.0);
        if (lo.r == hi.r && lo.y == hi.y) || (lo_pole && hi_pole) {
            continue;
        }
        let (a, c) = (starts[i], starts[i + 1]);
        for j in 0..segments {
            if lo_pole {
                b.triangles.push([a + j, c + j + 1, c + j]);
            } else if hi_pole {
                b.triangles.push([a + j, a + j + 1, c + j]);
            } else {
                b.triangles.push([a + j, a + j + 1, c + j + 1]);
                b.triangles.push([a + j, c + j + 1, c + j]);
            }
        }
    }
}

/// A flat disc cap at height `y` facing +y (`up`) or −y, as a centre vertex
/// and a ring of `segments` vertices, with planar texture coordinates: the
/// disc fills the unit square as seen from outside with +x to the right
/// (−z at the top of the image for the top cap, +z for the bottom one).
fn cap(b: &mut Builder, y: f32, radius: f32, up: bool, segments: u32) {
    let (ny, flip) = if up { (1.0, 1.0) } else { (-1.0, -1.0) };
    let normal = Normal3::new(0.0, ny, 0.0);
    let centre = b.vertex(Point3::new(0.0, y, 0.0), normal, Point2::new(0.5, 0.5));
    for j in 0..segments {
        let (s, c) = radial(j as f32 / segments as f32);
        b.vertex(
            Point3::new(radius * s, y, radius * c),
            normal,
            Point2::new(0.5 + 0.5 * s, 0.5 + 0.5 * c * flip),
        );
    }
    for j in 0..segments {
        let p = centre + 1 + j;
        let q = centre + 1 + (j + 1) % segments;
        b.triangles
            .push(if up { [centre, p, q] } else { [centre, q, p] });
    }
}

/// An axis-aligned cube of side `size` centred on the origin: 24 vertices
/// (four per face, so edges stay sharp) and 12 triangles, each face with
/// its flat outward normal and texture coordinates covering 0..1 as seen
/// from outside (+y up in the image for the side faces; −z up for the top
/// face, +z up for the bottom one).
///
/// ```
/// use shaders::generate;
/// let cube = generate::cube(2.0).unwrap();
/// assert_eq!(cube.vertex_count(), 24);
/// assert_eq!(cube.triangles().len(), 12);
/// assert!(cube.positions().iter().all(|p| p.x().abs() == 1.0 && p.y().abs() == 1.0));
/// assert!(generate::cube(0.0).is_err());
/// ```
pub fn cube(size: f32) -> Result<Mesh, MeshError> {
    check_size("size", size)?;
    let h = size * 0.5;
    // (outward normal, image up); image right = up × normal.
    let faces: [(Vec3<Model>, Vec3<Model>); 6] = [
        (Vec3::X, Vec3::Y),
        (-Vec3::X, Vec3::Y),
        (Vec3::Y, -Vec3::Z),
        (-Vec3::Y, Vec3::Z),
        (Vec3::Z, Vec3::Y),
        (-Vec3::Z, Vec3::Y),
    ];
    let mut b = Builder::with_capacity(24, 12);
    for (n, up) in faces {
        let right = up.cross(n);
        let base = b.positions.len() as u32;
        // Top-left, top-right, bottom-right, bottom-left of the face image.
        for (u, v) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
            let offset = (n + right * (2.0 * u - 1.0) + up * (1.0 - 2.0 * v)) * h;
            b.vertex(Point3::ORIGIN + offset, n.to_normal(), Point2::new(u, v));
        }
        b.triangles.push([base, base + 3, base + 2]);
        b.triangles.push([base, base + 2, base + 1]);
    }
    b.finish()
}

/// The classic latitude–longitude sphere of the given `radius`: `sectors`
/// meridian slices (at least 3) and `stacks` latitude bands (at least 2).
///
/// Each pole is `sectors` vertices, one per sector at its middle longitude,
/// each on a single triangle, so the poles add no degenerate triangles:
/// there are `2 · sectors · (stacks − 1)` triangles and
/// `(stacks − 1) · (sectors + 1) + 2 · sectors` vertices (the seam column is
/// duplicated so that `u` runs from 0 to 1; `v` runs from 0 at the north
/// pole, +y, to 1 at the south pole). Normals are the exact radial
/// directions.
///
/// ```
/// use shaders::generate;
/// let sphere = generate::uv_sphere(1.0, 32, 16).unwrap();
/// assert_eq!(sphere.triangles().len(), 2 * 32 * 15);
/// assert!(sphere.positions().iter().all(|p| (p.to_vec().length() - 1.0).abs() < 1e-6));
/// assert!(generate::uv_sphere(1.0, 2, 16).is_err());
/// ```
pub fn uv_sphere(radius: f32, sectors: u32, stacks: u32) -> Result<Mesh, MeshError> {
    check_size("radius", radius)?;
    check_segments("sectors", sectors, 3)?;
    check_segments("stacks", stacks, 2)?;
    let vertices = check_vertex_count(
        (u64::from(stacks) - 1) * (u64::from(sectors) + 1) + 2 * u64::from(sectors),
    )?;
    let rings: Vec<Ring> = (0..=stacks)
        .map(|k| {
            // Latitude from −90° (south pole) to +90°.
            let t = k as f32 / stacks as f32;
            let (sin, cos) = if k == 0 {
                (-1.0, 0.0)
            } else if k == stacks {
                (1.0, 0.0)
            } else {
                turns(0.5 * t - 0.25).sin_cos()
            };
            Ring {
                r: radius * cos,
                y: radius * sin,
                nr: cos,
                ny: sin,
                v: 1.0 - t,
            }
        })
        .collect();
    let mut b = Builder::with_capacity(vertices, 2 * sectors as usize * (stacks as usize - 1));
    revolve(&mut b, &rings, sectors);
    b.finish()
}

/// A geodesic sphere: an icosahedron (with vertices at both poles) whose
/// triangles are each split into four `subdivisions` times, new vertices
/// being edge midpoints pushed onto the sphere. Edges are split once and
/// their midpoint shared through a cache, so the mesh has
/// `10 · 4ⁿ + 2` distinct positions and `20 · 4ⁿ` triangles.
///
/// Texture coordinates are spherical, as for [`uv_sphere`]. To keep them
/// continuous, vertices are shared except on triangles that cross the `u`
/// seam (at +z), which use copies of their vertices with `u` shifted by 1,
/// and at the two poles, which get one copy per triangle with the mean `u`
/// of its other two vertices. At most 14 subdivisions fit 32-bit indices.
///
/// ```
/// use shaders::generate;
/// let ico = generate::icosphere(2.0, 2).unwrap();
/// assert_eq!(ico.triangles().len(), 20 * 16);
/// assert!(ico.positions().iter().all(|p| (p.to_vec().length() - 2.0).abs() < 1e-5));
/// assert!(generate::icosphere(-1.0, 2).is_err());
/// ```
pub fn icosphere(radius: f32, subdivisions: u32) -> Result<Mesh, MeshError> {
    check_size("radius", radius)?;
    if subdivisions > 14 {
        return Err(invalid(format!(
            "subdivisions must be at most 14 (32-bit indices), got {subdivisions}"
        )));
    }
    // Unit icosahedron with poles on the y axis: two rings of five at
    // latitude ±atan(1/2), offset by half a step, and no vertex on the seam.
    let ring_y = 1.0 / 5f32.sqrt();
    let ring_r = 2.0 * ring_y;
    let mut dirs: Vec<glam::Vec3> = vec![glam::Vec3::Y, glam::Vec3::NEG_Y];
    for (y, offset) in [(ring_y, 0.05), (-ring_y, 0.15)] {
        for k in 0..5 {
            let (s, c) = radial(offset + k as f32 / 5.0);
            dirs.push(glam::Vec3::new(ring_r * s, y, ring_r * c));
        }
    }
    let upper = |k: u32| 2 + k % 5;
    let lower = |k: u32| 7 + k % 5;
    let mut faces: Vec<[u32; 3]> = Vec::with_capacity(20 << (2 * subdivisions));
    for k in 0..5 {
        faces.push([0, upper(k), upper(k + 1)]);
        faces.push([upper(k), lower(k), upper(k + 1)]);
        faces.push([lower(k), lower(k + 1), upper(k + 1)]);
        faces.push([1, lower(k + 1), lower(k)]);
    }
    for _ in 0..subdivisions {
        let mut cache: HashMap<(u32, u32), u32> = HashMap::with_capacity(faces.len() * 3 / 2);
        let mut midpoint = |a: u32, b: u32, dirs: &mut Vec<glam::Vec3>| {
            *cache.entry((a.min(b), a.max(b))).or_insert_with(|| {
                dirs.push((dirs[a as usize] + dirs[b as usize]).normalize());
                dirs.len() as u32 - 1
            })
        };
        let mut next = Vec::with_capacity(faces.len() * 4);
        for [a, b, c] in faces {
            let ab = midpoint(a, b, &mut dirs);
            let bc = midpoint(b, c, &mut dirs);
            let ca = midpoint(c, a, &mut dirs);
            next.extend([[a, ab, ca], [ab, b, bc], [ca, bc, c], [ab, bc, ca]]);
        }
        faces = next;
    }

    let uv_of = |d: glam::Vec3| {
        let u = d.x.atan2(d.z) / (2.0 * PI);
        let u = if u < 0.0 { u + 1.0 } else { u };
        (u, d.y.clamp(-1.0, 1.0).acos() / PI)
    };
    let mut b = Builder::with_capacity(dirs.len() + dirs.len() / 8, faces.len());
    for &d in &dirs {
        let (u, v) = uv_of(d);
        b.vertex(
            Point3::from_glam(d * radius),
            Normal3::from_glam(d),
            Point2::new(u, v),
        );
    }
    let mut shifted: HashMap<u32, u32> = HashMap::new();
    for face in faces {
        let is_pole = |i: u32| i < 2;
        let us = face.map(|i| b.uvs[i as usize].x());
        let (lo, hi) = face
            .iter()
            .zip(us)
            .filter(|(i, _)| !is_pole(**i))
            .fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), (_, u)| {
                (lo.min(u), hi.max(u))
            });
        let mut tri = face;
        if hi - lo > 0.5 {
            // The triangle straddles the seam: use copies of its small-u
            // vertices with u + 1.
            for slot in &mut tri {
                let k = *slot as usize;
                if is_pole(*slot) || b.uvs[k].x() >= 0.5 {
                    continue;
                }
                *slot = match shifted.get(slot) {
                    Some(&copy) => copy,
                    None => {
                        let uv = Point2::new(b.uvs[k].x() + 1.0, b.uvs[k].y());
                        let copy = b.vertex(b.positions[k], b.normals[k], uv);
                        shifted.insert(*slot, copy);
                        copy
                    }
                };
            }
        }
        if let Some(p) = tri.iter().position(|&i| is_pole(i)) {
            // A pole takes the mean u of the triangle's other two vertices.
            let others: f32 = tri
                .iter()
                .filter(|&&i| !is_pole(i))
                .map(|&i| b.uvs[i as usize].x())
                .sum();
            let k = tri[p] as usize;
            let uv = Point2::new(others / 2.0, b.uvs[k].y());
            tri[p] = b.vertex(b.positions[k], b.normals[k], uv);
        }
        b.triangles.push(tri);
    }
    // The original pole vertices are now on no triangle: drop them.
    let Builder {
        positions,
        normals,
        uvs,
        triangles,
    } = b;
    let b = Builder {
        positions: positions[2..].to_vec(),
        normals: normals[2..].to_vec(),
        uvs: uvs[2..].to_vec(),
        triangles: triangles.into_iter().map(|t| t.map(|i| i - 2)).collect(),
    };
    b.finish()
}

/// A ring torus about the +y axis: the tube of radius `minor_radius` swept
/// along a circle of radius `major_radius` in the xz-plane, with
/// `major_segments` steps around the axis and `minor_segments` around the
/// tube (both at least 3, `0 < minor_radius < major_radius`).
///
/// `(major_segments + 1) · (minor_segments + 1)` vertices (both seams
/// duplicated), `2 · major_segments · minor_segments` triangles. `u` runs
/// around the axis, `v` around the tube, from 1 to 0 starting on the outer
/// equator and going up over the top.
///
/// ```
/// use shaders::generate;
/// let torus = generate::torus(1.0, 0.25, 24, 12).unwrap();
/// assert_eq!(torus.triangles().len(), 2 * 24 * 12);
/// assert!(generate::torus(1.0, 1.5, 24, 12).is_err());
/// ```
pub fn torus(
    major_radius: f32,
    minor_radius: f32,
    major_segments: u32,
    minor_segments: u32,
) -> Result<Mesh, MeshError> {
    check_size("major_radius", major_radius)?;
    check_size("minor_radius", minor_radius)?;
    if minor_radius >= major_radius {
        return Err(invalid(format!(
            "minor_radius ({minor_radius}) must be smaller than major_radius ({major_radius})"
        )));
    }
    check_segments("major_segments", major_segments, 3)?;
    check_segments("minor_segments", minor_segments, 3)?;
    let vertices =
        check_vertex_count((u64::from(major_segments) + 1) * (u64::from(minor_segments) + 1))?;
    let rings: Vec<Ring> = (0..=minor_segments)
        .map(|k| {
            let t = k as f32 / minor_segments as f32;
            let (sin, cos) = if k == minor_segments {
                (0.0, 1.0)
            } else {
                turns(t).sin_cos()
            };
            Ring {
                r: major_radius + minor_radius * cos,
                y: minor_radius * sin,
                nr: cos,
                ny: sin,
                v: 1.0 - t,
            }
        })
        .collect();
    let mut b = Builder::with_capacity(
        vertices,
        2 * major_segments as usize * minor_segments as usize,
    );
    revolve(&mut b, &rings, major_segments);
    b.finish()
}

/// A closed cylinder about the +y axis, from `y = −height/2` to
/// `y = +height/2`, with `segments` sides (at least 3).
///
/// The side has `2 · (segments + 1)` vertices with radial normals (`u`
/// around, `v` from 0 at the top to 1 at the bottom); each cap has a centre
/// and `segments` rim vertices of its own with the flat cap normal and
/// planar texture coordinates (the disc fills the unit square, seen from
/// outside with +x to the right). `4 · segments` triangles in all.
///
/// ```
/// use shaders::generate;
/// let cylinder = generate::cylinder(0.5, 2.0, 16).unwrap();
/// assert_eq!(cylinder.triangles().len(), 4 * 16);
/// assert!(generate::cylinder(0.5, f32::NAN, 16).is_err());
/// ```
pub fn cylinder(radius: f32, height: f32, segments: u32) -> Result<Mesh, MeshError> {
    check_size("radius", radius)?;
    check_size("height", height)?;
    check_segments("segments", segments, 3)?;
    let vertices = check_vertex_count(4 * u64::from(segments) + 4)?;
    let h = height * 0.5;
    let mut b = Builder::with_capacity(vertices, 4 * segments as usize);
    let side = [
        Ring {
            r: radius,
            y: -h,
            nr: 1.0,
            ny: 0.0,
            v: 1.0,
        },
        Ring {
            r: radius,
            y: h,
            nr: 1.0,
            ny: 0.0,
            v: 0.0,
        },
    ];
    revolve(&mut b, &side, segments);
    cap(&mut b, h, radius, true, segments);
    cap(&mut b, -h, radius, false, segments);
    b.finish()
}

/// A closed cone about the +y axis: base disc of `radius` at
/// `y = −height/2`, apex at `y = +height/2`, `segments` sides (at least 3).
///
/// The slanted side has analytic normals (perpendicular to the slant);
/// the apex is `segments` vertices, one per side at its middle angle, so
/// every side triangle is shaded symmetrically. The base has a centre and
/// `segments` rim vertices of its own with the flat normal −y and planar
/// texture coordinates. `3 · segments + 2` vertices, `2 · segments`
/// triangles.
///
/// ```
/// use shaders::generate;
/// let cone = generate::cone(1.0, 2.0, 32).unwrap();
/// assert_eq!(cone.triangles().len(), 2 * 32);
/// assert!(generate::cone(1.0, 2.0, 2).is_err());
/// ```
pub fn cone(radius: f32, height: f32, segments: u32) -> Result<Mesh, MeshError> {
    check_size("radius", radius)?;
    check_size("height", height)?;
    check_segments("segments", segments, 3)?;
    let vertices = check_vertex_count(3 * u64::from(segments) + 2)?;
    let h = height * 0.5;
    // The slant goes from (radius, −h) to (0, h); its outward normal is
    // (height, radius), normalized.
    let slant = height.hypot(radius);
    let (nr, ny) = (height / slant, radius / slant);
    if !(nr.is_finite() && ny.is_finite()) {
        return Err(invalid(format!(
            "radius {radius} and height {height} overflow"
        )));
    }
    let mut b = Builder::with_capacity(vertices, 2 * segments as usize);
    let side = [
        Ring {
            r: radius,
            y: -h,
            nr,
            ny,
            v: 1.0,
        },
        Ring {
            r: 0.0,
            y: h,
            nr,
            ny,
            v: 0.0,
        },
    ];
    revolve(&mut b, &side, segments);
    cap(&mut b, -h, radius, false, segments);
    b.finish()
}

/// A flat grid in the xz-plane facing +y: `width` along x, `depth` along z,
/// centred on the origin, split into `x_segments × z_segments` quads (each
/// at least 1) of two triangles.
///
/// `(x_segments + 1) · (z_segments + 1)` vertices, all with normal +y.
/// Seen from above with −z at the top, the texture is upright: `u` grows
/// with x, `v` with z.
///
/// ```
/// use shaders::generate;
/// let grid = generate::plane(4.0, 2.0, 4, 2).unwrap();
/// assert_eq!(grid.vertex_count(), 5 * 3);
/// assert_eq!(grid.triangles().len(), 2 * 4 * 2);
/// assert!(grid.normals().iter().all(|n| n.y() == 1.0));
/// assert!(generate::plane(4.0, 2.0, 0, 2).is_err());
/// ```
pub fn plane(width: f32, depth: f32, x_segments: u32, z_segments: u32) -> Result<Mesh, MeshError> {
    check_size("width", width)?;
    check_size("depth", depth)?;
    check_segments("x_segments", x_segments, 1)?;
    check_segments("z_segments", z_segments, 1)?;
    let vertices = check_vertex_count((u64::from(x_segments) + 1) * (u64::from(z_segments) + 1))?;
    let mut b = Builder::with_capacity(vertices, 2 * x_segments as usize * z_segments as usize);
    for k in 0..=z_segments {
        let v = k as f32 / z_segments as f32;
        for i in 0..=x_segments {
            let u = i as f32 / x_segments as f32;
            b.vertex(
                Point3::new((u - 0.5) * width, 0.0, (v - 0.5) * depth),
                Normal3::new(0.0, 1.0, 0.0),
                Point2::new(u, v),
            );
        }
    }
    let row = x_segments + 1;
    for k in 0..z_segments {
        for i in 0..x_segments {
            // Top-left, top-right, bottom-left, bottom-right seen from above.
            let tl = k * row + i;
            let (tr, bl, br) = (tl + 1, tl + row, tl + row + 1);
            b.triangles.push([tl, bl, br]);
            b.triangles.push([tl, br, tr]);
        }
    }
    b.finish()
}

/// A surface of revolution: the polyline `profile` swept about the +y
/// axis in `segments` steps (at least 3).
///
/// The profile is drawn in the [`Profile`] half-plane: `x` is the distance
/// from the axis (finite, ≥ 0) and `y` the height. **The outside of the
/// surface is on the right of the profile as it is traversed**, with the
/// radius drawn to the right and y upwards: a profile running upwards at a
/// positive radius (e.g. from `(1, 0)` to `(1, 1)`) faces away from the
/// axis; one running from the axis outwards at the bottom faces down; run
/// the profile the other way to face the other side.
///
/// Each profile point becomes a ring of `segments + 1` vertices (the seam
/// duplicated, `u` from 0 to 1), or, on the axis (`x == 0`), `segments`
/// pole vertices at the middle of each sector. Normals are smooth along the
/// profile (the mean of the two adjacent segments' normals); repeat a point
/// to make a crease there. `v` runs from 1 at the first profile point to 0
/// at the last, in proportion to arc length, so a bottom-to-top profile
/// shows its texture upright from outside.
///
/// ```
/// use shaders::generate::{self, Profile};
/// use typed_math::Point2;
/// // A closed vase: bottom disc, wall, and a rim folding inwards.
/// let profile: Vec<Point2<Profile>> = vec![
///     Point2::new(0.0, 0.0),
///     Point2::new(1.0, 0.0),
///     Point2::new(1.0, 0.0), // crease at the bottom edge
///     Point2::new(1.2, 1.0),
///     Point2::new(0.8, 2.0),
///     Point2::new(0.8, 2.0), // crease at the rim
///     Point2::new(0.0, 2.0),
/// ];
/// let vase = generate::lathe(&profile, 24).unwrap();
/// assert_eq!(vase.triangles().len(), 24 + 2 * 24 * 2 + 24);
/// assert!(generate::lathe(&[Point2::new(-1.0, 0.0), Point2::new(1.0, 1.0)], 24).is_err());
/// ```
pub fn lathe(profile: &[Point2<Profile>], segments: u32) -> Result<Mesh, MeshError> {
    check_segments("segments", segments, 3)?;
    if profile.len() < 2 {
        return Err(invalid(format!(
            "the profile needs at least 2 points, got {}",
            profile.len()
        )));
    }
    if let Some((i, p)) = profile
        .iter()
        .enumerate()
        .find(|(_, p)| !(p.is_finite() && p.x() >= 0.0))
    {
        return Err(invalid(format!(
            "profile point {i} is ({}, {}): coordinates must be finite and the radius x ≥ 0",
            p.x(),
            p.y()
        )));
    }
    let vertices = check_vertex_count(profile.len() as u64 * (u64::from(segments) + 1))?;

    // Outward normal of each segment: the right-hand perpendicular of its
    // direction, (dy, −dx), normalized; zero for a repeated point.
    let seg_normals: Vec<glam::Vec2> = profile
        .windows(2)
        .map(|w| {
            let d = w[1].to_glam() - w[0].to_glam();
            glam::Vec2::new(d.y, -d.x).normalize_or_zero()
        })
        .collect();
    let mut lengths = Vec::with_capacity(profile.len());
    let mut total = 0.0;
    lengths.push(0.0);
    for w in profile.windows(2) {
        total += w[0].distance(w[1]);
        lengths.push(total);
    }
    if !(total.is_finite() && total > 0.0) {
        return Err(invalid("the profile has zero (or non-finite) length"));
    }
    let rings: Vec<Ring> = profile
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let before = if i > 0 {
                seg_normals[i - 1]
            } else {
                glam::Vec2::ZERO
            };
            let after = seg_normals.get(i).copied().unwrap_or(glam::Vec2::ZERO);
            let n = (before + after)
                .try_normalize()
                .or_else(|| after.try_normalize())
                .or_else(|| before.try_normalize())
                .unwrap_or(glam::Vec2::Y);
            Ring {
                r: p.x(),
                y: p.y(),
                nr: n.x,
                ny: n.y,
                v: 1.0 - lengths[i] / total,
            }
        })
        .collect();
    let mut b = Builder::with_capacity(vertices, 2 * vertices);
    revolve(&mut b, &rings, segments);
    b.finish()
}
