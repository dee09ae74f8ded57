//! The worker threads: the pool that rasterization, the framebuffer's large fills and the `gl`
//! crate's parallel stages run on, how many threads it has, running groups of work on it, and
//! the accounting of workers spinning while they wait for another worker's work. Nothing else
//! in the crate touches threads except the scheduler (`crate::schedule`).

use std::sync::atomic::{AtomicUsize, Ordering::Relaxed};

/// The number of worker threads: the machine's available parallelism, at most 8; the
/// `FIXEDGL_THREADS` environment variable overrides it (read once per process).
pub fn raster_threads() -> usize {
    static N: std::sync::OnceLock<usize> = std::sync::OnceLock::new();
    *N.get_or_init(|| {
        std::env::var("FIXEDGL_THREADS")
            .ok()
            .and_then(|v| v.parse::<usize>().ok())
            .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
            .clamp(1, 8)
    })
}

/// The [`raster_threads`] worker threads (created on first use).
pub fn pool() -> &'static rayon::ThreadPool {
    static POOL: std::sync::OnceLock<rayon::ThreadPool> = std::sync::OnceLock::new();
    POOL.get_or_init(|| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(raster_threads())
            .thread_name(|i| format!("fixedgl-{i}"))
            .build()
            .expect("fixedgl: cannot start worker threads")
    })
}

/// Runs `run` on each group, on the worker threads: from a worker thread, the first group
/// there and the others on the other workers; from a thread outside the pool, all of them on
/// the workers while the calling thread blocks. (A worker woken while the calling thread
/// stays busy was often queued on the calling thread's CPU and waited there for
/// milliseconds while the other CPU idled: docs/performance-log.md, twelfth pass.)
pub fn run_groups<G: Send>(groups: Vec<G>, run: &(impl Fn(G) + Sync)) {
    fn spread<'s, G: Send + 's>(
        s: &rayon::Scope<'s>,
        groups: Vec<G>,
        run: &'s (impl Fn(G) + Sync),
    ) {
        let mut it = groups.into_iter();
        let Some(first) = it.next() else {
            return;
        };
        for g in it {
            s.spawn(move |_| run(g));
        }
        run(first);
    }
    if pool().current_thread_index().is_some() {
        pool().in_place_scope(|s| spread(s, groups, run));
    } else {
        pool().install(|| rayon::in_place_scope(|s| spread(s, groups, run)));
    }
}

/// Workers spinning while they wait for another worker's work (see [`spin_until`]).
static SPINNING: AtomicUsize = AtomicUsize::new(0);

/// Waits until `ready()` returns Some, running other pool work meanwhile (on a worker
/// thread) or yielding the CPU, counted as spinning for [`yield_to_spinning_workers`].
pub fn spin_until<T>(mut ready: impl FnMut() -> Option<T>) -> T {
    struct Counted;
    impl Drop for Counted {
        fn drop(&mut self) {
            SPINNING.fetch_sub(1, Relaxed);
        }
    }
    SPINNING.fetch_add(1, Relaxed);
    let _counted = Counted;
    loop {
        if let Some(v) = ready() {
            return v;
        }
        match rayon::yield_now() {
            Some(rayon::Yield::Executed) => {}
            _ => std::thread::yield_now(),
        }
    }
}

/// Yields the calling thread's CPU once when a worker spins waiting for another worker's
/// work: with more threads than CPUs (the application and two workers on two CPUs), the
/// worker waited for may be queued behind the caller. The application thread calls it where
/// it appends work to a queue the workers may still be draining.
pub fn yield_to_spinning_workers() {
    if SPINNING.load(Relaxed) > 0 {
        std::thread::yield_now();
    }
}

/// Sets every element of `v` to `x`, on the worker threads for large buffers (one thread
/// does not saturate the memory bandwidth).
pub fn fill<T: Copy + Send + Sync>(v: &mut [T], x: T) {
    const CHUNK: usize = 256 * 1024;
    if v.len() < 4 * CHUNK || raster_threads() < 2 {
        v.fill(x);
        return;
    }
    use rayon::prelude::*;
    pool().install(|| v.par_chunks_mut(CHUNK).for_each(|c| c.fill(x)));
}
