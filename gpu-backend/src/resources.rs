//! Meshes, textures and texture bind groups uploaded once and kept while
//! scenes use them: whatever a frame did not ask for is dropped at the end
//! of its uploads.

use std::collections::HashMap;
use std::sync::Arc;

use shaders::{AddressMode, FilterMode, Mesh, MeshId, Texture, TextureId};
use wgpu::util::DeviceExt;

pub(crate) struct GpuMesh {
    pub vertices: wgpu::Buffer,
    pub indices: wgpu::Buffer,
    pub index_count: u32,
}

struct GpuTexture {
    view: wgpu::TextureView,
    sampler: wgpu::Sampler,
}

/// A cached value and the last frame that used it.
struct Kept<T> {
    value: T,
    used: u64,
}

/// GPU copies of meshes and textures keyed by content identity, and the
/// bind groups of texture lists keyed by their ids.
#[derive(Default)]
pub(crate) struct Resources {
    frame: u64,
    meshes: HashMap<MeshId, Kept<GpuMesh>>,
    textures: HashMap<TextureId, Kept<GpuTexture>>,
    texture_groups: HashMap<Vec<TextureId>, Kept<wgpu::BindGroup>>,
    /// Scratch list of texture ids, reused so that looking a group up
    /// allocates nothing.
    ids: Vec<TextureId>,
}

impl Resources {
    /// Starts a frame's uploads: what it asks for from here on is kept.
    pub fn begin_frame(&mut self) {
        self.frame += 1;
    }

    /// Forgets meshes, textures and groups this frame did not ask for.
    pub fn end_uploads(&mut self) {
        let frame = self.frame;
        self.meshes.retain(|_, k| k.used == frame);
        self.textures.retain(|_, k| k.used == frame);
        self.texture_groups.retain(|_, k| k.used == frame);
    }

    /// The uploaded `mesh`, uploading it if new.
    pub fn mesh(&mut self, device: &wgpu::Device, mesh: &Mesh) -> &GpuMesh {
        let kept = self.meshes.entry(mesh.id()).or_insert_with(|| Kept {
            value: GpuMesh {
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
            },
            used: 0,
        });
        kept.used = self.frame;
        &kept.value
    }

    /// A mesh uploaded by [`mesh`](Self::mesh) this frame.
    pub fn uploaded_mesh(&self, id: MeshId) -> Option<&GpuMesh> {
        self.meshes.get(&id).map(|k| &k.value)
    }

    /// The bind group of `textures` (in binding order) for `layout`, a
    /// texture layout of as many textures; textures and group are created
    /// once.
    pub fn texture_group(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        layout: &wgpu::BindGroupLayout,
        textures: &[Arc<Texture>],
    ) -> &wgpu::BindGroup {
        let frame = self.frame;
        for texture in textures {
            let kept = self.textures.entry(texture.id()).or_insert_with(|| Kept {
                value: upload(device, queue, texture),
                used: 0,
            });
            kept.used = frame;
        }
        self.ids.clear();
        self.ids.extend(textures.iter().map(|t| t.id()));
        if !self.texture_groups.contains_key(self.ids.as_slice()) {
            let bindings: Vec<_> = self
                .ids
                .iter()
                .map(|id| {
                    let t = &self.textures[id].value;
                    (&t.view, &t.sampler)
                })
                .collect();
            let group = crate::pipelines::texture_sampler_group(
                device,
                "material textures",
                layout,
                &bindings,
            );
            self.texture_groups.insert(
                self.ids.clone(),
                Kept {
                    value: group,
                    used: 0,
                },
            );
        }
        let kept = self
            .texture_groups
            .get_mut(self.ids.as_slice())
            .expect("inserted above");
        kept.used = frame;
        &kept.value
    }
}

/// Uploads a cube map: six `Rgba8UnormSrgb` layers seen as a cube, with a
/// bilinear sampler (Vulkan filters cube maps seamlessly).
fn upload_cube(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    cube: &shaders::cubemap::CubeTexture,
) -> GpuTexture {
    let side = cube.side();
    let mut bytes = Vec::new();
    for face in shaders::cubemap::CubeFace::ALL {
        bytes.extend_from_slice(cube.face(face).as_bytes());
    }
    let gpu = device.create_texture_with_data(
        queue,
        &wgpu::TextureDescriptor {
            label: Some("cube map"),
            size: wgpu::Extent3d {
                width: side,
                height: side,
                depth_or_array_layers: 6,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: wgpu::TextureFormat::Rgba8UnormSrgb,
            usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
            view_formats: &[],
        },
        wgpu::util::TextureDataOrder::LayerMajor,
        &bytes,
    );
    let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
        label: Some("cube map sampler"),
        address_mode_u: wgpu::AddressMode::ClampToEdge,
        address_mode_v: wgpu::AddressMode::ClampToEdge,
        address_mode_w: wgpu::AddressMode::ClampToEdge,
        mag_filter: wgpu::FilterMode::Linear,
        min_filter: wgpu::FilterMode::Linear,
        ..Default::default()
    });
    GpuTexture {
        view: gpu.create_view(&wgpu::TextureViewDescriptor {
            dimension: Some(wgpu::TextureViewDimension::Cube),
            ..Default::default()
        }),
        sampler,
    }
}

/// Uploads `texture` (sRGB8) with its sampler: under trilinear filtering
/// with the mip chain the CPU generated (so both backends filter the same
/// texels), else the base level alone.
fn upload(device: &wgpu::Device, queue: &wgpu::Queue, texture: &Texture) -> GpuTexture {
    if let Some(cube) = texture.cube() {
        return upload_cube(device, queue, cube);
    }
    let image = texture.image();
    let trilinear = texture.filter() == FilterMode::Trilinear;
    let levels = if trilinear { texture.level_count() } else { 1 };
    let mut bytes = Vec::new();
    for level in (0..levels).filter_map(|k| texture.level(k)) {
        bytes.extend_from_slice(level.as_bytes());
    }
    let size = wgpu::Extent3d {
        width: image.width(),
        height: image.height(),
        depth_or_array_layers: 1,
    };
    let gpu = device.create_texture_with_data(
        queue,
        &wgpu::TextureDescriptor {
            label: Some("material texture"),
            size,
            mip_level_count: levels,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: wgpu::TextureFormat::Rgba8UnormSrgb,
            usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
            view_formats: &[],
        },
        wgpu::util::TextureDataOrder::LayerMajor,
        &bytes,
    );
    let filter = match texture.filter() {
        FilterMode::Nearest => wgpu::FilterMode::Nearest,
        FilterMode::Bilinear | FilterMode::Trilinear => wgpu::FilterMode::Linear,
    };
    let mipmap_filter = if trilinear {
        wgpu::MipmapFilterMode::Linear
    } else {
        wgpu::MipmapFilterMode::Nearest
    };
    let address = match texture.address() {
        AddressMode::Repeat => wgpu::AddressMode::Repeat,
        AddressMode::ClampToEdge => wgpu::AddressMode::ClampToEdge,
    };
    let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
        label: Some("material sampler"),
        address_mode_u: address,
        address_mode_v: address,
        address_mode_w: address,
        mag_filter: filter,
        min_filter: filter,
        mipmap_filter,
        ..Default::default()
    });
    GpuTexture {
        view: gpu.create_view(&Default::default()),
        sampler,
    }
}
