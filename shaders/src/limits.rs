//! The size limits of the whole stack, in one table. Both backends enforce
//! them the same way, through the checks named here, so a scene, image or
//! texture the GPU backend refuses is refused on the CPU too.
//!
//! | limit | value | applies to | checked by |
//! |---|---|---|---|
//! | [`MAX_IMAGE_SIDE`] | 32768 | any [`Image`](crate::Image) side (in memory, encoded, decoded) | [`Image`](crate::Image) constructors, [`Image::decode_png_with`](crate::Image::decode_png_with) |
//! | [`MAX_TEXTURE_SIDE`] | 16384 | a [`Texture`](crate::Texture) side | [`Texture::new`](crate::Texture::new) |
//! | [`MAX_CUBE_SIDE`](crate::cubemap::MAX_CUBE_SIDE) | 4096 | a [`CubeTexture`](crate::cubemap::CubeTexture) face side | [`CubeTexture::new`](crate::cubemap::CubeTexture::new) |
//! | [`MAX_VIEWPORT_SIDE`] | 16384 | a camera viewport (render target) side | [`Scene::validate`](crate::Scene::validate) |
//! | [`MAX_DECODE_PIXELS`] | 2²⁶ = 67 108 864 (8192 × 8192) | pixels of a decoded PNG, by default | [`DecodeLimits::max_pixels`] |
//! | [`MAX_DECODER_BYTES`] | 64 MiB | the PNG decoder's own working memory (chunks, zlib state), by default | [`DecodeLimits::max_decoder_bytes`] |
//! | [`MAX_LIGHTS`](crate::MAX_LIGHTS) | see there | lights in a scene | [`Scene::validate`](crate::Scene::validate) |
//! | [`MAX_SHADOW_MAPS`](crate::shadow::MAX_SHADOW_MAPS) | 4 | shadow-casting lights in a scene | [`Scene::validate`](crate::Scene::validate) |
//! | [`MAX_SHADOW_MAP_SIZE`](crate::shadow::MAX_SHADOW_MAP_SIZE) | 4096 | the side of every shadow map | [`Scene::validate`](crate::Scene::validate), [`ShadowMaps::new`](crate::ShadowMaps::new) |
//!
//! 16384 is what WebGPU adapters commonly allow for a 2D texture
//! (`max_texture_dimension_2d`; Mesa's lavapipe and most desktop GPUs);
//! the GPU backend also refuses sizes above its own device's limit when
//! that is lower. Memory is bounded by these numbers: a decoded PNG needs
//! at most `4 · max_pixels` bytes for its pixels (256 MiB by default) plus
//! the decoder's working memory; a texture adds 16 bytes a texel (its
//! linear copy for the CPU sampler) and its mip chain, fewer than
//! `w·h / 3 + 2·max(w, h)` texels at 20 bytes each (see
//! [`mipmap`](crate::mipmap)); the CPU backend's target is 8 bytes a
//! pixel (colour and depth) plus the 4 of the output image; shadow maps
//! add 4 bytes a texel per map on both backends (at most 4 · 4096² · 4 B =
//! 256 MiB) and, on the CPU, a depth pass target of 8 bytes a texel. Every one of
//! these allocations is fallible: too little memory is an
//! [`ImageError::OutOfMemory`](crate::ImageError::OutOfMemory) (or the
//! backend's equivalent), never an abort.

/// Longest image side accepted: far above any texture limit, small enough
/// that `width · height · 4` never overflows.
pub const MAX_IMAGE_SIDE: u32 = 1 << 15;

/// Longest texture side accepted, as common GPUs allow.
pub const MAX_TEXTURE_SIDE: u32 = 1 << 14;

/// Longest viewport side accepted: a render target is a texture on the GPU.
pub const MAX_VIEWPORT_SIDE: u32 = MAX_TEXTURE_SIDE;

/// Default bound on the pixels of a decoded PNG (8192 × 8192, 256 MiB as
/// RGBA8).
pub const MAX_DECODE_PIXELS: u64 = 1 << 26;

/// Default bound on the PNG decoder's own allocations (the `png` crate's
/// default).
pub const MAX_DECODER_BYTES: usize = 64 << 20;

/// What [`Image::decode_png_with`](crate::Image::decode_png_with) accepts,
/// checked from the PNG header before any pixel memory is allocated.
///
/// ```
/// use shaders::{DecodeLimits, Image, ImageError};
/// use typed_math::{Color, Srgba8};
/// let png = Image::new(64, 64, Color::<Srgba8>::new(0, 0, 0, 255)).unwrap().encode_png().unwrap();
/// let small = DecodeLimits { max_pixels: 1000, ..DecodeLimits::default() };
/// let err = Image::decode_png_with(&png, &small).unwrap_err();
/// assert!(matches!(err, ImageError::InvalidSize { .. }));
/// assert_eq!(err.to_string(), "image size 64×64 has 4096 pixels, too many: at most 1000 are allowed (DecodeLimits::max_pixels)");
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DecodeLimits {
    /// Longest side; at most [`MAX_IMAGE_SIDE`] (larger values act as it).
    pub max_side: u32,
    /// Most pixels (`width · height`).
    pub max_pixels: u64,
    /// Most bytes the PNG decoder may allocate for itself, besides the
    /// pixels.
    pub max_decoder_bytes: usize,
}

impl Default for DecodeLimits {
    /// [`MAX_IMAGE_SIDE`], [`MAX_DECODE_PIXELS`], [`MAX_DECODER_BYTES`].
    fn default() -> Self {
        Self {
            max_side: MAX_IMAGE_SIDE,
            max_pixels: MAX_DECODE_PIXELS,
            max_decoder_bytes: MAX_DECODER_BYTES,
        }
    }
}
