//! Window presentation (feature `surface`): a configured wgpu surface and a
//! fullscreen-triangle blit that shows a CPU-rendered [`Image`] on it.
//!
//! A frame goes like this:
//!
//! 1. [`Presenter::acquire`] gets the surface's next texture as a
//!    [`Frame`] (or `None` when this frame should be skipped: window
//!    minimised, swapchain out of date — it is reconfigured for the next
//!    try);
//! 2. either the GPU backend renders straight into [`Frame::view`] with
//!    [`GpuBackend::render_to_view`](crate::GpuBackend::render_to_view) and
//!    [`Presenter::view_format`], or [`Presenter::draw_image`] uploads an
//!    sRGB [`Image`] and blits it;
//! 3. [`Frame::present`] shows it.
//!
//! Colour: the surface is viewed through an sRGB format, so the GPU
//! backend's linear shading and the blit's decoded texels are both encoded
//! to sRGB on write, exactly as in the offscreen path.

use shaders::Image;

use crate::context::GpuContext;
use crate::error::GpuError;

/// The blit: one triangle covering the viewport, sampling the image with
/// (0, 0) at the top-left corner (image rows run top to bottom).
const BLIT_WGSL: &str = r"
struct VsOut {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
};

@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> VsOut {
    // (0,0), (2,0), (0,2) in uv: a triangle whose [0,1]² part is the screen.
    let uv = vec2<f32>(f32((index << 1u) & 2u), f32(index & 2u));
    var out: VsOut;
    out.position = vec4<f32>(uv.x * 2.0 - 1.0, 1.0 - uv.y * 2.0, 0.0, 1.0);
    out.uv = uv;
    return out;
}

@group(0) @binding(0) var image: texture_2d<f32>;
@group(0) @binding(1) var image_sampler: sampler;

@fragment
fn fs_main(in: VsOut) -> @location(0) vec4<f32> {
    return textureSample(image, image_sampler, in.uv);
}
";

/// The format of uploaded images: what [`Image`] holds (RGBA8, sRGB).
pub const IMAGE_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;

/// An acquired surface texture and its sRGB view, ready to be drawn into.
pub struct Frame {
    texture: wgpu::SurfaceTexture,
    /// The colour view to render into (format [`Presenter::view_format`]).
    pub view: wgpu::TextureView,
}

/// An uploaded image and the bind group that samples it.
struct Uploaded {
    texture: wgpu::Texture,
    group: wgpu::BindGroup,
    width: u32,
    height: u32,
}

/// Owns a window's wgpu surface, its configuration, and the blit pipeline
/// that presents CPU-rendered images on it.
pub struct Presenter {
    surface: wgpu::Surface<'static>,
    config: wgpu::SurfaceConfiguration,
    view_format: wgpu::TextureFormat,
    layout: wgpu::BindGroupLayout,
    pipeline: wgpu::RenderPipeline,
    sampler: wgpu::Sampler,
    uploaded: Option<Uploaded>,
    /// The last texture was suboptimal: reconfigure before the next one.
    stale: bool,
}

impl Presenter {
    /// Configures `surface` (created on `ctx`'s instance, with an adapter
    /// compatible with it) at `width × height` and builds the blit
    /// pipeline. Prefers an sRGB surface format; otherwise views a linear
    /// one through its sRGB variant.
    pub fn new(
        ctx: &GpuContext,
        surface: wgpu::Surface<'static>,
        width: u32,
        height: u32,
    ) -> Result<Self, GpuError> {
        let caps = surface.get_capabilities(&ctx.adapter);
        let format = caps
            .formats
            .iter()
            .copied()
            .find(|f| f.is_srgb())
            .or_else(|| caps.formats.first().copied())
            .ok_or_else(|| {
                GpuError::Surface(format!(
                    "the adapter {} cannot present to this window",
                    ctx.adapter_name()
                ))
            })?;
        // Frames must be sRGB-encoded like the images: use an sRGB view of
        // the surface; formats without an sRGB variant cannot show them.
        let view_format = format.add_srgb_suffix();
        if !view_format.is_srgb() {
            return Err(GpuError::Surface(format!(
                "the surface offers no sRGB-capable format (got {format:?})"
            )));
        }
        let present_mode = [wgpu::PresentMode::Fifo, wgpu::PresentMode::Immediate]
            .into_iter()
            .find(|m| caps.present_modes.contains(m))
            .or_else(|| caps.present_modes.first().copied())
            .ok_or_else(|| GpuError::Surface("the surface reports no present mode".into()))?;
        // An opaque window: the scene's alpha must not let the desktop through.
        let alpha_mode = [
            wgpu::CompositeAlphaMode::Opaque,
            wgpu::CompositeAlphaMode::Inherit,
        ]
        .into_iter()
        .find(|m| caps.alpha_modes.contains(m))
        .unwrap_or(wgpu::CompositeAlphaMode::Auto);
        let config = wgpu::SurfaceConfiguration {
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
            format,
            color_space: wgpu::SurfaceColorSpace::Auto,
            width: width.max(1),
            height: height.max(1),
            desired_maximum_frame_latency: 2,
            present_mode,
            alpha_mode,
            view_formats: if view_format == format {
                vec![]
            } else {
                vec![view_format]
            },
        };
        let (layout, pipeline, sampler) = ctx.scoped(|| {
            surface.configure(&ctx.device, &config);
            let device = &ctx.device;
            let layout = crate::pipelines::texture_sampler_layout(device, "blit image", 1);
            let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: Some("blit"),
                bind_group_layouts: &[Some(&layout)],
                immediate_size: 0,
            });
            let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some("blit"),
                source: wgpu::ShaderSource::Wgsl(BLIT_WGSL.into()),
            });
            let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some("blit"),
                layout: Some(&pipeline_layout),
                vertex: wgpu::VertexState {
                    module: &module,
                    entry_point: Some("vs_main"),
                    compilation_options: Default::default(),
                    buffers: &[],
                },
                primitive: Default::default(),
                depth_stencil: None,
                multisample: Default::default(),
                fragment: Some(wgpu::FragmentState {
                    module: &module,
                    entry_point: Some("fs_main"),
                    compilation_options: Default::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format: view_format,
                        blend: None,
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            });
            // Same size as the surface in normal use, so linear filtering
            // samples texel centres exactly; it only smooths the odd frame
            // rendered before a resize.
            let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
                label: Some("blit"),
                // The blit is 1:1: sample texel centres exactly.
                mag_filter: wgpu::FilterMode::Nearest,
                min_filter: wgpu::FilterMode::Nearest,
                ..Default::default()
            });
            (layout, pipeline, sampler)
        })?;
        Ok(Self {
            surface,
            config,
            view_format,
            layout,
            pipeline,
            sampler,
            uploaded: None,
            stale: false,
        })
    }

    /// The surface size in pixels.
    pub fn size(&self) -> (u32, u32) {
        (self.config.width, self.config.height)
    }

    /// The format to render into [`Frame::view`] with (an sRGB format).
    pub fn view_format(&self) -> wgpu::TextureFormat {
        self.view_format
    }

    /// The surface's own format and present mode, for diagnostics.
    pub fn describe(&self) -> String {
        format!("{:?}, {:?}", self.config.format, self.config.present_mode)
    }

    /// Reconfigures the surface for a new window size. A zero size (a
    /// minimised window) is ignored: frames are skipped until the window
    /// has an area again.
    pub fn resize(&mut self, ctx: &GpuContext, width: u32, height: u32) -> Result<(), GpuError> {
        if width == 0 || height == 0 || (width, height) == self.size() {
            return Ok(());
        }
        self.config.width = width;
        self.config.height = height;
        self.reconfigure(ctx)
    }

    fn reconfigure(&mut self, ctx: &GpuContext) -> Result<(), GpuError> {
        ctx.scoped(|| self.surface.configure(&ctx.device, &self.config))
    }

    /// The next surface texture to draw into, or `None` if this frame must
    /// be skipped (timeout, occluded window, or an outdated swapchain,
    /// which is reconfigured here for the next frame). A lost surface or a
    /// validation error is an error.
    pub fn acquire(&mut self, ctx: &GpuContext) -> Result<Option<Frame>, GpuError> {
        if std::mem::take(&mut self.stale) {
            self.reconfigure(ctx)?;
        }
        let texture = match self.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(t) => t,
            wgpu::CurrentSurfaceTexture::Suboptimal(t) => {
                // Use this one; the next acquire starts from a fresh
                // swapchain (configuring now would panic: `t` is alive).
                self.stale = true;
                t
            }
            wgpu::CurrentSurfaceTexture::Timeout | wgpu::CurrentSurfaceTexture::Occluded => {
                return Ok(None);
            }
            wgpu::CurrentSurfaceTexture::Outdated => {
                self.reconfigure(ctx)?;
                return Ok(None);
            }
            wgpu::CurrentSurfaceTexture::Lost => {
                return Err(GpuError::Surface("the window surface was lost".into()));
            }
            wgpu::CurrentSurfaceTexture::Validation => {
                return Err(GpuError::Surface(
                    "acquiring the surface texture failed validation".into(),
                ));
            }
        };
        let view = texture.texture.create_view(&wgpu::TextureViewDescriptor {
            format: Some(self.view_format),
            ..Default::default()
        });
        Ok(Some(Frame { texture, view }))
    }

    /// Uploads `image` (sRGB RGBA8, any size; stretched to the frame) and
    /// draws it into `frame` with the blit pipeline.
    pub fn draw_image(
        &mut self,
        ctx: &GpuContext,
        image: &Image,
        frame: &Frame,
    ) -> Result<wgpu::SubmissionIndex, GpuError> {
        let (width, height) = (image.width(), image.height());
        let Self {
            layout,
            pipeline,
            sampler,
            uploaded,
            ..
        } = self;
        ctx.scoped(|| {
            if uploaded
                .as_ref()
                .is_none_or(|u| (u.width, u.height) != (width, height))
            {
                let texture = ctx.device.create_texture(&wgpu::TextureDescriptor {
                    label: Some("presented image"),
                    size: wgpu::Extent3d {
                        width,
                        height,
                        depth_or_array_layers: 1,
                    },
                    mip_level_count: 1,
                    sample_count: 1,
                    dimension: wgpu::TextureDimension::D2,
                    format: IMAGE_FORMAT,
                    usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
                    view_formats: &[],
                });
                let view = texture.create_view(&Default::default());
                let group = crate::pipelines::texture_sampler_group(
                    &ctx.device,
                    "presented image",
                    layout,
                    &[(&view, sampler)],
                );
                *uploaded = Some(Uploaded {
                    texture,
                    group,
                    width,
                    height,
                });
            }
            let up = uploaded.as_ref().expect("created above");
            ctx.queue.write_texture(
                wgpu::TexelCopyTextureInfo {
                    texture: &up.texture,
                    mip_level: 0,
                    origin: wgpu::Origin3d::ZERO,
                    aspect: wgpu::TextureAspect::All,
                },
                image.as_bytes(),
                wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(4 * width),
                    rows_per_image: Some(height),
                },
                wgpu::Extent3d {
                    width,
                    height,
                    depth_or_array_layers: 1,
                },
            );
            let mut encoder = ctx.device.create_command_encoder(&Default::default());
            {
                let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some("blit"),
                    color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                        view: &frame.view,
                        depth_slice: None,
                        resolve_target: None,
                        ops: wgpu::Operations {
                            load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                            store: wgpu::StoreOp::Store,
                        },
                    })],
                    ..Default::default()
                });
                pass.set_pipeline(pipeline);
                pass.set_bind_group(0, &up.group, &[]);
                pass.draw(0..3, 0..1);
            }
            ctx.queue.submit([encoder.finish()])
        })
    }
}

impl Frame {
    /// Shows the frame on the window (after its drawing was submitted).
    pub fn present(self, ctx: &GpuContext) {
        ctx.queue.present(self.texture);
    }
}
