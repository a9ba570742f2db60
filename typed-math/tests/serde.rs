//! Serde round trips (JSON) for every value, transform and shape, the unit
//! that angles carry in data, and the invariants checked on the way in.
#![cfg(feature = "serde")]

use proptest::prelude::*;
use serde::{Serialize, de::DeserializeOwned};
use typed_math::{
    Aabb, Angle, BSpline, ClipPoint, Color, CubicBezier, Culling, Dir3, Hit, Hsl, LinearRgb,
    LinearRgba, Mat3, Mat4, Model, Normal3, NormalMatrix, Orientation, Plane, Point2, Point3,
    Polar, PremultipliedRgba, Ray, Rigid, Rotation, Sphere, Spherical, Srgb, Srgb8, Srgba, Srgba8,
    Triangle, Vec2, Vec3, World, degs, rads, turns,
};

fn round_trip<T: Serialize + DeserializeOwned + PartialEq + core::fmt::Debug>(v: &T) -> String {
    let json = serde_json::to_string(v).unwrap();
    let back: T = serde_json::from_str(&json).unwrap_or_else(|e| panic!("{json}: {e}"));
    assert_eq!(&back, v, "{json}");
    json
}

fn f() -> impl Strategy<Value = f32> {
    -1e6f32..1e6
}
fn v3() -> impl Strategy<Value = glam::Vec3> {
    (f(), f(), f()).prop_map(|(x, y, z)| glam::Vec3::new(x, y, z))
}
fn unit_quat() -> impl Strategy<Value = glam::Quat> {
    (v3(), -10.0f32..10.0).prop_filter_map("zero axis", |(axis, a)| {
        axis.try_normalize()
            .map(|axis| glam::Quat::from_axis_angle(axis, a))
    })
}

proptest! {
    #[test]
    fn values_round_trip(a in v3(), b in v3(), w in f()) {
        round_trip(&Point3::<World>::from_glam(a));
        round_trip(&Vec3::<Model>::from_glam(a));
        round_trip(&Normal3::<World>::from_glam(a));
        round_trip(&Point2::<World>::from_glam(a.truncate()));
        round_trip(&Vec2::<World>::from_glam(a.truncate()));
        round_trip(&ClipPoint::new(a.x, a.y, a.z, w));
        if let Some(d) = Dir3::<World>::from_glam(a) {
            round_trip(&d);
        }
        round_trip(&Color::<LinearRgb>::from_glam(a));
        round_trip(&Color::<Srgb>::from_glam(a));
        round_trip(&Color::<Hsl>::from_storage(a));
        round_trip(&Color::<LinearRgba>::from_glam(a.extend(w)));
        round_trip(&Color::<PremultipliedRgba>::from_glam(a.extend(w)));
        round_trip(&Color::<Srgba>::from_glam(a.extend(w)));
        round_trip(&Color::<Srgb8>::new(a.x as u8, 7, 255));
        round_trip(&Color::<Srgba8>::new(1, b.y as u8, 3, 4));
    }

    #[test]
    fn angles_round_trip_exactly(r in -100.0f32..100.0) {
        let json = round_trip(&rads(r));
        prop_assert!(json.starts_with("{\"rad\":"), "{}", json);
        round_trip(&Polar::<World>::new(r, rads(r)));
        round_trip(&Spherical::<World>::new(r, rads(r), rads(-r)));
    }

    #[test]
    fn transforms_round_trip(q in unit_quat(), t in v3(), cols in prop::array::uniform16(f())) {
        round_trip(&Mat4::<Model, World>::from_glam(glam::Mat4::from_cols_array(&cols)));
        let m3 = glam::Mat3::from_cols_array(&[cols[0], cols[1], cols[2], cols[3], cols[4], cols[5], cols[6], cols[7], cols[8]]);
        round_trip(&Mat3::<Model, World>::from_glam(m3));
        round_trip(&NormalMatrix::<Model, World>::from_glam(m3));
        let r = Rotation::<World>::from_glam(q).unwrap();
        // from_glam renormalizes, so compare what was serialized.
        round_trip(&r);
        round_trip(&Orientation::<World>::from_glam(q).unwrap());
        round_trip(&Rigid::<Model, World>::new(r, Vec3::from_glam(t)));
    }

    #[test]
    fn shapes_round_trip(a in v3(), b in v3(), c in v3(), r in 0.0f32..1e3) {
        let (a, b, c) = (Point3::<World>::from_glam(a), Point3::from_glam(b), Point3::from_glam(c));
        round_trip(&Sphere::new(a, r));
        round_trip(&Aabb::from_points([a, b, c]));
        round_trip(&Triangle::new(a, b, c));
        round_trip(&CubicBezier::new(a, b, c, a));
        round_trip(&BSpline::new(a, b, c, a));
        if let Some(dir) = Dir3::new(b - a) {
            round_trip(&Ray::new(a, dir));
            round_trip(&Plane::<World>::new(dir, r));
            round_trip(&Hit { t: r, point: c, normal: dir });
        }
    }
}

#[test]
fn angles_need_a_unit() {
    let fov: Angle = serde_json::from_str(r#"{"deg": 60}"#).unwrap();
    assert!((fov.as_degs() - 60.0).abs() < 1e-4);
    for text in [
        r#""60deg""#,
        r#""60 deg""#,
        r#""60°""#,
        r#"{"degrees": 60.0}"#,
    ] {
        let a: Angle = serde_json::from_str(text).unwrap_or_else(|e| panic!("{text}: {e}"));
        assert_eq!(a, fov, "{text}");
    }
    let quarter: Angle = serde_json::from_str(r#"{"turn": 0.25}"#).unwrap();
    assert_eq!(quarter, turns(0.25));
    let r: Angle = serde_json::from_str(r#""1.5rad""#).unwrap();
    assert_eq!(r, rads(1.5));

    for bare in ["60", "60.5", "-3"] {
        let err = serde_json::from_str::<Angle>(bare).unwrap_err().to_string();
        assert!(
            err.contains("bare number") && err.contains("deg"),
            "{bare}: {err}"
        );
    }
    // A scene file's field without a unit is refused, with the reason.
    #[derive(serde::Deserialize, Debug)]
    #[allow(dead_code)]
    struct Camera {
        fov: Angle,
    }
    let err = serde_json::from_str::<Camera>(r#"{"fov": 60}"#)
        .unwrap_err()
        .to_string();
    assert!(err.contains("bare number"), "{err}");
    let ok: Camera = serde_json::from_str(r#"{"fov": "60deg"}"#).unwrap();
    assert!((ok.fov - degs(60.0)).as_degs().abs() < 1e-4);

    for bad in [
        r#"{"grad": 60}"#,
        r#"{}"#,
        r#"{"deg": 1, "rad": 2}"#,
        r#""60""#,
        r#""60furlong""#,
        r#""xdeg""#,
    ] {
        let err = serde_json::from_str::<Angle>(bad);
        assert!(err.is_err(), "{bad} accepted");
    }
}

#[test]
fn invariants_are_checked_on_the_way_in() {
    let d: Dir3<World> = serde_json::from_str("[0.0, 0.0, -5.0]").unwrap();
    assert_eq!(d, Dir3::NEG_Z);
    assert!(serde_json::from_str::<Dir3<World>>("[0.0, 0.0, 0.0]").is_err());
    assert!(serde_json::from_str::<Rotation<World>>("[0.0, 0.0, 0.0, 2.0]").is_err());
    assert!(serde_json::from_str::<Orientation<World>>("[0.0, 0.0, 0.0, 0.0]").is_err());
    let rigid = r#"{"rotation": [0.0, 0.0, 0.0, 1.0], "translation": [1.0, 2.0, 3.0]}"#;
    let m: Rigid<Model, World> = serde_json::from_str(rigid).unwrap();
    assert_eq!(m * Point3::ORIGIN, Point3::new(1.0, 2.0, 3.0));
    let bad = r#"{"rotation": [0.0, 0.0, 0.0, 3.0], "translation": [1.0, 2.0, 3.0]}"#;
    assert!(serde_json::from_str::<Rigid<Model, World>>(bad).is_err());
    assert_eq!(round_trip(&Culling::BackFaces), "\"BackFaces\"");
}

#[test]
fn frames_and_spaces_are_not_in_the_data() {
    // The type of the destination asserts the frame, as `from_glam` does.
    let json = serde_json::to_string(&Point3::<World>::new(1.0, 2.0, 3.0)).unwrap();
    assert_eq!(json, "[1.0,2.0,3.0]");
    let c = serde_json::to_string(&Color::<Srgb8>::new(255, 128, 0)).unwrap();
    assert_eq!(c, "[255,128,0]");
    let m = serde_json::to_string(&Mat4::<Model, World>::IDENTITY).unwrap();
    assert_eq!(m.matches(',').count(), 15);
}
