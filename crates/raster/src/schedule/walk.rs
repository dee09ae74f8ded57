//! Runs of rows: each thread owns one run of rows (cut by [`balanced_cuts`] for about equal
//! work), walks all triangles of the window in order and draws those reaching its rows,
//! setting each up as it goes (no set-up is written to memory); eight triangles at a time are
//! first tested for drawing nothing ([`reject8`], [`crate::FastPaths::BATCH`]). A thread done
//! with its run asks for rows: a thread with enough triangles left cuts its remaining rows
//! the same way and hands the rows above the cut, every triangle before the current one
//! drawn there, to it ([`Handoff`]).

use super::cuts::balanced_cuts;
use super::handoff::{
    Handoff, RunUnwind, HANDOFF_FIRST_GAP, HANDOFF_MIN_ROWS, HANDOFF_MIN_TRIANGLES,
};
use super::{clipped_rows, Window};
use crate::framebuffer::Framebuffer;
use crate::rast::{small, Band, Rasterizer};
use crate::setup::batch::{reject8, BatchState, Reject8};
use crate::setup::{Snapped, PREPARED_WORDS};
use crate::threads::run_groups;

/// Draws window `w` with rasterizer `r` on `threads` threads, one run of rows each.
pub fn draw<'f, const N: usize>(
    fb: &'f mut Framebuffer,
    r: &Rasterizer<'_>,
    w: Window<'_, N>,
    threads: usize,
) {
    let fb_height = fb.height;
    let region = r.region;
    if threads == 1 {
        let mut band = Band::new(fb.target(), r);
        walk(r, &mut band, w, 0, None);
        return;
    }
    #[cfg(test)]
    let forced = tests::FORCED_CUT.get();
    #[cfg(not(test))]
    let forced = 0;
    let cuts = if forced > 0 {
        let c = forced.min(fb_height - threads);
        (0..threads - 1).map(|k| c + k).collect()
    } else {
        balanced_cuts(
            w.prepared,
            &w.pieces,
            0..w.pieces.len(),
            fb_height,
            (region.1, region.3 - 1),
            threads,
        )
    };
    let bands: Vec<Band<'f>> = fb
        .target()
        .split_at_rows(cuts)
        .into_iter()
        .map(|t| Band::new(t, r))
        .collect();
    let handoff: Handoff<'f> = Handoff::new(bands.len());
    let run = |band: Band<'f>| {
        let mut work = Some((0, band));
        while let Some((start, mut band)) = work.take() {
            let unwind = RunUnwind(&handoff);
            walk(r, &mut band, w, start, Some(&handoff));
            drop(unwind);
            work = handoff.done_and_wait();
        }
    };
    run_groups(bands, &run);
}

/// Draws triangles `start..` of `w` where they reach `band`'s rows, offering rows to
/// `handoff` when a thread waits for some.
fn walk<'f, const N: usize>(
    r: &Rasterizer<'_>,
    band: &mut Band<'f>,
    w: Window<'_, N>,
    start: usize,
    handoff: Option<&Handoff<'f>>,
) {
    let (st, prepared, pieces) = (r.st, w.prepared, w.pieces);
    let flat = st.flat_shading;
    let nv = st.num_varyings.min(N);
    // Flat colours with interpolated texture coordinates: each triangle's varyings composed.
    let composed = flat && st.flat_count(nv) < nv;
    let n = pieces.len();
    let batch_ok = r.plan.batch && prepared.len() < i32::MAX as usize / PREPARED_WORDS;
    let mut rs = BatchState {
        region: r.region,
        rows: band.row_limit(),
        front_ccw: st.front_ccw,
        cull: st.cull,
    };
    let mut skip = 0u32;
    let mut batch: Option<Reject8> = None;
    // Batches left untested after one that neither skipped nor drew a triangle (meshes of
    // large triangles).
    let mut rest = 0u32;
    // No rows handed over before this triangle (after a cut that was not taken), and the
    // triangles to the next offer after one more is not taken: doubled after each, so that a
    // thread walking a long tail of triangles outside its rows (whose cuts are never taken:
    // no work there) does not sample the tail again every 1024 triangles.
    let mut next_offer = start;
    let mut offer_gap = HANDOFF_FIRST_GAP;
    let reaches = |band: &Band<'_>, y0: i32, y1: i32| {
        let (y0, y1) = (y0.max(r.region.1), y1.min(r.region.3 - 1));
        y0 <= y1 && band.reaches(y0, y1)
    };
    let mut i = start;
    while i < n {
        // A thread done with its rows takes some of these (start is a multiple of 8).
        if let Some(h) = handoff {
            if i.is_multiple_of(8)
                && i >= next_offer
                && n - i >= HANDOFF_MIN_TRIANGLES
                && h.rows_wanted()
            {
                next_offer = offer_rows(r, band, h, (i, n, offer_gap), w);
                offer_gap = if next_offer == i {
                    HANDOFF_FIRST_GAP
                } else {
                    offer_gap.saturating_mul(2)
                };
                rs.rows = band.row_limit();
            }
        }
        if batch_ok && i.is_multiple_of(8) {
            skip = 0;
            batch = None;
            if rest > 0 {
                rest -= 1;
            } else if i + 8 <= n {
                if let Some(b) = reject8(pieces.words8(i), prepared, &rs) {
                    skip = b.skip;
                    if skip == 0xFF {
                        // None of the eight draws here.
                        i += 8;
                        continue;
                    }
                    if skip == 0 && b.known == 0 {
                        rest = 3;
                    }
                    batch = Some(b);
                }
            }
        }
        let l = i % 8;
        i += 1;
        if skip >> l & 1 != 0 {
            continue;
        }
        let piece = pieces.get(i - 1);
        let p = crate::wide::map3(piece.0, |k| &prepared[k as usize]);
        let pos = [&p[0].pos, &p[1].pos, &p[2].pos];
        if let (Some(b), Some(_)) = (&batch, r.plan.small) {
            if b.known >> l & 1 != 0 {
                let known = (b.x0[l], b.y0[l], b.cover[l] as u32, b.ccw >> l & 1 != 0);
                if small::draw_known(r, band, known, pos, w.varyings(flat, piece)) {
                    continue;
                }
            }
        }
        if composed || !(p[0].inside() && p[1].inside() && p[2].inside()) {
            if let Some((y0, y1)) = clipped_rows(p) {
                if !reaches(band, y0, y1) {
                    continue;
                }
            }
            w.set_up_clipped(st, r.fb_height, i - 1, |s| r.draw_setup(band, &s));
            continue;
        }
        let Some(f) = Snapped::of(p) else {
            continue;
        };
        let (y0, y1) = f.rows();
        if !reaches(band, y0, y1) {
            continue;
        }
        r.draw_prepared(band, &f, pos, w.varyings(flat, piece));
    }
}

/// With a thread waiting for rows, at triangle `start` of `n`: hands this thread's rows from
/// a cut of its remaining work up (its rows lo..=hi, both sides at least
/// [`HANDOFF_MIN_ROWS`]) to that thread, which draws the triangles from `start` on there
/// (every triangle before `start` is drawn). Returns the triangle from which to offer rows
/// again: `start` after a hand-over, `gap` later after a cut not taken, `n` (never) when
/// the run is too short to cut.
fn offer_rows<'f, const N: usize>(
    r: &Rasterizer<'_>,
    band: &mut Band<'f>,
    h: &Handoff<'f>,
    (start, n, gap): (usize, usize, usize),
    w: Window<'_, N>,
) -> usize {
    let (lo, hi) = band.rows();
    if hi - lo + 1 < 2 * HANDOFF_MIN_ROWS {
        return n;
    }
    let not_taken = start + gap;
    let cut = balanced_cuts(w.prepared, &w.pieces, start..n, r.fb_height, (lo, hi), 2)[0] as i32;
    if !(lo + HANDOFF_MIN_ROWS..=hi + 1 - HANDOFF_MIN_ROWS).contains(&cut) {
        return not_taken;
    }
    if !h.offer(start, || band.split_off(cut as usize, r)) {
        return not_taken;
    }
    #[cfg(test)]
    tests::HANDOFFS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    start
}

#[cfg(test)]
pub(crate) mod tests {
    thread_local! {
        /// Forces the cuts of the runs of rows (first cut row; 0: balanced cuts).
        pub static FORCED_CUT: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
    }
    /// Rows handed over (for tests).
    pub static HANDOFFS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
}
