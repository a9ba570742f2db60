//! Conversions to and from other glam versions keep every component, both
//! ways, for every typed value.
#![cfg(all(feature = "glam029", feature = "glam030", feature = "glam034"))]

use typed_math::{
    ClipPoint, Dir3, Mat3, Mat4, Model, Normal3, NormalMatrix, Point2, Point3, Rotation, Vec2,
    Vec3, World,
};

macro_rules! round_trips {
    ($name:ident, $glam:ident, $from:ident, $to:ident) => {
        #[test]
        fn $name() {
            let v2 = $glam::Vec2::new(1.5, -2.25);
            let v3 = $glam::Vec3::new(0.1, -7.0, 3.0e10);
            let v4 = $glam::Vec4::new(1.0, 2.0, 3.0, 4.5);
            assert_eq!(Point2::<World>::$from(v2).$to(), v2);
            assert_eq!(Vec2::<World>::$from(v2).$to(), v2);
            assert_eq!(Point3::<World>::$from(v3).$to(), v3);
            assert_eq!(Vec3::<Model>::$from(v3).$to(), v3);
            assert_eq!(Normal3::<World>::$from(v3).$to(), v3);
            assert_eq!(ClipPoint::$from(v4).$to(), v4);
            assert_eq!(
                Point3::<World>::$from(v3).to_glam().to_array(),
                v3.to_array()
            );

            let m4 = $glam::Mat4::from_cols_array(&core::array::from_fn(|i| i as f32 * 0.5 - 3.0));
            let typed: Mat4<Model, World> = Mat4::$from(m4);
            assert_eq!(typed.$to(), m4);
            // Column-major on both sides: the translation column lands where
            // typed-math applies it.
            let t = $glam::Mat4::from_translation($glam::Vec3::new(1.0, 2.0, 3.0));
            let moved = Mat4::<Model, World>::$from(t) * Point3::<Model>::ORIGIN;
            assert_eq!(moved, Point3::new(1.0, 2.0, 3.0));

            let m3 = $glam::Mat3::from_cols_array(&core::array::from_fn(|i| i as f32 + 1.0));
            assert_eq!(Mat3::<Model, World>::$from(m3).$to(), m3);
            assert_eq!(NormalMatrix::<Model, World>::$from(m3).$to(), m3);

            let d = Dir3::<World>::$from($glam::Vec3::new(0.0, 3.0, 4.0)).unwrap();
            assert_eq!(d.$to(), $glam::Vec3::new(0.0, 0.6, 0.8));
            assert!(Dir3::<World>::$from($glam::Vec3::ZERO).is_none());

            let q = $glam::Quat::from_rotation_y(0.7);
            let r = Rotation::<World>::$from(q).unwrap();
            assert!((r.angle().as_rads() - 0.7).abs() < 1e-6);
            assert_eq!(r.$to(), q);
            assert!(Rotation::<World>::$from($glam::Quat::from_xyzw(0.0, 0.0, 0.0, 2.0)).is_none());
        }
    };
}

round_trips!(glam_0_29, glam029, from_glam029, to_glam029);
round_trips!(glam_0_30, glam030, from_glam030, to_glam030);
round_trips!(glam_0_34, glam034, from_glam034, to_glam034);
