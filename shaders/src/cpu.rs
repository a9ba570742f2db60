//! CPU execution for CPU backends: the exact arithmetic that
//! lavapipe-compatible rasterization needs (a fused multiply-add and
//! ties-to-even rounding), portable and in hardware, and the run-time
//! selection of CPU features. This module holds the workspace's only
//! `unsafe` calls into code compiled for other CPU features: [`run`] and
//! [`run_wide`], each after the run-time check of exactly the features
//! its callee is compiled with.
//!
//! Crates are compiled for the x86-64 baseline (SSE2), where both
//! operations are emulated ([`Portable`]). A [`Kernel`] is written once,
//! generic over its [`Arithmetic`], and [`run`] monomorphizes it twice: as
//! is, and inside a function compiled with the `fma` and `sse4.1` target
//! features, where they are single instructions ([`FmaSse41`]) and the
//! rest of the kernel may use those instruction sets too (`floor` as
//! `roundss`, not a library call). Both give the same bits: output never
//! depends on the CPU.
//!
//! ```
//! use shaders::cpu::{Arithmetic, Kernel, Portable, run};
//! struct Snap(f32);
//! impl Kernel for Snap {
//!     type Output = i64;
//!     #[inline(always)]
//!     fn run<A: Arithmetic>(self) -> i64 {
//!         A::round_ties_even(A::fma(self.0, 256.0, -0.5))
//!     }
//! }
//! assert_eq!(run(Snap(0.25)), Snap(0.25).run::<Portable>());
//! ```

/// `a · b + c` with one rounding (IEEE fused multiply-add).
///
/// With the `fma` target feature this is the instruction. Without it (the
/// x86-64 baseline), the exact product of two f32 fits an f64, so
/// `a · b + c` in f64 rounds once to f64; rounding that to f32 is the
/// correctly rounded result unless the f64 value lies exactly on an f32
/// rounding midpoint (then the first rounding may have decided the tie) or
/// outside the normal f32 range: those rare inputs take `f32::mul_add`
/// (a library call).
#[inline(always)]
pub fn fma(a: f32, b: f32, c: f32) -> f32 {
    #[cfg(target_feature = "fma")]
    {
        a.mul_add(b, c)
    }
    #[cfg(not(target_feature = "fma"))]
    {
        let s = f64::from(a) * f64::from(b) + f64::from(c);
        if rounds_once(s) {
            s as f32
        } else {
            a.mul_add(b, c)
        }
    }
}

/// Whether rounding the f64 `s` (the f64 rounding of an exact `a · b + c`
/// of f32 values) to f32 gives the correctly rounded f32 of the exact
/// value: `s` is zero or in the normal f32 range and not an f32 rounding
/// midpoint (the low 29 of f64's 52 fraction bits are those f32 drops: a
/// midpoint has only the top one of them set).
#[inline(always)]
pub fn rounds_once(s: f64) -> bool {
    let m = s.abs();
    let midpoint = (s.to_bits() as u32) & 0x1FFF_FFFF == 0x1000_0000;
    let normal = m >= f64::from(f32::MIN_POSITIVE) && m <= f64::from(f32::MAX);
    (normal | (m == 0.0)) & !midpoint
}

/// [`fma`] on four lanes.
#[inline(always)]
pub fn fma4(a: glam::Vec4, b: glam::Vec4, c: glam::Vec4) -> glam::Vec4 {
    #[cfg(target_feature = "fma")]
    {
        a.mul_add(b, c)
    }
    #[cfg(not(target_feature = "fma"))]
    {
        // Lane-wise in f64 with one check for all four (the compiler
        // vectorizes this); the rare lanes that cannot tell take `fma`.
        let (a, b, c) = (a.to_array(), b.to_array(), c.to_array());
        let s: [f64; 4] =
            core::array::from_fn(|k| f64::from(a[k]) * f64::from(b[k]) + f64::from(c[k]));
        if s.iter().fold(true, |ok, &s| ok & rounds_once(s)) {
            glam::Vec4::from_array(s.map(|s| s as f32))
        } else {
            glam::Vec4::from_array(core::array::from_fn(|k| fma(a[k], b[k], c[k])))
        }
    }
}

/// `x` rounded to the nearest integer, ties to even (as SSE `cvtps2dq` in
/// the default rounding mode), for finite `x` below 2^62 in magnitude;
/// without the `roundevenf` library call baseline x86-64 compiles
/// `round_ties_even` to. `x − trunc(x)` is exact in f32.
#[inline(always)]
pub fn round_ties_even_to_i64(x: f32) -> i64 {
    let t = x as i64;
    let frac = x - t as f32;
    let odd = t & 1 != 0;
    // Branch-free: the fraction is unpredictable.
    let up = (frac > 0.5) | ((frac == 0.5) & odd);
    let down = (frac < -0.5) | ((frac == -0.5) & odd);
    t.saturating_add(i64::from(up))
        .saturating_sub(i64::from(down))
}

/// `floor(x)` as an integer and the fraction `x − floor(x)` above it,
/// without the `floorf` library call baseline x86-64 compiles `f32::floor`
/// to (texture and shadow-map filtering take one per coordinate). Below
/// 2^23 in magnitude the truncation is exact in i32 and f32, and one is
/// taken off where it rounded up; beyond, every f32 is an integer. The
/// integer saturates as `x.floor() as i64` does (infinities give
/// `i64::MIN`/`MAX`, NaN 0), with fraction 0.
///
/// ```
/// use shaders::cpu::floor_split;
/// assert_eq!(floor_split(2.75), (2, 0.75));
/// assert_eq!(floor_split(-0.25), (-1, 0.75));
/// assert_eq!(floor_split(f32::INFINITY), (i64::MAX, 0.0));
/// assert_eq!(floor_split(f32::NAN), (0, 0.0));
/// ```
#[inline(always)]
pub fn floor_split(x: f32) -> (i64, f32) {
    if x.abs() < 8_388_608.0 {
        let t = x as i32;
        let f = t - i32::from(x < t as f32);
        // `+ 0.0`: −0 has fraction +0, as `x − x.floor()` gives.
        (i64::from(f), (x - f as f32) + 0.0)
    } else {
        (x as i64, 0.0)
    }
}

/// How the viewport's fused multiply-add and the snap's rounding are
/// computed. Every implementation gives the same bits (both operations are
/// exactly specified); they differ in speed only. The fast one is used
/// inside code compiled for the CPU features it needs, which
/// [`run`] selects at run time.
pub trait Arithmetic {
    /// `a · b + c` rounded once.
    fn fma(a: f32, b: f32, c: f32) -> f32;
    /// `x` rounded to the nearest integer, ties to even (finite `x`, below
    /// 2^62 in magnitude).
    fn round_ties_even(x: f32) -> i64;
    /// [`Arithmetic::fma`] on four lanes.
    fn fma4(a: glam::Vec4, b: glam::Vec4, c: glam::Vec4) -> glam::Vec4;
    /// Whether [`Arithmetic::fma`] is one instruction: then precomputing
    /// part of a sum of products, to save the emulation work, does not pay.
    const FUSED: bool;
}

/// The x86-64 baseline (SSE2): [`fma`] in f64 and the branch-free rounding
/// of [`round_ties_even_to_i64`]. Vertices cost about 150 instructions in
/// these two (callgrind, 500k-triangle sphere).
pub struct Portable;

impl Arithmetic for Portable {
    #[inline(always)]
    fn fma(a: f32, b: f32, c: f32) -> f32 {
        fma(a, b, c)
    }
    #[inline(always)]
    fn round_ties_even(x: f32) -> i64 {
        round_ties_even_to_i64(x)
    }
    #[inline(always)]
    fn fma4(a: glam::Vec4, b: glam::Vec4, c: glam::Vec4) -> glam::Vec4 {
        fma4(a, b, c)
    }
    const FUSED: bool = cfg!(target_feature = "fma");
}

/// One `vfmadd` and one `roundss` instruction, in code compiled with the
/// `fma` and `sse4.1` target features (elsewhere these are library calls:
/// correct, but slow).
pub struct FmaSse41;

impl Arithmetic for FmaSse41 {
    #[inline(always)]
    fn fma(a: f32, b: f32, c: f32) -> f32 {
        a.mul_add(b, c)
    }
    #[inline(always)]
    fn round_ties_even(x: f32) -> i64 {
        x.round_ties_even() as i64
    }
    #[inline(always)]
    fn fma4(a: glam::Vec4, b: glam::Vec4, c: glam::Vec4) -> glam::Vec4 {
        // Lane by lane: each `mul_add` is a `vfmadd` here, and the four
        // become one.
        let (a, b, c) = (a.to_array(), b.to_array(), c.to_array());
        glam::Vec4::from_array(core::array::from_fn(|k| a[k].mul_add(b[k], c[k])))
    }
    const FUSED: bool = true;
}

/// Work generic over how the exact arithmetic is computed.
pub trait Kernel {
    /// What the work returns.
    type Output;
    /// The work, with arithmetic `A` (mark it `#[inline(always)]`, so that
    /// it is compiled inside the caller with the caller's target features).
    fn run<A: Arithmetic>(self) -> Self::Output;
}

/// Runs `kernel` with the fastest arithmetic this CPU supports.
#[inline]
pub fn run<K: Kernel>(kernel: K) -> K::Output {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("fma") && std::arch::is_x86_feature_detected!("sse4.1") {
        // SAFETY: `run_fma_sse41` needs exactly the `fma` and `sse4.1`
        // target features, which the CPU was just found to have.
        return unsafe { run_fma_sse41(kernel) };
    }
    kernel.run::<Portable>()
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "fma,sse4.1")]
fn run_fma_sse41<K: Kernel>(kernel: K) -> K::Output {
    kernel.run::<FmaSse41>()
}

/// [`run`] for kernels of wide shader code ([`wide`](crate::wide)): where
/// the CPU has AVX2 and FMA, the kernel is compiled for them, so that the
/// eight-lane loops become single 256-bit instructions; elsewhere it is
/// [`run`]. The lanes compute the same bits either way.
#[inline]
pub fn run_wide<K: Kernel>(kernel: K) -> K::Output {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2")
        && std::arch::is_x86_feature_detected!("fma")
        && std::arch::is_x86_feature_detected!("sse4.1")
    {
        // SAFETY: `run_avx2_fma` needs exactly the `avx2`, `fma` and
        // `sse4.1` target features, which the CPU was just found to have.
        return unsafe { run_avx2_fma(kernel) };
    }
    run(kernel)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma,sse4.1")]
fn run_avx2_fma<K: Kernel>(kernel: K) -> K::Output {
    kernel.run::<FmaSse41>()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A xorshift stream of f32 bit patterns.
    fn floats(mut v: u32, n: usize) -> impl Iterator<Item = f32> {
        (0..n).map(move |_| {
            v ^= v << 13;
            v ^= v >> 17;
            v ^= v << 5;
            f32::from_bits(v)
        })
    }

    #[test]
    fn fma_is_correctly_rounded() {
        let check = |a: f32, b: f32, c: f32| {
            let (got, want) = (fma(a, b, c), a.mul_add(b, c));
            assert!(
                got.to_bits() == want.to_bits() || (got.is_nan() && want.is_nan()),
                "fma({a:e}, {b:e}, {c:e}) = {got:e}, not {want:e}"
            );
        };
        let mut it = floats(0x9e37_79b9, 300_000);
        while let (Some(a), Some(b), Some(c)) = (it.next(), it.next(), it.next()) {
            check(a, b, c);
            // Magnitudes the rasterizer sees.
            let (a, b, c) = (a.fract() * 2048.0, b.fract(), c.fract() * 4096.0);
            check(a, b, c);
        }
        // Products whose sum with c lands on an f32 midpoint in f64, and
        // near it: 1 + 2^-24 (a tie) and its neighbours by 2^-60.
        for d in [-1.0f32, 0.0, 1.0] {
            let a = 1.0 + f32::EPSILON; // 1 + 2^-23
            let b = f32::from_bits(0x3380_0000) * (1.0 + d * f32::EPSILON); // 2^-24 (1 ± 2^-23)
            check(a, b, 1.0);
            check(-a, b, -1.0);
            check(a, -b, 1.0);
        }
        for (a, b, c) in [
            (0.0, 5.0, -0.0),
            (-0.0, 5.0, 0.0),
            (f32::MAX, 2.0, -f32::MAX),
            (1e-30, 1e-10, 0.0),
            (f32::INFINITY, 0.0, 1.0),
            (f32::NAN, 1.0, 1.0),
        ] {
            check(a, b, c);
        }
    }

    /// Eighths from −512 to 512 and their neighbouring floats (ties and
    /// integers among them), then halves around each of `bases` and their
    /// negations (where f32 stops having fractions).
    fn near_steps(bases: &[f32]) -> impl Iterator<Item = f32> + '_ {
        let eighths = (-4096..=4096).flat_map(|i| {
            let x = i as f32 / 8.0;
            [
                x,
                f32::from_bits(x.to_bits() + 1),
                f32::from_bits(x.to_bits().wrapping_sub(1)),
            ]
        });
        let around = bases.iter().flat_map(|&base| {
            (-8..=8).flat_map(move |d| {
                let x = base + d as f32 * 0.5;
                [x, -x]
            })
        });
        eighths.chain(around)
    }

    #[test]
    fn rounding_is_ties_to_even() {
        let check = |x: f32| {
            assert_eq!(
                round_ties_even_to_i64(x),
                x.round_ties_even() as i64,
                "at {x:e}"
            )
        };
        near_steps(&[4_194_304.0, 8_388_608.0, 16_777_216.0, 268_435_456.0]).for_each(check);
        for x in floats(0x1234_5678, 100_000) {
            if x.is_finite() && x.abs() < 1e18 {
                check(x);
            }
        }
    }

    #[test]
    fn floor_split_is_floor_and_the_fraction() {
        let check = |x: f32| {
            let f = x.floor();
            let expected = if f.is_finite() {
                (f as i64, x - f)
            } else {
                (f as i64, 0.0)
            };
            let got = floor_split(x);
            assert!(
                got.0 == expected.0 && got.1.to_bits() == expected.1.to_bits(),
                "at {x:e}: {got:?} vs {expected:?}"
            );
        };
        near_steps(&[4_194_304.0, 8_388_608.0, 16_777_216.0, 9.3e18, 1e30]).for_each(check);
        for x in floats(0x9e37_79b9, 100_000) {
            if !x.is_nan() {
                check(x);
            }
        }
        assert_eq!(floor_split(f32::NAN), (0, 0.0));
        check(-0.0);
    }

    /// Fma (one lane and four), and rounding, over a stream with either
    /// arithmetic.
    struct Sum<'a>(&'a [f32]);
    impl Kernel for Sum<'_> {
        type Output = Vec<(u32, i64, [u32; 4])>;
        #[inline(always)]
        fn run<A: Arithmetic>(self) -> Self::Output {
            self.0
                .windows(12)
                .map(|w| {
                    let lanes = |i: usize| glam::Vec4::from_slice(&w[i..i + 4]);
                    let four = A::fma4(lanes(0), lanes(4), lanes(8));
                    (
                        A::fma(w[0], w[1], w[2]).to_bits(),
                        A::round_ties_even(w[0] * 64.0),
                        four.to_array().map(f32::to_bits),
                    )
                })
                .collect()
        }
    }

    #[test]
    fn the_dispatched_arithmetic_gives_the_portable_bits() {
        let mut x = 0x1234_5678u32;
        let values: Vec<f32> = (0..20_000)
            .map(|i| {
                x ^= x << 13;
                x ^= x >> 17;
                x ^= x << 5;
                // Ties and small integers among random magnitudes.
                match i % 4 {
                    0 => (x % 4096) as f32 / 128.0 - 16.0,
                    _ => (x as f32 / u32::MAX as f32 - 0.5) * 4000.0,
                }
            })
            .collect();
        let fast = run(Sum(&values));
        let portable = Sum(&values).run::<Portable>();
        assert_eq!(fast, portable);
        assert_eq!(round_ties_even_to_i64(2.5), 2);
    }
}
