//! The depth pass from each shadow-casting light on the GPU: a depth-only
//! pipeline (the vertex stage of `shaders::shadow::depth`, no fragment
//! stage, both faces, depth `Less`) rendering every opaque instance into
//! one layer of a `Depth32Float` array texture, which the lit shaders then
//! read through a comparison sampler (linear filtering: 2×2 PCF,
//! clamp-to-edge, `LessEqual`), the same lookup as the CPU's
//! `ShadowMaps::compare`. The frame bind group (uniforms, the array, the
//! sampler) lives here because it changes with the array.

use shaders::layout::VertexLayout;
use shaders::shadow::depth::DepthInstance;
use shaders::shadow::{casts_shadow, model_to_light_clip};
use shaders::{FrameUniforms, Scene, Vertex};

use crate::error::GpuError;
use crate::pipelines::DEPTH_FORMAT;
use crate::resources::Resources;

/// The shadow maps' texture, its views and the frame group that binds it.
struct Maps {
    size: u32,
    layers: u32,
    layer_views: Vec<wgpu::TextureView>,
    frame_group: wgpu::BindGroup,
}

/// Per-(map, instance) uniform slots at dynamic offsets.
struct Slots {
    buffer: wgpu::Buffer,
    group: wgpu::BindGroup,
    capacity: usize,
}

pub(crate) struct ShadowPass {
    sampler: wgpu::Sampler,
    instance_layout: wgpu::BindGroupLayout,
    pipeline: wgpu::RenderPipeline,
    stride: u64,
    maps: Maps,
    slots: Option<Slots>,
    staging: Vec<u8>,
}

/// The layout entries of the frame group's shadow bindings (1: the depth
/// array, 2: the comparison sampler), as `assemble_wgsl` declares them.
pub(crate) fn frame_layout_entries() -> [wgpu::BindGroupLayoutEntry; 2] {
    [
        wgpu::BindGroupLayoutEntry {
            binding: 1,
            visibility: wgpu::ShaderStages::FRAGMENT,
            ty: wgpu::BindingType::Texture {
                sample_type: wgpu::TextureSampleType::Depth,
                view_dimension: wgpu::TextureViewDimension::D2Array,
                multisampled: false,
            },
            count: None,
        },
        wgpu::BindGroupLayoutEntry {
            binding: 2,
            visibility: wgpu::ShaderStages::FRAGMENT,
            ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Comparison),
            count: None,
        },
    ]
}

impl Maps {
    fn new(
        device: &wgpu::Device,
        frame_layout: &wgpu::BindGroupLayout,
        frame_buffer: &wgpu::Buffer,
        sampler: &wgpu::Sampler,
        size: u32,
        layers: u32,
    ) -> Self {
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("shadow maps"),
            size: wgpu::Extent3d {
                width: size,
                height: size,
                depth_or_array_layers: layers,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: DEPTH_FORMAT,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,
            view_formats: &[],
        });
        let array_view = texture.create_view(&wgpu::TextureViewDescriptor {
            label: Some("shadow maps"),
            dimension: Some(wgpu::TextureViewDimension::D2Array),
            ..Default::default()
        });
        let layer_views = (0..layers)
            .map(|k| {
                texture.create_view(&wgpu::TextureViewDescriptor {
                    label: Some("shadow map layer"),
                    dimension: Some(wgpu::TextureViewDimension::D2),
                    base_array_layer: k,
                    array_layer_count: Some(1),
                    ..Default::default()
                })
            })
            .collect();
        let frame_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("frame uniforms and shadow maps"),
            layout: frame_layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: frame_buffer.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::TextureView(&array_view),
                },
                wgpu::BindGroupEntry {
                    binding: 2,
                    resource: wgpu::BindingResource::Sampler(sampler),
                },
            ],
        });
        Self {
            size,
            layers,
            layer_views,
            frame_group,
        }
    }
}

impl ShadowPass {
    /// The depth pipeline, the sampler, and a 1×1 placeholder map (bound
    /// while the scene casts no shadows; no light refers to it).
    pub fn new(
        device: &wgpu::Device,
        frame_layout: &wgpu::BindGroupLayout,
        frame_buffer: &wgpu::Buffer,
    ) -> Self {
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("shadow comparison"),
            address_mode_u: wgpu::AddressMode::ClampToEdge,
            address_mode_v: wgpu::AddressMode::ClampToEdge,
            address_mode_w: wgpu::AddressMode::ClampToEdge,
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            mipmap_filter: wgpu::MipmapFilterMode::Nearest,
            compare: Some(wgpu::CompareFunction::LessEqual),
            ..Default::default()
        });
        let instance_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("shadow depth instance"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: true,
                    min_binding_size: wgpu::BufferSize::new(size_of::<DepthInstance>() as u64),
                },
                count: None,
            }],
        });
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("shadow depth pass"),
            source: wgpu::ShaderSource::Wgsl(shaders::shadow::depth::wgsl().into()),
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("shadow depth pass"),
            bind_group_layouts: &[Some(&instance_layout)],
            immediate_size: 0,
        });
        let attributes: Vec<wgpu::VertexAttribute> = Vertex::attributes()
            .into_iter()
            .map(|a| wgpu::VertexAttribute {
                format: crate::pipelines::vertex_format(a.format),
                offset: a.offset,
                shader_location: a.location,
            })
            .collect();
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("shadow depth pass"),
            layout: Some(&layout),
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some("vs_depth"),
                compilation_options: Default::default(),
                buffers: &[Some(wgpu::VertexBufferLayout {
                    array_stride: Vertex::stride(),
                    step_mode: wgpu::VertexStepMode::Vertex,
                    attributes: &attributes,
                })],
            },
            primitive: wgpu::PrimitiveState {
                topology: wgpu::PrimitiveTopology::TriangleList,
                cull_mode: None,
                ..Default::default()
            },
            depth_stencil: Some(wgpu::DepthStencilState {
                format: DEPTH_FORMAT,
                depth_write_enabled: Some(true),
                depth_compare: Some(wgpu::CompareFunction::Less),
                stencil: Default::default(),
                bias: Default::default(),
            }),
            multisample: Default::default(),
            fragment: None,
            multiview_mask: None,
            cache: None,
        });
        let align = device.limits().min_uniform_buffer_offset_alignment as u64;
        let stride = (size_of::<DepthInstance>() as u64).div_ceil(align) * align;
        let maps = Maps::new(device, frame_layout, frame_buffer, &sampler, 1, 1);
        Self {
            sampler,
            instance_layout,
            pipeline,
            stride,
            maps,
            slots: None,
            staging: Vec::new(),
        }
    }

    /// After a device error: the maps and uniform slots are recreated by
    /// the next [`prepare`](Self::prepare), so that an object left invalid
    /// cannot fail later frames.
    pub fn forget(&mut self) {
        self.maps.size = 0;
        self.slots = None;
    }

    /// The frame bind group (uniforms and shadow maps) for the main pass.
    pub fn frame_group(&self) -> &wgpu::BindGroup {
        &self.maps.frame_group
    }

    /// Makes room for the frame's maps and uploads the per-instance
    /// matrices; [`encode`](Self::encode) then records the depth passes.
    /// Call after the scene's meshes are uploaded.
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        frame_layout: &wgpu::BindGroupLayout,
        frame_buffer: &wgpu::Buffer,
        scene: &Scene,
        frame: &FrameUniforms,
    ) -> Result<(), GpuError> {
        let count = frame.shadow_count as usize;
        let (size, layers) = if count == 0 {
            (1, 1)
        } else {
            (scene.shadows.map_size, count as u32)
        };
        let max = device.limits().max_texture_dimension_2d;
        if size > max {
            return Err(GpuError::OutOfMemory(format!(
                "shadow maps of {size}² texels exceed this GPU's max_texture_dimension_2d ({max})"
            )));
        }
        if (self.maps.size, self.maps.layers) != (size, layers) {
            self.maps = Maps::new(
                device,
                frame_layout,
                frame_buffer,
                &self.sampler,
                size,
                layers,
            );
        }
        if count == 0 {
            return Ok(());
        }
        let casters = scene.instances.iter().filter(|i| casts_shadow(i)).count();
        let needed = (count * casters).max(1);
        if self.slots.as_ref().is_none_or(|s| s.capacity < needed) {
            let capacity = needed.next_power_of_two();
            let bytes = self.stride * capacity as u64;
            if bytes > u64::from(u32::MAX) {
                return Err(GpuError::OutOfMemory(format!(
                    "{needed} shadow draws need {bytes} bytes of uniforms, more than a dynamic offset reaches"
                )));
            }
            let buffer = device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("shadow depth instances"),
                size: bytes,
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            });
            let group = device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("shadow depth instances"),
                layout: &self.instance_layout,
                entries: &[wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                        buffer: &buffer,
                        offset: 0,
                        size: wgpu::BufferSize::new(size_of::<DepthInstance>() as u64),
                    }),
                }],
            });
            self.slots = Some(Slots {
                buffer,
                group,
                capacity,
            });
        }
        let stride = self.stride as usize;
        self.staging.clear();
        self.staging.resize(stride * count * casters, 0);
        let mut slot = 0;
        for shadow in &frame.shadows[..count] {
            for instance in scene.instances.iter().filter(|i| casts_shadow(i)) {
                let block = DepthInstance {
                    model_to_light_clip: model_to_light_clip(instance, shadow),
                };
                self.staging[slot * stride..slot * stride + size_of::<DepthInstance>()]
                    .copy_from_slice(bytemuck::bytes_of(&block));
                slot += 1;
            }
        }
        let slots = self.slots.as_ref().expect("allocated above");
        queue.write_buffer(&slots.buffer, 0, &self.staging);
        Ok(())
    }

    /// Records one depth pass per map, in the order [`prepare`](Self::prepare)
    /// uploaded their matrices.
    pub fn encode(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        scene: &Scene,
        frame: &FrameUniforms,
        resources: &Resources,
    ) {
        let count = frame.shadow_count as usize;
        let Some(slots) = self.slots.as_ref().filter(|_| count > 0) else {
            return;
        };
        let mut slot = 0u64;
        for view in &self.maps.layer_views[..count] {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("shadow depth pass"),
                color_attachments: &[],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view,
                    depth_ops: Some(wgpu::Operations {
                        load: wgpu::LoadOp::Clear(1.0),
                        store: wgpu::StoreOp::Store,
                    }),
                    stencil_ops: None,
                }),
                ..Default::default()
            });
            pass.set_pipeline(&self.pipeline);
            for instance in scene.instances.iter().filter(|i| casts_shadow(i)) {
                pass.set_bind_group(0, &slots.group, &[(slot * self.stride) as u32]);
                slot += 1;
                let Some(mesh) = resources.uploaded_mesh(instance.mesh.id()) else {
                    continue;
                };
                pass.set_vertex_buffer(0, mesh.vertices.slice(..));
                pass.set_index_buffer(mesh.indices.slice(..), wgpu::IndexFormat::Uint32);
                pass.draw_indexed(0..mesh.index_count, 0, 0..1);
            }
        }
    }
}
