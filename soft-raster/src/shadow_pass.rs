//! The depth pass from each shadow-casting light: every opaque instance
//! drawn by this crate's rasterizer into a depth target of the map's size,
//! from the light's clip space, with the depth vertex stage of
//! [`shaders::shadow`] (the one the GPU backend runs too), both faces, depth
//! `Less`. The depth buffer becomes a layer of [`ShadowMaps`], exchanged
//! for the layer's old buffer rather than copied (both are stored in tiles
//! of [`TILE`]²).

use std::collections::HashMap;
use std::sync::Arc;

use shaders::shadow::depth::shadow_depth_vertex;
use shaders::shadow::{ShadowMaps, casts_shadow, model_to_light_clip};
use shaders::{FrameUniforms, MeshId, Scene, VaryingBlock, Vertex};
use typed_math::{ClipPoint, ClipPointOf, Color, LinearRgba};

use crate::backend::SoftError;
use crate::pipeline::Rasterizer;
use crate::state::{CullMode, PipelineState};
use crate::target::{ColorFormat, TILE, Target};

/// The depth pass's target and the maps it fills, kept between frames.
#[derive(Default)]
pub(crate) struct ShadowPass {
    target: Option<Target>,
    maps: Option<ShadowMaps>,
}

/// A point of the light's clip space handed to the rasterizer, which draws
/// in the clip space of whichever camera renders (its API names the main
/// camera's, `ClipPoint`): the coordinates are kept, the frame is the
/// rasterizer's.
fn rasterizer_clip(p: ClipPointOf<shaders::LightView>) -> ClipPoint {
    ClipPoint::new(p.x(), p.y(), p.z(), p.w())
}

// The depth target's buffer becomes a map layer as it is.
const _: () = assert!(TILE == ShadowMaps::TILE);

impl ShadowPass {
    /// Renders the frame's `shadow_count` maps and returns them
    /// ([`ShadowMaps::NONE`] when the scene casts no shadows).
    pub fn render(
        &mut self,
        raster: &mut Rasterizer<VaryingBlock>,
        scene: &Scene,
        frame: &FrameUniforms,
        vertices: &mut HashMap<MeshId, Arc<Vec<Vertex>>>,
    ) -> Result<&ShadowMaps, SoftError> {
        let count = frame.shadow_count as usize;
        if count == 0 {
            self.maps = None;
            return Ok(self.maps.get_or_insert(ShadowMaps::NONE));
        }
        let size = scene.shadows.map_size;
        let maps = match self.maps.take() {
            Some(m) if m.size() == size && m.layers() == count => m,
            _ => ShadowMaps::new(size, count)?,
        };
        let maps = self.maps.insert(maps);
        let target = match self.target.take() {
            Some(t) if t.width() == size => t,
            _ => Target::new(size, size, ColorFormat::DepthOnly)?,
        };
        let target = self.target.insert(target);
        let state = PipelineState {
            cull: CullMode::None,
            ..PipelineState::default()
        };
        for (k, shadow) in frame.shadows[..count].iter().enumerate() {
            target.clear(Color::<LinearRgba>::TRANSPARENT, 1.0);
            for instance in scene.instances.iter().filter(|i| casts_shadow(i)) {
                let m = model_to_light_clip(instance, shadow);
                let verts = vertices
                    .entry(instance.mesh.id())
                    .or_insert_with(|| Arc::new(instance.mesh.vertices()))
                    .clone();
                raster.draw_depth(
                    target,
                    &state,
                    &verts,
                    instance.mesh.indices(),
                    |batch: &[Vertex], out: &mut Vec<(ClipPoint, VaryingBlock)>| {
                        out.extend(batch.iter().map(|v| {
                            let clip = shadow_depth_vertex(m, v.position);
                            (rasterizer_clip(clip), VaryingBlock::ZERO)
                        }))
                    },
                )?;
            }
            // One sample per pixel, `size`² pixels in tiles of `TILE`²: the
            // layer's length and layout.
            maps.swap_layer(k, target.settled_depth_mut())?;
        }
        Ok(maps)
    }
}
