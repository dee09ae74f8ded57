//! The plain-state kernel over a set-up triangle's covered spans: each row's span in groups
//! of eight pixels on the row's grid of eight (so that a group's loads meet an earlier
//! group's stores at the same address), and two consecutive rows whose spans fit in one
//! four-pixel window together (narrow triangles). Groups may reach into a row's padding
//! (rows are [`crate::framebuffer::row_stride`] pixels apart, a multiple of 16): those lanes
//! are never live and are written back unchanged.

use super::{in_range, masked_group, masked_pair, DepthState, SpanPlanes};
use crate::framebuffer::{ColorRows, Target};
use crate::wide::{prefetch, F32x8, I32x8};

/// Spans [`draw_spans`] looks ahead to ask for the depth and colour lines of: spans are drawn
/// bottom row first, and every row of a row-major framebuffer lies on its own pages, where
/// the hardware prefetchers do not follow.
const PREFETCH_ROWS: usize = 3;
/// The widest span (pixels less one) [`draw_spans`] prefetches: along longer spans the
/// hardware prefetchers keep up, and rows ahead of them would not stay in L1.
const PREFETCH_SPAN: i32 = 128;

/// Draws the spans `(y, lo, hi)` (consecutive GL rows, bottom row first, inside the band)
/// of a triangle with planes `sp` on a framebuffer `h` rows high, for depth mode `MODE` of
/// `ds` (`DepthState::mode`): two consecutive rows whose spans fit in one four-pixel window
/// together, other spans row by row, each after asking for the lines of the span
/// [`PREFETCH_ROWS`] ahead.
#[inline(never)]
pub fn draw_spans<const MODE: u8>(
    t: &mut Target,
    ds: Option<DepthState>,
    sp: &SpanPlanes,
    h: i32,
    spans: &[(i32, i32, i32)],
) {
    let (stride, row0) = (t.stride, t.row0);
    let ColorRows::Rgba8(color) = &mut t.color else {
        return;
    };
    let mut depth = t.depth.as_deref_mut().filter(|_| ds.is_some());
    let ds = ds.unwrap_or(DepthState::new(crate::CompareFunc::Always, false, 0));
    let mut i = 0;
    while i < spans.len() {
        let (y, lo, hi) = spans[i];
        if let Some(&(ya, loa, hia)) = spans.get(i + PREFETCH_ROWS) {
            if hia - loa <= PREFETCH_SPAN {
                let base = (ya as usize - row0) * stride;
                prefetch_row(color, depth.as_deref(), base, loa, hia, stride);
            }
        }
        let pair = spans
            .get(i + 1)
            .filter(|&&(y1, lo1, hi1)| y1 == y + 1 && hi.max(hi1) - lo.min(lo1) < 4);
        let Some(&(y1, lo1, hi1)) = pair else {
            let base = (y as usize - row0) * stride;
            let crow = &mut color[base..base + stride];
            let drow = depth.as_deref_mut().map(|d| &mut d[base..base + stride]);
            let yd = (h - 1 - y) as f32;
            span_row::<MODE>(crow, drow, ds, (lo, hi), yd, sp);
            i += 1;
            continue;
        };
        // lo..=hi and lo1..=hi1 lie in s..s+4, inside the rows' stride.
        let s = (lo.min(lo1) as usize).min(stride - 4);
        let b0 = (y as usize - row0) * stride;
        let (r0, r1) = color[b0..b0 + 2 * stride].split_at_mut(stride);
        let c0: &mut [[u8; 4]; 4] = (&mut r0[s..s + 4]).try_into().expect("window");
        let c1: &mut [[u8; 4]; 4] = (&mut r1[s..s + 4]).try_into().expect("window");
        let d = depth.as_deref_mut().map(|d| {
            let (d0, d1) = d[b0..b0 + 2 * stride].split_at_mut(stride);
            let d0: &mut [u32; 4] = (&mut d0[s..s + 4]).try_into().expect("window");
            let d1: &mut [u32; 4] = (&mut d1[s..s + 4]).try_into().expect("window");
            [d0, d1]
        });
        let yd = [(h - 1 - y) as f32, (h - 1 - y1) as f32];
        plain_pair([c0, c1], (d, ds), [(lo, hi), (lo1, hi1)], s as i32, yd, sp);
        i += 2;
    }
}

/// Asks for the depth and colour lines of columns `lo - 8..=hi + 8` of the row at `base`.
#[inline(always)]
fn prefetch_row(
    color: &[[u8; 4]],
    depth: Option<&[u32]>,
    base: usize,
    lo: i32,
    hi: i32,
    stride: usize,
) {
    let (l, r) = (
        (lo - 8).max(0) as usize,
        (hi + 8).min(stride as i32 - 1) as usize,
    );
    // Every 16 pixels from l, and r (the last line when the steps passed it).
    let mut x = l;
    loop {
        prefetch(color.as_ptr().wrapping_add(base + x));
        if let Some(d) = depth {
            prefetch(d.as_ptr().wrapping_add(base + x));
        }
        if x == r {
            break;
        }
        x = (x + 16).min(r);
    }
}

/// The covered span `lo..=hi` of one row (`c`/`d`: the row's colours and depths, a stride
/// long) on y-down row `yd`, in groups of eight on the row's grid of eight.
#[inline(always)]
pub fn span_row<const MODE: u8>(
    c: &mut [[u8; 4]],
    mut d: Option<&mut [u32]>,
    ds: DepthState,
    (lo, hi): (i32, i32),
    yd: f32,
    sp: &SpanPlanes,
) {
    let lane = I32x8::lanes();
    let yf = F32x8::splat(yd);
    let vhi = I32x8::splat(hi.min(i32::MAX - 1));
    let mut x = lo;
    while x <= hi {
        let start = x as usize & !7;
        let xs = start as i32;
        let xi = I32x8::splat(xs) + lane;
        // Lanes left of x were drawn by the previous group (or are left of the span).
        let live = if xs >= x && xs + 7 <= hi {
            I32x8::splat(-1)
        } else {
            in_range(xi, I32x8::splat(x), vhi)
        };
        let xf = F32x8::from_i32(xi);
        let cg: &mut [[u8; 4]; 8] = (&mut c[start..start + 8]).try_into().expect("group");
        let dg = d.as_deref_mut().map(|d| {
            let d: &mut [u32; 8] = (&mut d[start..start + 8]).try_into().expect("group");
            d
        });
        masked_group(cg, dg, |stored| {
            sp.shade::<MODE>(xf, yf, live, (stored, ds))
        });
        x = xs + 8;
    }
}

/// Four pixels starting at pixel `x` of two consecutive rows (lanes 0–3: `c[0]` on y-down
/// row `yd[0]` with covered pixels `live[0]`; lanes 4–7: the row below in GL terms), for
/// narrow triangles.
#[inline(always)]
pub fn plain_pair(
    c: [&mut [[u8; 4]; 4]; 2],
    (depth, ds): (Option<[&mut [u32; 4]; 2]>, DepthState),
    live: [(i32, i32); 2],
    x: i32,
    yd: [f32; 2],
    sp: &SpanPlanes,
) {
    let xi = I32x8::splat(x) + I32x8::new([0, 1, 2, 3, 0, 1, 2, 3]);
    let two = |a: i32, b: i32| I32x8::new([a, a, a, a, b, b, b, b]);
    let live = in_range(
        xi,
        two(live[0].0, live[1].0),
        two(live[0].1.min(i32::MAX - 1), live[1].1.min(i32::MAX - 1)),
    );
    let yf = F32x8::new([yd[0], yd[0], yd[0], yd[0], yd[1], yd[1], yd[1], yd[1]]);
    let xf = F32x8::from_i32(xi);
    masked_pair(c, depth, |stored| {
        sp.shade::<{ super::ANY_DEPTH }>(xf, yf, live, (stored, ds))
    });
}
