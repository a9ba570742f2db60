//! Generators and the OBJ loader: counts, topology, normals, UVs, errors.

use std::collections::HashMap;

use shaders::generate::{self, Profile};
use shaders::{Mesh, MeshError, load_obj, parse_obj};
use typed_math::{Model, Point2, Point3, Vec3};

const WELD: f32 = 1e-5;

/// For each vertex, the index of the first vertex at the same position
/// (within `WELD`), so seams and poles collapse.
fn weld(mesh: &Mesh) -> Vec<usize> {
    let ps = mesh.positions();
    let mut canonical: Vec<usize> = Vec::with_capacity(ps.len());
    let mut cells: HashMap<[i64; 3], Vec<usize>> = HashMap::new();
    let cell = |p: Point3<Model>| {
        let q = |x: f32| (x / (4.0 * WELD)).floor() as i64;
        [q(p.x()), q(p.y()), q(p.z())]
    };
    for (i, &p) in ps.iter().enumerate() {
        let c = cell(p);
        let mut found = None;
        'search: for dx in -1..=1 {
            for dy in -1..=1 {
                for dz in -1..=1 {
                    let key = [c[0] + dx, c[1] + dy, c[2] + dz];
                    if let Some(list) = cells.get(&key)
                        && let Some(&j) = list.iter().find(|&&j| ps[j].abs_diff_eq(p, WELD))
                    {
                        found = Some(j);
                        break 'search;
                    }
                }
            }
        }
        match found {
            Some(j) => canonical.push(j),
            None => {
                canonical.push(i);
                cells.entry(c).or_default().push(i);
            }
        }
    }
    canonical
}

fn welded_count(mesh: &Mesh) -> usize {
    let w = weld(mesh);
    w.iter().enumerate().filter(|&(i, &j)| i == j).count()
}

/// Directed edges of welded triangles, with multiplicity.
fn directed_edges(mesh: &Mesh) -> HashMap<(usize, usize), usize> {
    let w = weld(mesh);
    let mut edges = HashMap::new();
    for t in mesh.triangles() {
        let [a, b, c] = t.map(|i| w[i as usize]);
        assert!(
            a != b && b != c && c != a,
            "triangle {t:?} degenerates after welding"
        );
        for e in [(a, b), (b, c), (c, a)] {
            *edges.entry(e).or_insert(0) += 1;
        }
    }
    edges
}

/// Every undirected edge on exactly two triangles, traversed once in each
/// direction (closed and consistently oriented).
fn assert_watertight(mesh: &Mesh) {
    let edges = directed_edges(mesh);
    for (&(a, b), &n) in &edges {
        assert_eq!(n, 1, "directed edge {a}->{b} used {n} times");
        assert_eq!(
            edges.get(&(b, a)),
            Some(&1),
            "edge {a}-{b} is on only one triangle"
        );
    }
}

/// Number of undirected edges on only one triangle (the boundary), for
/// open meshes; asserts that no edge is on more than two.
fn boundary_edges(mesh: &Mesh) -> usize {
    let edges = directed_edges(mesh);
    let mut boundary = 0;
    for (&(a, b), &n) in &edges {
        assert_eq!(n, 1, "directed edge {a}->{b} used {n} times");
        if !edges.contains_key(&(b, a)) {
            boundary += 1;
        }
    }
    boundary
}

fn geometric_normal(mesh: &Mesh, t: [u32; 3]) -> Vec3<Model> {
    let [a, b, c] = t.map(|i| mesh.positions()[i as usize]);
    (b - a).cross(c - a)
}

/// Unit normals; every triangle has positive area and its CCW normal
/// agrees with its three vertex normals; UVs finite.
fn assert_normals_consistent(mesh: &Mesh) {
    for (i, n) in mesh.normals().iter().enumerate() {
        assert!(
            (n.length() - 1.0).abs() < 1e-5,
            "normal {i} has length {}",
            n.length()
        );
    }
    for &t in mesh.triangles() {
        let g = geometric_normal(mesh, t);
        assert!(g.length() > 0.0, "triangle {t:?} is degenerate");
        for i in t {
            let n = mesh.normals()[i as usize];
            assert!(
                n.dot(g) > 0.0,
                "triangle {t:?} winds against vertex {i}'s normal {n:?}"
            );
        }
    }
    assert!(mesh.uvs().iter().all(|uv| uv.is_finite()));
}

/// Every normal points away from `centre(position)`.
fn assert_outward(mesh: &Mesh, centre: impl Fn(Point3<Model>) -> Point3<Model>) {
    for (i, (&p, n)) in mesh.positions().iter().zip(mesh.normals()).enumerate() {
        let d = n.dot(p - centre(p));
        assert!(d > 0.0, "normal {i} {n:?} at {p:?} points inwards ({d})");
    }
}

fn assert_uvs_in_unit_square(mesh: &Mesh) {
    for uv in mesh.uvs() {
        assert!(
            (0.0..=1.0).contains(&uv.x()) && (0.0..=1.0).contains(&uv.y()),
            "uv {uv:?}"
        );
    }
}

fn origin(_: Point3<Model>) -> Point3<Model> {
    Point3::ORIGIN
}

fn assert_invalid(result: Result<Mesh, MeshError>) {
    match result {
        Err(MeshError::InvalidParameter(msg)) => assert!(!msg.is_empty()),
        other => panic!("expected InvalidParameter, got {other:?}"),
    }
}

// ---------------------------------------------------------------- generators

#[test]
fn cube_counts_topology_normals() {
    let m = generate::cube(2.0).unwrap();
    assert_eq!(m.vertex_count(), 24);
    assert_eq!(m.triangles().len(), 12);
    assert_eq!(welded_count(&m), 8);
    assert_watertight(&m);
    assert_normals_consistent(&m);
    assert_outward(&m, origin);
    assert_uvs_in_unit_square(&m);
    // Flat faces: each normal is an axis, and each face's four vertices use
    // the whole unit square.
    for n in m.normals() {
        let v = n.to_glam();
        assert_eq!(v.abs().max_element(), 1.0);
        assert_eq!(v.abs().element_sum(), 1.0);
    }
    for face in m.uvs().chunks(4) {
        let mut corners: Vec<(f32, f32)> = face.iter().map(|uv| (uv.x(), uv.y())).collect();
        corners.sort_by(|a, b| a.partial_cmp(b).unwrap());
        assert_eq!(corners, [(0.0, 0.0), (0.0, 1.0), (1.0, 0.0), (1.0, 1.0)]);
    }
    assert!(
        m.positions()
            .iter()
            .all(|p| p.to_glam().abs() == glam::Vec3::ONE)
    );
}

#[test]
fn cube_texture_is_upright_on_the_front_face() {
    let m = generate::cube(1.0).unwrap();
    // On the +z face, uv (0, 0) is the top-left seen from +z: (−x, +y).
    let i = (0..24).find(|&i| m.normals()[i].z() == 1.0 && m.uvs()[i] == Point2::new(0.0, 0.0));
    let p = m.positions()[i.unwrap()];
    assert_eq!((p.x(), p.y()), (-0.5, 0.5));
}

#[test]
fn uv_sphere_counts_topology_normals() {
    for (sectors, stacks) in [(3, 2), (8, 4), (32, 16), (7, 5)] {
        let m = generate::uv_sphere(1.5, sectors, stacks).unwrap();
        let (s, st) = (sectors as usize, stacks as usize);
        assert_eq!(m.triangles().len(), 2 * s * (st - 1), "{sectors}×{stacks}");
        assert_eq!(m.vertex_count(), (st - 1) * (s + 1) + 2 * s);
        assert_eq!(welded_count(&m), (st - 1) * s + 2);
        assert_watertight(&m);
        assert_normals_consistent(&m);
        assert_outward(&m, origin);
        assert_uvs_in_unit_square(&m);
        for (p, n) in m.positions().iter().zip(m.normals()) {
            assert!((p.to_vec().length() - 1.5).abs() < 1e-5);
            // Analytic: the normal is the radial direction.
            assert!((p.to_vec() / 1.5 - Vec3::from_glam(n.to_glam())).length() < 1e-5);
        }
    }
}

#[test]
fn uv_sphere_uv_layout() {
    let m = generate::uv_sphere(1.0, 16, 8).unwrap();
    for (p, uv) in m.positions().iter().zip(m.uvs()) {
        // v = 0 at the north pole, 1 at the south pole, linear in latitude.
        let latitude = p.y().clamp(-1.0, 1.0).asin();
        assert!(
            (uv.y() - (0.5 - latitude / std::f32::consts::PI)).abs() < 1e-4,
            "{p:?} {uv:?}"
        );
        if p.y() == 1.0 || p.y() == -1.0 {
            assert!(uv.x() > 0.0 && uv.x() < 1.0, "pole vertices sit mid-sector");
        }
    }
    // The seam is duplicated: positions at +z appear with u = 0 and u = 1.
    let seam: Vec<f32> = m
        .positions()
        .iter()
        .zip(m.uvs())
        .filter(|(p, _)| p.x() == 0.0 && p.z() > 0.0 && p.y() == 0.0)
        .map(|(_, uv)| uv.x())
        .collect();
    assert_eq!(seam, [0.0, 1.0]);
}

#[test]
fn icosphere_counts_topology_normals() {
    for n in 0..=3u32 {
        let m = generate::icosphere(2.0, n).unwrap();
        let f = 4usize.pow(n);
        assert_eq!(m.triangles().len(), 20 * f);
        assert_eq!(welded_count(&m), 10 * f + 2, "subdivisions {n}");
        assert_watertight(&m);
        assert_normals_consistent(&m);
        assert_outward(&m, origin);
        for p in m.positions() {
            assert!((p.to_vec().length() - 2.0).abs() < 1e-5);
        }
    }
}

#[test]
fn icosphere_uvs_are_continuous() {
    let m = generate::icosphere(1.0, 3).unwrap();
    for &t in m.triangles() {
        let us = t.map(|i| m.uvs()[i as usize].x());
        let span = us.iter().cloned().fold(f32::MIN, f32::max)
            - us.iter().cloned().fold(f32::MAX, f32::min);
        assert!(span < 0.3, "triangle {t:?} spans u {us:?}");
    }
    for uv in m.uvs() {
        assert!((0.0..1.5).contains(&uv.x()) && (0.0..=1.0).contains(&uv.y()));
    }
}

#[test]
fn torus_counts_topology_normals() {
    let (major, minor) = (2.0, 0.5);
    for (ms, ns) in [(3, 3), (24, 12), (10, 7)] {
        let m = generate::torus(major, minor, ms, ns).unwrap();
        let (a, b) = (ms as usize, ns as usize);
        assert_eq!(m.vertex_count(), (a + 1) * (b + 1));
        assert_eq!(m.triangles().len(), 2 * a * b);
        assert_eq!(welded_count(&m), a * b);
        assert_watertight(&m);
        assert_normals_consistent(&m);
        assert_uvs_in_unit_square(&m);
        // Outward from the tube's centre line.
        let tube_centre = |p: Point3<Model>| {
            let r = (p.x() * p.x() + p.z() * p.z()).sqrt();
            Point3::new(p.x() * major / r, 0.0, p.z() * major / r)
        };
        assert_outward(&m, tube_centre);
        for p in m.positions() {
            assert!((p.distance(tube_centre(*p)) - minor).abs() < 1e-5);
        }
    }
}

#[test]
fn cylinder_counts_topology_normals() {
    for s in [3u32, 16, 33] {
        let m = generate::cylinder(0.5, 2.0, s).unwrap();
        let s = s as usize;
        assert_eq!(m.vertex_count(), 4 * s + 4);
        assert_eq!(m.triangles().len(), 4 * s);
        assert_eq!(welded_count(&m), 2 * s + 2);
        assert_watertight(&m);
        assert_normals_consistent(&m);
        assert_outward(&m, origin);
        assert_uvs_in_unit_square(&m);
        for (p, n) in m.positions().iter().zip(m.normals()) {
            assert!(p.y().abs() == 1.0);
            // Side normals radial and horizontal, cap normals flat.
            assert!(n.y() == 0.0 || n.y().abs() == 1.0);
            if n.y() != 0.0 {
                assert_eq!(n.y(), p.y());
            }
        }
        // Flat caps: every cap triangle's vertices share the cap normal.
        let caps = m
            .triangles()
            .iter()
            .filter(|t| t.iter().all(|&i| m.normals()[i as usize].y() != 0.0));
        assert_eq!(caps.count(), 2 * s);
    }
}

#[test]
fn cone_counts_topology_normals() {
    for s in [3u32, 16, 31] {
        let m = generate::cone(1.0, 2.0, s).unwrap();
        let s = s as usize;
        assert_eq!(m.vertex_count(), 3 * s + 2);
        assert_eq!(m.triangles().len(), 2 * s);
        assert_eq!(welded_count(&m), s + 2);
        assert_watertight(&m);
        assert_normals_consistent(&m);
        assert_outward(&m, origin);
        assert_uvs_in_unit_square(&m);
        // Side normals perpendicular to the slant: (2, 1)/√5 in profile.
        for (p, n) in m.positions().iter().zip(m.normals()) {
            if n.y() > 0.0 {
                assert!((n.y() - 1.0 / 5f32.sqrt()).abs() < 1e-6, "{p:?} {n:?}");
            } else {
                assert_eq!((n.y(), p.y()), (-1.0, -1.0));
            }
        }
    }
}

#[test]
fn plane_counts_normals_uvs() {
    let m = generate::plane(4.0, 2.0, 4, 3).unwrap();
    assert_eq!(m.vertex_count(), 5 * 4);
    assert_eq!(m.triangles().len(), 2 * 4 * 3);
    assert_eq!(boundary_edges(&m), 2 * (4 + 3));
    assert_normals_consistent(&m);
    assert_uvs_in_unit_square(&m);
    for (p, (n, uv)) in m.positions().iter().zip(m.normals().iter().zip(m.uvs())) {
        assert_eq!(p.y(), 0.0);
        assert_eq!(n.to_glam(), glam::Vec3::Y);
        assert!((uv.x() - (p.x() + 2.0) / 4.0).abs() < 1e-6);
        assert!((uv.y() - (p.z() + 1.0) / 2.0).abs() < 1e-6);
    }
    for &t in m.triangles() {
        let g = geometric_normal(&m, t);
        assert!(g.y() > 0.0 && g.x() == 0.0 && g.z() == 0.0);
    }
    let single = generate::plane(1.0, 1.0, 1, 1).unwrap();
    assert_eq!(single.vertex_count(), 4);
    assert_eq!(single.triangles().len(), 2);
}

fn vase() -> Vec<Point2<Profile>> {
    vec![
        Point2::new(0.0, 0.0),
        Point2::new(1.0, 0.0),
        Point2::new(1.0, 0.0),
        Point2::new(1.2, 1.0),
        Point2::new(0.8, 2.0),
        Point2::new(0.8, 2.0),
        Point2::new(0.0, 2.0),
    ]
}

#[test]
fn lathe_closed_vase() {
    for s in [3u32, 24] {
        let m = generate::lathe(&vase(), s).unwrap();
        let s = s as usize;
        // Pole strip, two wall strips, pole strip; the repeated points make
        // creases, not triangles.
        assert_eq!(m.triangles().len(), s + 2 * 2 * s + s);
        assert_eq!(m.vertex_count(), 2 * s + 5 * (s + 1));
        assert_eq!(welded_count(&m), 3 * s + 2);
        assert_watertight(&m);
        assert_normals_consistent(&m);
        assert_uvs_in_unit_square(&m);
        // The vase is star-shaped about its centre.
        assert_outward(&m, |_| Point3::new(0.0, 1.0, 0.0));
        // Creases: bottom and top caps are flat.
        for (p, n) in m.positions().iter().zip(m.normals()) {
            if p.y() == 0.0 && p.x().hypot(p.z()) < 0.999 {
                assert_eq!(n.to_glam(), glam::Vec3::NEG_Y);
            }
        }
    }
}

#[test]
fn lathe_profile_orientation_decides_outside() {
    // Upwards at radius 1: an open tube facing away from the axis.
    let up = [Point2::new(1.0, 0.0), Point2::new(1.0, 1.0)];
    let m = generate::lathe(&up, 12).unwrap();
    assert_eq!(boundary_edges(&m), 2 * 12);
    assert_normals_consistent(&m);
    assert_outward(&m, |p| Point3::new(0.0, p.y(), 0.0));
    // Downwards: the same tube facing the axis.
    let down = [Point2::new(1.0, 1.0), Point2::new(1.0, 0.0)];
    let m = generate::lathe(&down, 12).unwrap();
    assert_normals_consistent(&m);
    assert_outward(&m, |p| Point3::new(2.0 * p.x(), p.y(), 2.0 * p.z()));
    // v runs from 1 at the first point to 0 at the last.
    let m = generate::lathe(&up, 4).unwrap();
    for (p, uv) in m.positions().iter().zip(m.uvs()) {
        assert_eq!(uv.y(), 1.0 - p.y());
    }
}

#[test]
fn lathe_sphere_profile_matches_a_sphere() {
    let profile: Vec<Point2<Profile>> = (0..=16)
        .map(|k| {
            let a = std::f32::consts::PI * (k as f32 / 16.0 - 0.5);
            let r = if k == 0 || k == 16 { 0.0 } else { a.cos() };
            Point2::new(r, a.sin())
        })
        .collect();
    let m = generate::lathe(&profile, 20).unwrap();
    assert_eq!(m.triangles().len(), 2 * 20 * 15);
    assert_watertight(&m);
    assert_normals_consistent(&m);
    assert_outward(&m, origin);
}

#[test]
fn invalid_parameters_are_errors() {
    for bad in [0.0, -1.0, f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
        assert_invalid(generate::cube(bad));
        assert_invalid(generate::uv_sphere(bad, 8, 4));
        assert_invalid(generate::icosphere(bad, 1));
        assert_invalid(generate::torus(bad, 0.5, 8, 8));
        assert_invalid(generate::torus(2.0, bad, 8, 8));
        assert_invalid(generate::cylinder(bad, 1.0, 8));
        assert_invalid(generate::cylinder(1.0, bad, 8));
        assert_invalid(generate::cone(bad, 1.0, 8));
        assert_invalid(generate::cone(1.0, bad, 8));
        assert_invalid(generate::plane(bad, 1.0, 1, 1));
        assert_invalid(generate::plane(1.0, bad, 1, 1));
        if !bad.is_finite() {
            assert_invalid(generate::lathe(
                &[Point2::new(1.0, 0.0), Point2::new(1.0, bad)],
                8,
            ));
            assert_invalid(generate::lathe(
                &[Point2::new(bad, 0.0), Point2::new(1.0, 1.0)],
                8,
            ));
        }
    }
    assert_invalid(generate::uv_sphere(1.0, 2, 4));
    assert_invalid(generate::uv_sphere(1.0, 8, 1));
    assert_invalid(generate::icosphere(1.0, 15));
    assert_invalid(generate::torus(1.0, 1.0, 8, 8));
    assert_invalid(generate::torus(1.0, 0.5, 2, 8));
    assert_invalid(generate::torus(1.0, 0.5, 8, 2));
    assert_invalid(generate::cylinder(1.0, 1.0, 2));
    assert_invalid(generate::cone(1.0, 1.0, 0));
    assert_invalid(generate::plane(1.0, 1.0, 0, 1));
    assert_invalid(generate::plane(1.0, 1.0, 1, 0));
    assert_invalid(generate::uv_sphere(1.0, u32::MAX, u32::MAX));
    // Lathe: too few points or segments, negative radius, no surface.
    assert_invalid(generate::lathe(&[Point2::new(1.0, 0.0)], 8));
    assert_invalid(generate::lathe(
        &[Point2::new(1.0, 0.0), Point2::new(1.0, 1.0)],
        2,
    ));
    assert_invalid(generate::lathe(
        &[Point2::new(-1.0, 0.0), Point2::new(1.0, 1.0)],
        8,
    ));
    assert_invalid(generate::lathe(
        &[Point2::new(1.0, 1.0), Point2::new(1.0, 1.0)],
        8,
    ));
    assert_invalid(generate::lathe(
        &[Point2::new(0.0, 0.0), Point2::new(0.0, 1.0)],
        8,
    ));
    // Sizes whose vertices overflow f32.
    assert_invalid(generate::torus(f32::MAX, f32::MAX / 2.0, 8, 8));
}

// ---------------------------------------------------------------------- OBJ

fn bunny_path() -> String {
    format!("{}/assets/bunny.obj", env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn bunny_loads_with_header_counts() {
    let text = std::fs::read_to_string(bunny_path()).unwrap();
    assert!(text.starts_with(
        "# Stanford bunny (low resolution), from the Stanford 3D Scanning Repository,"
    ));
    assert!(
        text.lines()
            .nth(2)
            .unwrap()
            .contains("1839 vertices, 3674 triangles")
    );
    let bunny = load_obj(bunny_path()).unwrap();
    assert_eq!(bunny.vertex_count(), 1839);
    assert_eq!(bunny.triangles().len(), 3674);
    assert!(bunny.positions().iter().all(|p| p.is_finite()));
    assert!(
        bunny
            .normals()
            .iter()
            .all(|n| (n.length() - 1.0).abs() < 1e-5)
    );
    assert!(
        bunny.uvs().iter().all(|uv| *uv == Point2::ORIGIN),
        "no vt: uv (0, 0)"
    );
    // Loading from memory gives the same mesh.
    let again = parse_obj(&text).unwrap();
    assert_eq!(again.positions(), bunny.positions());
    assert_eq!(again.triangles(), bunny.triangles());
    // Counter-clockwise from outside: positive signed volume.
    let volume: f32 = bunny
        .triangles()
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| bunny.positions()[i as usize].to_vec());
            a.dot(b.cross(c)) / 6.0
        })
        .sum();
    assert!(volume > 0.0, "bunny signed volume {volume}");
}

fn obj_err(text: &str) -> shaders::ObjError {
    match parse_obj(text) {
        Ok(m) => panic!(
            "expected an error, got a mesh of {} triangles",
            m.triangles().len()
        ),
        Err(e) => {
            assert_eq!(e.path.to_str(), Some("<memory>"));
            e
        }
    }
}

const TRI: &str = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

#[test]
fn obj_bad_number_has_its_line() {
    let e = obj_err(&format!("# header\n{TRI}v 1 2.5.1 3\nf 1 2 3\n"));
    assert_eq!(e.line, Some(5));
    assert!(e.message.contains("`2.5.1` is not a number"), "{e}");
    assert!(e.to_string().starts_with("<memory>:5: "));

    let e = obj_err(&format!("{TRI}v 1 2\nf 1 2 3\n"));
    assert_eq!(e.line, Some(4));
    assert!(e.message.contains("needs 3 numbers, found 2"), "{e}");

    let e = obj_err(&format!("{TRI}vn 0 x 1\nf 1 2 3\n"));
    assert_eq!(e.line, Some(4));
    assert!(e.message.contains("`x` is not a number"), "{e}");

    let e = obj_err(&format!("{TRI}vt 0.5\nf 1 2 3\n"));
    assert_eq!(e.line, Some(4));
    assert!(
        e.message.contains("texture coordinate needs 2 numbers"),
        "{e}"
    );

    let e = obj_err(&format!("{TRI}f 1 2 three\n"));
    assert_eq!(e.line, Some(4));
    assert!(e.message.contains("`three`"), "{e}");

    let e = obj_err(&format!("{TRI}v 1 1 1 0\nf 1 2 3\n"));
    assert_eq!(e.line, Some(4));
    assert!(e.message.contains("weight w is 0"), "{e}");

    let e = obj_err(&format!("{TRI}v 1 1 1 1 1\nf 1 2 3\n"));
    assert_eq!(e.line, Some(4));
    assert!(e.message.contains("has 5 numbers"), "{e}");
}

#[test]
fn obj_face_index_out_of_range_has_its_line() {
    let e = obj_err(&format!("{TRI}f 1 2 3\n\nf 1 2 2000\n"));
    assert_eq!(e.line, Some(6));
    assert_eq!(
        e.message,
        "face refers to vertex 2000 but only 3 vertices are defined"
    );
    assert_eq!(
        e.to_string(),
        "<memory>:6: face refers to vertex 2000 but only 3 vertices are defined"
    );

    let e = obj_err(&format!("{TRI}f 0 1 2\n"));
    assert_eq!(e.line, Some(4));
    assert!(e.message.contains("indices start at 1"), "{e}");

    let e = obj_err(&format!("{TRI}f -1 -2 -4\n"));
    assert_eq!(e.line, Some(4));
    assert!(
        e.message
            .contains("vertex -4 (relative) but only 3 vertices are defined before this line"),
        "{e}"
    );

    let e = obj_err(&format!("{TRI}vn 0 0 1\nf 1//1 2//1 3//2\n"));
    assert_eq!(e.line, Some(5));
    assert_eq!(
        e.message,
        "face refers to normal 2 but only 1 normals are defined"
    );

    let e = obj_err(&format!("{TRI}vt 0 0\nf 1/1 2/1 3/9\n"));
    assert_eq!(e.line, Some(5));
    assert!(e.message.contains("texture coordinate 9"), "{e}");
}

#[test]
fn obj_negative_relative_indices_work() {
    let text = format!("{TRI}f -3 -2 -1\nv 5 0 0\nv 6 0 0\nv 5 1 0\nf -3 -2 -1\nf 1 -3 -1\n");
    let m = parse_obj(&text).unwrap();
    assert_eq!(m.triangles().len(), 3);
    let tri = |k: usize| m.triangles()[k].map(|i| m.positions()[i as usize].to_glam().to_array());
    assert_eq!(tri(0), [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]);
    assert_eq!(tri(1), [[5.0, 0.0, 0.0], [6.0, 0.0, 0.0], [5.0, 1.0, 0.0]]);
    assert_eq!(tri(2), [[0.0, 0.0, 0.0], [5.0, 0.0, 0.0], [5.0, 1.0, 0.0]]);
}

#[test]
fn obj_missing_file_names_the_path() {
    let e = load_obj("definitely/not/here.obj").unwrap_err();
    assert_eq!(e.line, None);
    assert!(e.to_string().contains("definitely/not/here.obj"), "{e}");
    assert!(e.message.contains("cannot read"), "{e}");
}

#[test]
fn obj_empty_is_an_error() {
    let e = obj_err("");
    assert_eq!(e.line, Some(1));
    assert!(e.message.contains("no triangles"), "{e}");
    // Vertices but no faces: points at the last line.
    let e = obj_err(&format!("# only vertices\n{TRI}"));
    assert_eq!(e.line, Some(4));
    assert!(e.message.contains("no triangles"), "{e}");
    // Points and lines are not triangles.
    let e = obj_err(&format!("{TRI}l 1 2\np 1\n"));
    assert!(e.message.contains("no triangles"), "{e}");
}

#[test]
fn obj_non_finite_coordinate_has_its_line() {
    for bad in ["nan", "inf", "-inf", "1e39"] {
        let e = obj_err(&format!("{TRI}v 0 {bad} 0\nf 1 2 4\n"));
        assert_eq!(e.line, Some(4), "{bad}: {e}");
        assert!(e.message.contains("not finite"), "{e}");
    }
    // Only what faces use is read: an unused bad vertex is ignored.
    assert!(parse_obj(&format!("{TRI}v 0 nan 0\nf 1 2 3\n")).is_ok());
    let e = obj_err(&format!("{TRI}vn 0 NaN 1\nf 1//1 2//1 3//1\n"));
    assert_eq!(e.line, Some(4));
    assert!(e.message.contains("normal is not finite"), "{e}");
    let e = obj_err(&format!("{TRI}vt inf 0\nf 1/1 2/1 3/1\n"));
    assert_eq!(e.line, Some(4));
    assert!(
        e.message.contains("texture coordinate is not finite"),
        "{e}"
    );
}

#[test]
fn obj_quad_is_triangulated_keeping_winding() {
    let m = parse_obj("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n").unwrap();
    assert_eq!(m.triangles(), &[[0, 1, 2], [0, 2, 3]]);
    assert_normals_consistent(&m);
    assert!(m.normals().iter().all(|n| n.to_glam() == glam::Vec3::Z));
    // A pentagon becomes a fan of three.
    let m = parse_obj("v 0 0 0\nv 2 0 0\nv 3 1 0\nv 1 2 0\nv -1 1 0\nf 1 2 3 4 5\n").unwrap();
    assert_eq!(m.triangles().len(), 3);
}

#[test]
fn obj_normals_and_flipped_texcoords() {
    let text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 2\nf 1/1/1 2/2/1 3/3/1\n";
    let m = parse_obj(text).unwrap();
    assert_eq!(
        m.uvs(),
        &[
            Point2::new(0.0, 1.0),
            Point2::new(1.0, 1.0),
            Point2::new(0.0, 0.0)
        ]
    );
    // Given normals are normalized.
    assert!(m.normals().iter().all(|n| n.to_glam() == glam::Vec3::Z));
    // Texture coordinates on some face vertices but not others.
    let e = obj_err("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1\nf 1/1 3 2/1\n");
    assert_eq!(e.line, Some(6));
    assert!(
        e.message
            .contains("face vertex `3` has no texture coordinate"),
        "{e}"
    );
}

#[test]
fn obj_objects_are_merged() {
    let text =
        format!("o a\n{TRI}f 1 2 3\no b\nv 0 0 1\nv 1 0 1\nv 0 1 1\nf 4 5 6\ng c\nf 1 2 6\n");
    let m = parse_obj(&text).unwrap();
    assert_eq!(m.triangles().len(), 3);
    let z: Vec<f32> = m
        .triangles()
        .iter()
        .map(|t| t.iter().map(|&i| m.positions()[i as usize].z()).sum())
        .collect();
    assert_eq!(z, [0.0, 3.0, 1.0]);
    assert_normals_consistent(&m);
}

#[test]
fn obj_ignores_comments_materials_and_unknown_lines() {
    let text = format!("# c\nmtllib missing.mtl\ns off\n{TRI}usemtl red\nf 1 2 3\n");
    let m = parse_obj(&text).unwrap();
    assert_eq!(m.triangles().len(), 1);
}

/// The triangles of a mesh as corner attributes (position bits, normal and
/// uv values), sorted, independent of how the vertices are numbered.
type Corner = ([u32; 3], [f32; 5]);
fn resolved_triangles(m: &shaders::Mesh) -> Vec<[Corner; 3]> {
    let key = |i: u32| {
        let i = i as usize;
        let p = m.positions()[i].to_glam();
        let n = m.normals()[i].to_glam();
        let uv = m.uvs()[i];
        (
            [p.x, p.y, p.z].map(f32::to_bits),
            [n.x, n.y, n.z, uv.x(), uv.y()],
        )
    };
    let mut all: Vec<_> = m.triangles().iter().map(|t| t.map(key)).collect();
    all.sort_by(|a, b| a.map(|c| c.0).cmp(&b.map(|c| c.0)));
    all
}

#[test]
fn obj_written_and_read_back_is_the_same_mesh() {
    for mesh in [
        shaders::generate::torus(1.0, 0.3, 24, 12).unwrap(),
        shaders::generate::uv_sphere(0.7, 16, 8).unwrap(),
        shaders::generate::cube(2.0).unwrap(),
        shaders::parse_obj(include_str!("../assets/bunny.obj")).unwrap(),
    ] {
        let mut text = Vec::new();
        shaders::write_obj(&mesh, &mut text).unwrap();
        let back = shaders::parse_obj(std::str::from_utf8(&text).unwrap()).unwrap();
        assert_eq!(back.triangles().len(), mesh.triangles().len());
        let (a, b) = (resolved_triangles(&back), resolved_triangles(&mesh));
        for (ta, tb) in a.iter().zip(&b) {
            for (ca, cb) in ta.iter().zip(tb) {
                // Positions bit for bit; normals within the reader's
                // renormalization and uvs within the rounding of OBJ's v flip.
                assert_eq!(ca.0, cb.0, "position differs");
                assert!(
                    ca.1.iter().zip(&cb.1).all(|(x, y)| (x - y).abs() <= 1e-6),
                    "normal and uv {:?} read back as {:?}",
                    cb.1,
                    ca.1
                );
            }
        }
    }
}
#[test]
fn save_obj_errors_name_the_path() {
    let mesh = shaders::generate::cube(1.0).unwrap();
    let e = shaders::save_obj(&mesh, "/nonexistent-dir/mesh.obj").unwrap_err();
    assert!(e.to_string().contains("/nonexistent-dir/mesh.obj"), "{e}");
    let dir = std::env::temp_dir().join(format!("typed3d-obj-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("cube.obj");
    shaders::save_obj(&mesh, &path).unwrap();
    let back = shaders::load_obj(&path).unwrap();
    assert_eq!(back.triangles().len(), 12);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Indices near the `i64` limits: tobj 4.0.5's index arithmetic overflowed
/// on these (a panic in debug builds; in release builds
/// `1//6148914691236517207` wrapped to another vertex's normal and loaded).
#[test]
fn obj_extreme_indices_are_errors_not_panics_or_wraps() {
    let with_attrs = format!("{TRI}vt 0 0\nvn 0 0 1\n");
    let max = i64::MAX;
    let min = i64::MIN;
    let cases = [
        format!("f 1//{min} 2//1 3//1"),
        format!("f 1//{max} 2//1 3//1"),
        "f 1//6148914691236517207 2//1 3//1".to_string(),
        format!("f 1/{min} 2/1 3/1"),
        format!("f 1/{max} 2/1 3/1"),
        "f 1/9223372036854775807/1 2/1/1 3/1/1".to_string(),
        format!("f {min} 2 3"),
        format!("f {max} 2 3"),
        format!("f 1 2 -{max}"),
    ];
    for face in &cases {
        let e = obj_err(&format!("{with_attrs}{face}\n"));
        assert_eq!(e.line, Some(6), "{face}: {e}");
        assert!(e.message.starts_with("face refers to"), "{face}: {e}");
    }
    // Beyond i64: not an integer index at all.
    let e = obj_err(&format!("{TRI}f 1 2 9223372036854775808\n"));
    assert_eq!(e.line, Some(4));
    assert!(e.message.contains("cannot read face vertex"), "{e}");
    // Attribute indices into a file that has none are out of range too.
    let e = obj_err(&format!("{TRI}f 1//7 2//7 3//7\n"));
    assert_eq!(
        e.message,
        "face refers to normal 7 but only 0 normals are defined"
    );
    let e = obj_err(&format!("{TRI}f 1/-1 2/-1 3/-1\n"));
    assert!(
        e.message.contains("texture coordinate -1 (relative)"),
        "{e}"
    );
}

#[test]
fn obj_polylines_stay_ignored_lines() {
    // tobj triangulates an `l` line of three or more points like a face;
    // its indices (here far out of range) must not reach tobj either.
    let text = format!("{TRI}l 1 2 3\nl 1 {} 3 2\nf 1 2 3\n", i64::MAX);
    let m = parse_obj(&text).unwrap();
    assert_eq!(m.triangles(), &[[0, 1, 2]]);
    let e = obj_err(&format!("{TRI}l 1 2 3 1\n"));
    assert!(e.message.contains("no triangles"), "{e}");
}

#[test]
fn obj_face_without_vertices_is_an_error() {
    let e = obj_err(&format!("{TRI}f\n"));
    assert_eq!(e.line, Some(4));
    assert_eq!(e.message, "`f` line without vertices");
}

#[test]
fn obj_forward_reference_is_resolved_within_its_group() {
    // tobj resolves a group's faces when the group ends: a vertex defined
    // later in the same group is fine...
    let m = parse_obj("v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\n").unwrap();
    assert_eq!(m.triangles(), &[[0, 1, 2]]);
    // ...one defined after the group has ended is not.
    let e = obj_err("v 0 0 0\nv 1 0 0\nf 1 2 3\ng next\nv 0 1 0\nf 1 2 3\n");
    assert_eq!(e.line, Some(3));
    assert_eq!(
        e.message,
        "face refers to vertex 3, but its object or group ends at line 4 (`o`/`g`) with only 2 vertices defined"
    );
}

#[test]
fn obj_byte_order_mark_is_skipped() {
    let text = "\u{feff}v 5 0 0\nv 6 0 0\nv 5 1 0\nf 1 2 3\n";
    let m = parse_obj(text).unwrap();
    let first = m.positions()[m.triangles()[0][0] as usize];
    assert_eq!(first.to_glam().to_array(), [5.0, 0.0, 0.0]);
    // Line numbers are those of the file.
    let e = obj_err(&format!("\u{feff}{TRI}f 1 2 9\n"));
    assert_eq!(e.line, Some(4));
}

#[test]
fn obj_bytes_that_are_not_utf8_are_reported_with_their_line() {
    let dir = std::env::temp_dir().join(format!("typed3d-obj-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("latin1.obj");
    let mut bytes = TRI.as_bytes().to_vec();
    bytes.extend_from_slice(b"# caf\xe9\nf 1 2 3\n");
    std::fs::write(&path, &bytes).unwrap();
    let e = load_obj(&path).unwrap_err();
    std::fs::remove_dir_all(&dir).unwrap();
    assert_eq!(e.line, Some(4), "{e}");
    assert!(
        e.message.contains("byte 0xe9 (column 6) is not UTF-8"),
        "{e}"
    );
    assert!(e.to_string().contains("latin1.obj:4: "), "{e}");
}
