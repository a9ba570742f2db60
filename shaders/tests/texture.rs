//! Integration tests of [`Texture::sample`]: nearest and bilinear filtering
//! with texel centres at `(i + 0.5) / size`, repeat and clamp-to-edge
//! addressing, filtering in linear light after sRGB decoding, and
//! robustness against non-finite coordinates.
//!
//! Tolerances: nearest samples and bilinear samples whose blend weights
//! are exactly 0 are a single decoded texel and are compared exactly. Every
//! other bilinear sample is compared to 1e-6 — a few ulps of values in
//! [0, 1] after the three `lerp`s, which compute `a·(1 − t) + b·t` and so
//! are not exact even when `a == b`.

use shaders::{AddressMode, FilterMode, Image, Texture, Uv};
use typed_math::{Color, LinearRgba, Point2, Srgba8, srgb8_decode};

const EPS: f32 = 1e-6;

fn uv(u: f32, v: f32) -> Point2<Uv> {
    Point2::new(u, v)
}

fn rgba(r: u8, g: u8, b: u8, a: u8) -> Color<Srgba8> {
    Color::<Srgba8>::new(r, g, b, a)
}

fn texture(
    w: u32,
    h: u32,
    pixels: Vec<Color<Srgba8>>,
    filter: FilterMode,
    address: AddressMode,
) -> Texture {
    Texture::new(Image::from_pixels(w, h, pixels).unwrap(), filter, address).unwrap()
}

/// A `w × 1` texture whose texel `i` has red code `i` (so the sampled red
/// channel identifies the texel) and opaque alpha.
fn ramp(w: u32, filter: FilterMode, address: AddressMode) -> Texture {
    assert!(w <= 256);
    let pixels = (0..w).map(|i| rgba(i as u8, 0, 0, 255)).collect();
    texture(w, 1, pixels, filter, address)
}

/// Which texel of a [`ramp`] a nearest sample hit.
fn ramp_texel(c: Color<LinearRgba>) -> u32 {
    (0..=255u8)
        .position(|code| srgb8_decode(code) == c.r())
        .expect("not a ramp texel") as u32
}

/// The decoded (linear) value of a texel, the reference for single-texel
/// samples.
fn linear(c: Color<Srgba8>) -> Color<LinearRgba> {
    c.to_linear()
}

fn close(a: Color<LinearRgba>, b: Color<LinearRgba>, eps: f32) -> bool {
    a.abs_diff_eq(b, eps)
}

/// A 2×2 texture with four distinct colours:
/// ```text
///  (0,0) red     (1,0) green
///  (0,1) blue    (1,1) white, alpha 128
/// ```
fn quad(filter: FilterMode, address: AddressMode) -> (Texture, [Color<Srgba8>; 4]) {
    let px = [
        rgba(255, 0, 0, 255),
        rgba(0, 255, 0, 255),
        rgba(0, 0, 255, 255),
        rgba(255, 255, 255, 128),
    ];
    (texture(2, 2, px.to_vec(), filter, address), px)
}

// ---------------------------------------------------------------- nearest

#[test]
fn nearest_picks_the_texel_containing_uv_with_exact_edges() {
    // Texel i covers [i/w, (i+1)/w): uv = i/w is its left edge and picks i;
    // just below the next edge still picks i. uv = i/w is rounded to f32,
    // often below the true ratio (13/22 → 0.59090906, and 0.59090906 · 22 =
    // 12.999999 in f32): the sampler must still pick texel 13.
    for address in [AddressMode::Repeat, AddressMode::ClampToEdge] {
        for w in 1..=256u32 {
            let tex = ramp(w, FilterMode::Nearest, address);
            for i in 0..w {
                let edge = i as f32 / w as f32;
                assert_eq!(
                    ramp_texel(tex.sample(uv(edge, 0.5))),
                    i,
                    "w {w}, uv {edge} ({address:?})"
                );
                let inside = (i as f32 + 0.999) / w as f32;
                assert_eq!(
                    ramp_texel(tex.sample(uv(inside, 0.5))),
                    i,
                    "w {w}, uv {inside}"
                );
            }
        }
    }
}

#[test]
fn nearest_rows_start_at_the_top() {
    // 1×2: top texel (row 0) red, bottom blue. v = 0.25 is in the top half.
    let tex = texture(
        1,
        2,
        vec![rgba(255, 0, 0, 255), rgba(0, 0, 255, 255)],
        FilterMode::Nearest,
        AddressMode::ClampToEdge,
    );
    assert_eq!(
        tex.sample(uv(0.5, 0.25)),
        Color::<LinearRgba>::new(1.0, 0.0, 0.0, 1.0)
    );
    assert_eq!(
        tex.sample(uv(0.5, 0.5)),
        Color::<LinearRgba>::new(0.0, 0.0, 1.0, 1.0)
    );
    assert_eq!(
        tex.sample(uv(0.5, 0.75)),
        Color::<LinearRgba>::new(0.0, 0.0, 1.0, 1.0)
    );
}

#[test]
fn nearest_returns_decoded_linear_values() {
    // Code 128 decodes to 0.2158605 linear (not 128/255 = 0.502); alpha is
    // never gamma-decoded: 51/255 = 0.2.
    let tex = texture(
        1,
        1,
        vec![rgba(128, 0, 255, 51)],
        FilterMode::Nearest,
        AddressMode::Repeat,
    );
    let c = tex.sample(uv(0.3, 0.3));
    assert_eq!(c.r(), srgb8_decode(128));
    assert!((c.r() - 0.215_860_5).abs() < 1e-6);
    assert_eq!((c.g(), c.b()), (0.0, 1.0));
    assert!((c.a() - 0.2).abs() < EPS);
}

#[test]
fn nearest_clamp_and_repeat_outside_the_unit_square() {
    let clamp = ramp(4, FilterMode::Nearest, AddressMode::ClampToEdge);
    // Left of 0 is texel 0, right of 1 (and exactly 1) is texel 3.
    for (u, texel) in [(-0.01, 0), (-100.0, 0), (1.0, 3), (1.01, 3), (100.0, 3)] {
        assert_eq!(ramp_texel(clamp.sample(uv(u, 0.5))), texel, "clamp u {u}");
    }
    let repeat = ramp(4, FilterMode::Nearest, AddressMode::Repeat);
    // 1.25·4 = 5 → 5 mod 4 = 1; −0.75·4 = −3 → −3 mod 4 = 1; 1.0·4 = 4 → 0;
    // −0.01·4 = −0.04 → floor −1 → 3; 7.9·4 = 31.6 → 31 mod 4 = 3.
    for (u, texel) in [
        (0.25, 1),
        (1.25, 1),
        (-0.75, 1),
        (1.0, 0),
        (-0.01, 3),
        (7.9, 3),
        (-3.0, 0),
    ] {
        assert_eq!(ramp_texel(repeat.sample(uv(u, 0.5))), texel, "repeat u {u}");
    }
}

// ---------------------------------------------------------------- bilinear

#[test]
fn bilinear_at_texel_centres_equals_the_texel() {
    for address in [AddressMode::Repeat, AddressMode::ClampToEdge] {
        let (tex, px) = quad(FilterMode::Bilinear, address);
        for (i, &p) in px.iter().enumerate() {
            let (x, y) = ((i % 2) as f32, (i / 2) as f32);
            // Centres at 0.25 and 0.75: binary-exact, weights exactly 0.
            let got = tex.sample(uv((x + 0.5) / 2.0, (y + 0.5) / 2.0));
            assert_eq!(got, linear(p), "texel {i} ({address:?})");
        }
    }
    // Non-binary widths: centres (i + 0.5)/5 are rounded, so the weight of
    // the neighbour is a few ulps rather than 0.
    let w = 5;
    let pixels: Vec<_> = (0..w)
        .map(|i| rgba(40 * i as u8 + 10, 200, 3 * i as u8, 255))
        .collect();
    let tex = texture(
        w,
        1,
        pixels.clone(),
        FilterMode::Bilinear,
        AddressMode::ClampToEdge,
    );
    for (i, &p) in pixels.iter().enumerate() {
        let got = tex.sample(uv((i as f32 + 0.5) / w as f32, 0.5));
        assert!(
            close(got, linear(p), EPS),
            "texel {i}: {got:?} vs {:?}",
            linear(p)
        );
    }
}

#[test]
fn bilinear_halfway_is_the_mean_of_linear_values() {
    // 2×1: black (code 0 → 0.0) and white (code 255 → 1.0). uv.x = 0.5 is
    // halfway between the centres 0.25 and 0.75: x = 0.5·2 − 0.5 = 0.5,
    // weight 0.5 → 0.5 linear. Blending the *encoded* values would give code
    // 127.5, i.e. about 0.212 linear: clearly different.
    let tex = texture(
        2,
        1,
        vec![rgba(0, 0, 0, 0), rgba(255, 255, 255, 255)],
        FilterMode::Bilinear,
        AddressMode::ClampToEdge,
    );
    let mid = tex.sample(uv(0.5, 0.5));
    assert!(
        close(mid, Color::<LinearRgba>::new(0.5, 0.5, 0.5, 0.5), EPS),
        "{mid:?}"
    );
    assert!(
        (mid.r() - srgb8_decode(128)).abs() > 0.25,
        "blended in encoded space: {mid:?}"
    );
    // A quarter of the way: uv.x = 0.375 → x = 0.25 → 0.25 linear.
    let quarter = tex.sample(uv(0.375, 0.5));
    assert!((quarter.r() - 0.25).abs() < EPS, "{quarter:?}");
    // Alpha is filtered linearly as well (straight alpha, like the GPU).
    assert!((quarter.a() - 0.25).abs() < EPS);
}

#[test]
fn bilinear_mid_grey_mean_uses_decoded_values() {
    // Codes 50 and 200: the mean of the linear values, not the decode of the
    // mean code (125).
    let (a, b) = (50u8, 200u8);
    let tex = texture(
        2,
        1,
        vec![rgba(a, a, a, 255), rgba(b, b, b, 255)],
        FilterMode::Bilinear,
        AddressMode::ClampToEdge,
    );
    let expected = 0.5 * (srgb8_decode(a) + srgb8_decode(b));
    let got = tex.sample(uv(0.5, 0.5)).r();
    assert!((got - expected).abs() < EPS, "{got} vs {expected}");
    assert!((got - srgb8_decode(125)).abs() > 0.05);
}

#[test]
fn bilinear_centre_of_a_2x2_is_the_mean_of_all_four() {
    // uv (0.5, 0.5): x = y = 0.5 → weights ¼ each.
    let (tex, px) = quad(FilterMode::Bilinear, AddressMode::ClampToEdge);
    let mean = px.iter().map(|&p| linear(p)).sum::<Color<LinearRgba>>() * 0.25;
    let got = tex.sample(uv(0.5, 0.5));
    assert!(close(got, mean, EPS), "{got:?} vs {mean:?}");
    // Hand-computed: r = (1 + 0 + 0 + 1)/4 = 0.5, g = 0.5, b = 0.5,
    // a = (1 + 1 + 1 + 128/255)/4 = 0.87549.
    assert!(
        close(got, Color::<LinearRgba>::new(0.5, 0.5, 0.5, 0.875_49), 1e-5),
        "{got:?}"
    );
}

#[test]
fn bilinear_clamp_corners_are_the_corner_texels() {
    // At uv (0, 0), x = y = −0.5: texels −1 and 0 both clamp to 0, so the
    // blend is the corner texel itself, however far outside (to 1e-6: the
    // lerp of equal values is not exact).
    let (tex, px) = quad(FilterMode::Bilinear, AddressMode::ClampToEdge);
    let corners = [
        ([0.0, 0.0], px[0]),
        ([1.0, 0.0], px[1]),
        ([0.0, 1.0], px[2]),
        ([1.0, 1.0], px[3]),
        ([-3.0, -0.1], px[0]),
        ([7.5, -2.0], px[1]),
        ([-0.2, 1.3], px[2]),
        ([1e6, 1e6], px[3]),
    ];
    for ([u, v], p) in corners {
        let got = tex.sample(uv(u, v));
        assert!(close(got, linear(p), EPS), "uv ({u}, {v}): {got:?}");
    }
    // Along an edge only the other axis blends: uv (0.5, 0) → (red + green)/2.
    let edge = tex.sample(uv(0.5, 0.0));
    assert!(
        close(edge, Color::<LinearRgba>::new(0.5, 0.5, 0.0, 1.0), EPS),
        "{edge:?}"
    );
}

#[test]
fn bilinear_repeat_wraps_and_blends_across_the_seam() {
    // 2×1 black/white, repeat. uv.x = 0: x = −0.5 → texels −1 (= 1, white)
    // and 0 (black), weight 0.5 each → 0.5. With clamp it is black.
    let px = vec![rgba(0, 0, 0, 255), rgba(255, 255, 255, 255)];
    let repeat = texture(2, 1, px.clone(), FilterMode::Bilinear, AddressMode::Repeat);
    let clamp = texture(2, 1, px, FilterMode::Bilinear, AddressMode::ClampToEdge);
    let seam = repeat.sample(uv(0.0, 0.5));
    assert!(
        close(seam, Color::<LinearRgba>::new(0.5, 0.5, 0.5, 1.0), EPS),
        "{seam:?}"
    );
    assert_eq!(
        clamp.sample(uv(0.0, 0.5)),
        Color::<LinearRgba>::new(0.0, 0.0, 0.0, 1.0)
    );
    // uv.x = 1 is the same seam; so is any integer.
    for u in [1.0, -1.0, 3.0] {
        assert!(close(repeat.sample(uv(u, 0.5)), seam, EPS), "u {u}");
    }
    // uv.x = 0.125: x = −0.25 → texel 1 with weight 0.75, texel 0 with 0.25
    // → 0.25 black + 0.75 white... i.e. lerp(white, black, 0.75) = 0.25.
    let near_seam = repeat.sample(uv(0.125, 0.5));
    assert!((near_seam.r() - 0.25).abs() < EPS, "{near_seam:?}");
}

#[test]
fn bilinear_repeat_is_periodic() {
    let (tex, _) = quad(FilterMode::Bilinear, AddressMode::Repeat);
    // Binary-exact offsets keep the fractional parts identical, so the
    // samples agree to rounding of the lerps only.
    for (u, v) in [(0.25, 0.25), (0.4, 0.9), (0.1, 0.6), (0.0, 0.0)] {
        let base = tex.sample(uv(u, v));
        for (du, dv) in [
            (1.0, 0.0),
            (0.0, 1.0),
            (-1.0, -1.0),
            (2.0, -3.0),
            (-5.0, 4.0),
        ] {
            let got = tex.sample(uv(u + du, v + dv));
            assert!(
                close(got, base, 1e-5),
                "({u}, {v}) + ({du}, {dv}): {got:?} vs {base:?}"
            );
        }
    }
    // The specific cases of the brief: 1.25 == 0.25, and negative uvs.
    let a = tex.sample(uv(0.25, 0.75));
    assert!(close(tex.sample(uv(1.25, 0.75)), a, EPS));
    assert!(close(tex.sample(uv(-0.75, -0.25)), a, EPS));
}

#[test]
fn bilinear_vertical_blend_uses_rows_from_the_top() {
    // 1×2: top red, bottom blue; v = 0.5 is halfway between the centres.
    let tex = texture(
        1,
        2,
        vec![rgba(255, 0, 0, 255), rgba(0, 0, 255, 255)],
        FilterMode::Bilinear,
        AddressMode::ClampToEdge,
    );
    assert_eq!(
        tex.sample(uv(0.5, 0.25)),
        Color::<LinearRgba>::new(1.0, 0.0, 0.0, 1.0)
    );
    let mid = tex.sample(uv(0.5, 0.5));
    assert!(
        close(mid, Color::<LinearRgba>::new(0.5, 0.0, 0.5, 1.0), EPS),
        "{mid:?}"
    );
}

// ---------------------------------------------------------------- degenerate input

#[test]
fn one_by_one_texture_is_constant() {
    let p = rgba(10, 100, 200, 30);
    for filter in [FilterMode::Nearest, FilterMode::Bilinear] {
        for address in [AddressMode::Repeat, AddressMode::ClampToEdge] {
            let tex = texture(1, 1, vec![p], filter, address);
            for (u, v) in [
                (0.0, 0.0),
                (0.5, 0.5),
                (1.0, 1.0),
                (-7.3, 2.9),
                (0.999, 0.001),
                (1e9, -1e9),
            ] {
                // Every tap is the same texel (to 1e-6 for bilinear, whose
                // lerp of equal values is not exact).
                let got = tex.sample(uv(u, v));
                assert!(
                    close(got, linear(p), EPS),
                    "({u}, {v}) {filter:?} {address:?}: {got:?}"
                );
            }
        }
    }
}

#[test]
fn non_finite_and_huge_uvs_never_panic() {
    let specials = [
        f32::NAN,
        f32::INFINITY,
        f32::NEG_INFINITY,
        f32::MAX,
        f32::MIN,
        1e30,
        -1e30,
        1e10,
        -1e10,
        f32::MIN_POSITIVE,
        -0.0,
        0.5,
    ];
    for filter in [FilterMode::Nearest, FilterMode::Bilinear] {
        for address in [AddressMode::Repeat, AddressMode::ClampToEdge] {
            let (tex, _) = quad(filter, address);
            let odd = ramp(3, filter, address);
            for &u in &specials {
                for &v in &specials {
                    for t in [&tex, &odd] {
                        let c = t.sample(uv(u, v));
                        // The result is always a blend of texels: finite and
                        // within [0, 1].
                        let a = c.to_array();
                        assert!(
                            a.iter().all(|x| (0.0..=1.0).contains(x)),
                            "uv ({u}, {v}) {filter:?} {address:?}: {c:?}"
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn nan_uv_samples_texel_zero() {
    // Documented: non-finite coordinates sample texel (0, 0).
    for filter in [FilterMode::Nearest, FilterMode::Bilinear] {
        for address in [AddressMode::Repeat, AddressMode::ClampToEdge] {
            let (tex, px) = quad(filter, address);
            assert_eq!(
                tex.sample(uv(f32::NAN, f32::NAN)),
                linear(px[0]),
                "{filter:?} {address:?}"
            );
        }
    }
}

#[test]
fn huge_uvs_with_clamp_pick_the_edge() {
    // Far right / bottom clamps to the last texel, far left / top to the
    // first, for both filters, even past i64's range of texel indices.
    for filter in [FilterMode::Nearest, FilterMode::Bilinear] {
        let tex = ramp(4, filter, AddressMode::ClampToEdge);
        // f32::MAX · 4 overflows to +∞ inside the sampler: still the edge.
        for u in [1e10, 1e30, f32::MAX, f32::INFINITY] {
            assert_eq!(ramp_texel(tex.sample(uv(u, 0.5))), 3, "{filter:?} u {u}");
            assert_eq!(
                ramp_texel(tex.sample(uv(-u, 0.5))),
                0,
                "{filter:?} u {}",
                -u
            );
        }
    }
}

// ---------------------------------------------------------------- identity and accessors

#[test]
fn texture_id_changes_on_clone_and_is_unique() {
    let (tex, _) = quad(FilterMode::Nearest, AddressMode::ClampToEdge);
    let copy = tex.clone();
    assert_ne!(copy.id(), tex.id());
    assert_eq!(copy.image(), tex.image());
    assert_eq!(
        (copy.filter(), copy.address()),
        (tex.filter(), tex.address())
    );
    // Same contents, same samples.
    assert_eq!(copy.sample(uv(0.3, 0.8)), tex.sample(uv(0.3, 0.8)));
    let (other, _) = quad(FilterMode::Nearest, AddressMode::ClampToEdge);
    let ids = [tex.id(), copy.id(), other.id(), copy.clone().id()];
    for i in 0..ids.len() {
        for j in i + 1..ids.len() {
            assert_ne!(ids[i], ids[j], "ids {i} and {j}");
        }
    }
}

#[test]
fn sampler_settings_take_effect_and_change_the_id() {
    let (tex, px) = quad(FilterMode::Nearest, AddressMode::ClampToEdge);
    let id = tex.id();
    assert_eq!(tex.image().pixels(), &px);
    assert_eq!(tex.sample(uv(0.5, 0.5)), linear(px[3]));
    let tex = tex.with_sampler(FilterMode::Bilinear, AddressMode::ClampToEdge);
    assert_ne!(tex.sample(uv(0.5, 0.5)), linear(px[3]));
    assert_eq!(tex.filter(), FilterMode::Bilinear);
    assert_ne!(tex.id(), id, "GPU caches key the sampler by the id");
    assert_eq!(FilterMode::default(), FilterMode::Bilinear);
    assert_eq!(AddressMode::default(), AddressMode::Repeat);
}
