//! Fixed-function state both backends apply the same way: facing, depth
//! test and blending. Materials decide it once, in
//! [`Material::raster_state`](crate::Material::raster_state).

use crate::scene::Blend;

/// Which triangles are discarded by facing.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum CullMode {
    /// Draw both faces.
    None,
    /// Discard back faces (the default, as for closed meshes).
    #[default]
    Back,
    /// Discard front faces.
    Front,
}

/// Which winding, seen in NDC (+y up), is the front face.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum FrontFace {
    /// Counter-clockwise (the default, as in Vulkan/WebGPU with our meshes).
    #[default]
    Ccw,
    /// Clockwise.
    Cw,
}

/// Depth comparison: a fragment passes if `fragment_depth OP stored_depth`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum DepthCompare {
    /// Never passes.
    Never,
    /// `<` (the default).
    #[default]
    Less,
    /// `<=`.
    LessEqual,
    /// `==`.
    Equal,
    /// `>=`.
    GreaterEqual,
    /// `>`.
    Greater,
    /// Always passes (no test).
    Always,
}

impl DepthCompare {
    #[inline(always)]
    /// Whether a fragment at depth `fragment` passes against `stored`.
    pub fn passes(self, fragment: f32, stored: f32) -> bool {
        match self {
            Self::Never => false,
            Self::Less => fragment < stored,
            Self::LessEqual => fragment <= stored,
            Self::Equal => fragment == stored,
            Self::GreaterEqual => fragment >= stored,
            Self::Greater => fragment > stored,
            Self::Always => true,
        }
    }
}

/// The fixed-function state of a draw: one description that the CPU
/// rasterizer and the GPU pipeline both translate.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct RasterState {
    /// Facing-based culling.
    pub cull: CullMode,
    /// Front-face winding (in NDC, +y up).
    pub front_face: FrontFace,
    /// Depth comparison against the stored depth.
    pub depth_compare: DepthCompare,
    /// Whether passing fragments write their depth.
    pub depth_write: bool,
    /// Blending with the target, in linear light.
    pub blend: Blend,
}
