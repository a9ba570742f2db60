//! Text over a 3D scene, drawn by the backend like everything else: the
//! lit bunny with a title and a caption in the bitmap font.

use std::sync::Arc;

use shaders::text::{Label, font_atlas, label_mesh};
use shaders::{Instance, Material, RenderError, Scene};
use typed_math::{Mat4, Point2, linear_rgba};

/// `scene` with `labels` drawn on top of it.
pub fn with_labels(mut scene: Scene, labels: &[Label]) -> Result<Scene, RenderError> {
    let (w, h) = (scene.camera.width, scene.camera.height);
    let mesh = label_mesh(labels).map_err(|e| RenderError::Backend {
        backend: "scene",
        message: e.to_string(),
    })?;
    let atlas = font_atlas().map_err(RenderError::Image)?;
    scene.add(Instance {
        mesh: Arc::new(mesh),
        transform: Mat4::IDENTITY,
        material: Material::text(Arc::new(atlas), w, h),
    });
    Ok(scene)
}

/// The lit bunny with a two-line title (scale 2) and a caption (scale 1).
pub fn text_overlay(width: u32, height: u32) -> Result<Scene, RenderError> {
    let scene = crate::scenes::scene("lit_bunny", width, height).expect("a known scene")?;
    let bottom = height.saturating_sub(12) as f32;
    with_labels(
        scene,
        &[
            Label::new(
                "typed3d\nlit bunny",
                Point2::new(6.0, 6.0),
                2,
                linear_rgba(1.0, 0.85, 0.3, 1.0),
            ),
            Label::new(
                "text through the pipeline: 8x8 font, alpha blended",
                Point2::new(6.0, bottom),
                1,
                linear_rgba(0.8, 0.9, 1.0, 0.9),
            ),
        ],
    )
}

/// The lit bunny with its wireframe (1 px, dark) and a sparse set of its
/// normals (green), the debug views that [`shaders::lines`] builds.
pub fn wireframe_bunny(width: u32, height: u32) -> Result<Scene, RenderError> {
    use shaders::lines::{line_mesh, normal_lines, wireframe};
    let mut scene = crate::scenes::scene("lit_bunny", width, height).expect("a known scene")?;
    let bunny = scene.instances[0].clone();
    let mesh_err = |e: shaders::MeshError| RenderError::Backend {
        backend: "scene",
        message: e.to_string(),
    };
    let mut segments = wireframe(
        &bunny.mesh,
        bunny.transform,
        linear_rgba(0.05, 0.05, 0.1, 1.0),
    );
    let normals = normal_lines(
        &bunny.mesh,
        bunny.transform,
        0.08,
        linear_rgba(0.1, 0.9, 0.2, 1.0),
    );
    segments.extend(normals.into_iter().step_by(7));
    scene.add(Instance {
        mesh: Arc::new(line_mesh(&segments).map_err(mesh_err)?),
        transform: Mat4::IDENTITY,
        material: Material::lines(1.0, width, height),
    });
    Ok(scene)
}
