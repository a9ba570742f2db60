//! The resolve of a rendered 1080p frame into an image (`Target::write_image`,
//! what `SoftBackend::render_into` adds to a frame), on one thread and on
//! two: the copy is memory-bound, and its rows are split over the threads.
//! Compare the two times of one run.
//!
//! `cargo bench -p soft-raster --bench resolve`

use std::sync::Arc;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use shaders::Image;
use soft_raster::SoftBackend;
use typed_math::{Color, Srgba8};

#[path = "common/mod.rs"]
#[allow(dead_code)]
mod scenes;

fn resolve(c: &mut Criterion) {
    let scene = scenes::sphere(46, 23, scenes::distance_for(0.87), 1920, 1080);
    let mut backend = SoftBackend::new();
    let target = backend.render_to_target(&scene).expect("render");
    let mut image = Image::new(1, 1, Color::<Srgba8>::TRANSPARENT).expect("image");
    let mut group = c.benchmark_group("resolve 1920×1080");
    group.measurement_time(Duration::from_secs(3));
    for threads in [1, 2] {
        let pool = Arc::new(
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .expect("pool"),
        );
        group.bench_function(format!("{threads} threads"), |b| {
            b.iter(|| pool.install(|| target.write_image(&mut image).expect("resolve")))
        });
    }
    group.finish();
}

criterion_group!(benches, resolve);
criterion_main!(benches);
