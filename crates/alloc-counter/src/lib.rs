//! A global allocator that counts this thread's allocations, for tests that prove a hot path
//! allocates nothing. In a test binary:
//!
//! ```text
//! #[global_allocator]
//! static GLOBAL: alloc_counter::Counting = alloc_counter::Counting;
//! let before = alloc_counter::allocations();
//! hot_path();
//! assert_eq!(alloc_counter::allocations() - before, 0);
//! ```
//!
//! Per-thread, because the test harness runs tests (and allocates) on other threads. It also
//! keeps the thread's peak heap ([`reset_peak`], [`peak_bytes`]), for tests that bound what
//! refusing a bad input costs.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

/// The counting allocator (forwards to the system allocator).
pub struct Counting;

thread_local! {
    static ALLOCS: Cell<usize> = const { Cell::new(0) };
    static LIVE: Cell<isize> = const { Cell::new(0) };
    static PEAK: Cell<isize> = const { Cell::new(0) };
}

/// Allocations (and reallocations) made so far on this thread.
pub fn allocations() -> usize {
    ALLOCS.with(|c| c.get())
}

/// Starts measuring this thread's peak heap: from now, [`peak_bytes`] is the most bytes
/// allocated on it and not yet freed at any moment.
pub fn reset_peak() {
    LIVE.with(|l| l.set(0));
    PEAK.with(|p| p.set(0));
}

/// The most bytes this thread held at once since [`reset_peak`] (what it allocated then).
pub fn peak_bytes() -> usize {
    PEAK.with(|p| p.get().max(0) as usize)
}

fn held(delta: isize) {
    let _ = LIVE.try_with(|l| {
        let now = l.get() + delta;
        l.set(now);
        let _ = PEAK.try_with(|p| p.set(p.get().max(now)));
    });
}

// SAFETY: forwards every call to `System` unchanged; the counter is a const-initialised
// thread-local, which never allocates.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        let _ = ALLOCS.try_with(|c| c.set(c.get() + 1));
        held(l.size() as isize);
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        held(-(l.size() as isize));
        unsafe { System.dealloc(p, l) }
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, n: usize) -> *mut u8 {
        let _ = ALLOCS.try_with(|c| c.set(c.get() + 1));
        // Both blocks may be held while the old one is copied.
        held(n as isize);
        held(-(l.size() as isize));
        unsafe { System.realloc(p, l, n) }
    }
}
