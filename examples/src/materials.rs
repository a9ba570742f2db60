//! Three materials written outside the `shaders` crate, each once, in the
//! shader subset: both backends render them unchanged, and each module is
//! `#![wide]`, so the CPU backend shades them eight fragments at a time
//! with the scalar code's bits (`tests/materials.rs` checks every lane).
//!
//! - [`toon`]: banded diffuse light with a rim light;
//! - [`wood`]: a procedural ring pattern computed in the shader, no texture;
//! - [`wave`]: a plane deformed in the vertex stage by a travelling wave,
//!   driven by a time uniform.
//!
//! [`scene`] builds the named scenes that show them (also rendered by the
//! cross-backend tests and `custom_material`).

use std::sync::Arc;

use shaders::{Camera, Instance, Light, Material, RenderError, Scene, generate};
use typed_math::{Dir3, Mat4, Model, Point3, Vec3, World, degs, linear_rgb, linear_rgba};

/// Toon shading: the diffuse light quantized into bands, plus a rim light
/// where the surface turns away from the eye.
pub mod toon {
    use shaders::shader_ops::prelude::*;
    use shaders::{FrameUniforms, InstanceUniforms, Vertex};
    use typed_math::{ClipPoint, Color, LinearRgb, LinearRgba, Normal3, Point3, World};

    shaders::wgsl_struct! {
        /// The toon material's uniform block.
        pub struct ToonParams {
            /// Surface colour (linear).
            pub base: Color<LinearRgba>,
            /// Colour of the rim light.
            pub rim_color: Color<LinearRgb>,
            /// Number of diffuse bands (≥ 1).
            pub bands: f32,
            /// Sharpness of the rim: higher is thinner.
            pub rim_power: f32,
            /// Explicit padding to WGSL's 16-byte struct size.
            pub _pad0: f32,
            /// Explicit padding.
            pub _pad1: f32,
            /// Explicit padding.
            pub _pad2: f32,
        }
    }

    shaders::shader! {
        #![uses(shaders::shading::lighting)]
        #![wide]
        use shaders::shading::lighting::{Lighting, light_surface, safe_normalize, unit_normal};

        shaders::varyings! {
            /// Where the surface is and which way it faces.
            pub struct ToonVaryings {
                /// World-space position.
                pub world_position: Point3<World>,
                /// Interpolated world-space normal.
                pub world_normal: Normal3<World>,
            }
        }

        /// Position and normal to world space.
        #[vertex]
        pub fn vertex(instance: &InstanceUniforms, v: Vertex) -> (ClipPoint, ToonVaryings) {
            let out = ToonVaryings {
                world_position: instance.model_to_world.transform_point(v.position),
                world_normal: instance.normal_matrix * v.normal,
            };
            (instance.model_to_clip.project(v.position), out)
        }

        /// Banded diffuse light plus a rim.
        #[fragment]
        pub fn fragment(
            frame: &FrameUniforms,
            instance: &InstanceUniforms,
            material: &ToonParams,
            v: ToonVaryings,
        ) -> Color<LinearRgba> {
            let n = unit_normal(v.world_normal);
            let light: Lighting = light_surface(frame, instance, v.world_position, n, false);
            let level = (light.diffuse.r() + light.diffuse.g() + light.diffuse.b()) / 3.0;
            // Bands with a narrow smooth step between them (a tenth of a
            // band): no aliasing at the band edges, and no jump of a whole
            // band where two renderers round a value on an edge differently.
            let bands = material.bands.max(1.0);
            let x = level * bands;
            let step = x.floor();
            let t = ((x - step - 0.9) / 0.1).clamp(0.0, 1.0);
            let banded = (step + t * t * (3.0 - 2.0 * t)) / bands;
            let to_eye = safe_normalize(frame.camera_position - v.world_position);
            let facing = n.dot(to_eye).max(0.0);
            let rim = (1.0 - facing).powf(material.rim_power);
            let lit = material.base.without_alpha() * (frame.ambient + Color::<LinearRgb>::WHITE * banded);
            (lit + material.rim_color * rim).with_alpha(material.base.a())
        }
    }
}

/// A procedural wood material: rings around the model's y axis, computed
/// from the model-space position in the fragment stage, lit by Lambert.
pub mod wood {
    use shaders::shader_ops::prelude::*;
    use shaders::{FrameUniforms, InstanceUniforms, Vertex};
    use typed_math::{ClipPoint, Color, LinearRgb, LinearRgba, Model, Normal3, Point3, World};

    shaders::wgsl_struct! {
        /// The wood material's uniform block.
        pub struct WoodParams {
            /// Colour between the rings.
            pub light: Color<LinearRgb>,
            /// Rings per model unit of radius.
            pub rings: f32,
            /// Colour of the rings.
            pub dark: Color<LinearRgb>,
            /// How much the rings wobble along y.
            pub wobble: f32,
        }
    }

    shaders::shader! {
        #![uses(shaders::shading::lighting)]
        #![wide]
        use shaders::shading::lighting::{light_surface, unit_normal};

        shaders::varyings! {
            /// Model-space position (the pattern is fixed to the object) and
            /// the world-space surface for lighting.
            pub struct WoodVaryings {
                /// Model-space position.
                pub model_position: Point3<Model>,
                /// World-space position.
                pub world_position: Point3<World>,
                /// Interpolated world-space normal.
                pub world_normal: Normal3<World>,
            }
        }

        /// Keeps the model-space position for the pattern.
        #[vertex]
        pub fn vertex(instance: &InstanceUniforms, v: Vertex) -> (ClipPoint, WoodVaryings) {
            let out = WoodVaryings {
                model_position: v.position,
                world_position: instance.model_to_world.transform_point(v.position),
                world_normal: instance.normal_matrix * v.normal,
            };
            (instance.model_to_clip.project(v.position), out)
        }

        /// Rings from the distance to the y axis, a smooth triangle wave
        /// between the two colours, lit by the scene's lights.
        #[fragment]
        pub fn fragment(
            frame: &FrameUniforms,
            instance: &InstanceUniforms,
            material: &WoodParams,
            v: WoodVaryings,
        ) -> Color<LinearRgba> {
            let p = v.model_position;
            let radius = (p.x() * p.x() + p.z() * p.z()).sqrt();
            let r = radius * material.rings + (p.y() * 3.0).sin() * material.wobble;
            let saw = r - r.floor();
            let band = (saw * 2.0 - 1.0).abs();
            let grain = band * band * (3.0 - 2.0 * band);
            let albedo = typed_math::lerp(material.dark, material.light, grain);
            let n = unit_normal(v.world_normal);
            let light = light_surface(frame, instance, v.world_position, n, false);
            (albedo * (frame.ambient + light.diffuse)).with_alpha(1.0)
        }
    }
}

/// A travelling wave deforming a plane in the vertex stage: height
/// `amplitude · sin(k·(x + z/2) − ω·time)`, normals from its slope; lit with
/// Blinn–Phong highlights.
pub mod wave {
    use shaders::shader_ops::prelude::*;
    use shaders::{FrameUniforms, InstanceUniforms, Vertex};
    use typed_math::{ClipPoint, Color, LinearRgb, LinearRgba, Normal3, Point3, Vec3, World};

    shaders::wgsl_struct! {
        /// The wave material's uniform block.
        pub struct WaveParams {
            /// Water colour.
            pub color: Color<LinearRgb>,
            /// Seconds since the start of the animation.
            pub time: f32,
            /// Height of the crests, in model units.
            pub amplitude: f32,
            /// Wave number k (radians per model unit).
            pub wave_number: f32,
            /// Angular speed ω (radians per second).
            pub speed: f32,
            /// Explicit padding to WGSL's 16-byte struct size.
            pub _pad: f32,
        }
    }

    shaders::shader! {
        #![uses(shaders::shading::lighting)]
        #![wide]
        use shaders::shading::lighting::{light_surface, unit_normal};

        shaders::varyings! {
            /// The displaced surface in world space.
            pub struct WaveVaryings {
                /// World-space position.
                pub world_position: Point3<World>,
                /// World-space normal of the displaced surface.
                pub world_normal: Normal3<World>,
            }
        }

        /// Displaces the vertex along +y and tilts its normal by the slope.
        #[vertex]
        pub fn vertex(
            instance: &InstanceUniforms,
            material: &WaveParams,
            v: Vertex,
        ) -> (ClipPoint, WaveVaryings) {
            let k = material.wave_number;
            let phase = (v.position.x() + 0.5 * v.position.z()) * k - material.speed * material.time;
            let height = material.amplitude * phase.sin();
            let slope = material.amplitude * k * phase.cos();
            let displaced = v.position + Vec3::new(0.0, height, 0.0);
            let normal = Normal3::new(-slope, 1.0, -0.5 * slope);
            let out = WaveVaryings {
                world_position: instance.model_to_world.transform_point(displaced),
                world_normal: instance.normal_matrix * normal,
            };
            (instance.model_to_clip.project(displaced), out)
        }

        /// Diffuse and specular light on the water colour.
        #[fragment]
        pub fn fragment(
            frame: &FrameUniforms,
            instance: &InstanceUniforms,
            material: &WaveParams,
            v: WaveVaryings,
        ) -> Color<LinearRgba> {
            let n = unit_normal(v.world_normal);
            let light = light_surface(frame, instance, v.world_position, n, true);
            let rgb = material.color * (frame.ambient + light.diffuse)
                + instance.specular * light.specular;
            rgb.with_alpha(1.0)
        }
    }
}

/// The names of the custom-material scenes.
pub const SCENES: [&str; 3] = ["toon_material", "wood_material", "wave_material"];

/// The named custom-material scene at `width × height`, with the wave at
/// `time` seconds; `None` for an unknown name.
pub fn scene(name: &str, width: u32, height: u32, time: f32) -> Option<Result<Scene, RenderError>> {
    Some(match name {
        "toon_material" => toon_scene(width, height),
        "wood_material" => wood_scene(width, height),
        "wave_material" => wave_scene(width, height, time),
        _ => return None,
    })
}

fn mesh_err(e: shaders::MeshError) -> RenderError {
    RenderError::Backend {
        backend: "scene",
        message: e.to_string(),
    }
}

fn lit_scene(eye: Point3<World>, width: u32, height: u32) -> Result<Scene, RenderError> {
    let camera = Camera::look_at(eye, Point3::ORIGIN, degs(45.0), width, height)?;
    let mut scene = Scene::new(camera);
    scene.clear_color = linear_rgba(0.02, 0.02, 0.03, 1.0);
    scene.add_light(Light::Directional {
        direction: Dir3::new(Vec3::new(-0.5, -1.0, -0.6)).expect("non-zero"),
        color: linear_rgb(1.0, 0.95, 0.9),
        intensity: 1.0,
    });
    Ok(scene)
}

/// A torus and a sphere in toon shading with blue and orange rims.
pub fn toon_scene(width: u32, height: u32) -> Result<Scene, RenderError> {
    let mut scene = lit_scene(Point3::new(0.0, 1.2, 4.0), width, height)?;
    let torus = Arc::new(generate::torus(0.8, 0.3, 48, 24).map_err(mesh_err)?);
    let sphere = Arc::new(generate::uv_sphere(0.55, 32, 16).map_err(mesh_err)?);
    let toon = |base, rim| {
        Material::custom::<toon::Shader>(toon::ToonParams {
            base,
            rim_color: rim,
            bands: 4.0,
            rim_power: 3.0,
            _pad0: 0.0,
            _pad1: 0.0,
            _pad2: 0.0,
        })
    };
    let left: Mat4<Model, World> =
        Mat4::rotate_x(degs(60.0)).then_translate(Vec3::new(-0.9, 0.0, 0.0));
    scene.add(Instance {
        mesh: torus,
        transform: left,
        material: toon(linear_rgba(0.9, 0.35, 0.2, 1.0), linear_rgb(0.3, 0.5, 1.0)),
    });
    scene.add(Instance {
        mesh: sphere,
        transform: Mat4::translate(Vec3::new(1.0, 0.0, 0.0)),
        material: toon(linear_rgba(0.25, 0.6, 0.9, 1.0), linear_rgb(1.0, 0.6, 0.2)),
    });
    Ok(scene)
}

/// A wooden cylinder and a wooden sphere, patterned in the shader.
pub fn wood_scene(width: u32, height: u32) -> Result<Scene, RenderError> {
    let mut scene = lit_scene(Point3::new(0.0, 1.5, 3.8), width, height)?;
    let params = wood::WoodParams {
        light: linear_rgb(0.75, 0.5, 0.28),
        rings: 9.0,
        dark: linear_rgb(0.35, 0.18, 0.07),
        wobble: 0.35,
    };
    let cylinder = Arc::new(generate::cylinder(0.6, 1.4, 48).map_err(mesh_err)?);
    let sphere = Arc::new(generate::uv_sphere(0.6, 40, 20).map_err(mesh_err)?);
    scene.add(Instance {
        mesh: cylinder,
        transform: Mat4::translate(Vec3::new(-0.8, 0.0, 0.0)),
        material: Material::custom::<wood::Shader>(params),
    });
    scene.add(Instance {
        mesh: sphere,
        transform: Mat4::rotate_z(degs(70.0)).then_translate(Vec3::new(0.9, 0.0, 0.0)),
        material: Material::custom::<wood::Shader>(wood::WoodParams {
            rings: 6.0,
            ..params
        }),
    });
    Ok(scene)
}

/// A 64×64-quad plane under a travelling wave at `time` seconds.
pub fn wave_scene(width: u32, height: u32, time: f32) -> Result<Scene, RenderError> {
    let mut scene = lit_scene(Point3::new(0.0, 2.2, 3.4), width, height)?;
    scene.add_light(Light::Point {
        position: Point3::new(1.0, 1.5, 1.0),
        color: linear_rgb(0.8, 0.9, 1.0),
        intensity: 2.0,
    });
    let plane = Arc::new(generate::plane(4.0, 4.0, 64, 64).map_err(mesh_err)?);
    let mut material = Material::custom::<wave::Shader>(wave::WaveParams {
        color: linear_rgb(0.05, 0.3, 0.45),
        time,
        amplitude: 0.12,
        wave_number: 4.0,
        speed: 2.5,
        _pad: 0.0,
    });
    material.shininess = 48.0;
    material.specular = linear_rgb(0.6, 0.6, 0.6);
    scene.add(Instance {
        mesh: plane,
        transform: Mat4::IDENTITY,
        material,
    });
    Ok(scene)
}
