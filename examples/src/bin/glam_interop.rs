//! Existing plain-glam code adopting typed-math one step at a time, with
//! the same numbers at every step and no copies.
//!
//! `cargo run -p examples --bin glam_interop`

use glam::{Mat4 as GMat4, Vec3 as GVec3};
use typed_math::prelude::*;

/// How far typed and legacy results may differ, per component (absolute):
/// the typed code sums and multiplies in another order, so f32 rounding
/// may differ in the last digit.
const TOLERANCE: f32 = 1e-6;

// Step 0: legacy code, untyped. Nothing says which frame `points` are in,
// or that `model` must be applied before `view`.
mod legacy {
    use super::*;

    pub fn centroid(points: &[GVec3]) -> GVec3 {
        points.iter().copied().sum::<GVec3>() / points.len() as f32
    }

    pub fn to_view(model: GMat4, view: GMat4, points: &mut [GVec3]) {
        let m = view * model;
        for p in points {
            *p = m.transform_point3(*p);
        }
    }
}

// Step 1: typed wrappers at the boundary. The legacy functions stay; the
// signatures now say what goes in and out, and slices cross without copying.
fn centroid(points: &[Point3<Model>]) -> Point3<Model> {
    Point3::from_glam(legacy::centroid(Point3::slice_to_glam(points)))
}

// Step 2: a typed re-implementation next to the old one. Point sums are not
// allowed, so the centroid is an affine combination.
fn centroid_typed(points: &[Point3<Model>]) -> Option<Point3<Model>> {
    let w = vec![1.0 / points.len() as f32; points.len()];
    typed_math::affine_combination(points, &w)
}

// Step 3: the frames now flow through the types: `model` must map Model to
// World and `view` World to View, composed in the only order that checks.
fn to_view(
    model: Mat4<Model, World>,
    view: Mat4<World, View>,
    points: &[Point3<Model>],
) -> Vec<Point3<View>> {
    let m = model.then(view);
    points.iter().map(|&p| m * p).collect()
}

fn main() {
    // Data as the rest of the program still holds it: plain glam.
    let mut raw = vec![
        GVec3::new(1.0, 0.0, 0.0),
        GVec3::new(0.0, 2.0, 0.0),
        GVec3::new(0.0, 0.0, 3.0),
    ];
    let model_g = GMat4::from_translation(GVec3::new(0.0, 1.0, 0.0));
    let view_g =
        glam::camera::rh::view::look_at_mat4(GVec3::new(0.0, 0.0, 5.0), GVec3::ZERO, GVec3::Y);

    // Zero-copy view of the same memory as typed points.
    let typed: &[Point3<Model>] = Point3::slice_from_glam(&raw);
    assert_eq!(typed.as_ptr() as *const GVec3, raw.as_ptr());

    let c_legacy = legacy::centroid(&raw);
    let c_wrapped = centroid(typed);
    let c_typed = centroid_typed(typed).expect("non-empty");
    println!("centroid: legacy {c_legacy:?}, wrapped {c_wrapped:?}, typed {c_typed:?}");
    // The wrapper runs the legacy code: bit for bit the same.
    assert_eq!(c_wrapped.to_glam(), c_legacy);
    // The typed affine combination rounds differently.
    assert!(c_typed.abs_diff_eq(c_wrapped, TOLERANCE));

    // Existing matrices enter the typed world explicitly, once.
    let model: Mat4<Model, World> = Mat4::from_glam(model_g);
    let view: Mat4<World, View> = Mat4::from_glam(view_g);
    let typed_out = to_view(model, view, typed);

    legacy::to_view(model_g, view_g, &mut raw);
    for (t, l) in typed_out.iter().zip(&raw) {
        assert!(t.to_glam().abs_diff_eq(*l, TOLERANCE));
    }
    println!(
        "view-space points, typed: {:?}",
        Point3::slice_to_glam(&typed_out)
    );
    println!("view-space points, legacy: {raw:?}");

    // Step 4: the bug the types now catch. Uncomment to see the message:
    //     let wrong = view.then(model);
    // error[E0308]: mismatched types: expected `Mat4<View, _>`, found `Mat4<Model, World>`
    println!(
        "all steps agree: the wrapped centroid exactly, the typed centroid and the view-space \
         points within {TOLERANCE:e} per component (f32 rounding in another order); see the \
         source for the compile error the types now catch"
    );
}
