//! The RGBA8 sRGB image both backends produce, with PNG input and output.

use std::io::Cursor;
use std::path::Path;

use typed_math::{Color, Srgba8};

use crate::error::{ImageError, SizeProblem};
use crate::limits::DecodeLimits;
pub use crate::limits::MAX_IMAGE_SIDE;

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

/// Checks `width × height` against a side limit (named `limit` in the
/// error) and returns the pixel count.
pub(crate) fn check_side(
    width: u32,
    height: u32,
    max: u32,
    limit: &'static str,
) -> Result<usize, ImageError> {
    let problem = if width == 0 || height == 0 {
        SizeProblem::ZeroSide
    } else if width > max || height > max {
        SizeProblem::SideTooLong { max, limit }
    } else {
        return Ok(width as usize * height as usize);
    };
    Err(ImageError::InvalidSize {
        width,
        height,
        problem,
    })
}

fn check_size(width: u32, height: u32) -> Result<usize, ImageError> {
    check_side(width, height, MAX_IMAGE_SIDE, "MAX_IMAGE_SIDE")
}

/// An empty vector with room for `n` items of a `width × height` image or
/// texture, or [`ImageError::OutOfMemory`] instead of an abort.
pub(crate) fn try_with_capacity<T>(
    n: usize,
    width: u32,
    height: u32,
) -> Result<Vec<T>, ImageError> {
    let mut v = Vec::new();
    v.try_reserve_exact(n)
        .map_err(|_| ImageError::OutOfMemory {
            width,
            height,
            bytes: (n as u64).saturating_mul(size_of::<T>() as u64),
        })?;
    Ok(v)
}

impl Image {
    /// An image filled with `fill`; both sides in `1..=MAX_IMAGE_SIDE`.
    pub fn new(width: u32, height: u32, fill: Color<Srgba8>) -> Result<Self, ImageError> {
        let n = check_size(width, height)?;
        let mut pixels = try_with_capacity(n, width, height)?;
        pixels.resize(n, fill);
        Ok(Self {
            width,
            height,
            pixels,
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
        let mut pixels = try_with_capacity(n, width, height)?;
        pixels.extend(
            bytes
                .chunks_exact(4)
                .map(|c| Color::<Srgba8>::new(c[0], c[1], c[2], c[3])),
        );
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
    /// Makes the image `width × height`, keeping its memory where it is
    /// large enough: the pixels that fit keep their values, new ones are
    /// transparent. For renderers that draw frame after frame into one
    /// image ([`Backend::render_into`](crate::Backend::render_into)).
    ///
    /// ```
    /// use shaders::Image;
    /// use typed_math::{Color, Srgba8};
    /// let mut img = Image::new(4, 4, Color::<Srgba8>::TRANSPARENT).unwrap();
    /// img.resize(2, 8).unwrap();
    /// assert_eq!((img.width(), img.height(), img.pixels().len()), (2, 8, 16));
    /// assert!(img.resize(0, 8).is_err());
    /// ```
    pub fn resize(&mut self, width: u32, height: u32) -> Result<(), ImageError> {
        let n = check_size(width, height)?;
        if let Some(more) = n.checked_sub(self.pixels.len()) {
            self.pixels
                .try_reserve_exact(more)
                .map_err(|_| ImageError::OutOfMemory {
                    width,
                    height,
                    bytes: (n as u64).saturating_mul(size_of::<Color<Srgba8>>() as u64),
                })?;
        }
        self.pixels.resize(n, Color::<Srgba8>::TRANSPARENT);
        (self.width, self.height) = (width, height);
        Ok(())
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
    /// The pixels as tightly packed RGBA8 bytes, mutable (a backend fills
    /// an [`Image::new`] this way, without a second buffer).
    pub fn as_bytes_mut(&mut self) -> &mut [u8] {
        srgba8_bytes_mut(&mut self.pixels)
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

    /// Decodes a PNG of any colour type and bit depth into RGBA8, within
    /// the default [`DecodeLimits`] (see the [limit table](crate::limits)).
    /// Pixel values are taken as sRGB-encoded (gamma chunks are not
    /// applied).
    pub fn decode_png(bytes: &[u8]) -> Result<Self, ImageError> {
        Self::decode_png_with(bytes, &DecodeLimits::default())
    }

    /// Decodes a PNG within `limits`: the size in the header is checked
    /// before any pixel memory is allocated, and that allocation (exactly
    /// `4 · width · height` bytes, expanded in place) is fallible.
    pub fn decode_png_with(bytes: &[u8], limits: &DecodeLimits) -> Result<Self, ImageError> {
        let png_err = |e: png::DecodingError| ImageError::Png {
            path: None,
            message: e.to_string(),
        };
        check_palette_chunks(bytes)?;
        let mut decoder = png::Decoder::new_with_limits(
            Cursor::new(bytes),
            png::Limits {
                bytes: limits.max_decoder_bytes,
            },
        );
        decoder.set_transformations(png::Transformations::EXPAND | png::Transformations::STRIP_16);
        let mut reader = decoder.read_info().map_err(png_err)?;
        // Refuse over-large sizes from the header, before allocating.
        let (width, height) = reader.info().size();
        let n = check_limits(width, height, limits)?;
        let size = reader.output_buffer_size().ok_or_else(|| ImageError::Png {
            path: None,
            message: "image too large to decode".into(),
        })?;
        // EXPAND and STRIP_16 leave at most 4 bytes a pixel, so the decoded
        // frame fits in the pixels it becomes.
        if size > 4 * n {
            return Err(ImageError::Png {
                path: None,
                message: format!("decoded frame of {size} bytes exceeds 4 bytes a pixel"),
            });
        }
        let mut pixels = try_with_capacity(n, width, height)?;
        pixels.resize(n, Color::<Srgba8>::TRANSPARENT);
        let buf: &mut [u8] = srgba8_bytes_mut(&mut pixels);
        let info = reader.next_frame(&mut buf[..size]).map_err(png_err)?;
        if (info.width, info.height) != (width, height) {
            return Err(ImageError::Png {
                path: None,
                message: format!(
                    "frame is {}×{}, the header says {width}×{height}",
                    info.width, info.height
                ),
            });
        }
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
        let (w, line) = (width as usize, info.line_size);
        if line < w * channels || line * height as usize > size {
            return Err(ImageError::Png {
                path: None,
                message: format!("decoded rows of {line} bytes are too short"),
            });
        }
        // Expand in place from the last pixel back: pixel `i` is written to
        // bytes `4i..4i + 4`, at or after where its source bytes (at
        // `row · line + col · channels`) lie, so no source is overwritten
        // before it is read.
        for i in (0..n).rev() {
            let src = (i / w) * line + (i % w) * channels;
            let [r, g, b, a] = match channels {
                1 => [buf[src], buf[src], buf[src], 255],
                2 => [buf[src], buf[src], buf[src], buf[src + 1]],
                3 => [buf[src], buf[src + 1], buf[src + 2], 255],
                _ => [buf[src], buf[src + 1], buf[src + 2], buf[src + 3]],
            };
            buf[4 * i..4 * i + 4].copy_from_slice(&[r, g, b, a]);
        }
        Self::from_pixels(width, height, pixels)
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

/// Refuses `PLTE` chunks that are not 1 to 256 whole RGB entries: the
/// `png` crate (0.18.1) checks only that a palette is 3 to 768 bytes, and
/// its palette expansion slices past the end of one that is not a multiple
/// of 3 and panics (found by `tests/fuzz.rs`).
fn check_palette_chunks(bytes: &[u8]) -> Result<(), ImageError> {
    let mut rest = bytes.get(8..).unwrap_or_default();
    while let Some(header) = rest.get(..8) {
        let len = u32::from_be_bytes([header[0], header[1], header[2], header[3]]) as usize;
        match &header[4..8] {
            b"PLTE" if len == 0 || !len.is_multiple_of(3) || len > 3 * 256 => {
                return Err(ImageError::Png {
                    path: None,
                    message: format!(
                        "PLTE chunk of {len} bytes: a palette is 1 to 256 RGB entries of 3 bytes"
                    ),
                });
            }
            b"IEND" => break,
            _ => {}
        }
        // Length, type, data, CRC; a malformed length is the decoder's to report.
        match len.checked_add(12).and_then(|n| rest.get(n..)) {
            Some(next) => rest = next,
            None => break,
        }
    }
    Ok(())
}

/// Checks a PNG header's size against `limits`; returns the pixel count.
fn check_limits(width: u32, height: u32, limits: &DecodeLimits) -> Result<usize, ImageError> {
    let (max, limit) = if limits.max_side < MAX_IMAGE_SIDE {
        (limits.max_side, "DecodeLimits::max_side")
    } else {
        (MAX_IMAGE_SIDE, "MAX_IMAGE_SIDE")
    };
    let n = check_side(width, height, max, limit)?;
    if n as u64 > limits.max_pixels {
        return Err(ImageError::InvalidSize {
            width,
            height,
            problem: SizeProblem::TooManyPixels {
                max: limits.max_pixels,
                limit: "DecodeLimits::max_pixels",
            },
        });
    }
    Ok(n)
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

/// The bytes of sRGB8 pixels, mutable: through the colour's transparent
/// wrapper of its `[u8; 4]` storage (tagged colours are not `Pod`, so that
/// no byte cast changes their colour space).
fn srgba8_bytes_mut(pixels: &mut [Color<Srgba8>]) -> &mut [u8] {
    <Color<Srgba8> as bytemuck::TransparentWrapper<[u8; 4]>>::peel_slice_mut(pixels)
        .as_flattened_mut()
}
