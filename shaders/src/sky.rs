//! The sky: a cube map drawn behind everything, on both backends, as an
//! ordinary instance whose program puts every fragment on the far plane
//! (clip `z = w`) and whose material is
//! [`behind_everything`](crate::Material::behind_everything) (depth test
//! `LessEqual` against the cleared depth 1, no depth write). The sky
//! therefore shows exactly where nothing opaque was drawn, whatever its
//! place among the instances; add it before blended instances (they write
//! no depth, so a later sky would paint over them).
//!
//! The program ([`program`]) draws a unit cube centred on the camera,
//! seen from inside, and samples the cube map along the direction from the
//! eye: the camera's translation never moves the sky.
//!
//! ```
//! use std::sync::Arc;
//! use shaders::{sky, Backend, Camera, Scene};
//! use typed_math::{degs, linear_rgb, Point3};
//! let cube = sky::gradient(16, linear_rgb(0.1, 0.3, 0.8), linear_rgb(0.8, 0.85, 0.9), linear_rgb(0.2, 0.18, 0.15))?;
//! let mut scene = Scene::new(Camera::look_at(Point3::new(0.0, 1.0, 3.0), Point3::ORIGIN, degs(60.0), 32, 24)?);
//! scene.add(sky::skybox(Arc::new(shaders::Texture::from_cube(cube)?))?);
//! let image = soft_raster::SoftBackend::new().render(&scene)?;
//! // Every pixel is sky: none is left at the (black) clear colour.
//! assert!(image.pixels().iter().all(|p| p.r() > 0 || p.g() > 0 || p.b() > 0));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use std::sync::Arc;

use typed_math::{Color, LinearRgb, Mat4, Srgba8};

use crate::cubemap::{CubeFace, CubeTexture, texel_direction};
use crate::error::{ImageError, MeshError};
use crate::image::Image;
use crate::mesh::{Mesh, generate};
use crate::scene::{Instance, Material};
use crate::texture::Texture;

/// The sky program: a camera-centred cube on the far plane, sampled by
/// direction.
pub mod program {
    crate::shader! {
        #![wide]
        use typed_math::{ClipPoint, Color, LinearRgba, Point3, Vec3, World};
        use crate::cubemap::CubeTexture;
        use crate::shader_ops::prelude::*;
        use crate::{FrameUniforms, Vertex};

        crate::varyings! {
            /// The direction from the eye.
            pub struct SkyVaryings {
                /// From the eye towards the sky (not normalized).
                pub direction: Vec3<World>,
            }
        }

        /// The cube's corner as a direction from the eye, on the far plane.
        #[vertex]
        pub fn vertex(frame: &FrameUniforms, v: Vertex) -> (ClipPoint, SkyVaryings) {
            let direction: Vec3<World> = Vec3::new(v.position.x(), v.position.y(), v.position.z());
            let at: Point3<World> = frame.camera_position + direction;
            let c = frame.world_to_clip.project(at);
            (ClipPoint::new(c.x(), c.y(), c.w(), c.w()), SkyVaryings { direction })
        }

        /// The sky along the direction.
        #[fragment]
        pub fn fragment(sky: &CubeTexture, v: SkyVaryings) -> Color<LinearRgba> {
            sky.sample(v.direction)
        }
    }
}

/// The instance that draws `sky` (a texture made by
/// [`Texture::from_cube`]) behind everything. A 2D texture is refused by
/// [`Scene::validate`](crate::Scene::validate) as a texture of the wrong
/// kind.
pub fn skybox(sky: Arc<Texture>) -> Result<Instance, MeshError> {
    let cube = generate::cube(2.0)?;
    // Seen from inside: reverse the winding so the faces face the eye.
    let inward = cube
        .triangles()
        .iter()
        .map(|&[a, b, c]| [a, c, b])
        .collect();
    let mesh = Mesh::new(cube.positions().to_vec(), inward)?;
    Ok(Instance {
        mesh: Arc::new(mesh),
        transform: Mat4::IDENTITY,
        material: Material::custom::<program::Shader>(crate::NoParams)
            .with_texture(sky)
            .behind_everything(),
    })
}

/// A procedural sky of `side`-texel faces: `zenith` straight up, `horizon`
/// at the horizon and `ground` below it, blended smoothly by elevation in
/// linear light (for tests, examples and a default backdrop).
pub fn gradient(
    side: u32,
    zenith: Color<LinearRgb>,
    horizon: Color<LinearRgb>,
    ground: Color<LinearRgb>,
) -> Result<CubeTexture, ImageError> {
    let face = |f: CubeFace| -> Result<Image, ImageError> {
        let mut image = Image::new(side, side, Color::<Srgba8>::TRANSPARENT)?;
        for y in 0..side {
            for x in 0..side {
                let d = texel_direction(f, x, y, side).normalize_or_zero();
                let up = d.y;
                let c = if up >= 0.0 {
                    typed_math::lerp(horizon, zenith, up.sqrt())
                } else {
                    typed_math::lerp(horizon, ground, (-up).sqrt())
                };
                if let Some(p) = image.pixel_mut(x, y) {
                    *p = c.with_alpha(1.0).to_srgb8();
                }
            }
        }
        Ok(image)
    };
    CubeTexture::new([
        face(CubeFace::PosX)?,
        face(CubeFace::NegX)?,
        face(CubeFace::PosY)?,
        face(CubeFace::NegY)?,
        face(CubeFace::PosZ)?,
        face(CubeFace::NegZ)?,
    ])
}
