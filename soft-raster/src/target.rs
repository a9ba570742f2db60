//! Render targets: a colour buffer (sRGB RGBA8 or linear f32) and a depth
//! buffer, stored tile by tile so that tiles can be rendered in parallel
//! with plain safe slices. A multisampled target stores every sample's
//! colour and depth (sample `s` of a pixel right after sample `s − 1`) and
//! is resolved when read (see [`crate::msaa`]).

use rayon::prelude::*;
use shaders::{Image, ImageError};
use typed_math::{Color, LinearRgba, Srgba8};

use crate::error::DrawError;
use typed_math::srgb8_decode;

/// Side of a square screen tile in pixels.
pub const TILE: u32 = 64;
const TILE_PIXELS: usize = (TILE * TILE) as usize;

/// The colour encoding of a [`Target`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ColorFormat {
    /// 8-bit sRGB-encoded RGBA, like `Rgba8UnormSrgb`: shading and blending
    /// happen in linear light, values are encoded (rounded to nearest) on
    /// write and decoded on read.
    Rgba8Srgb,
    /// 32-bit float linear RGBA, like `Rgba32Float`.
    Rgba32Float,
    /// No colour buffer: draws test and write depth only, as a depth pass
    /// does (the CPU shadow maps). There is no colour to read: `color_at`
    /// and `sample_color_at` are `None` and `to_image` is transparent
    /// black.
    DepthOnly,
}

#[derive(Clone, Debug)]
pub(crate) enum ColorTiles {
    Srgb8(Vec<[u8; 4]>),
    Linear(Vec<[f32; 4]>),
    None,
}

/// A colour + depth render target of `width × height` pixels, with 1 or 4
/// samples per pixel.
///
/// Depth is `Depth32Float`-like: cleared to 1.0 by default, tested with the
/// pipeline's compare function.
///
/// Memory: per sample, 4 bytes of colour (16 for
/// [`ColorFormat::Rgba32Float`], none for [`ColorFormat::DepthOnly`]) and
/// 4 of depth, for the target rounded up
/// to whole [`TILE`]s; sides are at most
/// [`MAX_IMAGE_SIDE`](shaders::image::MAX_IMAGE_SIDE), so at most
/// 4 × 20 bytes per pixel of such a square. Allocation failure is
/// [`DrawError::OutOfMemory`], not an abort.
///
/// [`clear`](Target::clear) writes nothing at once: each tile is cleared
/// by the thread that next draws into it (or when it is read), while the
/// tile is in that core's cache. A frame then passes over the target's
/// memory once instead of twice; the clear and the image copy were a
/// fifth of a 1080p frame of 2k triangles (perf, `peers` bench).
#[derive(Clone, Debug)]
pub struct Target {
    width: u32,
    height: u32,
    tiles_x: u32,
    tiles_y: u32,
    samples: u32,
    pub(crate) color: ColorTiles,
    pub(crate) depth: Vec<f32>,
    /// The last clear's values, for the tiles still `stale`.
    clear_value: TileClear,
    /// Per tile: not written since the last clear, so its memory is
    /// outdated and `clear_value` is its content.
    stale: Vec<bool>,
}

/// The values a cleared tile holds, as stored.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct TileClear {
    color: ClearColor,
    depth: f32,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum ClearColor {
    Srgb8([u8; 4]),
    Linear([f32; 4]),
    None,
}

/// A mutable view of one tile, handed to one rendering thread.
pub(crate) struct TileMut<'a> {
    /// Pixel rectangle of the tile, clipped to the target: [x0, x1) × [y0, y1).
    pub x0: u32,
    pub y0: u32,
    pub x1: u32,
    pub y1: u32,
    pub color: ColorTileMut<'a>,
    /// Samples per pixel; pixel `i`'s samples are `i · samples ..`.
    pub depth: &'a mut [f32],
    /// A clear this tile still owes (see [`TileMut::settle`]).
    pending: Option<TileClear>,
}

impl TileMut<'_> {
    /// Writes the clear the tile still owes, if any. Whoever takes tiles
    /// from [`Target::tiles_mut`] calls this before touching `color` or
    /// `depth`, on the thread that draws the tile.
    #[inline]
    pub(crate) fn settle(&mut self) {
        let Some(clear) = self.pending.take() else {
            return;
        };
        // `Target::clear` stores the colour in the target's own format.
        match (&mut self.color, clear.color) {
            (ColorTileMut::Srgb8(px), ClearColor::Srgb8(c)) => px.fill(c),
            (ColorTileMut::Linear(px), ClearColor::Linear(c)) => px.fill(c),
            _ => {}
        }
        self.depth.fill(clear.depth);
    }
}

pub(crate) enum ColorTileMut<'a> {
    Srgb8(&'a mut [[u8; 4]]),
    Linear(&'a mut [[f32; 4]]),
    /// A depth-only target: nothing to write.
    None,
}

/// Index of pixel (x, y) within its tile.
#[inline(always)]
pub(crate) fn in_tile(x: u32, y: u32) -> usize {
    ((y % TILE) * TILE + (x % TILE)) as usize
}

/// A stored sRGB RGBA8 sample in linear light.
#[inline]
fn srgb8_stored([r, g, b, a]: [u8; 4]) -> [f32; 4] {
    [
        srgb8_decode(r),
        srgb8_decode(g),
        srgb8_decode(b),
        a as f32 / 255.0,
    ]
}

/// A linear colour as the sRGB RGBA8 bytes the merge stage writes (the
/// same encoder, so cleared and drawn pixels round alike).
fn encode_pixel(c: Color<LinearRgba>) -> [u8; 4] {
    let enc = crate::merge::Srgb8Encoder::get();
    [
        enc.encode(c.r()),
        enc.encode(c.g()),
        enc.encode(c.b()),
        crate::merge::encode_unorm8(c.a()),
    ]
}

impl Target {
    /// A target of the given size and format, colour cleared to transparent
    /// black and depth to 1.0. Errors on a zero side or a side above
    /// [`shaders::image::MAX_IMAGE_SIDE`].
    pub fn new(width: u32, height: u32, format: ColorFormat) -> Result<Self, DrawError> {
        Self::with_samples(width, height, format, 1)
    }

    /// A target with `samples` samples per pixel: 1, or 4 for 4×
    /// multisampling at the Vulkan standard sample locations (see
    /// [`crate::msaa`]); other counts are [`DrawError::InvalidSamples`].
    /// Otherwise as [`new`](Target::new).
    ///
    /// ```
    /// use soft_raster::{ColorFormat, DrawError, Target};
    /// let t = Target::with_samples(64, 48, ColorFormat::Rgba8Srgb, 4).unwrap();
    /// assert_eq!(t.samples(), 4);
    /// assert_eq!(
    ///     Target::with_samples(64, 48, ColorFormat::Rgba8Srgb, 2).unwrap_err(),
    ///     DrawError::InvalidSamples { samples: 2 }
    /// );
    /// ```
    pub fn with_samples(
        width: u32,
        height: u32,
        format: ColorFormat,
        samples: u32,
    ) -> Result<Self, DrawError> {
        let max = shaders::image::MAX_IMAGE_SIDE;
        if width == 0 || height == 0 || width > max || height > max {
            return Err(DrawError::InvalidTargetSize { width, height });
        }
        if !matches!(samples, 1 | 4) {
            return Err(DrawError::InvalidSamples { samples });
        }
        let (tiles_x, tiles_y) = (width.div_ceil(TILE), height.div_ceil(TILE));
        let n = ((tiles_x * tiles_y) as usize)
            .checked_mul(TILE_PIXELS * samples as usize)
            .ok_or(DrawError::OutOfMemory { width, height })?;
        // Large targets are gigabytes: ask for the memory instead of aborting.
        fn filled<T: Clone>(
            n: usize,
            value: T,
            width: u32,
            height: u32,
        ) -> Result<Vec<T>, DrawError> {
            let mut v = Vec::new();
            v.try_reserve_exact(n)
                .map_err(|_| DrawError::OutOfMemory { width, height })?;
            v.resize(n, value);
            Ok(v)
        }
        let color = match format {
            ColorFormat::Rgba8Srgb => ColorTiles::Srgb8(filled(n, [0; 4], width, height)?),
            ColorFormat::Rgba32Float => ColorTiles::Linear(filled(n, [0.0; 4], width, height)?),
            ColorFormat::DepthOnly => ColorTiles::None,
        };
        let clear_value = TileClear {
            color: match color {
                ColorTiles::Srgb8(_) => ClearColor::Srgb8([0; 4]),
                ColorTiles::Linear(_) => ClearColor::Linear([0.0; 4]),
                ColorTiles::None => ClearColor::None,
            },
            depth: 1.0,
        };
        Ok(Self {
            width,
            height,
            tiles_x,
            tiles_y,
            samples,
            color,
            depth: filled(n, 1.0, width, height)?,
            clear_value,
            stale: vec![false; (tiles_x * tiles_y) as usize],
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
    /// Samples per pixel (1 or 4).
    pub fn samples(&self) -> u32 {
        self.samples
    }
    /// The colour format.
    pub fn format(&self) -> ColorFormat {
        match self.color {
            ColorTiles::Srgb8(_) => ColorFormat::Rgba8Srgb,
            ColorTiles::Linear(_) => ColorFormat::Rgba32Float,
            ColorTiles::None => ColorFormat::DepthOnly,
        }
    }
    pub(crate) fn tiles_x(&self) -> u32 {
        self.tiles_x
    }
    pub(crate) fn tile_count(&self) -> usize {
        (self.tiles_x * self.tiles_y) as usize
    }

    /// Fills the colour buffer with `color` (encoded for sRGB targets) and
    /// the depth buffer with `depth`.
    /// A NaN depth clears to 1.0; others are clamped to [0, 1].
    ///
    /// ```
    /// use soft_raster::{ColorFormat, Target};
    /// use typed_math::linear_rgba;
    /// let mut t = Target::new(100, 70, ColorFormat::Rgba8Srgb).unwrap();
    /// t.clear(linear_rgba(1.0, 0.0, 0.0, 1.0), 0.25);
    /// assert_eq!(t.depth_at(99, 69), Some(0.25));
    /// assert_eq!(t.to_image().unwrap().pixel(0, 0).unwrap().to_array(), [255, 0, 0, 255]);
    /// ```
    pub fn clear(&mut self, color: Color<LinearRgba>, depth: f32) {
        let depth = if depth.is_nan() {
            1.0
        } else {
            depth.clamp(0.0, 1.0)
        };
        let color = match &self.color {
            ColorTiles::Srgb8(_) => ClearColor::Srgb8(encode_pixel(color)),
            ColorTiles::Linear(_) => ClearColor::Linear(color.to_array()),
            ColorTiles::None => ClearColor::None,
        };
        self.clear_value = TileClear { color, depth };
        self.stale.fill(true);
    }

    /// Writes every clear the tiles still owe (for code that writes the
    /// buffers directly instead of through [`tiles_mut`](Target::tiles_mut)).
    pub(crate) fn settle(&mut self) {
        for mut tile in self.tiles_mut() {
            tile.settle();
        }
    }

    /// The depth buffer with every clear written, to be exchanged for
    /// another of the same length (the shadow pass hands it to its
    /// [`ShadowMaps`](shaders::ShadowMaps) layer, which shares the layout:
    /// tiles of [`TILE`]², row-major, for one sample per pixel).
    pub(crate) fn settled_depth_mut(&mut self) -> &mut Vec<f32> {
        self.settle();
        &mut self.depth
    }

    /// Whether the sample at storage index `i` still holds the last clear
    /// (its tile was not written since).
    #[inline]
    pub(crate) fn is_stale(&self, i: usize) -> bool {
        self.stale[i / (TILE_PIXELS * self.samples as usize)]
    }

    /// The storage index of pixel (x, y)'s first sample.
    pub(crate) fn offset(&self, x: u32, y: u32) -> usize {
        let tile = (y / TILE) * self.tiles_x + x / TILE;
        (tile as usize * TILE_PIXELS + in_tile(x, y)) * self.samples as usize
    }

    /// The stored colour at storage index `i`, in linear light.
    fn stored_color(&self, i: usize) -> [f32; 4] {
        if self.is_stale(i) {
            return match self.clear_value.color {
                ClearColor::Srgb8(c) => srgb8_stored(c),
                ClearColor::Linear(c) => c,
                ClearColor::None => [0.0; 4],
            };
        }
        match &self.color {
            ColorTiles::Srgb8(px) => srgb8_stored(px[i]),
            ColorTiles::Linear(px) => px[i],
            ColorTiles::None => [0.0; 4],
        }
    }

    /// The colour at pixel (x, y) in linear light (for a multisampled
    /// target the resolved colour: the average of its samples in linear
    /// light), or `None` outside.
    pub fn color_at(&self, x: u32, y: u32) -> Option<Color<LinearRgba>> {
        if x >= self.width || y >= self.height || matches!(self.color, ColorTiles::None) {
            return None;
        }
        let i = self.offset(x, y);
        let n = self.samples as usize;
        let c = crate::msaa::resolve((0..n).map(|s| self.stored_color(i + s)), n);
        Some(Color::<LinearRgba>::from_array(c))
    }

    /// The colour of sample `sample` of pixel (x, y) in linear light, or
    /// `None` outside the target or past its sample count.
    pub fn sample_color_at(&self, x: u32, y: u32, sample: u32) -> Option<Color<LinearRgba>> {
        let has_color = !matches!(self.color, ColorTiles::None);
        (x < self.width && y < self.height && sample < self.samples && has_color).then(|| {
            Color::<LinearRgba>::from_array(self.stored_color(self.offset(x, y) + sample as usize))
        })
    }

    /// The depth at pixel (x, y) (of its first sample in a multisampled
    /// target), or `None` outside.
    pub fn depth_at(&self, x: u32, y: u32) -> Option<f32> {
        (x < self.width && y < self.height).then(|| self.stored_depth(self.offset(x, y)))
    }

    /// The depth of sample `sample` of pixel (x, y), or `None` outside the
    /// target or past its sample count.
    pub fn sample_depth_at(&self, x: u32, y: u32, sample: u32) -> Option<f32> {
        (x < self.width && y < self.height && sample < self.samples)
            .then(|| self.stored_depth(self.offset(x, y) + sample as usize))
    }

    /// The depth at storage index `i`.
    #[inline]
    pub(crate) fn stored_depth(&self, i: usize) -> f32 {
        if self.is_stale(i) {
            self.clear_value.depth
        } else {
            self.depth[i]
        }
    }

    /// The colour buffer as an RGBA8 sRGB image (linear targets are encoded,
    /// rounding to nearest; multisampled targets are resolved in linear
    /// light first).
    /// Too little memory for the image is
    /// [`ImageError::OutOfMemory`](shaders::ImageError::OutOfMemory), not
    /// an abort.
    pub fn to_image(&self) -> Result<Image, ImageError> {
        let (width, height) = (self.width, self.height);
        let n = width as usize * height as usize;
        // Filled run by run below, not first with a placeholder: the fill
        // was a pass over the image's memory of its own.
        let mut pixels = Vec::new();
        pixels
            .try_reserve_exact(n)
            .map_err(|_| ImageError::OutOfMemory {
                width,
                height,
                bytes: (n as u64).saturating_mul(size_of::<Color<Srgba8>>() as u64),
            })?;
        self.pixel_runs(|run| match run {
            PixelRun::Copy(p) => pixels.extend_from_slice(p),
            PixelRun::Repeat(p, count) => pixels.extend(core::iter::repeat_n(p, count)),
        });
        Image::from_pixels(width, height, pixels)
    }

    /// [`to_image`](Target::to_image) into `image`, resized to the target
    /// and keeping its memory: a renderer drawing frame after frame into
    /// one image pays no allocation and no fresh pages per frame.
    ///
    /// Rows are written in parallel, on the current rayon pool (the
    /// rasterizer's, from [`SoftBackend`](crate::SoftBackend)): a frame's
    /// copy is memory-bound, and one core's bandwidth made it about a tenth
    /// of a 1080p frame.
    pub fn write_image(&self, image: &mut Image) -> Result<(), ImageError> {
        image.resize(self.width, self.height)?;
        // Targets have no zero side (`Target::with_samples`); `max` keeps
        // the chunk size valid regardless.
        let width = (self.width as usize).max(1);
        image
            .pixels_mut()
            .par_chunks_mut(width)
            .with_min_len(ROWS_PER_JOB)
            .enumerate()
            .for_each(|(y, row)| {
                let mut at = 0;
                self.row_runs(y as u32, |run| {
                    let count = match run {
                        PixelRun::Copy(p) => p.len(),
                        PixelRun::Repeat(_, count) => count,
                    };
                    // The runs cover the row exactly; `get_mut` keeps a
                    // mistake from panicking.
                    if let Some(dst) = row.get_mut(at..at + count) {
                        match run {
                            PixelRun::Copy(p) => dst.copy_from_slice(p),
                            PixelRun::Repeat(p, _) => dst.fill(p),
                        }
                    }
                    at += count;
                });
            });
        Ok(())
    }

    /// The image's pixels in row-major order, as runs handed to `sink`.
    fn pixel_runs(&self, mut sink: impl FnMut(PixelRun<'_>)) {
        for y in 0..self.height {
            self.row_runs(y, &mut sink);
        }
    }

    /// Row `y` of the image, as runs handed to `sink`.
    fn row_runs(&self, y: u32, mut sink: impl FnMut(PixelRun<'_>)) {
        let width = self.width;
        let srgba = |[r, g, b, a]: [u8; 4]| Color::<Srgba8>::new(r, g, b, a);
        if let ColorTiles::None = self.color {
            // No colour buffer (see `ColorFormat::DepthOnly`).
            sink(PixelRun::Repeat(
                Color::<Srgba8>::TRANSPARENT,
                width as usize,
            ));
            return;
        }
        if let (1, ColorTiles::Srgb8(px)) = (self.samples, &self.color) {
            // One sample, stored as the output bytes: copy each tile's row
            // runs (contiguous within a tile), no per-pixel dispatch. The
            // per-pixel path below was 2–3× slower here (perf, peers bench).
            let clear = match self.clear_value.color {
                ClearColor::Srgb8(c) => c,
                ClearColor::Linear(_) | ClearColor::None => [0; 4],
            };
            for x0 in (0..width).step_by(TILE as usize) {
                let run = (TILE.min(width - x0)) as usize;
                let from = self.offset(x0, y);
                if self.is_stale(from) {
                    sink(PixelRun::Repeat(srgba(clear), run));
                } else {
                    // The stored bytes are the pixels: a memcpy.
                    sink(PixelRun::Copy(Color::<Srgba8>::slice_from_storage(
                        &px[from..][..run],
                    )));
                }
            }
        } else if let ColorTiles::Srgb8(px) = &self.color {
            // Several samples stored as bytes: per tile row, the resolve of
            // each pixel into a run (a stale tile's pixels are all the
            // clear's resolve). Per pixel through `color_at` this was a
            // fifth of the 4× showcase frame into an image (a division per
            // sample for the staleness test, a call per pixel).
            let n = self.samples as usize;
            let mut resolved = [Color::<Srgba8>::TRANSPARENT; TILE as usize];
            for x0 in (0..width).step_by(TILE as usize) {
                let run = (TILE.min(width - x0)) as usize;
                let from = self.offset(x0, y);
                if self.is_stale(from) {
                    let p = encode_pixel(self.color_at(x0, y).expect("inside"));
                    sink(PixelRun::Repeat(srgba(p), run));
                    continue;
                }
                let samples = &px[from..from + run * n];
                for (out, pixel) in resolved.iter_mut().zip(samples.chunks_exact(n)) {
                    let c = crate::msaa::resolve(pixel.iter().map(|&p| srgb8_stored(p)), n);
                    *out = srgba(encode_pixel(Color::<LinearRgba>::from_array(c)));
                }
                sink(PixelRun::Copy(&resolved[..run]));
            }
        } else {
            for x in 0..width {
                let i = self.offset(x, y);
                let p = match &self.color {
                    ColorTiles::Srgb8(px) if self.samples == 1 && !self.is_stale(i) => px[i],
                    ColorTiles::Linear(px) if self.samples == 1 && !self.is_stale(i) => {
                        encode_pixel(Color::<LinearRgba>::from_array(px[i]))
                    }
                    _ => encode_pixel(self.color_at(x, y).expect("inside")),
                };
                sink(PixelRun::Repeat(srgba(p), 1));
            }
        }
    }

    /// Splits the target into independent mutable tiles, in tile order.
    ///
    /// A tile that still owes the last clear carries it: the caller must
    /// [`settle`](TileMut::settle) each tile before touching its pixels.
    pub(crate) fn tiles_mut(&mut self) -> Vec<TileMut<'_>> {
        self.tiles_mut_where(|_| true)
    }

    /// [`tiles_mut`](Target::tiles_mut) for a pass that writes only the
    /// tiles `drawn` accepts: the others keep owing their clear (they stay
    /// stale, and their pixels are read as the clear values) instead of
    /// having it written. A draw then pays no clear for the tiles it does
    /// not touch, nor does the resolve read them (most of a 1080p frame
    /// around a centred object).
    pub(crate) fn tiles_mut_where(&mut self, drawn: impl Fn(usize) -> bool) -> Vec<TileMut<'_>> {
        let (w, h, tx) = (self.width, self.height, self.tiles_x);
        let clear = self.clear_value;
        // Every stale tile drawn is handed out with its clear, so none of
        // those stays stale.
        let pending: Vec<Option<TileClear>> = self
            .stale
            .iter_mut()
            .enumerate()
            .map(|(t, stale)| (drawn(t) && core::mem::take(stale)).then_some(clear))
            .collect();
        let per_tile = TILE_PIXELS * self.samples as usize;
        let rect = move |t: usize| {
            let (x0, y0) = ((t as u32 % tx) * TILE, (t as u32 / tx) * TILE);
            (x0, y0, (x0 + TILE).min(w), (y0 + TILE).min(h))
        };
        fn split<'a>(
            colors: impl Iterator<Item = ColorTileMut<'a>>,
            depth: &'a mut [f32],
            per_tile: usize,
            rect: impl Fn(usize) -> (u32, u32, u32, u32),
            pending: Vec<Option<TileClear>>,
        ) -> Vec<TileMut<'a>> {
            colors
                .zip(depth.chunks_mut(per_tile))
                .zip(pending)
                .enumerate()
                .map(|(t, ((color, depth), pending))| {
                    let (x0, y0, x1, y1) = rect(t);
                    TileMut {
                        x0,
                        y0,
                        x1,
                        y1,
                        color,
                        depth,
                        pending,
                    }
                })
                .collect()
        }
        match &mut self.color {
            ColorTiles::Srgb8(px) => split(
                px.chunks_mut(per_tile).map(ColorTileMut::Srgb8),
                &mut self.depth,
                per_tile,
                rect,
                pending,
            ),
            ColorTiles::Linear(px) => split(
                px.chunks_mut(per_tile).map(ColorTileMut::Linear),
                &mut self.depth,
                per_tile,
                rect,
                pending,
            ),
            ColorTiles::None => split(
                core::iter::repeat_with(|| ColorTileMut::None),
                &mut self.depth,
                per_tile,
                rect,
                pending,
            ),
        }
    }
}

/// Rows one job of [`Target::write_image`] copies at least: a tile's
/// height, so that jobs are not smaller than the copy they schedule.
const ROWS_PER_JOB: usize = TILE as usize;

/// A run of output pixels ([`Target::to_image`], [`Target::write_image`]).
#[derive(Clone, Copy)]
enum PixelRun<'a> {
    /// These pixels.
    Copy(&'a [Color<Srgba8>]),
    /// This pixel, this many times.
    Repeat(Color<Srgba8>, usize),
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_multisample_image_is_each_pixels_resolve() {
        // 150 × 70 at 4 samples: 3 × 2 tiles, the last column and row
        // partial. Drawn into (distinct sample values) only the tiles that
        // `drawn` accepts; the others stay stale and read as the clear.
        let mut t = Target::with_samples(150, 70, ColorFormat::Rgba8Srgb, 4).unwrap();
        t.clear(typed_math::linear_rgba(0.2, 0.4, 0.6, 0.8), 1.0);
        let drawn = |tile: usize| tile.is_multiple_of(2);
        for (k, mut tile) in t.tiles_mut_where(drawn).into_iter().enumerate() {
            tile.settle();
            if let ColorTileMut::Srgb8(px) = &mut tile.color {
                for (i, p) in px.iter_mut().enumerate() {
                    let v = (i * 7 + k * 13) as u8;
                    *p = [v, v.wrapping_mul(3), 255 - v, v | 1];
                }
            }
        }
        let image = t.to_image().unwrap();
        for y in 0..70 {
            for x in 0..150 {
                let want = encode_pixel(t.color_at(x, y).unwrap());
                assert_eq!(image.pixel(x, y).unwrap().to_array(), want, "({x}, {y})");
            }
        }
    }
}
