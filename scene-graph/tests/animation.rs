//! Keyframe tracks, spline paths and bound animations: keys are hit
//! exactly, loops repeat, clamps hold, slerp stays on the arc, paths are
//! walked at constant speed facing along their tangent, and every bad input
//! is an error.

use proptest::prelude::*;
use scene_graph::{
    Animation, AnimationError, GraphError, Interpolation, Keyframes, Playback, SceneGraph,
    SplinePath, TransformTrack,
};
use typed_math::{Dir3, Orientation, Point3, Rigid, Rotation, Vec3, World, degs, frame, lerp};

frame!(
    pub struct Thing;
    pub struct Other;
);

fn times_and_values() -> impl Strategy<Value = Vec<(f32, f32)>> {
    prop::collection::vec((0.01f32..2.0, -10.0f32..10.0), 1..12).prop_map(|steps| {
        let mut t = -1.0;
        steps
            .into_iter()
            .map(|(dt, v)| {
                t += dt;
                (t, v)
            })
            .collect()
    })
}

const INTERPOLATIONS: [Interpolation; 3] = [
    Interpolation::Step,
    Interpolation::Linear,
    Interpolation::CatmullRom,
];

proptest! {
    #[test]
    fn every_interpolation_passes_through_its_keys(keys in times_and_values()) {
        for interpolation in INTERPOLATIONS {
            let track = Keyframes::new(keys.clone(), interpolation).unwrap();
            for &(t, v) in &keys {
                let got = track.sample(t, Playback::Clamp).unwrap();
                prop_assert!((got - v).abs() < 1e-3, "{:?} at {}: {} vs {}", interpolation, t, got, v);
            }
        }
    }

    #[test]
    fn looping_repeats_with_the_track_duration(keys in times_and_values(), t in -20.0f32..20.0, laps in -3i32..3) {
        let track = Keyframes::new(keys, Interpolation::Linear).unwrap();
        let period = track.end() - track.start();
        prop_assume!(period > 0.1);
        let a = track.sample(t, Playback::Loop).unwrap();
        let b = track.sample(t + laps as f32 * period, Playback::Loop).unwrap();
        prop_assert!((a - b).abs() < 1e-2, "{} vs {}", a, b);
    }

    #[test]
    fn clamping_holds_the_end_values(keys in times_and_values(), beyond in 0.0f32..100.0) {
        for interpolation in INTERPOLATIONS {
            let track = Keyframes::new(keys.clone(), interpolation).unwrap();
            let first = track.sample(track.start() - beyond, Playback::Clamp).unwrap();
            let last = track.sample(track.end() + beyond, Playback::Clamp).unwrap();
            prop_assert_eq!(first, keys[0].1);
            prop_assert_eq!(last, keys[keys.len() - 1].1);
        }
    }
}

#[test]
fn linear_rotation_keys_slerp() {
    let a = Orientation::<World>::IDENTITY;
    let b = a + Rotation::about(Dir3::Y, degs(120.0));
    let track = Keyframes::new([(0.0, a), (3.0, b)], Interpolation::Linear).unwrap();
    for k in 0..=6 {
        let t = k as f32 * 0.5;
        let at = track.sample(t, Playback::Clamp).unwrap();
        // On the arc, at an angle proportional to time.
        assert!(((at - a).angle().as_degs() - 40.0 * t).abs() < 1e-2, "{t}");
        assert!(((b - at).angle().as_degs() - (120.0 - 40.0 * t)).abs() < 1e-2);
        assert!(at.abs_diff_eq(lerp(a, b, t / 3.0), degs(1e-3)));
    }
}

#[test]
fn steps_hold_until_the_next_key() {
    let track = Keyframes::new([(0.0, 1.0f32), (1.0, 5.0)], Interpolation::Step).unwrap();
    assert_eq!(track.sample(0.999, Playback::Clamp).unwrap(), 1.0);
    assert_eq!(track.sample(1.0, Playback::Clamp).unwrap(), 5.0);
}

#[test]
fn bad_keys_and_times_are_errors() {
    let e = Keyframes::<f32>::new([], Interpolation::Linear).unwrap_err();
    assert!(matches!(e, AnimationError::Empty { .. }), "{e}");
    let e = Keyframes::new([(0.0, 1.0f32), (0.0, 2.0)], Interpolation::Linear).unwrap_err();
    assert!(e.to_string().contains("strictly increase"), "{e}");
    let e = Keyframes::new([(f32::NAN, 1.0f32)], Interpolation::Linear).unwrap_err();
    assert!(
        matches!(e, AnimationError::NotFiniteTime { index: 0 }),
        "{e}"
    );
    let e = Keyframes::new([(0.0, f32::INFINITY)], Interpolation::Linear).unwrap_err();
    assert!(matches!(e, AnimationError::NotFiniteValue { .. }), "{e}");
    let track = Keyframes::constant(3.0f32).unwrap();
    assert!(track.sample(f32::INFINITY, Playback::Loop).is_err());
    assert_eq!(track.sample(1e9, Playback::Loop).unwrap(), 3.0);
    assert!(SplinePath::<World>::open(&[]).is_err());
    assert!(SplinePath::open(&[Point3::<World>::new(0.0, f32::NAN, 0.0)]).is_err());
}

#[test]
fn a_transform_track_composes_scale_rotation_translation() {
    let track = TransformTrack::<Thing, World>::new(Playback::Clamp)
        .with_scale(Keyframes::constant(glam::Vec3::new(2.0, 2.0, 2.0)).unwrap())
        .with_rotation(
            Keyframes::constant(Orientation::from_rotation(Rotation::about(
                Dir3::Z,
                degs(90.0),
            )))
            .unwrap(),
        )
        .with_translation(Keyframes::constant(Point3::new(0.0, 0.0, 5.0)).unwrap());
    let m = track.sample(0.0).unwrap();
    // (1, 0, 0) → scaled (2, 0, 0) → turned (0, 2, 0) → moved (0, 2, 5).
    assert!(
        (m * Point3::<Thing>::new(1.0, 0.0, 0.0)).abs_diff_eq(Point3::new(0.0, 2.0, 5.0), 1e-5)
    );
    assert_eq!(track.duration(), 0.0);
}

#[test]
fn paths_are_walked_at_constant_speed_facing_along_them() {
    let points = [(0.0, 0.0), (4.0, 1.0), (6.0, 6.0), (1.0, 8.0), (-3.0, 3.0)]
        .map(|(x, z)| Point3::<World>::new(x, 0.0, z));
    for path in [
        SplinePath::open(&points).unwrap(),
        SplinePath::closed(&points).unwrap(),
    ] {
        let n = 200;
        let step = path.length() / n as f32;
        for k in 0..n {
            let d = k as f32 * step;
            let a = path.point_at(d).unwrap();
            let b = path.point_at(d + step).unwrap();
            // Equal steps of distance are equal chords (up to curvature).
            assert!(
                ((b - a).length() - step).abs() < 0.02 * step,
                "{k}: {}",
                (b - a).length()
            );
            let pose: Rigid<Thing, World> = path.pose_at(d, Dir3::Y).unwrap();
            let forward = pose * Vec3::<Thing>::new(0.0, 0.0, -1.0);
            let chord = (b - a).normalize().unwrap().to_vec();
            assert!(forward.dot(chord) > 0.99, "{k}: {forward:?} vs {chord:?}");
            let up = pose * Vec3::<Thing>::Y;
            assert!(
                up.abs_diff_eq(Vec3::Y, 1e-4),
                "a flat path keeps the node upright"
            );
        }
    }
    let closed = SplinePath::closed(&points).unwrap();
    let lap = closed.length();
    assert!(
        closed
            .point_at(0.3)
            .unwrap()
            .abs_diff_eq(closed.point_at(0.3 + 2.0 * lap).unwrap(), 1e-3)
    );
    let open = SplinePath::open(&points).unwrap();
    assert_eq!(open.point_at(-5.0).unwrap(), points[0]);
    assert!(
        open.point_at(open.length() + 5.0)
            .unwrap()
            .abs_diff_eq(points[4], 1e-4)
    );
    // Repeated points leave no direction to face.
    let stuck = SplinePath::open(&[Point3::<World>::ORIGIN, Point3::ORIGIN]).unwrap();
    assert!(matches!(
        stuck.pose_at::<Thing>(0.0, Dir3::Y),
        Err(AnimationError::NoTangent { .. })
    ));
}

#[test]
fn animations_drive_nodes_and_report_broken_bindings() {
    let mut graph = SceneGraph::new();
    let thing = graph
        .add_child(graph.root(), Rigid::<Thing, World>::IDENTITY)
        .unwrap();
    let other = graph
        .add_child(thing, Rigid::<Other, Thing>::IDENTITY)
        .unwrap();
    let mut animation = Animation::new();
    let rise = Keyframes::new(
        [
            (0.0, Point3::new(0.0, 0.0, 0.0)),
            (2.0, Point3::new(0.0, 4.0, 0.0)),
        ],
        Interpolation::Linear,
    )
    .unwrap();
    animation.bind(
        thing,
        TransformTrack::<Thing, World>::new(Playback::Loop).with_translation(rise),
    );
    assert_eq!(animation.duration(), 2.0);
    animation.apply(&mut graph, 1.5).unwrap();
    let at = graph.world(other).unwrap() * Point3::ORIGIN;
    assert!(at.abs_diff_eq(Point3::new(0.0, 3.0, 0.0), 1e-5));
    // A track typed for the wrong parent frame is refused when applied.
    let mut wrong = Animation::new();
    wrong.bind(other, TransformTrack::<Other, World>::new(Playback::Clamp));
    assert!(matches!(
        wrong.apply(&mut graph, 0.0),
        Err(AnimationError::Graph(GraphError::WrongParentFrame { .. }))
    ));
    assert!(animation.apply(&mut graph, f32::NAN).is_err());
    graph.remove(thing).unwrap();
    assert!(matches!(
        animation.apply(&mut graph, 0.0),
        Err(AnimationError::Graph(GraphError::StaleHandle { .. }))
    ));
}
