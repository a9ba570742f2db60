//! Fixed-function pipeline state: culling, depth, blending, interpolation.

pub use shaders::{Blend, CullMode, DepthCompare, FrontFace, RasterState};

/// How varyings are interpolated across a primitive.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Interpolation {
    /// Perspective-correct (the default).
    #[default]
    Perspective,
    /// Affine in screen space (`noperspective`).
    Linear,
    /// The first (provoking) vertex's values everywhere.
    Flat,
}

/// Everything about a draw that is not data or shaders.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct PipelineState {
    /// Facing-based culling.
    pub cull: CullMode,
    /// Front-face winding.
    pub front_face: FrontFace,
    /// Depth comparison.
    pub depth_compare: DepthCompare,
    /// Whether passing fragments write their depth.
    pub depth_write: bool,
    /// Blending with the target, in linear light.
    pub blend: Blend,
    /// Varying interpolation.
    pub interpolation: Interpolation,
}

impl PipelineState {
    /// The state of a material's draw (see
    /// [`Material::raster_state`](shaders::Material::raster_state)) with
    /// perspective-correct varyings.
    pub fn from_raster(r: RasterState) -> Self {
        Self {
            cull: r.cull,
            front_face: r.front_face,
            depth_compare: r.depth_compare,
            depth_write: r.depth_write,
            blend: r.blend,
            interpolation: Interpolation::Perspective,
        }
    }
}

impl Default for PipelineState {
    /// Back-face culling, counter-clockwise front faces, depth test `Less`
    /// with writes, no blending, perspective-correct varyings.
    fn default() -> Self {
        Self {
            cull: CullMode::Back,
            front_face: FrontFace::Ccw,
            depth_compare: DepthCompare::Less,
            depth_write: true,
            blend: Blend::Replace,
            interpolation: Interpolation::Perspective,
        }
    }
}
