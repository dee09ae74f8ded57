//! Rows handed from a rasterizing thread still drawing to one done with its own (runs of
//! rows): the giver stops before triangle `start` at a row cut and hands the rows above it,
//! with every triangle before `start` drawn there, to the taker, which draws the triangles
//! from `start` on there. Each row still sees every triangle in order.

use crate::rast::Band;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering::*};
use std::sync::{Mutex, PoisonError};

/// Rows handed over: the first triangle to draw there, and the band.
pub type Handed<'f> = (usize, Band<'f>);

pub struct Handoff<'f> {
    /// A thread is waiting for rows.
    wanted: AtomicBool,
    /// Rows handed over and not yet taken.
    slot: Mutex<Option<Handed<'f>>>,
    /// Runs of rows being drawn or handed over and not yet taken.
    running: AtomicUsize,
    /// A run panicked: nobody waits for rows any more (the panic continues in the caller).
    aborted: AtomicBool,
}

/// A thread hands rows over only with at least this many triangles left to draw (a mesh of
/// about a thousand large triangles, the 23 × 23 sphere at 1024², had one thread draw a third
/// more than the other while the other waited, with 1024 here).
pub const HANDOFF_MIN_TRIANGLES: usize = 128;
/// Triangles before a thread whose offer of rows was not taken offers again (then twice as
/// many after each offer not taken).
pub const HANDOFF_FIRST_GAP: usize = 1024;
/// The least rows each side of a handed-over cut keeps.
pub const HANDOFF_MIN_ROWS: i32 = 16;

/// Held while a run of rows is drawn: a panic in it counts the run done and stops the
/// waiting, so that the other threads finish and the panic reaches the caller.
pub struct RunUnwind<'h, 'f>(pub &'h Handoff<'f>);

impl Drop for RunUnwind<'_, '_> {
    fn drop(&mut self) {
        if std::thread::panicking() {
            self.0.aborted.store(true, Release);
            self.0.running.fetch_sub(1, AcqRel);
        }
    }
}

impl<'f> Handoff<'f> {
    /// The hand-off of `runs` runs of rows.
    pub fn new(runs: usize) -> Handoff<'f> {
        Handoff {
            wanted: false.into(),
            slot: Mutex::new(None),
            running: runs.into(),
            aborted: false.into(),
        }
    }

    /// Whether a thread waits for rows (cheap: tested every eight triangles).
    #[inline(always)]
    pub fn rows_wanted(&self) -> bool {
        self.wanted.load(Relaxed)
    }

    /// Called by a thread done with its run of rows: rows handed over to it, or None once
    /// no thread has any left to draw. Meanwhile the thread runs other pool work or yields.
    pub fn done_and_wait(&self) -> Option<Handed<'f>> {
        self.running.fetch_sub(1, AcqRel);
        crate::threads::spin_until(|| {
            // Under the slot's lock, as rows are handed over: asks only while the slot is
            // empty, so no rows are handed over to nobody.
            let mut slot = self.slot.lock().unwrap_or_else(PoisonError::into_inner);
            if let Some(w) = slot.take() {
                return Some(Some(w));
            }
            // (Rows are handed over only while counted in `running`.)
            if self.running.load(Acquire) == 0 || self.aborted.load(Acquire) {
                return Some(None);
            }
            self.wanted.store(true, Release);
            None
        })
    }

    /// Hands the band `split()` cuts off (with the triangles from `start` on to draw there)
    /// to the waiting thread, when one still waits and the slot is free; true when handed
    /// over (`split` is called only then).
    pub fn offer(&self, start: usize, split: impl FnOnce() -> Band<'f>) -> bool {
        let mut slot = self.slot.lock().unwrap_or_else(PoisonError::into_inner);
        if slot.is_some() || !self.wanted.swap(false, AcqRel) {
            return false;
        }
        self.running.fetch_add(1, Relaxed);
        *slot = Some((start, split()));
        true
    }
}
