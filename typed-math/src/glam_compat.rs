//! Conversions to and from other versions of glam (features `glam029`,
//! `glam030`, `glam034`), for code whose glam is not typed-math's 0.33 — a
//! bevy app, for instance:
//!
//! | feature | glam | used by |
//! |---|---|---|
//! | `glam029` | 0.29 | bevy 0.16 |
//! | `glam030` | 0.30 | bevy 0.17 |
//! | `glam034` | 0.34 | the newest glam |
//!
//! Each typed value gets `from_glamNNN` and `to_glamNNN`, named like
//! [`from_glam`](crate::Point3::from_glam): the frame is chosen where the
//! value is made, as with every escape hatch, and there are deliberately no
//! `From` impls, which would let inference pick a frame silently. The
//! conversions copy the components (glam's layouts agree across these
//! versions): no arithmetic, only copies.
//!
//! ```
//! # #[cfg(feature = "glam030")] {
//! use typed_math::{Point3, World};
//! let bevy_position = glam030::Vec3::new(1.0, 2.0, 3.0);
//! let p = Point3::<World>::from_glam030(bevy_position);
//! assert_eq!(p.to_glam030(), bevy_position);
//! # }
//! ```

#[allow(unused_imports)]
use crate::{
    ClipPoint, Dir3, Mat3, Mat4, Normal3, NormalMatrix, Point2, Point3, Rotation, Vec2, Vec3,
};

macro_rules! glam_version {
    ($feature:literal, $glam:ident, $from:ident, $to:ident) => {
        #[cfg(feature = $feature)]
        const _: () = {
            macro_rules! tagged {
                ($ty:ident, $g:ident) => {
                    impl<F> $ty<F> {
                        #[doc = concat!("From glam ", $feature, "'s `", stringify!($g), "`, in frame `F`.")]
                        #[inline(always)]
                        pub fn $from(v: $glam::$g) -> Self {
                            Self::from_glam(glam::$g::from_array(v.to_array()))
                        }
                        #[doc = concat!("To glam ", $feature, "'s `", stringify!($g), "` (the frame is dropped).")]
                        #[inline(always)]
                        pub fn $to(self) -> $glam::$g {
                            $glam::$g::from_array(self.to_glam().to_array())
                        }
                    }
                };
            }
            tagged!(Point2, Vec2);
            tagged!(Vec2, Vec2);
            tagged!(Point3, Vec3);
            tagged!(Vec3, Vec3);
            tagged!(Normal3, Vec3);

            macro_rules! matrix {
                ($ty:ident, $g:ident) => {
                    impl<S, D> $ty<S, D> {
                        #[doc = concat!("From glam ", $feature, "'s `", stringify!($g), "`, from `S` to `D`.")]
                        #[inline(always)]
                        pub fn $from(m: $glam::$g) -> Self {
                            Self::from_glam(glam::$g::from_cols_array(&m.to_cols_array()))
                        }
                        #[doc = concat!("To glam ", $feature, "'s `", stringify!($g), "` (the frames are dropped).")]
                        #[inline(always)]
                        pub fn $to(self) -> $glam::$g {
                            $glam::$g::from_cols_array(&self.to_glam().to_cols_array())
                        }
                    }
                };
            }
            matrix!(Mat3, Mat3);
            matrix!(Mat4, Mat4);
            matrix!(NormalMatrix, Mat3);

            impl ClipPoint {
                #[doc = concat!("From glam ", $feature, "'s `Vec4`.")]
                #[inline(always)]
                pub fn $from(v: $glam::Vec4) -> Self {
                    Self::from_glam(glam::Vec4::from_array(v.to_array()))
                }
                #[doc = concat!("To glam ", $feature, "'s `Vec4`.")]
                #[inline(always)]
                pub fn $to(self) -> $glam::Vec4 {
                    $glam::Vec4::from_array(self.to_glam().to_array())
                }
            }

            impl<F> Dir3<F> {
                #[doc = concat!("From glam ", $feature, "'s `Vec3`, normalized; `None` for a zero or non-finite vector.")]
                #[inline]
                pub fn $from(v: $glam::Vec3) -> Option<Self> {
                    Self::from_glam(glam::Vec3::from_array(v.to_array()))
                }
                #[doc = concat!("To glam ", $feature, "'s `Vec3` (unit length).")]
                #[inline(always)]
                pub fn $to(self) -> $glam::Vec3 {
                    $glam::Vec3::from_array(self.to_glam().to_array())
                }
            }

            impl<F> Rotation<F> {
                #[doc = concat!("From glam ", $feature, "'s `Quat`; `None` unless finite and of unit length.")]
                #[inline]
                pub fn $from(q: $glam::Quat) -> Option<Self> {
                    Self::from_glam(glam::Quat::from_array(q.to_array()))
                }
                #[doc = concat!("To glam ", $feature, "'s `Quat`.")]
                #[inline(always)]
                pub fn $to(self) -> $glam::Quat {
                    $glam::Quat::from_array(self.to_glam().to_array())
                }
            }
        };
    };
}

glam_version!("glam029", glam029, from_glam029, to_glam029);
glam_version!("glam030", glam030, from_glam030, to_glam030);
glam_version!("glam034", glam034, from_glam034, to_glam034);
