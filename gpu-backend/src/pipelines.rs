//! One shader module per [`DynProgram`], one pipeline layout per texture
//! count and one render pipeline per (program, fixed-function state,
//! target format), created on first use and cached.

use std::any::TypeId;
use std::collections::HashMap;
use std::collections::hash_map::Entry;

use shaders::layout::{VertexFormat, VertexLayout};
use shaders::program::{MAX_PARAMS_SIZE, MAX_TEXTURES};
use shaders::{
    Blend, CullMode, DepthCompare, DynProgram, FrameUniforms, FrontFace, InstanceUniforms,
    RasterState, Vertex,
};

use crate::error::GpuError;

/// The colour target format: 8-bit sRGB, shaded in linear light.
pub const COLOR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;
/// The depth format.
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

pub(crate) struct Pipelines {
    pub frame_layout: wgpu::BindGroupLayout,
    pub instance_layout: wgpu::BindGroupLayout,
    /// `texture_layouts[n - 1]`: the group 2 layout of programs with `n`
    /// textures.
    texture_layouts: Vec<wgpu::BindGroupLayout>,
    /// `pipeline_layouts[n]`: the layout of every program with `n` textures.
    pipeline_layouts: Vec<wgpu::PipelineLayout>,
    /// The group 2 and pipeline layouts of programs with cube maps, by
    /// texture count and cube-slot mask, made when first needed.
    cube_layouts: HashMap<(usize, u32), (wgpu::BindGroupLayout, wgpu::PipelineLayout)>,
    /// Each program's module, and which of the specialization constants
    /// it declares (bit `k`: [`SPEC_CONSTANTS`]`[k]`; every `shader!`
    /// program declares them all, a hand-written
    /// [`Program::wgsl`](shaders::Program::wgsl) may not).
    modules: HashMap<TypeId, (wgpu::ShaderModule, u32)>,
    pipelines: HashMap<PipelineKey, wgpu::RenderPipeline>,
}

/// What a pipeline is created for: the program, its fixed-function state,
/// the colour target format, the samples per pixel and the scene counts it
/// is specialized on.
pub(crate) type PipelineKey = (
    TypeId,
    RasterState,
    wgpu::TextureFormat,
    u32,
    Specialization,
);

/// The scene values a pipeline is compiled for, as pipeline-overridable
/// constants (`SPEC_LIGHT_COUNT`, `SPEC_SHADOW_COUNT`, `SPEC_LIGHT_KINDS`,
/// `SPEC_TONE_MAPPING`, with `SPEC_EXACT` saying that they are the frame's
/// own values): the shaders take their light loop's length, shadow
/// lookups, light kinds and tone curve from them
/// ([`shader_ops::scene_light_count`](shaders::shader_ops::scene_light_count)
/// and its siblings), so the driver compiles an unrolled loop of the
/// scene's length, no shadow lookup without shadows, no code for absent
/// light kinds and the one tone curve in use. lavapipe runs every branch
/// of a fragment shader under lane masks, so each of these otherwise costs
/// every fragment. Measured on lavapipe (peers bench, sphere 2k, 640×480):
/// the general Lambert took 3.6× the time of the same shading without the
/// light loop and shadow lookup.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) struct Specialization {
    /// Lights in the frame (at most `MAX_LIGHTS`).
    pub light_count: u32,
    /// Shadow maps in the frame (at most `MAX_SHADOW_MAPS`).
    pub shadow_count: u32,
    /// The light kinds in use, as `FrameUniforms::light_kinds`.
    pub light_kinds: u32,
    /// The tone curve, as `FrameUniforms::tone_mapping`.
    pub tone_mapping: u32,
}

/// The specialization constants, in the order of
/// [`Specialization::constants`].
const SPEC_CONSTANTS: [&str; 5] = [
    "SPEC_LIGHT_COUNT",
    "SPEC_SHADOW_COUNT",
    "SPEC_LIGHT_KINDS",
    "SPEC_TONE_MAPPING",
    "SPEC_EXACT",
];

impl Specialization {
    /// The values of `frame`, clamped as the shaders clamp them.
    pub fn of(frame: &FrameUniforms) -> Self {
        Self {
            light_count: shaders::shader_ops::scene_light_count(frame),
            shadow_count: shaders::shader_ops::scene_shadow_count(frame),
            light_kinds: frame.light_kinds,
            tone_mapping: shaders::shader_ops::scene_tone_mapping(frame),
        }
    }

    /// The constants' values (`SPEC_EXACT` true: they are the frame's).
    fn constants(self) -> [(&'static str, f64); 5] {
        let values = [
            f64::from(self.light_count),
            f64::from(self.shadow_count),
            f64::from(self.light_kinds),
            f64::from(self.tone_mapping),
            1.0,
        ];
        std::array::from_fn(|k| (SPEC_CONSTANTS[k], values[k]))
    }
}

/// Bit `k` set: `wgsl` declares the override [`SPEC_CONSTANTS`]`[k]`.
fn declared_constants(wgsl: &str) -> u32 {
    SPEC_CONSTANTS
        .iter()
        .zip(0..)
        .filter(|(c, _)| wgsl.contains(&format!("override {c}:")))
        .fold(0, |mask, (_, k)| mask | 1 << k)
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

pub(crate) fn vertex_format(f: VertexFormat) -> wgpu::VertexFormat {
    match f {
        VertexFormat::Float32x2 => wgpu::VertexFormat::Float32x2,
        VertexFormat::Float32x3 => wgpu::VertexFormat::Float32x3,
        VertexFormat::Float32x4 => wgpu::VertexFormat::Float32x4,
    }
}

/// A bind group layout of `count` filterable 2D textures and their
/// samplers for fragment shaders: texture `i` at binding `2i`, its sampler
/// at `2i + 1` (the binding model of [`shaders::program::assemble_wgsl`]).
pub(crate) fn texture_sampler_layout(
    device: &wgpu::Device,
    label: &str,
    count: usize,
) -> wgpu::BindGroupLayout {
    texture_sampler_layout_with_cubes(device, label, count, 0)
}

/// [`texture_sampler_layout`] with the textures whose bit is set in
/// `cubes` seen as cube maps (`texture_cube<f32>`).
pub(crate) fn texture_sampler_layout_with_cubes(
    device: &wgpu::Device,
    label: &str,
    count: usize,
    cubes: u32,
) -> wgpu::BindGroupLayout {
    let entries: Vec<wgpu::BindGroupLayoutEntry> = (0..count as u32)
        .flat_map(|i| {
            let view_dimension = if cubes >> i & 1 != 0 {
                wgpu::TextureViewDimension::Cube
            } else {
                wgpu::TextureViewDimension::D2
            };
            [
                wgpu::BindGroupLayoutEntry {
                    binding: 2 * i,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: true },
                        view_dimension,
                        multisampled: false,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 2 * i + 1,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                    count: None,
                },
            ]
        })
        .collect();
    device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some(label),
        entries: &entries,
    })
}

/// The bind group of `textures` (view and sampler each) for a
/// [`texture_sampler_layout`] of as many textures.
pub(crate) fn texture_sampler_group(
    device: &wgpu::Device,
    label: &str,
    layout: &wgpu::BindGroupLayout,
    textures: &[(&wgpu::TextureView, &wgpu::Sampler)],
) -> wgpu::BindGroup {
    let entries: Vec<wgpu::BindGroupEntry> = textures
        .iter()
        .zip(0u32..)
        .flat_map(|((view, sampler), i)| {
            [
                wgpu::BindGroupEntry {
                    binding: 2 * i,
                    resource: wgpu::BindingResource::TextureView(view),
                },
                wgpu::BindGroupEntry {
                    binding: 2 * i + 1,
                    resource: wgpu::BindingResource::Sampler(sampler),
                },
            ]
        })
        .collect();
    device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some(label),
        layout,
        entries: &entries,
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
            entries: &{
                let [maps, sampler] = crate::shadow_pass::frame_layout_entries();
                [
                    uniform_entry(0, size_of::<FrameUniforms>(), false),
                    maps,
                    sampler,
                ]
            },
        });
        // The material block is bound for every program, also those that
        // declare none, so that one layout serves them all.
        let instance_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("instance and material uniforms"),
            entries: &[
                uniform_entry(0, size_of::<InstanceUniforms>(), true),
                uniform_entry(1, MAX_PARAMS_SIZE, true),
            ],
        });
        let texture_layouts: Vec<_> = (1..=MAX_TEXTURES)
            .map(|n| texture_sampler_layout(device, "material textures", n))
            .collect();
        let pipeline_layouts = (0..=MAX_TEXTURES)
            .map(|n| {
                let mut groups = vec![Some(&frame_layout), Some(&instance_layout)];
                if n > 0 {
                    groups.push(Some(&texture_layouts[n - 1]));
                }
                device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                    label: Some("program"),
                    bind_group_layouts: &groups,
                    immediate_size: 0,
                })
            })
            .collect();
        Self {
            frame_layout,
            instance_layout,
            texture_layouts,
            pipeline_layouts,
            cube_layouts: HashMap::new(),
            modules: HashMap::new(),
            pipelines: HashMap::new(),
        }
    }

    /// Drops the cached modules and pipelines (after a device error).
    pub fn forget(&mut self) {
        self.modules.clear();
        self.pipelines.clear();
    }

    /// The group 2 layout of `program` (1 to [`MAX_TEXTURES`] textures,
    /// checked by [`check_program`]; with cube maps, made by
    /// [`prepare`](Self::prepare)).
    pub fn texture_layout(&self, program: &dyn DynProgram) -> &wgpu::BindGroupLayout {
        let (count, cubes) = (program.texture_count(), cube_mask(program));
        match self.cube_layouts.get(&(count, cubes)) {
            Some((group, _)) => group,
            None => &self.texture_layouts[count - 1],
        }
    }

    /// The cached pipeline of `key`, made by [`prepare`](Self::prepare).
    pub fn get(&self, key: &PipelineKey) -> Option<&wgpu::RenderPipeline> {
        self.pipelines.get(key)
    }

    /// Creates, once, the shader module of `program` and its pipeline with
    /// fixed-function `state` into `format` with `samples` per pixel. A program over the binding
    /// limits, WGSL that does not compile or a module that does not fit the
    /// binding model is a [`GpuError::Shader`] naming the program.
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        program: &dyn DynProgram,
        state: RasterState,
        format: wgpu::TextureFormat,
        samples: u32,
        spec: Specialization,
    ) -> Result<PipelineKey, GpuError> {
        let key = (program.program_id(), state, format, samples, spec);
        if self.pipelines.contains_key(&key) {
            return Ok(key);
        }
        check_program(program)?;
        let shader_error = |what: &str, e: wgpu::Error| GpuError::Shader {
            program: program.name(),
            message: format!("{what}: {e}"),
        };
        let (module, declared) = match self.modules.entry(key.0) {
            Entry::Occupied(e) => e.into_mut(),
            Entry::Vacant(slot) => {
                let wgsl = program.wgsl();
                let declared = declared_constants(&wgsl);
                let (module, error) = caught(device, || {
                    device.create_shader_module(wgpu::ShaderModuleDescriptor {
                        label: Some(program.name()),
                        source: wgpu::ShaderSource::Wgsl(wgsl.into()),
                    })
                });
                if let Some(e) = error {
                    return Err(shader_error("its WGSL module is invalid", e));
                }
                slot.insert((module, declared))
            }
        };
        // A module that declares only some of the constants gets those but
        // never `SPEC_EXACT` alone: it then reads the frame's values.
        let all = (1 << SPEC_CONSTANTS.len()) - 1;
        let constants: Vec<(&str, f64)> = spec
            .constants()
            .into_iter()
            .zip(0..)
            .filter(|&((name, _), k)| {
                *declared >> k & 1 != 0 && (name != "SPEC_EXACT" || *declared == all)
            })
            .map(|(c, _)| c)
            .collect();
        let constants = constants.as_slice();
        let (count, cubes) = (program.texture_count(), cube_mask(program));
        if cubes != 0 && !self.cube_layouts.contains_key(&(count, cubes)) {
            let group =
                texture_sampler_layout_with_cubes(device, "material textures", count, cubes);
            let groups = [
                Some(&self.frame_layout),
                Some(&self.instance_layout),
                Some(&group),
            ];
            let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: Some("program with cube maps"),
                bind_group_layouts: &groups,
                immediate_size: 0,
            });
            self.cube_layouts.insert((count, cubes), (group, layout));
        }
        let layout = match self.cube_layouts.get(&(count, cubes)) {
            Some((_, layout)) => layout,
            None => &self.pipeline_layouts[count],
        };
        let (pipeline, error) = caught(device, || {
            create_pipeline(
                device,
                program.name(),
                (module, constants),
                layout,
                state,
                (format, samples),
            )
        });
        if let Some(e) = error {
            return Err(shader_error(
                "its pipeline cannot be created (does the WGSL fit the binding model?)",
                e,
            ));
        }
        self.pipelines.insert(key, pipeline);
        Ok(key)
    }
}

/// Bit `i` set: texture slot `i` of `program` is a cube map.
fn cube_mask(program: &dyn DynProgram) -> u32 {
    (0..program.texture_count().min(32))
        .filter(|&i| {
            shaders::cubemap::slot_kind(program.texture_kinds(), i)
                == shaders::cubemap::TextureKind::Cube
        })
        .fold(0, |mask, i| mask | 1 << i)
}

/// Refuses a program over the limits of the binding model.
pub(crate) fn check_program(program: &dyn DynProgram) -> Result<(), GpuError> {
    let message = if program.texture_count() > MAX_TEXTURES {
        format!(
            "binds {} textures, more than the {MAX_TEXTURES} the GPU backend supports",
            program.texture_count()
        )
    } else if program.params_size() > MAX_PARAMS_SIZE {
        format!(
            "has a {}-byte uniform block, more than MAX_PARAMS_SIZE ({MAX_PARAMS_SIZE} bytes)",
            program.params_size()
        )
    } else {
        return Ok(());
    };
    Err(GpuError::Shader {
        program: program.name(),
        message,
    })
}

/// Runs `f` inside a validation error scope of its own, so that its error
/// is told apart from the frame's.
fn caught<T>(device: &wgpu::Device, f: impl FnOnce() -> T) -> (T, Option<wgpu::Error>) {
    let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
    let value = f();
    (value, pollster::block_on(scope.pop()))
}

/// The render pipeline of `module` (entry points `vs_main` and `fs_main`)
/// with fixed-function `state`.
fn create_pipeline(
    device: &wgpu::Device,
    label: &str,
    (module, constants): (&wgpu::ShaderModule, &[(&str, f64)]),
    layout: &wgpu::PipelineLayout,
    state: RasterState,
    (format, samples): (wgpu::TextureFormat, u32),
) -> wgpu::RenderPipeline {
    let attributes: Vec<wgpu::VertexAttribute> = Vertex::attributes()
        .into_iter()
        .map(|a| wgpu::VertexAttribute {
            format: vertex_format(a.format),
            offset: a.offset,
            shader_location: a.location,
        })
        .collect();
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(label),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module,
            entry_point: Some("vs_main"),
            compilation_options: wgpu::PipelineCompilationOptions {
                constants,
                ..Default::default()
            },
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
        multisample: wgpu::MultisampleState {
            count: samples,
            ..Default::default()
        },
        fragment: Some(wgpu::FragmentState {
            module,
            entry_point: Some("fs_main"),
            compilation_options: wgpu::PipelineCompilationOptions {
                constants,
                ..Default::default()
            },
            targets: &[Some(wgpu::ColorTargetState {
                format,
                blend: blend_state(state.blend),
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        multiview_mask: None,
        cache: None,
    })
}
