//! Wavefront OBJ loading through `tobj`, with errors located by line.
//!
//! Before `tobj` sees the text, `check_faces` reads every face itself
//! and rejects indices that are zero, out of range or beyond `i64`, so
//! that `tobj`'s unchecked index arithmetic (which overflows for indices
//! near the `i64` limits: a panic in debug builds, a wrong vertex in
//! release builds) only ever sees valid indices. A UTF-8 byte-order mark is
//! skipped; bytes that are not UTF-8 are reported with their line. `tobj`
//! reports its remaining errors (unreadable numbers) without a place, so
//! the text is then scanned again, with `tobj`'s own rules, for the first
//! line that causes that kind of error.

use std::path::Path;

use typed_math::{Model, Normal3, Point2, Point3};

use crate::Uv;
use crate::error::ObjError;
use crate::mesh::{Mesh, smooth_normals};

/// Loads a Wavefront OBJ file as one mesh (see [`parse_obj`] for what is
/// read and how).
///
/// Errors carry the path and, where the problem is on one line, its
/// 1-based number; a file that cannot be read gives the operating system's
/// reason.
///
/// ```
/// let path = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/bunny.obj");
/// let bunny = shaders::load_obj(path).unwrap();
/// assert_eq!(bunny.triangles().len(), 3674);
///
/// let err = shaders::load_obj("no/such/file.obj").unwrap_err();
/// assert!(err.to_string().contains("no/such/file.obj"));
/// ```
pub fn load_obj(path: impl AsRef<Path>) -> Result<Mesh, ObjError> {
    let path = path.as_ref();
    let bytes = std::fs::read(path).map_err(|e| ObjError {
        path: path.to_path_buf(),
        line: None,
        message: format!("cannot read the file: {e}"),
    })?;
    let text = std::str::from_utf8(&bytes).map_err(|e| {
        let valid = &bytes[..e.valid_up_to()];
        let line = valid.iter().filter(|&&b| b == b'\n').count() + 1;
        let column = valid.len() - valid.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1) + 1;
        ObjError {
            path: path.to_path_buf(),
            line: Some(line),
            message: format!(
                "byte 0x{:02x} (column {column}) is not UTF-8: OBJ files are read as UTF-8 text",
                bytes[e.valid_up_to()]
            ),
        }
    })?;
    parse(text, path)
}

/// Parses Wavefront OBJ text as one mesh; errors name the path `<memory>`.
///
/// - Polygons are triangulated as fans (a quad `a b c d` gives `a b c` and
///   `a c d`), keeping the file's winding, which OBJ, like this crate,
///   takes as counter-clockwise seen from outside. Points and lines are
///   ignored, as are materials (`mtllib`, `usemtl`) and vertex colours.
/// - All objects and groups are merged into one mesh. A vertex is shared
///   by the faces that use the same `v/vt/vn` triple.
/// - Indices are 1-based; negative indices count back from the last
///   element defined before the face (`-1` is the latest). A positive
///   index may refer to an element defined later, but before the face's
///   object or group ends (the next `o` or `g` line, or the end of the
///   text).
/// - A leading UTF-8 byte-order mark is skipped.
/// - Normals (`vn`) are used where the faces give them, normalized; other
///   vertices get smooth normals computed from the faces.
/// - Texture coordinates (`vt`) are used where the faces give them, else
///   (0, 0). **`v` is flipped** (`v ↦ 1 − v`): OBJ puts v = 0 at the bottom
///   of the image, [`Uv`] at the top.
/// - A `v` line's optional weight `w` divides the coordinates.
///
/// Text with no triangle, or with a NaN or infinite coordinate used by a
/// face, is rejected (elements no face uses are not read); so are faces
/// whose indices are zero or out of range (also texture-coordinate and
/// normal indices in a file with none), or that give texture coordinates
/// or normals for some vertices but not others. No input panics or wraps
/// around, in any build profile.
///
/// ```
/// let quad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 1\nf 1/1 2/1 3/2 4/2\n";
/// let mesh = shaders::parse_obj(quad).unwrap();
/// assert_eq!(mesh.triangles(), &[[0, 1, 2], [0, 2, 3]]);
/// assert_eq!(mesh.uvs()[0].y(), 1.0); // v flipped: bottom of the image
///
/// let err = shaders::parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n").unwrap_err();
/// assert_eq!(err.line, Some(4));
/// assert_eq!(err.to_string(), "<memory>:4: face refers to vertex 4 but only 3 vertices are defined");
/// ```
pub fn parse_obj(text: &str) -> Result<Mesh, ObjError> {
    parse(text, Path::new("<memory>"))
}

fn parse(text: &str, path: &Path) -> Result<Mesh, ObjError> {
    let err = |line: Option<usize>, message: String| ObjError {
        path: path.to_path_buf(),
        line,
        message,
    };
    // tobj would read the mark as part of the first keyword (`\u{feff}v`)
    // and drop that line. The mark is not a line: numbers stay the same.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    check_faces(text).map_err(|(line, message)| err(Some(line), message))?;
    // tobj reads `l` lines as faces (a polyline of four points became two
    // triangles); blanked, they stay lines and are ignored, and the line
    // numbers stay the same.
    let is_polyline = |line: &str| line.split_whitespace().next() == Some("l");
    let without_polylines: String;
    let for_tobj = if text.lines().any(is_polyline) {
        without_polylines = text
            .lines()
            .map(|line| if is_polyline(line) { "" } else { line })
            .collect::<Vec<_>>()
            .join("\n");
        without_polylines.as_str()
    } else {
        text
    };
    // `..Default::default()` covers the fields tobj's optional features add.
    #[allow(clippy::needless_update)]
    let options = tobj::LoadOptions {
        triangulate: true,
        single_index: true,
        ignore_points: true,
        ignore_lines: true,
        ..Default::default()
    };
    let (models, _materials) = tobj::load_obj_buf(&mut for_tobj.as_bytes(), &options, |_| {
        Err(tobj::LoadError::OpenFileFailed)
    })
    .map_err(|kind| {
        let (line, message) = locate(text, kind);
        err(line, message)
    })?;

    let mut positions: Vec<Point3<Model>> = Vec::new();
    let mut normals: Vec<Option<Normal3<Model>>> = Vec::new();
    let mut uvs: Vec<Point2<Uv>> = Vec::new();
    let mut triangles: Vec<[u32; 3]> = Vec::new();
    for model in &models {
        let m = &model.mesh;
        let n = m.positions.len() / 3;
        if !m.texcoords.is_empty() && m.texcoords.len() != 2 * n {
            let (line, message) = locate_partial(text, 1, "texture coordinate");
            return Err(err(line, message));
        }
        if !m.normals.is_empty() && m.normals.len() != 3 * n {
            let (line, message) = locate_partial(text, 2, "normal");
            return Err(err(line, message));
        }
        // tobj's indices are below `n`, so `base + index` fits in a u32.
        if u32::try_from(positions.len() + n).is_err() {
            return Err(err(None, "the mesh has more than 2³² − 1 vertices".into()));
        }
        let base = positions.len() as u32;
        positions.extend(
            m.positions
                .chunks_exact(3)
                .map(|p| Point3::new(p[0], p[1], p[2])),
        );
        if m.normals.is_empty() {
            normals.extend(std::iter::repeat_n(None, n));
        } else {
            normals.extend(
                m.normals
                    .chunks_exact(3)
                    .map(|v| Some(Normal3::new(v[0], v[1], v[2]))),
            );
        }
        if m.texcoords.is_empty() {
            uvs.extend(std::iter::repeat_n(Point2::ORIGIN, n));
        } else {
            uvs.extend(
                m.texcoords
                    .chunks_exact(2)
                    .map(|t| Point2::new(t[0], 1.0 - t[1])),
            );
        }
        triangles.extend(
            m.indices
                .chunks_exact(3)
                .map(|t| [base + t[0], base + t[1], base + t[2]]),
        );
    }

    if positions.iter().any(|p| !p.is_finite()) {
        let (line, message) = locate_non_finite(text, "v");
        return Err(err(line, message));
    }
    if normals.iter().flatten().any(|n| !n.is_finite()) {
        let (line, message) = locate_non_finite(text, "vn");
        return Err(err(line, message));
    }
    if uvs.iter().any(|uv| !uv.is_finite()) {
        let (line, message) = locate_non_finite(text, "vt");
        return Err(err(line, message));
    }
    if triangles.is_empty() {
        // Point at the end of the file, where a face was still missing.
        return Err(err(
            Some(text.lines().count().max(1)),
            "the file defines no triangles (no `f` line with three or more vertices)".into(),
        ));
    }

    let mesh = Mesh::new(positions, triangles).map_err(|e| err(None, e.to_string()))?;
    if normals.iter().any(Option::is_some) {
        let smooth = smooth_normals(mesh.positions(), mesh.triangles());
        let merged = normals
            .iter()
            .zip(smooth)
            .map(|(given, smooth)| {
                given
                    .and_then(|n| n.normalize())
                    .map_or(smooth, |d| d.to_normal())
            })
            .collect();
        mesh.with_normals(merged).and_then(|m| m.with_uvs(uvs))
    } else {
        mesh.with_uvs(uvs)
    }
    .map_err(|e| err(None, e.to_string()))
}

/// The lines of `text` as tobj reads them: 1-based number and words.
fn lines(text: &str) -> impl Iterator<Item = (usize, &str, Vec<&str>)> {
    text.lines()
        .enumerate()
        .map(|(i, line)| (i + 1, line, line.split_whitespace().collect()))
}

fn number(word: &str) -> Option<f32> {
    word.parse::<f32>().ok()
}

/// First word of `words[range]` that is not a number, or a count problem.
fn check_numbers(words: &[&str], keyword: &str, what: &str, need: usize) -> Option<String> {
    let args = &words[1..];
    if let Some(bad) = args.iter().take(need).find(|w| number(w).is_none()) {
        return Some(format!("`{keyword}` line: `{bad}` is not a number"));
    }
    if args.len() < need {
        return Some(format!(
            "`{keyword}` line: a {what} needs {need} numbers, found {}",
            args.len()
        ));
    }
    None
}

/// How one `v/vt/vn` word of a face splits, as tobj reads it: `None` if
/// unparsable, else the three optional signed indices.
fn face_word(word: &str) -> Option<[Option<i64>; 3]> {
    let mut indices = [None; 3];
    for (slot, part) in word.split('/').enumerate() {
        if part.is_empty() {
            continue;
        }
        *indices.get_mut(slot)? = Some(part.parse::<i64>().ok()?);
    }
    Some(indices)
}

/// The element kinds a face word indexes, by slot.
const SLOTS: [(&str, &str, &str); 3] = [
    ("v", "vertex", "vertices"),
    ("vt", "texture coordinate", "texture coordinates"),
    ("vn", "normal", "normals"),
];

/// Checks every face before tobj reads it: each word parses, and each index
/// of a face tobj uses (three or more vertices) is non-zero and in range.
/// Relative (negative) indices count the elements defined before the face;
/// absolute ones the elements defined before the face's object or group
/// ends, which is when tobj resolves them. Returns the line and message of
/// the first problem found.
fn check_faces(text: &str) -> Result<(), (usize, String)> {
    let mut total = [0u64; 3];
    for line in text.lines() {
        if let Some(slot) = slot_of(line.split_whitespace().next()) {
            total[slot] += 1;
        }
    }
    let mut so_far = [0u64; 3];
    // Per slot, the largest absolute index above `so_far` in the current
    // group and its line: checked when the group ends.
    let mut ahead: [Option<(u64, usize)>; 3] = [None; 3];
    let mut group_has_faces = false;
    // Indices above `total` were refused at their face already.
    let check_ahead = |ahead: &mut [Option<(u64, usize)>; 3], so_far: &[u64; 3], end: usize| {
        for (slot, entry) in ahead.iter_mut().enumerate() {
            if let Some((index, line)) = entry.take()
                && index > so_far[slot]
            {
                let (_, name, plural) = SLOTS[slot];
                return Err((
                    line,
                    format!(
                        "face refers to {name} {index}, but its object or group ends at line {end} (`o`/`g`) with only {} {plural} defined",
                        so_far[slot]
                    ),
                ));
            }
        }
        Ok(())
    };
    let mut last = 0;
    for (i, line) in text.lines().enumerate() {
        let n = i + 1;
        last = n;
        let mut words = line.split_whitespace();
        let keyword = words.next();
        if let Some(slot) = slot_of(keyword) {
            so_far[slot] += 1;
            continue;
        }
        match keyword {
            Some("o") | Some("g") if group_has_faces => {
                check_ahead(&mut ahead, &so_far, n)?;
                group_has_faces = false;
            }
            Some(kind @ ("f" | "l")) => {
                group_has_faces = true;
                let mut count = 0;
                for word in words.clone() {
                    count += 1;
                    if face_word(word).is_none() {
                        return Err((
                            n,
                            format!(
                                "cannot read face vertex `{word}`: expected `v`, `v/vt`, `v//vn` or `v/vt/vn` with integer indices"
                            ),
                        ));
                    }
                }
                if count == 0 {
                    return Err((n, format!("`{kind}` line without vertices")));
                }
                if kind == "l" || count < 3 {
                    continue; // points and lines are ignored
                }
                for word in words {
                    let indices = face_word(word).unwrap_or_default();
                    for (slot, index) in indices.into_iter().enumerate() {
                        let Some(index) = index else { continue };
                        let (_, name, plural) = SLOTS[slot];
                        let have = so_far[slot];
                        if index == 0 {
                            return Err((
                                n,
                                format!("face refers to {name} 0, but OBJ indices start at 1"),
                            ));
                        } else if index < 0 && index.unsigned_abs() > have {
                            return Err((
                                n,
                                format!(
                                    "face refers to {name} {index} (relative) but only {have} {plural} are defined before this line"
                                ),
                            ));
                        } else if index > 0 && index as u64 > have {
                            let index = index as u64;
                            if index > total[slot] {
                                return Err((
                                    n,
                                    format!(
                                        "face refers to {name} {index} but only {} {plural} are defined",
                                        total[slot]
                                    ),
                                ));
                            }
                            if ahead[slot].is_none_or(|(max, _)| index > max) {
                                ahead[slot] = Some((index, n));
                            }
                        }
                    }
                }
            }
            _ => {}
        }
    }
    check_ahead(&mut ahead, &so_far, last)
}

/// Which face slot a line's keyword defines an element for.
fn slot_of(keyword: Option<&str>) -> Option<usize> {
    SLOTS.iter().position(|(k, _, _)| Some(*k) == keyword)
}

/// Finds the line behind a tobj error kind.
fn locate(text: &str, kind: tobj::LoadError) -> (Option<usize>, String) {
    use tobj::LoadError as E;
    let found = match kind {
        E::PositionParseError | E::ScalingByZeroError | E::ColorParseError => {
            lines(text).find_map(|(n, _, words)| {
                if words.first() != Some(&"v") {
                    return None;
                }
                let message = check_numbers(&words, "v", "vertex position", 3).or_else(|| {
                    match words.len() - 1 {
                        3 | 6 => None,
                        4 => match number(words[4]) {
                            None => Some(format!("`v` line: weight `{}` is not a number", words[4])),
                            Some(0.0) => Some("`v` line: the weight w is 0".into()),
                            Some(_) => None,
                        },
                        count => Some(format!(
                            "`v` line has {count} numbers; expected 3 (x y z), 4 (x y z w) or 6 (x y z r g b)"
                        )),
                    }
                });
                message.map(|m| (n, m))
            })
        }
        E::NormalParseError => lines(text).find_map(|(n, _, words)| {
            (words.first() == Some(&"vn"))
                .then(|| check_numbers(&words, "vn", "normal", 3))
                .flatten()
                .map(|m| (n, m))
        }),
        E::TexcoordParseError => lines(text).find_map(|(n, _, words)| {
            (words.first() == Some(&"vt"))
                .then(|| check_numbers(&words, "vt", "texture coordinate", 2))
                .flatten()
                .map(|m| (n, m))
        }),
        E::FaceColorOutOfBounds => {
            let has_color = |words: &[&str]| {
                words.len() == 7 && words[4..].iter().all(|w| number(w).is_some())
            };
            let colored = lines(text).any(|(_, _, w)| w.first() == Some(&"v") && has_color(&w));
            lines(text)
                .find(|(_, _, w)| colored && w.first() == Some(&"v") && !has_color(w))
                .map(|(n, _, _)| {
                    (n, "vertex without a colour, but other vertices have one (x y z r g b): give every vertex a colour or none".to_string())
                })
        }
        E::MaterialParseError => lines(text).find_map(|(n, _, words)| {
            (words.first() == Some(&"usemtl") && words.len() == 1)
                .then(|| (n, "`usemtl` needs a material name".to_string()))
        }),
        _ => None,
    };
    match found {
        Some((line, message)) => (Some(line), message),
        None => (None, format!("invalid OBJ: {kind}")),
    }
}

/// Finds the first face vertex without an index in `slot` when others have
/// one.
fn locate_partial(text: &str, slot: usize, name: &str) -> (Option<usize>, String) {
    let faces = || {
        lines(text)
            .filter(|(_, _, w)| w.first() == Some(&"f"))
            .flat_map(|(n, _, w)| {
                w[1..]
                    .iter()
                    .map(move |word| (n, word.to_string()))
                    .collect::<Vec<_>>()
            })
    };
    let has = |word: &str| face_word(word).is_some_and(|i| i[slot].is_some());
    let found = faces().find(|(_, word)| !has(word));
    let message = |word: &str| {
        format!(
            "face vertex `{word}` has no {name} index, but other face vertices do: give every face vertex one or none"
        )
    };
    match found {
        Some((n, word)) => (Some(n), message(&word)),
        None => (
            None,
            format!("some face vertices have a {name} index and others do not"),
        ),
    }
}

/// Finds the first `keyword` (`v`, `vn` or `vt`) line with a NaN or
/// infinite value (after the weight, for positions).
fn locate_non_finite(text: &str, keyword: &str) -> (Option<usize>, String) {
    let (count, what) = match keyword {
        "v" => (3, "vertex position"),
        "vn" => (3, "normal"),
        _ => (2, "texture coordinate"),
    };
    let found = lines(text).find_map(|(n, line, words)| {
        if words.first() != Some(&keyword) {
            return None;
        }
        let mut values: Vec<f32> = words[1..]
            .iter()
            .take(count)
            .filter_map(|w| number(w))
            .collect();
        if keyword == "v" && words.len() == 5 {
            let w = number(words[4]).unwrap_or(1.0);
            values.iter_mut().for_each(|x| *x /= w);
        }
        values.iter().any(|x| !x.is_finite()).then(|| {
            (
                n,
                format!("{what} is not finite (NaN or infinite): `{}`", line.trim()),
            )
        })
    });
    match found {
        Some((n, message)) => (Some(n), message),
        None => (None, format!("a {what} is not finite (NaN or infinite)")),
    }
}
