//! Colour spaces: transfer functions, conversions, arithmetic, layout.

use proptest::prelude::*;
use typed_math::prelude::*;
use typed_math::{
    Linear, hsl, linear_rgb, linear_rgba, srgb, srgb_decode, srgb_encode, srgb8, srgb8_decode,
    srgb8_encode, srgba8,
};

fn close(a: f32, b: f32, eps: f32) -> bool {
    (a - b).abs() <= eps
}

// ---------------------------------------------------------------- transfer

#[test]
fn srgb_known_values() {
    assert!(close(srgb_decode(0.5), 0.214_041_14, 1e-7));
    assert!(close(srgb_encode(0.214_041_14), 0.5, 1e-6));
    assert_eq!(srgb_encode(0.0), 0.0);
    assert_eq!(srgb_decode(0.0), 0.0);
    assert!(close(srgb_encode(1.0), 1.0, 1e-6));
    assert!(close(srgb_decode(1.0), 1.0, 1e-6));
    assert!(srgb_encode(f32::NAN).is_nan());
    assert!(srgb_decode(f32::NAN).is_nan());
}

#[test]
fn srgb_encode_boundary_is_continuous() {
    let t = 0.003_130_8_f32;
    // At the threshold the linear segment applies.
    assert_eq!(srgb_encode(t), t * 12.92);
    assert!(close(srgb_encode(t), 0.040_45, 1e-6));
    // Just above, the power segment applies and agrees to within rounding.
    let above = f32::from_bits(t.to_bits() + 1);
    assert!(close(srgb_encode(above), srgb_encode(t), 1e-6));
    // The decode threshold maps back onto the encode threshold.
    assert!(close(srgb_decode(0.040_45), t, 1e-7));
    let above = f32::from_bits(0.040_45_f32.to_bits() + 1);
    assert!(close(srgb_decode(above), srgb_decode(0.040_45), 1e-7));
}

#[test]
fn srgb_linear_segment_below_threshold() {
    assert_eq!(srgb_encode(0.001), 0.001 * 12.92);
    assert_eq!(srgb_decode(0.02), 0.02 / 12.92);
    assert_eq!(srgb_encode(-0.5), -0.5 * 12.92);
}

#[test]
fn srgb8_known_values() {
    assert_eq!(srgb8_decode(0), 0.0);
    assert_eq!(srgb8_decode(255), 1.0);
    assert!(close(srgb8_decode(128), 0.215_860_5, 1e-7));
    assert_eq!(srgb8_encode(0.215_860_5), 128);
    assert_eq!(srgb8_encode(-1.0), 0);
    assert_eq!(srgb8_encode(7.0), 255);
    assert_eq!(srgb8_encode(f32::INFINITY), 255);
    assert_eq!(srgb8_encode(f32::NEG_INFINITY), 0);
    assert_eq!(srgb8_encode(f32::NAN), 0);
}

#[test]
fn srgb8_table_matches_f64_formula() {
    for c in 0..=255u8 {
        let x = f64::from(c) / 255.0;
        let exact = if x <= 0.040_45 {
            x / 12.92
        } else {
            ((x + 0.055) / 1.055).powf(2.4)
        };
        assert_eq!(srgb8_decode(c), exact as f32, "code {c}");
        assert!(close(
            srgb8_decode(c),
            srgb_decode(f32::from(c) / 255.0),
            2e-7
        ));
    }
}

/// Exhaustive: every 8-bit code survives u8 → linear f32 → u8, through the
/// free functions and through every colour type that stores codes.
#[test]
fn srgb8_round_trip_is_identity_for_all_256_codes() {
    for c in 0..=255u8 {
        assert_eq!(srgb8_encode(srgb8_decode(c)), c, "code {c}");
        let rgb = srgb8(c, 255 - c, c / 2);
        assert_eq!(rgb.to_linear().to_srgb8(), rgb);
        let rgba = srgba8(c, 255 - c, c / 3, c);
        assert_eq!(rgba.to_linear().to_srgb8(), rgba);
        // Through the f32 encoded space as well.
        assert_eq!(rgb.to_srgb().to_srgb8(), rgb);
        assert_eq!(rgb.to_srgb().to_linear().to_srgb8(), rgb);
    }
}

#[test]
fn srgb8_encode_is_monotone() {
    let mut prev = 0u8;
    for i in 0..=100_000 {
        let c = srgb8_encode(i as f32 / 100_000.0);
        assert!(c >= prev);
        prev = c;
    }
    assert_eq!(prev, 255);
}

// ------------------------------------------------------------- conversions

#[test]
fn constructors_and_accessors() {
    let c = Color::<LinearRgba>::new(0.1, 0.2, 0.3, 0.4);
    assert_eq!([c.r(), c.g(), c.b(), c.a()], [0.1, 0.2, 0.3, 0.4]);
    assert_eq!(c.to_array(), [0.1, 0.2, 0.3, 0.4]);
    assert_eq!(Color::<LinearRgba>::from_array(c.to_array()), c);
    assert_eq!(Color::<LinearRgba>::from_glam(c.to_glam()), c);
    assert_eq!(c.without_alpha(), linear_rgb(0.1, 0.2, 0.3));
    assert_eq!(c.without_alpha().with_alpha(0.4), c);
    assert_eq!(c.with_alpha(1.0).a(), 1.0);
    assert_eq!(linear_rgba(0.1, 0.2, 0.3, 0.4), c);

    let p = srgba8(1, 2, 3, 4);
    assert_eq!([p.r(), p.g(), p.b(), p.a()], [1, 2, 3, 4]);
    assert_eq!(p.without_alpha().with_alpha(4), p);
    assert_eq!(p.with_alpha(9).a(), 9);
    assert_eq!(Color::<Srgba8>::from_hex(0x0102_0304), p);
    assert_eq!(p.to_hex(), 0x0102_0304);

    const GREY: Color<Srgb> = srgb(0.5, 0.5, 0.5);
    assert_eq!(GREY.with_alpha(1.0).without_alpha(), GREY);
    assert_eq!(
        Color::<LinearRgb>::splat(0.25),
        linear_rgb(0.25, 0.25, 0.25)
    );
}

#[test]
fn constants() {
    assert_eq!(Color::<LinearRgb>::BLACK.to_srgb8(), Color::<Srgb8>::BLACK);
    assert_eq!(Color::<LinearRgb>::WHITE.to_srgb8(), Color::<Srgb8>::WHITE);
    assert_eq!(
        Color::<LinearRgba>::WHITE.to_srgb8(),
        Color::<Srgba8>::WHITE
    );
    assert_eq!(Color::<LinearRgba>::BLACK.to_srgb(), Color::<Srgba>::BLACK);
    assert_eq!(
        Color::<Srgba8>::TRANSPARENT.to_linear(),
        Color::<LinearRgba>::TRANSPARENT
    );
    assert_eq!(
        Color::<Srgba>::TRANSPARENT.to_linear(),
        Color::<LinearRgba>::TRANSPARENT
    );
    assert_eq!(
        Color::<LinearRgba>::WHITE.premultiply(),
        Color::<PremultipliedRgba>::WHITE
    );
    assert_eq!(
        Color::<LinearRgba>::BLACK.premultiply(),
        Color::<PremultipliedRgba>::BLACK
    );
    assert_eq!(
        Color::<LinearRgba>::TRANSPARENT.premultiply(),
        Color::<PremultipliedRgba>::TRANSPARENT
    );
    assert_eq!(
        <Color<LinearRgb> as Linear>::ZERO,
        Color::<LinearRgb>::BLACK
    );
}

#[test]
fn srgb_float_conversions() {
    let c = srgb(0.5, 0.0, 1.0).to_linear();
    assert!(c.abs_diff_eq(linear_rgb(0.214_041_14, 0.0, 1.0), 1e-6));
    assert!(c.to_srgb().abs_diff_eq(srgb(0.5, 0.0, 1.0), 1e-6));
    // Alpha is never encoded.
    let a = Color::<Srgba>::new(0.5, 0.5, 0.5, 0.5).to_linear();
    assert_eq!(a.a(), 0.5);
    assert_eq!(a.to_srgb().a(), 0.5);
    assert_eq!(a.to_srgb8().a(), 128);
    assert_eq!(srgba8(0, 0, 0, 51).to_linear().a(), 0.2);
    assert_eq!(
        Color::<Srgba>::new(0.5, 0.5, 0.5, 0.5).to_srgb8(),
        srgba8(128, 128, 128, 128)
    );
    assert_eq!(
        srgba8(255, 0, 51, 255).to_srgb(),
        Color::<Srgba>::new(1.0, 0.0, 0.2, 1.0)
    );
}

#[test]
fn to_srgb8_clamps_and_maps_nan_to_zero() {
    let c = linear_rgb(f32::NAN, -3.0, 12.0).to_srgb8();
    assert_eq!(c, srgb8(0, 0, 255));
    let c = srgb(f32::NAN, -0.1, 1.1).to_srgb8();
    assert_eq!(c, srgb8(0, 0, 255));
    let c = linear_rgba(0.0, 0.0, 0.0, f32::NAN).to_srgb8();
    assert_eq!(c, Color::<Srgba8>::TRANSPARENT);
}

#[test]
fn hsl_known_values() {
    let cases: [(f32, f32, f32, [u8; 3]); 8] = [
        (0.0, 1.0, 0.5, [255, 0, 0]),
        (120.0, 1.0, 0.5, [0, 255, 0]),
        (240.0, 1.0, 0.5, [0, 0, 255]),
        (60.0, 1.0, 0.5, [255, 255, 0]),
        (300.0, 1.0, 0.25, [128, 0, 128]),
        (0.0, 0.0, 0.5, [128, 128, 128]),
        (0.0, 0.0, 1.0, [255, 255, 255]),
        (39.0, 1.0, 0.5, [255, 166, 0]),
    ];
    for (h, s, l, rgb) in cases {
        assert_eq!(
            hsl(degs(h), s, l).to_srgb8().to_array(),
            rgb,
            "hsl({h}, {s}, {l})"
        );
        let back = Color::<Srgb8>::from_array(rgb).to_hsl();
        assert!(close(back.lightness(), l, 3e-3), "{back:?}");
    }
    // Hue is wrapped, any angle works.
    assert!(
        hsl(degs(-120.0), 1.0, 0.5)
            .to_srgb()
            .abs_diff_eq(hsl(degs(240.0), 1.0, 0.5).to_srgb(), 1e-6)
    );
    assert!(
        hsl(degs(480.0), 1.0, 0.5)
            .to_srgb()
            .abs_diff_eq(srgb(0.0, 1.0, 0.0), 1e-5)
    );
    // Achromatic colours: hue 0, saturation 0.
    let grey = srgb(0.3, 0.3, 0.3).to_hsl();
    assert_eq!(
        (grey.hue(), grey.saturation(), grey.lightness()),
        (Angle::ZERO, 0.0, 0.3)
    );
    // HSL is over the encoded values, so linear and encoded paths agree.
    let lin = hsl(degs(200.0), 0.6, 0.4).to_linear();
    assert!(lin.abs_diff_eq(hsl(degs(200.0), 0.6, 0.4).to_srgb().to_linear(), 0.0));
    assert!(
        lin.to_hsl()
            .to_srgb()
            .abs_diff_eq(hsl(degs(200.0), 0.6, 0.4).to_srgb(), 1e-5)
    );
}

#[test]
fn premultiply_and_unpremultiply() {
    let c = linear_rgba(0.8, 0.4, 0.2, 0.5);
    let p = c.premultiply();
    assert_eq!(p, Color::<PremultipliedRgba>::new(0.4, 0.2, 0.1, 0.5));
    assert_eq!(p.a(), 0.5);
    assert_eq!(p.unpremultiply(), Some(c));
    // Alpha zero (or worse) has no colour to recover.
    let clear = linear_rgba(1.0, 1.0, 1.0, 0.0).premultiply();
    assert_eq!(clear, Color::<PremultipliedRgba>::TRANSPARENT);
    assert_eq!(clear.unpremultiply(), None);
    assert_eq!(
        clear.unpremultiply_or_transparent(),
        Color::<LinearRgba>::TRANSPARENT
    );
    assert_eq!(
        Color::<PremultipliedRgba>::new(0.0, 0.0, 0.0, -1.0).unpremultiply(),
        None
    );
    assert_eq!(
        Color::<PremultipliedRgba>::new(0.0, 0.0, 0.0, f32::NAN).unpremultiply(),
        None
    );
    // From bytes.
    let texel = srgba8(255, 128, 0, 51).premultiply();
    assert!(texel.abs_diff_eq(
        Color::<PremultipliedRgba>::new(0.2, 0.215_860_5 * 0.2, 0.0, 0.2),
        1e-6
    ));
}

#[test]
fn over_operator() {
    let dst = Color::<PremultipliedRgba>::WHITE;
    assert_eq!(Color::<PremultipliedRgba>::TRANSPARENT.over(dst), dst);
    assert_eq!(
        Color::<PremultipliedRgba>::BLACK.over(dst),
        Color::<PremultipliedRgba>::BLACK
    );
    let half_red = linear_rgba(1.0, 0.0, 0.0, 0.5).premultiply();
    let out = half_red.over(Color::<PremultipliedRgba>::TRANSPARENT);
    assert_eq!(out, half_red);
}

// -------------------------------------------------------------- arithmetic

#[test]
fn linear_arithmetic() {
    let a = linear_rgb(0.1, 0.2, 0.3);
    let b = linear_rgb(0.5, 0.5, 0.5);
    assert!((a + b).abs_diff_eq(linear_rgb(0.6, 0.7, 0.8), 1e-6));
    assert!((b - a).abs_diff_eq(linear_rgb(0.4, 0.3, 0.2), 1e-6));
    assert_eq!(a * 2.0, linear_rgb(0.2, 0.4, 0.6));
    assert_eq!(2.0 * a, a * 2.0);
    assert_eq!(a / 2.0, a * 0.5);
    assert_eq!(a * b, linear_rgb(0.05, 0.1, 0.15));
    assert_eq!(a.mul_elements(b), a * b);
    let mut c = a;
    c += b;
    c -= b;
    c *= 2.0;
    c /= 2.0;
    c *= Color::<LinearRgb>::WHITE;
    assert!(c.abs_diff_eq(a, 1e-6));
    let total: Color<LinearRgb> = [a, a, a].into_iter().sum();
    assert!(total.abs_diff_eq(a * 3.0, 1e-6));

    let p = Color::<PremultipliedRgba>::new(0.1, 0.1, 0.1, 0.2);
    assert_eq!(p + p, Color::<PremultipliedRgba>::new(0.2, 0.2, 0.2, 0.4));
    let s = linear_rgba(1.0, 1.0, 1.0, 1.0) * 0.5;
    assert_eq!(s, linear_rgba(0.5, 0.5, 0.5, 0.5));
}

#[test]
fn lerp_works_in_linear_spaces() {
    let a = linear_rgb(0.0, 0.0, 0.0);
    let b = linear_rgb(1.0, 0.5, 0.25);
    assert_eq!(lerp(a, b, 0.5), linear_rgb(0.5, 0.25, 0.125));
    let p = lerp(
        Color::<PremultipliedRgba>::TRANSPARENT,
        Color::<PremultipliedRgba>::WHITE,
        0.25,
    );
    assert_eq!(p, Color::<PremultipliedRgba>::new(0.25, 0.25, 0.25, 0.25));
    let q = barycentric(
        linear_rgba(1.0, 0.0, 0.0, 1.0),
        linear_rgba(0.0, 1.0, 0.0, 1.0),
        linear_rgba(0.0, 0.0, 1.0, 1.0),
        0.25,
        0.25,
    );
    assert!(q.abs_diff_eq(linear_rgba(0.5, 0.25, 0.25, 1.0), 1e-6));
}

#[test]
fn luminance_rec709() {
    assert!(close(Color::<LinearRgb>::WHITE.luminance(), 1.0, 1e-6));
    assert_eq!(linear_rgb(1.0, 0.0, 0.0).luminance(), 0.2126);
    assert_eq!(linear_rgb(0.0, 1.0, 0.0).luminance(), 0.7152);
    assert_eq!(linear_rgb(0.0, 0.0, 1.0).luminance(), 0.0722);
    assert_eq!(linear_rgba(0.0, 0.0, 1.0, 0.0).luminance(), 0.0722);
}

#[test]
fn clamp_saturate_is_finite() {
    let c = linear_rgb(-1.0, 0.5, f32::NAN);
    assert!(!c.is_finite());
    assert_eq!(
        linear_rgb(-1.0, 0.5, 2.0).saturate(),
        linear_rgb(0.0, 0.5, 1.0)
    );
    assert_eq!(c.saturate(), linear_rgb(0.0, 0.5, 0.0));
    assert!(c.saturate().is_finite());
    assert_eq!(
        linear_rgba(2.0, -1.0, 0.5, 1.5).saturate(),
        linear_rgba(1.0, 0.0, 0.5, 1.0)
    );
    assert_eq!(srgb(1.5, 0.5, -0.5).saturate(), srgb(1.0, 0.5, 0.0));
    assert_eq!(
        Color::<Srgba>::new(1.5, 0.5, -0.5, 2.0).saturate(),
        Color::<Srgba>::new(1.0, 0.5, 0.0, 1.0)
    );
    assert_eq!(
        linear_rgb(5.0, 0.5, -5.0).clamp(Color::<LinearRgb>::BLACK, linear_rgb(2.0, 2.0, 2.0)),
        linear_rgb(2.0, 0.5, 0.0)
    );
    // Premultiplied: colour channels are bounded by alpha.
    let p = Color::<PremultipliedRgba>::new(0.9, -0.1, f32::NAN, 0.5).saturate();
    assert_eq!(p, Color::<PremultipliedRgba>::new(0.5, 0.0, 0.0, 0.5));
    assert!(!hsl(degs(f32::NAN), 0.0, 0.0).is_finite());
    assert!(hsl(degs(10.0), 0.0, 0.0).is_finite());
}

// ------------------------------------------------------ layout and escapes

#[test]
fn layout_and_casts() {
    use core::mem::{align_of, size_of};
    assert_eq!(size_of::<Color<LinearRgb>>(), 12);
    assert_eq!(size_of::<Color<LinearRgba>>(), 16);
    assert_eq!(size_of::<Color<PremultipliedRgba>>(), 16);
    assert_eq!(size_of::<Color<Srgb>>(), 12);
    assert_eq!(size_of::<Color<Srgba>>(), 16);
    assert_eq!(size_of::<Color<Srgb8>>(), 3);
    assert_eq!(size_of::<Color<Srgba8>>(), 4);
    assert_eq!(size_of::<Color<Hsl>>(), 12);
    assert_eq!(align_of::<Color<Srgba8>>(), 1);
    assert_eq!(align_of::<Color<LinearRgba>>(), align_of::<glam::Vec4>());

    // A framebuffer of bytes is a slice of pixels, zero-copy: bytes to
    // storage with bytemuck, storage to colours in the one space named here
    // (colours are not `Pod`, so no cast picks a space by itself).
    let mut bytes = [0u8, 0, 0, 0, 255, 128, 0, 255];
    let storage: &mut [[u8; 4]] = bytemuck::cast_slice_mut(&mut bytes);
    let pixels = Color::<Srgba8>::slice_from_storage_mut(storage);
    assert_eq!(pixels[1], srgba8(255, 128, 0, 255));
    pixels[0] = Color::<Srgba8>::WHITE;
    assert_eq!(bytes, [255, 255, 255, 255, 255, 128, 0, 255]);

    let raw = [[1u8, 2, 3], [4, 5, 6]];
    let colors = Color::<Srgb8>::slice_from_storage(&raw);
    assert_eq!(colors[1], srgb8(4, 5, 6));
    assert_eq!(Color::<Srgb8>::slice_to_storage(colors), &raw);
    assert_eq!(
        Color::<Srgb8>::from_storage([7, 8, 9]).to_storage(),
        [7, 8, 9]
    );
    let zero: Color<LinearRgb> = bytemuck::Zeroable::zeroed();
    assert_eq!(zero, Color::<LinearRgb>::BLACK);
}

#[test]
fn debug_output() {
    assert_eq!(
        format!("{:?}", linear_rgb(1.0, 0.5, 0.25)),
        "Color<LinearRgb>[1.0, 0.5, 0.25]"
    );
    assert_eq!(
        format!("{:?}", Color::<PremultipliedRgba>::TRANSPARENT),
        "Color<PremultipliedRgba>[0.0, 0.0, 0.0, 0.0]"
    );
    assert_eq!(
        format!("{:?}", srgba8(1, 2, 3, 4)),
        "Color<Srgba8>[1, 2, 3, 4]"
    );
    assert_eq!(
        format!("{:.2?}", srgb(0.5, 0.25, 1.0)),
        "Color<Srgb>[0.50, 0.25, 1.00]"
    );
    assert_eq!(
        format!("{:.1?}", hsl(degs(120.0), 0.5, 0.25)),
        "Color<Hsl>[120.0°, 0.5, 0.2]"
    );
}

#[test]
fn eight_bit_colours_hash() {
    use std::collections::HashSet;
    let set: HashSet<Color<Srgb8>> = [srgb8(1, 2, 3), srgb8(1, 2, 3), srgb8(3, 2, 1)].into();
    assert_eq!(set.len(), 2);
}

// --------------------------------------------------------------- properties

fn unit() -> impl Strategy<Value = f32> {
    0.0f32..=1.0
}

proptest! {
    #[test]
    fn encode_decode_round_trip(x in unit()) {
        prop_assert!(close(srgb_decode(srgb_encode(x)), x, 1e-6));
        prop_assert!(close(srgb_encode(srgb_decode(x)), x, 1e-6));
    }

    #[test]
    fn encode_is_monotone(a in unit(), b in unit()) {
        let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
        prop_assert!(srgb_encode(lo) <= srgb_encode(hi));
        prop_assert!(srgb_decode(lo) <= srgb_decode(hi));
    }

    #[test]
    fn color_round_trip_through_srgb(r in unit(), g in unit(), b in unit(), a in unit()) {
        let c = linear_rgba(r, g, b, a);
        prop_assert!(c.to_srgb().to_linear().abs_diff_eq(c, 1e-6));
    }

    #[test]
    fn rgb_hsl_rgb_round_trip(r in unit(), g in unit(), b in unit()) {
        let c = srgb(r, g, b);
        let h = c.to_hsl();
        prop_assert!(h.hue().as_degs() >= 0.0 && h.hue().as_degs() < 360.0);
        prop_assert!((0.0..=1.0).contains(&h.saturation()));
        prop_assert!((0.0..=1.0).contains(&h.lightness()));
        prop_assert!(h.to_srgb().abs_diff_eq(c, 1e-5), "{:?} -> {:?} -> {:?}", c, h, h.to_srgb());
    }

    #[test]
    fn hsl_rgb_hsl_round_trip(hue in 0.0f32..360.0, s in 0.1f32..=1.0, l in 0.1f32..=0.9) {
        let h = hsl(degs(hue), s, l);
        let back = h.to_srgb().to_hsl();
        let dh = (back.hue() - h.hue()).wrap_signed().as_turns().abs();
        prop_assert!(dh < 1e-5, "{:?} -> {:?}", h, back);
        prop_assert!(close(back.saturation(), s, 1e-5), "{:?} -> {:?}", h, back);
        prop_assert!(close(back.lightness(), l, 1e-5), "{:?} -> {:?}", h, back);
    }

    #[test]
    fn premultiply_round_trip(r in unit(), g in unit(), b in unit(), a in 1e-3f32..=1.0) {
        let c = linear_rgba(r, g, b, a);
        let p = c.premultiply();
        prop_assert!(p.r() <= p.a() && p.g() <= p.a() && p.b() <= p.a());
        let back = p.unpremultiply().unwrap();
        prop_assert!(back.abs_diff_eq(c, 1e-5), "{:?} -> {:?}", c, back);
        prop_assert_eq!(back.a(), a);
    }

    #[test]
    fn lerp_endpoints(
        a in proptest::array::uniform4(-10.0f32..10.0),
        b in proptest::array::uniform4(-10.0f32..10.0),
    ) {
        let (ca, cb) = (Color::<LinearRgba>::from_array(a), Color::<LinearRgba>::from_array(b));
        prop_assert_eq!(lerp(ca, cb, 0.0), ca);
        prop_assert!(lerp(ca, cb, 1.0).abs_diff_eq(cb, 1e-5));
        let (pa, pb) = (ca.without_alpha(), cb.without_alpha());
        prop_assert_eq!(lerp(pa, pb, 0.0), pa);
        prop_assert!(lerp(pa, pb, 1.0).abs_diff_eq(pb, 1e-5));
        let mid = lerp(pa, pb, 0.5);
        prop_assert!(mid.abs_diff_eq((pa + pb) * 0.5, 1e-5));
    }

    #[test]
    fn saturate_is_in_range(r in any::<f32>(), g in any::<f32>(), b in any::<f32>(), a in any::<f32>()) {
        let c = linear_rgba(r, g, b, a).saturate();
        prop_assert!(c.to_array().iter().all(|x| (0.0..=1.0).contains(x)));
        let p = Color::<PremultipliedRgba>::new(r, g, b, a).saturate();
        prop_assert!((0.0..=1.0).contains(&p.a()));
        prop_assert!(p.to_array()[..3].iter().all(|x| (0.0..=p.a()).contains(x)));
    }
}
