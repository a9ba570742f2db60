//! Scalar functions that `core` lacks: `std` when available, `libm` otherwise.

#[cfg(feature = "std")]
// Not every helper has a caller yet (e.g. `powf`, `floor`, `round`).
#[allow(dead_code)]
mod imp {
    #[inline]
    pub fn sin(x: f32) -> f32 {
        x.sin()
    }
    #[inline]
    pub fn cos(x: f32) -> f32 {
        x.cos()
    }
    #[inline]
    pub fn tan(x: f32) -> f32 {
        x.tan()
    }
    #[inline]
    pub fn asin(x: f32) -> f32 {
        x.asin()
    }
    #[inline]
    pub fn acos(x: f32) -> f32 {
        x.acos()
    }
    #[inline]
    pub fn atan2(y: f32, x: f32) -> f32 {
        y.atan2(x)
    }
    #[inline]
    pub fn sqrt(x: f32) -> f32 {
        x.sqrt()
    }
    #[inline]
    pub fn powf(x: f32, y: f32) -> f32 {
        x.powf(y)
    }
    #[inline]
    pub fn floor(x: f32) -> f32 {
        x.floor()
    }
    #[inline]
    pub fn round(x: f32) -> f32 {
        x.round()
    }
}

#[cfg(not(feature = "std"))]
mod imp {
    pub use libm::{acosf as acos, asinf as asin, atan2f as atan2, cosf as cos};
    pub use libm::{
        floorf as floor, powf, roundf as round, sinf as sin, sqrtf as sqrt, tanf as tan,
    };
}

#[allow(unused_imports)]
pub(crate) use imp::*;
