//! The typed Whitted ray tracer and its plain-glam twin render identical
//! images (`benches/whitted.rs` compares their cost).

#[path = "common/whitted.rs"]
mod whitted;

#[test]
fn typed_and_glam_images_are_identical() {
    let (w, h) = (96, 64);
    let typed = whitted::typed::Scene::new().render(w, h);
    let glam = whitted::glam_twin::Scene::new().render(w, h);
    assert_eq!(typed.len(), (w * h) as usize);
    let differing = typed.iter().zip(&glam).filter(|(a, b)| a != b).count();
    assert_eq!(differing, 0, "{differing} of {} pixels differ", typed.len());
    // Not a blank image: sky, floor, shadows and every material show up.
    let distinct: std::collections::HashSet<_> = typed.iter().collect();
    assert!(
        distinct.len() > 200,
        "only {} distinct colours",
        distinct.len()
    );
}
