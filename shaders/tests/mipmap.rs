//! Mip chains and trilinear filtering on the CPU: floor level sizes down to
//! 1 × 1, box filtering in linear light (odd sides included), the memory
//! bound, and `sample_grad` choosing and blending levels from the level of
//! detail as lavapipe does.

use glam::Vec2;
use shaders::derivatives::{fast_log2, lod};
use shaders::mipmap::{chain_texels_below_base, level_count, level_size};
use shaders::{AddressMode, FilterMode, Image, Texture, Uv};
use typed_math::{Color, Point2, Srgba8, srgb8_decode, srgb8_encode};

fn gray(c: u8) -> Color<Srgba8> {
    Color::<Srgba8>::new(c, c, c, 255)
}

fn texture(w: u32, h: u32, pixels: Vec<Color<Srgba8>>, filter: FilterMode) -> Texture {
    Texture::new(
        Image::from_pixels(w, h, pixels).unwrap(),
        filter,
        AddressMode::Repeat,
    )
    .unwrap()
}

#[test]
fn levels_have_floor_sizes_down_to_one_texel() {
    let t = texture(300, 7, vec![gray(9); 2100], FilterMode::Trilinear);
    assert_eq!(t.level_count(), 9);
    let sizes: Vec<(u32, u32)> = (0..9)
        .map(|k| {
            let l = t.level(k).unwrap();
            (l.width(), l.height())
        })
        .collect();
    assert_eq!(
        sizes,
        [
            (300, 7),
            (150, 3),
            (75, 1),
            (37, 1),
            (18, 1),
            (9, 1),
            (4, 1),
            (2, 1),
            (1, 1)
        ]
    );
    assert!(t.level(9).is_none());
    for k in 0..9 {
        assert_eq!(level_size(300, 7, k), sizes[k as usize]);
    }
    // A constant image stays constant at every level.
    for k in 0..9 {
        assert!(t.level(k).unwrap().pixels().iter().all(|p| *p == gray(9)));
    }
}

#[test]
fn the_chain_is_bounded_as_documented() {
    for (w, h) in [
        (1, 1),
        (2, 2),
        (3, 5),
        (256, 256),
        (1000, 1),
        (1, 1000),
        (640, 480),
        (16384, 3),
    ] {
        let below = chain_texels_below_base(w, h);
        let bound = u64::from(w) * u64::from(h) / 3 + 2 * u64::from(w.max(h));
        assert!(
            below < bound.max(1),
            "{w}×{h}: {below} texels below the base"
        );
        assert_eq!(level_count(w, h), 32 - w.max(h).leading_zeros());
    }
    // Square power-of-two chains stay under a third of the base.
    assert!(3 * chain_texels_below_base(1024, 1024) < 1024 * 1024);
}

#[test]
fn levels_average_in_linear_light() {
    // Black and white average to half the light: sRGB code 188, not 128.
    let t = texture(
        2,
        2,
        vec![gray(0), gray(255), gray(255), gray(0)],
        FilterMode::Trilinear,
    );
    assert_eq!(t.level(1).unwrap().pixels(), &[gray(188)]);
    assert_eq!(srgb8_encode(0.5), 188);
}

#[test]
fn odd_sides_weigh_every_texel_by_its_overlap() {
    // 3 → 1: each texel a third.
    let t = texture(
        3,
        1,
        vec![gray(255), gray(0), gray(0)],
        FilterMode::Trilinear,
    );
    assert_eq!(
        t.level(1).unwrap().pixels(),
        &[gray(srgb8_encode(1.0 / 3.0))]
    );
    // 5 → 2: weights 0.4, 0.4, 0.2 | 0.2, 0.4, 0.4; the middle texel
    // is shared, none is dropped.
    let t = texture(
        5,
        1,
        vec![gray(0), gray(0), gray(255), gray(0), gray(0)],
        FilterMode::Trilinear,
    );
    let l1 = t.level(1).unwrap().pixels();
    assert_eq!(l1, &[gray(srgb8_encode(0.2)), gray(srgb8_encode(0.2))]);
}

/// A 4 × 4 texture whose level 1 (2 × 2) and level 2 (1 × 1) are uniform
/// and distinct from level 0's texels at their centres.
fn stripes() -> Texture {
    // Columns alternate white and black: level 1 and 2 are uniform grey 188.
    let pixels = (0..16)
        .map(|i| if i % 2 == 0 { gray(255) } else { gray(0) })
        .collect();
    texture(4, 4, pixels, FilterMode::Trilinear)
}

fn uv(u: f32, v: f32) -> Point2<Uv> {
    Point2::new(u, v)
}

#[test]
fn sample_grad_picks_levels_from_the_level_of_detail() {
    let t = stripes();
    let texel = 1.0 / 4.0;
    let at = uv(0.125, 0.125); // the centre of texel (0, 0), white
    // λ ≤ 0: the base level, bilinear (exactly the texel at its centre).
    let c = t.sample_grad(at, Vec2::new(texel, 0.0), Vec2::new(0.0, texel));
    assert_eq!(c.r(), 1.0);
    // λ = 1: level 1, grey.
    let c = t.sample_grad(at, Vec2::new(2.0 * texel, 0.0), Vec2::new(0.0, texel));
    assert_eq!(c.r(), srgb8_decode(188));
    // λ between: the linear blend with lavapipe's fast log2.
    let d = 1.5 * texel;
    let lambda = lod(Vec2::new(d, 0.0), Vec2::ZERO, Vec2::new(4.0, 4.0));
    assert_eq!(lambda, 0.5 * fast_log2(2.25));
    assert_eq!(lambda, 0.5625); // log2(1.5) is 0.585: the approximation is piecewise linear
    let c = t.sample_grad(at, Vec2::new(d, 0.0), Vec2::ZERO);
    let expect = 1.0 + (srgb8_decode(188) - 1.0) * 0.5625;
    assert!((c.r() - expect).abs() < 1e-6, "{} vs {expect}", c.r());
    // Past the last level: the last level.
    let c = t.sample_grad(at, Vec2::new(100.0, 0.0), Vec2::ZERO);
    assert_eq!(c.r(), srgb8_decode(188));
    // Non-finite derivatives never panic.
    for bad in [f32::NAN, f32::INFINITY] {
        let c = t.sample_grad(at, Vec2::new(bad, 0.0), Vec2::ZERO);
        assert!(c.r().is_finite());
    }
}

#[test]
fn outside_a_fragment_stage_trilinear_samples_the_base_level_like_bilinear() {
    let pixels: Vec<_> = (0..64u32).map(|i| gray((i * 37 % 256) as u8)).collect();
    let tri = texture(8, 8, pixels.clone(), FilterMode::Trilinear);
    let bi = texture(8, 8, pixels, FilterMode::Bilinear);
    for k in 0..50 {
        let p = uv(k as f32 * 0.0731 - 0.5, k as f32 * 0.05173);
        assert_eq!(tri.sample(p), bi.sample(p));
    }
    assert!(!bi.uses_mipmaps());
    assert!(tri.uses_mipmaps());
}
