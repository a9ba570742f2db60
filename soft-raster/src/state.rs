//! Fixed-function pipeline state: culling, depth, blending, interpolation.

pub use shaders::Blend;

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
    pub(crate) fn passes(self, fragment: f32, stored: f32) -> bool {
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
