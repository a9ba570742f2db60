//! Process-unique identities of resource contents, so that backends can
//! upload a mesh or texture once and keep the GPU copy across frames.

use std::sync::atomic::{AtomicU64, Ordering};

/// The next unused identity (never 0).
pub(crate) fn next_id() -> u64 {
    static NEXT: AtomicU64 = AtomicU64::new(1);
    NEXT.fetch_add(1, Ordering::Relaxed)
}
