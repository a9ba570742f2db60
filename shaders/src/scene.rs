//! The scene description both backends render: plain data, built in a few
//! lines, validated once.

use std::sync::Arc;

use typed_math::{
    Angle, Clip, Color, Dir3, LinearRgb, LinearRgba, Mat4, Model, Point3, Vec3, View, World,
};

use crate::error::SceneError;
use crate::layout::GpuNormalMatrix;
use crate::mesh::Mesh;
use crate::program::{DynProgram, Erased, Program};
use crate::shadow::{MAX_SHADOW_MAPS, NO_SHADOW, ShadowUniform, Shadows};
use crate::texture::Texture;
use crate::tone::ToneMapping;
use crate::uniforms::{
    FrameUniforms, InstanceUniforms, LIGHT_DIRECTIONAL, LIGHT_POINT, LIGHT_SPOT, LightUniform,
    MAX_LIGHTS,
};

/// How a camera maps view space to clip space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Projection {
    /// Perspective with a vertical field of view.
    Perspective {
        /// Vertical field of view, in (0°, 180°).
        fov_y: Angle,
        /// Distance of the near plane (> 0).
        near: f32,
        /// Distance of the far plane (> near).
        far: f32,
    },
    /// Orthographic: a box `height` tall, as wide as the aspect ratio says.
    Orthographic {
        /// Height of the view box in world units.
        height: f32,
        /// Distance of the near plane.
        near: f32,
        /// Distance of the far plane (> near).
        far: f32,
    },
}

/// A camera: where it is, how it projects, and the image size it renders.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// World → view transform.
    pub view: Mat4<World, View>,
    /// Camera position in world space (where specular highlights are seen
    /// from).
    pub position: Point3<World>,
    /// View → clip projection parameters.
    pub projection: Projection,
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
}

impl Camera {
    /// A perspective camera at `eye` looking at `target`, +y up, with the
    /// near plane at 0.1 and the far plane at 100 (change them with
    /// [`with_depth_range`](Camera::with_depth_range)).
    ///
    /// ```
    /// use shaders::Camera;
    /// use typed_math::{degs, Point3};
    /// let cam = Camera::look_at(Point3::new(0.0, 0.0, 3.0), Point3::ORIGIN, degs(60.0), 64, 48).unwrap();
    /// assert!(cam.world_to_clip().is_ok());
    /// assert!(Camera::look_at(Point3::ORIGIN, Point3::ORIGIN, degs(60.0), 64, 48).is_err());
    /// ```
    pub fn look_at(
        eye: Point3<World>,
        target: Point3<World>,
        fov_y: Angle,
        width: u32,
        height: u32,
    ) -> Result<Self, SceneError> {
        let view = Mat4::look_at(eye, target, Vec3::Y).ok_or_else(|| {
            SceneError::InvalidCamera(format!(
                "cannot look from {eye:?} at {target:?} with +y up (same point, vertical view or not finite)"
            ))
        })?;
        let camera = Self {
            view,
            position: eye,
            projection: Projection::Perspective {
                fov_y,
                near: 0.1,
                far: 100.0,
            },
            width,
            height,
        };
        camera.world_to_clip()?;
        Ok(camera)
    }

    /// The same camera with other near and far planes.
    pub fn with_depth_range(mut self, near: f32, far: f32) -> Self {
        match &mut self.projection {
            Projection::Perspective {
                near: n, far: f, ..
            }
            | Projection::Orthographic {
                near: n, far: f, ..
            } => {
                (*n, *f) = (near, far);
            }
        }
        self
    }

    /// Width / height.
    pub fn aspect(&self) -> f32 {
        self.width as f32 / self.height as f32
    }

    /// The projection matrix, checked: the viewport within
    /// [`MAX_VIEWPORT_SIDE`](crate::limits::MAX_VIEWPORT_SIDE), the
    /// parameters in range, and the matrix finite and invertible.
    pub fn view_to_clip(&self) -> Result<Mat4<View, Clip>, SceneError> {
        if self.width == 0 || self.height == 0 {
            return Err(SceneError::EmptyViewport {
                width: self.width,
                height: self.height,
            });
        }
        let max = crate::limits::MAX_VIEWPORT_SIDE;
        if self.width > max || self.height > max {
            return Err(SceneError::ViewportTooLarge {
                width: self.width,
                height: self.height,
                max,
            });
        }
        let aspect = self.aspect();
        let proj = match self.projection {
            Projection::Perspective { fov_y, near, far } => Mat4::perspective(fov_y, aspect, near, far)
                .ok_or_else(|| {
                    SceneError::InvalidCamera(format!(
                        "perspective needs 0° < fov < 180°, 0 < near < far and a matrix that is finite and not singular in f32 (got fov {fov_y:?}, near {near}, far {far})"
                    ))
                }),
            Projection::Orthographic { height, near, far } => {
                let (h, w) = (0.5 * height, 0.5 * height * aspect);
                Mat4::orthographic(-w, w, -h, h, near, far).filter(|_| height > 0.0).ok_or_else(|| {
                    SceneError::InvalidCamera(format!(
                        "orthographic needs height > 0, near < far and a matrix that is finite and not singular in f32 (got height {height}, near {near}, far {far})"
                    ))
                })
            }
        }?;
        // Parameters in range can still be too extreme for f32 (a fov of
        // 1e-39 rad, a height of 1e-40): such a matrix maps everything to
        // infinity or onto a plane, and nothing would be drawn.
        if proj.try_inverse().is_none() {
            return Err(SceneError::InvalidCamera(format!(
                "the projection matrix is not finite or is singular: {:?} at aspect {aspect} is too extreme for f32",
                self.projection
            )));
        }
        Ok(proj)
    }

    /// World → clip: projection after view, checked like
    /// [`view_to_clip`](Camera::view_to_clip); the product must be finite
    /// and invertible too.
    pub fn world_to_clip(&self) -> Result<Mat4<World, Clip>, SceneError> {
        if !self.view.is_finite() || !self.position.is_finite() {
            return Err(SceneError::InvalidCamera(
                "view transform is not finite".into(),
            ));
        }
        // `position` must be where `view` puts the eye (it drives specular).
        let eye = self
            .view
            .try_inverse()
            .map(|inv| inv * Point3::<View>::ORIGIN)
            .ok_or_else(|| SceneError::InvalidCamera("view transform is singular".into()))?;
        let tolerance = 1e-3 * (1.0 + self.position.to_vec().length());
        let gap = eye.distance(self.position);
        if gap.is_nan() || gap > tolerance {
            return Err(SceneError::InvalidCamera(format!(
                "position {:?} is not where the view transform puts the eye ({eye:?})",
                self.position
            )));
        }
        let world_to_clip = self.view.then(self.view_to_clip()?);
        if world_to_clip.try_inverse().is_none() {
            return Err(SceneError::InvalidCamera(
                "view and projection together give a non-finite or singular matrix (too extreme for f32)".into(),
            ));
        }
        Ok(world_to_clip)
    }
}

/// A light source in world space. Colours are linear; `intensity` scales
/// them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Light {
    /// Parallel light from infinitely far away (the sun).
    Directional {
        /// The direction the light travels.
        direction: Dir3<World>,
        /// Linear colour.
        color: Color<LinearRgb>,
        /// Scale of `color`.
        intensity: f32,
    },
    /// Light radiating from a point, falling off as `1 / (1 + d²)`.
    Point {
        /// Where the light is.
        position: Point3<World>,
        /// Linear colour.
        color: Color<LinearRgb>,
        /// Scale of `color`.
        intensity: f32,
    },
    /// A point light shining into a cone: falling off as `1 / (1 + d²)`
    /// like a point light, full within `inner_angle` of `direction`, none
    /// beyond `outer_angle`, linear in the cosine in between.
    Spot {
        /// Where the light is.
        position: Point3<World>,
        /// The direction it shines.
        direction: Dir3<World>,
        /// Half-angle of the fully lit cone, in `[0, outer_angle]`.
        inner_angle: Angle,
        /// Half-angle of the cone, in `(0°, 85°]` (its shadow map is a
        /// perspective of twice this field of view).
        outer_angle: Angle,
        /// Linear colour.
        color: Color<LinearRgb>,
        /// Scale of `color`.
        intensity: f32,
    },
}

/// The spot and shadow fields of a light that is not a spot light and has
/// no shadow map.
const NOT_SPOT: LightUniform = LightUniform {
    position: Point3::ORIGIN,
    kind: LIGHT_DIRECTIONAL,
    to_light: Vec3::ZERO,
    intensity: 0.0,
    color: Color::<LinearRgb>::BLACK,
    _pad: 0.0,
    spot_cos_outer: -1.0,
    spot_cos_inner: -1.0,
    shadow: NO_SHADOW,
    _pad_spot: 0.0,
};

/// Largest half-angle of a spot light's cone.
pub const MAX_SPOT_ANGLE_DEGS: f32 = 85.0;

impl Light {
    /// The light as the shaders see it (no shadow map yet).
    fn uniform(&self) -> LightUniform {
        match *self {
            Light::Directional {
                direction,
                color,
                intensity,
            } => LightUniform {
                position: Point3::ORIGIN,
                kind: LIGHT_DIRECTIONAL,
                to_light: -direction.to_vec(),
                intensity,
                color,
                _pad: 0.0,
                ..NOT_SPOT
            },
            Light::Point {
                position,
                color,
                intensity,
            } => LightUniform {
                position,
                kind: LIGHT_POINT,
                to_light: Vec3::ZERO,
                intensity,
                color,
                _pad: 0.0,
                ..NOT_SPOT
            },
            Light::Spot {
                position,
                direction,
                inner_angle,
                outer_angle,
                color,
                intensity,
            } => LightUniform {
                position,
                kind: LIGHT_SPOT,
                to_light: -direction.to_vec(),
                intensity,
                color,
                _pad: 0.0,
                spot_cos_outer: outer_angle.cos(),
                spot_cos_inner: inner_angle.cos(),
                shadow: NO_SHADOW,
                _pad_spot: 0.0,
            },
        }
    }
    fn is_valid(&self) -> bool {
        let (color, intensity, pos_ok) = match *self {
            Light::Directional {
                color,
                intensity,
                direction,
            } => (color, intensity, direction.is_finite()),
            Light::Point {
                color,
                intensity,
                position,
            } => (color, intensity, position.is_finite()),
            Light::Spot {
                position,
                direction,
                inner_angle,
                outer_angle,
                color,
                intensity,
            } => {
                let (inner, outer) = (inner_angle.as_degs(), outer_angle.as_degs());
                let cone =
                    inner >= 0.0 && inner <= outer && outer > 0.0 && outer <= MAX_SPOT_ANGLE_DEGS;
                (
                    color,
                    intensity,
                    position.is_finite() && direction.is_finite() && cone,
                )
            }
        };
        let c = color.to_array();
        pos_ok
            && intensity.is_finite()
            && intensity >= 0.0
            && c.iter().all(|v| v.is_finite() && *v >= 0.0)
    }
}

/// Which shading model draws a material. Formulas in [`crate::shading`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Shading {
    /// Base colour × vertex colour, no lighting.
    Unlit,
    /// Diffuse (Lambert) lighting of base colour × vertex colour.
    Lambert,
    /// Lambert plus Blinn–Phong specular highlights.
    BlinnPhong,
    /// Lambert lighting of the texture colour × base colour.
    Textured,
    /// The world-space normal as a colour (`n · 0.5 + 0.5`).
    Normals,
    /// Fragment depth in [0, 1] as grey.
    Depth,
    /// Unlit texture × base colour × vertex colour, for sprites (see
    /// [`crate::sprites`]).
    Sprite,
}

impl Shading {
    /// Every shading model, for iteration in tests and pipeline caches.
    pub const ALL: [Shading; 7] = [
        Self::Unlit,
        Self::Lambert,
        Self::BlinnPhong,
        Self::Textured,
        Self::Normals,
        Self::Depth,
        Self::Sprite,
    ];
}

/// How a fragment's colour combines with the colour already in the target,
/// in linear space.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Blend {
    /// Overwrite.
    #[default]
    Replace,
    /// Straight-alpha "over": `src · a + dst · (1 − a)`.
    AlphaOver,
    /// `src · a + dst`.
    Additive,
}

impl Blend {
    /// Whether fragments drawn with this blend mode write depth: opaque
    /// surfaces do, blended ones only test against it (both backends follow
    /// this rule).
    pub fn writes_depth(self) -> bool {
        matches!(self, Blend::Replace)
    }
}

/// The surface properties of an instance: the shader [`Program`] that
/// draws it with its uniform block and textures, the standard material
/// inputs the built-in models read (base colour, specular, shininess), and
/// the blend mode.
///
/// Built-in models come from [`Material::new`] and [`Material::textured`],
/// user programs (see [`writing_shaders`](crate::writing_shaders)) from
/// [`Material::custom`].
#[derive(Clone)]
pub struct Material {
    program: Arc<dyn DynProgram>,
    builtin: Option<Shading>,
    params: Arc<[u8]>,
    /// Base colour (linear, straight alpha).
    pub base_color: Color<LinearRgba>,
    /// Specular colour for Blinn–Phong.
    pub specular: Color<LinearRgb>,
    /// Blinn–Phong exponent.
    pub shininess: f32,
    /// The program's textures, in its binding order (the albedo texture for
    /// [`Shading::Textured`]).
    pub textures: Vec<Arc<Texture>>,
    /// Blending with what is already drawn.
    pub blend: Blend,
    /// Drawn behind everything (see [`behind_everything`](Material::behind_everything)).
    background: bool,
}

impl std::fmt::Debug for Material {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Material")
            .field("program", &self.program.name())
            .field("params", &self.params.len())
            .field("base_color", &self.base_color)
            .field("specular", &self.specular)
            .field("shininess", &self.shininess)
            .field("textures", &self.textures)
            .field("blend", &self.blend)
            .finish()
    }
}

impl Material {
    /// A material of `shading` with base colour `color` and defaults
    /// elsewhere (white specular, shininess 32, no texture, no blending).
    pub fn new(shading: Shading, color: Color<LinearRgba>) -> Self {
        Self {
            program: shading.program(),
            builtin: Some(shading),
            params: Arc::from(&[][..]),
            base_color: color,
            specular: Color::<LinearRgb>::WHITE,
            shininess: 32.0,
            textures: Vec::new(),
            blend: Blend::Replace,
            background: false,
        }
    }
    /// A textured material.
    pub fn textured(texture: Arc<Texture>) -> Self {
        Self::new(Shading::Textured, Color::<LinearRgba>::WHITE).with_texture(texture)
    }
    /// A material drawn by the user program `P` with uniform block `params`
    /// (white base colour, no textures, no blending; add textures with
    /// [`with_texture`](Material::with_texture)).
    pub fn custom<P: Program>(params: P::Params) -> Self {
        Self {
            program: Erased::<P>::shared(),
            builtin: None,
            params: Arc::from(bytemuck::bytes_of(&params)),
            base_color: Color::<LinearRgba>::WHITE,
            specular: Color::<LinearRgb>::WHITE,
            shininess: 32.0,
            textures: Vec::new(),
            blend: Blend::Replace,
            background: false,
        }
    }
    /// The built-in model, if this material uses one.
    pub fn shading(&self) -> Option<Shading> {
        self.builtin
    }
    /// The program that draws this material.
    pub fn program(&self) -> &Arc<dyn DynProgram> {
        &self.program
    }
    /// The bytes of the program's uniform block.
    pub fn params_bytes(&self) -> &[u8] {
        &self.params
    }
    /// The same material with `texture` bound after the textures it has.
    pub fn with_texture(mut self, texture: Arc<Texture>) -> Self {
        self.textures.push(texture);
        self
    }
    /// Finite, non-negative colours and shininess.
    fn is_valid(&self) -> bool {
        let ok = |v: f32| v.is_finite() && v >= 0.0;
        self.base_color.to_array().into_iter().all(ok)
            && self.specular.to_array().into_iter().all(ok)
            && ok(self.shininess)
            && self.params.len() == self.program.params_size()
    }
    /// How this material is drawn: back faces culled, counter-clockwise
    /// front faces, depth test `Less`, depth written unless blended. Both
    /// backends take their fixed-function state from here.
    pub fn raster_state(&self) -> crate::RasterState {
        crate::RasterState {
            cull: crate::CullMode::Back,
            front_face: crate::FrontFace::Ccw,
            depth_compare: if self.background {
                crate::DepthCompare::LessEqual
            } else {
                crate::DepthCompare::Less
            },
            depth_write: self.blend.writes_depth() && !self.background,
            blend: self.blend,
        }
    }
    /// The same material drawn behind everything, as a sky is: depth test
    /// `LessEqual` and no depth write, so a program that puts its fragments
    /// on the far plane (clip `z = w`, depth 1) covers only pixels nothing
    /// opaque has been drawn to, whatever its place among the instances
    /// (draw it before blended instances, which write no depth).
    pub fn behind_everything(mut self) -> Self {
        self.background = true;
        self
    }
    /// The same material with another blend mode.
    pub fn with_blend(mut self, blend: Blend) -> Self {
        self.blend = blend;
        self
    }
}

/// One placed copy of a mesh.
#[derive(Clone, Debug)]
pub struct Instance {
    /// The geometry, shared between instances and frames.
    pub mesh: Arc<Mesh>,
    /// Model → world placement.
    pub transform: Mat4<Model, World>,
    /// Surface properties.
    pub material: Material,
}

/// Everything needed to render one image.
///
/// ```
/// use std::sync::Arc;
/// use shaders::{generate, Camera, Instance, Light, Material, Scene, Shading};
/// use typed_math::{degs, Color, Dir3, LinearRgb, LinearRgba, Mat4, Point3, Vec3};
///
/// let mut scene = Scene::new(Camera::look_at(Point3::new(0.0, 1.0, 4.0), Point3::ORIGIN, degs(45.0), 320, 240).unwrap());
/// scene.add_light(Light::Directional {
///     direction: Dir3::new(Vec3::new(-1.0, -1.0, -1.0)).unwrap(),
///     color: Color::<LinearRgb>::WHITE,
///     intensity: 1.0,
/// });
/// scene.add(Instance {
///     mesh: Arc::new(generate::uv_sphere(1.0, 32, 16).unwrap()),
///     transform: Mat4::IDENTITY,
///     material: Material::new(Shading::Lambert, Color::<LinearRgba>::new(0.8, 0.2, 0.2, 1.0)),
/// });
/// assert!(scene.validate().is_ok());
/// ```
#[derive(Clone, Debug)]
pub struct Scene {
    /// The camera.
    pub camera: Camera,
    /// The objects, drawn in order.
    pub instances: Vec<Instance>,
    /// At most [`MAX_LIGHTS`] lights.
    pub lights: Vec<Light>,
    /// Ambient light added to every lit surface.
    pub ambient: Color<LinearRgb>,
    /// The colour the image is cleared to (linear, straight alpha); the
    /// tone curve applies to it as to every fragment.
    pub clear_color: Color<LinearRgba>,
    /// The tone curve applied in linear light before sRGB encoding
    /// ([`crate::tone`]); [`ToneMapping::None`] by default.
    pub tone_mapping: ToneMapping,
    /// Exposure in EV (stops): colours are scaled by `2^exposure` before
    /// the tone curve; finite, within ±[`MAX_EXPOSURE_EV`](crate::tone::MAX_EXPOSURE_EV);
    /// 0 by default.
    pub exposure: f32,
    /// Which lights cast shadows ([`crate::shadow`]); none by default.
    pub shadows: Shadows,
    /// Samples per pixel: 1, or 4 for 4× multisampling with the Vulkan
    /// standard sample locations (coverage and depth per sample, one
    /// fragment shaded per pixel and triangle, resolved in linear light).
    /// Other counts are [`SceneError::InvalidSamples`].
    pub samples: u32,
}

impl Scene {
    /// An empty scene seen by `camera`: no lights, dim ambient light, black
    /// opaque background.
    pub fn new(camera: Camera) -> Self {
        Self {
            camera,
            instances: Vec::new(),
            lights: Vec::new(),
            ambient: Color::<LinearRgb>::new(0.05, 0.05, 0.05),
            clear_color: Color::<LinearRgba>::new(0.0, 0.0, 0.0, 1.0),
            tone_mapping: ToneMapping::None,
            exposure: 0.0,
            shadows: Shadows::default(),
            samples: 1,
        }
    }
    /// Adds an instance.
    pub fn add(&mut self, instance: Instance) -> &mut Self {
        self.instances.push(instance);
        self
    }
    /// Adds a light.
    pub fn add_light(&mut self, light: Light) -> &mut Self {
        self.lights.push(light);
        self
    }
    /// Adds a light that casts shadows (a directional or spot light; see
    /// [`Shadows`]).
    pub fn add_shadowed_light(&mut self, light: Light) -> &mut Self {
        self.shadows.lights.push(self.lights.len());
        self.lights.push(light);
        self
    }

    /// Checks everything a backend relies on: the camera (see
    /// [`Camera::world_to_clip`]: a viewport within the
    /// [limits](crate::limits), a finite and invertible view and
    /// projection), colours, lights, transforms and materials.
    pub fn validate(&self) -> Result<(), SceneError> {
        self.camera.world_to_clip()?;
        if !matches!(self.samples, 1 | 4) {
            return Err(SceneError::InvalidSamples {
                samples: self.samples,
            });
        }
        let ok = |c: &[f32]| c.iter().all(|v| v.is_finite() && *v >= 0.0);
        if !ok(&self.ambient.to_array()) {
            return Err(SceneError::InvalidColor { what: "ambient" });
        }
        if !ok(&self.clear_color.to_array()) {
            return Err(SceneError::InvalidColor {
                what: "clear_color",
            });
        }
        crate::tone::exposure_scale(self.exposure)?;
        if self.lights.len() > MAX_LIGHTS {
            return Err(SceneError::TooManyLights {
                count: self.lights.len(),
                max: MAX_LIGHTS,
            });
        }
        if let Some(light) = self.lights.iter().position(|l| !l.is_valid()) {
            return Err(SceneError::InvalidLight { light });
        }
        self.shadows.validate(&self.lights)?;
        for (i, inst) in self.instances.iter().enumerate() {
            if inst.transform.normal_matrix().is_none() || !inst.transform.is_finite() {
                return Err(SceneError::InvalidTransform { instance: i });
            }
            if !inst.material.is_valid() {
                return Err(SceneError::InvalidMaterial { instance: i });
            }
            let program = &inst.material.program;
            if program.texture_count() > crate::program::MAX_TEXTURES
                || program.params_size() > crate::program::MAX_PARAMS_SIZE
            {
                return Err(SceneError::ProgramTooLarge {
                    instance: i,
                    program: program.name(),
                    textures: program.texture_count(),
                    params_size: program.params_size(),
                });
            }
            let (expected, got) = (program.texture_count(), inst.material.textures.len());
            if got != expected {
                return Err(SceneError::TextureCount {
                    instance: i,
                    program: inst.material.program.name(),
                    expected,
                    got,
                });
            }
            let kinds = program.texture_kinds();
            if let Some(slot) = (0..got).find(|&k| {
                let cube = crate::cubemap::slot_kind(kinds, k) == crate::cubemap::TextureKind::Cube;
                inst.material.textures[k].cube().is_some() != cube
            }) {
                return Err(SceneError::TextureKind {
                    instance: i,
                    program: program.name(),
                    slot,
                    expected: crate::cubemap::slot_kind(kinds, slot),
                });
            }
        }
        Ok(())
    }

    /// The per-frame uniforms (validates the scene).
    pub fn frame_uniforms(&self) -> Result<FrameUniforms, SceneError> {
        self.validate()?;
        let mut lights = [<LightUniform as bytemuck::Zeroable>::zeroed(); MAX_LIGHTS];
        for (slot, light) in lights.iter_mut().zip(&self.lights) {
            *slot = light.uniform();
        }
        // Shadow maps, packed: the map of `self.shadows.lights[k]` is entry
        // `shadow_count` if its light camera could be built.
        let mut shadows = [<ShadowUniform as bytemuck::Zeroable>::zeroed(); MAX_SHADOW_MAPS];
        let mut shadow_count = 0u32;
        if !self.shadows.lights.is_empty() {
            let bounds = crate::shadow::caster_bounds(&self.instances);
            for &i in &self.shadows.lights {
                if let Some(u) =
                    crate::shadow::shadow_uniform(&self.lights[i], &bounds, &self.shadows)
                {
                    shadows[shadow_count as usize] = u;
                    lights[i].shadow = shadow_count;
                    shadow_count += 1;
                }
            }
        }
        Ok(FrameUniforms {
            world_to_clip: self.camera.world_to_clip()?,
            camera_position: self.camera.position,
            light_count: self.lights.len() as u32,
            ambient: self.ambient,
            _pad: 0.0,
            lights,
            exposure_scale: crate::tone::exposure_scale(self.exposure)?,
            tone_mapping: self.tone_mapping.code(),
            light_kinds: lights[..self.lights.len().min(MAX_LIGHTS)]
                .iter()
                .fold(0, |kinds, l| kinds | 1u32.checked_shl(l.kind).unwrap_or(0)),
            _pad_tone1: 0.0,
            shadow_count,
            _pad_shadow0: 0.0,
            _pad_shadow1: 0.0,
            _pad_shadow2: 0.0,
            shadows,
        })
    }
    /// The uniforms of every instance under `world_to_clip`, in order.
    pub fn instance_uniforms(
        &self,
        world_to_clip: Mat4<World, Clip>,
    ) -> Result<Vec<InstanceUniforms>, SceneError> {
        self.instances
            .iter()
            .enumerate()
            .map(|(index, inst)| {
                let normal = inst
                    .transform
                    .normal_matrix()
                    .ok_or(SceneError::InvalidTransform { instance: index })?;
                let m = &inst.material;
                Ok(InstanceUniforms {
                    model_to_clip: inst.transform.then(world_to_clip),
                    model_to_world: inst.transform,
                    normal_matrix: GpuNormalMatrix::from(normal),
                    base_color: m.base_color,
                    specular: m.specular,
                    shininess: m.shininess,
                })
            })
            .collect()
    }
}
