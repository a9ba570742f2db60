//! How closely two renderings agree: the metrics of the cross-backend
//! tests and the `diff` tool, and a heat map of the differences.

use shaders::Image;
use typed_math::{Color, Srgba8};

/// A pixel "differs" when its largest channel difference exceeds this
/// (in 8-bit codes).
pub const DIFF_THRESHOLD: u8 = 2;

/// Agreement of two images of the same size.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Metrics {
    /// Share of pixels whose largest channel difference exceeds
    /// [`DIFF_THRESHOLD`] (0 to 1).
    pub differing: f64,
    /// Largest channel difference over the image, in codes.
    pub max_diff: u8,
    /// Peak signal-to-noise ratio over RGB, in dB (infinite if identical).
    pub psnr: f64,
    /// Share of pixels covered (differing from the clear colour by more than
    /// [`DIFF_THRESHOLD`]) in one image only.
    pub coverage_mismatch: f64,
    /// Share of pixels covered in the first image.
    pub covered: f64,
}

impl std::fmt::Display for Metrics {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "differing {:.4}% (> {DIFF_THRESHOLD}/255), max diff {}/255, PSNR {:.1} dB, coverage mismatch {:.4}%, covered {:.1}%",
            100.0 * self.differing,
            self.max_diff,
            self.psnr,
            100.0 * self.coverage_mismatch,
            100.0 * self.covered
        )
    }
}

fn channel_diff(a: Color<Srgba8>, b: Color<Srgba8>) -> u8 {
    let (a, b) = (a.to_array(), b.to_array());
    (0..4).map(|i| a[i].abs_diff(b[i])).max().unwrap_or(0)
}

/// Compares `a` with `b`; `clear` is the background both were cleared to.
/// `None` if the sizes differ.
pub fn compare(a: &Image, b: &Image, clear: Color<Srgba8>) -> Option<Metrics> {
    if (a.width(), a.height()) != (b.width(), b.height()) {
        return None;
    }
    let n = a.pixels().len() as f64;
    let (mut differing, mut max_diff, mut sq, mut coverage, mut covered) =
        (0usize, 0u8, 0f64, 0usize, 0usize);
    for (&pa, &pb) in a.pixels().iter().zip(b.pixels()) {
        let d = channel_diff(pa, pb);
        max_diff = max_diff.max(d);
        if d > DIFF_THRESHOLD {
            differing += 1;
        }
        let (ca, cb) = (pa.to_array(), pb.to_array());
        for i in 0..3 {
            let e = ca[i] as f64 - cb[i] as f64;
            sq += e * e;
        }
        // "Covered" = visibly not the clear colour (beyond the threshold).
        let (covered_a, covered_b) = (
            channel_diff(pa, clear) > DIFF_THRESHOLD,
            channel_diff(pb, clear) > DIFF_THRESHOLD,
        );
        if covered_a != covered_b {
            coverage += 1;
        }
        if covered_a {
            covered += 1;
        }
    }
    let mse = sq / (3.0 * n);
    let psnr = if mse == 0.0 {
        f64::INFINITY
    } else {
        10.0 * (255.0f64 * 255.0 / mse).log10()
    };
    Some(Metrics {
        differing: differing as f64 / n,
        max_diff,
        psnr,
        coverage_mismatch: coverage as f64 / n,
        covered: covered as f64 / n,
    })
}

/// A heat map of the largest channel difference per pixel: black where
/// equal, blue within the threshold, through red to yellow for larger
/// differences. `None` if the sizes differ.
pub fn heat_map(a: &Image, b: &Image) -> Option<Image> {
    if (a.width(), a.height()) != (b.width(), b.height()) {
        return None;
    }
    let pixels = a
        .pixels()
        .iter()
        .zip(b.pixels())
        .map(|(&pa, &pb)| match channel_diff(pa, pb) {
            0 => Color::<Srgba8>::new(0, 0, 0, 255),
            d if d <= DIFF_THRESHOLD => Color::<Srgba8>::new(0, 0, 160, 255),
            d => {
                let t = (d as f32 / 64.0).min(1.0);
                Color::<Srgba8>::new(255, (255.0 * t) as u8, 0, 255)
            }
        })
        .collect();
    Image::from_pixels(a.width(), a.height(), pixels).ok()
}

/// Images placed left to right (heights must match).
pub fn side_by_side(images: &[&Image]) -> Option<Image> {
    let height = images.first()?.height();
    if images.iter().any(|i| i.height() != height) {
        return None;
    }
    let width: u32 = images.iter().map(|i| i.width()).sum();
    let mut out = Image::new(width, height, Color::<Srgba8>::new(0, 0, 0, 255)).ok()?;
    let mut x0 = 0;
    for img in images {
        for y in 0..height {
            for x in 0..img.width() {
                *out.pixel_mut(x0 + x, y)? = img.pixel(x, y)?;
            }
        }
        x0 += img.width();
    }
    Some(out)
}

/// [`side_by_side`] with each panel's name drawn at its top-left corner,
/// white on black, so that a reader can tell the panels apart.
pub fn labelled_side_by_side(panels: &[(&Image, &str)]) -> Option<Image> {
    let images: Vec<&Image> = panels.iter().map(|(img, _)| *img).collect();
    let mut out = side_by_side(&images)?;
    let scale = crate::label::scale_for(out.height());
    let (white, black) = (
        Color::<Srgba8>::new(255, 255, 255, 255),
        Color::<Srgba8>::new(0, 0, 0, 255),
    );
    let mut x0 = 0;
    for (img, name) in panels {
        crate::label::draw_label(&mut out, x0 + 2, 2, name, scale, white, black);
        x0 += img.width();
    }
    Some(out)
}
