//! The RGBA8 sRGB image both backends produce, with PNG input and output.

use std::io::Cursor;
use std::path::Path;

use typed_math::{Color, Srgba8};

use crate::error::ImageError;

/// Longest image side accepted, far above any GPU texture limit, small
/// enough that `width · height · 4` never overflows.
pub const MAX_IMAGE_SIDE: u32 = 1 << 15;

/// A `width × height` image of sRGB-encoded RGBA8 pixels (straight alpha),
/// row-major from the top-left — what an `Rgba8UnormSrgb` framebuffer
/// holds.
///
/// ```
/// use shaders::Image;
/// use typed_math::{Color, Srgba8};
/// let mut img = Image::new(4, 2, Color::<Srgba8>::new(0, 0, 0, 255)).unwrap();
/// *img.pixel_mut(3, 1).unwrap() = Color::<Srgba8>::new(255, 128, 0, 255);
/// let again = Image::decode_png(&img.encode_png().unwrap()).unwrap();
/// assert_eq!(again, img);
/// assert!(Image::new(0, 2, Color::<Srgba8>::TRANSPARENT).is_err());
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Image {
    width: u32,
    height: u32,
    pixels: Vec<Color<Srgba8>>,
}

fn check_size(width: u32, height: u32) -> Result<usize, ImageError> {
    if width == 0 || height == 0 || width > MAX_IMAGE_SIDE || height > MAX_IMAGE_SIDE {
        return Err(ImageError::InvalidSize { width, height });
    }
    Ok(width as usize * height as usize)
}

impl Image {
    /// An image filled with `fill`; both sides in `1..=MAX_IMAGE_SIDE`.
    pub fn new(width: u32, height: u32, fill: Color<Srgba8>) -> Result<Self, ImageError> {
        let n = check_size(width, height)?;
        Ok(Self {
            width,
            height,
            pixels: vec![fill; n],
        })
    }

    /// An image from its pixels, row-major from the top-left.
    pub fn from_pixels(
        width: u32,
        height: u32,
        pixels: Vec<Color<Srgba8>>,
    ) -> Result<Self, ImageError> {
        let n = check_size(width, height)?;
        if pixels.len() != n {
            return Err(ImageError::BufferLength {
                expected: n,
                actual: pixels.len(),
            });
        }
        Ok(Self {
            width,
            height,
            pixels,
        })
    }

    /// An image from tightly packed RGBA8 bytes.
    pub fn from_rgba8(width: u32, height: u32, bytes: &[u8]) -> Result<Self, ImageError> {
        let n = check_size(width, height)?;
        if bytes.len() != 4 * n {
            // Whole pixels rounded away from `n`: a length that is not a
            // multiple of 4 must not report the expected count.
            let actual = if bytes.len() < 4 * n {
                bytes.len() / 4
            } else {
                bytes.len().div_ceil(4)
            };
            return Err(ImageError::BufferLength {
                expected: n,
                actual,
            });
        }
        let pixels = bytes
            .chunks_exact(4)
            .map(|c| Color::<Srgba8>::new(c[0], c[1], c[2], c[3]))
            .collect();
        Ok(Self {
            width,
            height,
            pixels,
        })
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }
    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }
    /// The pixels, row-major from the top-left.
    pub fn pixels(&self) -> &[Color<Srgba8>] {
        &self.pixels
    }
    /// The pixels, mutable.
    pub fn pixels_mut(&mut self) -> &mut [Color<Srgba8>] {
        &mut self.pixels
    }
    /// The pixels as tightly packed RGBA8 bytes.
    pub fn as_bytes(&self) -> &[u8] {
        bytemuck::cast_slice(&self.pixels)
    }
    /// The pixel at column `x`, row `y`, or `None` outside the image.
    pub fn pixel(&self, x: u32, y: u32) -> Option<Color<Srgba8>> {
        (x < self.width && y < self.height).then(|| self.pixels[self.index(x, y)])
    }
    /// The pixel at column `x`, row `y`, mutable.
    pub fn pixel_mut(&mut self, x: u32, y: u32) -> Option<&mut Color<Srgba8>> {
        let i = self.index(x, y);
        (x < self.width && y < self.height).then(move || &mut self.pixels[i])
    }
    fn index(&self, x: u32, y: u32) -> usize {
        y as usize * self.width as usize + x as usize
    }

    /// Encodes as an 8-bit RGBA PNG tagged sRGB.
    pub fn encode_png(&self) -> Result<Vec<u8>, ImageError> {
        let png_err = |e: png::EncodingError| ImageError::Png {
            path: None,
            message: e.to_string(),
        };
        let mut out = Vec::new();
        let mut encoder = png::Encoder::new(&mut out, self.width, self.height);
        encoder.set_color(png::ColorType::Rgba);
        encoder.set_depth(png::BitDepth::Eight);
        encoder.set_source_srgb(png::SrgbRenderingIntent::Perceptual);
        let mut writer = encoder.write_header().map_err(png_err)?;
        writer.write_image_data(self.as_bytes()).map_err(png_err)?;
        writer.finish().map_err(png_err)?;
        Ok(out)
    }

    /// Decodes a PNG of any colour type and bit depth into RGBA8. Pixel
    /// values are taken as sRGB-encoded (gamma chunks are not applied).
    pub fn decode_png(bytes: &[u8]) -> Result<Self, ImageError> {
        let png_err = |e: png::DecodingError| ImageError::Png {
            path: None,
            message: e.to_string(),
        };
        let mut decoder = png::Decoder::new(Cursor::new(bytes));
        decoder.set_transformations(png::Transformations::EXPAND | png::Transformations::STRIP_16);
        let mut reader = decoder.read_info().map_err(png_err)?;
        // Refuse over-large sizes from the header, before allocating.
        let (width, height) = reader.info().size();
        check_size(width, height)?;
        let size = reader.output_buffer_size().ok_or_else(|| ImageError::Png {
            path: None,
            message: "image too large to decode".into(),
        })?;
        let mut buf = vec![0; size];
        let info = reader.next_frame(&mut buf).map_err(png_err)?;
        check_size(info.width, info.height)?;
        let data = &buf[..info.buffer_size()];
        let line = info.line_size;
        let channels = match info.color_type {
            png::ColorType::Grayscale => 1,
            png::ColorType::GrayscaleAlpha => 2,
            png::ColorType::Rgb => 3,
            png::ColorType::Rgba => 4,
            png::ColorType::Indexed => {
                return Err(ImageError::Png {
                    path: None,
                    message: "palette was not expanded".into(),
                });
            }
        };
        let mut pixels = Vec::with_capacity(info.width as usize * info.height as usize);
        for row in data.chunks_exact(line) {
            for px in row[..info.width as usize * channels].chunks_exact(channels) {
                let [r, g, b, a] = match *px {
                    [l] => [l, l, l, 255],
                    [l, a] => [l, l, l, a],
                    [r, g, b] => [r, g, b, 255],
                    [r, g, b, a] => [r, g, b, a],
                    _ => unreachable!("chunks_exact yields `channels` bytes"),
                };
                pixels.push(Color::<Srgba8>::new(r, g, b, a));
            }
        }
        Self::from_pixels(info.width, info.height, pixels)
    }

    /// Writes the image as a PNG file.
    pub fn save_png(&self, path: impl AsRef<Path>) -> Result<(), ImageError> {
        let path = path.as_ref();
        let bytes = self.encode_png().map_err(|e| with_path(e, path))?;
        std::fs::write(path, bytes).map_err(|source| ImageError::Io {
            path: path.to_owned(),
            source,
        })
    }

    /// Reads a PNG file.
    pub fn load_png(path: impl AsRef<Path>) -> Result<Self, ImageError> {
        let path = path.as_ref();
        let bytes = std::fs::read(path).map_err(|source| ImageError::Io {
            path: path.to_owned(),
            source,
        })?;
        Self::decode_png(&bytes).map_err(|e| with_path(e, path))
    }
}

fn with_path(e: ImageError, path: &Path) -> ImageError {
    match e {
        ImageError::Png { message, .. } => ImageError::Png {
            path: Some(path.to_owned()),
            message,
        },
        other => other,
    }
}
