//! Derivatives on the CPU: the rasterizer's quad neighbours are the
//! triangle's interpolation at the other pixels of each 2 × 2 quad (the
//! same bits a covered pixel gets), and a program sampling a trilinear
//! texture through `SoftBackend` gets the level of detail of the sampled
//! expression's screen-space derivatives.

use std::sync::Arc;

use shaders::{
    AddressMode, Backend, Camera, FilterMode, FragmentInput, Image, Instance, Material, Mesh,
    QuadNeighbours, Scene, Texture,
};
use soft_raster::{ColorFormat, PipelineState, Rasterizer, SoftBackend, Target};
use typed_math::{ClipPoint, Color, LinearRgba, Mat4, Point2, Point3, Srgba8, degs, linear_rgba};

/// Samples `map` at the varying coordinates times `material.scale`.
mod scaled_sample {
    use shaders::{Texture, Uv, Vertex};
    use typed_math::{ClipPoint, Color, LinearRgba, Point2};

    shaders::wgsl_struct! {
        /// How much the coordinates are scaled before sampling.
        pub struct ScaleParams {
            pub scale: f32,
            pub _pad0: f32,
            pub _pad1: f32,
            pub _pad2: f32,
        }
    }

    shaders::shader! {
        shaders::varyings! {
            /// Texture coordinates.
            pub struct UvVaryings {
                pub uv: Point2<Uv>,
            }
        }

        /// Positions are clip-space x, y already.
        #[vertex]
        pub fn vertex(v: Vertex) -> (ClipPoint, UvVaryings) {
            (ClipPoint::new(v.position.x(), v.position.y(), 0.5, 1.0), UvVaryings { uv: v.uv })
        }

        /// The texture at the scaled coordinates.
        #[fragment]
        pub fn fragment(material: &ScaleParams, map: &Texture, v: UvVaryings) -> Color<LinearRgba> {
            map.sample(Point2::new(v.uv.x() * material.scale, v.uv.y() * material.scale))
        }
    }
}

/// The texture at the varying coordinates, read straight from the
/// varyings: its derivatives come from the quad's varyings, unrecorded.
mod direct_sample {
    use shaders::shader_ops::prelude::*;
    use shaders::{Texture, Uv, Vertex};
    use typed_math::{ClipPoint, Color, LinearRgba, Point2};

    shaders::shader! {
        shaders::varyings! {
            /// Texture coordinates.
            pub struct UvVaryings {
                pub uv: Point2<Uv>,
            }
        }

        /// The standard projection, so the coordinates vary in perspective.
        #[vertex]
        pub fn vertex(instance: &shaders::InstanceUniforms, v: Vertex) -> (ClipPoint, UvVaryings) {
            (instance.model_to_clip.project(v.position), UvVaryings { uv: v.uv })
        }

        /// The texture at the coordinates.
        #[fragment]
        pub fn fragment(map: &Texture, v: UvVaryings) -> Color<LinearRgba> {
            map.sample(v.uv)
        }
    }
}

/// [`direct_sample`] in eight lanes: the lanes' derivatives from their
/// quads' varyings.
mod direct_sample_wide {
    use shaders::shader_ops::prelude::*;
    use shaders::{Texture, Uv, Vertex};
    use typed_math::{ClipPoint, Color, LinearRgba, Point2};

    shaders::shader! {
        #![wide]
        shaders::varyings! {
            /// Texture coordinates.
            pub struct UvVaryings {
                pub uv: Point2<Uv>,
            }
        }

        /// The standard projection, so the coordinates vary in perspective.
        #[vertex]
        pub fn vertex(instance: &shaders::InstanceUniforms, v: Vertex) -> (ClipPoint, UvVaryings) {
            (instance.model_to_clip.project(v.position), UvVaryings { uv: v.uv })
        }

        /// The texture at the coordinates.
        #[fragment]
        pub fn fragment(map: &Texture, v: UvVaryings) -> Color<LinearRgba> {
            map.sample(v.uv)
        }
    }
}

/// [`direct_sample`] with the coordinates rebuilt from their components:
/// the same values, but not a varyings field, so recorded.
mod recorded_sample {
    use shaders::shader_ops::prelude::*;
    use shaders::{Texture, Uv, Vertex};
    use typed_math::{ClipPoint, Color, LinearRgba, Point2};

    shaders::shader! {
        shaders::varyings! {
            /// Texture coordinates.
            pub struct UvVaryings {
                pub uv: Point2<Uv>,
            }
        }

        /// As `direct_sample`'s.
        #[vertex]
        pub fn vertex(instance: &shaders::InstanceUniforms, v: Vertex) -> (ClipPoint, UvVaryings) {
            (instance.model_to_clip.project(v.position), UvVaryings { uv: v.uv })
        }

        /// The texture at the same coordinates, rebuilt.
        #[fragment]
        pub fn fragment(map: &Texture, v: UvVaryings) -> Color<LinearRgba> {
            map.sample(Point2::new(v.uv.x(), v.uv.y()))
        }
    }
}

const SIZE: u32 = 64;

/// A target-filling quad (two triangles) whose coordinates run from 0 to
/// `repeats` across it.
fn screen_quad(repeats: f32) -> Arc<Mesh> {
    let positions = vec![
        Point3::new(-1.0, -1.0, 0.0),
        Point3::new(1.0, -1.0, 0.0),
        Point3::new(1.0, 1.0, 0.0),
        Point3::new(-1.0, 1.0, 0.0),
    ];
    let uvs = positions
        .iter()
        .map(|p: &Point3<typed_math::Model>| {
            Point2::new((p.x() + 1.0) / 2.0 * repeats, (1.0 - p.y()) / 2.0 * repeats)
        })
        .collect();
    Arc::new(
        Mesh::new(positions, vec![[0, 1, 2], [0, 2, 3]])
            .unwrap()
            .with_uvs(uvs)
            .unwrap(),
    )
}

/// An 8 × 8 checker of single black and white texels.
fn texel_checker(filter: FilterMode) -> Arc<Texture> {
    let pixels = (0..64)
        .map(|i| {
            let c = if (i % 8 + i / 8) % 2 == 0 { 255 } else { 0 };
            Color::<Srgba8>::new(c, c, c, 255)
        })
        .collect();
    let image = Image::from_pixels(8, 8, pixels).unwrap();
    Arc::new(Texture::new(image, filter, AddressMode::Repeat).unwrap())
}

fn render(filter: FilterMode, repeats: f32, scale: f32) -> Image {
    let camera = Camera::look_at(
        Point3::new(0.0, 0.0, 1.0),
        Point3::ORIGIN,
        degs(45.0),
        SIZE,
        SIZE,
    )
    .unwrap();
    let mut scene = Scene::new(camera);
    let material = Material::custom::<scaled_sample::Shader>(scaled_sample::ScaleParams {
        scale,
        _pad0: 0.0,
        _pad1: 0.0,
        _pad2: 0.0,
    })
    .with_texture(texel_checker(filter));
    scene.add(Instance {
        mesh: screen_quad(repeats),
        transform: Mat4::IDENTITY,
        material,
    });
    SoftBackend::with_threads(1)
        .unwrap()
        .render(&scene)
        .unwrap()
}

/// The distinct pixel values of an image.
fn distinct(image: &Image) -> Vec<Color<Srgba8>> {
    let mut v: Vec<Color<Srgba8>> = Vec::new();
    for p in image.pixels() {
        if !v.contains(p) {
            v.push(*p);
        }
    }
    v
}

#[test]
fn two_texels_a_pixel_sample_level_one_everywhere() {
    // 16 repeats of 8 texels over 64 pixels: 2 texels a pixel, λ = 1, and
    // level 1 of a single-texel checker is uniform grey (the linear-light
    // mean of black and white, sRGB code 188), at every pixel — the
    // diagonal's helper pixels included.
    let image = render(FilterMode::Trilinear, 16.0, 1.0);
    assert_eq!(
        distinct(&image),
        vec![Color::<Srgba8>::new(188, 188, 188, 255)]
    );
    // Bilinear filtering of a minified checker aliases (at exactly two
    // texels a pixel every sample falls midway between texels, so 15
    // repeats).
    let aliased = render(FilterMode::Bilinear, 15.0, 1.0);
    assert!(distinct(&aliased).len() > 1);
}

#[test]
fn the_derivatives_are_those_of_the_sampled_expression() {
    // The varyings run at one texel a pixel (λ = 0 on their own), but the
    // shader samples at twice the coordinates: λ = 1 again.
    let image = render(FilterMode::Trilinear, 8.0, 2.0);
    assert_eq!(
        distinct(&image),
        vec![Color::<Srgba8>::new(188, 188, 188, 255)]
    );
    // At one texel a pixel the base level shows through.
    let base = render(FilterMode::Trilinear, 8.0, 1.0);
    assert!(distinct(&base).len() > 1);
}

#[test]
fn quad_neighbours_are_the_triangles_interpolation() {
    // A triangle with a non-affine (perspective) varying: wherever a
    // fragment is itself one of its quad's recorded pixels, the neighbour
    // carries exactly its bits; and the neighbours sit at the quad's
    // top-left, top-right and bottom-left pixel centres.
    let vertices = [
        (ClipPoint::new(-0.9, -0.7, 0.2, 1.0), 0.0f32),
        (ClipPoint::new(1.6, -1.2, 0.5, 2.0), 1.0),
        (ClipPoint::new(-0.3, 2.1, 0.8, 3.0), 0.5),
    ];
    let mut target = Target::new(40, 40, ColorFormat::Rgba8Srgb).unwrap();
    let checked = std::sync::atomic::AtomicUsize::new(0);
    Rasterizer::with_threads(1)
        .unwrap()
        .draw_batched_quads(
            &mut target,
            &PipelineState::default(),
            &vertices,
            &[0, 1, 2],
            |batch: &[(ClipPoint, f32)], out: &mut Vec<(ClipPoint, f32)>| {
                out.extend_from_slice(batch)
            },
            |inputs: &[FragmentInput],
             v: &[f32],
             quads: &[QuadNeighbours<f32>],
             out: &mut [Color<LinearRgba>]| {
                assert_eq!(quads.len(), inputs.len());
                for ((input, v), q) in inputs.iter().zip(v).zip(quads) {
                    let (x, y) = (input.position.x() as u32, input.position.y() as u32);
                    let (qx, qy) = ((x & !1) as f32 + 0.5, (y & !1) as f32 + 0.5);
                    let expect = [(qx, qy), (qx + 1.0, qy), (qx, qy + 1.0)];
                    for (lane, (ex, ey)) in expect.into_iter().enumerate() {
                        let p = q.inputs[lane].position;
                        assert_eq!((p.x(), p.y()), (ex, ey));
                        if p == input.position {
                            assert_eq!(q.varyings[lane].to_bits(), v.to_bits());
                            assert_eq!(q.inputs[lane].depth.to_bits(), input.depth.to_bits());
                            checked.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                        }
                    }
                }
                out.fill(linear_rgba(1.0, 1.0, 1.0, 1.0));
                0
            },
        )
        .unwrap();
    assert!(checked.into_inner() > 100);
}

#[test]
fn derivatives_from_the_varyings_are_the_recorded_ones() {
    use shaders::Program;
    assert_eq!(direct_sample::Shader::DIRECT_SAMPLES, Some(&[0usize][..]));
    const { assert!(direct_sample_wide::Shader::WIDE && !direct_sample::Shader::WIDE) };
    assert_eq!(recorded_sample::Shader::DIRECT_SAMPLES, None);
    // A floor seen at a grazing angle: every level of detail from 0 up,
    // changing within quads, at one and four samples per pixel.
    let floor = shaders::generate::plane(8.0, 8.0, 1, 1).unwrap();
    let uvs = floor
        .uvs()
        .iter()
        .map(|uv| Point2::new(uv.x() * 12.0, uv.y() * 12.0))
        .collect();
    let floor = Arc::new(floor.with_uvs(uvs).unwrap());
    let checker = texel_checker(FilterMode::Trilinear);
    for samples in [1, 4] {
        let render = |material: Material| {
            let camera = Camera::look_at(
                Point3::new(0.3, 0.6, 3.5),
                Point3::new(0.0, 0.0, -1.0),
                degs(50.0),
                96,
                64,
            )
            .unwrap();
            let mut scene = Scene::new(camera);
            scene.samples = samples;
            scene.add(Instance {
                mesh: floor.clone(),
                transform: Mat4::IDENTITY,
                material: material.with_texture(checker.clone()),
            });
            SoftBackend::with_threads(2)
                .unwrap()
                .render(&scene)
                .unwrap()
        };
        let direct = render(Material::custom::<direct_sample::Shader>(shaders::NoParams));
        let wide = render(Material::custom::<direct_sample_wide::Shader>(
            shaders::NoParams,
        ));
        let recorded = render(Material::custom::<recorded_sample::Shader>(
            shaders::NoParams,
        ));
        assert_eq!(direct, recorded, "{samples} samples");
        assert_eq!(wide, recorded, "{samples} samples, eight lanes");
        assert!(distinct(&direct).len() > 20, "a textured floor was drawn");
    }
}
