//! Run-time selection of CPU features, and the crate's only `unsafe`.
//!
//! The crate is compiled for the x86-64 baseline (SSE2), where the fused
//! multiply-add and the ties-to-even rounding that lavapipe's viewport
//! and snap need are emulated ([`Portable`]). A [`Kernel`] is written once,
//! generic over its [`Arithmetic`], and [`run`] monomorphizes it twice: as
//! is, and inside a function compiled with the `fma` and `sse4.1` target
//! features where the same operations are single instructions
//! ([`FmaSse41`]). Both give the same bits, so output does not depend on
//! the CPU.

#[cfg(target_arch = "x86_64")]
use crate::viewport::FmaSse41;
use crate::viewport::{Arithmetic, Portable};

/// Work generic over how the exact arithmetic is computed.
pub(crate) trait Kernel {
    /// What the work returns.
    type Output;
    /// The work, with arithmetic `A` (mark it `#[inline(always)]`, so that
    /// it is compiled inside the caller with the caller's target features).
    fn run<A: Arithmetic>(self) -> Self::Output;
}

/// Runs `kernel` with the fastest arithmetic this CPU supports.
#[inline]
pub(crate) fn run<K: Kernel>(kernel: K) -> K::Output {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::viewport::round_ties_even_to_i64;

    /// Sums fma and rounding over a stream with either arithmetic.
    struct Sum<'a>(&'a [f32]);
    impl Kernel for Sum<'_> {
        type Output = Vec<(u32, i64)>;
        #[inline(always)]
        fn run<A: Arithmetic>(self) -> Self::Output {
            self.0
                .windows(3)
                .map(|w| {
                    (
                        A::fma(w[0], w[1], w[2]).to_bits(),
                        A::round_ties_even(w[0] * 64.0),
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
