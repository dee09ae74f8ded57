//! Coverage (GL 2.1 §3.5.1) by llvmpipe's rules (mesa-behaviour.md §4.2): window positions
//! snapped to 1/256 px, exact integer edge functions sampled at pixel centres, the
//! left/bottom tie rule. Each rule is written once, generic over [`EdgeLane`] — a scalar
//! integer (one triangle: set-up, the small path) or eight i32 lanes (eight triangles at once:
//! [`crate::setup::batch`]) — so that every path computes the same edges:
//! * [`tie_bias`]: which samples on an edge are covered;
//! * [`area2`] / winding: the doubled signed area of the snapped triangle;
//! * [`oriented_edge`]: an edge of a polygon of either winding, interior on its left;
//! * [`covered`]: whether a sample is covered by three edges.
//!
//! [`Coverage`] walks the covered pixels of a triangle or of a line's parallelogram.

use crate::wide::I32x8;
use std::ops::{Add, BitOr, Mul, Sub};

/// Sub-pixel precision: 8 bits (llvmpipe FIXED_ORDER).
pub const FIXED_ORDER: u32 = 8;
/// One pixel in fixed point.
pub const FIXED_ONE: i64 = 1 << FIXED_ORDER;

/// Largest |fixed-point coordinate| accepted; larger primitives are dropped so that edge
/// products stay inside i64. (2^30 / 256 = 4 194 304 px; clipping keeps ordinary geometry
/// inside the viewport.)
pub const MAX_FIXED_COORD: i64 = 1 << 30;

/// `rne((v − 0.5)·256)` in f32 as llvmpipe snaps window coordinates (mesa-behaviour.md §4.2).
/// None when the value is not finite or out of range.
#[inline]
pub fn snap(v: f32) -> Option<i64> {
    let s = (v - 0.5) * 256.0;
    (s.is_finite() && s.abs() < MAX_FIXED_COORD as f32).then(|| crate::convert::rne(s) as i64)
}

/// An integer type the edge rules are evaluated in: a scalar (i32, i64, i128: one
/// polygon) or [`I32x8`] (eight triangles, one per lane). `Mask` is a per-lane condition.
pub trait EdgeLane:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + BitOr<Output = Self>
{
    type Mask: Copy;
    fn from_i32(v: i32) -> Self;
    fn lt0(self) -> Self::Mask;
    fn ge0(self) -> Self::Mask;
    fn eq0(self) -> Self::Mask;
    fn gt0(self) -> Self::Mask;
    fn and(a: Self::Mask, b: Self::Mask) -> Self::Mask;
    fn or(a: Self::Mask, b: Self::Mask) -> Self::Mask;
    fn select(m: Self::Mask, t: Self, f: Self) -> Self;
}

macro_rules! scalar_lane {
    ($t:ty) => {
        impl EdgeLane for $t {
            type Mask = bool;
            #[inline(always)]
            fn from_i32(v: i32) -> Self {
                v as $t
            }
            #[inline(always)]
            fn lt0(self) -> bool {
                self < 0
            }
            #[inline(always)]
            fn ge0(self) -> bool {
                self >= 0
            }
            #[inline(always)]
            fn eq0(self) -> bool {
                self == 0
            }
            #[inline(always)]
            fn gt0(self) -> bool {
                self > 0
            }
            #[inline(always)]
            fn and(a: bool, b: bool) -> bool {
                a & b
            }
            #[inline(always)]
            fn or(a: bool, b: bool) -> bool {
                a | b
            }
            #[inline(always)]
            fn select(m: bool, t: Self, f: Self) -> Self {
                if m {
                    t
                } else {
                    f
                }
            }
        }
    };
}
scalar_lane!(i32);
scalar_lane!(i64);
scalar_lane!(i128);

impl EdgeLane for I32x8 {
    type Mask = I32x8;
    #[inline(always)]
    fn from_i32(v: i32) -> Self {
        I32x8::splat(v)
    }
    #[inline(always)]
    fn lt0(self) -> I32x8 {
        I32x8::zero().gt(self)
    }
    #[inline(always)]
    fn ge0(self) -> I32x8 {
        self.gt(I32x8::splat(-1))
    }
    #[inline(always)]
    fn eq0(self) -> I32x8 {
        self.eq(I32x8::zero())
    }
    #[inline(always)]
    fn gt0(self) -> I32x8 {
        self.gt(I32x8::zero())
    }
    #[inline(always)]
    fn and(a: I32x8, b: I32x8) -> I32x8 {
        a & b
    }
    #[inline(always)]
    fn or(a: I32x8, b: I32x8) -> I32x8 {
        a | b
    }
    #[inline(always)]
    fn select(m: I32x8, t: I32x8, f: I32x8) -> I32x8 {
        I32x8::select(m, t, f)
    }
}

/// The tie rule: a sample exactly on an edge (dx, dy) of a counter-clockwise polygon (y up)
/// is covered when the edge is a left edge (dy < 0) or a horizontal bottom edge (dy = 0,
/// dx > 0). Returns the bias subtracted from the edge function: 0 when ties are covered,
/// 1 otherwise.
#[inline(always)]
pub fn tie_bias<L: EdgeLane>(dx: L, dy: L) -> L {
    let ties_in = L::or(dy.lt0(), L::and(dy.eq0(), dx.gt0()));
    L::select(ties_in, L::from_i32(0), L::from_i32(1))
}

/// Twice the signed area of the triangle (x, y) (y up): positive when counter-clockwise, 0
/// when degenerate. Exact when the products fit `L`.
#[inline(always)]
pub fn area2<L: EdgeLane>(x: [L; 3], y: [L; 3]) -> L {
    (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0])
}

/// The edge function of the polygon edge from vertex a to vertex b, oriented by the
/// polygon's winding (`ccw`; a clockwise polygon's edge is reversed, so that its interior is
/// on the left either way): `(c, sx, sy)` with E(X, Y) = sx·X + sy·Y + c in fixed point,
/// E ≥ 0 covered, the tie rule folded into c. Relative coordinates give the edge about their
/// origin. Exact when the products fit `L`.
#[inline(always)]
pub fn oriented_edge<L: EdgeLane>((xa, ya): (L, L), (xb, yb): (L, L), ccw: L::Mask) -> (L, L, L) {
    let zero = L::from_i32(0);
    let (dx, dy) = (xb - xa, yb - ya);
    let raw = dy * xa - dx * ya;
    // The reversed edge b → a has (−dx, −dy) and the value −raw at the origin
    // (−dy·xb + dx·yb = −dy·xa + dx·ya).
    let dx = L::select(ccw, dx, zero - dx);
    let dy = L::select(ccw, dy, zero - dy);
    let raw = L::select(ccw, raw, zero - raw);
    (raw - tie_bias(dx, dy), zero - dy, dx)
}

/// The three edges of a triangle (x, y) of winding `ccw`, from [`oriented_edge`] on the
/// vertex pairs (0, 1), (1, 2), (2, 0).
#[inline(always)]
pub fn triangle_edges<L: EdgeLane>(x: [L; 3], y: [L; 3], ccw: L::Mask) -> [(L, L, L); 3] {
    // (Written out: a closure over the pairs is not always inlined.)
    [
        oriented_edge((x[0], y[0]), (x[1], y[1]), ccw),
        oriented_edge((x[1], y[1]), (x[2], y[2]), ccw),
        oriented_edge((x[2], y[2]), (x[0], y[0]), ccw),
    ]
}

/// Whether a sample with the three edge values `e` is covered: every value ≥ 0, i.e. the
/// sign bit of their OR clear ([`covered_or`]).
#[inline(always)]
pub fn covered<L: EdgeLane>(e: [L; 3]) -> L::Mask {
    covered_or(e[0] | e[1] | e[2])
}

/// [`covered`] given the OR of the edge values (accumulated edge by edge).
#[inline(always)]
pub fn covered_or<L: EdgeLane>(or: L) -> L::Mask {
    or.ge0()
}

/// One edge function in fixed point, GL window coordinates (y up):
/// `E(X, Y) = a·X + b·Y + c`; a sample is covered when `E ≥ 0` for every edge of the
/// primitive (the tie rule is folded into `c`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Edge {
    pub a: i64,
    pub b: i64,
    pub c: i64,
}

impl Edge {
    #[inline]
    pub fn eval(&self, x: i64, y: i64) -> i64 {
        self.a * x + self.b * y + self.c
    }
}

/// Edge functions of a convex polygon of up to four fixed-point vertices (triangles, and
/// the parallelograms of lines), plus the covered-pixel bounding box.
#[derive(Clone, Copy, Debug)]
pub struct Coverage {
    pub edges: [Edge; 4],
    pub num_edges: usize,
    /// Inclusive pixel bounds (x0, y0, x1, y1) of the samples that may be covered.
    pub bbox: (i32, i32, i32, i32),
}

impl Coverage {
    /// Builds the edges of a convex polygon given in either winding; None when it has zero
    /// area. Returns the coverage and whether the input was counter-clockwise (y up).
    pub fn new(xs: &[i64], ys: &[i64]) -> Option<(Coverage, bool)> {
        debug_assert!(xs.len() == ys.len());
        match xs.len() {
            3 => Self::of_polygon::<3>(xs, ys),
            4 => Self::of_polygon::<4>(xs, ys),
            _ => None,
        }
    }

    #[inline(always)]
    pub(crate) fn of_polygon<const N: usize>(xs: &[i64], ys: &[i64]) -> Option<(Coverage, bool)> {
        let (xs, ys): (&[i64; N], &[i64; N]) = (xs.try_into().ok()?, ys.try_into().ok()?);
        let wide = |v: &[i64; N], k: usize| v[k] as i128;
        let a2: i128 = if N == 3 {
            area2(
                [wide(xs, 0), wide(xs, 1), wide(xs, 2)],
                [wide(ys, 0), wide(ys, 1), wide(ys, 2)],
            )
        } else {
            // The shoelace sum (a parallelogram: twice the triangle rule's area).
            (0..N)
                .map(|i| {
                    let j = (i + 1) % N;
                    wide(xs, i) * wide(ys, j) - wide(xs, j) * wide(ys, i)
                })
                .sum()
        };
        if a2 == 0 {
            return None;
        }
        let ccw = a2 > 0;
        let mut edges = [Edge { a: 0, b: 0, c: -1 }; 4];
        for (k, e) in edges.iter_mut().enumerate().take(N) {
            let j = (k + 1) % N;
            let (c, a, b) = oriented_edge((xs[k], ys[k]), (xs[j], ys[j]), ccw);
            *e = Edge { a, b, c };
        }
        let (mut minx, mut maxx, mut miny, mut maxy) = (xs[0], xs[0], ys[0], ys[0]);
        for k in 1..N {
            minx = minx.min(xs[k]);
            maxx = maxx.max(xs[k]);
            miny = miny.min(ys[k]);
            maxy = maxy.max(ys[k]);
        }
        let ((x0, x1), (y0, y1)) = (pixel_centres(minx, maxx), pixel_centres(miny, maxy));
        Some((
            Coverage {
                edges,
                num_edges: N,
                bbox: (x0, y0, x1, y1),
            },
            ccw,
        ))
    }

    /// Whether a triangle's edges (the first three) cover any pixel centre of the inclusive
    /// box (x0, y0, x1, y1), tested centre by centre (for boxes of a few pixels).
    #[inline]
    pub(crate) fn covers_any_of(&self, (x0, y0, x1, y1): (i32, i32, i32, i32)) -> bool {
        let e = &self.edges;
        let (ox, oy) = (x0 as i64 * FIXED_ONE, y0 as i64 * FIXED_ONE);
        let (w, h) = (x1 - x0 + 1, y1 - y0 + 1);
        let at = |dx: i64, dy: i64| {
            let v = |k: usize| e[k].eval(ox + dx * FIXED_ONE, oy + dy * FIXED_ONE);
            [v(0), v(1), v(2)]
        };
        (0..h as i64).any(|dy| (0..w as i64).any(|dx| covered(at(dx, dy))))
    }

    /// Calls `f(x, y)` for every covered pixel inside `rect` (x0, y0, x1, y1; exclusive
    /// upper bounds), row by row.
    #[inline]
    pub fn for_each_pixel(&self, rect: (i32, i32, i32, i32), mut f: impl FnMut(i32, i32)) {
        self.for_each_span(rect, false, |y, lo, hi| {
            for x in lo..=hi {
                f(x, y);
            }
        });
    }

    /// Calls `f(y, x_lo, x_hi)` for the covered span (inclusive, non-empty) of every row
    /// inside `rect` (x0, y0, x1, y1; exclusive upper bounds), bottom row first.
    ///
    /// Narrow regions test each pixel with incrementally stepped edge functions (eight lanes
    /// at a time with `lanes`: [`crate::FastPaths::MASKS`]); wider ones solve each row's
    /// span bounds exactly, stepping the quotient and remainder of `E(x0, y) / (a·256)` from
    /// row to row (one division per edge, not one per row).
    #[inline]
    pub fn for_each_span(
        &self,
        rect: (i32, i32, i32, i32),
        lanes: bool,
        mut f: impl FnMut(i32, i32, i32),
    ) {
        let x0 = rect.0.max(self.bbox.0);
        let y0 = rect.1.max(self.bbox.1);
        let x1 = rect.2.min(self.bbox.2.saturating_add(1));
        let y1 = rect.3.min(self.bbox.3.saturating_add(1));
        if x0 >= x1 || y0 >= y1 {
            return;
        }
        let r = (x0, y0, x1, y1);
        // (Tiny regions are cheaper to scan pixel by pixel.)
        if lanes && x1 - x0 <= 8 && (x1 - x0) * (y1 - y0) >= 6 {
            let done = match self.num_edges {
                3 => self.mask_spans::<3>(r, &mut f),
                _ => self.mask_spans::<4>(r, &mut f),
            };
            if done {
                return;
            }
        }
        match (self.num_edges, x1 - x0 <= SCAN_MAX_WIDTH) {
            (3, true) => self.scan_spans::<3>(r, f),
            (3, false) => self.solve_spans::<3>(r, f),
            (_, true) => self.scan_spans::<4>(r, f),
            (_, false) => self.solve_spans::<4>(r, f),
        }
    }

    /// [`Coverage::scan_spans`] eight lanes at a time, for a region at most eight pixels
    /// wide, when every edge value over it fits in i32 (false, nothing done, otherwise):
    /// each row's covered pixels as a bit mask (first to last covered pixel: the polygon is
    /// convex).
    #[inline(always)]
    fn mask_spans<const N: usize>(
        &self,
        (x0, y0, x1, y1): (i32, i32, i32, i32),
        f: &mut impl FnMut(i32, i32, i32),
    ) -> bool {
        const LIMIT: i64 = 1 << 30;
        let (w, h) = ((x1 - x0) as i64, (y1 - y0) as i64);
        let lane = I32x8::lanes();
        let mut e = [I32x8::zero(); N];
        let mut de = [I32x8::zero(); N];
        for k in 0..N {
            let ed = self.edges[k];
            let e0 = ed.eval(x0 as i64 * FIXED_ONE, y0 as i64 * FIXED_ONE);
            // |E| over the region ≤ |E(x0, y0)| + |a|·256·w + |b|·256·h.
            if e0.abs() + (ed.a.abs() * w + ed.b.abs() * h) * FIXED_ONE >= LIMIT {
                return false;
            }
            let step = (ed.a * FIXED_ONE) as i32;
            e[k] = I32x8::splat(e0 as i32) + I32x8::splat(step) * lane;
            de[k] = I32x8::splat((ed.b * FIXED_ONE) as i32);
        }
        let width_mask = 0xFFu32 >> (8 - (x1 - x0)) as u32;
        let neg = I32x8::splat(-1);
        for y in y0..y1 {
            let mut all = e[0].gt(neg);
            for ek in &e[1..] {
                all = all & ek.gt(neg);
            }
            let m = width_mask & all.movemask();
            if m != 0 {
                f(
                    y,
                    x0 + m.trailing_zeros() as i32,
                    x0 + 31 - m.leading_zeros() as i32,
                );
            }
            for (ek, dk) in e.iter_mut().zip(&de) {
                *ek = *ek + *dk;
            }
        }
        true
    }

    /// Per-pixel edge tests over a narrow, non-empty region (the covered pixels of a row of
    /// a convex polygon are contiguous: the span is the first to the last covered one).
    #[inline(always)]
    fn scan_spans<const N: usize>(
        &self,
        (x0, y0, x1, y1): (i32, i32, i32, i32),
        mut f: impl FnMut(i32, i32, i32),
    ) {
        let e: [Edge; N] = std::array::from_fn(|k| self.edges[k]);
        let step: [i64; N] = e.map(|e| e.a * FIXED_ONE);
        let mut row: [i64; N] = e.map(|e| e.eval(x0 as i64 * FIXED_ONE, y0 as i64 * FIXED_ONE));
        let row_step: [i64; N] = e.map(|e| e.b * FIXED_ONE);
        for y in y0..y1 {
            let (mut lo, mut hi) = (x1, x0 - 1);
            let mut v = row;
            for x in x0..x1 {
                if v.iter().all(|&v| v >= 0) {
                    lo = lo.min(x);
                    hi = x;
                }
                for k in 0..N {
                    v[k] += step[k];
                }
            }
            if lo <= hi {
                f(y, lo, hi);
            }
            for k in 0..N {
                row[k] += row_step[k];
            }
        }
    }

    /// Exact span bounds per row: for an edge with step `s = a·256 > 0` the span starts at
    /// `x0 + ⌈−E(x0, y) / s⌉`, for `s < 0` it ends at `x0 + ⌊E(x0, y) / −s⌋`; both quotients
    /// are carried from row to row with their remainders, as E grows by `b·256` per row.
    #[inline(always)]
    fn solve_spans<const N: usize>(
        &self,
        (x0, y0, x1, y1): (i32, i32, i32, i32),
        mut f: impl FnMut(i32, i32, i32),
    ) {
        // Per edge: (kind, quotient, remainder, divisor, row quotient, row remainder).
        // kind 1: lower bound, −1: upper bound, 0: constant in x (q holds E itself).
        let mut st = [(0i8, 0i64, 0i64, 1i64, 0i64, 0i64); N];
        for (k, s) in st.iter_mut().enumerate() {
            let e = self.edges[k];
            let e0 = e.eval(x0 as i64 * FIXED_ONE, y0 as i64 * FIXED_ONE);
            let step = e.a * FIXED_ONE;
            let d = e.b * FIXED_ONE;
            *s = if step > 0 {
                // N = −E; Q = ⌈N / s⌉, R = Q·s − N ∈ [0, s); N decreases by d per row.
                let q = div_ceil(-e0, step);
                (
                    1,
                    q,
                    q * step + e0,
                    step,
                    d.div_euclid(step),
                    d.rem_euclid(step),
                )
            } else if step < 0 {
                // M = E; Q = ⌊M / s'⌋, R = M − Q·s' ∈ [0, s'); M increases by d per row.
                let sp = -step;
                (
                    -1,
                    e0.div_euclid(sp),
                    e0.rem_euclid(sp),
                    sp,
                    d.div_euclid(sp),
                    d.rem_euclid(sp),
                )
            } else {
                (0, e0, 0, 1, d, 0)
            };
        }
        let (xl, xh) = (x0 as i64, x1 as i64 - 1);
        for y in y0..y1 {
            let (mut lo, mut hi) = (xl, xh);
            for s in st.iter_mut() {
                let (kind, q, r, div, dq, dr) = *s;
                match kind {
                    1 => {
                        lo = lo.max(xl.saturating_add(q));
                        // N' = N − d: Q' = Q − dq (− 1 when R + dr ≥ s).
                        let (mut q2, mut r2) = (q - dq, r + dr);
                        if r2 >= div {
                            q2 -= 1;
                            r2 -= div;
                        }
                        (s.1, s.2) = (q2, r2);
                    }
                    -1 => {
                        hi = hi.min(xl.saturating_add(q));
                        // M' = M + d: Q' = Q + dq (+ 1 when R + dr ≥ s').
                        let (mut q2, mut r2) = (q + dq, r + dr);
                        if r2 >= div {
                            q2 += 1;
                            r2 -= div;
                        }
                        (s.1, s.2) = (q2, r2);
                    }
                    _ => {
                        if q < 0 {
                            hi = lo - 1;
                        }
                        s.1 = q + dq;
                    }
                }
            }
            if lo <= hi {
                f(y, lo as i32, hi as i32);
            }
        }
    }
}

/// Regions at most this many pixels wide are scanned pixel by pixel
/// ([`Coverage::for_each_span`]).
const SCAN_MAX_WIDTH: i32 = 16;

/// The pixel centres (rows or columns) a fixed-point range `lo..=hi` contains, inclusive:
/// ⌈lo / 256⌉ to ⌊hi / 256⌋ (arithmetic shifts floor); empty when the first exceeds the last.
#[inline]
pub fn pixel_centres(lo: i64, hi: i64) -> (i32, i32) {
    (
        ((lo + FIXED_ONE - 1) >> FIXED_ORDER) as i32,
        (hi >> FIXED_ORDER) as i32,
    )
}

/// ⌈a / b⌉ for b > 0.
#[inline]
fn div_ceil(a: i64, b: i64) -> i64 {
    -((-a).div_euclid(b))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn xorshift(mut seed: u32) -> impl FnMut() -> u32 {
        move || {
            seed ^= seed << 13;
            seed ^= seed >> 17;
            seed ^= seed << 5;
            seed
        }
    }

    /// The span bounds of every row solved with one division per edge and row (the
    /// definition [`Coverage::for_each_span`] must reproduce).
    fn spans_by_division(c: &Coverage, rect: (i32, i32, i32, i32)) -> Vec<(i32, i32, i32)> {
        let x0 = rect.0.max(c.bbox.0);
        let y0 = rect.1.max(c.bbox.1);
        let x1 = rect.2.min(c.bbox.2.saturating_add(1));
        let y1 = rect.3.min(c.bbox.3.saturating_add(1));
        let mut out = Vec::new();
        for y in y0..y1.max(y0) {
            let (mut lo, mut hi) = (x0 as i64, x1 as i64 - 1);
            for e in &c.edges[..c.num_edges] {
                let e0 = e.eval(x0 as i64 * FIXED_ONE, y as i64 * FIXED_ONE);
                let step = e.a * FIXED_ONE;
                if step > 0 {
                    lo = lo.max(x0 as i64 + div_ceil(-e0, step));
                } else if step < 0 {
                    hi = hi.min(x0 as i64 + e0.div_euclid(-step));
                } else if e0 < 0 {
                    hi = lo - 1;
                }
            }
            if lo <= hi && x0 < x1 {
                out.push((y, lo as i32, hi as i32));
            }
        }
        out
    }

    #[test]
    fn spans_match_the_per_row_division() {
        let mut next = xorshift(0x9e37_79b9);
        let mut rnd = move |m: u32| next() % m;
        for case in 0..20_000 {
            // Tiny to very wide polygons, in fixed point, some far outside the rectangle.
            let scale = [3, 40, 600, 5000][case % 4] * FIXED_ONE as u32;
            let n = if case % 5 == 0 { 4 } else { 3 };
            let (cx, cy) = (rnd(300 * 256) as i64, rnd(300 * 256) as i64);
            let (xs, ys): (Vec<i64>, Vec<i64>) = if n == 3 {
                (0..3)
                    .map(|_| {
                        (
                            cx + rnd(scale) as i64 - scale as i64 / 2,
                            cy + rnd(scale) as i64 - scale as i64 / 2,
                        )
                    })
                    .unzip()
            } else {
                // A parallelogram, as wide lines are.
                let (dx, dy) = (rnd(scale) as i64, rnd(scale / 8 + 1) as i64);
                let (ex, ey) = (rnd(64) as i64 - 32, rnd(600) as i64);
                (
                    vec![cx, cx + dx, cx + dx + ex, cx + ex],
                    vec![cy, cy + dy, cy + dy + ey, cy + ey],
                )
            };
            // Coordinates on coarse sub-pixel grids make remainders hit the divisor exactly.
            let grid = 1i64 << rnd(10);
            let xs: Vec<i64> = xs.iter().map(|v| v / grid * grid).collect();
            let ys: Vec<i64> = ys.iter().map(|v| v / grid * grid).collect();
            let Some((c, _)) = Coverage::new(&xs, &ys) else {
                continue;
            };
            let rect = (
                rnd(200) as i32 - 20,
                rnd(200) as i32 - 20,
                rnd(400) as i32,
                rnd(400) as i32,
            );
            let want = spans_by_division(&c, rect);
            for lanes in [false, true] {
                let mut got = Vec::new();
                c.for_each_span(rect, lanes, |y, lo, hi| got.push((y, lo, hi)));
                assert_eq!(
                    got, want,
                    "case {case} lanes {lanes}: {xs:?} {ys:?} {rect:?}"
                );
            }
        }
    }

    #[test]
    fn edge_tie_rule() {
        // CCW square (1,1)-(3,3) in fixed point: left and bottom edges include their samples.
        let xs = [256, 768, 768, 256];
        let ys = [256, 256, 768, 768];
        let (cov, ccw) = Coverage::new(&xs, &ys).unwrap();
        assert!(ccw);
        let mut px = Vec::new();
        cov.for_each_pixel((0, 0, 8, 8), |x, y| px.push((x, y)));
        assert_eq!(px, vec![(1, 1), (2, 1), (1, 2), (2, 2)]);
        // The same square clockwise covers the same samples.
        let (cov, ccw) = Coverage::new(&[256, 256, 768, 768], &[256, 768, 768, 256]).unwrap();
        assert!(!ccw);
        let mut px2 = Vec::new();
        cov.for_each_pixel((0, 0, 8, 8), |x, y| px2.push((x, y)));
        assert_eq!(px, px2);
        assert!(Coverage::new(&[0, 256, 512], &[0, 0, 0]).is_none());
    }

    /// The lane forms of the rules against the scalar forms, lane by lane, on random small
    /// triangles of both windings (degenerate ones and ties included).
    #[test]
    fn lane_rules_match_the_scalar_rules() {
        let mut next = xorshift(0x0bad_cafe);
        for _ in 0..2000 {
            let mut v = || -> [i32; 8] { std::array::from_fn(|_| (next() % 2048) as i32 - 1024) };
            let (x, y) = ([v(), v(), v()], [v(), v(), v()]);
            let lx = x.map(I32x8::new);
            let ly = y.map(I32x8::new);
            let a = area2(lx, ly).to_array();
            let ccw = area2(lx, ly).gt0();
            let edges = triangle_edges(lx, ly, ccw);
            let cover = covered([edges[0].0, edges[1].0, edges[2].0]).to_array();
            for l in 0..8 {
                let sx = [x[0][l], x[1][l], x[2][l]];
                let sy = [y[0][l], y[1][l], y[2][l]];
                assert_eq!(a[l], area2(sx, sy));
                let e = triangle_edges(sx, sy, area2(sx, sy) > 0);
                for k in 0..3 {
                    assert_eq!(edges[k].0.to_array()[l], e[k].0);
                    assert_eq!(edges[k].1.to_array()[l], e[k].1);
                    assert_eq!(edges[k].2.to_array()[l], e[k].2);
                }
                assert_eq!(cover[l] != 0, covered([e[0].0, e[1].0, e[2].0]));
            }
        }
    }
}
