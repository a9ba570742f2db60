//! Steady-state drawing allocates a constant number of times per draw,
//! whatever the triangle count. Its own test binary: the counting global
//! allocator sees every thread, so nothing else may run beside it.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicU64, Ordering};

use soft_raster::{Blend, ColorFormat, CullMode, PipelineState, Rasterizer, Target};
use typed_math::{ClipPoint, linear_rgba};

struct Counting;

static ALLOCATIONS: AtomicU64 = AtomicU64::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// A seeded scene of `n` small triangles, some clipped.
fn scene(n: usize) -> (Vec<(ClipPoint, f32)>, Vec<u32>) {
    let mut s = 12345u64;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 40) as f32 / (1u64 << 24) as f32
    };
    let mut verts = Vec::with_capacity(3 * n);
    for _ in 0..n {
        let (cx, cy) = (next() * 2.4 - 1.2, next() * 2.4 - 1.2);
        let z = next() * 1.1 - 0.05;
        for _ in 0..3 {
            let w = 0.5 + next();
            let (x, y) = (cx + next() * 0.2 - 0.1, cy + next() * 0.2 - 0.1);
            let z = z + next() * 0.2 - 0.1;
            verts.push((ClipPoint::new(x * w, y * w, z * w, w), next()));
        }
    }
    let idx = (0..3 * n as u32).collect();
    (verts, idx)
}

fn allocations_of_second_draw(n: usize, threads: usize) -> u64 {
    let (verts, idx) = scene(n);
    let mut target = Target::new(300, 200, ColorFormat::Rgba8Srgb).unwrap();
    let mut raster = Rasterizer::<f32>::with_threads(threads).unwrap();
    let state = PipelineState {
        cull: CullMode::None,
        blend: Blend::AlphaOver,
        ..PipelineState::default()
    };
    let mut draw = |target: &mut Target| {
        target.clear(linear_rgba(0.0, 0.0, 0.0, 1.0), 1.0);
        raster
            .draw(
                target,
                &state,
                &verts,
                &idx,
                |v| *v,
                |f| Some(linear_rgba(f.varyings, 0.5, 0.25, 0.5)),
            )
            .unwrap()
    };
    let warm = draw(&mut target);
    assert!(warm.triangles_rasterized > n as u64 / 2, "{warm:?}");
    assert!(warm.triangles_clipped > 0, "{warm:?}");
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    let stats = draw(&mut target);
    let count = ALLOCATIONS.load(Ordering::SeqCst) - before;
    assert_eq!(stats, warm);
    count
}

#[test]
fn allocations_per_draw_do_not_depend_on_the_triangle_count() {
    for threads in [1, 4] {
        let small = allocations_of_second_draw(1_000, threads);
        let large = allocations_of_second_draw(100_000, threads);
        eprintln!("{threads} threads: {small} allocations for 1k triangles, {large} for 100k");
        assert_eq!(small, large, "{threads} threads");
        assert!(small <= 4, "{small} allocations per draw");
    }
}
