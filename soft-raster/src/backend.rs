//! [`shaders::Backend`] on the CPU: a whole [`Scene`] to an [`Image`] in one
//! call, every instance drawn by its material's [`shaders::Program`] run
//! natively through [`Rasterizer::draw_batched`]: one virtual call per
//! [`VERTEX_BATCH`](crate::pipeline::VERTEX_BATCH) vertices (the batches
//! shade in parallel) and one per batch of fragments, never one per
//! vertex or fragment.

use std::collections::HashMap;
use std::fmt;
use std::sync::Arc;

use shaders::{
    Backend, Image, ImageError, MeshId, RenderError, Scene, SceneError, VaryingBlock, Vertex,
};

use crate::error::DrawError;
use crate::pipeline::Rasterizer;
use crate::shadow_pass::ShadowPass;
use crate::state::PipelineState;
use crate::stats::Stats;
use crate::target::{ColorFormat, Target};

/// Why the CPU backend could not render a scene.
#[derive(Debug)]
pub enum SoftError {
    /// The scene is invalid.
    Scene(SceneError),
    /// A draw call failed (e.g. a target size out of range).
    Draw(DrawError),
    /// The image could not be produced.
    Image(ImageError),
}

impl fmt::Display for SoftError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Scene(e) => e.fmt(f),
            Self::Draw(e) => e.fmt(f),
            Self::Image(e) => e.fmt(f),
        }
    }
}
impl std::error::Error for SoftError {}
impl From<SceneError> for SoftError {
    fn from(e: SceneError) -> Self {
        Self::Scene(e)
    }
}
impl From<DrawError> for SoftError {
    fn from(e: DrawError) -> Self {
        Self::Draw(e)
    }
}
impl From<ImageError> for SoftError {
    fn from(e: ImageError) -> Self {
        Self::Image(e)
    }
}
impl From<SoftError> for RenderError {
    fn from(e: SoftError) -> Self {
        match e {
            SoftError::Scene(e) => RenderError::Scene(e),
            SoftError::Image(e) => RenderError::Image(e),
            SoftError::Draw(e) => e.into(),
        }
    }
}

/// The CPU backend. Keeps its target, rasterizer buffers and interleaved
/// vertex buffers (per [`MeshId`]) between frames; shaded vertices depend
/// on program, parameters and instance, so they are shaded every draw.
///
/// ```
/// use std::sync::Arc;
/// use shaders::{generate, Backend, Camera, Instance, Light, Material, Scene, Shading};
/// use soft_raster::SoftBackend;
/// use typed_math::{degs, linear_rgb, linear_rgba, Dir3, Mat4, Point3, Vec3};
///
/// let mut scene = Scene::new(Camera::look_at(Point3::new(0.0, 0.0, 3.0), Point3::ORIGIN, degs(45.0), 64, 48).unwrap());
/// scene.add_light(Light::Directional { direction: Dir3::NEG_Z, color: linear_rgb(1.0, 1.0, 1.0), intensity: 1.0 });
/// scene.add(Instance {
///     mesh: Arc::new(generate::uv_sphere(1.0, 16, 8).unwrap()),
///     transform: Mat4::IDENTITY,
///     material: Material::new(Shading::Lambert, linear_rgba(0.8, 0.2, 0.2, 1.0)),
/// });
/// let image = SoftBackend::new().render(&scene).unwrap();
/// assert_eq!((image.width(), image.height()), (64, 48));
/// ```
pub struct SoftBackend {
    raster: Rasterizer<VaryingBlock>,
    target: Option<Target>,
    vertices: HashMap<MeshId, Arc<Vec<Vertex>>>,
    shadows: ShadowPass,
    last_stats: Stats,
}

impl Default for SoftBackend {
    fn default() -> Self {
        Self::new()
    }
}

impl SoftBackend {
    /// A backend on all cores (rayon's global pool).
    pub fn new() -> Self {
        Self::with_rasterizer(Rasterizer::new())
    }
    /// A backend with its own pool of `threads` threads, pinned to CPUs
    /// (see [`Rasterizer::with_threads`]).
    pub fn with_threads(threads: usize) -> Result<Self, DrawError> {
        Ok(Self::with_rasterizer(Rasterizer::with_threads(threads)?))
    }
    /// A backend drawing on `pool` (see [`Rasterizer::with_pool`]).
    pub fn with_pool(pool: std::sync::Arc<rayon::ThreadPool>) -> Self {
        Self::with_rasterizer(Rasterizer::with_pool(pool))
    }
    fn with_rasterizer(raster: Rasterizer<VaryingBlock>) -> Self {
        Self {
            raster,
            target: None,
            vertices: HashMap::new(),
            shadows: ShadowPass::default(),
            last_stats: Stats::default(),
        }
    }
    /// Counters of the last frame, summed over its draw calls (the main
    /// pass; shadow depth passes are not counted).
    pub fn last_stats(&self) -> Stats {
        self.last_stats
    }

    /// Renders into the backend's target and returns it (no image copy).
    pub fn render_to_target(&mut self, scene: &Scene) -> Result<&Target, SoftError> {
        let frame = scene.frame_uniforms()?;
        let instances = scene.instance_uniforms(frame.world_to_clip)?;
        let (w, h) = (scene.camera.width, scene.camera.height);
        let target = match self.target.take() {
            Some(t) if t.width() == w && t.height() == h && t.samples() == scene.samples => t,
            _ => Target::with_samples(w, h, ColorFormat::Rgba8Srgb, scene.samples)?,
        };
        let target = self.target.insert(target);
        target.clear(shaders::tone::tone_map(&frame, scene.clear_color), 1.0);

        // Interleave each mesh once; forget meshes no longer in the scene.
        let in_scene: std::collections::HashSet<MeshId> =
            scene.instances.iter().map(|i| i.mesh.id()).collect();
        self.vertices.retain(|id, _| in_scene.contains(id));
        // The shadow maps first (depth from each shadow-casting light).
        let shadow_maps =
            self.shadows
                .render(&mut self.raster, scene, &frame, &mut self.vertices)?;
        let mut stats = Stats::default();
        for (instance, uniforms) in scene.instances.iter().zip(&instances) {
            let vertices = self
                .vertices
                .entry(instance.mesh.id())
                .or_insert_with(|| Arc::new(instance.mesh.vertices()))
                .clone();
            let material = &instance.material;
            let state = PipelineState::from_raster(material.raster_state());
            let program = material.program();
            let params = material.params_bytes();
            let textures = &material.textures;
            if program.needs_quads(textures) {
                // Mipmapped textures: the fragment stage needs derivatives.
                let s = self.raster.draw_batched_quads(
                    target,
                    &state,
                    &vertices,
                    instance.mesh.indices(),
                    |batch, out| program.shade_vertices(&frame, uniforms, params, batch, out),
                    |inputs, varyings, quads, out| {
                        program.shade_fragments_quads(
                            &frame,
                            uniforms,
                            params,
                            textures,
                            shadow_maps,
                            inputs,
                            varyings,
                            quads,
                            out,
                        );
                        0
                    },
                )?;
                stats.accumulate(&s);
                continue;
            }
            // Programs never discard on the CPU: their fragments share
            // batches across triangles.
            let s = self.raster.draw_batched_no_discard(
                target,
                &state,
                &vertices,
                instance.mesh.indices(),
                |batch, out| program.shade_vertices(&frame, uniforms, params, batch, out),
                |inputs, varyings, out| {
                    program.shade_fragments_with_shadows(
                        &frame,
                        uniforms,
                        params,
                        &material.textures,
                        shadow_maps,
                        inputs,
                        varyings,
                        out,
                    )
                },
            )?;
            stats.accumulate(&s);
        }
        self.last_stats = stats;
        Ok(target)
    }
}

impl Backend for SoftBackend {
    type Error = SoftError;

    fn name(&self) -> &'static str {
        "soft-raster"
    }

    fn render(&mut self, scene: &Scene) -> Result<Image, SoftError> {
        Ok(self.render_to_target(scene)?.to_image()?)
    }

    fn render_into(&mut self, scene: &Scene, image: &mut Image) -> Result<(), SoftError> {
        self.render_to_target(scene)?;
        let target = self.target.as_ref().expect("rendered above");
        // The copy's rows on the rasterizer's threads.
        Ok(self.raster.install(|| target.write_image(image))?)
    }
}
