//! Textures with sampler settings, and the CPU sampler that matches a GPU
//! sampler on an `Rgba8UnormSrgb` texture (trilinear filtering included:
//! its level of detail comes from [`derivatives`](crate::derivatives)).

use typed_math::{Color, LinearRgba, Point2};

use crate::Uv;
use crate::cpu::floor_split;
use crate::error::ImageError;
use crate::image::{Image, check_side, try_with_capacity};
use crate::limits::MAX_TEXTURE_SIDE;
use crate::mipmap::{self, MipLevel};

/// How texels are combined between texel centres.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum FilterMode {
    /// The texel whose square contains the sample point.
    Nearest,
    /// Bilinear interpolation between the four nearest texel centres
    /// (centres at `(i + 0.5) / size`), in linear light.
    #[default]
    Bilinear,
    /// Bilinear within the two mip levels nearest the level of detail and
    /// linear between them (`mipmap_filter: Linear` on the GPU), the level
    /// of detail taken from the screen-space derivatives of the texture
    /// coordinates per 2 × 2 quad as lavapipe computes it (see
    /// [`derivatives`](crate::derivatives)). The levels are the texture's
    /// [mip chain](crate::mipmap).
    Trilinear,
}

/// What texture coordinates outside [0, 1] address.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum AddressMode {
    /// The texture tiles.
    #[default]
    Repeat,
    /// The edge texels extend outwards.
    ClampToEdge,
}

/// A process-unique identity of a texture's contents, for GPU caches.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct TextureId(u64);

impl TextureId {
    pub(crate) fn next() -> Self {
        Self(crate::id::next_id())
    }
}

/// An sRGB-encoded image with sampler settings. Texel (0, 0) is the
/// top-left of the image; `uv` (0, 0) is its top-left corner.
///
/// ```
/// use shaders::{AddressMode, FilterMode, Image, Texture};
/// use typed_math::{Color, Point2, Srgba8};
/// let mut img = Image::new(2, 1, Color::<Srgba8>::new(0, 0, 0, 255)).unwrap();
/// *img.pixel_mut(1, 0).unwrap() = Color::<Srgba8>::new(255, 255, 255, 255);
/// let tex = Texture::new(img, FilterMode::Bilinear, AddressMode::ClampToEdge).unwrap();
/// // Halfway between the two texel centres: half the *linear* light.
/// let mid = tex.sample(Point2::new(0.5, 0.5));
/// assert!((mid.r() - 0.5).abs() < 1e-6);
///
/// // Wider than a GPU texture may be: refused on every backend.
/// let wide = Image::new(16385, 1, Color::<Srgba8>::new(0, 0, 0, 255)).unwrap();
/// let err = Texture::new(wide, FilterMode::Nearest, AddressMode::Repeat).unwrap_err();
/// assert_eq!(err.to_string(), "image size 16385×1 is too large: sides may be at most 16384 pixels (MAX_TEXTURE_SIDE)");
/// ```
#[derive(Debug)]
pub struct Texture {
    id: TextureId,
    image: Image,
    linear: Vec<glam::Vec4>,
    /// Levels 1.. of the mip chain.
    mips: Vec<MipLevel>,
    /// The cube map, for a texture made by [`Texture::from_cube`].
    cube: Option<std::sync::Arc<crate::cubemap::CubeTexture>>,
    filter: FilterMode,
    address: AddressMode,
}

impl Clone for Texture {
    fn clone(&self) -> Self {
        Self {
            id: TextureId::next(),
            image: self.image.clone(),
            linear: self.linear.clone(),
            mips: self.mips.clone(),
            cube: self.cube.clone(),
            filter: self.filter,
            address: self.address,
        }
    }
}

impl Texture {
    /// A texture of `image` sampled with `filter` and `address`.
    ///
    /// The texture has its full [mip chain](crate::mipmap), generated here
    /// whatever the filter (so [`with_sampler`](Texture::with_sampler) can
    /// switch to [`FilterMode::Trilinear`]); only trilinear filtering reads
    /// the levels below the base, on either backend.
    ///
    /// Errors if a side is above [`MAX_TEXTURE_SIDE`] (what GPUs allow;
    /// see the [limit table](crate::limits)), or if the memory for the
    /// texture's linear copy (16 bytes a texel, for the CPU sampler) and
    /// its mip chain (see [the mip chains](crate::mipmap)) cannot be allocated.
    pub fn new(image: Image, filter: FilterMode, address: AddressMode) -> Result<Self, ImageError> {
        let (w, h) = (image.width(), image.height());
        let n = check_side(w, h, MAX_TEXTURE_SIDE, "MAX_TEXTURE_SIDE")?;
        let mut linear = try_with_capacity(n, w, h)?;
        linear.extend(image.pixels().iter().map(|p| p.to_linear().to_glam()));
        let mips = mipmap::generate(&image, &linear)?;
        Ok(Self {
            id: TextureId::next(),
            image,
            linear,
            mips,
            cube: None,
            filter,
            address,
        })
    }

    /// A material texture holding the cube map `cube`, for program slots
    /// that sample a cube (`&CubeTexture` parameters). Seen as a 2D texture
    /// ([`image`](Texture::image), [`sample`](Texture::sample)) it is its
    /// +X face, bilinear, with no mip chain (that face's copy costs 20
    /// bytes a texel); cube sampling is always bilinear and seamless.
    pub fn from_cube(cube: crate::cubemap::CubeTexture) -> Result<Self, ImageError> {
        let face = cube.face(crate::cubemap::CubeFace::PosX).clone();
        let (w, h) = (face.width(), face.height());
        let mut linear = try_with_capacity(w as usize * h as usize, w, h)?;
        linear.extend(face.pixels().iter().map(|p| p.to_linear().to_glam()));
        Ok(Self {
            id: TextureId::next(),
            image: face,
            linear,
            mips: Vec::new(),
            cube: Some(std::sync::Arc::new(cube)),
            filter: FilterMode::Bilinear,
            address: AddressMode::ClampToEdge,
        })
    }
    /// The cube map of a texture made by [`from_cube`](Texture::from_cube).
    pub fn cube(&self) -> Option<&crate::cubemap::CubeTexture> {
        self.cube.as_deref()
    }

    /// Identity of the texture's contents.
    pub fn id(&self) -> TextureId {
        self.id
    }
    /// Filtering.
    pub fn filter(&self) -> FilterMode {
        self.filter
    }
    /// Addressing outside [0, 1].
    pub fn address(&self) -> AddressMode {
        self.address
    }
    /// The same texels with other sampler settings. The result has a new
    /// [`TextureId`]: backends cache the sampler with the texture.
    pub fn with_sampler(mut self, filter: FilterMode, address: AddressMode) -> Self {
        self.filter = filter;
        self.address = address;
        self.id = TextureId::next();
        self
    }
    /// The encoded texels.
    pub fn image(&self) -> &Image {
        &self.image
    }
    /// How many mip levels the texture has (the base included).
    pub fn level_count(&self) -> u32 {
        1 + self.mips.len() as u32
    }
    /// The encoded texels of mip level `level` (0 is [`image`](Texture::image)),
    /// or `None` past the last level.
    pub fn level(&self, level: u32) -> Option<&Image> {
        match level {
            0 => Some(&self.image),
            k => self.mips.get(k as usize - 1).map(|m| &m.image),
        }
    }
    /// Whether sampling reads more than the base level, so that the level
    /// of detail (from derivatives) matters.
    pub fn uses_mipmaps(&self) -> bool {
        self.filter == FilterMode::Trilinear && !self.mips.is_empty()
    }

    /// Samples at `uv`, returning linear colour (as a GPU does for an
    /// `*Srgb` texture: decode, then filter). Never panics: a NaN
    /// coordinate samples texel 0 along its axis, an infinite or huge one
    /// the edge texel under [`AddressMode::ClampToEdge`].
    ///
    /// Under [`FilterMode::Trilinear`] the level of detail comes from the
    /// derivatives of `uv` across the fragment's 2 × 2 quad, which the CPU
    /// backend supplies while it runs a fragment stage (see
    /// [`derivatives`](crate::derivatives)); called anywhere else, it
    /// samples the base level (as if the derivatives were zero).
    pub fn sample(&self, uv: Point2<Uv>) -> Color<LinearRgba> {
        if self.filter == FilterMode::Trilinear {
            let (dx, dy) = crate::derivatives::sample_derivatives(uv);
            return self.sample_grad(uv, dx, dy);
        }
        Color::<LinearRgba>::from_glam(self.filter_level(0, uv))
    }

    /// Samples at `uv` with explicit screen-space derivatives of `uv`
    /// (`dx` along +x, `dy` along +y, one pixel each), as WGSL's
    /// `textureSampleGrad`. Only [`FilterMode::Trilinear`] uses them; the
    /// level of detail is [`derivatives::lod`](crate::derivatives::lod).
    pub fn sample_grad(&self, uv: Point2<Uv>, dx: glam::Vec2, dy: glam::Vec2) -> Color<LinearRgba> {
        if self.filter != FilterMode::Trilinear {
            return Color::<LinearRgba>::from_glam(self.filter_level(0, uv));
        }
        let size = glam::Vec2::new(self.image.width() as f32, self.image.height() as f32);
        let lod = crate::derivatives::lod(dx, dy, size);
        let (level0, level1, frac) =
            crate::derivatives::linear_mip_levels(lod, self.level_count() - 1);
        let c0 = self.filter_level(level0, uv);
        let c = if frac > 0.0 {
            let c1 = self.filter_level(level1, uv);
            c0 + (c1 - c0) * frac
        } else {
            c0
        };
        Color::<LinearRgba>::from_glam(c)
    }

    /// The texels and size of mip level `level` (an existing one).
    fn level_texels(&self, level: u32) -> (&[glam::Vec4], i64, i64) {
        match level.checked_sub(1).and_then(|k| self.mips.get(k as usize)) {
            Some(m) => (&m.linear, m.image.width() as i64, m.image.height() as i64),
            None => (
                &self.linear,
                self.image.width() as i64,
                self.image.height() as i64,
            ),
        }
    }

    /// Nearest or bilinear filtering of one level (bilinear for
    /// trilinear filtering).
    fn filter_level(&self, level: u32, uv: Point2<Uv>) -> glam::Vec4 {
        let (texels, w, h) = self.level_texels(level);
        let x = uv.x() * w as f32;
        let y = uv.y() * h as f32;
        // Each coordinate is wrapped once (a division under `Repeat`), not
        // once per texel that uses it.
        let wrap = |i: i64, n: i64| match self.address {
            // Power-of-two sizes (the usual) wrap with a mask, not a
            // division: the same value in two's complement.
            AddressMode::Repeat if n & (n - 1) == 0 => i & (n - 1),
            AddressMode::Repeat => i.rem_euclid(n),
            AddressMode::ClampToEdge => i.clamp(0, n - 1),
        };
        let texel = |i: i64, j: i64| texels[(j * w + i) as usize];
        match self.filter {
            FilterMode::Nearest => texel(
                wrap(floor_split(snap(x)).0, w),
                wrap(floor_split(snap(y)).0, h),
            ),
            FilterMode::Bilinear | FilterMode::Trilinear => {
                let ((i, fx), (j, fy)) = (floor_split(x - 0.5), floor_split(y - 0.5));
                let (i0, i1) = (wrap(i, w), wrap(i.saturating_add(1), w));
                let (j0, j1) = (wrap(j, h), wrap(j.saturating_add(1), h));
                let top = texel(i0, j0).lerp(texel(i1, j0), fx);
                let bottom = texel(i0, j1).lerp(texel(i1, j1), fx);
                top.lerp(bottom, fy)
            }
        }
    }
}

/// A texel coordinate within one f32 rounding (relative) of an integer,
/// snapped to it: `uv = i / size` rounded to f32 then picks texel `i` for
/// every size up to [`MAX_TEXTURE_SIDE`]
/// (unsnapped, e.g. `(13.0 / 22.0) · 22.0` is 12.999999 and would pick 12).
fn snap(x: f32) -> f32 {
    let r = x.round();
    if (x - r).abs() <= r.abs() * f32::EPSILON {
        r
    } else {
        x
    }
}
