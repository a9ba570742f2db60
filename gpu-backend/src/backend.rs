//! [`shaders::Backend`] on wgpu.

use std::collections::HashSet;

use shaders::{Backend, Image, InstanceUniforms, Scene, Shading};

use crate::context::GpuContext;
use crate::error::GpuError;
use crate::offscreen::Offscreen;
use crate::pipelines::{COLOR_FORMAT, Pipelines};
use crate::resources::Resources;

/// The GPU backend: a device, cached pipelines, meshes and textures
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
    frame_buffer: wgpu::Buffer,
    frame_group: wgpu::BindGroup,
    instance_buffer: Option<(wgpu::Buffer, wgpu::BindGroup, usize)>,
    instance_stride: u64,
}

impl GpuBackend {
    /// A headless backend on the first Vulkan adapter.
    pub fn new() -> Result<Self, GpuError> {
        Self::with_context(GpuContext::new_headless()?)
    }

    /// A backend on an existing device (e.g. one shared with a window).
    pub fn with_context(ctx: GpuContext) -> Result<Self, GpuError> {
        let (pipelines, frame_buffer, frame_group) = ctx.scoped(|| {
            let pipelines = Pipelines::new(&ctx.device);
            let frame_buffer = ctx.device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("frame uniforms"),
                size: size_of::<shaders::FrameUniforms>() as u64,
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            });
            let frame_group = ctx.device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("frame uniforms"),
                layout: &pipelines.frame_layout,
                entries: &[wgpu::BindGroupEntry {
                    binding: 0,
                    resource: frame_buffer.as_entire_binding(),
                }],
            });
            (pipelines, frame_buffer, frame_group)
        })?;
        let align = ctx.device.limits().min_uniform_buffer_offset_alignment as u64;
        let instance_stride = (size_of::<InstanceUniforms>() as u64).div_ceil(align) * align;
        Ok(Self {
            ctx,
            pipelines,
            resources: Resources::default(),
            offscreen: None,
            frame_buffer,
            frame_group,
            instance_buffer: None,
            instance_stride,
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

    /// After an error, drops every cached GPU object (targets, pipelines,
    /// uploads) so that an object left invalid cannot fail later frames;
    /// the next frame recreates what it needs.
    fn forget_gpu_state(&mut self) {
        self.offscreen = None;
        self.instance_buffer = None;
        self.resources = Resources::default();
        self.pipelines.forget();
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
            frame_buffer,
            frame_group,
            instance_buffer,
            instance_stride,
        } = self;
        let stride = *instance_stride;
        ctx.scoped(|| {
            if offscreen
                .as_ref()
                .is_none_or(|o| (o.width, o.height) != (w, h))
            {
                *offscreen = Some(Offscreen::new(&ctx.device, w, h));
            }
            let offscreen = offscreen.as_ref().expect("created above");
            let view = view.unwrap_or(&offscreen.color_view);

            // Upload what is new; drop what the scene no longer uses.
            let mesh_ids: HashSet<_> = scene.instances.iter().map(|i| i.mesh.id()).collect();
            let texture_ids: HashSet<_> = scene
                .instances
                .iter()
                .filter_map(|i| i.material.texture.as_ref().map(|t| t.id()))
                .collect();
            resources.retain(&mesh_ids, &texture_ids);
            // Meshes without triangles draw nothing (and wgpu rejects empty
            // buffers), so they are neither uploaded nor drawn.
            let drawn = |inst: &&shaders::Instance| !inst.mesh.indices().is_empty();
            for inst in scene.instances.iter().filter(drawn) {
                resources.mesh(&ctx.device, &inst.mesh);
                if let (Shading::Textured, Some(tex)) =
                    (inst.material.shading, &inst.material.texture)
                {
                    resources.texture(&ctx.device, &ctx.queue, &pipelines.texture_layout, tex);
                }
                pipelines.get(
                    &ctx.device,
                    inst.material.shading,
                    inst.material.raster_state(),
                    format,
                );
            }

            // Uniforms: one frame block, one dynamically offset block per instance.
            ctx.queue
                .write_buffer(frame_buffer, 0, bytemuck::bytes_of(&frame));
            let needed = instances.len().max(1);
            if instance_buffer
                .as_ref()
                .is_none_or(|(_, _, cap)| *cap < needed)
            {
                let capacity = needed.next_power_of_two();
                let buffer = ctx.device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some("instance uniforms"),
                    size: stride * capacity as u64,
                    usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                    mapped_at_creation: false,
                });
                let group = ctx.device.create_bind_group(&wgpu::BindGroupDescriptor {
                    label: Some("instance uniforms"),
                    layout: &pipelines.instance_layout,
                    entries: &[wgpu::BindGroupEntry {
                        binding: 0,
                        resource: wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                            buffer: &buffer,
                            offset: 0,
                            size: wgpu::BufferSize::new(size_of::<InstanceUniforms>() as u64),
                        }),
                    }],
                });
                *instance_buffer = Some((buffer, group, capacity));
            }
            let (instance_buffer, instance_group, _) =
                instance_buffer.as_ref().expect("allocated above");
            let mut staging = vec![0u8; stride as usize * instances.len()];
            for (i, u) in instances.iter().enumerate() {
                let at = i * stride as usize;
                staging[at..at + size_of::<InstanceUniforms>()]
                    .copy_from_slice(bytemuck::bytes_of(u));
            }
            if !staging.is_empty() {
                ctx.queue.write_buffer(instance_buffer, 0, &staging);
            }

            let mut encoder = ctx.device.create_command_encoder(&Default::default());
            {
                // The clear colour snapped to the linear value of its sRGB8
                // code, so that the driver's conversion lands on the code
                // the CPU backend writes.
                let clear = scene.clear_color.to_srgb8().to_linear();
                let c = clear.to_array().map(f64::from);
                let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some("scene"),
                    color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                        view,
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
                        view: &offscreen.depth_view,
                        depth_ops: Some(wgpu::Operations {
                            load: wgpu::LoadOp::Clear(1.0),
                            store: wgpu::StoreOp::Discard,
                        }),
                        stencil_ops: None,
                    }),
                    ..Default::default()
                });
                pass.set_bind_group(0, &*frame_group, &[]);
                for (i, inst) in scene.instances.iter().enumerate() {
                    if !drawn(&inst) {
                        continue;
                    }
                    let m = &inst.material;
                    pass.set_pipeline(pipelines.get(
                        &ctx.device,
                        m.shading,
                        m.raster_state(),
                        format,
                    ));
                    pass.set_bind_group(1, instance_group, &[(i as u64 * stride) as u32]);
                    if let (Shading::Textured, Some(tex)) = (m.shading, &m.texture) {
                        pass.set_bind_group(2, &resources.textures[&tex.id()].bind_group, &[]);
                    }
                    let mesh = &resources.meshes[&inst.mesh.id()];
                    pass.set_vertex_buffer(0, mesh.vertices.slice(..));
                    pass.set_index_buffer(mesh.indices.slice(..), wgpu::IndexFormat::Uint32);
                    pass.draw_indexed(0..mesh.index_count, 0, 0..1);
                }
            }
            if readback {
                offscreen.record_copy(&mut encoder);
            }
            ctx.queue.submit([encoder.finish()])
        })
    }
}

impl Backend for GpuBackend {
    type Error = GpuError;

    fn name(&self) -> &'static str {
        "wgpu"
    }

    fn render(&mut self, scene: &Scene) -> Result<Image, GpuError> {
        let result = self
            .render_inner(scene, None, COLOR_FORMAT, true)
            .and_then(|submission| {
                self.offscreen
                    .as_ref()
                    .expect("rendered above")
                    .read(&self.ctx, submission)
            });
        if result.is_err() {
            self.forget_gpu_state();
        }
        result
    }
}
