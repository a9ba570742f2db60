//! Text: glyph quads on whole pixels with atlas coordinates of the right
//! glyph, the atlas holds the font, and the text program's WGSL validates.

use shaders::Program;
use shaders::text::{GLYPH, Label, MAX_GLYPHS, font_atlas, label_mesh};
use typed_math::{Point2, linear_rgba};

#[test]
fn glyph_quads_sit_on_whole_pixels_in_reading_order() {
    let label = Label::new(
        "Ab\nc",
        Point2::new(10.4, 20.6),
        2,
        linear_rgba(1.0, 1.0, 1.0, 1.0),
    );
    let mesh = label_mesh(&[label]).unwrap();
    assert_eq!(
        mesh.triangles().len(),
        6,
        "three glyphs, the newline draws nothing"
    );
    let p: Vec<_> = mesh.positions().iter().map(|p| p.to_glam()).collect();
    // Rounded origin (10, 21); glyphs 16 px; 'c' on the second line.
    assert_eq!((p[0].x, p[0].y), (10.0, 21.0));
    assert_eq!((p[2].x, p[2].y), (26.0, 37.0));
    assert_eq!((p[4].x, p[4].y), (26.0, 21.0));
    assert_eq!((p[8].x, p[8].y), (10.0, 37.0));
    assert!(
        p.iter()
            .all(|v| v.x.fract() == 0.0 && v.y.fract() == 0.0 && v.z == 0.0)
    );
    // 'A' is code 65: column 1, row 4 of the 16 × 8 atlas.
    let uv = mesh.uvs()[0];
    assert_eq!((uv.x(), uv.y()), (1.0 / 16.0, 4.0 / 8.0));
}

#[test]
fn bad_labels_are_skipped_and_huge_text_is_an_error() {
    let white = linear_rgba(1.0, 1.0, 1.0, 1.0);
    let labels = [
        Label::new("x", Point2::new(f32::NAN, 0.0), 1, white),
        Label::new("y", Point2::new(0.0, 0.0), 0, white),
        Label::new("é", Point2::new(0.0, 0.0), 1, white),
    ];
    let mesh = label_mesh(&labels).unwrap();
    assert_eq!(
        mesh.triangles().len(),
        2,
        "only the non-ASCII glyph, drawn as '?'"
    );
    let huge = Label::new("a".repeat(MAX_GLYPHS + 1), Point2::new(0.0, 0.0), 1, white);
    assert!(
        label_mesh(&[huge])
            .unwrap_err()
            .to_string()
            .contains("glyphs")
    );
}

#[test]
fn the_atlas_holds_the_font() {
    let atlas = font_atlas().unwrap();
    let img = atlas.image();
    assert_eq!((img.width(), img.height()), (16 * GLYPH, 8 * GLYPH));
    let covered = |code: u32| {
        let (cx, cy) = (code % 16 * GLYPH, code / 16 * GLYPH);
        (0..GLYPH * GLYPH)
            .filter(|i| {
                img.pixels()[((cy + i / GLYPH) * img.width() + cx + i % GLYPH) as usize].a() == 255
            })
            .count()
    };
    assert_eq!(covered(' ' as u32), 0);
    assert!(covered('A' as u32) > 10);
    assert!(covered('#' as u32) > covered('.' as u32));
}

#[test]
fn the_text_program_validates() {
    let wgsl = shaders::shading::text::Shader::wgsl();
    shaders::program::validate_wgsl(&wgsl).unwrap_or_else(|e| panic!("{e}\n{wgsl}"));
}
