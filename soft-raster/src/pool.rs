//! The worker threads of a rasterizer's own pool
//! ([`Rasterizer::with_threads`](crate::Rasterizer::with_threads)), each
//! pinned to one CPU.
//!
//! Why: a frame is a few milliseconds of work after which the workers
//! sleep. Woken for the next frame, Linux often runs both workers of a
//! two-thread pool on the CPU of the thread that woke them, and the load
//! balancer moves one away only some milliseconds later: after 30 ms of
//! other work on the calling thread, the next five frames of the 2k sphere
//! at 640×480 took 2.3–3.8 ms instead of 1.7 ms, slower than one thread
//! (2 cores; `frametime` with a gap before every sixth frame). Pinned, the
//! frames after such a gap take what back-to-back frames take. A renderer
//! benchmarked against another in turn, or called once per frame of an
//! application, is in that case every frame.
//!
//! CPUs are handed out round-robin over the process's allowed CPUs, across
//! all pools, first CPUs of distinct cores, then their SMT siblings: several
//! rasterizers share the machine instead of piling onto its first CPUs.
//! Pinning is a placement hint; where it is unavailable (not Linux, or the
//! system refuses) the workers run unpinned, with the same output.

use std::sync::atomic::{AtomicUsize, Ordering};

use crate::error::DrawError;

/// A pool of `threads` workers, each pinned to a CPU (see the module).
pub(crate) fn pinned_pool(threads: usize) -> Result<rayon::ThreadPool, DrawError> {
    let cpus = placement::allowed_cpus();
    let threads = threads.max(1);
    // The pool's slots are taken at once, when it is built, and worker `i`
    // gets the `i`-th: taken as each worker started, the slots of pools
    // built together interleaved, and both workers of a two-thread pool
    // could land on one CPU (they did, in about half the peers runs, with
    // the 1-thread pool built just before: 2 threads then ran as one).
    let first = take_slots(threads);
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .start_handler(move |worker| {
            if !cpus.is_empty() {
                placement::pin_current_thread(cpus[first.wrapping_add(worker) % cpus.len()]);
            }
        })
        .build()
        .map_err(|e| DrawError::ThreadPool(e.to_string()))
}

/// The first of `n` consecutive CPU slots, counted over all pools of the
/// process.
fn take_slots(n: usize) -> usize {
    static NEXT: AtomicUsize = AtomicUsize::new(0);
    NEXT.fetch_add(n, Ordering::Relaxed)
}

#[cfg(target_os = "linux")]
mod placement {
    use rustix::thread::{CpuSet, sched_getaffinity, sched_setaffinity};

    /// The CPUs this thread may run on, the first of each core first (by
    /// `thread_siblings_list`, where sysfs tells), in id order otherwise.
    pub(super) fn allowed_cpus() -> Vec<usize> {
        let Ok(set) = sched_getaffinity(None) else {
            return Vec::new();
        };
        let mut cpus: Vec<usize> = (0..CpuSet::MAX_CPU).filter(|&c| set.is_set(c)).collect();
        // Stable: within each group, id order. Cached: each key reads sysfs.
        cpus.sort_by_cached_key(|&c| first_sibling(c).is_some_and(|first| first != c));
        cpus
    }

    /// The lowest-numbered SMT sibling of `cpu` (itself included).
    pub(super) fn first_sibling(cpu: usize) -> Option<usize> {
        let path = format!("/sys/devices/system/cpu/cpu{cpu}/topology/thread_siblings_list");
        let list = std::fs::read_to_string(path).ok()?;
        let first = list.trim().split([',', '-']).next()?;
        first.parse().ok()
    }

    /// Pins the calling thread to `cpu`; a refusal leaves it unpinned.
    pub(super) fn pin_current_thread(cpu: usize) {
        let mut set = CpuSet::new();
        set.set(cpu);
        // A hint only: the thread runs correctly wherever it runs.
        let _ = sched_setaffinity(None, &set);
    }
}

#[cfg(not(target_os = "linux"))]
mod placement {
    /// No placement off Linux.
    pub(super) fn allowed_cpus() -> Vec<usize> {
        Vec::new()
    }

    pub(super) fn pin_current_thread(_: usize) {}
}

#[cfg(all(test, target_os = "linux"))]
mod tests {
    use super::*;

    #[test]
    fn workers_are_spread_over_the_allowed_cpus() {
        let allowed = placement::allowed_cpus();
        assert!(!allowed.is_empty(), "sched_getaffinity failed");
        let threads = allowed.len().min(4);
        let affinity = || {
            let set = rustix::thread::sched_getaffinity(None).expect("affinity");
            (0..rustix::thread::CpuSet::MAX_CPU)
                .filter(|&c| set.is_set(c))
                .collect::<Vec<usize>>()
        };
        // Whether this system lets a thread pin itself (a sandbox may not):
        // if not, the workers must run unpinned, on every allowed CPU.
        let first = allowed[0];
        let pinnable = std::thread::spawn(move || {
            placement::pin_current_thread(first);
            affinity() == [first]
        })
        .join()
        .expect("probe thread");
        let pool = pinned_pool(threads).expect("pool");
        let workers: Vec<Vec<usize>> = pool.broadcast(|_| affinity());
        assert_eq!(workers.len(), threads);
        let mut all = allowed.clone();
        all.sort_unstable();
        for cpus in workers {
            if pinnable {
                assert_eq!(cpus.len(), 1, "a worker pinned to one CPU: {cpus:?}");
                assert!(allowed.contains(&cpus[0]), "{cpus:?} outside {allowed:?}");
            } else {
                assert_eq!(cpus, all, "an unpinnable worker keeps the allowed CPUs");
            }
        }
    }

    #[test]
    fn the_workers_of_a_pool_get_distinct_cpus_when_pools_are_built_together() {
        let allowed = placement::allowed_cpus();
        if allowed.len() < 2 {
            return; // One CPU: nothing to spread over.
        }
        let affinity = || {
            let set = rustix::thread::sched_getaffinity(None).expect("affinity");
            (0..rustix::thread::CpuSet::MAX_CPU)
                .filter(|&c| set.is_set(c))
                .collect::<Vec<usize>>()
        };
        for _ in 0..20 {
            // Pools built at once on several threads, as a benchmark
            // building a 1-thread and a 2-thread renderer does.
            let pools: Vec<rayon::ThreadPool> = (0..3)
                .map(|k| std::thread::spawn(move || pinned_pool(1 + k % 2).expect("pool")))
                .collect::<Vec<_>>()
                .into_iter()
                .map(|h| h.join().expect("builder"))
                .collect();
            for pool in &pools {
                let mut cpus: Vec<Vec<usize>> = pool.broadcast(|_| affinity());
                if cpus.iter().any(|c| c.len() != 1) {
                    return; // This system refuses pinning (checked above).
                }
                cpus.sort_unstable();
                cpus.dedup();
                assert_eq!(cpus.len(), pool.current_num_threads(), "{cpus:?}");
            }
        }
    }

    #[test]
    fn each_allowed_cpu_once_first_cpus_of_cores_first() {
        let cpus = placement::allowed_cpus();
        let mut sorted = cpus.clone();
        sorted.sort_unstable();
        sorted.dedup();
        assert_eq!(sorted.len(), cpus.len(), "each allowed CPU once");
        let secondary = |c: usize| placement::first_sibling(c).is_some_and(|f| f != c);
        if let Some(k) = cpus.iter().position(|&c| secondary(c)) {
            assert!(cpus[k..].iter().all(|&c| secondary(c)), "{cpus:?}");
        }
    }
}
