//! Text labels drawn straight into images (the diff tool's panels), with
//! the 8×8 bitmap font of [`shaders::text`] (the `font8x8` crate: MIT
//! licence; its glyphs are the public-domain IBM VGA font as transcribed by
//! Marcel Sondaar and Daniel Hepper). Text inside a scene goes through the
//! pipeline instead ([`shaders::text::label_mesh`]).

use shaders::Image;
use shaders::text::{GLYPH, glyph_pixel};
use typed_math::{Color, Srgba8};

/// Draws `text` (ASCII; other characters as `?`) with its top-left corner
/// at `(x, y)`, each font pixel `scale × scale` image pixels, in `color` on
/// a box of `background` one font pixel wider all round. Whatever falls
/// outside the image is clipped.
///
/// ```
/// use examples::label::draw_label;
/// use shaders::Image;
/// use typed_math::{Color, Srgba8};
/// let black = Color::<Srgba8>::new(0, 0, 0, 255);
/// let white = Color::<Srgba8>::new(255, 255, 255, 255);
/// let mut img = Image::new(40, 12, black).unwrap();
/// draw_label(&mut img, 1, 1, "CPU", 1, white, black);
/// assert!(img.pixels().contains(&white));
/// ```
pub fn draw_label(
    image: &mut Image,
    x: u32,
    y: u32,
    text: &str,
    scale: u32,
    color: Color<Srgba8>,
    background: Color<Srgba8>,
) {
    let scale = scale.max(1);
    let chars = text.chars().count() as u32;
    let (box_w, box_h) = ((chars * GLYPH + 2) * scale, (GLYPH + 2) * scale);
    for py in y..y.saturating_add(box_h) {
        for px in x..x.saturating_add(box_w) {
            if let Some(p) = image.pixel_mut(px, py) {
                *p = background;
            }
        }
    }
    for (i, c) in text.chars().enumerate() {
        let gx = x + (1 + i as u32 * GLYPH) * scale;
        let gy = y + scale;
        for row in 0..GLYPH {
            for col in 0..GLYPH {
                if !glyph_pixel(c, col, row) {
                    continue;
                }
                for dy in 0..scale {
                    for dx in 0..scale {
                        let (px, py) = (gx + col * scale + dx, gy + row * scale + dy);
                        if let Some(p) = image.pixel_mut(px, py) {
                            *p = color;
                        }
                    }
                }
            }
        }
    }
}

/// A label scale that reads well on an image `height` pixels tall: 1 up to
/// 240 pixels, then one more per 240.
pub fn scale_for(height: u32) -> u32 {
    (height / 240).max(1)
}
