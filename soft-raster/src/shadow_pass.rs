//! The depth pass from each shadow-casting light: every opaque instance
//! drawn by this crate's rasterizer into a depth target of the map's size,
//! from the light's clip space, with the depth vertex stage of
//! [`shaders::shadow`] (the one the GPU backend runs too), both faces, depth
//! `Less`. The depth buffer becomes a layer of [`ShadowMaps`].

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

/// The target's depth buffer (stored tile by tile) into `out`, row-major:
/// each row of a tile is contiguous, so the copy goes a tile row at a time.
fn copy_depth(target: &Target, out: &mut [f32]) {
    let (w, h) = (target.width(), target.height());
    for (y, row) in out
        .chunks_exact_mut(w as usize)
        .take(h as usize)
        .enumerate()
    {
        for x0 in (0..w).step_by(TILE as usize) {
            let n = TILE.min(w - x0) as usize;
            let from = target.offset(x0, y as u32);
            let to = &mut row[x0 as usize..x0 as usize + n];
            if target.is_stale(from) {
                // Nothing drew into this tile: it holds the clear depth.
                to.fill(target.stored_depth(from));
            } else {
                to.copy_from_slice(&target.depth[from..from + n]);
            }
        }
    }
}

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
            let layer = maps.layer_mut(k).expect("allocated for `count` layers");
            copy_depth(target, layer);
        }
        Ok(maps)
    }
}
