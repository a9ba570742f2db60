//! [`shaders::Backend`] on wgpu.

use shaders::program::MAX_PARAMS_SIZE;
use shaders::{Backend, Image, InstanceUniforms, Scene};

use crate::context::GpuContext;
use crate::error::GpuError;
use crate::multisample::Multisample;
use crate::offscreen::Offscreen;
use crate::pipelines::{COLOR_FORMAT, Pipelines, Specialization};
use crate::resources::Resources;
use crate::shadow_pass::ShadowPass;

/// The GPU backend: a device, a cached pipeline per shader program and
/// fixed-function state, meshes and textures
/// uploaded once, uniform buffers and an offscreen target reused across
/// frames.
///
/// ```no_run
/// use std::sync::Arc;
/// use shaders::{generate, Backend, Camera, Instance, Light, Material, Scene, Shading};
/// use typed_math::{degs, linear_rgb, linear_rgba, Dir3, Mat4, Point3};
///
/// let camera = Camera::look_at(Point3::new(0.0, 0.0, 3.0), Point3::ORIGIN, degs(45.0), 640, 480)?;
/// let mut scene = Scene::new(camera);
/// scene.add_light(Light::Directional { direction: Dir3::NEG_Z, color: linear_rgb(1.0, 1.0, 1.0), intensity: 1.0 });
/// scene.add(Instance {
///     mesh: Arc::new(generate::uv_sphere(1.0, 32, 16)?),
///     transform: Mat4::IDENTITY,
///     material: Material::new(Shading::Lambert, linear_rgba(0.8, 0.2, 0.2, 1.0)),
/// });
/// // Fails with instructions when no Vulkan adapter is installed.
/// let mut gpu = gpu_backend::GpuBackend::new()?;
/// let image = gpu.render(&scene)?; // same scene, same pixels as soft-raster
/// image.save_png("sphere.png")?;
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub struct GpuBackend {
    ctx: GpuContext,
    pipelines: Pipelines,
    resources: Resources,
    offscreen: Option<Offscreen>,
    /// Made when a scene first asks for 4 samples per pixel.
    multisample: Option<Multisample>,
    frame_buffer: wgpu::Buffer,
    /// The shadow depth passes and the frame bind group (uniforms and
    /// shadow maps).
    shadows: ShadowPass,
    uniforms: Option<UniformBuffers>,
    instance_stride: u64,
    params_stride: u64,
    /// Per-frame scratch, kept so that a steady frame allocates nothing.
    staging: Staging,
}

/// The per-frame uniform blocks of every instance: its [`InstanceUniforms`]
/// and its material block, each in a slot at a dynamic offset, with room
/// for `capacity` instances (grown by powers of two).
struct UniformBuffers {
    instances: wgpu::Buffer,
    materials: wgpu::Buffer,
    group: wgpu::BindGroup,
    capacity: usize,
}

/// Reused per-frame memory.
#[derive(Default)]
struct Staging {
    instances: Vec<u8>,
    materials: Vec<u8>,
    draws: Vec<Draw>,
    /// What the frame, instance and material buffers hold now.
    uploaded: Uploaded,
}

/// The bytes last written to each uniform buffer, so that a frame whose
/// uniforms did not change (a still scene, a benchmark) writes nothing:
/// each `write_buffer` costs a staging buffer and a copy in a command
/// buffer of its own ahead of the frame's.
#[derive(Default)]
struct Uploaded {
    frame: Vec<u8>,
    instances: Vec<u8>,
    materials: Vec<u8>,
}

/// Writes `bytes` to `buffer` at offset 0 unless `uploaded` (what the
/// buffer holds) already equals them; then remembers them.
fn write_if_changed(
    queue: &wgpu::Queue,
    buffer: &wgpu::Buffer,
    bytes: &[u8],
    uploaded: &mut Vec<u8>,
) {
    if uploaded.as_slice() != bytes {
        queue.write_buffer(buffer, 0, bytes);
        uploaded.clear();
        uploaded.extend_from_slice(bytes);
    }
}

/// One draw call, resolved before the render pass.
struct Draw {
    instance: usize,
    pipeline: wgpu::RenderPipeline,
    textures: Option<wgpu::BindGroup>,
}

/// `size` rounded up to a multiple of `align`.
fn aligned(size: usize, align: u64) -> u64 {
    (size as u64).div_ceil(align) * align
}

impl GpuBackend {
    /// A headless backend on the first Vulkan adapter.
    pub fn new() -> Result<Self, GpuError> {
        Self::with_context(GpuContext::new_headless()?)
    }

    /// A backend on an existing device (e.g. one shared with a window).
    pub fn with_context(ctx: GpuContext) -> Result<Self, GpuError> {
        let (pipelines, frame_buffer, shadows) = ctx.scoped(|| {
            let pipelines = Pipelines::new(&ctx.device);
            let frame_buffer = ctx.device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("frame uniforms"),
                size: size_of::<shaders::FrameUniforms>() as u64,
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            });
            let shadows = ShadowPass::new(&ctx.device, &pipelines.frame_layout, &frame_buffer);
            (pipelines, frame_buffer, shadows)
        })?;
        let align = ctx.device.limits().min_uniform_buffer_offset_alignment as u64;
        Ok(Self {
            ctx,
            pipelines,
            resources: Resources::default(),
            offscreen: None,
            multisample: None,
            frame_buffer,
            shadows,
            uniforms: None,
            instance_stride: aligned(size_of::<InstanceUniforms>(), align),
            params_stride: aligned(MAX_PARAMS_SIZE, align),
            staging: Staging::default(),
        })
    }

    /// The device in use.
    pub fn context(&self) -> &GpuContext {
        &self.ctx
    }

    /// Renders `scene` into `view`, a `format` colour target of the scene's
    /// camera size (e.g. a window surface's texture), with a depth buffer of
    /// the same size, and submits the work.
    pub fn render_to_view(
        &mut self,
        scene: &Scene,
        view: &wgpu::TextureView,
        format: wgpu::TextureFormat,
    ) -> Result<wgpu::SubmissionIndex, GpuError> {
        let result = self.render_inner(scene, Some(view), format, false);
        if result.is_err() {
            self.forget_gpu_state();
        }
        result
    }

    /// Renders `scene` offscreen with its readback copy, then `read`s the
    /// copy; after an error, forgets the GPU state (see
    /// [`forget_gpu_state`](Self::forget_gpu_state)).
    fn render_and_read<T>(
        &mut self,
        scene: &Scene,
        read: impl FnOnce(&Offscreen, &GpuContext, wgpu::SubmissionIndex) -> Result<T, GpuError>,
    ) -> Result<T, GpuError> {
        let result = self
            .render_inner(scene, None, COLOR_FORMAT, true)
            .and_then(|submission| {
                let offscreen = self.offscreen.as_ref().expect("rendered above");
                read(offscreen, &self.ctx, submission)
            });
        if result.is_err() {
            self.forget_gpu_state();
        }
        result
    }

    /// After an error, drops every cached GPU object (targets, pipelines,
    /// uploads) so that an object left invalid cannot fail later frames;
    /// the next frame recreates what it needs.
    fn forget_gpu_state(&mut self) {
        // A failed frame may not have written what `uploaded` says.
        self.staging.uploaded = Uploaded::default();
        self.offscreen = None;
        self.multisample = None;
        self.uniforms = None;
        self.resources = Resources::default();
        self.pipelines.forget();
        self.shadows.forget();
    }

    fn render_inner(
        &mut self,
        scene: &Scene,
        view: Option<&wgpu::TextureView>,
        format: wgpu::TextureFormat,
        readback: bool,
    ) -> Result<wgpu::SubmissionIndex, GpuError> {
        let frame = scene.frame_uniforms()?;
        let instances = scene.instance_uniforms(frame.world_to_clip)?;
        let (w, h) = (scene.camera.width, scene.camera.height);
        let max = self.ctx.device.limits().max_texture_dimension_2d;
        if w > max || h > max {
            return Err(GpuError::Image(shaders::ImageError::InvalidSize {
                width: w,
                height: h,
                problem: shaders::SizeProblem::SideTooLong {
                    max,
                    limit: "this GPU's max_texture_dimension_2d",
                },
            }));
        }
        let Self {
            ctx,
            pipelines,
            resources,
            offscreen,
            multisample,
            frame_buffer,
            shadows,
            uniforms,
            instance_stride,
            params_stride,
            staging,
        } = self;
        let (instance_stride, params_stride) = (*instance_stride, *params_stride);
        let result = ctx.scoped(|| {
            if offscreen
                .as_ref()
                .is_none_or(|o| (o.width, o.height) != (w, h))
            {
                *offscreen = Some(Offscreen::new(&ctx.device, w, h));
            }
            let offscreen = offscreen.as_ref().expect("created above");
            let view = view.unwrap_or(&offscreen.color_view);
            let samples = scene.samples;
            if samples > 1 {
                multisample
                    .get_or_insert_with(|| Multisample::new(&ctx.device))
                    .prepare(&ctx.device, w, h, format);
            }
            // The scene pass draws into the multisampled targets, resolved
            // into `view` after it, or straight into `view`.
            let (pass_view, pass_depth) = match multisample.as_ref().and_then(|m| m.views()) {
                Some(views) if samples > 1 => views,
                _ => (view, &offscreen.depth_view),
            };

            // Upload what is new, create the pipelines the scene needs, and
            // drop what it no longer uses. Meshes without triangles draw
            // nothing (and wgpu rejects empty buffers), so they are neither
            // uploaded nor drawn.
            resources.begin_frame();
            staging.draws.clear();
            for (i, inst) in scene.instances.iter().enumerate() {
                if inst.mesh.indices().is_empty() {
                    continue;
                }
                let m = &inst.material;
                let program = m.program();
                let key = pipelines.prepare(
                    &ctx.device,
                    program.as_ref(),
                    m.raster_state(),
                    format,
                    samples,
                    Specialization::of(&frame),
                )?;
                resources.mesh(&ctx.device, &inst.mesh);
                let textures = (program.texture_count() > 0).then(|| {
                    let layout = pipelines.texture_layout(program.as_ref());
                    resources
                        .texture_group(&ctx.device, &ctx.queue, layout, &m.textures)
                        .clone()
                });
                staging.draws.push(Draw {
                    instance: i,
                    pipeline: pipelines.get(&key).expect("prepared above").clone(),
                    textures,
                });
            }
            resources.end_uploads();
            shadows.prepare(
                &ctx.device,
                &ctx.queue,
                &pipelines.frame_layout,
                frame_buffer,
                scene,
                &frame,
            )?;

            // Uniforms: one frame block; per instance, its block and its
            // material block in slot `i` of two dynamically offset buffers.
            write_if_changed(
                &ctx.queue,
                frame_buffer,
                bytemuck::bytes_of(&frame),
                &mut staging.uploaded.frame,
            );
            let needed = instances.len().max(1);
            if uniforms.as_ref().is_none_or(|u| u.capacity < needed) {
                let capacity = needed.next_power_of_two();
                // Dynamic offsets are `u32`: every slot must be addressable.
                let largest = instance_stride.max(params_stride) * capacity as u64;
                if largest > u64::from(u32::MAX) {
                    return Err(GpuError::OutOfMemory(format!(
                        "{} instances need {largest} bytes of uniforms in one buffer, \
                         more than a dynamic offset (u32) reaches",
                        instances.len()
                    )));
                }
                // New buffers hold nothing yet.
                staging.uploaded.instances.clear();
                staging.uploaded.materials.clear();
                *uniforms = Some(UniformBuffers::new(
                    &ctx.device,
                    &pipelines.instance_layout,
                    capacity,
                    instance_stride,
                    params_stride,
                ));
            }
            let uniforms = uniforms.as_ref().expect("allocated above");
            staging.instances.clear();
            staging
                .instances
                .resize(instance_stride as usize * instances.len(), 0);
            for (i, u) in instances.iter().enumerate() {
                let at = i * instance_stride as usize;
                staging.instances[at..at + size_of::<InstanceUniforms>()]
                    .copy_from_slice(bytemuck::bytes_of(u));
            }
            // Material blocks of the drawn instances only: `prepare` checked
            // that their programs' blocks fit a slot, and `Scene::validate`
            // that the bytes are the program's size. The others stay zero.
            staging.materials.clear();
            staging
                .materials
                .resize(params_stride as usize * instances.len(), 0);
            for draw in &staging.draws {
                let params = scene.instances[draw.instance].material.params_bytes();
                let at = draw.instance * params_stride as usize;
                staging.materials[at..at + params.len()].copy_from_slice(params);
            }
            if !staging.instances.is_empty() {
                let uploaded = &mut staging.uploaded;
                write_if_changed(
                    &ctx.queue,
                    &uniforms.instances,
                    &staging.instances,
                    &mut uploaded.instances,
                );
                write_if_changed(
                    &ctx.queue,
                    &uniforms.materials,
                    &staging.materials,
                    &mut uploaded.materials,
                );
            }

            let mut encoder = ctx.device.create_command_encoder(&Default::default());
            shadows.encode(&mut encoder, scene, &frame, resources);
            {
                // The clear colour snapped to the linear value of its sRGB8
                // code, so that the driver's conversion lands on the code
                // the CPU backend writes (after the tone curve, as every
                // fragment).
                let clear = shaders::tone::tone_map(&frame, scene.clear_color)
                    .to_srgb8()
                    .to_linear();
                let c = clear.to_array().map(f64::from);
                let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some("scene"),
                    color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                        view: pass_view,
                        depth_slice: None,
                        resolve_target: None,
                        ops: wgpu::Operations {
                            load: wgpu::LoadOp::Clear(wgpu::Color {
                                r: c[0],
                                g: c[1],
                                b: c[2],
                                a: c[3],
                            }),
                            store: wgpu::StoreOp::Store,
                        },
                    })],
                    depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                        view: pass_depth,
                        depth_ops: Some(wgpu::Operations {
                            load: wgpu::LoadOp::Clear(1.0),
                            store: wgpu::StoreOp::Discard,
                        }),
                        stencil_ops: None,
                    }),
                    ..Default::default()
                });
                pass.set_bind_group(0, shadows.frame_group(), &[]);
                for draw in &staging.draws {
                    let i = draw.instance as u64;
                    pass.set_pipeline(&draw.pipeline);
                    pass.set_bind_group(
                        1,
                        &uniforms.group,
                        &[(i * instance_stride) as u32, (i * params_stride) as u32],
                    );
                    if let Some(group) = &draw.textures {
                        pass.set_bind_group(2, group, &[]);
                    }
                    let mesh = resources
                        .uploaded_mesh(scene.instances[draw.instance].mesh.id())
                        .expect("uploaded above");
                    pass.set_vertex_buffer(0, mesh.vertices.slice(..));
                    pass.set_index_buffer(mesh.indices.slice(..), wgpu::IndexFormat::Uint32);
                    pass.draw_indexed(0..mesh.index_count, 0, 0..1);
                }
            }
            if let Some(m) = multisample.as_ref().filter(|_| samples > 1) {
                m.record_resolve(&mut encoder, view);
            }
            if readback {
                offscreen.record_copy(&mut encoder);
            }
            Ok(ctx.queue.submit([encoder.finish()]))
        });
        // Release the frame's handles; the Vec keeps its memory.
        self.staging.draws.clear();
        result?
    }
}

impl UniformBuffers {
    fn new(
        device: &wgpu::Device,
        layout: &wgpu::BindGroupLayout,
        capacity: usize,
        instance_stride: u64,
        params_stride: u64,
    ) -> Self {
        let buffer = |label, stride: u64| {
            device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(label),
                size: stride * capacity as u64,
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            })
        };
        let instances = buffer("instance uniforms", instance_stride);
        let materials = buffer("material uniforms", params_stride);
        let binding = |binding, buffer, size: usize| wgpu::BindGroupEntry {
            binding,
            resource: wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                buffer,
                offset: 0,
                size: wgpu::BufferSize::new(size as u64),
            }),
        };
        let group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("instance and material uniforms"),
            layout,
            entries: &[
                binding(0, &instances, size_of::<InstanceUniforms>()),
                binding(1, &materials, MAX_PARAMS_SIZE),
            ],
        });
        Self {
            instances,
            materials,
            group,
            capacity,
        }
    }
}

impl Backend for GpuBackend {
    type Error = GpuError;

    fn name(&self) -> &'static str {
        "wgpu"
    }

    fn render(&mut self, scene: &Scene) -> Result<Image, GpuError> {
        self.render_and_read(scene, |offscreen, ctx, submission| {
            offscreen.read(ctx, submission)
        })
    }

    fn render_into(&mut self, scene: &Scene, image: &mut Image) -> Result<(), GpuError> {
        self.render_and_read(scene, |offscreen, ctx, submission| {
            offscreen.read_into(ctx, submission, image)
        })
    }
}
