//! Band-major: interleaved bands of [`BAND_ROWS`] rows dealt round-robin to the threads; each
//! thread bins the window's triangles into its bands, then draws band after band every
//! triangle binned there, so that a band's colour and depth rows stay in cache across the
//! triangles (windows of few, usually large, triangles). A triangle reaching several bands of
//! a thread is set up once for them ([`SetupCache`]).

use super::{clipped_rows, Window, BAND_ROWS, PARALLEL_MIN_PIXELS};
use crate::framebuffer::Framebuffer;
use crate::rast::{Band, Rasterizer};
use crate::setup::{Snapped, TriangleSetup};
use crate::threads::run_groups;

/// Draws window `w` with rasterizer `r` on `threads` threads, band-major.
pub fn draw<const N: usize>(
    fb: &mut Framebuffer,
    r: &Rasterizer<'_>,
    w: Window<'_, N>,
    threads: usize,
) {
    let n = w.pieces.len();
    let region = r.region;
    // The pixel box each triangle may reach (clipped ones: its rows when known, every column),
    // clipped to the region (empty: x0 > x1 or y0 > y1).
    let extent = |i: usize| -> (i32, i32, i32, i32) {
        let p = w.pieces.get(i).0.map(|k| &w.prepared[k as usize]);
        let (x0, x1, y0, y1) = if p.iter().all(|p| p.inside()) {
            match Snapped::of(p) {
                Some(f) => {
                    let xs = f.xs;
                    let (lo, hi) = (xs[0].min(xs[1]).min(xs[2]), xs[0].max(xs[1]).max(xs[2]));
                    let (x0, x1) = crate::setup::pixel_centres(lo as i64, hi as i64);
                    let (y0, y1) = f.rows();
                    (x0, x1, y0, y1)
                }
                None => (0, -1, 0, -1),
            }
        } else {
            let (y0, y1) = clipped_rows(p).unwrap_or((region.1, region.3 - 1));
            (region.0, region.2 - 1, y0, y1)
        };
        (
            x0.max(region.0),
            x1.min(region.2 - 1),
            y0.max(region.1),
            y1.min(region.3 - 1),
        )
    };
    // Below PARALLEL_MIN_PIXELS of boxes, one band of the whole framebuffer on one thread;
    // else bands, also on one thread (a band's rows stay in cache across the triangles).
    let mut work = 0i64;
    for i in 0..n {
        let (x0, x1, y0, y1) = extent(i);
        work += (x1 - x0 + 1).max(0) as i64 * (y1 - y0 + 1).max(0) as i64;
        if work >= PARALLEL_MIN_PIXELS {
            break;
        }
    }
    if work < PARALLEL_MIN_PIXELS {
        let mut band = Band::new(fb.target(), r);
        for i in 0..n {
            draw_one(r, &mut band, w, i, None);
        }
        return;
    }
    let mut groups: Vec<(usize, Vec<Band<'_>>)> = (0..threads).map(|t| (t, Vec::new())).collect();
    for (i, t) in fb.target().split_rows(BAND_ROWS).into_iter().enumerate() {
        groups[i % threads].1.push(Band::new(t, r));
    }
    let run = |(tid, mut bands): (usize, Vec<Band<'_>>)| {
        // (One thread owns every band: owned_bands with one thread is every band.)
        let mut bins: Vec<Vec<u32>> = vec![Vec::new(); bands.len()];
        for i in 0..n {
            let (x0, x1, y0, y1) = extent(i);
            if x0 > x1 || y0 > y1 {
                continue;
            }
            for bin in &mut bins[owned_bands(tid, threads, y0, y1)] {
                bin.push(i as u32);
            }
        }
        let mut cache = SetupCache::new(n);
        for (band, bin) in bands.iter_mut().zip(&bins) {
            for &i in bin {
                draw_one(r, band, w, i as usize, Some(&mut cache));
            }
        }
    };
    if threads == 1 {
        return groups.into_iter().for_each(run);
    }
    run_groups(groups, &run);
}

/// Draws triangle `i` of `w` into `band`: clipped, or through the rasterizer's choice of
/// path ([`Rasterizer::draw_prepared`]'s, with the set-up taken from `cache` when given).
#[inline]
fn draw_one<const N: usize>(
    r: &Rasterizer<'_>,
    band: &mut Band<'_>,
    w: Window<'_, N>,
    i: usize,
    cache: Option<&mut SetupCache<N>>,
) {
    let piece = w.pieces.get(i);
    let p = piece.0.map(|k| &w.prepared[k as usize]);
    let (st, h) = (r.st, r.fb_height);
    if !(p[0].inside() && p[1].inside() && p[2].inside()) {
        match cache {
            Some(c) => {
                for s in c.get(i, |emit| w.set_up_clipped(st, h, i, emit)) {
                    r.draw_setup(band, s);
                }
            }
            None => w.set_up_clipped(st, h, i, |s| r.draw_setup(band, &s)),
        }
        return;
    }
    let Some(f) = Snapped::of(p) else {
        return;
    };
    let pos = [&p[0].pos, &p[1].pos, &p[2].pos];
    let nv = st.num_varyings.min(N);
    if st.flat_shading && st.flat_count(nv) < nv {
        // Flat colours, interpolated texture coordinates: composed per triangle.
        return w.set_up_clipped(st, h, i, |s| r.draw_setup(band, &s));
    }
    let var = w.varyings(st.flat_shading, piece);
    match cache {
        None => r.draw_prepared(band, &f, pos, var),
        Some(c) => {
            if r.small_takes(band, &f, pos, var) {
                return;
            }
            let set_up = |emit: &mut dyn FnMut(TriangleSetup<N>)| {
                if let Some(s) = r.set_up(&f, pos, var) {
                    emit(s);
                }
            };
            for s in c.get(i, set_up) {
                r.draw_setup(band, s);
            }
        }
    }
}

/// The set-ups of a window's triangles, computed when first needed by one of a thread's
/// bands and kept for its others.
struct SetupCache<const N: usize> {
    /// Per triangle: (first, count) in `setups`, first u32::MAX while not computed.
    index: Vec<(u32, u32)>,
    setups: Vec<TriangleSetup<N>>,
}

impl<const N: usize> SetupCache<N> {
    fn new(n: usize) -> SetupCache<N> {
        SetupCache {
            index: vec![(u32::MAX, 0); n],
            setups: Vec::new(),
        }
    }

    /// Triangle `i`'s set-ups, from `compute` (handing each to its argument) the first time.
    fn get(
        &mut self,
        i: usize,
        compute: impl FnOnce(&mut dyn FnMut(TriangleSetup<N>)),
    ) -> &[TriangleSetup<N>] {
        if self.index[i].0 == u32::MAX {
            let first = self.setups.len();
            compute(&mut |s| self.setups.push(s));
            self.index[i] = (first as u32, (self.setups.len() - first) as u32);
        }
        let (a, k) = self.index[i];
        &self.setups[a as usize..(a + k) as usize]
    }
}

/// With `threads` threads each owning every `threads`-th band of [`BAND_ROWS`] rows from band
/// `tid`: the positions in thread `tid`'s own list of its bands that GL rows y0..=y1
/// (non-negative, y0 ≤ y1) reach (empty when none). BAND_ROWS is a power of two (no division).
#[inline(always)]
fn owned_bands(tid: usize, threads: usize, y0: i32, y1: i32) -> std::ops::Range<usize> {
    let shift = BAND_ROWS.trailing_zeros();
    let (b0, b1) = ((y0 as usize) >> shift, (y1 as usize) >> shift);
    // The first band of this thread at or after b0; two threads own the even and odd bands.
    let first = if threads == 2 {
        b0 + ((tid ^ b0) & 1)
    } else {
        b0 + (tid + threads - b0 % threads) % threads
    };
    if first > b1 {
        return 0..0;
    }
    let k0 = if threads == 2 {
        first >> 1
    } else {
        first / threads
    };
    let n = if threads == 2 {
        ((b1 - first) >> 1) + 1
    } else {
        (b1 - first) / threads + 1
    };
    k0..k0 + n
}
