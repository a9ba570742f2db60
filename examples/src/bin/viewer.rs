//! Interactive viewer: the showcase (or any named scene) in a window, on
//! the GPU backend or the CPU backend, switchable at run time.
//!
//! ```text
//! cargo run --release -p examples --features viewer --bin viewer -- [SCENE] [OPTIONS]
//! ```
//!
//! Options (`--help` lists them too):
//!
//! - `--backend gpu|cpu` — the backend to start with (default `gpu`);
//! - `--size WIDTHxHEIGHT` — the initial window size (default 1024x640);
//! - `--camera orbit|fly|chase` — the camera to start with (default
//!   `orbit`; `chase` only in the `car` scene);
//! - `--screenshot-after N` — render N frames, print `presented N frames`,
//!   then exit 0 (a headless test mode: the window stays up as long as
//!   `--linger-ms` says, so a screenshot can be taken);
//! - `--linger-ms MS` — with `--screenshot-after`, keep the last frame on
//!   screen for up to MS milliseconds before exiting (default 0);
//! - `--quit-on-stdin-eof` — while lingering, exit as soon as standard input
//!   is closed (a test closes it once it has its screenshot).
//!
//! Controls:
//!
//! | input | orbit camera | first-person camera |
//! | --- | --- | --- |
//! | left drag | rotate around the target | — |
//! | right drag | pan | look around |
//! | wheel | zoom | move forward / back |
//! | W A S D, Q E | — | move; Q down, E up; Shift: faster |
//! | L | — | toggle mouse look without a button |
//!
//! In the `car` scene the articulated car drives along its path; `C` also
//! reaches a third camera, the chase camera riding on the car's node, and
//! while it is on the car is driven with the keyboard:
//!
//! | input | chase camera (`car` scene) |
//! | --- | --- |
//! | W / ↑, S / ↓ | throttle; brake, then reverse |
//! | A / ←, D / → | steer left, right |
//!
//! The driven car stays where it was left when the camera switches back;
//! `R` puts it back on its path. The orbit camera orbits the car wherever
//! it goes.
//!
//! `C` switches camera, `B` switches backend (GPU renders straight into the
//! window's surface texture; CPU frames are uploaded and blitted through the
//! same surface), `R` resets the camera, `Esc` quits. The frame time is
//! drawn in the top-left corner (text through the pipeline). The title shows the
//! backend, the camera and the frame time.
//!
//! The window is X11 (winit's `x11` feature only, to keep the build small;
//! Wayland desktops run it through XWayland). Both backends' frames go
//! through wgpu, so a Vulkan adapter is needed even for the CPU backend
//! (`apt-get install mesa-vulkan-drivers` gives lavapipe on machines without
//! a GPU). Errors (no display, no adapter, surface errors) are printed and
//! exit with status 1; bad arguments exit with status 2.

use std::collections::HashSet;
use std::io::{Read, Write};
use std::sync::Arc;
use std::time::{Duration, Instant};

use clap::Parser;
use examples::camera::{FlyCamera, OrbitCamera};
use examples::car::{CarDemo, DriveInput};
use examples::cli::Size;
use gpu_backend::{GpuBackend, GpuContext, GpuError, Presenter};
use shaders::{Backend, Projection, RenderError, Scene};
use soft_raster::SoftBackend;
use typed_math::{Angle, Point3, Vec3, View, degs};
use winit::application::ApplicationHandler;
use winit::dpi::{PhysicalPosition, PhysicalSize};
use winit::event::{ElementState, KeyEvent, MouseButton, MouseScrollDelta, WindowEvent};
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop, EventLoopProxy};
use winit::keyboard::{KeyCode, PhysicalKey};
use winit::window::{Window, WindowId};

/// Camera turn per pixel of mouse motion.
const TURN_PER_PIXEL: Angle = degs(0.3);
/// First-person speed in world units per second (×4 with Shift).
const WALK_SPEED: f32 = 2.0;
/// How often the title (frame time) is refreshed.
const TITLE_EVERY: Duration = Duration::from_millis(250);

fn main() {
    // First, while the process has one thread (winit and the thread pools
    // start more).
    gpu_backend::quiet_mesa_device_select();
    // Bad arguments: clap prints the problem and the usage, exit status 2.
    let options = Options::parse();
    if options.camera == CameraMode::Chase && options.scene != "car" {
        eprintln!(
            "viewer: --camera chase rides on the car: it needs the `car` scene, not {:?}",
            options.scene
        );
        std::process::exit(2);
    }
    if let Err(e) = run(options) {
        eprintln!("viewer: {e}");
        std::process::exit(1);
    }
}

/// Which backend renders the frames.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum Which {
    /// The GPU backend renders straight into the window's surface.
    Gpu,
    /// The CPU backend renders; its image is blitted to the surface.
    Cpu,
}

impl Which {
    fn other(self) -> Self {
        match self {
            Self::Gpu => Self::Cpu,
            Self::Cpu => Self::Gpu,
        }
    }
}

/// The showcase (or any named scene) in a window, on the GPU or the CPU
/// backend, switchable at run time. Orbit camera: left-drag rotates, wheel
/// zooms, right-drag pans. First-person camera: WASD/QE move (Shift
/// faster), right-drag or L looks around. C switches camera, B backend, R
/// resets, Esc quits.
#[derive(clap::Parser)]
#[command(version)]
struct Options {
    /// The scene to show (`diff --list` names them)
    #[arg(default_value = "showcase")]
    scene: String,
    /// The backend to start with
    #[arg(short, long, value_enum, default_value = "gpu")]
    backend: Which,
    /// The initial window size
    #[arg(short, long, value_name = "WIDTHxHEIGHT", default_value = "1024x640")]
    size: Size,
    /// The camera to start with (`chase` rides on the car: `car` scene only)
    #[arg(short, long, value_enum, default_value = "orbit")]
    camera: CameraMode,
    /// Render N frames, print `presented N frames`, then exit 0 (a test mode)
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..))]
    screenshot_after: Option<u64>,
    /// With --screenshot-after, keep the last frame on screen this long
    /// before exiting, so that a screenshot can be taken
    #[arg(long = "linger-ms", value_name = "MS", default_value = "0", value_parser = parse_millis)]
    linger: Duration,
    /// While lingering, exit as soon as standard input is closed
    #[arg(long)]
    quit_on_stdin_eof: bool,
}

fn parse_millis(s: &str) -> Result<Duration, String> {
    s.parse()
        .map(Duration::from_millis)
        .map_err(|_| format!("expected milliseconds, got {s:?}"))
}

/// Events sent to the event loop from other threads.
#[derive(Debug)]
enum UserEvent {
    /// Standard input reached its end (see `--quit-on-stdin-eof`).
    StdinClosed,
}

fn run(options: Options) -> Result<(), String> {
    // Fail before opening a window if the scene name is wrong.
    if examples::scenes::scene(&options.scene, 1, 1).is_none() {
        return Err(format!(
            "unknown scene {:?}; known: showcase, {}",
            options.scene,
            examples::scenes::SCENES.join(", ")
        ));
    }
    let event_loop = EventLoop::<UserEvent>::with_user_event()
        .build()
        .map_err(|e| {
            format!("cannot open a window: {e} (is DISPLAY set to a running X server?)")
        })?;
    let mut app = App {
        options,
        proxy: event_loop.create_proxy(),
        state: None,
        error: None,
    };
    event_loop
        .run_app(&mut app)
        .map_err(|e| format!("event loop failed: {e}"))?;
    match app.error {
        Some(e) => Err(e),
        None => Ok(()),
    }
}

/// The winit application: options until the window exists, then the
/// running viewer.
struct App {
    options: Options,
    proxy: EventLoopProxy<UserEvent>,
    state: Option<Viewer>,
    /// A fatal error: printed after the event loop ends, exit status 1.
    error: Option<String>,
}

impl App {
    fn fail(&mut self, event_loop: &ActiveEventLoop, message: String) {
        self.error.get_or_insert(message);
        event_loop.exit();
    }
}

impl ApplicationHandler<UserEvent> for App {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.state.is_some() {
            return;
        }
        match Viewer::new(event_loop, &self.options) {
            Ok(v) => {
                v.window.request_redraw();
                self.state = Some(v);
            }
            Err(e) => self.fail(event_loop, e),
        }
    }

    fn user_event(&mut self, event_loop: &ActiveEventLoop, event: UserEvent) {
        match event {
            UserEvent::StdinClosed => event_loop.exit(),
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _: WindowId, event: WindowEvent) {
        let Some(viewer) = self.state.as_mut() else {
            return;
        };
        let result = match event {
            WindowEvent::CloseRequested => {
                event_loop.exit();
                Ok(())
            }
            WindowEvent::Resized(size) => viewer.resize(size),
            WindowEvent::RedrawRequested => viewer.frame(),
            WindowEvent::KeyboardInput { event, .. } => {
                if event.physical_key == PhysicalKey::Code(KeyCode::Escape) {
                    event_loop.exit();
                }
                viewer.key(&event);
                Ok(())
            }
            WindowEvent::MouseInput { state, button, .. } => {
                viewer.input.button(button, state == ElementState::Pressed);
                Ok(())
            }
            WindowEvent::CursorMoved { position, .. } => {
                viewer.cursor(position);
                Ok(())
            }
            WindowEvent::CursorLeft { .. } => {
                viewer.input.cursor = None;
                Ok(())
            }
            WindowEvent::MouseWheel { delta, .. } => {
                viewer.wheel(delta);
                Ok(())
            }
            WindowEvent::Focused(false) => {
                viewer.input = Input::default();
                Ok(())
            }
            _ => Ok(()),
        };
        if let Err(e) = result {
            self.fail(event_loop, e);
            return;
        }
        if viewer.presented_enough(&self.options) && !viewer.lingering {
            viewer.lingering = true;
            println!("presented {} frames", viewer.frames);
            let _ = std::io::stdout().flush();
            if self.options.linger.is_zero() {
                event_loop.exit();
                return;
            }
            viewer.linger_until = Some(Instant::now() + self.options.linger);
            if self.options.quit_on_stdin_eof {
                let proxy = self.proxy.clone();
                std::thread::spawn(move || {
                    let mut sink = [0u8; 256];
                    let mut stdin = std::io::stdin();
                    while matches!(stdin.read(&mut sink), Ok(n) if n > 0) {}
                    let _ = proxy.send_event(UserEvent::StdinClosed);
                });
            }
        }
    }

    fn about_to_wait(&mut self, event_loop: &ActiveEventLoop) {
        let Some(viewer) = self.state.as_mut() else {
            return;
        };
        match viewer.linger_until {
            // Lingering: the last frame stays on screen; redraw only when
            // the window system asks (exposure), exit at the deadline.
            Some(deadline) if Instant::now() >= deadline => event_loop.exit(),
            Some(deadline) => event_loop.set_control_flow(ControlFlow::WaitUntil(deadline)),
            None if viewer.lingering => {}
            // Minimised: sleep until the window system sends a resize.
            None if viewer.window.inner_size().width == 0
                || viewer.window.inner_size().height == 0 =>
            {
                event_loop.set_control_flow(ControlFlow::Wait)
            }
            None => {
                event_loop.set_control_flow(ControlFlow::Poll);
                viewer.window.request_redraw();
            }
        }
    }
}

/// Mouse and keyboard state between events.
#[derive(Default)]
struct Input {
    left: bool,
    right: bool,
    /// Mouse look without holding a button (`L`).
    look_toggle: bool,
    cursor: Option<PhysicalPosition<f64>>,
    keys: HashSet<KeyCode>,
}

impl Input {
    fn button(&mut self, button: MouseButton, pressed: bool) {
        match button {
            MouseButton::Left => self.left = pressed,
            MouseButton::Right => self.right = pressed,
            _ => {}
        }
    }
    fn held(&self, key: KeyCode) -> bool {
        self.keys.contains(&key)
    }
    /// -1, 0 or +1 from a pair of keys.
    fn axis(&self, minus: KeyCode, plus: KeyCode) -> f32 {
        f32::from(u8::from(self.held(plus))) - f32::from(u8::from(self.held(minus)))
    }
    /// -1, 0 or +1 from two pairs of keys (letters and arrows).
    fn axis2(&self, minus: [KeyCode; 2], plus: [KeyCode; 2]) -> f32 {
        let any = |keys: [KeyCode; 2]| f32::from(u8::from(keys.iter().any(|&k| self.held(k))));
        any(plus) - any(minus)
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum CameraMode {
    /// Orbit around a point.
    Orbit,
    /// First person.
    Fly,
    /// On the car's camera node, driving it (the `car` scene only).
    Chase,
}

/// The `car` scene's live part: the car's graph, animated or driven.
struct CarRun {
    demo: CarDemo,
    /// Where the path animation's clock started.
    started: Instant,
    /// Taken over by the keyboard (until `R`).
    driven: bool,
}

impl CarRun {
    /// Moves the car for this frame: along the path, or by the keys while
    /// the chase camera is on; then rebuilds the scene's instances.
    fn advance(
        &mut self,
        scene: &mut Scene,
        mode: CameraMode,
        input: &Input,
        dt: Duration,
    ) -> Result<(), String> {
        if mode == CameraMode::Chase {
            let drive = DriveInput {
                throttle: input.axis2(
                    [KeyCode::KeyS, KeyCode::ArrowDown],
                    [KeyCode::KeyW, KeyCode::ArrowUp],
                ),
                steer: input.axis2(
                    [KeyCode::KeyD, KeyCode::ArrowRight],
                    [KeyCode::KeyA, KeyCode::ArrowLeft],
                ),
            };
            self.demo
                .drive(drive, dt.as_secs_f32())
                .map_err(|e| e.to_string())?;
        } else if !self.driven {
            self.demo
                .follow_path(self.started.elapsed().as_secs_f32())
                .map_err(|e| e.to_string())?;
        }
        let rebuilt = self.demo.scene(scene.camera).map_err(|e| e.to_string())?;
        scene.instances = rebuilt.instances;
        if mode == CameraMode::Chase {
            // The node's view; the scene keeps its own projection.
            let (w, h) = (scene.camera.width, scene.camera.height);
            let chase = self.demo.chase_camera(w, h).map_err(|e| e.to_string())?;
            scene.camera.view = chase.view;
            scene.camera.position = chase.position;
        }
        Ok(())
    }
}

/// The running viewer: window, presentation, both backends, the scene and
/// the cameras.
struct Viewer {
    window: Arc<Window>,
    presenter: Presenter,
    gpu: GpuBackend,
    soft: SoftBackend,
    /// The image the CPU backend renders each frame into (its memory kept
    /// from frame to frame, `Backend::render_into`).
    cpu_image: Option<shaders::Image>,
    scene: Scene,
    scene_name: String,
    /// The car, in the `car` scene.
    car: Option<CarRun>,
    backend: Which,
    mode: CameraMode,
    orbit: OrbitCamera,
    fly: FlyCamera,
    home: OrbitCamera,
    fov_y: Angle,
    input: Input,
    frames: u64,
    last_frame: Option<Instant>,
    frame_ms: f64,
    title_at: Instant,
    lingering: bool,
    linger_until: Option<Instant>,
    /// The on-screen frame time: the font atlas and the label, drawn by the
    /// backend with the scene (refreshed with the title).
    hud_atlas: Arc<shaders::Texture>,
    hud: Option<Arc<shaders::Mesh>>,
}

impl Viewer {
    fn new(event_loop: &ActiveEventLoop, options: &Options) -> Result<Self, String> {
        let Size {
            width: w,
            height: h,
        } = options.size;
        let attributes = Window::default_attributes()
            .with_title("typed3d viewer")
            .with_inner_size(PhysicalSize::new(w, h));
        let window = Arc::new(
            event_loop
                .create_window(attributes)
                .map_err(|e| format!("cannot create a window: {e}"))?,
        );

        let instance = gpu_backend::vulkan_instance();
        let surface = instance.create_surface(window.clone()).map_err(|e| {
            GpuError::Surface(format!(
                "cannot create a Vulkan surface for the window ({e}); is a Vulkan driver \
                 installed? On Debian/Ubuntu `apt-get install mesa-vulkan-drivers` provides \
                 lavapipe, which works without a GPU"
            ))
            .to_string()
        })?;
        let ctx = GpuContext::from_instance(&instance, Some(&surface)).map_err(|e| {
            format!("{e}\n(the viewer presents both backends' frames through wgpu, so it needs a Vulkan adapter)")
        })?;
        let gpu = GpuBackend::with_context(ctx).map_err(|e| e.to_string())?;
        let size = window.inner_size();
        let presenter = Presenter::new(
            gpu.context(),
            surface,
            size.width.max(1),
            size.height.max(1),
        )
        .map_err(|e| e.to_string())?;
        let (sw, sh) = presenter.size();
        let scene = examples::scenes::scene(&options.scene, sw, sh)
            .ok_or_else(|| format!("unknown scene {:?}", options.scene))?
            .map_err(|e| format!("cannot build scene {:?}: {e}", options.scene))?;
        let home = orbit_from_camera(&scene.camera).ok_or_else(|| {
            format!(
                "scene {:?} has a camera the viewer cannot orbit",
                options.scene
            )
        })?;
        let fov_y = match scene.camera.projection {
            Projection::Perspective { fov_y, .. } => fov_y,
            Projection::Orthographic { .. } => degs(45.0),
        };
        eprintln!(
            "viewer: {}, rendered by {}; presented through {} ({})",
            options.scene,
            describe(options.backend, &gpu),
            gpu.context().adapter_name(),
            presenter.describe()
        );
        let car = if options.scene == "car" {
            let mut demo = CarDemo::new().map_err(|e| format!("cannot build the car: {e}"))?;
            let driven = options.camera == CameraMode::Chase;
            if driven {
                demo.take_wheel();
            }
            Some(CarRun {
                demo,
                started: Instant::now(),
                driven,
            })
        } else {
            None
        };
        Ok(Self {
            window,
            presenter,
            gpu,
            soft: SoftBackend::new(),
            cpu_image: None,
            scene,
            scene_name: options.scene.clone(),
            car,
            backend: options.backend,
            mode: options.camera,
            orbit: home,
            fly: FlyCamera::from(home),
            home,
            fov_y,
            input: Input::default(),
            frames: 0,
            last_frame: None,
            frame_ms: 0.0,
            title_at: Instant::now(),
            lingering: false,
            linger_until: None,
            hud_atlas: Arc::new(shaders::text::font_atlas().map_err(|e| e.to_string())?),
            hud: None,
        })
    }

    fn presented_enough(&self, options: &Options) -> bool {
        options.screenshot_after.is_some_and(|n| self.frames >= n)
    }

    fn resize(&mut self, size: PhysicalSize<u32>) -> Result<(), String> {
        self.presenter
            .resize(self.gpu.context(), size.width, size.height)
            .map_err(|e| e.to_string())?;
        self.window.request_redraw();
        Ok(())
    }

    fn key(&mut self, event: &KeyEvent) {
        let PhysicalKey::Code(code) = event.physical_key else {
            return;
        };
        if event.state == ElementState::Released {
            self.input.keys.remove(&code);
            return;
        }
        self.input.keys.insert(code);
        if event.repeat {
            return;
        }
        match code {
            KeyCode::KeyB => {
                self.backend = self.backend.other();
                eprintln!(
                    "viewer: now rendered by {}",
                    describe(self.backend, &self.gpu)
                );
            }
            KeyCode::KeyC => {
                self.mode = match (self.mode, self.car.as_mut()) {
                    (CameraMode::Orbit, _) => {
                        self.fly = FlyCamera::from(self.orbit);
                        CameraMode::Fly
                    }
                    (CameraMode::Fly, Some(car)) => {
                        if !car.driven {
                            car.demo.take_wheel();
                            car.driven = true;
                        }
                        CameraMode::Chase
                    }
                    (CameraMode::Fly, None) | (CameraMode::Chase, _) => {
                        self.orbit = OrbitCamera::from_fly(self.fly, self.orbit.offset.r());
                        CameraMode::Orbit
                    }
                }
            }
            KeyCode::KeyL => self.input.look_toggle = !self.input.look_toggle,
            KeyCode::KeyR => {
                self.orbit = self.home;
                self.fly = FlyCamera::from(self.home);
                if let Some(car) = &mut self.car {
                    car.driven = false;
                    car.started = Instant::now();
                    if self.mode == CameraMode::Chase {
                        self.mode = CameraMode::Orbit;
                    }
                }
            }
            _ => {}
        }
        self.title_at = Instant::now() - TITLE_EVERY;
    }

    fn cursor(&mut self, position: PhysicalPosition<f64>) {
        let previous = self.input.cursor.replace(position);
        let Some(previous) = previous else { return };
        let (dx, dy) = (
            (position.x - previous.x) as f32,
            (position.y - previous.y) as f32,
        );
        match self.mode {
            CameraMode::Orbit if self.input.left => {
                self.orbit.rotate(-dx * TURN_PER_PIXEL, dy * TURN_PER_PIXEL)
            }
            CameraMode::Orbit if self.input.right => {
                // World units per pixel at the target's distance.
                let (_, h) = self.presenter.size();
                let per_pixel = 2.0 * self.orbit.offset.r() * (self.fov_y / 2.0).tan() / h as f32;
                self.orbit.pan(-dx * per_pixel, dy * per_pixel);
            }
            CameraMode::Fly if self.input.right || self.input.look_toggle => {
                self.fly.look(-dx * TURN_PER_PIXEL, -dy * TURN_PER_PIXEL)
            }
            _ => {}
        }
    }

    fn wheel(&mut self, delta: MouseScrollDelta) {
        let lines = match delta {
            MouseScrollDelta::LineDelta(_, y) => y,
            MouseScrollDelta::PixelDelta(p) => p.y as f32 / 40.0,
        };
        match self.mode {
            CameraMode::Orbit => self.orbit.zoom(0.9f32.powf(lines)),
            CameraMode::Fly => self.fly.walk(0.5 * lines, 0.0, 0.0),
            CameraMode::Chase => {}
        }
    }

    /// Moves the first-person camera by the held keys over `dt`.
    fn walk(&mut self, dt: Duration) {
        if self.mode != CameraMode::Fly {
            return;
        }
        let i = &self.input;
        let fast = i.held(KeyCode::ShiftLeft) || i.held(KeyCode::ShiftRight);
        let step = WALK_SPEED * if fast { 4.0 } else { 1.0 } * dt.as_secs_f32().min(0.25);
        let forward = i.axis(KeyCode::KeyS, KeyCode::KeyW);
        let right = i.axis(KeyCode::KeyA, KeyCode::KeyD);
        let up = i.axis(KeyCode::KeyQ, KeyCode::KeyE);
        self.fly.walk(forward * step, right * step, up * step);
    }

    /// Renders and presents one frame on the current backend.
    fn frame(&mut self) -> Result<(), String> {
        let now = Instant::now();
        let dt = self.last_frame.map_or(Duration::ZERO, |t| now - t);
        self.walk(dt);

        (self.scene.camera.width, self.scene.camera.height) = self.presenter.size();
        if let Some(car) = &mut self.car {
            car.advance(&mut self.scene, self.mode, &self.input, dt)?;
            // The orbit camera keeps the moving car in the middle.
            self.orbit.target = car.demo.centre().map_err(|e| e.to_string())?;
        }
        let (view, eye) = match self.mode {
            CameraMode::Orbit => (self.orbit.view(), self.orbit.eye()),
            CameraMode::Fly => (self.fly.view(), self.fly.eye()),
            // Set from the car's camera node by `CarRun::advance`.
            CameraMode::Chase => (None, self.scene.camera.position),
        };
        if let Some(view) = view {
            self.scene.camera.view = view;
            self.scene.camera.position = eye;
        }

        // The frame time in the corner, drawn through the pipeline like the
        // scene (the label is rebuilt with the title, 4 times a second).
        let mut scene = self.scene.clone();
        if let Some(hud) = &self.hud {
            let (w, h) = (scene.camera.width, scene.camera.height);
            scene.add(shaders::Instance {
                mesh: hud.clone(),
                transform: typed_math::Mat4::IDENTITY,
                material: shaders::Material::text(self.hud_atlas.clone(), w, h),
            });
        }

        let ctx = self.gpu.context();
        let Some(frame) = self.presenter.acquire(ctx).map_err(|e| e.to_string())? else {
            // Skipped (occluded, or the swapchain was just reconfigured):
            // `about_to_wait` asks for the next frame.
            return Ok(());
        };
        match self.backend {
            Which::Gpu => {
                let format = self.presenter.view_format();
                self.gpu
                    .render_to_view(&scene, &frame.view, format)
                    .map_err(|e| e.to_string())?;
            }
            Which::Cpu => {
                let image = match &mut self.cpu_image {
                    Some(image) => {
                        self.soft
                            .render_into(&scene, image)
                            .map_err(|e| RenderError::from(e).to_string())?;
                        image
                    }
                    slot @ None => slot.insert(
                        self.soft
                            .render(&scene)
                            .map_err(|e| RenderError::from(e).to_string())?,
                    ),
                };
                self.presenter
                    .draw_image(self.gpu.context(), image, &frame)
                    .map_err(|e| e.to_string())?;
            }
        }
        self.window.pre_present_notify();
        frame.present(self.gpu.context());
        self.frames += 1;

        if let Some(last) = self.last_frame {
            let ms = (now - last).as_secs_f64() * 1e3;
            self.frame_ms = if self.frame_ms == 0.0 {
                ms
            } else {
                0.9 * self.frame_ms + 0.1 * ms
            };
        }
        self.last_frame = Some(now);
        if self.title_at.elapsed() >= TITLE_EVERY {
            self.title_at = Instant::now();
            self.window.set_title(&self.title());
            let backend = match self.backend {
                Which::Gpu => "GPU",
                Which::Cpu => "CPU",
            };
            let label = shaders::text::Label::new(
                format!("{backend} {:.1} ms", self.frame_ms),
                typed_math::Point2::new(8.0, 8.0),
                2,
                typed_math::linear_rgba(1.0, 0.95, 0.6, 0.9),
            );
            self.hud = Some(Arc::new(
                shaders::text::label_mesh(&[label]).map_err(|e| e.to_string())?,
            ));
        }
        Ok(())
    }

    fn title(&self) -> String {
        let backend = match self.backend {
            Which::Gpu => "GPU (wgpu)",
            Which::Cpu => "CPU (soft-raster)",
        };
        let camera = match self.mode {
            CameraMode::Orbit => "orbit",
            CameraMode::Fly => {
                if self.input.look_toggle {
                    "first-person, mouse look"
                } else {
                    "first-person"
                }
            }
            CameraMode::Chase => "chase (drive: W/S, A/D or arrows)",
        };
        format!(
            "typed3d viewer — {} — {backend} — {camera} camera — {:.1} ms/frame — B backend, C camera",
            self.scene_name, self.frame_ms
        )
    }
}

/// What renders the frames on `backend`, for the log.
fn describe(backend: Which, gpu: &GpuBackend) -> String {
    match backend {
        Which::Gpu => format!("the GPU backend on {}", gpu.context().adapter_name()),
        Which::Cpu => "the CPU backend (soft-raster)".to_string(),
    }
}

/// An orbit camera equivalent to a scene camera: same eye and direction,
/// orbiting the point along the view direction nearest the world origin
/// (at least one unit ahead).
fn orbit_from_camera(camera: &shaders::Camera) -> Option<OrbitCamera> {
    let to_world = camera.view.try_inverse()?;
    let forward: Vec3<_> = to_world * Vec3::<View>::new(0.0, 0.0, -1.0);
    let forward = forward.normalize()?.to_vec();
    let eye = camera.position;
    let distance = (Point3::ORIGIN - eye).dot(forward).max(1.0);
    OrbitCamera::looking_at(eye, eye + forward * distance)
}
