//! Meshes and textures uploaded once and kept while scenes use them.

use std::collections::{HashMap, HashSet};

use shaders::{AddressMode, FilterMode, Mesh, MeshId, Texture, TextureId};
use wgpu::util::DeviceExt;

pub(crate) struct GpuMesh {
    pub vertices: wgpu::Buffer,
    pub indices: wgpu::Buffer,
    pub index_count: u32,
}

pub(crate) struct GpuTexture {
    pub bind_group: wgpu::BindGroup,
}

/// GPU copies of meshes and textures, keyed by content identity.
#[derive(Default)]
pub(crate) struct Resources {
    pub meshes: HashMap<MeshId, GpuMesh>,
    pub textures: HashMap<TextureId, GpuTexture>,
}

impl Resources {
    pub fn mesh(&mut self, device: &wgpu::Device, mesh: &Mesh) -> &GpuMesh {
        self.meshes.entry(mesh.id()).or_insert_with(|| GpuMesh {
            vertices: device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("mesh vertices"),
                contents: bytemuck::cast_slice(&mesh.vertices()),
                usage: wgpu::BufferUsages::VERTEX,
            }),
            indices: device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("mesh indices"),
                contents: bytemuck::cast_slice(mesh.indices()),
                usage: wgpu::BufferUsages::INDEX,
            }),
            index_count: mesh.indices().len() as u32,
        })
    }

    pub fn texture(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        layout: &wgpu::BindGroupLayout,
        texture: &Texture,
    ) -> &GpuTexture {
        self.textures.entry(texture.id()).or_insert_with(|| {
            let image = texture.image();
            let size = wgpu::Extent3d {
                width: image.width(),
                height: image.height(),
                depth_or_array_layers: 1,
            };
            let gpu = device.create_texture_with_data(
                queue,
                &wgpu::TextureDescriptor {
                    label: Some("albedo"),
                    size,
                    mip_level_count: 1,
                    sample_count: 1,
                    dimension: wgpu::TextureDimension::D2,
                    format: wgpu::TextureFormat::Rgba8UnormSrgb,
                    usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
                    view_formats: &[],
                },
                wgpu::util::TextureDataOrder::LayerMajor,
                image.as_bytes(),
            );
            let filter = match texture.filter() {
                FilterMode::Nearest => wgpu::FilterMode::Nearest,
                FilterMode::Bilinear => wgpu::FilterMode::Linear,
            };
            let address = match texture.address() {
                AddressMode::Repeat => wgpu::AddressMode::Repeat,
                AddressMode::ClampToEdge => wgpu::AddressMode::ClampToEdge,
            };
            let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
                label: Some("albedo sampler"),
                address_mode_u: address,
                address_mode_v: address,
                address_mode_w: address,
                mag_filter: filter,
                min_filter: filter,
                ..Default::default()
            });
            let view = gpu.create_view(&Default::default());
            let bind_group =
                crate::pipelines::texture_sampler_group(device, "albedo", layout, &view, &sampler);
            GpuTexture { bind_group }
        })
    }

    /// Forgets meshes and textures the current scene does not use.
    pub fn retain(&mut self, meshes: &HashSet<MeshId>, textures: &HashSet<TextureId>) {
        self.meshes.retain(|id, _| meshes.contains(id));
        self.textures.retain(|id, _| textures.contains(id));
    }
}
