//! Instance, adapter, device and queue, created headless, with errors
//! routed to `Result`s instead of wgpu's default panicking handler.

use std::sync::{Arc, Mutex};
use std::time::Duration;

use crate::error::GpuError;

/// How long a frame may take on the GPU before it is reported as hung.
pub const GPU_TIMEOUT: Duration = Duration::from_secs(60);

/// A wgpu device with its queue and the errors it reported asynchronously.
pub struct GpuContext {
    /// The adapter (GPU or lavapipe) in use.
    pub adapter: wgpu::Adapter,
    /// The device.
    pub device: wgpu::Device,
    /// Its queue.
    pub queue: wgpu::Queue,
    lost: Arc<Mutex<Option<String>>>,
    uncaptured: Arc<Mutex<Option<String>>>,
}

/// Silences a spurious line from Mesa before a Vulkan instance exists.
///
/// Mesa's device-select Vulkan layer connects to Wayland when an instance
/// is created, and without a valid `XDG_RUNTIME_DIR` libwayland prints
/// `error: XDG_RUNTIME_DIR is invalid or not set in the environment.`
/// although nothing is wrong. `NODEVICE_SELECT=1` skips that layer; this
/// sets it when the line would appear (no `XDG_RUNTIME_DIR` directory) and
/// the user has not set `NODEVICE_SELECT` or picked a device with
/// `MESA_VK_DEVICE_SELECT`, and only while the process has a single
/// thread: changing the environment is sound only then. Returns whether it
/// set the variable.
///
/// [`vulkan_instance`] calls it; a program should also call it first thing
/// in `main`, before an event loop or a thread pool starts threads (test
/// harnesses run tests on threads, so there it does nothing:
/// `scripts/test.sh` exports the variable instead).
pub fn quiet_mesa_device_select() -> bool {
    #[cfg(target_os = "linux")]
    {
        use std::env;
        let runtime_dir_ok =
            env::var_os("XDG_RUNTIME_DIR").is_some_and(|d| std::path::Path::new(&d).is_dir());
        if runtime_dir_ok
            || env::var_os("NODEVICE_SELECT").is_some()
            || env::var_os("MESA_VK_DEVICE_SELECT").is_some()
        {
            return false;
        }
        let single_threaded = std::fs::read_to_string("/proc/self/status")
            .ok()
            .and_then(|s| {
                s.lines()
                    .find_map(|l| l.strip_prefix("Threads:"))
                    .map(|n| n.trim() == "1")
            })
            .unwrap_or(false);
        if !single_threaded {
            return false;
        }
        // SAFETY: `set_var` is unsound only when another thread may read or
        // write the environment at the same time. The process has exactly
        // one thread (checked just above in /proc/self/status), this one,
        // and it cannot start another before the call returns.
        unsafe { env::set_var("NODEVICE_SELECT", "1") };
        true
    }
    #[cfg(not(target_os = "linux"))]
    false
}

/// A wgpu instance on the Vulkan backend, created after
/// [`quiet_mesa_device_select`].
pub fn vulkan_instance() -> wgpu::Instance {
    quiet_mesa_device_select();
    let mut desc = wgpu::InstanceDescriptor::new_without_display_handle();
    desc.backends = wgpu::Backends::VULKAN;
    wgpu::Instance::new(desc)
}

impl GpuContext {
    /// A device on the first Vulkan adapter, without any window.
    pub fn new_headless() -> Result<Self, GpuError> {
        Self::from_instance(&vulkan_instance(), None)
    }

    /// A device on an adapter of `instance`, compatible with `surface` if
    /// given.
    pub fn from_instance(
        instance: &wgpu::Instance,
        surface: Option<&wgpu::Surface<'_>>,
    ) -> Result<Self, GpuError> {
        let adapter = pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::HighPerformance,
            force_fallback_adapter: false,
            compatible_surface: surface,
            apply_limit_buckets: false,
        }))
        .map_err(GpuError::no_adapter)?;
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("typed3d device"),
            required_features: wgpu::Features::empty(),
            required_limits: adapter.limits(),
            ..Default::default()
        }))
        .map_err(|e| GpuError::RequestDevice(e.to_string()))?;

        let lost = Arc::new(Mutex::new(None));
        let lost_in_callback = lost.clone();
        device.set_device_lost_callback(move |reason, message| {
            if let Ok(mut slot) = lost_in_callback.lock() {
                *slot = Some(format!("{reason:?}: {message}"));
            }
        });
        let uncaptured = Arc::new(Mutex::new(None));
        let uncaptured_in_handler = uncaptured.clone();
        device.on_uncaptured_error(Arc::new(move |error: wgpu::Error| {
            if let Ok(mut slot) = uncaptured_in_handler.lock() {
                slot.get_or_insert_with(|| error.to_string());
            }
        }));
        Ok(Self {
            adapter,
            device,
            queue,
            lost,
            uncaptured,
        })
    }

    /// Human-readable name of the adapter ("llvmpipe (LLVM 15.0.6, 256 bits)").
    pub fn adapter_name(&self) -> String {
        let info = self.adapter.get_info();
        format!("{} ({:?}, {})", info.name, info.backend, info.driver)
    }

    /// Runs `f` inside validation and out-of-memory error scopes and turns
    /// whatever they catch — or a lost device — into an error.
    pub fn scoped<T>(&self, f: impl FnOnce() -> T) -> Result<T, GpuError> {
        self.check_alive()?;
        let oom = self.device.push_error_scope(wgpu::ErrorFilter::OutOfMemory);
        let validation = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let value = f();
        let validation = pollster::block_on(validation.pop());
        let oom = pollster::block_on(oom.pop());
        if let Some(e) = validation {
            return Err(GpuError::Validation(e.to_string()));
        }
        if let Some(e) = oom {
            return Err(GpuError::OutOfMemory(e.to_string()));
        }
        self.check_alive()?;
        Ok(value)
    }

    /// Waits until `submission` has finished, with [`GPU_TIMEOUT`].
    pub fn wait(&self, submission: wgpu::SubmissionIndex) -> Result<(), GpuError> {
        self.device
            .poll(wgpu::PollType::Wait {
                submission_index: Some(submission),
                timeout: Some(GPU_TIMEOUT),
            })
            .map_err(|e| GpuError::Timeout(e.to_string()))?;
        self.check_alive()
    }

    fn check_alive(&self) -> Result<(), GpuError> {
        if let Some(reason) = self.lost.lock().ok().and_then(|s| s.clone()) {
            return Err(GpuError::DeviceLost(reason));
        }
        if let Some(message) = self.uncaptured.lock().ok().and_then(|mut s| s.take()) {
            return Err(GpuError::Validation(message));
        }
        Ok(())
    }
}
