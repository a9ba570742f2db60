//! Mip chains: every level of a texture below the base, generated once on
//! the CPU so that both backends filter identical texels (the GPU backend
//! uploads these levels; it never generates its own).
//!
//! Level `k` is `max(1, w >> k) × max(1, h >> k)` (the floor sizes that
//! Vulkan and WebGPU give a texture's levels), down to 1 × 1. Each texel of
//! a level is the area-weighted average (a box filter) of the texels of
//! the level above that its square covers, in linear light: for an even
//! side that is the usual 2 × 2 average, for an odd side three texels with
//! weights in proportion to their overlap, so no texel of the level above
//! is dropped. Levels are filtered from the unquantized values of the level
//! above and then encoded to sRGB8 (rounded to nearest, straight alpha
//! averaged like the colour channels); the CPU sampler uses the decode of
//! those codes, exactly what the GPU reads from its `Rgba8UnormSrgb` levels.
//!
//! Memory: the levels below the base hold fewer texels than
//! `w·h / 3 + 2·max(w, h)` (a square chain is under 4/3 of its base, a
//! strip like 1024 × 1 under twice it), at 4 bytes (encoded) plus 16 bytes
//! (linear, for the CPU sampler) a texel; the allocation is fallible.

use typed_math::{Color, LinearRgba};

use crate::error::ImageError;
use crate::image::{Image, try_with_capacity};

/// One level of a chain: the encoded texels and their linear decode.
#[derive(Clone, Debug)]
pub(crate) struct MipLevel {
    pub image: Image,
    pub linear: Vec<glam::Vec4>,
}

/// The number of levels of a `width × height` texture with a full chain:
/// `floor(log2(max(width, height))) + 1`.
///
/// ```
/// use shaders::mipmap::level_count;
/// assert_eq!(level_count(1, 1), 1);
/// assert_eq!(level_count(256, 256), 9);
/// assert_eq!(level_count(300, 7), 9);
/// ```
pub fn level_count(width: u32, height: u32) -> u32 {
    32 - width.max(height).max(1).leading_zeros()
}

/// The size of level `level` of a `width × height` texture: each side
/// halved `level` times, rounded down, at least 1.
///
/// ```
/// use shaders::mipmap::level_size;
/// assert_eq!(level_size(300, 7, 1), (150, 3));
/// assert_eq!(level_size(300, 7, 3), (37, 1));
/// ```
pub fn level_size(width: u32, height: u32, level: u32) -> (u32, u32) {
    let half = |s: u32| s.checked_shr(level).unwrap_or(0).max(1);
    (half(width), half(height))
}

/// Texels in the levels below the base of a full chain (what
/// [`Texture::new`](crate::Texture::new) allocates besides the base).
pub fn chain_texels_below_base(width: u32, height: u32) -> u64 {
    (1..level_count(width, height))
        .map(|k| {
            let (w, h) = level_size(width, height, k);
            u64::from(w) * u64::from(h)
        })
        .sum()
}

/// The texels of the level above that child texel `i` covers along one
/// axis, with their weights (summing to 1): the child's square spans
/// `[i·r, (i + 1)·r)` of the parent, `r = parent / child`.
fn footprint(i: u32, parent: u32, child: u32) -> ([u32; 3], [f32; 3], usize) {
    if parent == child {
        return ([i, 0, 0], [1.0, 0.0, 0.0], 1);
    }
    if parent == 2 * child {
        return ([2 * i, 2 * i + 1, 0], [0.5, 0.5, 0.0], 2);
    }
    // Odd parent: the span covers three texels, partially at both ends,
    // computed in exact integer units of 1/child.
    let (lo, hi) = (
        u64::from(i) * u64::from(parent),
        u64::from(i + 1) * u64::from(parent),
    );
    let c = u64::from(child);
    let mut idx = [0u32; 3];
    let mut w = [0f32; 3];
    let mut n = 0;
    let mut p = lo / c;
    while p * c < hi && n < 3 {
        let overlap = hi.min((p + 1) * c) - lo.max(p * c);
        idx[n] = p as u32;
        w[n] = overlap as f32 / parent as f32;
        n += 1;
        p += 1;
    }
    (idx, w, n)
}

/// The levels below the base of `base` (whose linear decode is
/// `base_linear`), each from the unquantized level above.
pub(crate) fn generate(
    base: &Image,
    base_linear: &[glam::Vec4],
) -> Result<Vec<MipLevel>, ImageError> {
    let (w0, h0) = (base.width(), base.height());
    let count = level_count(w0, h0);
    let mut levels = Vec::new();
    levels
        .try_reserve_exact(count.saturating_sub(1) as usize)
        .map_err(|_| ImageError::OutOfMemory {
            width: w0,
            height: h0,
            bytes: u64::from(count) * size_of::<MipLevel>() as u64,
        })?;
    // The unquantized values of the level above.
    let mut above: Vec<glam::Vec4> = Vec::new();
    let mut above_size = (w0, h0);
    for k in 1..count {
        let (w, h) = level_size(w0, h0, k);
        let n = w as usize * h as usize;
        let mut values: Vec<glam::Vec4> = try_with_capacity(n, w, h)?;
        let parent: &[glam::Vec4] = if k == 1 { base_linear } else { &above };
        let (pw, ph) = above_size;
        for j in 0..h {
            let (ys, wy, ny) = footprint(j, ph, h);
            for i in 0..w {
                let (xs, wx, nx) = footprint(i, pw, w);
                let mut sum = glam::Vec4::ZERO;
                for (y, wy) in ys.iter().zip(wy).take(ny) {
                    let row = *y as usize * pw as usize;
                    let mut line = glam::Vec4::ZERO;
                    for (x, wx) in xs.iter().zip(wx).take(nx) {
                        line += parent[row + *x as usize] * wx;
                    }
                    sum += line * wy;
                }
                values.push(sum);
            }
        }
        let mut pixels = try_with_capacity(n, w, h)?;
        pixels.extend(
            values
                .iter()
                .map(|v| Color::<LinearRgba>::from_glam(*v).to_srgb8()),
        );
        let image = Image::from_pixels(w, h, pixels)?;
        let mut linear = try_with_capacity(n, w, h)?;
        linear.extend(image.pixels().iter().map(|p| p.to_linear().to_glam()));
        levels.push(MipLevel { image, linear });
        above = values;
        above_size = (w, h);
    }
    Ok(levels)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn footprints_cover_the_parent_once() {
        for parent in 1..40u32 {
            let child = (parent / 2).max(1);
            let mut total = vec![0f32; parent as usize];
            for i in 0..child {
                let (idx, w, n) = footprint(i, parent, child);
                let sum: f32 = w[..n].iter().sum();
                assert!(
                    (sum - 1.0).abs() < 1e-6,
                    "{parent}->{child} texel {i}: {sum}"
                );
                for k in 0..n {
                    total[idx[k] as usize] += w[k] * parent as f32 / child as f32;
                }
            }
            for (p, t) in total.iter().enumerate() {
                assert!(
                    (t - 1.0).abs() < 1e-5,
                    "{parent}: parent texel {p} weighs {t}"
                );
            }
        }
    }
}
