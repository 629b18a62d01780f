//! The crate's thread pool.
//!
//! Kernels run inside [`install`], on a rayon pool owned by this crate rather than rayon's global
//! pool, so that the thread count can be changed at any time ([`set_num_threads`]) — rayon's
//! global pool can be configured only once per process. The default is the environment variable
//! `RUBBERTRAC_NUM_THREADS`, else `RAYON_NUM_THREADS`, else the number of logical CPUs.

use std::sync::{Arc, RwLock};

use crate::error::{Error, Result};

/// The largest thread count [`set_num_threads`] accepts (the Python layer reads it from
/// `_core.limits()`).
pub const MAX_THREADS: usize = 4096;

static POOL: RwLock<Option<Arc<rayon::ThreadPool>>> = RwLock::new(None);

fn default_threads() -> usize {
    for var in ["RUBBERTRAC_NUM_THREADS", "RAYON_NUM_THREADS"] {
        if let Some(n) = std::env::var(var).ok().and_then(|s| s.trim().parse::<usize>().ok()) {
            if n > 0 {
                return n;
            }
        }
    }
    std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1)
}

fn build(n: usize) -> Result<Arc<rayon::ThreadPool>> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(n)
        .thread_name(|i| format!("rubbertrac-{i}"))
        .build()
        .map(Arc::new)
        .map_err(|e| Error::parameter("num_threads", n, "a thread count the OS can start").with_reason(e))
}

impl Error {
    fn with_reason(self, e: rayon::ThreadPoolBuildError) -> Self {
        match self {
            Error::InvalidParameter { name, value, expected } => {
                Error::InvalidParameter { name, value: format!("{value} ({e})"), expected }
            }
            other => other,
        }
    }
}

fn pool() -> Arc<rayon::ThreadPool> {
    if let Ok(guard) = POOL.read() {
        if let Some(p) = guard.as_ref() {
            return Arc::clone(p);
        }
    }
    let mut guard = POOL.write().unwrap_or_else(|poisoned| poisoned.into_inner());
    if let Some(p) = guard.as_ref() {
        return Arc::clone(p);
    }
    // A pool of the default size; if the OS refuses threads, fall back to one thread, which
    // cannot fail in practice (rayon then runs on the calling thread plus one worker).
    let p = build(default_threads())
        .or_else(|_| build(1))
        .unwrap_or_else(|e| panic!("cannot start a single worker thread: {e}")); // ok: OS failure, not user input
    *guard = Some(Arc::clone(&p));
    p
}

/// Sets the number of worker threads for all later kernels; `0` restores the default.
///
/// Kernels already running keep the pool they started on.
pub fn set_num_threads(n: usize) -> Result<()> {
    let n = if n == 0 { default_threads() } else { n };
    if n > MAX_THREADS {
        return Err(Error::parameter("num_threads", n, "between 0 and 4096 (MAX_THREADS)"));
    }
    let p = build(n)?;
    let mut guard = POOL.write().unwrap_or_else(|poisoned| poisoned.into_inner());
    *guard = Some(p);
    Ok(())
}

/// The number of worker threads kernels run on.
pub fn num_threads() -> usize {
    pool().current_num_threads()
}

/// Runs `f` on the crate's pool; rayon calls inside `f` use that pool.
pub fn install<R: Send>(f: impl FnOnce() -> R + Send) -> R {
    pool().install(f)
}

/// The first index of `data` whose element fails `ok`, scanned in parallel in chunks of
/// [`crate::tolerances::SCAN_PAR_CHUNK`] (a per-element `position_first` costs rayon's
/// splitting and short-circuit bookkeeping per element: 5–10× the test itself for a cheap
/// predicate). Call inside [`install`].
pub fn first_failing<T: Sync>(data: &[T], ok: impl Fn(&T) -> bool + Sync) -> Option<usize> {
    use rayon::prelude::*;
    let ch = crate::tolerances::SCAN_PAR_CHUNK;
    // `fold` with `&`, not `all`: no early exit inside a chunk, so the test vectorises.
    let c = data.par_chunks(ch).position_first(|c| !c.iter().fold(true, |acc, x| acc & ok(x)))?;
    let start = c * ch;
    data[start..].iter().position(|x| !ok(x)).map(|j| start + j)
}
