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

    /// [`render`](Backend::render) into `image`, resized to the camera and
    /// keeping its memory where the backend can: a loop drawing frame
    /// after frame then pays no allocation and no fresh, zeroed pages from
    /// the operating system per frame (at 1080p 8 MB of them). The default
    /// renders a new image and moves it in.
    fn render_into(&mut self, scene: &Scene, image: &mut Image) -> Result<(), Self::Error> {
        *image = self.render(scene)?;
        Ok(())
    }
}
