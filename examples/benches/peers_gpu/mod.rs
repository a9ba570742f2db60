//! The GPU peer of the `peers` benchmark: a minimal hand-written wgpu
//! renderer for exactly the benchmark's scene — one pipeline, one Lambert
//! shader, one uniform block, positions and normals in one vertex buffer,
//! an sRGB colour target with a depth buffer, and a persistent readback
//! buffer — what a wgpu user would write for this scene and nothing more.

use gpu_backend::{GpuContext, wgpu};
use shaders::Scene;

const SHADER: &str = r#"
struct U { mvp: mat4x4<f32>, to_light: vec4<f32>, albedo: vec4<f32> }
@group(0) @binding(0) var<uniform> u: U;
struct VOut { @builtin(position) p: vec4<f32>, @location(0) n: vec3<f32> }
@vertex fn vs(@location(0) pos: vec3<f32>, @location(1) n: vec3<f32>) -> VOut {
    return VOut(u.mvp * vec4<f32>(pos, 1.0), n);
}
@fragment fn fs(v: VOut) -> @location(0) vec4<f32> {
    let d = max(dot(normalize(v.n), u.to_light.xyz), 0.0);
    return vec4<f32>(u.albedo.rgb * (u.albedo.w + d), 1.0);
}
"#;

/// The renderer with everything uploaded.
pub struct MinimalWgpu {
    ctx: GpuContext,
    pipeline: wgpu::RenderPipeline,
    group: wgpu::BindGroup,
    vertices: wgpu::Buffer,
    indices: wgpu::Buffer,
    index_count: u32,
    color: wgpu::Texture,
    color_view: wgpu::TextureView,
    depth_view: wgpu::TextureView,
    readback: wgpu::Buffer,
    size: (u32, u32),
    padded_row: u32,
}

impl MinimalWgpu {
    /// Uploads `scene` (one instance, one directional light).
    pub fn new(scene: &Scene) -> Self {
        use wgpu::util::DeviceExt;
        let ctx = GpuContext::new_headless().expect("a Vulkan adapter (lavapipe)");
        let device = &ctx.device;
        let frame = scene.frame_uniforms().expect("frame");
        let inst = scene
            .instance_uniforms(frame.world_to_clip)
            .expect("instances")[0];
        let mesh = &scene.instances[0].mesh;
        let mut uniform = inst.model_to_clip.to_glam().to_cols_array().to_vec();
        uniform.extend(frame.lights[0].to_light.to_glam().extend(0.0).to_array());
        uniform.extend([0.8, 0.3, 0.2, frame.ambient.to_array()[0]]);
        let ubuf = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: None,
            contents: shaders::bytemuck::cast_slice(&uniform),
            usage: wgpu::BufferUsages::UNIFORM,
        });
        let interleaved: Vec<f32> = mesh
            .positions()
            .iter()
            .zip(mesh.normals())
            .flat_map(|(p, n)| {
                let (p, n) = (p.to_glam(), n.to_glam());
                [p.x, p.y, p.z, n.x, n.y, n.z]
            })
            .collect();
        let vertices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: None,
            contents: shaders::bytemuck::cast_slice(&interleaved),
            usage: wgpu::BufferUsages::VERTEX,
        });
        let indices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: None,
            contents: shaders::bytemuck::cast_slice(mesh.indices()),
            usage: wgpu::BufferUsages::INDEX,
        });
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: None,
            source: wgpu::ShaderSource::Wgsl(SHADER.into()),
        });
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: None,
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                count: None,
            }],
        });
        let group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: None,
            layout: &layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: ubuf.as_entire_binding(),
            }],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: None,
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let attributes = wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3];
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: None,
            layout: Some(&pipeline_layout),
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some("vs"),
                compilation_options: Default::default(),
                buffers: &[Some(wgpu::VertexBufferLayout {
                    array_stride: 24,
                    step_mode: wgpu::VertexStepMode::Vertex,
                    attributes: &attributes,
                })],
            },
            primitive: wgpu::PrimitiveState {
                cull_mode: Some(wgpu::Face::Back),
                ..Default::default()
            },
            depth_stencil: Some(wgpu::DepthStencilState {
                format: wgpu::TextureFormat::Depth32Float,
                depth_write_enabled: Some(true),
                depth_compare: Some(wgpu::CompareFunction::Less),
                stencil: Default::default(),
                bias: Default::default(),
            }),
            multisample: Default::default(),
            fragment: Some(wgpu::FragmentState {
                module: &module,
                entry_point: Some("fs"),
                compilation_options: Default::default(),
                targets: &[Some(wgpu::ColorTargetState {
                    format: wgpu::TextureFormat::Rgba8UnormSrgb,
                    blend: None,
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            multiview_mask: None,
            cache: None,
        });
        let (w, h) = (scene.camera.width, scene.camera.height);
        let target = |format, usage| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: None,
                size: wgpu::Extent3d {
                    width: w,
                    height: h,
                    depth_or_array_layers: 1,
                },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage,
                view_formats: &[],
            })
        };
        let color = target(
            wgpu::TextureFormat::Rgba8UnormSrgb,
            wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        );
        let depth = target(
            wgpu::TextureFormat::Depth32Float,
            wgpu::TextureUsages::RENDER_ATTACHMENT,
        );
        let padded_row = (w * 4).div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT)
            * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        let readback = device.create_buffer(&wgpu::BufferDescriptor {
            label: None,
            size: padded_row as u64 * h as u64,
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        let color_view = color.create_view(&Default::default());
        let depth_view = depth.create_view(&Default::default());
        Self {
            pipeline,
            group,
            vertices,
            indices,
            index_count: mesh.indices().len() as u32,
            color,
            color_view,
            depth_view,
            readback,
            size: (w, h),
            padded_row,
            ctx,
        }
    }

    /// Renders one frame and waits for it; with `readback`, copies the
    /// image back into `out` (RGBA8, rows unpadded).
    pub fn render(&mut self, readback: bool, out: &mut Vec<u8>) {
        let (w, h) = self.size;
        let mut encoder = self.ctx.device.create_command_encoder(&Default::default());
        {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: None,
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &self.color_view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &self.depth_view,
                    depth_ops: Some(wgpu::Operations {
                        load: wgpu::LoadOp::Clear(1.0),
                        store: wgpu::StoreOp::Discard,
                    }),
                    stencil_ops: None,
                }),
                ..Default::default()
            });
            pass.set_pipeline(&self.pipeline);
            pass.set_bind_group(0, &self.group, &[]);
            pass.set_vertex_buffer(0, self.vertices.slice(..));
            pass.set_index_buffer(self.indices.slice(..), wgpu::IndexFormat::Uint32);
            pass.draw_indexed(0..self.index_count, 0, 0..1);
        }
        if readback {
            encoder.copy_texture_to_buffer(
                wgpu::TexelCopyTextureInfo {
                    texture: &self.color,
                    mip_level: 0,
                    origin: wgpu::Origin3d::ZERO,
                    aspect: wgpu::TextureAspect::All,
                },
                wgpu::TexelCopyBufferInfo {
                    buffer: &self.readback,
                    layout: wgpu::TexelCopyBufferLayout {
                        offset: 0,
                        bytes_per_row: Some(self.padded_row),
                        rows_per_image: Some(h),
                    },
                },
                wgpu::Extent3d {
                    width: w,
                    height: h,
                    depth_or_array_layers: 1,
                },
            );
        }
        let submission = self.ctx.queue.submit([encoder.finish()]);
        if readback {
            let slice = self.readback.slice(..);
            slice.map_async(wgpu::MapMode::Read, |r| r.expect("map"));
            self.ctx.wait(submission).expect("frame");
            {
                let view = slice.get_mapped_range().expect("mapped");
                out.clear();
                for row in view.chunks_exact(self.padded_row as usize) {
                    out.extend_from_slice(&row[..w as usize * 4]);
                }
            }
            self.readback.unmap();
        } else {
            self.ctx.wait(submission).expect("frame");
        }
    }
}

/// The GPU columns of one cell: `GpuBackend` (into its own image, or into
/// a texture with no copy) and, for the spheres, the minimal renderer.
pub struct GpuPeers<'a> {
    gpu: &'a mut gpu_backend::GpuBackend,
    target: wgpu::TextureView,
    minimal: Option<MinimalWgpu>,
    /// The sphere drawn by `GpuBackend` with [`bare_lambert`].
    bare: Option<Scene>,
    bytes: Vec<u8>,
    /// The image `GpuBackend` reads back into, reused like `bytes`.
    image: shaders::Image,
}

/// `GpuBackend`'s colour format, which `render_to_view` draws into here.
const TARGET_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;

impl<'a> GpuPeers<'a> {
    /// Sets up the GPU renderers of `scene`; `sphere` adds the minimal one.
    pub fn new(gpu: &'a mut gpu_backend::GpuBackend, scene: &Scene, sphere: bool) -> Self {
        let (w, h) = (scene.camera.width, scene.camera.height);
        let target = gpu
            .context()
            .device
            .create_texture(&wgpu::TextureDescriptor {
                label: Some("peers render-only target"),
                size: wgpu::Extent3d {
                    width: w,
                    height: h,
                    depth_or_array_layers: 1,
                },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: TARGET_FORMAT,
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
                view_formats: &[],
            })
            .create_view(&Default::default());
        let bare = sphere.then(|| {
            let mut bare = scene.clone();
            for inst in &mut bare.instances {
                let color = inst.material.base_color;
                inst.material =
                    shaders::Material::custom::<bare_lambert::Shader>(shaders::NoParams);
                inst.material.base_color = color;
            }
            bare
        });
        Self {
            gpu,
            target,
            minimal: sphere.then(|| MinimalWgpu::new(scene)),
            bare,
            bytes: Vec::new(),
            image: shaders::Image::new(w, h, typed_math::Color::<typed_math::Srgba8>::TRANSPARENT)
                .expect("an image the camera's size"),
        }
    }

    /// The images to check against `SoftBackend`'s, lavapipe's reference
    /// first: the minimal renderer's where it draws the cell, then
    /// `GpuBackend`'s.
    pub fn images(&mut self, scene: &Scene) -> Vec<(&'static str, Vec<u8>)> {
        let mut images = Vec::new();
        if let Some(minimal) = &mut self.minimal {
            minimal.render(true, &mut self.bytes);
            images.push(("the minimal wgpu renderer", self.bytes.clone()));
        }
        let image = shaders::Backend::render(self.gpu, scene).expect("GPU render");
        images.push(("GpuBackend", super::rgba(&image)));
        if let Some(bare) = &self.bare {
            let image = shaders::Backend::render(self.gpu, bare).expect("GPU render");
            images.push(("GpuBackend with the bare Lambert", super::rgba(&image)));
        }
        images
    }

    /// Times one of the GPU columns, if it draws this cell.
    pub fn time(
        &mut self,
        peer: super::Peer,
        scene: &Scene,
        samples: usize,
    ) -> Option<std::time::Duration> {
        use super::{Peer, time};
        let Self {
            gpu,
            target,
            minimal,
            bare,
            bytes,
            image,
        } = self;
        let mut render_only = |scene: &Scene| {
            time(
                || {
                    let submission = gpu
                        .render_to_view(scene, target, TARGET_FORMAT)
                        .expect("render");
                    gpu.context().wait(submission).expect("frame");
                },
                samples,
            )
        };
        match peer {
            Peer::Minimal => minimal
                .as_mut()
                .map(|m| time(|| m.render(false, bytes), samples)),
            Peer::MinimalReadback => minimal
                .as_mut()
                .map(|m| time(|| m.render(true, bytes), samples)),
            Peer::Gpu => Some(render_only(scene)),
            Peer::GpuBare => bare.as_ref().map(render_only),
            Peer::GpuReadback => Some(time(
                || shaders::Backend::render_into(*gpu, scene, image).expect("render"),
                samples,
            )),
            Peer::Euc | Peer::Soft1 | Peer::Soft2 => None,
        }
    }
}

/// The minimal renderer's shading as a `GpuBackend` program: one
/// directional light, no loop, no light kinds, no shadows. `GpuBackend`
/// with this program against the minimal renderer is the backend's own
/// overhead; the built-in Lambert against this program is the price of the
/// general shading model.
pub mod bare_lambert {
    use shaders::shader_ops::prelude::*;
    use shaders::{FrameUniforms, InstanceUniforms, Vertex};
    use typed_math::{ClipPoint, Color, LinearRgb, LinearRgba, Normal3, World};

    shaders::shader! {
        shaders::varyings! {
            /// The interpolated world normal.
            pub struct BareVaryings {
                /// World-space normal.
                pub world_normal: Normal3<World>,
            }
        }

        /// Clip position and world normal.
        #[vertex]
        pub fn vertex(instance: &InstanceUniforms, v: Vertex) -> (ClipPoint, BareVaryings) {
            let out = BareVaryings {
                world_normal: instance.normal_matrix * v.normal,
            };
            (instance.model_to_clip.project(v.position), out)
        }

        /// albedo × (ambient + max(n·l, 0)) for the first light.
        #[fragment]
        pub fn fragment(
            frame: &FrameUniforms,
            instance: &InstanceUniforms,
            v: BareVaryings,
        ) -> Color<LinearRgba> {
            let n = v.world_normal.to_vec();
            let d = (n.dot(frame.lights[0].to_light) / n.dot(n).sqrt()).max(0.0);
            let albedo = instance.base_color;
            (albedo.without_alpha() * (frame.ambient + Color::<LinearRgb>::WHITE * d)).with_alpha(albedo.a())
        }
    }
}
