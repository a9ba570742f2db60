//! Mutation fuzzing of the two readers of untrusted files, [`parse_obj`]
//! and [`Image::decode_png_with`]: seeded byte and token mutations of small
//! valid files, checked for panics and for results that lie (a mesh with
//! more triangles than the faces give, an error pointing past the text, an
//! image larger than the limits or with the wrong pixel count).
//!
//! The normal test run does a few thousand cases of each (well under a
//! second). The long run, outside the normal test run:
//!
//! ```text
//! TYPED3D_FUZZ_CASES=1000000 cargo test --release -p shaders --test fuzz -- --ignored
//! ```
//!
//! A failing input is written to `target/tmp/fuzz/` and named in the
//! failure; inputs that once failed are kept below as regression cases
//! (`OBJ_REGRESSIONS`, `PNG_PLTE_14_BYTES`), and [`parse_obj`]'s own
//! regression tests live in `tests/mesh.rs`.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;

use rand::rngs::SmallRng;
use rand::{RngExt, SeedableRng};
use shaders::{DecodeLimits, Image, parse_obj};

/// Cases per target in the normal test run.
const QUICK_CASES: u64 = 3000;

/// Inputs that crashed or fooled the OBJ reader once (tobj 4.0.5's index
/// arithmetic overflowed on the first three; the fourth lost its first
/// line to the byte-order mark; in the fifth, found by this fuzzer, tobj
/// made two triangles of a polyline, whose indices went unchecked).
const OBJ_REGRESSIONS: &[&str] = &[
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//-9223372036854775808 2//1 3//1\n",
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//6148914691236517207 2//1 3//1\n",
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/-9223372036854775808 2/1 3/1\n",
    "\u{feff}v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
    "o  quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 9223372036854775808 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\nl  1/1/1 2/2/1 3/3/1 4/4/1\n",
];

/// A PNG that made the `png` crate (0.18.1) panic, found by this fuzzer
/// (seed 7, case 8119 of the long run): an indexed 5×3 image whose `PLTE`
/// chunk is 14 bytes, not a whole number of RGB entries.
const PNG_PLTE_14_BYTES: &str = "89504e470d0a1a0a0000000d494844520000000500000003020300000026582d6b0000000e504c5445000000ff000000ff000000ff9bc0e13bd3930000000e49444154789c63e15665f1022100046b011bf370fcaa0000000049454e44ae426082";

fn from_hex(hex: &str) -> Vec<u8> {
    (0..hex.len())
        .step_by(2)
        .map(|i| u8::from_str_radix(&hex[i..i + 2], 16).unwrap())
        .collect()
}

const OBJ_SEEDS: &[&str] = &[
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
    "# quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\nf 1/1/1 2/2/1 3/3/1 4/4/1\n",
    "o a\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\ng b\nv 0 0 1 2\nv 1 0 1 1\nv 0 1 1 0.5\nf 4//  5 6\nf 1 2 6\n",
    "mtllib x.mtl\nusemtl red\nv 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\ns off\nl 1 2\nf 1 2 3\np 1\n",
    "v 0 0 0\nv 2 0 0\nv 3 1 0\nv 1 2 0\nv -1 1 0\nvn 0 0 1\nf 1//1 2//1 3//1 4//1 5//1\nf 5//-1 4//-1 1//-1\n",
];

/// Tokens that stress a text format's edges.
const OBJ_TOKENS: &[&str] = &[
    "-9223372036854775808",
    "9223372036854775807",
    "9223372036854775808",
    "6148914691236517207",
    "-1",
    "0",
    "1",
    "4294967296",
    "nan",
    "inf",
    "-inf",
    "1e39",
    "1e-45",
    "/",
    "//",
    " ",
    "\n",
    "\r\n",
    "\r",
    "\t",
    "\u{feff}",
    "#",
    "f ",
    "v ",
    "vt ",
    "vn ",
    "l ",
    "o ",
    "g ",
    "usemtl",
    "mtllib",
    "é",
];

fn fuzz_dir() -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("fuzz");
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// One random byte-level mutation of `data`, spliced with `other` at times.
fn mutate_bytes(rng: &mut SmallRng, data: &mut Vec<u8>, other: &[u8]) {
    let len = data.len();
    match rng.random_range(0..7) {
        0 if len > 0 => {
            let i = rng.random_range(0..len);
            data[i] ^= 1 << rng.random_range(0..8);
        }
        1 if len > 0 => {
            let i = rng.random_range(0..len);
            data[i] = [0, 0xff, 0x7f, 0x80, 1, rng.random()][rng.random_range(0..6)];
        }
        2 => {
            let i = rng.random_range(0..=len);
            data.insert(i, rng.random());
        }
        3 if len > 0 => {
            let i = rng.random_range(0..len);
            let n = rng.random_range(1..=(len - i).min(16));
            data.drain(i..i + n);
        }
        4 if len > 0 => {
            let i = rng.random_range(0..len);
            let n = rng.random_range(1..=(len - i).min(32));
            let copy = data[i..i + n].to_vec();
            let at = rng.random_range(0..=len);
            data.splice(at..at, copy);
        }
        5 if !other.is_empty() => {
            let cut = rng.random_range(0..=len);
            let from = rng.random_range(0..other.len());
            data.truncate(cut);
            data.extend_from_slice(&other[from..]);
        }
        _ if len > 0 => {
            // Four bytes as a big-endian extreme (PNG sizes and lengths).
            let i = rng.random_range(0..len);
            let v: u32 = [0, 1, 0x7fff_ffff, 0xffff_ffff, 32768, 16385][rng.random_range(0..6)];
            for (k, b) in v.to_be_bytes().into_iter().enumerate() {
                if let Some(d) = data.get_mut(i + k) {
                    *d = b;
                }
            }
        }
        _ => data.push(rng.random()),
    }
}

/// A mutated OBJ text: token insertions and replacements, or byte-level
/// mutations made valid UTF-8 (as [`parse_obj`] takes `&str`).
fn mutate_obj(rng: &mut SmallRng, text: &str, other: &str) -> String {
    let mut s = text.to_string();
    for _ in 0..rng.random_range(1..4) {
        if rng.random_bool(0.6) {
            let token = OBJ_TOKENS[rng.random_range(0..OBJ_TOKENS.len())];
            let mut at = rng.random_range(0..=s.len());
            while !s.is_char_boundary(at) {
                at -= 1;
            }
            if rng.random_bool(0.5) {
                // Replace the word at `at` by the token.
                let end = s[at..]
                    .find(|c: char| c.is_whitespace() || c == '/')
                    .map_or(s.len(), |e| at + e);
                s.replace_range(at..end, token);
            } else {
                s.insert_str(at, token);
            }
        } else {
            let mut bytes = s.into_bytes();
            mutate_bytes(rng, &mut bytes, other.as_bytes());
            s = String::from_utf8_lossy(&bytes).into_owned();
        }
    }
    s
}

/// Runs `parse_obj` on `text` and checks that it neither panicked nor
/// lied: `Ok(loaded)`, or `Err(reason)` if it did.
fn check_obj(text: &str) -> Result<bool, String> {
    let result = catch_unwind(|| parse_obj(text)).map_err(|_| "panicked".to_string())?;
    let lines = text.lines().count().max(1);
    match result {
        Ok(mesh) => {
            // The most triangles the faces can give: n − 2 per face (a
            // leading byte-order mark is not part of the first keyword).
            let most: usize = text
                .strip_prefix('\u{feff}')
                .unwrap_or(text)
                .lines()
                .filter(|l| l.split_whitespace().next() == Some("f"))
                .map(|l| l.split_whitespace().count().saturating_sub(3))
                .sum();
            let n = mesh.positions().len();
            if mesh.triangles().is_empty() || mesh.triangles().len() > most {
                return Err(format!(
                    "{} triangles from faces giving at most {most}",
                    mesh.triangles().len()
                ));
            }
            if mesh.triangles().iter().flatten().any(|&i| i as usize >= n)
                || mesh.positions().iter().any(|p| !p.is_finite())
                || mesh.normals().iter().any(|v| !v.is_finite())
                || mesh.uvs().iter().any(|uv| !uv.is_finite())
            {
                return Err("a mesh with a bad index or a non-finite value".into());
            }
            Ok(true)
        }
        Err(e) => match e.line {
            Some(l) if l == 0 || l > lines => Err(format!("error at line {l} of {lines}: {e}")),
            _ if e.message.is_empty() => Err("empty error message".into()),
            _ => Ok(false),
        },
    }
}

/// `cases` mutated OBJ texts from `seed`; panics with the first failure,
/// saved to a file.
fn fuzz_obj(cases: u64, seed: u64) -> (u64, u64) {
    let mut rng = SmallRng::seed_from_u64(seed);
    let (mut ok, mut err) = (0, 0);
    for case in 0..cases {
        let a = OBJ_SEEDS[rng.random_range(0..OBJ_SEEDS.len())];
        let b = OBJ_SEEDS[rng.random_range(0..OBJ_SEEDS.len())];
        let text = mutate_obj(&mut rng, a, b);
        match check_obj(&text) {
            Ok(true) => ok += 1,
            Ok(false) => err += 1,
            Err(why) => {
                let path = fuzz_dir().join(format!("obj-{seed}-{case}.obj"));
                std::fs::write(&path, &text).unwrap();
                panic!(
                    "parse_obj case {case} (seed {seed}): {why}; input saved to {}:\n{text:?}",
                    path.display()
                );
            }
        }
    }
    (ok, err)
}

/// Small valid PNGs of every colour type and several depths, encoded by
/// the `png` crate (which cannot write interlaced PNGs: the mutations
/// toggle IHDR's interlace byte instead).
fn png_seeds() -> Vec<Vec<u8>> {
    use png::{BitDepth as D, ColorType as C};
    let mut seeds = Vec::new();
    for (color, depth, channels) in [
        (C::Grayscale, D::One, 1),
        (C::Grayscale, D::Four, 1),
        (C::Grayscale, D::Sixteen, 1),
        (C::GrayscaleAlpha, D::Eight, 2),
        (C::Rgb, D::Eight, 3),
        (C::Rgb, D::Sixteen, 3),
        (C::Rgba, D::Eight, 4),
        (C::Indexed, D::Two, 1),
    ] {
        {
            let (w, h) = (5u32, 3u32);
            let bits = channels * depth as usize;
            let row = (w as usize * bits).div_ceil(8);
            let data: Vec<u8> = (0..row * h as usize).map(|i| (i * 37 + 11) as u8).collect();
            let mut out = Vec::new();
            let mut e = png::Encoder::new(&mut out, w, h);
            e.set_color(color);
            e.set_depth(depth);
            if color == C::Indexed {
                e.set_palette(vec![0, 0, 0, 255, 0, 0, 0, 255, 0, 0, 0, 255]);
                e.set_trns(vec![255, 128]);
            }
            let mut writer = e.write_header().unwrap();
            writer.write_image_data(&data).unwrap();
            writer.finish().unwrap();
            seeds.push(out);
        }
    }
    seeds
}

/// Recomputes the CRC of every whole chunk after the signature, so that
/// mutations get past the CRC check into the decoder proper.
fn fix_crcs(data: &mut [u8]) {
    let mut at = 8;
    while at + 12 <= data.len() {
        let len = u32::from_be_bytes(data[at..at + 4].try_into().unwrap()) as usize;
        let Some(end) = (at + 8).checked_add(len).filter(|&e| e + 4 <= data.len()) else {
            return;
        };
        let crc = crc32fast::hash(&data[at + 4..end]);
        data[end..end + 4].copy_from_slice(&crc.to_be_bytes());
        at = end + 4;
    }
}

/// The limits the PNG fuzzing decodes under: small, so that mutated
/// headers cannot make a case slow, and checked by the oracle.
const FUZZ_LIMITS: DecodeLimits = DecodeLimits {
    max_side: 4096,
    max_pixels: 1 << 16,
    max_decoder_bytes: 1 << 22,
};

fn check_png(data: &[u8]) -> Result<bool, String> {
    let result = catch_unwind(AssertUnwindSafe(|| {
        Image::decode_png_with(data, &FUZZ_LIMITS)
    }))
    .map_err(|_| "panicked".to_string())?;
    match result {
        Ok(img) => {
            let (w, h) = (img.width(), img.height());
            let n = w as u64 * h as u64;
            if w > FUZZ_LIMITS.max_side
                || h > FUZZ_LIMITS.max_side
                || n > FUZZ_LIMITS.max_pixels
                || img.pixels().len() as u64 != n
            {
                return Err(format!("decoded a {w}×{h} image past the limits"));
            }
            Ok(true)
        }
        Err(e) if e.to_string().is_empty() => Err("empty error message".into()),
        Err(_) => Ok(false),
    }
}

fn fuzz_png(cases: u64, seed: u64) -> (u64, u64) {
    let seeds = png_seeds();
    for s in &seeds {
        assert!(check_png(s).unwrap(), "a seed PNG does not decode");
    }
    let mut rng = SmallRng::seed_from_u64(seed);
    let (mut ok, mut err) = (0, 0);
    for case in 0..cases {
        let mut data = seeds[rng.random_range(0..seeds.len())].clone();
        let other = &seeds[rng.random_range(0..seeds.len())];
        for _ in 0..rng.random_range(1..4) {
            mutate_bytes(&mut rng, &mut data, other);
        }
        if rng.random_bool(0.1) {
            // IHDR's interlace method: Adam7 on data that is not.
            if let Some(b) = data.get_mut(28) {
                *b ^= 1;
            }
        }
        if rng.random_bool(0.7) {
            fix_crcs(&mut data);
        }
        match check_png(&data) {
            Ok(true) => ok += 1,
            Ok(false) => err += 1,
            Err(why) => {
                let path = fuzz_dir().join(format!("png-{seed}-{case}.png"));
                std::fs::write(&path, &data).unwrap();
                panic!(
                    "decode_png case {case} (seed {seed}): {why}; input saved to {}",
                    path.display()
                );
            }
        }
    }
    (ok, err)
}

fn long_cases() -> u64 {
    std::env::var("TYPED3D_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1_000_000)
}

fn seed() -> u64 {
    std::env::var("TYPED3D_FUZZ_SEED")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(20261216)
}

#[test]
fn obj_regressions_are_errors_or_correct() {
    // The index overflows and the lone polyline are refused; the
    // byte-order mark case loads all three vertices.
    for (i, text) in OBJ_REGRESSIONS.iter().enumerate() {
        let loaded = check_obj(text).unwrap_or_else(|why| panic!("{text:?}: {why}"));
        assert_eq!(loaded, i == 3, "{text:?}");
    }
    assert_eq!(parse_obj(OBJ_REGRESSIONS[3]).unwrap().positions().len(), 3);
}

#[test]
fn png_regressions_are_errors() {
    let found = from_hex(PNG_PLTE_14_BYTES);
    // The same file with the longest palette the crate accepts, 768
    // bytes, less one: not whole entries either.
    let plte_at = 33;
    let plte_len = 8 + 14 + 4;
    let mut long = found[..plte_at].to_vec();
    long.extend_from_slice(&767u32.to_be_bytes());
    long.extend_from_slice(b"PLTE");
    long.extend((0..767).map(|i| i as u8));
    long.extend_from_slice(&[0; 4]);
    long.extend_from_slice(&found[plte_at + plte_len..]);
    fix_crcs(&mut long);
    for (bytes, len) in [(found, 14), (long, 767)] {
        check_png(&bytes).unwrap();
        let e = Image::decode_png(&bytes).unwrap_err();
        assert_eq!(
            e.to_string(),
            format!(
                "PNG error: PLTE chunk of {len} bytes: a palette is 1 to 256 RGB entries of 3 bytes"
            )
        );
    }
}

#[test]
fn parse_obj_survives_mutations() {
    let (ok, err) = fuzz_obj(QUICK_CASES, seed());
    // Both outcomes are reached, or the mutations test nothing.
    assert!(ok > 0 && err > 0, "{ok} loaded, {err} refused");
}

#[test]
fn decode_png_survives_mutations() {
    let (ok, err) = fuzz_png(QUICK_CASES, seed());
    assert!(ok > 0 && err > 0, "{ok} decoded, {err} refused");
}

/// The long run: `TYPED3D_FUZZ_CASES` (default 10⁶) cases of each target.
#[test]
#[ignore = "long: run with --release -- --ignored"]
fn fuzz_long() {
    let (cases, seed) = (long_cases(), seed());
    let (ok, err) = fuzz_obj(cases, seed);
    println!("parse_obj: {cases} cases (seed {seed}): {ok} loaded, {err} refused, no failure");
    let (ok, err) = fuzz_png(cases, seed);
    println!("decode_png: {cases} cases (seed {seed}): {ok} decoded, {err} refused, no failure");
}
