//! An articulated car built on [`scene_graph`]: a hierarchy of typed
//! frames, animated along a spline path or driven with the keyboard, over
//! a checkered floor.
//!
//! ```text
//! World ─ Car (on the ground, at the rear axle; follows the path or the driver)
//!         ├─ Body (sprung: heave and pitch from a looping keyframe track, lean in turns)
//!         │   └─ Suspension ×4 (keeps each wheel hub on the ground under the leaning body)
//!         │       ├─ Steering (front only: Ackermann angle) ─ Wheel (spin)
//!         │       └─ Wheel (rear: spin)
//!         └─ View (the chase camera)
//! ```
//!
//! The wheels turn at the speed the car moves (their contact points stand
//! still on the floor), the front wheels steer by the path's curvature or
//! the driver's input, and the body rolls out of turns and pitches under
//! acceleration while the wheels stay on the ground.
//!
//! ```
//! use examples::car::{CarDemo, DriveInput};
//! let mut demo = CarDemo::new().unwrap();
//! demo.follow_path(2.5).unwrap();
//! let camera = demo.overview_camera(320, 200).unwrap();
//! let scene = demo.scene(camera).unwrap();
//! assert!(scene.instances.len() > 10);
//! demo.take_wheel();
//! demo.drive(DriveInput { throttle: 1.0, steer: 0.0 }, 0.1).unwrap();
//! assert!(demo.speed() > 0.0);
//! ```

use std::sync::Arc;

use scene_graph::{
    Drawables, Interpolation, Keyframes, NodeHandle, Playback, SceneGraph, SplinePath,
    TransformTrack,
};
use shaders::{Camera, Instance, Light, Material, Mesh, RenderError, Scene, Shading, generate};
use typed_math::{
    Angle, Color, Dir3, LinearRgba, Mat4, Model, Orientation, Point3, Rigid, Rotation, Vec3, View,
    World, degs, frame, linear_rgb, linear_rgba, rads,
};

frame! {
    /// The car as a whole: origin on the ground under the middle of the
    /// rear axle, -z forward, +y up, +x to the right.
    pub struct Car;
    /// The sprung body: origin over the car's, at ride height.
    pub struct Body;
    /// One corner's suspension: origin at the wheel hub, axes the car's.
    pub struct Suspension;
    /// A front hub turned by the steering.
    pub struct Steering;
    /// A wheel: origin at its centre, spinning about its x axis.
    pub struct Wheel;
}

/// Wheel radius (m).
pub const WHEEL_RADIUS: f32 = 0.36;
/// From the rear axle to the front axle (m).
pub const WHEELBASE: f32 = 2.6;
/// Between the left and right wheel centres (m).
pub const TRACK: f32 = 1.9;
/// The largest steering angle of the inner front wheel.
pub const MAX_STEER: Angle = degs(42.0);
/// Speed along the demo path (m/s).
pub const PATH_SPEED: f32 = 4.5;
/// The floor is a square this wide (m); the driven car stays on it.
pub const FLOOR_SIZE: f32 = 44.0;

/// The body's height above the car's origin at rest.
const RIDE_HEIGHT: f32 = 0.62;
/// Driving limits: top speed forwards and backwards (m/s), acceleration
/// and braking (m/s²), how fast the steering turns (per second).
const TOP_SPEED: f32 = 14.0;
const TOP_REVERSE: f32 = 4.0;
const ACCELERATION: f32 = 5.0;
const BRAKING: f32 = 10.0;
const STEER_RATE: Angle = degs(120.0);
/// Body roll per m/s² of lateral acceleration, and pitch per m/s² of
/// longitudinal acceleration.
const ROLL_PER_ACCEL: Angle = degs(0.9);
const PITCH_PER_ACCEL: Angle = degs(0.6);

fn render_err(what: &str, e: impl std::fmt::Display) -> RenderError {
    RenderError::Backend {
        backend: "car",
        message: format!("{what}: {e}"),
    }
}

/// Where a wheel hangs: under a steering hub (front) or straight under its
/// suspension (rear). The wheel's local transform maps into a different
/// frame in each case, so each has its own typed handle.
enum Mount {
    Steered {
        steering: NodeHandle<Steering>,
        wheel: NodeHandle<Wheel>,
    },
    Fixed {
        wheel: NodeHandle<Wheel>,
    },
}

struct Corner {
    suspension: NodeHandle<Suspension>,
    mount: Mount,
    /// The hub, in the car's frame.
    hub: Point3<Car>,
}

/// What the car is doing at one instant: everything the rig needs to set
/// its nodes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CarPose {
    /// The car on the floor.
    pub placement: Rigid<Car, World>,
    /// Curvature of the car's path (1/m, positive turning left): sets the
    /// front wheels' Ackermann angles.
    pub curvature: f32,
    /// Distance the car has rolled (m): sets the body's bounce.
    pub rolled: f32,
    /// Distance each wheel has rolled (m; front left, front right, rear
    /// left, rear right): sets its spin. Wheels on the outside of a turn
    /// roll further.
    pub wheel_rolled: [f32; 4],
    /// Body lean: roll (positive: right side down) and pitch (positive:
    /// nose up).
    pub roll: Angle,
    /// See `roll`.
    pub pitch: Angle,
}

/// The keyboard's say in [`CarDemo::drive`]: both in [-1, 1].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DriveInput {
    /// +1 full throttle, -1 brake, then reverse.
    pub throttle: f32,
    /// +1 full left, -1 full right.
    pub steer: f32,
}

/// A kinematic bicycle model: what the keyboard drives.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Driver {
    position: Point3<World>,
    heading: Angle,
    speed: f32,
    /// The virtual centre wheel's steering angle.
    steer: Angle,
    rolled: f32,
    wheel_rolled: [f32; 4],
    roll: Angle,
    pitch: Angle,
}

/// The car's node graph, its meshes, the demo path and the driver.
pub struct CarDemo {
    graph: SceneGraph,
    drawables: Drawables,
    car: NodeHandle<Car>,
    body: NodeHandle<Body>,
    corners: [Corner; 4],
    camera: NodeHandle<View>,
    path: SplinePath<World>,
    /// Each wheel's rolled distance along one lap of the path, at
    /// `PATH_TABLE` even steps of the car's distance (first entry 0).
    wheel_tables: [Vec<f32>; 4],
    /// Heave and pitch of the body as the car rolls, a looping track
    /// sampled by distance.
    bounce: TransformTrack<Body, Car>,
    driver: Driver,
    floor: Instance,
    pose: CarPose,
}

fn solid(shading: Shading, r: f32, g: f32, b: f32) -> Material {
    Material::new(shading, linear_rgba(r, g, b, 1.0))
}

/// The checkered floor: one quad per cell with its own vertices and
/// colour, so the squares stay sharp under any shading model.
pub fn checkered_floor(size: f32, cells: u32) -> Result<Mesh, RenderError> {
    let cells = cells.clamp(1, 256);
    let step = size / cells as f32;
    let half = size / 2.0;
    let light = linear_rgba(0.78, 0.78, 0.74, 1.0);
    let dark = linear_rgba(0.16, 0.17, 0.2, 1.0);
    let mut positions = Vec::new();
    let mut colors: Vec<Color<LinearRgba>> = Vec::new();
    let mut triangles = Vec::new();
    for i in 0..cells {
        for j in 0..cells {
            let (x0, z0) = (-half + i as f32 * step, -half + j as f32 * step);
            let (x1, z1) = (x0 + step, z0 + step);
            let base = positions.len() as u32;
            positions.extend([
                Point3::new(x0, 0.0, z0),
                Point3::new(x0, 0.0, z1),
                Point3::new(x1, 0.0, z1),
                Point3::new(x1, 0.0, z0),
            ]);
            let c = if (i + j).is_multiple_of(2) {
                light
            } else {
                dark
            };
            colors.extend([c; 4]);
            // Counter-clockwise seen from above.
            triangles.push([base, base + 1, base + 2]);
            triangles.push([base, base + 2, base + 3]);
        }
    }
    Mesh::new(positions, triangles)
        .and_then(|m| m.with_colors(colors))
        .map_err(|e| render_err("floor mesh", e))
}

/// Steps of the per-wheel rolled-distance tables over one lap of the path.
const PATH_TABLE: usize = 4096;

/// The demo path: a closed figure eight over the floor, so the car turns
/// both ways and crosses the middle. Its proportions (height about a
/// third of the width) make the tightest turns at the lobes' shoulders and
/// tips equally tight, about 5 m in radius, within the steering's reach.
fn demo_path() -> Result<SplinePath<World>, RenderError> {
    const POINTS: usize = 24;
    let points: Vec<Point3<World>> = (0..POINTS)
        .map(|k| {
            let u = std::f32::consts::TAU * k as f32 / POINTS as f32;
            Point3::new(18.0 * u.sin(), 0.0, 5.8 * (2.0 * u).sin())
        })
        .collect();
    SplinePath::closed(&points).map_err(|e| render_err("demo path", e))
}

/// A body bounce over one wheel turn's worth of distance (sampled with the
/// rolled distance as its time): heave by Catmull–Rom, pitch by slerp.
fn bounce_track() -> Result<TransformTrack<Body, Car>, RenderError> {
    let period = 2.0 * std::f32::consts::PI * WHEEL_RADIUS;
    let heave = Keyframes::new(
        [0.0, 0.012, -0.008, 0.01, 0.0]
            .into_iter()
            .enumerate()
            .map(|(k, dy)| {
                (
                    period * k as f32 / 4.0,
                    Point3::new(0.0, RIDE_HEIGHT + dy, -WHEELBASE / 2.0),
                )
            }),
        Interpolation::CatmullRom,
    )
    .map_err(|e| render_err("bounce track", e))?;
    let nod = Keyframes::new(
        [0.0, 0.5, -0.4, 0.0].into_iter().enumerate().map(|(k, a)| {
            (
                period * k as f32 / 3.0,
                Orientation::from_rotation(Rotation::x(degs(a))),
            )
        }),
        Interpolation::Linear,
    )
    .map_err(|e| render_err("bounce track", e))?;
    Ok(TransformTrack::new(Playback::Loop)
        .with_translation(heave)
        .with_rotation(nod))
}

impl CarDemo {
    /// Builds the car's graph and meshes, at the start of the demo path.
    pub fn new() -> Result<Self, RenderError> {
        let graph_err = |e| render_err("car graph", e);
        let mesh_err = |e| render_err("car mesh", e);
        let mut graph = SceneGraph::new();
        let mut drawables = Drawables::new();

        let car = graph
            .add_child(graph.root(), Rigid::<Car, World>::IDENTITY)
            .map_err(graph_err)?;
        let body_rest: Rigid<Body, Car> =
            Rigid::translate(Vec3::new(0.0, RIDE_HEIGHT, -WHEELBASE / 2.0));
        let body = graph.add_child(car, body_rest).map_err(graph_err)?;

        let cube = Arc::new(generate::cube(1.0).map_err(mesh_err)?);
        let paint = solid(Shading::BlinnPhong, 0.75, 0.08, 0.06);
        let glass = solid(Shading::BlinnPhong, 0.1, 0.14, 0.2);
        let trim = solid(Shading::Lambert, 0.08, 0.08, 0.09);
        let lamp = solid(Shading::Unlit, 1.0, 0.95, 0.7);
        let tail = solid(Shading::Unlit, 0.9, 0.05, 0.05);
        let boxed = |sx: f32, sy: f32, sz: f32, at: Vec3<Body>| -> Mat4<Model, Body> {
            Mat4::scale(sx, sy, sz).then_translate(at)
        };
        drawables
            .attach(
                body,
                cube.clone(),
                boxed(1.6, 0.42, 4.1, Vec3::new(0.0, 0.05, 0.0)),
                paint.clone(),
            )
            .attach(
                body,
                cube.clone(),
                boxed(1.4, 0.42, 1.9, Vec3::new(0.0, 0.47, 0.35)),
                glass,
            )
            .attach(
                body,
                cube.clone(),
                boxed(1.46, 0.06, 1.7, Vec3::new(0.0, 0.7, 0.35)),
                paint,
            )
            .attach(
                body,
                cube.clone(),
                boxed(1.7, 0.16, 0.2, Vec3::new(0.0, -0.12, -2.08)),
                trim.clone(),
            )
            .attach(
                body,
                cube.clone(),
                boxed(1.7, 0.16, 0.2, Vec3::new(0.0, -0.12, 2.08)),
                trim.clone(),
            );
        for x in [-0.62f32, 0.62] {
            drawables
                .attach(
                    body,
                    cube.clone(),
                    boxed(0.34, 0.12, 0.06, Vec3::new(x, 0.12, -2.06)),
                    lamp.clone(),
                )
                .attach(
                    body,
                    cube.clone(),
                    boxed(0.3, 0.1, 0.06, Vec3::new(x, 0.14, 2.06)),
                    tail.clone(),
                );
        }

        // Wheels: a tyre (a cylinder turned onto the x axis), a hub cap
        // and two crossed spokes that make the spin visible.
        let tyre = Arc::new(generate::cylinder(WHEEL_RADIUS, 0.26, 32).map_err(mesh_err)?);
        let coil = Arc::new(generate::cylinder(0.06, 0.34, 12).map_err(mesh_err)?);
        let rubber = solid(Shading::Lambert, 0.05, 0.05, 0.055);
        let metal = solid(Shading::BlinnPhong, 0.7, 0.7, 0.72);
        let spring = solid(Shading::Lambert, 0.9, 0.75, 0.1);
        let on_axle: Mat4<Model, Wheel> = Mat4::rotate_z(degs(90.0));
        let hubs = [
            Point3::new(-TRACK / 2.0, WHEEL_RADIUS, -WHEELBASE),
            Point3::new(TRACK / 2.0, WHEEL_RADIUS, -WHEELBASE),
            Point3::new(-TRACK / 2.0, WHEEL_RADIUS, 0.0),
            Point3::new(TRACK / 2.0, WHEEL_RADIUS, 0.0),
        ];
        let mut corners = Vec::with_capacity(4);
        for (k, hub) in hubs.into_iter().enumerate() {
            // Outside of the wheel: -x on the left, +x on the right.
            let out = hub.x().signum();
            let suspension = graph
                .add_child(body, Self::hub_mount(hub, body_rest.to_mat4())?)
                .map_err(graph_err)?;
            // An arm from the hub to the body's side and a coil spring
            // rising from it into the body.
            drawables
                .attach(
                    suspension,
                    cube.clone(),
                    Mat4::scale(0.34, 0.07, 0.12).then_translate(Vec3::new(-out * 0.2, 0.0, 0.0)),
                    metal.clone(),
                )
                .attach(
                    suspension,
                    coil.clone(),
                    Mat4::translate(Vec3::new(-out * 0.3, 0.17, 0.0)),
                    spring.clone(),
                );
            let mount = if k < 2 {
                let steering = graph
                    .add_child(suspension, Rigid::<Steering, Suspension>::IDENTITY)
                    .map_err(graph_err)?;
                let wheel = graph
                    .add_child(steering, Rigid::<Wheel, Steering>::IDENTITY)
                    .map_err(graph_err)?;
                Mount::Steered { steering, wheel }
            } else {
                let wheel = graph
                    .add_child(suspension, Rigid::<Wheel, Suspension>::IDENTITY)
                    .map_err(graph_err)?;
                Mount::Fixed { wheel }
            };
            let wheel = match mount {
                Mount::Steered { wheel, .. } | Mount::Fixed { wheel } => wheel,
            };
            drawables
                .attach(wheel, tyre.clone(), on_axle, rubber.clone())
                .attach(
                    wheel,
                    cube.clone(),
                    Mat4::scale(0.3, 0.56, 0.07),
                    metal.clone(),
                )
                .attach(
                    wheel,
                    cube.clone(),
                    Mat4::scale(0.3, 0.07, 0.56),
                    metal.clone(),
                )
                .attach(
                    wheel,
                    cube.clone(),
                    Mat4::scale(0.04, 0.2, 0.2).then_translate(Vec3::new(out * 0.16, 0.0, 0.0)),
                    trim.clone(),
                );
            corners.push(Corner {
                suspension,
                mount,
                hub,
            });
        }
        let corners: [Corner; 4] = corners
            .try_into()
            .map_err(|_| render_err("car graph", "four corners"))?;

        // The chase camera: behind and above, looking at the car's middle.
        let eye = Point3::<Car>::new(0.0, 2.4, 5.5);
        let target = Point3::<Car>::new(0.0, 0.8, -WHEELBASE / 2.0 - 1.0);
        let look = (target - eye)
            .normalize()
            .and_then(|forward| Orientation::looking(forward, Dir3::Y))
            .ok_or_else(|| render_err("chase camera", "degenerate view"))?;
        let camera = graph
            .add_child(car, Rigid::<View, Car>::from_pose(eye, look))
            .map_err(graph_err)?;

        let path = demo_path()?;
        let wheel_tables = Self::wheel_tables(&path, hubs)?;
        let floor = Instance {
            mesh: Arc::new(checkered_floor(FLOOR_SIZE, 22)?),
            transform: Mat4::IDENTITY,
            material: Material::new(Shading::Lambert, linear_rgba(1.0, 1.0, 1.0, 1.0)),
        };
        let start = path
            .pose_at::<Car>(0.0, Dir3::Y)
            .map_err(|e| render_err("demo path", e))?;
        let mut demo = Self {
            graph,
            drawables,
            car,
            body,
            corners,
            camera,
            path,
            wheel_tables,
            bounce: bounce_track()?,
            driver: Driver {
                position: Point3::ORIGIN,
                heading: degs(0.0),
                speed: 0.0,
                steer: degs(0.0),
                rolled: 0.0,
                wheel_rolled: [0.0; 4],
                roll: degs(0.0),
                pitch: degs(0.0),
            },
            floor,
            pose: CarPose {
                placement: start,
                curvature: 0.0,
                rolled: 0.0,
                wheel_rolled: [0.0; 4],
                roll: degs(0.0),
                pitch: degs(0.0),
            },
        };
        demo.follow_path(0.0)?;
        Ok(demo)
    }

    /// The suspension's local transform: the hub where it belongs on the
    /// car (`hub`, axes the car's), seen from the body however the body
    /// leans, i.e. `Suspension → Car` followed by the inverse of
    /// `Body → Car`.
    fn hub_mount(
        hub: Point3<Car>,
        body: Mat4<Body, Car>,
    ) -> Result<Mat4<Suspension, Body>, RenderError> {
        let on_car: Mat4<Suspension, Car> = Mat4::translate(hub - Point3::ORIGIN);
        let car_to_body = body
            .try_inverse()
            .ok_or_else(|| render_err("car body", "singular body transform"))?;
        Ok(on_car.then(car_to_body))
    }

    /// How far each hub travels while the car (its rear axle's middle)
    /// drives one lap of `path`: cumulative distances at `PATH_TABLE` steps.
    fn wheel_tables(
        path: &SplinePath<World>,
        hubs: [Point3<Car>; 4],
    ) -> Result<[Vec<f32>; 4], RenderError> {
        let path_err = |e| render_err("demo path", e);
        let step = path.length() / PATH_TABLE as f32;
        let mut tables: [Vec<f32>; 4] = Default::default();
        let mut previous: Option<[Point3<World>; 4]> = None;
        for k in 0..=PATH_TABLE {
            let pose: Rigid<Car, World> =
                path.pose_at(k as f32 * step, Dir3::Y).map_err(path_err)?;
            let at = hubs.map(|h| pose * h);
            for (i, table) in tables.iter_mut().enumerate() {
                let moved = previous.map_or(0.0, |p| (at[i] - p[i]).length());
                let total = table.last().copied().unwrap_or(0.0);
                table.push(total + moved);
            }
            previous = Some(at);
        }
        Ok(tables)
    }

    /// Each wheel's rolled distance when the car is `distance` along the
    /// path (laps included, wrapped every 64 wheel turns).
    fn wheel_rolled_on_path(&self, distance: f32) -> [f32; 4] {
        let length = self.path.length();
        let laps = (distance / length).floor();
        let within = (distance - laps * length).clamp(0.0, length);
        let x = within / length * PATH_TABLE as f32;
        let k = (x as usize).min(PATH_TABLE - 1);
        let f = x - k as f32;
        let wrap = 2.0 * std::f32::consts::PI * WHEEL_RADIUS * 64.0;
        self.wheel_tables.each_ref().map(|t| {
            let lap = t[PATH_TABLE];
            let here = t[k] + (t[k + 1] - t[k]) * f;
            // `laps * lap` grows without bound; wrap it in f64 first.
            ((f64::from(laps) * f64::from(lap)).rem_euclid(f64::from(wrap)) as f32 + here)
                .rem_euclid(wrap)
        })
    }

    /// Sets every node of the car for `pose`.
    pub fn set_pose(&mut self, pose: CarPose) -> Result<(), RenderError> {
        let graph_err = |e| render_err("car graph", e);
        let g = &mut self.graph;
        g.set_local(self.car, pose.placement).map_err(graph_err)?;
        let bounce = self
            .bounce
            .sample(pose.rolled)
            .map_err(|e| render_err("bounce track", e))?;
        // Lean about the axis through the body's own centre.
        let body: Mat4<Body, Car> = Mat4::rotate_z(-pose.roll)
            .then_rotate_x(pose.pitch)
            .then(bounce);
        g.set_local(self.body, body).map_err(graph_err)?;
        for (corner, rolled) in self.corners.iter().zip(pose.wheel_rolled) {
            // Rolling forwards (-z) turns the wheel's top forwards: a
            // negative turn about its x axis.
            let spin = rads(-(rolled / WHEEL_RADIUS));
            g.set_local(corner.suspension, Self::hub_mount(corner.hub, body)?)
                .map_err(graph_err)?;
            match corner.mount {
                Mount::Steered { steering, wheel } => {
                    // Ackermann: each front wheel aims at the turning centre.
                    let k = pose.curvature;
                    let angle = Angle::atan2(WHEELBASE * k, 1.0 + k * corner.hub.x())
                        .wrap_signed()
                        .clamp(-MAX_STEER, MAX_STEER);
                    g.set_local(
                        steering,
                        Rigid::<Steering, Suspension>::rotate(Rotation::y(angle)),
                    )
                    .map_err(graph_err)?;
                    g.set_local(wheel, Rigid::<Wheel, Steering>::rotate(Rotation::x(spin)))
                        .map_err(graph_err)?;
                }
                Mount::Fixed { wheel } => {
                    g.set_local(wheel, Rigid::<Wheel, Suspension>::rotate(Rotation::x(spin)))
                        .map_err(graph_err)?;
                }
            }
        }
        self.pose = pose;
        Ok(())
    }

    /// The length of one lap of the demo path (m).
    pub fn path_length(&self) -> f32 {
        self.path.length()
    }

    /// The pose last set.
    pub fn pose(&self) -> CarPose {
        self.pose
    }

    /// Places the car on the demo path at `t` seconds (it loops), steering
    /// by the path's curvature and leaning out of the turns.
    pub fn follow_path(&mut self, t: f32) -> Result<(), RenderError> {
        let path_err = |e| render_err("demo path", e);
        let distance = PATH_SPEED * t;
        let curvature = self
            .path
            .turn_rate_at(distance, Dir3::Y)
            .map_err(path_err)?;
        let placement = self.path.pose_at(distance, Dir3::Y).map_err(path_err)?;
        let wheel_rolled = self.wheel_rolled_on_path(distance);
        let lateral = PATH_SPEED * PATH_SPEED * curvature;
        self.set_pose(CarPose {
            placement,
            curvature,
            rolled: distance,
            wheel_rolled,
            roll: ROLL_PER_ACCEL * lateral,
            pitch: degs(0.0),
        })
    }

    /// Hands the car to the driver where it stands, at rest.
    pub fn take_wheel(&mut self) {
        let placement = self.pose.placement;
        let forward = placement * Vec3::<Car>::new(0.0, 0.0, -1.0);
        self.driver = Driver {
            position: placement * Point3::ORIGIN,
            // Rotation::y(ψ) takes -z to (-sin ψ, 0, -cos ψ).
            heading: Angle::atan2(-forward.x(), -forward.z()),
            speed: 0.0,
            steer: degs(0.0),
            rolled: self.pose.rolled,
            wheel_rolled: self.pose.wheel_rolled,
            roll: degs(0.0),
            pitch: degs(0.0),
        };
    }

    /// The driven car's speed (m/s, negative in reverse).
    pub fn speed(&self) -> f32 {
        self.driver.speed
    }

    /// Advances the driven car by `dt` seconds (at most a quarter second a
    /// step) under `input`; it stops at the edge of the floor.
    pub fn drive(&mut self, input: DriveInput, dt: f32) -> Result<(), RenderError> {
        if !(dt.is_finite() && input.throttle.is_finite() && input.steer.is_finite()) {
            return Err(render_err("drive", "non-finite input or time step"));
        }
        let dt = dt.clamp(0.0, 0.25);
        let d = &mut self.driver;
        let throttle = input.throttle.clamp(-1.0, 1.0);
        // Steering turns towards the wheel's position at a limited rate;
        // the virtual centre wheel's angle is a little under the inner one's.
        let target = MAX_STEER * (0.8 * input.steer.clamp(-1.0, 1.0));
        let step = STEER_RATE * dt;
        d.steer = (d.steer + (target - d.steer).clamp(-step, step)).clamp(-MAX_STEER, MAX_STEER);
        let before = d.speed;
        let accel = if throttle * d.speed < 0.0 {
            BRAKING * throttle
        } else if throttle == 0.0 {
            // Rolling resistance, not past standstill.
            -d.speed.signum() * (1.5f32).min(d.speed.abs() / dt.max(1e-3))
        } else {
            ACCELERATION * throttle
        };
        d.speed = (d.speed + accel * dt).clamp(-TOP_REVERSE, TOP_SPEED);
        let curvature = d.steer.tan() / WHEELBASE;
        let heading_before = d.heading;
        d.heading = (d.heading + rads(d.speed * curvature * dt)).wrap_signed();
        let (sin, cos) = d.heading.sin_cos();
        let forward = Vec3::<World>::new(-sin, 0.0, -cos);
        let mut next = d.position + forward * (d.speed * dt);
        let edge = FLOOR_SIZE / 2.0 - 2.0;
        if next.x().abs() > edge || next.z().abs() > edge {
            next = Point3::new(
                next.x().clamp(-edge, edge),
                0.0,
                next.z().clamp(-edge, edge),
            );
            d.speed = 0.0;
        }
        // Each hub's path: the distance it moved, backwards in reverse
        // (front hubs move along their steered wheels, rear hubs along the
        // car: no wheel slips sideways in this model).
        let wrap = 2.0 * std::f32::consts::PI * WHEEL_RADIUS * 64.0;
        let sign = if (next - d.position).dot(forward) < 0.0 {
            -1.0
        } else {
            1.0
        };
        let before_pose = Rigid::<Car, World>::from_pose(
            d.position,
            Orientation::from_rotation(Rotation::y(heading_before)),
        );
        let after_pose = Rigid::<Car, World>::from_pose(
            next,
            Orientation::from_rotation(Rotation::y(d.heading)),
        );
        for (rolled, corner) in d.wheel_rolled.iter_mut().zip(&self.corners) {
            let moved = (after_pose * corner.hub - before_pose * corner.hub).length();
            *rolled = (*rolled + sign * moved).rem_euclid(wrap);
        }
        d.rolled = (d.rolled + (next - d.position).dot(forward)).rem_euclid(wrap);
        d.position = next;
        // The body settles towards the lean the accelerations ask for.
        let settle = 1.0 - (-dt * 6.0).exp();
        let lateral = d.speed * d.speed * curvature;
        let longitudinal = if dt > 0.0 {
            (d.speed - before) / dt
        } else {
            0.0
        };
        d.roll = d.roll + (ROLL_PER_ACCEL * lateral - d.roll) * settle;
        d.pitch = d.pitch + (PITCH_PER_ACCEL * longitudinal - d.pitch) * settle;
        let pose = CarPose {
            placement: Rigid::from_pose(
                d.position,
                Orientation::from_rotation(Rotation::y(d.heading)),
            ),
            curvature,
            rolled: d.rolled,
            wheel_rolled: d.wheel_rolled,
            roll: d.roll,
            pitch: d.pitch,
        };
        self.set_pose(pose)
    }

    /// The chase camera: the view from the camera node riding on the car.
    pub fn chase_camera(&mut self, width: u32, height: u32) -> Result<Camera, RenderError> {
        let to_world = self
            .graph
            .world(self.camera)
            .map_err(|e| render_err("car graph", e))?;
        let eye = to_world * Point3::<View>::ORIGIN;
        let ahead = to_world * Point3::<View>::new(0.0, 0.0, -1.0);
        let mut camera = Camera::look_at(eye, ahead, degs(55.0), width, height)?;
        camera.view = to_world
            .try_inverse()
            .ok_or_else(|| render_err("chase camera", "singular camera node"))?;
        Ok(camera.with_depth_range(0.1, 120.0))
    }

    /// The middle of the car's body, in the world.
    pub fn centre(&mut self) -> Result<Point3<World>, RenderError> {
        let body = self
            .graph
            .world(self.body)
            .map_err(|e| render_err("car graph", e))?;
        Ok(body * Point3::<Body>::ORIGIN)
    }

    /// A camera above the car's front left corner, looking at its body:
    /// the steered wheels and the lean in full view.
    pub fn overview_camera(&mut self, width: u32, height: u32) -> Result<Camera, RenderError> {
        let car = self
            .graph
            .world(self.car)
            .map_err(|e| render_err("car graph", e))?;
        let eye = car * Point3::<Car>::new(-5.5, 3.4, -8.0);
        let centre = self.centre()?;
        Ok(Camera::look_at(eye, centre, degs(45.0), width, height)?.with_depth_range(0.1, 120.0))
    }

    /// The car's instances (world transforms from the graph).
    pub fn instances(&mut self) -> Result<Vec<Instance>, RenderError> {
        self.drawables
            .instances(&mut self.graph)
            .map_err(|e| render_err("car graph", e))
    }

    /// The whole scene seen by `camera`: floor, car, a sun and a sky fill.
    pub fn scene(&mut self, camera: Camera) -> Result<Scene, RenderError> {
        let mut scene = Scene::new(camera);
        scene.ambient = linear_rgb(0.08, 0.085, 0.1);
        scene.clear_color = linear_rgba(0.35, 0.5, 0.7, 1.0);
        scene
            .add_light(Light::Directional {
                direction: Dir3::new(Vec3::new(-0.5, -1.0, -0.3))
                    .ok_or_else(|| render_err("sun", "zero direction"))?,
                color: linear_rgb(1.0, 0.96, 0.9),
                intensity: 1.0,
            })
            .add_light(Light::Directional {
                direction: Dir3::new(Vec3::new(0.6, -0.4, 0.8))
                    .ok_or_else(|| render_err("fill", "zero direction"))?,
                color: linear_rgb(0.4, 0.5, 0.7),
                intensity: 0.35,
            });
        scene.add(self.floor.clone());
        scene.instances.extend(self.instances()?);
        Ok(scene)
    }

    /// The graph, for inspection (world transforms of any node).
    pub fn graph(&mut self) -> &mut SceneGraph {
        &mut self.graph
    }

    /// The handles of the wheels: front left, front right, rear left, rear
    /// right.
    pub fn wheels(&self) -> [NodeHandle<Wheel>; 4] {
        self.corners.each_ref().map(|c| match c.mount {
            Mount::Steered { wheel, .. } | Mount::Fixed { wheel } => wheel,
        })
    }

    /// The car node.
    pub fn car(&self) -> NodeHandle<Car> {
        self.car
    }

    /// The chase camera's node.
    pub fn camera_node(&self) -> NodeHandle<View> {
        self.camera
    }
}
