//! What every renderer implements.

use crate::error::RenderError;
use crate::image::Image;
use crate::scene::Scene;

/// A renderer of [`Scene`]s.
///
/// Backends keep whatever they can between calls (GPU buffers keyed by
/// [`MeshId`](crate::MeshId), pipelines, scratch buffers), so rendering many
/// frames of the same scene uploads its meshes once.
pub trait Backend {
    /// The backend's own error, convertible into the common one.
    type Error: std::error::Error + Into<RenderError> + Send + Sync + 'static;

    /// A short name for messages and reports ("soft-raster", "wgpu").
    fn name(&self) -> &'static str;

    /// Renders `scene` to an RGBA8 sRGB image the size of its camera.
    fn render(&mut self, scene: &Scene) -> Result<Image, Self::Error>;
}
