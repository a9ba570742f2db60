//! Idiomatic typed-math at glam's cost: a Whitted ray tracer (spheres, a
//! checkered floor, hard shadows, mirror reflection, glass refraction)
//! written the obvious way with typed-math, and the same algorithm in plain
//! glam (`tests/common/whitted.rs`). Before timing, the two images must be
//! identical; then both renders are timed alternately, round by round
//! (swapping which goes first), and the typed/glam ratio of the medians and
//! of the minima is printed. The target is a ratio within 1 %.
//!
//! ```text
//! cargo bench -p typed-math --bench whitted
//! WHITTED_ROUNDS=101 cargo bench -p typed-math --bench whitted
//! ```

#[path = "../tests/common/whitted.rs"]
mod whitted;

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::Criterion;

const WIDTH: u32 = 160;
const HEIGHT: u32 = 120;

fn time<F: FnMut() -> Vec<[u8; 3]>>(mut f: F) -> Duration {
    let start = Instant::now();
    black_box(f());
    start.elapsed()
}

fn median(v: &mut [Duration]) -> Duration {
    v.sort();
    v[v.len() / 2]
}

fn main() {
    let typed = whitted::typed::Scene::new();
    let glam = whitted::glam_twin::Scene::new();
    assert_eq!(
        typed.render(WIDTH, HEIGHT),
        glam.render(WIDTH, HEIGHT),
        "the typed and glam images differ"
    );

    // Criterion's own report, one variant after the other.
    let mut c = Criterion::default()
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3))
        .configure_from_args();
    let mut group = c.benchmark_group("whitted_160x120");
    group.bench_function("typed", |b| b.iter(|| typed.render(WIDTH, HEIGHT)));
    group.bench_function("glam", |b| b.iter(|| glam.render(WIDTH, HEIGHT)));
    group.finish();

    // Interleaved rounds: the ratio to trust on a shared machine.
    let rounds: usize = std::env::var("WHITTED_ROUNDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(61);
    let (mut t, mut g) = (Vec::new(), Vec::new());
    for round in 0..rounds {
        if round % 2 == 0 {
            t.push(time(|| typed.render(WIDTH, HEIGHT)));
            g.push(time(|| glam.render(WIDTH, HEIGHT)));
        } else {
            g.push(time(|| glam.render(WIDTH, HEIGHT)));
            t.push(time(|| typed.render(WIDTH, HEIGHT)));
        }
    }
    let (t_min, g_min) = (*t.iter().min().unwrap(), *g.iter().min().unwrap());
    let (t_med, g_med) = (median(&mut t), median(&mut g));
    println!(
        "whitted {WIDTH}x{HEIGHT}, {rounds} interleaved rounds: typed median {t_med:?}, \
         glam median {g_med:?}, ratio (median) {:.4}, ratio (min) {:.4}",
        t_med.as_secs_f64() / g_med.as_secs_f64(),
        t_min.as_secs_f64() / g_min.as_secs_f64(),
    );
    if let Ok(load) = std::fs::read_to_string("/proc/loadavg") {
        println!("loadavg: {}", load.trim());
    }
}
