//! Text in a scene: screen-space strings from an 8×8 bitmap font (the
//! `font8x8` crate's public-domain IBM VGA glyphs), drawn by both backends
//! through the ordinary pipeline as alpha-blended quads.
//!
//! Positions are framebuffer pixels (origin top-left, +y down); each font
//! pixel covers `scale × scale` pixels, and glyph quads sit on whole pixels,
//! so the glyphs are crisp and both backends cover the same pixels. Add text
//! instances after the 3D ones: they draw in front of them (depth 0, not
//! written).
//!
//! ```
//! use std::sync::Arc;
//! use shaders::text::{Label, font_atlas, label_mesh};
//! use shaders::{Camera, Instance, Material, Scene};
//! use typed_math::{degs, linear_rgba, Mat4, Point2, Point3};
//!
//! let camera = Camera::look_at(Point3::new(0.0, 0.0, 3.0), Point3::ORIGIN, degs(45.0), 320, 240)?;
//! let mut scene = Scene::new(camera);
//! let label = Label::new("frame 16.7 ms", Point2::new(4.0, 4.0), 2, linear_rgba(1.0, 1.0, 0.2, 1.0));
//! scene.add(Instance {
//!     mesh: Arc::new(label_mesh(&[label])?),
//!     transform: Mat4::IDENTITY,
//!     material: Material::text(Arc::new(font_atlas()?), 320, 240),
//! });
//! assert!(scene.validate().is_ok());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use std::sync::Arc;

use font8x8::legacy::BASIC_LEGACY;
use typed_math::{Color, LinearRgba, Normal3, Point2, Point3, Screen, Srgba8};

use crate::error::{ImageError, MeshError};
use crate::image::Image;
use crate::mesh::Mesh;
use crate::scene::{Blend, Material};
use crate::shading::text::{Shader, TextParams};
use crate::texture::{AddressMode, FilterMode, Texture};

/// Glyph side in font pixels.
pub const GLYPH: u32 = 8;
/// Glyphs per atlas row (the atlas holds the 128 ASCII codes, 16 × 8).
const ATLAS_COLUMNS: u32 = 16;
const ATLAS_ROWS: u32 = 8;

/// One string on the screen.
#[derive(Clone, Debug, PartialEq)]
pub struct Label {
    /// The text: ASCII; other characters are drawn as `?`, `\n` starts a
    /// new line.
    pub text: String,
    /// Top-left corner of the first glyph, in framebuffer pixels.
    pub position: Point2<Screen>,
    /// Framebuffer pixels per font pixel (≥ 1): glyphs are `8 · scale`
    /// pixels tall.
    pub scale: u32,
    /// Colour (linear, straight alpha).
    pub color: Color<LinearRgba>,
}

impl Label {
    /// A label of `text` at `position` (rounded to whole pixels).
    pub fn new(
        text: impl Into<String>,
        position: Point2<Screen>,
        scale: u32,
        color: Color<LinearRgba>,
    ) -> Self {
        Self {
            text: text.into(),
            position,
            scale,
            color,
        }
    }
}

/// The code of the glyph drawn for `c`: ASCII as itself, anything else as
/// `?`.
pub fn glyph_code(c: char) -> u32 {
    if c.is_ascii() { c as u32 } else { '?' as u32 }
}

/// Whether font pixel (`col`, `row`) of the glyph drawn for `c` is set
/// (`col` from the left, `row` from the top, both below [`GLYPH`]). The one
/// reading of the font: the atlas and any code that draws glyphs itself
/// (the `examples` crate's image labels) use it.
pub fn glyph_pixel(c: char, col: u32, row: u32) -> bool {
    let rows = BASIC_LEGACY[glyph_code(c) as usize];
    // Bit 0 is the leftmost pixel of the row.
    col < GLYPH && row < GLYPH && rows[row as usize] & (1 << col) != 0
}

/// The font atlas: the 128 ASCII glyphs in a 16 × 8 grid of 8 × 8 cells,
/// white with the glyph's coverage (0 or 1) in alpha; nearest filtering.
pub fn font_atlas() -> Result<Texture, ImageError> {
    let (w, h) = (ATLAS_COLUMNS * GLYPH, ATLAS_ROWS * GLYPH);
    let clear = Color::<Srgba8>::new(255, 255, 255, 0);
    let mut image = Image::new(w, h, clear)?;
    let pixels = image.pixels_mut();
    for code in 0..ATLAS_COLUMNS * ATLAS_ROWS {
        let (cx, cy) = (code % ATLAS_COLUMNS, code / ATLAS_COLUMNS);
        for row in 0..GLYPH {
            for col in 0..GLYPH {
                if glyph_pixel(char::from(code as u8), col, row) {
                    let (x, y) = (cx * GLYPH + col, cy * GLYPH + row);
                    pixels[(y * w + x) as usize] = Color::<Srgba8>::new(255, 255, 255, 255);
                }
            }
        }
    }
    Texture::new(image, FilterMode::Nearest, AddressMode::ClampToEdge)
}

/// The glyph quads of `labels`, positions in framebuffer pixels (draw with
/// an identity transform and [`Material::text`]). Labels with a scale of 0
/// or a non-finite position or colour are skipped; at most
/// [`MAX_GLYPHS`] glyphs in all (an error beyond, so memory stays bounded).
pub fn label_mesh(labels: &[Label]) -> Result<Mesh, MeshError> {
    let glyphs: usize = labels.iter().map(|l| l.text.chars().count()).sum();
    if glyphs > MAX_GLYPHS {
        return Err(MeshError::InvalidParameter(format!(
            "{glyphs} glyphs of text: at most {MAX_GLYPHS} per mesh"
        )));
    }
    let mut positions = Vec::with_capacity(4 * glyphs);
    let mut uvs = Vec::with_capacity(4 * glyphs);
    let mut colors = Vec::with_capacity(4 * glyphs);
    let mut triangles = Vec::with_capacity(2 * glyphs);
    for label in labels {
        let ok = label.scale > 0 && label.position.is_finite() && label.color.is_finite();
        if !ok {
            continue;
        }
        let size = (GLYPH * label.scale) as f32;
        let origin = label.position.to_glam().round();
        let (mut col, mut line) = (0u32, 0u32);
        for c in label.text.chars() {
            if c == '\n' {
                (col, line) = (0, line + 1);
                continue;
            }
            let code = glyph_code(c);
            let (x0, y0) = (origin.x + col as f32 * size, origin.y + line as f32 * size);
            let (u0, v0) = (
                (code % ATLAS_COLUMNS) as f32 / ATLAS_COLUMNS as f32,
                (code / ATLAS_COLUMNS) as f32 / ATLAS_ROWS as f32,
            );
            let (du, dv) = (1.0 / ATLAS_COLUMNS as f32, 1.0 / ATLAS_ROWS as f32);
            // y grows downwards, so (x0, y0), (x0, y1), (x1, y1) is
            // counter-clockwise once flipped to NDC.
            let corners = [
                (x0, y0, u0, v0),
                (x0, y0 + size, u0, v0 + dv),
                (x0 + size, y0 + size, u0 + du, v0 + dv),
                (x0 + size, y0, u0 + du, v0),
            ];
            let base = positions.len() as u32;
            for (x, y, u, v) in corners {
                positions.push(Point3::new(x, y, 0.0));
                uvs.push(Point2::new(u, v));
                colors.push(label.color);
            }
            triangles.push([base, base + 1, base + 2]);
            triangles.push([base, base + 2, base + 3]);
            col += 1;
        }
    }
    let normals = vec![Normal3::new(0.0, 0.0, 1.0); positions.len()];
    Mesh::new(positions, triangles)?
        .with_normals(normals)?
        .with_uvs(uvs)?
        .with_colors(colors)
}

/// Most glyphs one [`label_mesh`] holds.
pub const MAX_GLYPHS: usize = 1 << 20;

impl Material {
    /// The material of a [`label_mesh`] in a `width × height` target: glyph
    /// coverage from `atlas` ([`font_atlas`]) in the labels' colours,
    /// blended over the image, in front of the 3D geometry.
    pub fn text(atlas: Arc<Texture>, width: u32, height: u32) -> Self {
        Material::custom::<Shader>(TextParams {
            width: width.max(1) as f32,
            height: height.max(1) as f32,
        })
        .with_texture(atlas)
        .with_blend(Blend::AlphaOver)
    }
}
