//! 4× multisampled colour and depth targets, and their resolve in linear
//! light.
//!
//! Scenes with [`Scene::samples`](shaders::Scene::samples) = 4 are drawn
//! into a 4-sample colour texture of the target format and a 4-sample
//! depth texture (the driver's standard sample locations: Vulkan's
//! `standardSampleLocations`, which lavapipe has). The resolve is a pass of
//! our own rather than the render pass's `resolve_target`: Vulkan lets a
//! driver average sRGB samples in either encoding, and this pass reads the
//! samples with `textureLoad` (which decodes sRGB to linear), adds them in
//! sample order, scales by 1/4 and writes the target, whose format encodes
//! again: the same operations as the CPU backend's resolve
//! (`soft_raster::msaa`), whatever the driver does.

use std::collections::HashMap;

/// Samples per pixel of a multisampled scene.
pub(crate) const SAMPLES: u32 = 4;

const RESOLVE_WGSL: &str = "
@group(0) @binding(0) var frame_samples: texture_multisampled_2d<f32>;

// One triangle over the whole target.
@vertex
fn vs_main(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let uv = vec2<f32>(f32((i << 1u) & 2u), f32(i & 2u));
    return vec4<f32>(uv * 2.0 - 1.0, 0.0, 1.0);
}

// The samples in linear light, added in sample order, times 1/4.
@fragment
fn fs_main(@builtin(position) p: vec4<f32>) -> @location(0) vec4<f32> {
    let c = vec2<i32>(p.xy);
    var sum = textureLoad(frame_samples, c, 0);
    sum = sum + textureLoad(frame_samples, c, 1);
    sum = sum + textureLoad(frame_samples, c, 2);
    sum = sum + textureLoad(frame_samples, c, 3);
    return sum * 0.25;
}
";

/// The multisampled targets of one size and format, and the bind group
/// the resolve reads them through.
struct Targets {
    width: u32,
    height: u32,
    format: wgpu::TextureFormat,
    color_view: wgpu::TextureView,
    depth_view: wgpu::TextureView,
    group: wgpu::BindGroup,
}

/// The resolve pipelines (one per target format) and the targets, made on
/// first use and kept between frames.
pub(crate) struct Multisample {
    layout: wgpu::BindGroupLayout,
    pipeline_layout: wgpu::PipelineLayout,
    module: wgpu::ShaderModule,
    pipelines: HashMap<wgpu::TextureFormat, wgpu::RenderPipeline>,
    targets: Option<Targets>,
}

impl Multisample {
    pub(crate) fn new(device: &wgpu::Device) -> Self {
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("multisample resolve"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Texture {
                    sample_type: wgpu::TextureSampleType::Float { filterable: false },
                    view_dimension: wgpu::TextureViewDimension::D2,
                    multisampled: true,
                },
                count: None,
            }],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("multisample resolve"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("multisample resolve"),
            source: wgpu::ShaderSource::Wgsl(RESOLVE_WGSL.into()),
        });
        Self {
            layout,
            pipeline_layout,
            module,
            pipelines: HashMap::new(),
            targets: None,
        }
    }

    /// Makes the targets of a `width × height` frame into `format` and the
    /// resolve pipeline for `format`, unless they exist.
    pub(crate) fn prepare(
        &mut self,
        device: &wgpu::Device,
        width: u32,
        height: u32,
        format: wgpu::TextureFormat,
    ) {
        if self
            .targets
            .as_ref()
            .is_none_or(|t| (t.width, t.height, t.format) != (width, height, format))
        {
            let texture = |label, format, usage| {
                device.create_texture(&wgpu::TextureDescriptor {
                    label: Some(label),
                    size: wgpu::Extent3d {
                        width,
                        height,
                        depth_or_array_layers: 1,
                    },
                    mip_level_count: 1,
                    sample_count: SAMPLES,
                    dimension: wgpu::TextureDimension::D2,
                    format,
                    usage,
                    view_formats: &[],
                })
            };
            let color = texture(
                "multisampled colour",
                format,
                wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,
            );
            let depth = texture(
                "multisampled depth",
                crate::pipelines::DEPTH_FORMAT,
                wgpu::TextureUsages::RENDER_ATTACHMENT,
            );
            let color_view = color.create_view(&Default::default());
            let group = device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("multisample resolve"),
                layout: &self.layout,
                entries: &[wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::TextureView(&color_view),
                }],
            });
            self.targets = Some(Targets {
                width,
                height,
                format,
                depth_view: depth.create_view(&Default::default()),
                color_view,
                group,
            });
        }
        let (module, layout) = (&self.module, &self.pipeline_layout);
        self.pipelines.entry(format).or_insert_with(|| {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some("multisample resolve"),
                layout: Some(layout),
                vertex: wgpu::VertexState {
                    module,
                    entry_point: Some("vs_main"),
                    compilation_options: Default::default(),
                    buffers: &[],
                },
                primitive: Default::default(),
                depth_stencil: None,
                multisample: Default::default(),
                fragment: Some(wgpu::FragmentState {
                    module,
                    entry_point: Some("fs_main"),
                    compilation_options: Default::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format,
                        blend: None,
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            })
        });
    }

    /// The multisampled colour and depth views made by
    /// [`prepare`](Self::prepare).
    pub(crate) fn views(&self) -> Option<(&wgpu::TextureView, &wgpu::TextureView)> {
        self.targets
            .as_ref()
            .map(|t| (&t.color_view, &t.depth_view))
    }

    /// Records the resolve of the multisampled colour into `view` (a target
    /// of the prepared size and format).
    pub(crate) fn record_resolve(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        view: &wgpu::TextureView,
    ) {
        let Some(targets) = &self.targets else {
            return;
        };
        let Some(pipeline) = self.pipelines.get(&targets.format) else {
            return;
        };
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("multisample resolve"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT),
                    store: wgpu::StoreOp::Store,
                },
            })],
            ..Default::default()
        });
        pass.set_pipeline(pipeline);
        pass.set_bind_group(0, &targets.group, &[]);
        pass.draw(0..3, 0..1);
    }
}
