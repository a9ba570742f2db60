//! Cube maps: six square faces sampled by direction, with the face
//! selection and seamless edge filtering of Vulkan as lavapipe implements
//! them (gallivm `lp_build_cube_lookup`, `lp_build_cube_new_coords` and the
//! accurate-corner path of `lp_build_sample_image_linear`).
//!
//! **Face selection** (Vulkan "Cube Map Face Selection"): the face is that
//! of the component of largest magnitude, `+X, −X, +Y, −Y, +Z, −Z` =
//! faces 0 to 5 (a negative zero counts as negative); on ties z wins over
//! y and y over x, as lavapipe chooses (Vulkan leaves ties to the
//! implementation). The face coordinates are `s = ½·sc/|ma| + ½`,
//! `t = ½·tc/|ma| + ½` with Vulkan's table: `+X: (−z, −y)`, `−X: (z, −y)`,
//! `+Y: (x, z)`, `−Y: (x, −z)`, `+Z: (x, −y)`, `−Z: (−x, −y)`.
//!
//! **Seams** (Vulkan "Cube Map Edge Handling"): a bilinear footprint that
//! leaves its face takes the texels across the edge from the adjacent face
//! (the texel of that face nearest the extended face's texel centre); when
//! the footprint leaves through a corner, where three faces meet and no
//! fourth texel exists, that texel's weight is shared equally by the other
//! three (lavapipe's accurate corners).
//!
//! Cube maps have one level (no mip chain): sampling is bilinear in linear
//! light after sRGB decoding, and needs no derivatives.

use typed_math::{Color, LinearRgba, Vec3};

use crate::error::{ImageError, SizeProblem};
use crate::image::{Image, check_side, try_with_capacity};
use crate::texture::TextureId;

/// What a program samples in a texture slot: a 2D texture by `uv`, or a
/// cube map by direction (`&CubeTexture` in a `shader!` stage,
/// `texture_cube<f32>` in WGSL).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum TextureKind {
    /// `texture_2d<f32>`.
    #[default]
    D2,
    /// `texture_cube<f32>`.
    Cube,
}

impl std::fmt::Display for TextureKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            TextureKind::D2 => "2D texture",
            TextureKind::Cube => "cube map",
        })
    }
}

/// The kind of slot `slot` among `kinds` (a program's
/// [`TEXTURE_KINDS`](crate::Program::TEXTURE_KINDS)): slots past the list
/// are 2D, so hand-written programs that declare no kinds keep working.
pub fn slot_kind(kinds: &[TextureKind], slot: usize) -> TextureKind {
    kinds.get(slot).copied().unwrap_or_default()
}

/// Whether every texture is of the kind its slot declares.
pub fn kinds_match(kinds: &[TextureKind], textures: &[std::sync::Arc<crate::Texture>]) -> bool {
    textures
        .iter()
        .enumerate()
        .all(|(i, t)| (t.cube().is_some()) == (slot_kind(kinds, i) == TextureKind::Cube))
}

/// The cube map of a texture in a cube slot, for the code `shader!`
/// generates. [`Scene::validate`](crate::Scene::validate) and the CPU
/// backend refuse a 2D texture there before any stage runs; should one
/// still arrive, it reads as a black cube rather than a panic.
pub fn cube_of(texture: &crate::Texture) -> &CubeTexture {
    static BLACK: std::sync::OnceLock<CubeTexture> = std::sync::OnceLock::new();
    texture.cube().unwrap_or_else(|| {
        BLACK.get_or_init(|| {
            let black = || {
                Image::new(1, 1, Color::<typed_math::Srgba8>::new(0, 0, 0, 255))
                    .expect("1 × 1 is a valid size")
            };
            CubeTexture::new([black(), black(), black(), black(), black(), black()])
                .expect("six 1 × 1 faces are a valid cube")
        })
    })
}

/// Longest cube-map face side accepted: 4096, so that the six faces and
/// their linear copies (20 bytes a texel) stay under 2 GiB.
pub const MAX_CUBE_SIDE: u32 = 1 << 12;

/// The faces of a cube map, in Vulkan's layer order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CubeFace {
    /// +X (layer 0).
    PosX,
    /// −X (layer 1).
    NegX,
    /// +Y (layer 2).
    PosY,
    /// −Y (layer 3).
    NegY,
    /// +Z (layer 4).
    PosZ,
    /// −Z (layer 5).
    NegZ,
}

impl CubeFace {
    /// All six, in layer order.
    pub const ALL: [CubeFace; 6] = [
        CubeFace::PosX,
        CubeFace::NegX,
        CubeFace::PosY,
        CubeFace::NegY,
        CubeFace::PosZ,
        CubeFace::NegZ,
    ];
    /// The array layer of the face (0 to 5).
    pub fn layer(self) -> usize {
        self as usize
    }
}

/// Six square sRGB faces of one size, sampled by direction.
///
/// ```
/// use shaders::cubemap::{CubeFace, CubeTexture};
/// use shaders::Image;
/// use typed_math::{Color, Srgba8, Vec3, World};
/// let faces = CubeFace::ALL.map(|f| {
///     let c = 40 * f.layer() as u8;
///     Image::new(4, 4, Color::<Srgba8>::new(c, c, c, 255)).unwrap()
/// });
/// let sky = CubeTexture::new(faces).unwrap();
/// // Looking down −Y reads face 3.
/// let c = sky.sample(Vec3::<World>::new(0.1, -1.0, 0.2));
/// assert_eq!(c.to_srgb8(), Color::<Srgba8>::new(120, 120, 120, 255));
///
/// // Faces of different sizes are refused.
/// let mut faces = CubeFace::ALL.map(|_| Image::new(4, 4, Color::<Srgba8>::TRANSPARENT).unwrap());
/// faces[2] = Image::new(4, 2, Color::<Srgba8>::TRANSPARENT).unwrap();
/// let err = CubeTexture::new(faces).unwrap_err();
/// assert_eq!(err.to_string(), "cube face 2 is 4×2: the six faces of a cube map must be squares of one size (4×4, the first face's)");
/// ```
#[derive(Debug)]
pub struct CubeTexture {
    id: TextureId,
    side: u32,
    faces: [Image; 6],
    linear: [Vec<glam::Vec4>; 6],
}

impl Clone for CubeTexture {
    fn clone(&self) -> Self {
        Self {
            id: TextureId::next(),
            side: self.side,
            faces: self.faces.clone(),
            linear: self.linear.clone(),
        }
    }
}

impl CubeTexture {
    /// A cube map of `faces` in [`CubeFace::ALL`] order. Every face must be
    /// a square of the first face's size, at most [`MAX_CUBE_SIDE`].
    pub fn new(faces: [Image; 6]) -> Result<Self, ImageError> {
        let side = faces[0].width();
        check_side(side, faces[0].height(), MAX_CUBE_SIDE, "MAX_CUBE_SIDE")?;
        for (k, f) in faces.iter().enumerate() {
            if f.width() != side || f.height() != side {
                return Err(ImageError::InvalidSize {
                    width: f.width(),
                    height: f.height(),
                    problem: SizeProblem::CubeFace {
                        face: k as u8,
                        side,
                    },
                });
            }
        }
        let n = side as usize * side as usize;
        let mut linear: [Vec<glam::Vec4>; 6] = Default::default();
        for (l, f) in linear.iter_mut().zip(&faces) {
            *l = try_with_capacity(n, side, side)?;
            l.extend(f.pixels().iter().map(|p| p.to_linear().to_glam()));
        }
        Ok(Self {
            id: TextureId::next(),
            side,
            faces,
            linear,
        })
    }

    /// Identity of the contents, for GPU caches.
    pub fn id(&self) -> TextureId {
        self.id
    }
    /// The side of every face, in texels.
    pub fn side(&self) -> u32 {
        self.side
    }
    /// The encoded texels of `face`.
    pub fn face(&self, face: CubeFace) -> &Image {
        &self.faces[face.layer()]
    }

    /// The linear colour seen in direction `dir` (any length; the zero
    /// vector reads the centre of +Z), bilinear across seams. Never
    /// panics, also for non-finite directions.
    pub fn sample<F>(&self, dir: Vec3<F>) -> Color<LinearRgba> {
        let (face, s, t) = select_face(dir.to_glam());
        let n = self.side as i64;
        let u = s * n as f32 - 0.5;
        let v = t * n as f32 - 0.5;
        let (x0, fx) = split(u);
        let (y0, fy) = split(v);
        let (x1, y1) = (x0.saturating_add(1), y0.saturating_add(1));
        if x0 >= 0 && y0 >= 0 && x1 < n && y1 < n {
            // All four texels on this face (all but the texels along its
            // edges): read directly, the same values `texel` returns.
            let f = &self.linear[face];
            let at = |x: i64, y: i64| f[(y * n + x) as usize];
            let top = at(x0, y0).lerp(at(x1, y0), fx);
            let bottom = at(x0, y1).lerp(at(x1, y1), fx);
            return Color::<LinearRgba>::from_glam(top.lerp(bottom, fy));
        }
        let off = |c: i64| c < 0 || c >= n;
        let texel = |x: i64, y: i64| self.texel(face, x, y);
        let (c00, c01, c10, c11) = (texel(x0, y0), texel(x1, y0), texel(x0, y1), texel(x1, y1));
        let corner = [
            off(x0) && off(y0),
            off(x1) && off(y0),
            off(x0) && off(y1),
            off(x1) && off(y1),
        ];
        let c = if corner.iter().any(|&c| c) {
            // No texel at the corner: its weight goes in equal thirds to
            // the other three.
            let mut w = [
                (1.0 - fx) * (1.0 - fy),
                fx * (1.0 - fy),
                (1.0 - fx) * fy,
                fx * fy,
            ];
            let missing = corner
                .iter()
                .zip(&w)
                .map(|(c, w)| if *c { *w } else { 0.0 })
                .sum::<f32>();
            for (w, c) in w.iter_mut().zip(corner) {
                *w = if c { 0.0 } else { *w + missing / 3.0 };
            }
            c00 * w[0] + c01 * w[1] + c10 * w[2] + c11 * w[3]
        } else {
            let top = c00.lerp(c01, fx);
            let bottom = c10.lerp(c11, fx);
            top.lerp(bottom, fy)
        };
        Color::<LinearRgba>::from_glam(c)
    }

    /// Texel `(x, y)` of `face`, or across the edge on the adjacent face
    /// when `(x, y)` is off this one in one axis (in both, the corner, the
    /// caller gives it no weight).
    fn texel(&self, face: usize, x: i64, y: i64) -> glam::Vec4 {
        let n = self.side as i64;
        let (face, x, y) = if (0..n).contains(&x) && (0..n).contains(&y) {
            (face, x, y)
        } else {
            // The texel centre on the face's plane extended past its edge,
            // as a direction: its face and texel there.
            let sc = 2.0 * (x as f32 + 0.5) / n as f32 - 1.0;
            let tc = 2.0 * (y as f32 + 0.5) / n as f32 - 1.0;
            let (f, s, t) = select_face(face_direction(face, sc, tc));
            let to_texel = |c: f32| crate::cpu::floor_split(c * n as f32).0.clamp(0, n - 1);
            (f, to_texel(s), to_texel(t))
        };
        let (x, y) = (x.clamp(0, n - 1), y.clamp(0, n - 1));
        self.linear[face][(y * n + x) as usize]
    }
}

/// The face (0 to 5) a direction selects and its coordinates `s`, `t` on
/// it (in [0, 1] for finite non-zero directions), as lavapipe computes
/// them (see the [module](self) documentation).
///
/// ```
/// use shaders::cubemap::select_face;
/// use glam::Vec3;
/// assert_eq!(select_face(Vec3::new(1.0, 0.0, 0.0)), (0, 0.5, 0.5));
/// // Ties: z over y, y over x.
/// assert_eq!(select_face(Vec3::new(1.0, 1.0, 1.0)).0, 4);
/// assert_eq!(select_face(Vec3::new(1.0, -1.0, 0.5)).0, 3);
/// // −X: s follows +z.
/// assert_eq!(select_face(Vec3::new(-2.0, 0.0, 1.0)), (1, 0.75, 0.5));
/// ```
pub fn select_face(d: glam::Vec3) -> (usize, f32, f32) {
    let (ax, ay, az) = (d.x.abs(), d.y.abs(), d.z.abs());
    let x_over_y = ax > ay;
    let z_major = az >= ax.max(ay);
    let (axis, ma) = if z_major {
        (2, d.z)
    } else if x_over_y {
        (0, d.x)
    } else {
        (1, d.y)
    };
    let negative = ma.is_sign_negative();
    let flip = |v: f32| if negative { -v } else { v };
    let (sc, tc) = match axis {
        0 => (flip(-d.z), -d.y),
        1 => (d.x, flip(d.z)),
        _ => (flip(d.x), -d.y),
    };
    let half_inv = if ma.abs() > 0.0 { 0.5 / ma.abs() } else { 0.0 };
    (
        2 * axis + usize::from(negative),
        sc * half_inv + 0.5,
        tc * half_inv + 0.5,
    )
}

/// The direction through the centre of texel `(x, y)` of `face` on a cube
/// of `side` texels (not normalized): what a generator of cube faces
/// evaluates per texel.
///
/// ```
/// use shaders::cubemap::{select_face, texel_direction, CubeFace};
/// let d = texel_direction(CubeFace::NegZ, 0, 0, 2);
/// assert_eq!(select_face(d), (5, 0.25, 0.25));
/// ```
pub fn texel_direction(face: CubeFace, x: u32, y: u32, side: u32) -> glam::Vec3 {
    let n = side.max(1) as f32;
    let sc = 2.0 * (x as f32 + 0.5) / n - 1.0;
    let tc = 2.0 * (y as f32 + 0.5) / n - 1.0;
    face_direction(face.layer(), sc, tc)
}

/// The direction through face coordinates `(sc, tc)` in [−1, 1] (or past
/// them) of `face`: the inverse of [`select_face`]'s table.
fn face_direction(face: usize, sc: f32, tc: f32) -> glam::Vec3 {
    match face {
        0 => glam::Vec3::new(1.0, -tc, -sc),
        1 => glam::Vec3::new(-1.0, -tc, sc),
        2 => glam::Vec3::new(sc, 1.0, tc),
        3 => glam::Vec3::new(sc, -1.0, -tc),
        4 => glam::Vec3::new(sc, -tc, 1.0),
        _ => glam::Vec3::new(-sc, -tc, -1.0),
    }
}

/// `floor(x)` and the fraction above it; non-finite coordinates give
/// texel 0 with no fraction (the caller clamps).
fn split(x: f32) -> (i64, f32) {
    if x.is_finite() {
        crate::cpu::floor_split(x)
    } else {
        (0, 0.0)
    }
}
