//! The articulated car: its joints do what a car's do. The wheels roll
//! without slipping (their contact points stand still on the floor), the
//! front wheels steer into the turn with the inner one steeper, the body
//! leans out of the turn while every hub stays on the ground, and the chase
//! camera rides with the car. On the demo path and when driven.

use examples::car::{CarDemo, DriveInput, FLOOR_SIZE, WHEEL_RADIUS};
use typed_math::{Mat4, Point3, Vec3, View, World};

/// For each wheel: how far its contact point (the rim point touching the
/// floor before the step) moved over the step, relative to how far its hub
/// moved.
fn slip(demo: &mut CarDemo, step: impl FnOnce(&mut CarDemo)) -> [f32; 4] {
    let wheels = demo.wheels();
    let before: Vec<(Point3<_>, Point3<World>, Mat4<_, World>)> = wheels
        .iter()
        .map(|&w| {
            let to_world = demo.graph().world(w).unwrap();
            let hub = to_world * Point3::ORIGIN;
            let contact = hub - Vec3::new(0.0, WHEEL_RADIUS, 0.0);
            let on_rim = to_world.try_inverse().unwrap() * contact;
            (on_rim, hub, to_world)
        })
        .collect();
    step(demo);
    let mut out = [0.0; 4];
    for (k, &w) in wheels.iter().enumerate() {
        let (on_rim, hub, _) = before[k];
        let to_world = demo.graph().world(w).unwrap();
        let hub_moved = (to_world * Point3::ORIGIN - hub).length();
        assert!(hub_moved > 1e-3, "wheel {k} did not move");
        let contact_moved =
            (to_world * on_rim - (hub - Vec3::new(0.0, WHEEL_RADIUS, 0.0))).length();
        out[k] = contact_moved / hub_moved;
    }
    out
}

#[test]
fn wheels_roll_without_slipping_along_the_path() {
    let mut demo = CarDemo::new().unwrap();
    // Every half second of a lap: straights, the crossing, left and right
    // turns at their tightest.
    let lap = demo.path_length() / examples::car::PATH_SPEED;
    for t in (0..(2.0 * lap) as usize).map(|k| k as f32 * 0.5) {
        demo.follow_path(t).unwrap();
        let ratios = slip(&mut demo, |d| d.follow_path(t + 0.002).unwrap());
        // Rolling: the contact point moves only to second order (≈ 0.015
        // here); a wheel spun at the car's speed instead of its own would
        // slip by about 0.15 in the tight turns.
        assert!(ratios.iter().all(|&r| r < 0.05), "t = {t}: {ratios:?}");
    }
}

#[test]
fn driven_wheels_roll_without_slipping() {
    let mut demo = CarDemo::new().unwrap();
    demo.take_wheel();
    let turn_left = DriveInput {
        throttle: 1.0,
        steer: 1.0,
    };
    for _ in 0..60 {
        demo.drive(turn_left, 1.0 / 30.0).unwrap();
    }
    assert!(demo.speed() > 5.0, "{}", demo.speed());
    let ratios = slip(&mut demo, |d| d.drive(turn_left, 0.002).unwrap());
    assert!(ratios.iter().all(|&r| r < 0.05), "{ratios:?}");
}

#[test]
fn front_wheels_steer_into_the_turn_inner_one_steeper() {
    let mut demo = CarDemo::new().unwrap();
    demo.follow_path(3.0).unwrap(); // a left turn
    assert!(demo.pose().curvature > 0.1);
    let car = demo.car();
    let [fl, fr, rl, rr] = demo.wheels();
    // Each wheel's axle (its x axis) seen from the car: a wheel steered
    // left (a turn about +y) has its +x turned forwards (-z).
    let mut axle_z = |w| {
        (demo.graph().between(w, car).unwrap() * Vec3::X)
            .normalize()
            .unwrap()
            .z()
    };
    let (fl, fr, rl, rr) = (-axle_z(fl), -axle_z(fr), axle_z(rl), axle_z(rr));
    assert!(fl > 0.1 && fr > 0.1, "{fl} {fr}");
    assert!(fl > fr, "the inner (left) wheel steers more: {fl} vs {fr}");
    // Below the steering lock, so both aim at the turning centre.
    assert!(fl < examples::car::MAX_STEER.sin() - 1e-3, "{fl}");
    assert!(rl.abs() < 1e-5 && rr.abs() < 1e-5, "{rl} {rr}");
}

#[test]
fn body_leans_out_of_turns_while_every_hub_stays_on_the_ground() {
    let mut demo = CarDemo::new().unwrap();
    demo.follow_path(3.0).unwrap(); // left turn: lean to the right
    assert!(demo.pose().roll.as_degs() > 1.0);
    let camera = demo.overview_camera(64, 64).unwrap();
    let scene = demo.scene(camera).unwrap();
    assert!(scene.validate().is_ok());
    for w in demo.wheels() {
        let hub = demo.graph().world(w).unwrap() * Point3::ORIGIN;
        assert!((hub.y() - WHEEL_RADIUS).abs() < 1e-4, "{hub:?}");
    }
    // The body's right side is lower than its middle.
    let right = demo.pose().placement * Vec3::X;
    let scene_body = &scene.instances[1]; // the body's first box
    let centre = scene_body.transform * Point3::ORIGIN;
    let side = scene_body.transform * Point3::new(0.5, 0.0, 0.0);
    assert!((side - centre).dot(right) > 0.0);
    assert!(
        side.y() < centre.y(),
        "right side {side:?} vs centre {centre:?}"
    );
}

#[test]
fn the_chase_camera_rides_behind_the_car() {
    let mut demo = CarDemo::new().unwrap();
    demo.take_wheel();
    let (car, camera) = (demo.car(), demo.camera_node());
    let seat: Mat4<View, _> = demo.graph().between(camera, car).unwrap();
    for _ in 0..90 {
        demo.drive(
            DriveInput {
                throttle: 1.0,
                steer: -0.5,
            },
            1.0 / 30.0,
        )
        .unwrap();
    }
    assert!(
        demo.graph()
            .between(camera, car)
            .unwrap()
            .abs_diff_eq(&seat, 1e-4)
    );
    let view = demo.chase_camera(320, 200).unwrap();
    let placement = demo.pose().placement;
    let forward = placement * Vec3::new(0.0, 0.0, -1.0);
    assert!((view.position - placement * Point3::ORIGIN).dot(forward) < -2.0);
    // The car is in front of the camera, in view.
    let car_in_view = view.view * (placement * Point3::ORIGIN);
    assert!(car_in_view.z() < -2.0, "{car_in_view:?}");
}

#[test]
fn driving_stays_on_the_floor_and_refuses_bad_input() {
    let mut demo = CarDemo::new().unwrap();
    demo.take_wheel();
    for _ in 0..1800 {
        demo.drive(
            DriveInput {
                throttle: 1.0,
                steer: 0.1,
            },
            1.0 / 30.0,
        )
        .unwrap();
        let at = demo.pose().placement * Point3::ORIGIN;
        assert!(at.x().abs() <= FLOOR_SIZE / 2.0 && at.z().abs() <= FLOOR_SIZE / 2.0);
    }
    // Braking stops the car.
    for _ in 0..120 {
        demo.drive(
            DriveInput {
                throttle: -1.0,
                steer: 0.0,
            },
            1.0 / 30.0,
        )
        .unwrap();
        if demo.speed() <= 0.0 {
            break;
        }
    }
    assert!(demo.speed() <= 0.0);
    assert!(
        demo.drive(
            DriveInput {
                throttle: f32::NAN,
                steer: 0.0
            },
            0.1
        )
        .is_err()
    );
    assert!(demo.drive(DriveInput::default(), f32::INFINITY).is_err());
    assert!(demo.follow_path(f32::NAN).is_err());
}

#[test]
fn the_car_scene_is_the_graph_over_the_floor() {
    let scene = examples::scenes::scene("car", 160, 100).unwrap().unwrap();
    assert!(scene.validate().is_ok());
    let mut demo = CarDemo::new().unwrap();
    assert_eq!(scene.instances.len(), 1 + demo.instances().unwrap().len());
}
