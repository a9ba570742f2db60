//! Offscreen colour and depth targets and the readback of the colour
//! target into an [`Image`].

use shaders::Image;
use typed_math::{Color, Srgba8};

use crate::context::GpuContext;
use crate::error::GpuError;
use crate::pipelines::{COLOR_FORMAT, DEPTH_FORMAT};

/// Rows of a texture-to-buffer copy must start at multiples of this.
const ROW_ALIGN: u32 = wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;

/// Bytes per padded row for a `width`-pixel RGBA8 row.
pub(crate) fn padded_row_bytes(width: u32) -> u32 {
    (width * 4).div_ceil(ROW_ALIGN) * ROW_ALIGN
}

pub(crate) struct Offscreen {
    pub width: u32,
    pub height: u32,
    pub color: wgpu::Texture,
    pub color_view: wgpu::TextureView,
    pub depth_view: wgpu::TextureView,
    readback: wgpu::Buffer,
}

impl Offscreen {
    pub fn new(device: &wgpu::Device, width: u32, height: u32) -> Self {
        let size = wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        };
        let texture = |label, format, usage| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: Some(label),
                size,
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage,
                view_formats: &[],
            })
        };
        let color = texture(
            "offscreen colour",
            COLOR_FORMAT,
            wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        );
        let depth = texture(
            "offscreen depth",
            DEPTH_FORMAT,
            wgpu::TextureUsages::RENDER_ATTACHMENT,
        );
        let readback = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("readback"),
            size: padded_row_bytes(width) as u64 * height as u64,
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        Self {
            width,
            height,
            color_view: color.create_view(&Default::default()),
            depth_view: depth.create_view(&Default::default()),
            color,
            readback,
        }
    }

    /// Records the copy of the colour target into the readback buffer.
    pub fn record_copy(&self, encoder: &mut wgpu::CommandEncoder) {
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
                    bytes_per_row: Some(padded_row_bytes(self.width)),
                    rows_per_image: Some(self.height),
                },
            },
            wgpu::Extent3d {
                width: self.width,
                height: self.height,
                depth_or_array_layers: 1,
            },
        );
    }

    /// Maps the readback buffer (after the copy was submitted) and hands
    /// its bytes to `f`, unmapping it afterwards on every path.
    fn with_mapped<T>(
        &self,
        ctx: &GpuContext,
        submission: wgpu::SubmissionIndex,
        f: impl FnOnce(&[u8]) -> Result<T, GpuError>,
    ) -> Result<T, GpuError> {
        let slice = self.readback.slice(..);
        let (tx, rx) = std::sync::mpsc::channel();
        slice.map_async(wgpu::MapMode::Read, move |result| {
            let _ = tx.send(result);
        });
        // Waiting for the submission runs the map callback.
        let mapped = ctx.wait(submission).and_then(|()| match rx.try_recv() {
            Ok(result) => result.map_err(|e| GpuError::Readback(e.to_string())),
            Err(e) => Err(GpuError::Readback(format!(
                "the buffer was not mapped after the frame finished: {e}"
            ))),
        });
        let result = mapped.and_then(|()| {
            let view = slice
                .get_mapped_range()
                .map_err(|e| GpuError::Readback(e.to_string()))?;
            f(&view[..])
        });
        // Unmapped on every path, so that the next frame can copy into it.
        self.readback.unmap();
        result
    }

    /// Maps the readback buffer (after the copy was submitted) and removes
    /// the row padding.
    pub fn read(
        &self,
        ctx: &GpuContext,
        submission: wgpu::SubmissionIndex,
    ) -> Result<Image, GpuError> {
        self.with_mapped(ctx, submission, |view| {
            let padded = padded_row_bytes(self.width) as usize;
            let row = self.width as usize * 4;
            if padded == row {
                // Rows without padding (widths a multiple of 64): the
                // mapped bytes are the image, copied once.
                return Ok(Image::from_rgba8(self.width, self.height, view)?);
            }
            // One fallible allocation: too little memory is an error.
            let mut image = Image::new(self.width, self.height, Color::<Srgba8>::TRANSPARENT)?;
            copy_rows(view, image.as_bytes_mut(), padded, row);
            Ok(image)
        })
    }

    /// [`read`](Offscreen::read) into `image`, resized and keeping its
    /// memory.
    pub fn read_into(
        &self,
        ctx: &GpuContext,
        submission: wgpu::SubmissionIndex,
        image: &mut Image,
    ) -> Result<(), GpuError> {
        self.with_mapped(ctx, submission, |view| {
            image.resize(self.width, self.height)?;
            let padded = padded_row_bytes(self.width) as usize;
            copy_rows(view, image.as_bytes_mut(), padded, self.width as usize * 4);
            Ok(())
        })
    }
}

/// Copies the `row` bytes of each `padded`-byte row of `from` into the
/// tightly packed rows of `to`.
fn copy_rows(from: &[u8], to: &mut [u8], padded: usize, row: usize) {
    for (dst, src) in to.chunks_exact_mut(row).zip(from.chunks_exact(padded)) {
        dst.copy_from_slice(&src[..row]);
    }
}
