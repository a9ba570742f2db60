//! Shadow maps for directional and spot lights: the light's own camera
//! frames, the per-map settings and uniforms, the CPU depth maps, and the
//! shader-side lookup [`shadow_visibility`] that both backends run (the
//! built-in lit models call it through
//! [`light_surface_shadowed`](crate::shading::lighting::light_surface_shadowed);
//! user programs may too, by taking a `shadow_maps: &ShadowMaps` binding).
//!
//! A shadow-casting light renders the scene's depth from its own camera:
//! orthographic for a [`Light::Directional`] (a box around every opaque
//! instance), perspective for a [`Light::Spot`] (its cone). The light's
//! view and clip spaces are the frames [`LightView`] and [`LightClip`], so
//! a light-space value never mixes with the main camera's (`Clip` is
//! `ClipOf<View>`).
//!
//! The lookup, the same on both backends:
//!
//! 1. `b = texel(p) · (constant_bias + slope_bias · min(tan θ, 8))`, with θ
//!    the angle between the surface normal and the direction to the light,
//!    and `texel(p)` the world size of one shadow-map texel at `p`
//!    (constant for an orthographic map, growing with depth for a
//!    perspective one): the slope-scaled bias, in texels.
//! 2. `p` moved by `b` towards the light (along the ray to it, so the
//!    texture coordinates do not change) and projected into the light's
//!    clip space; outside the map (or behind the light, or beyond its far
//!    plane) the point is lit.
//! 3. Comparison `reference ≤ stored` at the 2×2 texels around the point,
//!    bilinearly weighted (a comparison sampler with linear filtering and
//!    clamp-to-edge addressing): 1 lit, 0 in shadow, in between on edges.
//!
//! Memory is bounded: at most [`MAX_SHADOW_MAPS`] maps of at most
//! [`MAX_SHADOW_MAP_SIZE`]² texels, 4 bytes each (256 MiB at the limits),
//! plus on the CPU one depth pass target of 8 bytes a texel.

use typed_math::{Aabb, ClipOf, Mat4, Model, Point2, Point3, Vec3, World};

use crate::Uv;
use crate::cpu::floor_split;
use crate::error::SceneError;
use crate::scene::{Instance, Light};

typed_math::frame! {
    /// The view space of a shadow-casting light's camera (right-handed,
    /// looking down −z, like the main camera's `View`).
    pub struct LightView;
}

/// The clip space of a shadow-casting light's camera.
pub type LightClip = ClipOf<LightView>;

/// Most shadow-casting lights in a scene (layers of the shadow-map array).
pub const MAX_SHADOW_MAPS: usize = 4;

/// Longest shadow-map side accepted, in texels.
pub const MAX_SHADOW_MAP_SIZE: u32 = 4096;

/// `LightUniform::shadow` of a light without a shadow map.
pub const NO_SHADOW: u32 = u32::MAX;

/// Which lights cast shadows, and how ([`Scene::shadows`](crate::Scene::shadows)).
#[derive(Clone, Debug, PartialEq)]
pub struct Shadows {
    /// Indices into [`Scene::lights`](crate::Scene::lights) of the lights
    /// that cast shadows: directional or spot, each once, at most
    /// [`MAX_SHADOW_MAPS`]. Empty by default (no shadows, and images
    /// identical to a renderer without them).
    pub lights: Vec<usize>,
    /// Side of every shadow map in texels, 1 to [`MAX_SHADOW_MAP_SIZE`]
    /// (1024 by default).
    pub map_size: u32,
    /// Depth bias in shadow-map texels (1 by default).
    pub constant_bias: f32,
    /// Bias per unit of `tan θ`, in texels (1 by default).
    pub slope_bias: f32,
}

impl Default for Shadows {
    fn default() -> Self {
        Self {
            lights: Vec::new(),
            map_size: 1024,
            constant_bias: 1.0,
            slope_bias: 1.0,
        }
    }
}

impl Shadows {
    /// Checks the settings against `lights`.
    pub fn validate(&self, lights: &[Light]) -> Result<(), SceneError> {
        let bad = |msg: String| Err(SceneError::InvalidShadows(msg));
        if self.lights.len() > MAX_SHADOW_MAPS {
            return bad(format!(
                "{} shadow-casting lights; at most {MAX_SHADOW_MAPS} are supported",
                self.lights.len()
            ));
        }
        if self.map_size == 0 || self.map_size > MAX_SHADOW_MAP_SIZE {
            return bad(format!(
                "shadow map size {} is outside 1..={MAX_SHADOW_MAP_SIZE}",
                self.map_size
            ));
        }
        for (what, v) in [
            ("constant_bias", self.constant_bias),
            ("slope_bias", self.slope_bias),
        ] {
            if !v.is_finite() || v < 0.0 {
                return bad(format!("{what} {v} must be finite and non-negative"));
            }
        }
        for (k, &i) in self.lights.iter().enumerate() {
            match lights.get(i) {
                None => return bad(format!("shadow light {i} is not a light of the scene")),
                Some(Light::Point { .. }) => {
                    return bad(format!(
                        "light {i} is a point light; only directional and spot lights cast shadows"
                    ));
                }
                Some(_) => {}
            }
            if self.lights[..k].contains(&i) {
                return bad(format!("light {i} is listed twice"));
            }
        }
        Ok(())
    }
}

crate::wgsl_struct! {
    /// One shadow map as the shaders see it.
    pub struct ShadowUniform {
        /// World → the light's clip space.
        pub world_to_light_clip: Mat4<World, LightClip>,
        /// World size of a texel at view depth 0 (orthographic maps).
        pub texel_world: f32,
        /// World size of a texel per unit of view depth (perspective maps).
        pub texel_per_depth: f32,
        /// [`Shadows::constant_bias`].
        pub constant_bias: f32,
        /// [`Shadows::slope_bias`].
        pub slope_bias: f32,
    }
}

/// Whether `instance` is drawn into the shadow maps: opaque materials
/// (those that write depth) with triangles.
pub fn casts_shadow(instance: &Instance) -> bool {
    instance.material.raster_state().depth_write && !instance.mesh.indices().is_empty()
}

/// Model → the light's clip space of `instance` for the map of
/// `shadow`, computed on the host in f32 like `model_to_clip`, so both
/// backends' depth passes use the same matrix.
pub fn model_to_light_clip(instance: &Instance, shadow: &ShadowUniform) -> Mat4<Model, LightClip> {
    instance.transform.then(shadow.world_to_light_clip)
}

/// The world-space box around every shadow caster.
pub(crate) fn caster_bounds(instances: &[Instance]) -> Aabb<World> {
    instances
        .iter()
        .filter(|i| casts_shadow(i))
        .fold(Aabb::EMPTY, |acc, inst| {
            let local = Aabb::from_points(inst.mesh.positions().iter().copied());
            if local.is_empty() {
                return acc;
            }
            let (lo, hi) = (local.min.to_glam(), local.max.to_glam());
            (0..8).fold(acc, |acc, c| {
                let corner = Point3::<Model>::new(
                    if c & 1 == 0 { lo.x } else { hi.x },
                    if c & 2 == 0 { lo.y } else { hi.y },
                    if c & 4 == 0 { lo.z } else { hi.z },
                );
                acc.include(inst.transform * corner)
            })
        })
}

/// An up vector not parallel to `forward`.
fn up_for(forward: Vec3<World>) -> Vec3<World> {
    if forward.to_glam().normalize_or_zero().y.abs() > 0.99 {
        Vec3::X
    } else {
        Vec3::Y
    }
}

/// The uniform of the map of `light` around `bounds`: an orthographic box
/// around the bounding sphere for a directional light, the cone (out to
/// the far side of the sphere) for a spot light. `None` when nothing casts
/// a shadow or the camera would be degenerate (the light is then unshadowed).
pub(crate) fn shadow_uniform(
    light: &Light,
    bounds: &Aabb<World>,
    shadows: &Shadows,
) -> Option<ShadowUniform> {
    let center = bounds.center()?;
    let radius = (bounds.half_extents().length()).max(1e-3);
    let size = shadows.map_size as f32;
    let (view, proj, texel_world, texel_per_depth) = match *light {
        Light::Directional { direction, .. } => {
            let d = direction.to_vec();
            let eye = center - d * (2.0 * radius);
            let view: Mat4<World, LightView> = Mat4::camera_look_at(eye, center, up_for(d))?;
            let proj = Mat4::camera_orthographic(
                -radius,
                radius,
                -radius,
                radius,
                0.5 * radius,
                3.5 * radius,
            )?;
            (view, proj, 2.0 * radius / size, 0.0)
        }
        Light::Spot {
            position,
            direction,
            outer_angle,
            ..
        } => {
            let d = direction.to_vec();
            let view: Mat4<World, LightView> =
                Mat4::camera_look_at(position, position + d, up_for(d))?;
            let far = position.distance(center) + radius;
            let near = (position.distance(center) - radius).max(far * 0.002);
            let fov = outer_angle * 2.0;
            let proj = Mat4::camera_perspective(fov, 1.0, near, far)?;
            let tan_half = outer_angle.as_rads().tan();
            (view, proj, 0.0, 2.0 * tan_half / size)
        }
        Light::Point { .. } => return None,
    };
    let world_to_light_clip = view.then(proj);
    world_to_light_clip.try_inverse()?;
    Some(ShadowUniform {
        world_to_light_clip,
        texel_world,
        texel_per_depth,
        constant_bias: shadows.constant_bias,
        slope_bias: shadows.slope_bias,
    })
}

/// The CPU's shadow maps: `layers` square depth maps of `size`² texels, as
/// the depth pass leaves them. The fragment stages read them through
/// [`compare`](ShadowMaps::compare) (WGSL: `textureSampleCompareLevel` on
/// a `texture_depth_2d_array`).
///
/// Each map is stored in [`TILE`](ShadowMaps::TILE)² tiles, the tiles
/// row-major from the top-left, each tile's texels row-major
/// ([`texel_index`](ShadowMaps::texel_index)), the side padded to whole
/// tiles: the layout of `soft-raster`'s depth target, so a depth pass hands
/// its buffer over ([`swap_layer`](ShadowMaps::swap_layer)) instead of
/// copying it, and the 2×2 texels of a lookup, and the lookups of nearby
/// pixels, share cache lines and pages.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ShadowMaps {
    size: u32,
    /// Tiles per row (and per column).
    tiles: u32,
    layers: Vec<Vec<f32>>,
}

impl ShadowMaps {
    /// The side of a storage tile, in texels.
    pub const TILE: u32 = 64;

    /// No maps: what programs get when a scene casts no shadows (every
    /// lookup is lit, since no light refers to a map).
    pub const NONE: Self = Self {
        size: 0,
        tiles: 0,
        layers: Vec::new(),
    };

    /// `layers` maps of `size`² texels cleared to depth 1, checked against
    /// the limits; too little memory is an error, not an abort.
    pub fn new(size: u32, layers: usize) -> Result<Self, SceneError> {
        if size == 0 || size > MAX_SHADOW_MAP_SIZE || layers > MAX_SHADOW_MAPS {
            return Err(SceneError::InvalidShadows(format!(
                "{layers} shadow maps of {size}² texels exceed the limits ({MAX_SHADOW_MAPS} of at most {MAX_SHADOW_MAP_SIZE}²)"
            )));
        }
        let tiles = size.div_ceil(Self::TILE);
        let n = (tiles as usize * Self::TILE as usize).pow(2);
        let layers = (0..layers)
            .map(|_| {
                let mut depth = Vec::new();
                depth.try_reserve_exact(n).map_err(|_| {
                    SceneError::InvalidShadows(format!("out of memory for {n} shadow-map texels"))
                })?;
                depth.resize(n, 1.0);
                Ok(depth)
            })
            .collect::<Result<_, SceneError>>()?;
        Ok(Self {
            size,
            tiles,
            layers,
        })
    }

    /// Side of each map in texels.
    pub fn size(&self) -> u32 {
        self.size
    }

    /// Number of maps.
    pub fn layers(&self) -> usize {
        self.layers.len()
    }

    /// Where texel `(x, y)` (`x`, `y` below [`size`](Self::size)) is stored
    /// in a layer: tile by tile, row-major in each (see [`ShadowMaps`]).
    ///
    /// ```
    /// use shaders::ShadowMaps;
    /// let maps = ShadowMaps::new(100, 1).unwrap(); // 2 × 2 tiles of 64²
    /// assert_eq!(maps.texel_index(3, 1), 64 + 3);
    /// assert_eq!(maps.texel_index(64, 0), 64 * 64);
    /// assert_eq!(maps.texel_index(0, 64), 2 * 64 * 64);
    /// ```
    #[inline(always)]
    pub fn texel_index(&self, x: u32, y: u32) -> usize {
        const { assert!(ShadowMaps::TILE.is_power_of_two()) };
        let shift = Self::TILE.trailing_zeros();
        let tile = (y >> shift) as usize * self.tiles as usize + (x >> shift) as usize;
        let within = ((y & (Self::TILE - 1)) << shift | (x & (Self::TILE - 1))) as usize;
        tile * (Self::TILE * Self::TILE) as usize + within
    }

    /// The stored texels of map `layer` (`None` past the last map), in the
    /// tiled layout of [`texel_index`](Self::texel_index).
    pub fn layer(&self, layer: usize) -> Option<&[f32]> {
        self.layers.get(layer).map(Vec::as_slice)
    }

    /// The stored texels of map `layer`, to be filled by a depth pass.
    pub fn layer_mut(&mut self, layer: usize) -> Option<&mut [f32]> {
        self.layers.get_mut(layer).map(Vec::as_mut_slice)
    }

    /// Exchanges the storage of map `layer` with `texels`, a buffer of the
    /// same length in the same layout (a depth pass's target): the pass's
    /// depth becomes the map without a copy, and the pass gets the old
    /// map's buffer to draw the next one into.
    pub fn swap_layer(&mut self, layer: usize, texels: &mut Vec<f32>) -> Result<(), SceneError> {
        let count = self.layers();
        let Some(stored) = self.layers.get_mut(layer) else {
            return Err(SceneError::InvalidShadows(format!(
                "no shadow map {layer}: there are {count}"
            )));
        };
        if stored.len() != texels.len() {
            return Err(SceneError::InvalidShadows(format!(
                "a buffer of {} texels for a shadow map stored in {}",
                texels.len(),
                stored.len()
            )));
        }
        core::mem::swap(stored, texels);
        Ok(())
    }

    /// 2×2 percentage-closer filtering, as a comparison sampler with linear
    /// filtering, clamp-to-edge addressing and compare `LessEqual` does it:
    /// each of the four texels around `uv` gives 1 where
    /// `reference ≤ stored depth`, else 0, and the four are blended with
    /// bilinear weights. A missing map is lit (1).
    pub fn compare(&self, layer: u32, uv: Point2<Uv>, reference: f32) -> f32 {
        let Some(map) = self.layer(layer as usize) else {
            return 1.0;
        };
        let size = self.size as i64;
        let uv = uv.to_glam();
        let tu = uv.x * self.size as f32 - 0.5;
        let tv = uv.y * self.size as f32 - 0.5;
        if !(tu.is_finite() && tv.is_finite()) {
            return 1.0;
        }
        let ((fu, wu), (fv, wv)) = (floor_split(tu), floor_split(tv));
        let clamp = |i: i64| i.clamp(0, size - 1) as usize;
        let (x0, x1) = (clamp(fu), clamp(fu.saturating_add(1)));
        let (y0, y1) = (clamp(fv), clamp(fv.saturating_add(1)));
        let lit = |x: usize, y: usize| {
            // In bounds: both below `size`.
            if reference <= map[self.texel_index(x as u32, y as u32)] {
                1.0f32
            } else {
                0.0
            }
        };
        let top = lit(x0, y0) + (lit(x1, y0) - lit(x0, y0)) * wu;
        let bottom = lit(x0, y1) + (lit(x1, y1) - lit(x0, y1)) * wu;
        top + (bottom - top) * wv
    }
}

crate::shader! {
    #![wide]
    use crate::shader_ops::prelude::*;
    use crate::uniforms::{FrameUniforms, MAX_LIGHTS};

    /// Largest `tan θ` the slope-scaled bias uses (θ ≈ 83°): grazing
    /// surfaces would otherwise get a bias that detaches every shadow.
    pub const MAX_BIAS_SLOPE: f32 = 8.0;

    /// The slot of light `light`'s shadow map in `frame.shadows`, at least
    /// the frame's map count for a light without one (the index clamped
    /// like WGSL's, so a bad one cannot panic on the CPU).
    pub fn light_shadow_map(frame: &FrameUniforms, light: u32) -> u32 {
        frame.lights[light.min(MAX_LIGHTS as u32 - 1) as usize].shadow
    }

    /// Whether light `light` casts shadows in this frame (has a map). The
    /// same for every fragment: lighting tests it before the per-fragment
    /// conditions, so lights without a map skip the lookup.
    pub fn light_has_shadow_map(frame: &FrameUniforms, light: u32) -> bool {
        light_shadow_map(frame, light) < scene_shadow_count(frame)
    }

    /// How much of light `light` reaches world point `p` with unit normal
    /// `n`, `to_light` the unit direction to the light: 1 lit, 0 in shadow
    /// (steps in the [module docs](self)). Lights without a map give 1.
    #[allow(clippy::manual_range_contains)] // the shader subset has no ranges
    pub fn shadow_visibility(
        frame: &FrameUniforms,
        shadow_maps: &ShadowMaps,
        light: u32,
        p: Point3<World>,
        n: Vec3<World>,
        to_light: Vec3<World>,
    ) -> f32 {
        let index = light_shadow_map(frame, light);
        let mut visibility = 1.0;
        if index < scene_shadow_count(frame) {
            let s = frame.shadows[index as usize];
            let cos = n.dot(to_light).clamp(0.01, 1.0);
            let tan = ((1.0 - cos * cos).max(0.0).sqrt() / cos).min(MAX_BIAS_SLOPE);
            let w = s.world_to_light_clip.project(p).w();
            let texel = s.texel_world + s.texel_per_depth * w;
            let bias = texel * (s.constant_bias + s.slope_bias * tan);
            let clip = s.world_to_light_clip.project(p + to_light * bias);
            if clip.w() > 0.0 {
                let u = clip.x() / clip.w() * 0.5 + 0.5;
                let v = 0.5 - clip.y() / clip.w() * 0.5;
                let z = clip.z() / clip.w();
                if u >= 0.0 && u <= 1.0 && v >= 0.0 && v <= 1.0 && z <= 1.0 {
                    visibility = shadow_maps.compare(index, Point2::new(u, v), z.max(0.0));
                }
            }
        }
        visibility
    }
}

/// The depth pass's vertex stage, in a shader module of its own so that
/// the GPU's depth-only module holds nothing else.
pub mod depth {
    use super::{LightClip, LightView};
    use crate::layout::WgslStruct;
    use crate::uniforms::Vertex;
    use typed_math::{Mat4, Model};

    crate::wgsl_struct! {
        /// Per instance and map: model → the light's clip space.
        pub struct DepthInstance {
            /// [`model_to_light_clip`](super::model_to_light_clip).
            pub model_to_light_clip: Mat4<Model, LightClip>,
        }
    }

    crate::shader! {
        use typed_math::{ClipPointOf, Point3};
        use crate::shader_ops::prelude::*;

        /// The depth pass's vertex stage: a model-space position in the
        /// light's clip space (the same on both backends).
        pub fn shadow_depth_vertex(
            model_to_light_clip: Mat4<Model, LightClip>,
            position: Point3<Model>,
        ) -> ClipPointOf<LightView> {
            model_to_light_clip.project(position)
        }
    }

    /// The GPU depth pass's WGSL module: the [`DepthInstance`] block at
    /// group 0 binding 0 and the vertex entry point `vs_depth` (no fragment
    /// stage).
    pub fn wgsl() -> String {
        format!(
            "{}\n{}\n@group(0) @binding(0) var<uniform> depth_instance: DepthInstance;\n\n{WGSL}\n\
             @vertex\nfn vs_depth(v: Vertex) -> @builtin(position) vec4<f32> {{\n    \
             return shadow_depth_vertex(depth_instance.model_to_light_clip, v.position);\n}}\n",
            Vertex::declaration(),
            DepthInstance::declaration(),
        )
    }
}
