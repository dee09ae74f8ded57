//! The small path's kernel: a small triangle's box of pixels (at most 64 × 64, in strips of
//! eight columns) with its edges in i32 about the box's first centre, tested eight lanes at a
//! time as the strip is drawn (`Cover::Edges`) or from masks computed first (boxes of at
//! most four columns, as 4 × 2 blocks). The planes' x terms are computed once per strip
//! (`fma(da/dx, x, a0)`), leaving one fused multiply-add per plane per group: the same two
//! rounding steps as the span kernel ([`super::SpanPlanes::shade`]).

use super::{
    depth_stage, masked_group, masked_pair, Colors, DepthState, ANY_DEPTH, LEQUAL, LESS, NO_DEPTH,
};
use crate::convert::pack_rgba8_x8;
use crate::setup::edge::covered_or;
use crate::wide::{F32x8, I32x8};

/// A triangle's edge functions over a box of pixels (columns `x0..x0 + w`, w ≤ 8), known to
/// fit in i32 there: `e0[k]` is edge k at pixel (x0, y0), `sx`/`sy` its steps per pixel in
/// x and y (GL rows, y up).
pub struct BoxEdges {
    pub x0: i32,
    pub y0: i32,
    pub w: i32,
    pub e0: [i32; 3],
    pub sx: [i32; 3],
    pub sy: [i32; 3],
}

/// How [`box_masks`] and [`draw_box`] cover a box: boxes at most four pixels wide and
/// [`BOX_GROUPS`] pairs of rows high as 4×2 blocks (two rows per group), others row by row;
/// `s` is the first column of the window, `x0` moved left when needed so that the window
/// stays inside a row's `stride` pixels.
#[derive(Clone, Copy)]
pub struct BoxLayout {
    pub pairs: bool,
    pub s: i32,
}

impl BoxLayout {
    pub fn new(b: &BoxEdges, rows: i32, stride: usize) -> BoxLayout {
        let pairs = b.w <= 4 && rows <= 2 * BOX_GROUPS as i32;
        let lanes = if pairs { 4 } else { 8 };
        BoxLayout {
            pairs,
            s: b.x0.min(stride as i32 - lanes),
        }
    }

    /// Rows per group.
    pub fn rows(self) -> i32 {
        if self.pairs {
            2
        } else {
            1
        }
    }
}

/// Per lane: the pixel's column and row offsets from (x0, y0) in a group starting at row y0.
#[inline(always)]
fn box_lanes(b: &BoxEdges, l: BoxLayout) -> (I32x8, I32x8) {
    let (lx, ly) = if l.pairs {
        (
            I32x8::new([0, 1, 2, 3, 0, 1, 2, 3]),
            I32x8::new([0, 0, 0, 0, 1, 1, 1, 1]),
        )
    } else {
        (I32x8::lanes(), I32x8::zero())
    };
    (lx + I32x8::splat(l.s - b.x0), ly)
}

/// A box's lanes for testing coverage group by group from row `y_lo`: the lanes inside its
/// columns, each edge's values in the first group's lanes, and their steps per group.
#[inline(always)]
fn box_edge_groups(b: &BoxEdges, l: BoxLayout, y_lo: i32) -> (I32x8, [I32x8; 3], [I32x8; 3]) {
    let (dx, dy) = box_lanes(b, l);
    let inside = dx.gt(I32x8::splat(-1)) & I32x8::splat(b.w).gt(dx);
    let (e, st) = (edge_lanes(b, l, y_lo, dx, dy), row_steps(b, l));
    (inside, e, st)
}

/// Each edge's values in the lanes of a box's first group from row `y_lo` (lane offsets
/// `dx`, `dy` from the box's first centre).
#[inline(always)]
fn edge_lanes(b: &BoxEdges, l: BoxLayout, y_lo: i32, dx: I32x8, dy: I32x8) -> [I32x8; 3] {
    let mut e = [I32x8::zero(); 3];
    for (k, ek) in e.iter_mut().enumerate() {
        let mut lane = dx * I32x8::splat(b.sx[k]);
        // (Rows one per group: every lane's row offset is 0.)
        if l.pairs {
            lane = lane + dy * I32x8::splat(b.sy[k]);
        }
        *ek = lane + I32x8::splat(b.e0[k] + (y_lo - b.y0) * b.sy[k]);
    }
    e
}

/// Each edge's step from one group of a box's rows to the next.
#[inline(always)]
fn row_steps(b: &BoxEdges, l: BoxLayout) -> [I32x8; 3] {
    let r = l.rows();
    [
        I32x8::splat(r * b.sy[0]),
        I32x8::splat(r * b.sy[1]),
        I32x8::splat(r * b.sy[2]),
    ]
}

/// Groups of rows [`box_masks`] covers in one call (a box drawn through its edges may have
/// more).
pub const BOX_GROUPS: usize = 16;

/// The covered lanes of each group of rows `y_lo..y_hi` (at most [`BOX_GROUPS`] groups) as
/// bit masks (bit l: lane l), group g in bits 8g..8g + 8 (kept in a register: a byte array
/// read back whole right after its byte stores stalls the load); 0 when no lane is covered.
#[inline(always)]
pub fn box_masks(b: &BoxEdges, l: BoxLayout, (y_lo, y_hi): (i32, i32)) -> u128 {
    let (inside, mut e, s) = box_edge_groups(b, l, y_lo);
    let n = y_hi - y_lo;
    // Rows are 1 or 2 per group: no division.
    let groups = (if l.pairs { (n + 1) >> 1 } else { n }).min(BOX_GROUPS as i32) as usize;
    // The last group of an odd number of rows in pairs has no second row.
    let last_mask = if l.pairs && n & 1 == 1 { 0x0F } else { 0xFF };
    // Group g's mask enters at the top and moves down a byte per group (constant shifts).
    let mut masks = 0u128;
    for g in 0..groups {
        let mut bits = (covered_or(e[0] | e[1] | e[2]) & inside).movemask();
        if g + 1 == groups {
            bits &= last_mask;
        }
        masks = masks >> 8 | (bits as u128) << 120;
        for k in 0..3 {
            e[k] = e[k] + s[k];
        }
    }
    if groups == 0 {
        return 0;
    }
    masks >> (8 * (BOX_GROUPS - groups))
}

/// A plane's x terms per lane (`fma(da/dx, x, a0)`) and its da/dy.
type XTerms = (F32x8, F32x8);

/// A box's planes with their x terms for the lanes' columns done once per box, so that each
/// group adds only `fma(da/dy, y, ·)`.
struct BoxPlanes {
    z: XTerms,
    /// Packed RGBA8 (flat shading; unused otherwise).
    flat: I32x8,
    /// The 1/w plane, then the RGBA planes (perspective colours; unused for flat shading).
    persp: [XTerms; 5],
}

impl BoxPlanes {
    #[inline(always)]
    fn new(zplane: &[f32; 3], colors: &Colors<'_>, xf: F32x8) -> BoxPlanes {
        let x_terms = |p: &[f32; 3]| {
            (
                F32x8::splat(p[1]).mul_add(xf, F32x8::splat(p[0])),
                F32x8::splat(p[2]),
            )
        };
        let none = (F32x8::zero(), F32x8::zero());
        let (flat, persp) = match colors {
            Colors::Flat(v) => (I32x8::splat(*v as i32), [none; 5]),
            Colors::Persp { w, rgba, .. } => (
                I32x8::zero(),
                [
                    x_terms(w),
                    x_terms(&rgba[0]),
                    x_terms(&rgba[1]),
                    x_terms(&rgba[2]),
                    x_terms(&rgba[3]),
                ],
            ),
        };
        BoxPlanes {
            z: x_terms(zplane),
            flat,
            persp,
        }
    }

    /// The fragment work of a box group on y-down rows `yf` with perspective colours
    /// (`PERSP`) or flat shading's (the small path has no secondary colour).
    #[inline(always)]
    fn shade<const MODE: u8, const PERSP: bool>(
        &self,
        yf: F32x8,
        live: I32x8,
        (stored, ds): (Option<I32x8>, DepthState),
    ) -> Option<(I32x8, Option<I32x8>, I32x8)> {
        let at = |(inner, dy): XTerms| dy.mul_add(yf, inner);
        let (live, new_depth) = depth_stage::<MODE>(live, stored, ds, || at(self.z))?;
        let px = if PERSP {
            let c = &self.persp;
            let oow = F32x8::splat(1.0) / at(c[0]);
            let ch = |k: usize| at(c[k]) * oow;
            pack_rgba8_x8(ch(1), ch(2), ch(3), ch(4))
        } else {
            self.flat
        };
        Some((live, new_depth, px))
    }
}

/// Which lanes of a box [`draw_box`] draws: masks from [`box_masks`] with the same rows,
/// or the edges themselves (tested group by group, as `box_masks` tests them).
#[derive(Clone, Copy)]
pub enum Cover<'a> {
    Masks(u128),
    Edges(&'a BoxEdges),
}

/// A band's buffers as the box kernel draws into them: its colours and (with a depth test)
/// depths and state, its rows' stride, first row, and the framebuffer's height.
pub struct BoxTarget<'a> {
    pub color: &'a mut [[u8; 4]],
    pub depth: Option<(&'a mut [u32], DepthState)>,
    pub stride: usize,
    pub row0: usize,
    pub fb_height: i32,
}

/// Draws the covered lanes (`cover`) of rows `y_lo..y_hi` (inside the band) of a box with
/// layout `l`, depth plane `zplane` and colours `colors`.
#[inline(never)]
pub fn draw_box(
    t: BoxTarget<'_>,
    l: BoxLayout,
    rows: (i32, i32),
    cover: Cover<'_>,
    zplane: &[f32; 3],
    colors: &Colors<'_>,
) {
    let persp = matches!(colors, Colors::Persp { .. });
    let mode = DepthState::mode(t.depth.as_ref().map(|d| d.1));
    let a = (t, l, rows, cover, zplane, colors);
    match (mode, persp) {
        (NO_DEPTH, true) => box_kernel::<NO_DEPTH, true>(a),
        (LESS, true) => box_kernel::<LESS, true>(a),
        (LEQUAL, true) => box_kernel::<LEQUAL, true>(a),
        (_, true) => box_kernel::<ANY_DEPTH, true>(a),
        (NO_DEPTH, false) => box_kernel::<NO_DEPTH, false>(a),
        (LESS, false) => box_kernel::<LESS, false>(a),
        (LEQUAL, false) => box_kernel::<LEQUAL, false>(a),
        (_, false) => box_kernel::<ANY_DEPTH, false>(a),
    }
}

/// [`draw_box`]'s arguments.
type BoxArgs<'a, 'b> = (
    BoxTarget<'a>,
    BoxLayout,
    (i32, i32),
    Cover<'b>,
    &'b [f32; 3],
    &'b Colors<'b>,
);

/// [`draw_box`] for depth mode `MODE` and perspective (`PERSP`) or flat colours.
#[inline(always)]
fn box_kernel<const MODE: u8, const PERSP: bool>(
    (t, l, (y_lo, y_hi), cover, zplane, colors): BoxArgs<'_, '_>,
) {
    let BoxTarget {
        color,
        depth,
        stride,
        row0,
        fb_height,
    } = t;
    let bit = I32x8::new([1, 2, 4, 8, 16, 32, 64, 128]);
    let s = l.s as usize;
    let lanes = if l.pairs {
        I32x8::new([0, 1, 2, 3, 0, 1, 2, 3])
    } else {
        I32x8::lanes()
    };
    let xi = I32x8::splat(l.s) + lanes;
    let bp = BoxPlanes::new(zplane, colors, F32x8::from_i32(xi));
    // The depth buffer and state, the test folded in for the common modes.
    let (dbuf, ds): (&mut [u32], DepthState) = match depth {
        Some((d, ds)) if MODE != NO_DEPTH => (d, ds),
        _ => (
            &mut [],
            DepthState::new(crate::CompareFunc::Always, false, 0),
        ),
    };
    // Every 8-lane row group lies inside the band: rows y_lo..y_hi from row0 and columns
    // s..s + 8 of `stride` (checked once here, so that the groups need no bounds checks).
    let groups_inside = !l.pairs
        && y_lo >= row0 as i32
        && y_lo < y_hi
        && s + 8 <= stride
        && (y_hi as usize - row0) * stride <= color.len()
        && (MODE == NO_DEPTH || (y_hi as usize - row0) * stride <= dbuf.len());
    if groups_inside {
        // Row by row with pointers stepping a row at a time (the common case).
        let base = (y_lo as usize - row0) * stride + s;
        let cp = color[base..].as_mut_ptr();
        let dp = if MODE == NO_DEPTH {
            std::ptr::null_mut()
        } else {
            dbuf[base..].as_mut_ptr()
        };
        let yd = (fb_height - 1 - y_lo) as f32;
        let rows = BoxRows { cp, dp, stride, yd };
        // SAFETY: base + 8 ≤ (y_hi − row0)·stride ≤ the buffers' lengths (checked above);
        // box_rows steps the pointers a row per group and uses them for groups y_lo..y_hi
        // only.
        unsafe {
            match cover {
                // With the edges: box_masks' lanes, one row per group (any number of rows).
                Cover::Edges(b) => box_rows::<MODE, PERSP, true>(
                    &bp,
                    ds,
                    rows,
                    y_hi - y_lo,
                    box_edge_groups(b, l, y_lo),
                    0,
                ),
                Cover::Masks(m) => box_rows::<MODE, PERSP, false>(
                    &bp,
                    ds,
                    rows,
                    y_hi.min(y_lo + BOX_GROUPS as i32) - y_lo,
                    (I32x8::zero(), [I32x8::zero(); 3], [I32x8::zero(); 3]),
                    m,
                ),
            }
        }
        return;
    }
    // Otherwise through masks, at most BOX_GROUPS groups at a time.
    let chunk = BOX_GROUPS as i32 * l.rows();
    let mut dbuf = dbuf;
    let mut next = y_lo;
    while next < y_hi {
        let (end, mut masks) = match cover {
            Cover::Masks(m) => (y_hi, m),
            Cover::Edges(b) => {
                let end = y_hi.min(next + chunk);
                (end, box_masks(b, l, (next, end)))
            }
        };
        let mut y = next;
        next = end;
        while masks != 0 {
            let m = masks as u8;
            masks >>= 8;
            if y >= end {
                break;
            }
            let row = y;
            y += l.rows();
            if m == 0 {
                continue;
            }
            let live = (I32x8::splat(m as i32) & bit).eq(bit);
            let base = (row as usize - row0) * stride + s;
            let yd0 = (fb_height - 1 - row) as f32;
            let depth = (MODE != NO_DEPTH).then_some(&mut dbuf);
            if !l.pairs {
                let c: &mut [[u8; 4]; 8] = (&mut color[base..base + 8]).try_into().expect("group");
                let d = depth.map(|d| {
                    let d: &mut [u32; 8] = (&mut d[base..base + 8]).try_into().expect("group");
                    d
                });
                let yf = F32x8::splat(yd0);
                masked_group(c, d, |stored| {
                    bp.shade::<MODE, PERSP>(yf, live, (stored, ds))
                });
                continue;
            }
            let yd1 = yd0 - 1.0;
            let yf = F32x8::new([yd0, yd0, yd0, yd0, yd1, yd1, yd1, yd1]);
            let shade = |stored| bp.shade::<MODE, PERSP>(yf, live, (stored, ds));
            // The second row: in the band when any of its lanes is live, else a scratch row.
            let (mut cs, mut ds_) = ([[0u8; 4]; 4], [0u32; 4]);
            if m & 0xF0 != 0 {
                let (r0, r1) = color[base..base + stride + 4].split_at_mut(stride);
                let c0: &mut [[u8; 4]; 4] = (&mut r0[..4]).try_into().expect("window");
                let c1: &mut [[u8; 4]; 4] = (&mut r1[..4]).try_into().expect("window");
                let d = depth.map(|d| {
                    let (d0, d1) = d[base..base + stride + 4].split_at_mut(stride);
                    let d0: &mut [u32; 4] = (&mut d0[..4]).try_into().expect("window");
                    let d1: &mut [u32; 4] = (&mut d1[..4]).try_into().expect("window");
                    [d0, d1]
                });
                masked_pair([c0, c1], d, shade);
            } else {
                let c0: &mut [[u8; 4]; 4] =
                    (&mut color[base..base + 4]).try_into().expect("window");
                let d = depth.map(|d| {
                    let d0: &mut [u32; 4] = (&mut d[base..base + 4]).try_into().expect("window");
                    [d0, &mut ds_]
                });
                masked_pair([c0, &mut cs], d, shade);
            }
        }
    }
}

/// [`box_rows`]' pointers: the first row's eight colour and depth values, the stride between
/// rows, and the first row's y-down coordinate.
struct BoxRows {
    cp: *mut [u8; 4],
    dp: *mut u32,
    stride: usize,
    yd: f32,
}

/// [`box_kernel`]'s groups of eight lanes, one row each, when all lie inside the band: `n`
/// rows from the pointers `r`; the covered lanes from the edges (`EDGES`:
/// [`box_edge_groups`]' lanes, values and steps) or from `masks` (a byte a row,
/// [`box_masks`]), specialised apart so that the loop tests neither per row.
///
/// # Safety
/// Each of the `n` rows' eight colour (and, with depth, depth) values from the pointers lies
/// in its buffer.
#[inline(always)]
unsafe fn box_rows<const MODE: u8, const PERSP: bool, const EDGES: bool>(
    bp: &BoxPlanes,
    ds: DepthState,
    r: BoxRows,
    mut n: i32,
    (inside, mut e, step): (I32x8, [I32x8; 3], [I32x8; 3]),
    mut masks: u128,
) {
    let BoxRows {
        mut cp,
        mut dp,
        stride,
        mut yd,
    } = r;
    let bit = I32x8::new([1, 2, 4, 8, 16, 32, 64, 128]);
    // Sign bits set in the lanes outside the box's columns.
    let outside = inside ^ I32x8::splat(-1);
    if EDGES {
        // The rows before an edge negative in every lane can reach 0 in one are skipped:
        // ⌈−greatest / step⌉ of them; none reach it when the edge does not grow.
        let mut skip = 0i64;
        for k in 0..3 {
            let st = step[k].lane0() as i64;
            let greatest = ((e[k] & inside) | (outside & I32x8::splat(i32::MIN))).hmax() as i64;
            if greatest < 0 {
                if st <= 0 {
                    return;
                }
                skip = skip.max((st - 1 - greatest) / st);
            }
        }
        if skip >= n as i64 {
            return;
        }
        let skip = skip as i32;
        // (Below n rows: the edges stay in the box's i32 range, the pointers in the band.)
        for k in 0..3 {
            e[k] = e[k] + step[k] * I32x8::splat(skip);
        }
        cp = cp.wrapping_add(skip as usize * stride);
        if MODE != NO_DEPTH {
            dp = dp.wrapping_add(skip as usize * stride);
        }
        yd -= skip as f32;
        n -= skip;
    }
    for _ in 0..n {
        let live = if EDGES {
            let live = covered_or(e[0] | e[1] | e[2]) & inside;
            let any = !live.is_zero();
            if !any {
                // After the skip above every edge that grows is non-negative in some lane, so
                // one negative in every lane does not grow: it stays so in the rows after
                // (half of a box's rows in a strip are empty).
                let negative = |v: I32x8| (v | outside).movemask() == 0xFF;
                if (0..3).any(|k| negative(e[k])) {
                    break;
                }
            }
            for k in 0..3 {
                e[k] = e[k] + step[k];
            }
            any.then_some(live)
        } else {
            if masks == 0 {
                break;
            }
            let m = masks as u8;
            masks >>= 8;
            (m != 0).then(|| (I32x8::splat(m as i32) & bit).eq(bit))
        };
        if let Some(live) = live {
            let yf = F32x8::splat(yd);
            // SAFETY: this row's eight depth values (the caller's contract).
            let stored = (MODE != NO_DEPTH).then(|| unsafe { I32x8::load_raw(dp) });
            if let Some((live, nd, px)) = bp.shade::<MODE, PERSP>(yf, live, (stored, ds)) {
                // SAFETY: this row's eight depth and colour values (the caller's contract).
                unsafe {
                    if let Some(nd) = nd {
                        nd.store_raw(dp);
                    }
                    let old = I32x8::load_raw(cp);
                    I32x8::select(live, px, old).store_raw(cp);
                }
            }
        }
        // (Integer-valued below 2^24: exact.)
        yd -= 1.0;
        cp = cp.wrapping_add(stride);
        if MODE != NO_DEPTH {
            dp = dp.wrapping_add(stride);
        }
    }
}

/// The greatest of the depth values `depth` (rows `stride` apart from GL row `row0`) in
/// columns x0..=x1 (at most 16, inside the rows' stride) of rows y0..=y1 (y0 ≤ y1, inside).
#[inline(always)]
pub fn box_depth_max(
    depth: &[u32],
    (stride, row0): (usize, usize),
    (x0, x1, y0, y1): (i32, i32, i32, i32),
) -> u32 {
    let w = stride as i32;
    // Up to two windows of eight columns, each inside the row, with the lanes of the box.
    let window = |c: i32| {
        let s = c.min(w - 8);
        let col = I32x8::lanes() + I32x8::splat(s);
        let m = col.gt(I32x8::splat(c - 1)) & I32x8::splat(x1.min(c + 7) + 1).gt(col);
        (s as usize, m)
    };
    let (s0, m0) = window(x0);
    let (s1, m1) = window(if x0 + 8 <= x1 { x0 + 8 } else { x0 });
    let mut acc = I32x8::zero();
    // The rows' windows, checked once: rows y0..=y1 of the buffer, windows inside a row.
    assert!(y0 >= row0 as i32 && y1 >= y0, "box_depth_max: rows inside");
    let first = (y0 as usize - row0) * stride;
    let rows = (y1 - y0 + 1) as usize;
    assert!(
        s0.max(s1) + 8 <= stride && first + rows * stride <= depth.len(),
        "box_depth_max: the box lies inside the rows"
    );
    let mut p = depth[first..].as_ptr();
    for _ in 0..rows {
        // SAFETY: both windows of this row lie in `depth` (checked above).
        let (v0, v1) = unsafe { (I32x8::load_raw(p.add(s0)), I32x8::load_raw(p.add(s1))) };
        acc = acc.max_u32(v0 & m0).max_u32(v1 & m1);
        p = p.wrapping_add(stride);
    }
    acc.hmax_u32()
}
