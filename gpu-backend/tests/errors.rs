//! Failures surface as `Err` with a message that says what to do, never as
//! a panic: no adapter, wgpu validation errors, bad scenes.

use gpu_backend::{GpuBackend, GpuContext, GpuError, wgpu};
use shaders::{Backend, Camera, Scene};
use typed_math::{Point3, degs};

fn skip_gpu() -> bool {
    std::env::var("TYPED3D_SKIP_GPU_TESTS").is_ok_and(|v| v == "1")
}

#[test]
fn no_adapter_names_the_fix() {
    // An instance with no backend enabled has no adapter, like a machine
    // without any Vulkan driver.
    let mut desc = wgpu::InstanceDescriptor::new_without_display_handle();
    desc.backends = wgpu::Backends::empty();
    let instance = wgpu::Instance::new(desc);
    let err = GpuContext::from_instance(&instance, None)
        .err()
        .expect("no adapter without backends");
    assert!(matches!(err, GpuError::NoAdapter(_)), "{err:?}");
    let msg = err.to_string();
    assert!(
        msg.contains("mesa-vulkan-drivers") && msg.contains("soft-raster"),
        "{msg}"
    );
    // And it converts into the common error.
    let common: shaders::RenderError = err.into();
    assert!(common.to_string().contains("wgpu backend"), "{common}");
}

#[test]
fn validation_errors_become_err_not_panics() {
    if skip_gpu() {
        eprintln!("SKIPPED (TYPED3D_SKIP_GPU_TESTS=1)");
        return;
    }
    let ctx =
        GpuContext::new_headless().expect("a Vulkan adapter: apt-get install mesa-vulkan-drivers");
    // MAP_READ and MAP_WRITE together are invalid for a buffer.
    let result = ctx.scoped(|| {
        ctx.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("invalid on purpose"),
            size: 16,
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::MAP_WRITE,
            mapped_at_creation: false,
        })
    });
    match result {
        Err(GpuError::Validation(msg)) => assert!(!msg.is_empty()),
        other => panic!("expected a validation error, got {:?}", other.map(|_| ())),
    }
    // The context stays usable afterwards.
    assert!(ctx.scoped(|| ()).is_ok());
}

#[test]
fn invalid_scenes_are_errors() {
    if skip_gpu() {
        eprintln!("SKIPPED (TYPED3D_SKIP_GPU_TESTS=1)");
        return;
    }
    let mut gpu = GpuBackend::new().expect("a Vulkan adapter: apt-get install mesa-vulkan-drivers");
    let mut camera =
        Camera::look_at(Point3::new(0.0, 0.0, 3.0), Point3::ORIGIN, degs(45.0), 8, 8).unwrap();
    camera.width = 0;
    let err = gpu.render(&Scene::new(camera)).unwrap_err();
    assert!(
        matches!(
            err,
            GpuError::Scene(shaders::SceneError::EmptyViewport { .. })
        ),
        "{err:?}"
    );
    // Larger than any image: refused by the scene check, before wgpu.
    camera.width = 1 << 20;
    camera.height = 4;
    let err = gpu.render(&Scene::new(camera)).unwrap_err();
    assert!(
        matches!(
            err,
            GpuError::Scene(shaders::SceneError::ViewportTooLarge { .. })
        ),
        "{err:?}"
    );
    // Above the shared viewport limit (16384, what lavapipe allows):
    // refused by the scene check, the same as on the CPU backend.
    camera.width = shaders::limits::MAX_VIEWPORT_SIDE + 1;
    let err = gpu.render(&Scene::new(camera)).unwrap_err();
    assert!(
        matches!(
            err,
            GpuError::Scene(shaders::SceneError::ViewportTooLarge { .. })
        ),
        "{err:?}"
    );
    // Above this device's own texture limit, where that is lower: refused too.
    let limit = gpu.context().device.limits().max_texture_dimension_2d;
    if limit < shaders::limits::MAX_VIEWPORT_SIDE {
        camera.width = limit + 1;
        let err = gpu.render(&Scene::new(camera)).unwrap_err();
        assert!(
            matches!(
                err,
                GpuError::Image(shaders::ImageError::InvalidSize {
                    problem: shaders::SizeProblem::SideTooLong { .. },
                    ..
                })
            ),
            "{err:?}"
        );
    }
    // An empty scene renders the clear colour.
    camera.width = 8;
    let image = gpu.render(&Scene::new(camera)).unwrap();
    let clear = Scene::new(camera).clear_color.to_srgb8();
    assert!(image.pixels().iter().all(|&p| p == clear));
    // Samples per pixel: 1 or 4; 4 resolves the clear colour exactly.
    let mut scene = Scene::new(camera);
    scene.samples = 4;
    let image = gpu.render(&scene).unwrap();
    assert!(image.pixels().iter().all(|&p| p == clear));
    scene.samples = 2;
    let err = gpu.render(&scene).unwrap_err();
    assert!(
        matches!(
            err,
            GpuError::Scene(shaders::SceneError::InvalidSamples { samples: 2 })
        ),
        "{err:?}"
    );
}

#[test]
fn meshes_without_triangles_draw_nothing() {
    if skip_gpu() {
        eprintln!("SKIPPED (TYPED3D_SKIP_GPU_TESTS=1)");
        return;
    }
    use shaders::{Instance, Material, Mesh, Shading};
    use std::sync::Arc;
    let mut gpu = GpuBackend::new().expect("a Vulkan adapter: apt-get install mesa-vulkan-drivers");
    let camera = Camera::look_at(
        Point3::new(0.0, 0.0, 3.0),
        Point3::ORIGIN,
        degs(45.0),
        16,
        16,
    )
    .unwrap();
    let mut scene = Scene::new(camera);
    for mesh in [
        Mesh::new(vec![], vec![]).unwrap(),
        Mesh::new(vec![Point3::ORIGIN], vec![]).unwrap(),
    ] {
        scene.add(Instance {
            mesh: Arc::new(mesh),
            transform: typed_math::Mat4::IDENTITY,
            material: Material::new(
                Shading::Lambert,
                typed_math::linear_rgba(1.0, 0.0, 0.0, 1.0),
            ),
        });
    }
    let image = gpu.render(&scene).expect("empty meshes are not an error");
    let clear = scene.clear_color.to_srgb8();
    assert!(image.pixels().iter().all(|&p| p == clear));
}
