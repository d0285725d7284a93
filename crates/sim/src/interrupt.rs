//! A process-wide request to stop the running trials, e.g. from a Ctrl-C in a host language
//! (the signal is process-wide too). Trials check it at every progress report (every 200
//! control steps) and end with their `Interrupted` error; a study's remaining trials end at
//! once.

use std::sync::atomic::{AtomicBool, Ordering};

static REQUESTED: AtomicBool = AtomicBool::new(false);

/// Asks every running and following trial to stop.
pub fn request() {
    REQUESTED.store(true, Ordering::SeqCst);
}

/// Withdraws the request (before the next run).
pub fn clear() {
    REQUESTED.store(false, Ordering::SeqCst);
}

/// Whether a stop was requested.
pub fn requested() -> bool {
    REQUESTED.load(Ordering::Relaxed)
}
