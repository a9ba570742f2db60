//! One render pipeline per (shading model, blend mode), created on first
//! use and cached; bind group layouts shared by all of them.

use std::collections::HashMap;

use shaders::layout::{VertexFormat, VertexLayout};
use shaders::shading::wgsl_source;
use shaders::{
    Blend, CullMode, DepthCompare, FrameUniforms, FrontFace, InstanceUniforms, RasterState,
    Shading, Vertex,
};

/// The colour target format: 8-bit sRGB, shaded in linear light.
pub const COLOR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;
/// The depth format.
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

pub(crate) struct Pipelines {
    pub frame_layout: wgpu::BindGroupLayout,
    pub instance_layout: wgpu::BindGroupLayout,
    pub texture_layout: wgpu::BindGroupLayout,
    plain_layout: wgpu::PipelineLayout,
    textured_layout: wgpu::PipelineLayout,
    modules: HashMap<Shading, wgpu::ShaderModule>,
    pipelines: HashMap<(Shading, RasterState, wgpu::TextureFormat), wgpu::RenderPipeline>,
}

fn uniform_entry(binding: u32, size: usize, dynamic: bool) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Uniform,
            has_dynamic_offset: dynamic,
            min_binding_size: wgpu::BufferSize::new(size as u64),
        },
        count: None,
    }
}

fn vertex_format(f: VertexFormat) -> wgpu::VertexFormat {
    match f {
        VertexFormat::Float32x2 => wgpu::VertexFormat::Float32x2,
        VertexFormat::Float32x3 => wgpu::VertexFormat::Float32x3,
        VertexFormat::Float32x4 => wgpu::VertexFormat::Float32x4,
    }
}

/// A bind group layout of a filterable 2D texture (binding 0) and its
/// sampler (binding 1), for fragment shaders.
pub(crate) fn texture_sampler_layout(device: &wgpu::Device, label: &str) -> wgpu::BindGroupLayout {
    device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some(label),
        entries: &[
            wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Texture {
                    sample_type: wgpu::TextureSampleType::Float { filterable: true },
                    view_dimension: wgpu::TextureViewDimension::D2,
                    multisampled: false,
                },
                count: None,
            },
            wgpu::BindGroupLayoutEntry {
                binding: 1,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                count: None,
            },
        ],
    })
}

/// The bind group of `view` and `sampler` for a [`texture_sampler_layout`].
pub(crate) fn texture_sampler_group(
    device: &wgpu::Device,
    label: &str,
    layout: &wgpu::BindGroupLayout,
    view: &wgpu::TextureView,
    sampler: &wgpu::Sampler,
) -> wgpu::BindGroup {
    device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some(label),
        layout,
        entries: &[
            wgpu::BindGroupEntry {
                binding: 0,
                resource: wgpu::BindingResource::TextureView(view),
            },
            wgpu::BindGroupEntry {
                binding: 1,
                resource: wgpu::BindingResource::Sampler(sampler),
            },
        ],
    })
}

/// The depth comparison of a [`DepthCompare`].
fn compare_function(c: DepthCompare) -> wgpu::CompareFunction {
    use wgpu::CompareFunction as F;
    match c {
        DepthCompare::Never => F::Never,
        DepthCompare::Less => F::Less,
        DepthCompare::LessEqual => F::LessEqual,
        DepthCompare::Equal => F::Equal,
        DepthCompare::GreaterEqual => F::GreaterEqual,
        DepthCompare::Greater => F::Greater,
        DepthCompare::Always => F::Always,
    }
}

/// The GPU blend state equal to the CPU merge in `soft-raster`.
fn blend_state(blend: Blend) -> Option<wgpu::BlendState> {
    use wgpu::{BlendComponent, BlendFactor as F, BlendOperation as Op};
    match blend {
        Blend::Replace => None,
        Blend::AlphaOver => Some(wgpu::BlendState {
            color: BlendComponent {
                src_factor: F::SrcAlpha,
                dst_factor: F::OneMinusSrcAlpha,
                operation: Op::Add,
            },
            alpha: BlendComponent {
                src_factor: F::One,
                dst_factor: F::OneMinusSrcAlpha,
                operation: Op::Add,
            },
        }),
        Blend::Additive => Some(wgpu::BlendState {
            color: BlendComponent {
                src_factor: F::SrcAlpha,
                dst_factor: F::One,
                operation: Op::Add,
            },
            alpha: BlendComponent {
                src_factor: F::One,
                dst_factor: F::One,
                operation: Op::Add,
            },
        }),
    }
}

impl Pipelines {
    pub fn new(device: &wgpu::Device) -> Self {
        let frame_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("frame uniforms"),
            entries: &[uniform_entry(0, size_of::<FrameUniforms>(), false)],
        });
        let instance_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("instance uniforms"),
            entries: &[uniform_entry(0, size_of::<InstanceUniforms>(), true)],
        });
        let texture_layout = texture_sampler_layout(device, "albedo texture");
        let plain_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("untextured"),
            bind_group_layouts: &[Some(&frame_layout), Some(&instance_layout)],
            immediate_size: 0,
        });
        let textured_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("textured"),
            bind_group_layouts: &[
                Some(&frame_layout),
                Some(&instance_layout),
                Some(&texture_layout),
            ],
            immediate_size: 0,
        });
        Self {
            frame_layout,
            instance_layout,
            texture_layout,
            plain_layout,
            textured_layout,
            modules: HashMap::new(),
            pipelines: HashMap::new(),
        }
    }

    /// Drops the cached modules and pipelines (after a device error).
    pub fn forget(&mut self) {
        self.modules.clear();
        self.pipelines.clear();
    }

    /// The pipeline for `shading` with fixed-function `state` into
    /// `format`, created once.
    pub fn get(
        &mut self,
        device: &wgpu::Device,
        shading: Shading,
        state: RasterState,
        format: wgpu::TextureFormat,
    ) -> &wgpu::RenderPipeline {
        let module = self.modules.entry(shading).or_insert_with(|| {
            device.create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some("shading model"),
                source: wgpu::ShaderSource::Wgsl(wgsl_source(shading).into()),
            })
        });
        let layout = if shading == Shading::Textured {
            &self.textured_layout
        } else {
            &self.plain_layout
        };
        self.pipelines
            .entry((shading, state, format))
            .or_insert_with(|| {
                let attributes: Vec<wgpu::VertexAttribute> = Vertex::attributes()
                    .into_iter()
                    .map(|a| wgpu::VertexAttribute {
                        format: vertex_format(a.format),
                        offset: a.offset,
                        shader_location: a.location,
                    })
                    .collect();
                device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                    label: Some("shading pipeline"),
                    layout: Some(layout),
                    vertex: wgpu::VertexState {
                        module,
                        entry_point: Some("vs_main"),
                        compilation_options: Default::default(),
                        buffers: &[Some(wgpu::VertexBufferLayout {
                            array_stride: Vertex::stride(),
                            step_mode: wgpu::VertexStepMode::Vertex,
                            attributes: &attributes,
                        })],
                    },
                    primitive: wgpu::PrimitiveState {
                        topology: wgpu::PrimitiveTopology::TriangleList,
                        front_face: match state.front_face {
                            FrontFace::Ccw => wgpu::FrontFace::Ccw,
                            FrontFace::Cw => wgpu::FrontFace::Cw,
                        },
                        cull_mode: match state.cull {
                            CullMode::None => None,
                            CullMode::Back => Some(wgpu::Face::Back),
                            CullMode::Front => Some(wgpu::Face::Front),
                        },
                        ..Default::default()
                    },
                    depth_stencil: Some(wgpu::DepthStencilState {
                        format: DEPTH_FORMAT,
                        depth_write_enabled: Some(state.depth_write),
                        depth_compare: Some(compare_function(state.depth_compare)),
                        stencil: Default::default(),
                        bias: Default::default(),
                    }),
                    multisample: Default::default(),
                    fragment: Some(wgpu::FragmentState {
                        module,
                        entry_point: Some("fs_main"),
                        compilation_options: Default::default(),
                        targets: &[Some(wgpu::ColorTargetState {
                            format,
                            blend: blend_state(state.blend),
                            write_mask: wgpu::ColorWrites::ALL,
                        })],
                    }),
                    multiview_mask: None,
                    cache: None,
                })
            })
    }
}
