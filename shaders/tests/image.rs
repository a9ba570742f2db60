//! Integration tests of the RGBA8 sRGB [`Image`]: construction, pixel
//! access, and PNG encoding, decoding, saving and loading.

use std::path::PathBuf;

use shaders::limits::{MAX_DECODE_PIXELS, MAX_IMAGE_SIDE};
use shaders::{DecodeLimits, Image, ImageError, SizeProblem};
use typed_math::{Color, Srgba8};

fn rgba(r: u8, g: u8, b: u8, a: u8) -> Color<Srgba8> {
    Color::<Srgba8>::new(r, g, b, a)
}

/// A deterministic image whose every pixel differs from its neighbours in
/// every channel, alpha included (so a transposed, flipped or alpha-dropping
/// codec cannot pass).
fn pattern(width: u32, height: u32) -> Image {
    let pixels = (0..height)
        .flat_map(|y| {
            (0..width).map(move |x| {
                let i = y * width + x;
                rgba(
                    (x * 7 + y * 3) as u8,
                    (i * 13 + 1) as u8,
                    (y * 29 + x) as u8,
                    (i * 37 + 5) as u8,
                )
            })
        })
        .collect();
    Image::from_pixels(width, height, pixels).unwrap()
}

/// Encodes raw sample bytes as a PNG with the `png` crate directly, for
/// colour types and depths that [`Image::encode_png`] never writes.
fn raw_png(
    width: u32,
    height: u32,
    color: png::ColorType,
    depth: png::BitDepth,
    palette: Option<(&[u8], Option<&[u8]>)>,
    data: &[u8],
) -> Vec<u8> {
    let mut out = Vec::new();
    let mut encoder = png::Encoder::new(&mut out, width, height);
    encoder.set_color(color);
    encoder.set_depth(depth);
    if let Some((plte, trns)) = palette {
        encoder.set_palette(plte.to_vec());
        if let Some(trns) = trns {
            encoder.set_trns(trns.to_vec());
        }
    }
    let mut writer = encoder.write_header().unwrap();
    writer.write_image_data(data).unwrap();
    writer.finish().unwrap();
    out
}

fn tmp_path(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("shaders-image-tests");
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

// ---------------------------------------------------------------- PNG round trip

#[test]
fn png_round_trip_is_identical_for_odd_sizes_and_alpha() {
    for (w, h) in [(1, 1), (3, 7), (7, 3), (257, 2), (2, 257), (16, 16)] {
        let img = pattern(w, h);
        let bytes = img.encode_png().unwrap();
        assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "{w}×{h}: PNG signature");
        let back = Image::decode_png(&bytes).unwrap();
        assert_eq!((back.width(), back.height()), (w, h));
        assert_eq!(back, img, "{w}×{h}: decoded pixels differ");
        assert_eq!(back.as_bytes(), img.as_bytes());
    }
}

#[test]
fn png_round_trip_keeps_extreme_alpha_and_colour_under_transparency() {
    // Straight alpha: colour under alpha 0 must survive (no premultiplication).
    let img = Image::from_pixels(
        4,
        1,
        vec![
            rgba(255, 0, 128, 0),
            rgba(1, 2, 3, 255),
            rgba(0, 0, 0, 0),
            rgba(255, 255, 255, 1),
        ],
    )
    .unwrap();
    assert_eq!(Image::decode_png(&img.encode_png().unwrap()).unwrap(), img);
}

#[test]
fn encoded_png_is_8_bit_rgba_tagged_srgb() {
    let bytes = pattern(3, 2).encode_png().unwrap();
    let reader = png::Decoder::new(std::io::Cursor::new(&bytes))
        .read_info()
        .unwrap();
    let info = reader.info();
    assert_eq!((info.width, info.height), (3, 2));
    assert_eq!(info.color_type, png::ColorType::Rgba);
    assert_eq!(info.bit_depth, png::BitDepth::Eight);
    assert!(info.srgb.is_some(), "sRGB chunk missing");
}

#[test]
fn save_then_load_round_trips_through_a_file() {
    let path = tmp_path("round_trip_5x3.png");
    let img = pattern(5, 3);
    img.save_png(&path).unwrap();
    assert_eq!(Image::load_png(&path).unwrap(), img);
    // The file is a plain PNG, identical to the in-memory encoding.
    assert_eq!(std::fs::read(&path).unwrap(), img.encode_png().unwrap());
    std::fs::remove_file(&path).unwrap();
}

// ---------------------------------------------------------------- decoding other PNG kinds

#[test]
fn decodes_8_bit_grayscale_as_opaque_grey() {
    let bytes = raw_png(
        3,
        1,
        png::ColorType::Grayscale,
        png::BitDepth::Eight,
        None,
        &[0, 128, 255],
    );
    let img = Image::decode_png(&bytes).unwrap();
    assert_eq!(
        img.pixels(),
        &[
            rgba(0, 0, 0, 255),
            rgba(128, 128, 128, 255),
            rgba(255, 255, 255, 255)
        ]
    );
}

#[test]
fn decodes_1_bit_grayscale_expanded_to_full_range() {
    // 1-bit samples 1,0,1 in the top bits of one byte: 0b1010_0000.
    // EXPAND scales 1 → 255.
    let bytes = raw_png(
        3,
        1,
        png::ColorType::Grayscale,
        png::BitDepth::One,
        None,
        &[0b1010_0000],
    );
    let img = Image::decode_png(&bytes).unwrap();
    assert_eq!(
        img.pixels(),
        &[
            rgba(255, 255, 255, 255),
            rgba(0, 0, 0, 255),
            rgba(255, 255, 255, 255)
        ]
    );
}

#[test]
fn decodes_grayscale_alpha() {
    let bytes = raw_png(
        2,
        1,
        png::ColorType::GrayscaleAlpha,
        png::BitDepth::Eight,
        None,
        &[10, 200, 250, 0],
    );
    let img = Image::decode_png(&bytes).unwrap();
    assert_eq!(
        img.pixels(),
        &[rgba(10, 10, 10, 200), rgba(250, 250, 250, 0)]
    );
}

#[test]
fn decodes_rgb_as_opaque() {
    // 2×2, row-major from the top-left.
    let data = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12];
    let bytes = raw_png(2, 2, png::ColorType::Rgb, png::BitDepth::Eight, None, &data);
    let img = Image::decode_png(&bytes).unwrap();
    assert_eq!(img.pixel(0, 0), Some(rgba(1, 2, 3, 255)));
    assert_eq!(img.pixel(1, 0), Some(rgba(4, 5, 6, 255)));
    assert_eq!(img.pixel(0, 1), Some(rgba(7, 8, 9, 255)));
    assert_eq!(img.pixel(1, 1), Some(rgba(10, 11, 12, 255)));
}

#[test]
fn decodes_16_bit_rgba_keeping_the_high_byte() {
    // 16-bit samples are big-endian; STRIP_16 keeps the high byte, so
    // 0x12_34 → 0x12 and 0xFF_FF → 0xFF, 0x00_FF → 0x00 (truncation, not
    // rounding — documented behaviour of the png crate's STRIP_16).
    let data = [0x12, 0x34, 0xAB, 0xCD, 0x00, 0xFF, 0xFF, 0xFF];
    let bytes = raw_png(
        1,
        1,
        png::ColorType::Rgba,
        png::BitDepth::Sixteen,
        None,
        &data,
    );
    let img = Image::decode_png(&bytes).unwrap();
    assert_eq!(img.pixels(), &[rgba(0x12, 0xAB, 0x00, 0xFF)]);
}

#[test]
fn decodes_16_bit_grayscale() {
    let data = [0x80, 0x00, 0xFF, 0xFF];
    let bytes = raw_png(
        2,
        1,
        png::ColorType::Grayscale,
        png::BitDepth::Sixteen,
        None,
        &data,
    );
    let img = Image::decode_png(&bytes).unwrap();
    assert_eq!(
        img.pixels(),
        &[rgba(0x80, 0x80, 0x80, 255), rgba(255, 255, 255, 255)]
    );
}

#[test]
fn decodes_palette_without_transparency_as_opaque() {
    let plte = [255, 0, 0, 0, 255, 0, 0, 0, 255];
    let bytes = raw_png(
        3,
        1,
        png::ColorType::Indexed,
        png::BitDepth::Eight,
        Some((&plte, None)),
        &[2, 0, 1],
    );
    let img = Image::decode_png(&bytes).unwrap();
    assert_eq!(
        img.pixels(),
        &[
            rgba(0, 0, 255, 255),
            rgba(255, 0, 0, 255),
            rgba(0, 255, 0, 255)
        ]
    );
}

#[test]
fn decodes_4_bit_palette_with_trns_alpha() {
    // tRNS gives entries 0 and 1 alpha 0 and 128; entry 2 has no tRNS
    // entry, so it is opaque. 4-bit indices 2,1 | 0,_ packed high nibble
    // first: 0x21, 0x00.
    let plte = [10, 20, 30, 40, 50, 60, 70, 80, 90];
    let trns = [0, 128];
    let bytes = raw_png(
        3,
        1,
        png::ColorType::Indexed,
        png::BitDepth::Four,
        Some((&plte, Some(&trns))),
        &[0x21, 0x00],
    );
    let img = Image::decode_png(&bytes).unwrap();
    assert_eq!(
        img.pixels(),
        &[
            rgba(70, 80, 90, 255),
            rgba(40, 50, 60, 128),
            rgba(10, 20, 30, 0)
        ]
    );
}

// ---------------------------------------------------------------- sizes and buffers

#[test]
fn zero_and_over_large_sizes_are_invalid() {
    let fill = rgba(1, 2, 3, 4);
    let max = MAX_IMAGE_SIDE;
    for (w, h) in [
        (0, 1),
        (1, 0),
        (0, 0),
        (max + 1, 1),
        (1, max + 1),
        (u32::MAX, u32::MAX),
    ] {
        let expected = if w == 0 || h == 0 {
            SizeProblem::ZeroSide
        } else {
            SizeProblem::SideTooLong {
                max,
                limit: "MAX_IMAGE_SIDE",
            }
        };
        match Image::new(w, h, fill) {
            Err(ImageError::InvalidSize {
                width,
                height,
                problem,
            }) => assert_eq!((width, height, problem), (w, h, expected)),
            other => panic!("Image::new({w}, {h}): expected InvalidSize, got {other:?}"),
        }
        assert!(matches!(
            Image::from_pixels(w, h, vec![]),
            Err(ImageError::InvalidSize { .. })
        ));
        assert!(matches!(
            Image::from_rgba8(w, h, &[]),
            Err(ImageError::InvalidSize { .. })
        ));
    }
    // The longest side itself is accepted (a thin strip keeps this cheap).
    let strip = Image::new(max, 1, fill).unwrap();
    assert_eq!(strip.pixels().len(), max as usize);
}

#[test]
fn invalid_size_message_says_what_is_wrong() {
    let e = Image::new(0, 5, rgba(0, 0, 0, 0)).unwrap_err();
    assert_eq!(
        e.to_string(),
        "invalid image size 0×5: both sides must be at least 1"
    );
    let e = Image::new(100_000, 100_000, rgba(0, 0, 0, 0)).unwrap_err();
    assert_eq!(
        e.to_string(),
        "image size 100000×100000 is too large: sides may be at most 32768 pixels (MAX_IMAGE_SIDE)"
    );
    let e = Image::new(32769, 1, rgba(0, 0, 0, 0)).unwrap_err();
    assert!(e.to_string().contains("at most 32768 pixels"), "{e}");
}

#[test]
fn decoding_an_over_large_png_is_invalid_size() {
    // A valid PNG wider than MAX_IMAGE_SIDE: the png crate accepts it, the
    // Image refuses it.
    let w = MAX_IMAGE_SIDE + 1;
    let bytes = raw_png(
        w,
        1,
        png::ColorType::Grayscale,
        png::BitDepth::One,
        None,
        &vec![0; w.div_ceil(8) as usize],
    );
    match Image::decode_png(&bytes) {
        Err(ImageError::InvalidSize {
            width,
            height,
            problem: SizeProblem::SideTooLong { max, .. },
        }) => assert_eq!((width, height, max), (w, 1, MAX_IMAGE_SIDE)),
        other => panic!("expected InvalidSize, got {other:?}"),
    }
}

/// A PNG header claiming `w × h` RGBA8 pixels, with a tiny bogus IDAT.
fn huge_header_png(w: u32, h: u32) -> Vec<u8> {
    let mut ihdr = Vec::new();
    ihdr.extend_from_slice(&w.to_be_bytes());
    ihdr.extend_from_slice(&h.to_be_bytes());
    ihdr.extend_from_slice(&[8, 6, 0, 0, 0]); // depth 8, RGBA, deflate, filter 0, no interlace
    let mut bytes = b"\x89PNG\r\n\x1a\n".to_vec();
    chunk(&mut bytes, b"IHDR", &ihdr);
    chunk(&mut bytes, b"IDAT", &[0x78, 0x9c, 0x03, 0x00]);
    chunk(&mut bytes, b"IEND", &[]);
    bytes
}

#[test]
fn png_within_the_side_limit_but_over_the_pixel_budget_is_refused() {
    // 32768×32768 is within MAX_IMAGE_SIDE but would decode to 4 GiB (plus
    // as much again for the decoder's frame before this check existed).
    let bytes = huge_header_png(32768, 32768);
    let e = Image::decode_png(&bytes).unwrap_err();
    match e {
        ImageError::InvalidSize {
            problem: SizeProblem::TooManyPixels { max, limit },
            ..
        } => assert_eq!(
            (max, limit),
            (MAX_DECODE_PIXELS, "DecodeLimits::max_pixels")
        ),
        ref other => panic!("expected TooManyPixels, got {other:?}"),
    }
    assert_eq!(
        e.to_string(),
        "image size 32768×32768 has 1073741824 pixels, too many: at most 67108864 are allowed (DecodeLimits::max_pixels)"
    );
    // The limits are configurable: a smaller side limit is named as such.
    let limits = DecodeLimits {
        max_side: 100,
        ..DecodeLimits::default()
    };
    let png = Image::new(101, 1, rgba(0, 0, 0, 255))
        .unwrap()
        .encode_png()
        .unwrap();
    let e = Image::decode_png_with(&png, &limits).unwrap_err();
    assert!(e.to_string().contains("(DecodeLimits::max_side)"), "{e}");
    // A side limit above MAX_IMAGE_SIDE is still MAX_IMAGE_SIDE.
    let unlimited = DecodeLimits {
        max_side: u32::MAX,
        max_pixels: u64::MAX,
        ..DecodeLimits::default()
    };
    let e = Image::decode_png_with(&huge_header_png(40_000, 1), &unlimited).unwrap_err();
    assert!(e.to_string().contains("(MAX_IMAGE_SIDE)"), "{e}");
}

/// CRC-32 (ISO-HDLC, as PNG chunks use), bitwise.
fn crc32(bytes: &[u8]) -> u32 {
    let mut crc = !0u32;
    for &b in bytes {
        crc ^= u32::from(b);
        for _ in 0..8 {
            crc = if crc & 1 != 0 {
                (crc >> 1) ^ 0xEDB8_8320
            } else {
                crc >> 1
            };
        }
    }
    !crc
}

fn chunk(out: &mut Vec<u8>, kind: &[u8; 4], data: &[u8]) {
    out.extend_from_slice(&(data.len() as u32).to_be_bytes());
    let start = out.len();
    out.extend_from_slice(kind);
    out.extend_from_slice(data);
    let crc = crc32(&out[start..]);
    out.extend_from_slice(&crc.to_be_bytes());
}

#[test]
fn over_large_png_header_is_refused_before_decoding() {
    // A hand-made PNG whose IHDR claims 40000×40000 RGBA8 (6.4 GB decoded)
    // followed by a tiny, bogus IDAT. The size must be refused from the
    // header alone, as InvalidSize, not by allocating the frame and then
    // failing on the data.
    let bytes = huge_header_png(40_000, 40_000);
    match Image::decode_png(&bytes) {
        Err(ImageError::InvalidSize { width, height, .. }) => {
            assert_eq!((width, height), (40_000, 40_000))
        }
        other => panic!("expected InvalidSize, got {other:?}"),
    }
}

#[test]
fn wrong_buffer_lengths_are_buffer_length_errors() {
    // 2×3 = 6 pixels.
    for len in [0, 5, 7, 100] {
        match Image::from_pixels(2, 3, vec![rgba(0, 0, 0, 0); len]) {
            Err(ImageError::BufferLength { expected, actual }) => {
                assert_eq!((expected, actual), (6, len))
            }
            other => panic!("from_pixels with {len} pixels: {other:?}"),
        }
    }
    // 6 pixels = 24 bytes; byte counts that are not a multiple of 4 too.
    for len in [0, 4, 20, 23, 25, 28] {
        match Image::from_rgba8(2, 3, &vec![0; len]) {
            Err(ImageError::BufferLength { expected, actual }) => {
                assert_eq!(expected, 6);
                // The message must never claim the buffer has the expected
                // size when it does not.
                assert_ne!(
                    actual, expected,
                    "from_rgba8 with {len} bytes reports {actual} pixels"
                );
                let msg = ImageError::BufferLength { expected, actual }.to_string();
                assert!(msg.contains("expected 6"), "{msg}");
            }
            other => panic!("from_rgba8 with {len} bytes: {other:?}"),
        }
    }
}

#[test]
fn from_rgba8_packs_row_major_from_the_top_left() {
    let bytes: Vec<u8> = (0..24).collect();
    let img = Image::from_rgba8(2, 3, &bytes).unwrap();
    assert_eq!(img.pixel(0, 0), Some(rgba(0, 1, 2, 3)));
    assert_eq!(img.pixel(1, 0), Some(rgba(4, 5, 6, 7)));
    assert_eq!(img.pixel(0, 1), Some(rgba(8, 9, 10, 11)));
    assert_eq!(img.pixel(1, 2), Some(rgba(20, 21, 22, 23)));
    assert_eq!(img.as_bytes(), &bytes[..]);
}

// ---------------------------------------------------------------- corrupt input

#[test]
fn corrupt_png_bytes_are_png_errors() {
    let good = pattern(9, 5).encode_png().unwrap();
    let mut cases: Vec<(String, Vec<u8>)> = vec![
        ("empty".into(), vec![]),
        (
            "garbage".into(),
            b"definitely not a PNG file, just some text".to_vec(),
        ),
        ("signature only".into(), good[..8].to_vec()),
    ];
    // Every truncation point, from inside the signature to just before the
    // IEND chunk's end.
    for len in (1..good.len() - 12).step_by(3) {
        cases.push((format!("truncated to {len}"), good[..len].to_vec()));
    }
    // Flipped bytes inside the IHDR and the IDAT: CRC mismatches.
    for i in [16, 20, 30, good.len() / 2] {
        let mut bad = good.clone();
        bad[i] ^= 0x5A;
        cases.push((format!("byte {i} flipped"), bad));
    }
    for (name, bytes) in cases {
        match Image::decode_png(&bytes) {
            Err(ImageError::Png {
                path: None,
                message,
            }) => assert!(!message.is_empty(), "{name}"),
            other => panic!("{name}: expected Err(Png), got {other:?}"),
        }
    }
}

#[test]
fn random_bytes_never_panic() {
    // Cheap xorshift noise after a real PNG signature and IHDR, so the
    // decoder gets past the header and chews on garbage.
    let good = pattern(4, 4).encode_png().unwrap();
    let mut state = 0x9E37_79B9_7F4A_7C15u64;
    for round in 0..200 {
        let mut bytes = good[..33].to_vec();
        for _ in 0..(round * 7 % 300) {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            bytes.push(state as u8);
        }
        assert!(Image::decode_png(&bytes).is_err(), "round {round}");
    }
}

#[test]
fn corrupt_file_error_names_the_path() {
    let path = tmp_path("corrupt.png");
    std::fs::write(&path, b"\x89PNG\r\n\x1a\nnope").unwrap();
    match Image::load_png(&path) {
        Err(e @ ImageError::Png { .. }) => {
            let ImageError::Png { path: Some(p), .. } = &e else {
                panic!("no path in {e:?}")
            };
            assert_eq!(p, &path);
            assert!(e.to_string().contains(&path.display().to_string()), "{e}");
        }
        other => panic!("expected Err(Png), got {other:?}"),
    }
    std::fs::remove_file(&path).unwrap();
}

#[test]
fn loading_a_missing_file_is_an_io_error_naming_the_path() {
    let path = tmp_path("does-not-exist-7f3a.png");
    let _ = std::fs::remove_file(&path);
    let e = Image::load_png(&path).unwrap_err();
    let ImageError::Io { path: p, source } = &e else {
        panic!("expected Io, got {e:?}")
    };
    assert_eq!(p, &path);
    assert_eq!(source.kind(), std::io::ErrorKind::NotFound);
    assert!(e.to_string().contains(&path.display().to_string()), "{e}");
    assert!(std::error::Error::source(&e).is_some());
}

#[test]
fn saving_into_a_missing_directory_is_an_io_error() {
    let path = tmp_path("no-such-dir").join("x.png");
    let e = pattern(1, 1).save_png(&path).unwrap_err();
    assert!(
        matches!(&e, ImageError::Io { path: p, .. } if p == &path),
        "{e:?}"
    );
    assert!(e.to_string().contains("no-such-dir"), "{e}");
}

// ---------------------------------------------------------------- pixel access

#[test]
fn pixel_access_in_and_out_of_bounds() {
    let mut img = pattern(3, 2);
    assert_eq!(img.pixel(2, 1), Some(img.pixels()[5]));
    for (x, y) in [
        (3, 0),
        (0, 2),
        (3, 2),
        (u32::MAX, 0),
        (0, u32::MAX),
        (u32::MAX, u32::MAX),
    ] {
        assert_eq!(img.pixel(x, y), None, "pixel({x}, {y})");
        assert!(img.pixel_mut(x, y).is_none(), "pixel_mut({x}, {y})");
    }
    // x == width must not wrap onto the next row.
    assert_eq!(img.pixel(3, 0), None);
    *img.pixel_mut(2, 1).unwrap() = rgba(9, 8, 7, 6);
    assert_eq!(img.pixels()[5], rgba(9, 8, 7, 6));
    img.pixels_mut()[0] = rgba(1, 1, 1, 1);
    assert_eq!(img.pixel(0, 0), Some(rgba(1, 1, 1, 1)));
}

#[test]
fn new_fills_every_pixel() {
    let img = Image::new(3, 4, rgba(10, 20, 30, 40)).unwrap();
    assert_eq!(img.pixels().len(), 12);
    assert!(img.pixels().iter().all(|&p| p == rgba(10, 20, 30, 40)));
    assert_eq!(img.as_bytes().len(), 48);
}
