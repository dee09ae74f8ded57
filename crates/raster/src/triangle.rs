//! Polygon rasterization (GL 2.1 §3.5) by llvmpipe's rules (mesa-behaviour.md §4.2).
//!
//! Per-triangle work ([`TriangleSetup::new`]: viewport transform, snapping, facing, edge
//! functions, interpolation set-up) is kept apart from per-pixel work
//! ([`rasterize_triangle`], which covers one rectangle), so that a binning rasterizer can
//! set a triangle up once and rasterize it tile by tile on several threads.
//!
//! The model is probes/ref_raster.c, checked pixel by pixel against llvmpipe:
//! * window positions snapped to 1/256 px: `X = rne((x_w − 0.5)·256)`, same for y (GL y up);
//! * pixel (i, j) is sampled at (256i, 256j) with exact 64-bit integer edge functions;
//! * a sample on an edge is covered for left edges and horizontal bottom edges;
//! * depth and varyings come from llvmpipe's f32 planes of the *unsnapped* window positions,
//!   evaluated with fused multiply-adds at the pixel (perspective-correct: a/w and 1/w planes);
//!
//! [`rasterize_triangles`] rasterizes a batch of set-ups in row bands on several threads;
//! each pixel still sees its fragments in primitive order, so the result is deterministic.

use crate::clip::{clip_mask, clip_triangle, clip_triangle_edges, MAX_CLIPPED_VERTICES};
use crate::fragment::FragmentOps;
use crate::framebuffer::ColorRows;
use crate::line::rasterize_line;
use crate::point::rasterize_point;
use crate::{
    eval_plane, fma_f32, window_position, ColorSum, CompareFunc, CullFace, Framebuffer,
    PolygonMode, RasterState, Shader, Target, Vertex, WindowPos, WindowVertex, MAX_VARYINGS,
};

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
    (s.is_finite() && s.abs() < MAX_FIXED_COORD as f32).then(|| crate::framebuffer::rne(s) as i64)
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
    /// The edge from (xa, ya) to (xb, yb) of a counter-clockwise (positive-area, y up)
    /// polygon, interior on its left. Samples exactly on it count as covered when it is a
    /// left edge (dy < 0) or a horizontal bottom edge (dy = 0, dx > 0).
    pub fn new(xa: i64, ya: i64, xb: i64, yb: i64) -> Edge {
        let (dx, dy) = (xb - xa, yb - ya);
        let tie_in = dy < 0 || (dy == 0 && dx > 0);
        Edge {
            a: -dy,
            b: dx,
            c: dy * xa - dx * ya - if tie_in { 0 } else { 1 },
        }
    }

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
    fn of_polygon<const N: usize>(xs: &[i64], ys: &[i64]) -> Option<(Coverage, bool)> {
        let (xs, ys): (&[i64; N], &[i64; N]) = (xs.try_into().ok()?, ys.try_into().ok()?);
        let area2: i128 = if N == 3 {
            let (dx1, dy1) = ((xs[1] - xs[0]) as i128, (ys[1] - ys[0]) as i128);
            let (dx2, dy2) = ((xs[2] - xs[0]) as i128, (ys[2] - ys[0]) as i128);
            dx1 * dy2 - dx2 * dy1
        } else {
            (0..N)
                .map(|i| {
                    let j = (i + 1) % N;
                    xs[i] as i128 * ys[j] as i128 - xs[j] as i128 * ys[i] as i128
                })
                .sum()
        };
        if area2 == 0 {
            return None;
        }
        let ccw = area2 > 0;
        let mut edges = [Edge { a: 0, b: 0, c: -1 }; 4];
        for (k, e) in edges.iter_mut().enumerate().take(N) {
            let (i, j) = if ccw {
                (k, (k + 1) % N)
            } else {
                ((N - k) % N, (2 * N - k - 1) % N)
            };
            *e = Edge::new(xs[i], ys[i], xs[j], ys[j]);
        }
        let (mut minx, mut maxx, mut miny, mut maxy) = (xs[0], xs[0], ys[0], ys[0]);
        for k in 1..N {
            minx = minx.min(xs[k]);
            maxx = maxx.max(xs[k]);
            miny = miny.min(ys[k]);
            maxy = maxy.max(ys[k]);
        }
        let ((x0, x1), (y0, y1)) = (pixel_centres(minx, maxx), pixel_centres(miny, maxy));
        let bbox = (x0, y0, x1, y1);
        Some((
            Coverage {
                edges,
                num_edges: N,
                bbox,
            },
            ccw,
        ))
    }

    /// Whether a triangle's edges (the first three) cover any pixel centre of the inclusive
    /// box (x0, y0, x1, y1): [`any_covered`], for boxes of a few pixels.
    #[inline]
    pub(crate) fn covers_any_of(&self, (x0, y0, x1, y1): (i32, i32, i32, i32)) -> bool {
        let e = &self.edges;
        let (ox, oy) = (x0 as i64 * FIXED_ONE, y0 as i64 * FIXED_ONE);
        let e0 = [e[0].eval(ox, oy), e[1].eval(ox, oy), e[2].eval(ox, oy)];
        let sx = [e[0].a * FIXED_ONE, e[1].a * FIXED_ONE, e[2].a * FIXED_ONE];
        let sy = [e[0].b * FIXED_ONE, e[1].b * FIXED_ONE, e[2].b * FIXED_ONE];
        any_covered(e0, sx, sy, x1 - x0 + 1, y1 - y0 + 1)
    }

    /// Calls `f(x, y)` for every covered pixel inside `rect` (x0, y0, x1, y1; exclusive
    /// upper bounds), row by row, with incremental integer edge stepping.
    #[inline]
    pub fn for_each_pixel(&self, rect: (i32, i32, i32, i32), mut f: impl FnMut(i32, i32)) {
        self.for_each_span(rect, |y, lo, hi| {
            for x in lo..=hi {
                f(x, y);
            }
        });
    }

    /// Calls `f(y, x_lo, x_hi)` for the covered span (inclusive, non-empty) of every row
    /// inside `rect` (x0, y0, x1, y1; exclusive upper bounds), bottom row first.
    ///
    /// Narrow regions test each pixel with incrementally stepped edge functions; wider ones
    /// solve each row's span bounds exactly, stepping the quotient and remainder of
    /// `E(x0, y) / (a·256)` from row to row (one division per edge, not one per row).
    #[inline]
    pub fn for_each_span(&self, rect: (i32, i32, i32, i32), mut f: impl FnMut(i32, i32, i32)) {
        let x0 = rect.0.max(self.bbox.0);
        let y0 = rect.1.max(self.bbox.1);
        let x1 = rect.2.min(self.bbox.2.saturating_add(1));
        let y1 = rect.3.min(self.bbox.3.saturating_add(1));
        if x0 >= x1 || y0 >= y1 {
            return;
        }
        let r = (x0, y0, x1, y1);
        // (Tiny regions are cheaper to scan pixel by pixel.)
        #[cfg(simd_kernel)]
        if x1 - x0 <= 8 && (x1 - x0) * (y1 - y0) >= 6 {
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

    /// Per-pixel edge tests of a region at most eight pixels wide, eight lanes at a time,
    /// when every edge value over it fits in i32 (false, nothing done, otherwise): each row's
    /// covered pixels as a bit mask (first to last covered pixel: the polygon is convex).
    #[cfg(simd_kernel)]
    #[inline(always)]
    fn mask_spans<const N: usize>(
        &self,
        (x0, y0, x1, y1): (i32, i32, i32, i32),
        f: &mut impl FnMut(i32, i32, i32),
    ) -> bool {
        const LIMIT: i64 = 1 << 30;
        let (w, h) = ((x1 - x0) as i64, (y1 - y0) as i64);
        let mut row = [0i32; N];
        let mut step = [0i32; N];
        let mut row_step = [0i32; N];
        for k in 0..N {
            let e = self.edges[k];
            let e0 = e.eval(x0 as i64 * FIXED_ONE, y0 as i64 * FIXED_ONE);
            // |E| over the region ≤ |E(x0, y0)| + |a|·256·w + |b|·256·h.
            if e0.abs() + (e.a.abs() * w + e.b.abs() * h) * FIXED_ONE >= LIMIT {
                return false;
            }
            row[k] = e0 as i32;
            step[k] = (e.a * FIXED_ONE) as i32;
            row_step[k] = (e.b * FIXED_ONE) as i32;
        }
        let width_mask = 0xFFu32 >> (8 - (x1 - x0)) as u32;
        // SAFETY: cfg(simd_kernel) is set only when the build enables AVX2 and FMA.
        unsafe { crate::simd::mask_rows(row, step, row_step, width_mask, (x0, y0, y1), f) };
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

/// Whether any of the w × h pixel centres of a box is covered, tested one by one (for a few
/// pixels): `e0` the three edge values at its first centre, `sx`/`sy` their steps per pixel.
/// Covered: all three values ≥ 0, i.e. the sign bit of their OR clear; none is covered when
/// the sign bit of the AND of those ORs is set.
#[inline(always)]
pub(crate) fn any_covered(e0: [i64; 3], sx: [i64; 3], sy: [i64; 3], w: i32, h: i32) -> bool {
    let at = |dx: i64, dy: i64| {
        let v = |k: usize| e0[k] + dx * sx[k] + dy * sy[k];
        v(0) | v(1) | v(2)
    };
    let mut none = at(0, 0);
    if w <= 2 && h <= 2 {
        // Boxes of at most 2 × 2 centres, unrolled.
        if w == 2 {
            none &= at(1, 0);
        }
        if h == 2 {
            none &= at(0, 1);
            if w == 2 {
                none &= at(1, 1);
            }
        }
    } else {
        for dy in 0..h as i64 {
            for dx in 0..w as i64 {
                none &= at(dx, dy);
            }
        }
    }
    none >= 0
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

/// A triangle after set-up: coverage, facing and interpolation, ready to be rasterized
/// within any rectangle.
#[derive(Clone, Debug)]
pub struct TriangleSetup {
    pub coverage: Coverage,
    /// Varyings are constant: [`TriangleSetup::varyings_at`] returns the first vertex's.
    pub flat: bool,
    /// Window-space facing (GL 2.1 §3.5.1) from the snapped signed area and glFrontFace.
    pub front_facing: bool,
    /// llvmpipe's f32 depth plane in y-down space: (a0, dz/dx, dz/dy) about the pixel-centre
    /// origin, and the framebuffer height for the flip.
    zplane: [f32; 3],
    /// Planes of 1/w and of each varying premultiplied by 1/w (perspective_coef), f32.
    wplane: [f32; 3],
    /// With `flat`: the first vertex's varyings as constant planes (v, 0, 0).
    vplanes: [[f32; 3]; MAX_VARYINGS],
    fb_height: i32,
    nv: usize,
}

impl TriangleSetup {
    /// Sets up a triangle given in window coordinates on a framebuffer of `fb_height` rows
    /// (`flat`: see [`TriangleSetup::from_parts`]). None when it snaps to zero area, covers
    /// no pixel centre, or its coordinates are not finite / out of range.
    pub fn new(
        w: [&WindowVertex; 3],
        front_ccw: bool,
        nv: usize,
        fb_height: usize,
        flat: bool,
    ) -> Option<TriangleSetup> {
        Self::from_parts(
            [w[0].pos(), w[1].pos(), w[2].pos()],
            [&w[0].var, &w[1].var, &w[2].var],
            front_ccw,
            nv,
            fb_height,
            flat,
        )
    }

    /// [`TriangleSetup::new`] from window positions and the vertices' varyings; with `flat`
    /// the varying planes are not computed (the first vertex's varyings are used as they are).
    pub fn from_parts(
        w: [WindowPos; 3],
        var: [&[f32; MAX_VARYINGS]; 3],
        front_ccw: bool,
        nv: usize,
        fb_height: usize,
        flat: bool,
    ) -> Option<TriangleSetup> {
        let f = [
            fixed_position(&w[0], fb_height)?,
            fixed_position(&w[1], fb_height)?,
            fixed_position(&w[2], fb_height)?,
        ];
        Self::from_fixed(f, w, var, front_ccw, nv, fb_height, flat)
    }

    /// [`TriangleSetup::from_parts`] with the vertices' snapped positions
    /// ([`fixed_position`]) already computed.
    #[allow(clippy::too_many_arguments)]
    #[inline]
    pub fn from_fixed(
        f: [[i64; 2]; 3],
        w: [WindowPos; 3],
        var: [&[f32; MAX_VARYINGS]; 3],
        front_ccw: bool,
        nv: usize,
        fb_height: usize,
        flat: bool,
    ) -> Option<TriangleSetup> {
        let xs = [f[0][0], f[1][0], f[2][0]];
        let ys = [f[0][1], f[1][1], f[2][1]];
        let (coverage, ccw) = Coverage::of_polygon::<3>(&xs, &ys)?;
        let b = coverage.bbox;
        if b.0 > b.2 || b.1 > b.3 {
            // No pixel centre inside the bounding box: nothing to rasterize (most of the
            // triangles of a mesh finer than the pixel grid).
            return None;
        }
        if (b.2 - b.0 + 1) as i64 * (b.3 - b.1 + 1) as i64 <= 4 {
            // A few candidate pixels: skip the planes when none of them is covered.
            if !coverage.covers_any_of(b) {
                return None;
            }
        }
        let nv = nv.min(MAX_VARYINGS);
        // lp_setup_tri.c hands clockwise triangles to the set-up code as (v1, v0, v2).
        let (o, ov) = if ccw {
            ([&w[0], &w[1], &w[2]], var)
        } else {
            ([&w[1], &w[0], &w[2]], [var[1], var[0], var[2]])
        };
        let g = PlaneGeometry::new(o);
        let zplane = g.plane([o[0].z, o[1].z, o[2].z]);
        let wplane = g.plane([o[0].inv_w, o[1].inv_w, o[2].inv_w]);
        let mut vplanes = [[0.0f32; 3]; MAX_VARYINGS];
        if flat {
            for (p, &v) in vplanes.iter_mut().zip(var[0].iter()).take(nv) {
                *p = [v, 0.0, 0.0];
            }
        } else {
            for (k, p) in vplanes.iter_mut().enumerate().take(nv) {
                *p = g.plane([
                    ov[0][k] * o[0].inv_w,
                    ov[1][k] * o[1].inv_w,
                    ov[2][k] * o[2].inv_w,
                ]);
            }
        }
        Some(TriangleSetup {
            coverage,
            flat,
            front_facing: ccw == front_ccw,
            zplane,
            wplane,
            vplanes,
            fb_height: fb_height as i32,
            nv,
        })
    }

    /// Window depth at the centre of pixel (x, y), linear in screen space, evaluated as
    /// llvmpipe's fragment shader does (lp_bld_interp.c: two `fmuladd`s, fused on the
    /// reference machine's FMA-capable CPU) on the y-down pixel coordinates:
    /// `fma(dzdy, y, fma(dzdx, x, a0))` in f32. This reproduces Mesa's stored depth exactly
    /// (tests/mesa_fixture.rs), which matters for depth-test ties.
    #[inline]
    pub fn depth_at(&self, x: i32, y: i32) -> f32 {
        let [a0, dzdx, dzdy] = self.zplane;
        let yd = (self.fb_height - 1 - y) as f32;
        fma_f32(dzdy, yd, fma_f32(dzdx, x as f32, a0))
    }

    /// Perspective-correct varyings at the centre of pixel (x, y) into `out[..nv]`, as
    /// llvmpipe's fragment shader computes them: each (a/w) plane and the 1/w plane
    /// evaluated with fused multiply-adds in f32, then `a = (a/w) · (1 / (1/w))`.
    #[inline]
    pub fn varyings_at(&self, x: i32, y: i32, out: &mut [f32; MAX_VARYINGS]) {
        if self.flat {
            for (o, p) in out.iter_mut().zip(&self.vplanes).take(self.nv) {
                *o = p[0];
            }
            return;
        }
        let (xf, yf) = (x as f32, (self.fb_height - 1 - y) as f32);
        let ev = |p: &[f32; 3]| fma_f32(p[2], yf, fma_f32(p[1], xf, p[0]));
        let oow = 1.0 / ev(&self.wplane);
        for (o, p) in out.iter_mut().zip(&self.vplanes).take(self.nv) {
            *o = ev(p) * oow;
        }
    }

    /// The constant varyings of a flat triangle.
    fn flat_values(&self) -> [f32; MAX_VARYINGS] {
        self.vplanes.map(|p| p[0])
    }

    /// Number of interpolated varyings.
    pub fn num_varyings(&self) -> usize {
        self.nv
    }
}

/// A vertex's snapped fixed-point position (x, y up) as triangle set-up uses it; None when a
/// coordinate is not finite or out of range (the vertex's triangles are not drawn).
#[inline]
pub fn fixed_position(w: &WindowPos, fb_height: usize) -> Option<[i64; 2]> {
    if !w.z.is_finite() || !w.inv_w.is_finite() {
        return None;
    }
    // llvmpipe snaps gallium's y-down coordinate; flip the fixed-point value so that sample
    // row j_d maps to GL row H−1−j_d (identical to snapping y up whenever both floats are
    // exact, which mesa-behaviour.md §4.2's model assumes).
    Some([
        snap(w.x)?,
        (fb_height as i64 - 1) * FIXED_ONE - snap(w.y_down)?,
    ])
}

/// The per-triangle terms of llvmpipe's attribute planes (lp_state_setup.c init_args +
/// calc_coef4) in f32, y-down space, for the vertices in the order the set-up code
/// receives them.
pub(crate) struct PlaneGeometry {
    x0c: f32,
    y0c: f32,
    dy20_ooa: f32,
    dy01_ooa: f32,
    dx20_ooa: f32,
    dx01_ooa: f32,
}

impl PlaneGeometry {
    pub(crate) fn new(v: [&WindowPos; 3]) -> Self {
        let (x0, y0) = (v[0].x, v[0].y_down);
        let (x1, y1) = (v[1].x, v[1].y_down);
        let (x2, y2) = (v[2].x, v[2].y_down);
        let (dx01, dy01) = (x0 - x1, y0 - y1);
        let (dx20, dy20) = (x2 - x0, y2 - y0);
        let e = dx01 * dy20;
        let f = dy01 * dx20;
        let ooa = 1.0 / (e - f);
        PlaneGeometry {
            x0c: x0 - 0.5,
            y0c: y0 - 0.5,
            dy20_ooa: dy20 * ooa,
            dy01_ooa: dy01 * ooa,
            dx20_ooa: dx20 * ooa,
            dx01_ooa: dx01 * ooa,
        }
    }

    /// The plane of attribute values `a` about the pixel-centre origin: (a0, da/dx, da/dy).
    #[inline]
    pub(crate) fn plane(&self, a: [f32; 3]) -> [f32; 3] {
        let da01 = a[0] - a[1];
        let da20 = a[2] - a[0];
        let dadx = da01 * self.dy20_ooa - da20 * self.dy01_ooa;
        let dady = da20 * self.dx01_ooa - da01 * self.dx20_ooa;
        let attr_0 = a[0] - (dadx * self.x0c + dady * self.y0c);
        [attr_0, dadx, dady]
    }

    /// (x0c, y0c, dy20/a, dy01/a, dx20/a, dx01/a), for `simd::planes8`.
    #[cfg(simd_kernel)]
    pub(crate) fn terms(&self) -> [f32; 6] {
        [
            self.x0c,
            self.y0c,
            self.dy20_ooa,
            self.dy01_ooa,
            self.dx20_ooa,
            self.dx01_ooa,
        ]
    }
}

/// Rasterizes a set-up triangle within `rect` (x0, y0, x1, y1; exclusive upper bounds,
/// already intersected with the draw region; clipped here to the target's rows), shading
/// each covered fragment and running the fragment operations.
///
/// Span by span: the y terms of the depth and varying planes are computed once per row
/// (exact f64 products, [`crate::fma_f32_product`]), so every value is bit-identical to
/// [`TriangleSetup::depth_at`] / [`TriangleSetup::varyings_at`]. The depth test runs before
/// any varying is evaluated (unless alpha testing needs the colour), and a colour-sum shader
/// ([`Shader::color_sum`]) has only the varyings it reads interpolated, with no per-pixel
/// dynamic call.
pub fn rasterize_triangle(
    t: &mut Target,
    ops: &FragmentOps,
    setup: &TriangleSetup,
    sh: &dyn Shader,
    rect: (i32, i32, i32, i32),
) {
    let rows = (t.row0 as i32, (t.row0 + t.rows) as i32);
    let rect = (rect.0, rect.1.max(rows.0), rect.2, rect.3.min(rows.1));
    let front = setup.front_facing;
    let nv = setup.nv;
    let plain = is_plain(t, ops);
    match sh.color_sum(front) {
        Some(cs) if setup.flat => {
            let c = color_sum_of(&setup.flat_values(), cs);
            if plain {
                plain_spans(t, ops, setup, rect, &mut FlatLanes(c));
            } else {
                shade_spans(t, ops, setup, rect, |_, _| c);
            }
        }
        Some(ColorSum {
            primary: p,
            secondary: None,
        }) if p + 4 <= nv => {
            let mut pl = PlaneSet::<4>::new(setup, [p, p + 1, p + 2, p + 3]);
            if plain {
                plain_spans(t, ops, setup, rect, &mut pl);
            } else {
                shade_spans(t, ops, setup, rect, |yd, xf| {
                    let v = pl.eval(yd, xf);
                    [v[0], v[1], v[2], v[3]]
                });
            }
        }
        Some(ColorSum {
            primary: p,
            secondary: Some(s),
        }) if p + 4 <= nv && s + 3 <= nv => {
            let mut pl = PlaneSet::<7>::new(setup, [p, p + 1, p + 2, p + 3, s, s + 1, s + 2]);
            if plain {
                plain_spans(t, ops, setup, rect, &mut pl);
            } else {
                shade_spans(t, ops, setup, rect, |yd, xf| {
                    let v = pl.eval(yd, xf);
                    [v[0] + v[4], v[1] + v[5], v[2] + v[6], v[3]]
                });
            }
        }
        _ if setup.flat => {
            let flat = setup.flat_values();
            shade_spans(t, ops, setup, rect, |_, _| sh.shade(front, &flat[..nv]));
        }
        _ => {
            let mut pl = PlaneSet::<MAX_VARYINGS>::new(setup, std::array::from_fn(|k| k));
            pl.n = nv;
            shade_spans(t, ops, setup, rect, |yd, xf| {
                let v = pl.eval(yd, xf);
                sh.shade(front, &v[..nv])
            });
        }
    }
}

/// The colour-sum shader's result for constant varyings.
fn color_sum_of(v: &[f32; MAX_VARYINGS], cs: ColorSum) -> [f32; 4] {
    let p = cs.primary;
    match cs.secondary {
        Some(s) => [
            v[p] + v[s],
            v[p + 1] + v[s + 1],
            v[p + 2] + v[s + 2],
            v[p + 3],
        ],
        None => [v[p], v[p + 1], v[p + 2], v[p + 3]],
    }
}

/// The perspective planes of `N` chosen varyings plus 1/w, with their y terms cached per
/// row: `eval` returns what [`TriangleSetup::varyings_at`] computes for those varyings.
struct PlaneSet<const N: usize> {
    n: usize,
    /// (a0, da/dx, da/dy) per chosen varying.
    planes: [[f32; 3]; N],
    w: [f32; 3],
    row_yd: f64,
    row_terms: [f64; N],
    row_w: f64,
}

impl<const N: usize> PlaneSet<N> {
    fn new(setup: &TriangleSetup, idx: [usize; N]) -> Self {
        PlaneSet {
            n: N,
            planes: idx.map(|k| setup.vplanes[k.min(MAX_VARYINGS - 1)]),
            w: setup.wplane,
            row_yd: f64::NAN,
            row_terms: [0.0; N],
            row_w: 0.0,
        }
    }

    #[inline(always)]
    fn eval(&mut self, yf: f32, xf: f32) -> [f32; N] {
        let yd = yf as f64;
        if yd.to_bits() != self.row_yd.to_bits() {
            self.row_yd = yd;
            self.row_w = self.w[2] as f64 * yd;
            for (r, p) in self.row_terms.iter_mut().zip(&self.planes).take(self.n) {
                *r = p[2] as f64 * yd;
            }
        }
        let ev = |p: &[f32; 3], row: f64| eval_plane(p, xf, yf, row);
        let oow = 1.0 / ev(&self.w, self.row_w);
        let mut out = [0.0f32; N];
        for ((o, p), r) in out
            .iter_mut()
            .zip(&self.planes)
            .zip(&self.row_terms)
            .take(self.n)
        {
            *o = ev(p, *r) * oow;
        }
        out
    }
}

/// Walks the covered spans of `setup` within `rect`, computing each fragment's depth and
/// running the fragment operations; `shade(yd, xf)` (y-down row and x of the pixel) is
/// called only when the colour is needed.
#[inline(always)]
fn shade_spans(
    t: &mut Target,
    ops: &FragmentOps,
    setup: &TriangleSetup,
    rect: (i32, i32, i32, i32),
    mut shade: impl FnMut(f32, f32) -> [f32; 4],
) {
    let zplane = setup.zplane;
    let h = setup.fb_height;
    if is_plain(t, ops) {
        return plain_spans(t, ops, setup, rect, &mut ScalarLanes(&mut shade));
    }
    setup.coverage.for_each_span(rect, |y, lo, hi| {
        let yd = (h - 1 - y) as f32;
        let zrow = zplane[2] as f64 * yd as f64;
        let base = t.index(0, y);
        for x in lo..=hi {
            let xf = x as f32;
            let z = ops.depth_fixed(eval_plane(&zplane, xf, yd, zrow));
            ops.process(t, base + x as usize, z, || shade(yd, xf));
        }
    });
}

/// The common RGBA8 case: no alpha test, stencil, blending or colour mask, clamped colour.
#[inline]
fn is_plain(t: &Target, ops: &FragmentOps) -> bool {
    ops.alpha_test.is_none()
        && ops.stencil.is_none()
        && ops.blend.is_none()
        && ops.color_mask == [true; 4]
        && ops.clamp
        && matches!(t.color, ColorRows::Rgba8(_))
}

/// Pixels processed together by [`plain_spans`].
const LANES: usize = 8;

/// A fragment colour source for [`plain_spans`]: the unclamped RGBA of `LANES` pixels of
/// one row (y-down row `yd`, pixel x coordinates `xf`), channel-major. `live` marks the
/// pixels whose colour is used (the others may be skipped or computed anyway).
trait LaneShader {
    fn shade_lanes(
        &mut self,
        yd: f32,
        xf: &[f32; LANES],
        live: &[bool; LANES],
    ) -> [[f32; LANES]; 4];

    /// The same colours for the vector kernel, when it can compute them.
    #[cfg(simd_kernel)]
    fn simd_colors(&self) -> Option<crate::simd::Colors<'_>> {
        None
    }
}

/// A constant colour (flat shading).
struct FlatLanes([f32; 4]);

impl LaneShader for FlatLanes {
    #[inline(always)]
    fn shade_lanes(&mut self, _: f32, _: &[f32; LANES], _: &[bool; LANES]) -> [[f32; LANES]; 4] {
        self.0.map(|c| [c; LANES])
    }

    #[cfg(simd_kernel)]
    fn simd_colors(&self) -> Option<crate::simd::Colors<'_>> {
        let c = self.0.map(|v| unorm_lane(v, 255.0));
        Some(crate::simd::Colors::Flat(
            c[0] | c[1] << 8 | c[2] << 16 | c[3] << 24,
        ))
    }
}

/// Any per-pixel shader, called for the live pixels only.
struct ScalarLanes<'a, F: FnMut(f32, f32) -> [f32; 4]>(&'a mut F);

impl<F: FnMut(f32, f32) -> [f32; 4]> LaneShader for ScalarLanes<'_, F> {
    #[inline(always)]
    fn shade_lanes(
        &mut self,
        yd: f32,
        xf: &[f32; LANES],
        live: &[bool; LANES],
    ) -> [[f32; LANES]; 4] {
        let mut out = [[0.0; LANES]; 4];
        for k in 0..LANES {
            if live[k] {
                let c = (self.0)(yd, xf[k]);
                for ch in 0..4 {
                    out[ch][k] = c[ch];
                }
            }
        }
        out
    }
}

impl<const N: usize> PlaneSet<N> {
    /// [`PlaneSet::eval`] for `LANES` pixels of one row.
    #[inline(always)]
    fn eval_lanes(&mut self, yf: f32, xf: &[f32; LANES]) -> [[f32; LANES]; N] {
        let yd = yf as f64;
        if yd.to_bits() != self.row_yd.to_bits() {
            self.row_yd = yd;
            self.row_w = self.w[2] as f64 * yd;
            for (r, p) in self.row_terms.iter_mut().zip(&self.planes).take(self.n) {
                *r = p[2] as f64 * yd;
            }
        }
        let oow: [f32; LANES] =
            std::array::from_fn(|k| 1.0 / eval_plane(&self.w, xf[k], yf, self.row_w));
        std::array::from_fn(|j| {
            std::array::from_fn(|k| {
                eval_plane(&self.planes[j], xf[k], yf, self.row_terms[j]) * oow[k]
            })
        })
    }
}

impl LaneShader for PlaneSet<4> {
    #[inline(always)]
    fn shade_lanes(&mut self, yd: f32, xf: &[f32; LANES], _: &[bool; LANES]) -> [[f32; LANES]; 4] {
        self.eval_lanes(yd, xf)
    }

    #[cfg(simd_kernel)]
    fn simd_colors(&self) -> Option<crate::simd::Colors<'_>> {
        Some(crate::simd::Colors::Persp {
            w: &self.w,
            planes: &self.planes,
        })
    }
}

impl LaneShader for PlaneSet<7> {
    /// Primary plus secondary colour (GL 2.1 §3.9), alpha from the primary.
    #[inline(always)]
    fn shade_lanes(&mut self, yd: f32, xf: &[f32; LANES], _: &[bool; LANES]) -> [[f32; LANES]; 4] {
        let v = self.eval_lanes(yd, xf);
        [
            std::array::from_fn(|k| v[0][k] + v[4][k]),
            std::array::from_fn(|k| v[1][k] + v[5][k]),
            std::array::from_fn(|k| v[2][k] + v[6][k]),
            v[3],
        ]
    }

    #[cfg(simd_kernel)]
    fn simd_colors(&self) -> Option<crate::simd::Colors<'_>> {
        Some(crate::simd::Colors::Persp {
            w: &self.w,
            planes: &self.planes,
        })
    }
}

/// `rne(clamp01(v)·scale)` with NaN → 0, for `scale` ≤ 2^24: what
/// [`crate::framebuffer::float_to_unorm8`] (scale 255) and
/// [`crate::framebuffer::depth_to_fixed`] (scale 2^bits − 1, bits ≤ 24) compute, in a form
/// that vectorizes (no float → int conversion).
#[inline(always)]
pub(crate) fn unorm_lane(v: f32, scale: f32) -> u32 {
    const TWO_23: f32 = 8_388_608.0;
    // f32::max/min return the non-NaN operand: NaN → 0 (clamp would keep the NaN).
    #[allow(clippy::manual_clamp)]
    let x = v.max(0.0).min(1.0) * scale;
    // Below 2^23, adding 2^23 rounds x half-to-even once and leaves the integer in the
    // mantissa; from 2^23 on, f32 values are integers and the mantissa holds x − 2^23.
    let big = x >= TWO_23;
    let t = if big { x } else { x + TWO_23 };
    (t.to_bits() - 0x4B00_0000) + if big { 0x80_0000 } else { 0 }
}

/// One group of `LANES` pixels of y-down row `yd` starting at pixel `x`, of which those in
/// `live_x` (inclusive) are covered: depth test (and write), then colours where it passed;
/// the other pixels are written back unchanged.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn plain_group(
    c: &mut [[u8; 4]; LANES],
    d: Option<&mut [u32; LANES]>,
    live_x: (i32, i32),
    x: i32,
    yd: f32,
    zplane: &[f32; 3],
    zrow: f64,
    ops: &FragmentOps,
    pass: &impl Fn(u32, u32) -> bool,
    shade: &mut impl LaneShader,
) {
    let bits = ops.depth_bits;
    let xf: [f32; LANES] = std::array::from_fn(|k| (x + k as i32) as f32);
    let live: [bool; LANES] = match d {
        Some(d) => {
            let z: [u32; LANES] = if bits <= 24 {
                let scale = ((1u32 << bits) - 1) as f32;
                std::array::from_fn(|k| unorm_lane(eval_plane(zplane, xf[k], yd, zrow), scale))
            } else {
                std::array::from_fn(|k| ops.depth_fixed(eval_plane(zplane, xf[k], yd, zrow)))
            };
            let live: [bool; LANES] = std::array::from_fn(|k| {
                let xk = x + k as i32;
                xk >= live_x.0 && xk <= live_x.1 && pass(z[k], d[k])
            });
            if ops.depth_write {
                for k in 0..LANES {
                    d[k] = if live[k] { z[k] } else { d[k] };
                }
            }
            live
        }
        None => std::array::from_fn(|k| {
            let xk = x + k as i32;
            xk >= live_x.0 && xk <= live_x.1
        }),
    };
    if !live.iter().any(|&l| l) {
        return;
    }
    let v = shade.shade_lanes(yd, &xf, &live);
    for k in 0..LANES {
        let px = unorm_lane(v[0][k], 255.0)
            | unorm_lane(v[1][k], 255.0) << 8
            | unorm_lane(v[2][k], 255.0) << 16
            | unorm_lane(v[3][k], 255.0) << 24;
        let old = u32::from_le_bytes(c[k]);
        c[k] = (if live[k] { px } else { old }).to_le_bytes();
    }
}

/// [`shade_spans`] for the plain RGBA8 state ([`is_plain`]), `LANES` pixels at a time:
/// depths computed and tested for all of them, colours computed for the group when any
/// passes and stored where the test passed — the same values as [`FragmentOps::process`]
/// (tested in `plain_rgba8_spans_match_the_fragment_pipeline`), without a branch per pixel.
#[inline(always)]
fn plain_spans(
    t: &mut Target,
    ops: &FragmentOps,
    setup: &TriangleSetup,
    rect: (i32, i32, i32, i32),
    shade: &mut impl LaneShader,
) {
    let depth = match (ops.depth_func, t.depth.is_some()) {
        (Some(f), true) => Some(f),
        _ => None,
    };
    match depth {
        None => plain_spans_with(t, ops, setup, rect, |_, _| true, shade),
        Some(CompareFunc::Less) => plain_spans_with(t, ops, setup, rect, |z, d| z < d, shade),
        Some(CompareFunc::Lequal) => plain_spans_with(t, ops, setup, rect, |z, d| z <= d, shade),
        Some(f) => plain_spans_with(t, ops, setup, rect, |z, d| f.test(z, d), shade),
    }
}

/// [`plain_spans`] with the depth test `pass(z, stored)` (always true without one).
#[inline(always)]
fn plain_spans_with(
    t: &mut Target,
    ops: &FragmentOps,
    setup: &TriangleSetup,
    rect: (i32, i32, i32, i32),
    pass: impl Fn(u32, u32) -> bool,
    shade: &mut impl LaneShader,
) {
    #[cfg(simd_kernel)]
    if let (Some(colors), true, true) =
        (shade.simd_colors(), ops.depth_bits <= 24, t.width >= LANES)
    {
        return simd_spans(t, ops, setup, rect, &colors);
    }
    let zplane = setup.zplane;
    let h = setup.fb_height;
    let (width, stride) = (t.width, t.stride);
    let row0 = t.row0;
    let ColorRows::Rgba8(color) = &mut t.color else {
        return;
    };
    let mut depth = t.depth.as_deref_mut();
    setup.coverage.for_each_span(rect, |y, lo, hi| {
        let yd = (h - 1 - y) as f32;
        let zrow = zplane[2] as f64 * yd as f64;
        let base = (y as usize - row0) * stride;
        let crow = &mut color[base..base + width];
        let mut drow = depth.as_deref_mut().map(|d| &mut d[base..base + width]);
        if width < LANES {
            // Too narrow for a group in place: through a padded copy.
            let mut c = [[0u8; 4]; LANES];
            c[..width].copy_from_slice(crow);
            let mut d = [0u32; LANES];
            if let Some(dr) = drow.as_deref() {
                d[..width].copy_from_slice(dr);
            }
            let dp = drow.is_some().then_some(&mut d);
            plain_group(
                &mut c,
                dp,
                (lo, hi),
                0,
                yd,
                &zplane,
                zrow,
                ops,
                &pass,
                shade,
            );
            crow.copy_from_slice(&c[..width]);
            if let Some(dr) = drow.as_deref_mut() {
                dr.copy_from_slice(&d[..width]);
            }
            return;
        }
        // Groups of the row in place; the last may start left of its first pixel so that it
        // stays inside the row (its earlier pixels are not live).
        let mut x = lo;
        while x <= hi {
            let start = (x as usize).min(width - LANES);
            let c: &mut [[u8; 4]; LANES] =
                (&mut crow[start..start + LANES]).try_into().expect("group");
            let d = drow.as_deref_mut().map(|d| {
                <&mut [u32; LANES]>::try_from(&mut d[start..start + LANES]).expect("group")
            });
            plain_group(
                c,
                d,
                (x, hi),
                start as i32,
                yd,
                &zplane,
                zrow,
                ops,
                &pass,
                shade,
            );
            x = start as i32 + LANES as i32;
        }
    });
}

/// [`plain_spans`] with the vector kernel (crate::simd): rows in groups of eight pixels on a
/// fixed grid of the row (so that a group's loads meet an earlier group's stores at the same
/// address), and pairs of short spans of consecutive rows two rows at a time. The spans are
/// collected [`SPAN_CHUNK`] rows at a time and drawn by [`draw_spans`], so that the planes'
/// broadcast coefficients are loaded once per chunk rather than once per row.
#[cfg(simd_kernel)]
fn simd_spans(
    t: &mut Target,
    ops: &FragmentOps,
    setup: &TriangleSetup,
    rect: (i32, i32, i32, i32),
    colors: &crate::simd::Colors<'_>,
) {
    let ds: crate::simd::DepthState = (
        ops.depth_func.unwrap_or(CompareFunc::Always),
        ((1u32 << ops.depth_bits) - 1) as f32,
        ops.depth_write,
    );
    // SAFETY: cfg(simd_kernel) is set only when the build enables AVX2 and FMA.
    let sp = unsafe { crate::simd::SpanPlanes::new(&setup.zplane, colors) };
    let h = setup.fb_height;
    use crate::simd::{BOX_ANY_DEPTH, BOX_LEQUAL, BOX_LESS, BOX_NO_DEPTH};
    let draw = match crate::simd::depth_mode(t.depth.is_some().then_some(ds)) {
        BOX_NO_DEPTH => draw_spans::<BOX_NO_DEPTH>,
        BOX_LESS => draw_spans::<BOX_LESS>,
        BOX_LEQUAL => draw_spans::<BOX_LEQUAL>,
        _ => draw_spans::<BOX_ANY_DEPTH>,
    };
    let mut spans = [(0, 0, 0); SPAN_CHUNK];
    let mut n = 0;
    setup.coverage.for_each_span(rect, |y, lo, hi| {
        spans[n] = (y, lo, hi);
        n += 1;
        if n == SPAN_CHUNK {
            draw(t, ds, &sp, h, &spans);
            n = 0;
        }
    });
    draw(t, ds, &sp, h, &spans[..n]);
}

/// Rows [`simd_spans`] collects before drawing them.
#[cfg(simd_kernel)]
const SPAN_CHUNK: usize = 64;

/// Draws [`simd_spans`]' spans `(y, lo, hi)` (consecutive rows, bottom row first) of a
/// framebuffer `h` rows high, for the depth mode `MODE` of `ds` (`simd::depth_mode`): two
/// consecutive rows whose spans fit in one four-pixel window together, other spans row by
/// row, each after asking for the lines of the span [`PREFETCH_ROWS`] ahead. (Two rows that
/// would pair but fall in two chunks are drawn one by one: the same pixels.)
#[cfg(simd_kernel)]
#[inline(never)]
fn draw_spans<const MODE: u8>(
    t: &mut Target,
    ds: crate::simd::DepthState,
    sp: &crate::simd::SpanPlanes,
    h: i32,
    spans: &[(i32, i32, i32)],
) {
    let (width, stride, row0) = (t.width, t.stride, t.row0);
    let ColorRows::Rgba8(color) = &mut t.color else {
        return;
    };
    let mut depth = t.depth.as_deref_mut();
    let mut i = 0;
    while i < spans.len() {
        let (y, lo, hi) = spans[i];
        if let Some(&(ya, loa, hia)) = spans.get(i + PREFETCH_ROWS) {
            prefetch_span(color, depth.as_deref(), (width, stride, row0), ya, loa, hia);
        }
        let pair = spans
            .get(i + 1)
            .filter(|&&(y1, lo1, hi1)| y1 == y + 1 && hi.max(hi1) - lo.min(lo1) < 4);
        let Some(&(y1, lo1, hi1)) = pair else {
            let base = (y as usize - row0) * stride;
            let crow = &mut color[base..base + width];
            let drow = depth.as_deref_mut().map(|d| &mut d[base..base + width]);
            let yd = (h - 1 - y) as f32;
            // SAFETY: cfg(simd_kernel) is set only when the build enables AVX2 and FMA.
            unsafe { crate::simd::span_row::<MODE>(crow, drow, ds, (lo, hi), yd, sp) };
            i += 1;
            continue;
        };
        // lo..=hi and lo1..=hi1 lie in s..s+4 (rows are at least eight pixels wide here).
        let s = (lo.min(lo1) as usize).min(width - 4);
        let b0 = (y as usize - row0) * stride;
        let (r0, r1) = color[b0..b0 + stride + width].split_at_mut(stride);
        let c0: &mut [[u8; 4]; 4] = (&mut r0[s..s + 4]).try_into().expect("window");
        let c1: &mut [[u8; 4]; 4] = (&mut r1[s..s + 4]).try_into().expect("window");
        let d = depth.as_deref_mut().map(|d| {
            let (d0, d1) = d[b0..b0 + stride + width].split_at_mut(stride);
            let d0: &mut [u32; 4] = (&mut d0[s..s + 4]).try_into().expect("window");
            let d1: &mut [u32; 4] = (&mut d1[s..s + 4]).try_into().expect("window");
            ([d0, d1], ds)
        });
        let yd = [(h - 1 - y) as f32, (h - 1 - y1) as f32];
        let live = [(lo, hi), (lo1, hi1)];
        // SAFETY: cfg(simd_kernel) is set only when the build enables AVX2 and FMA.
        unsafe { crate::simd::plain_pair([c0, c1], d, live, s as i32, yd, sp) };
        i += 2;
    }
}

/// Spans [`draw_spans`] looks ahead to ask for the depth and colour lines of: spans are drawn
/// bottom row first, and every row of a row-major framebuffer lies on its own pages, where
/// the hardware prefetchers do not follow.
#[cfg(simd_kernel)]
const PREFETCH_ROWS: usize = 3;
/// The widest span (pixels less one) [`draw_spans`] prefetches: along longer spans the
/// hardware prefetchers keep up, and rows ahead of them would not stay in L1.
#[cfg(simd_kernel)]
const PREFETCH_SPAN: i32 = 128;

/// Asks for the depth and colour lines of columns `lo - 8..=hi + 8` of row `y` of a band
/// (rows of `width` pixels, `stride` apart, from row `row0`), when the span is at most
/// [`PREFETCH_SPAN`] wide.
#[cfg(simd_kernel)]
#[inline(always)]
fn prefetch_span(
    color: &[[u8; 4]],
    depth: Option<&[u32]>,
    (width, stride, row0): (usize, usize, usize),
    y: i32,
    lo: i32,
    hi: i32,
) {
    use std::arch::x86_64::{_mm_prefetch, _MM_HINT_T0};
    if hi - lo > PREFETCH_SPAN {
        return;
    }
    let base = (y as usize - row0) * stride;
    let (l, r) = (
        (lo - 8).max(0) as usize,
        (hi + 8).min(width as i32 - 1) as usize,
    );
    // Every 16 pixels from l, and r (the last line when the steps passed it).
    let mut x = l;
    loop {
        // SAFETY: a prefetch has no effect but on the cache, whatever its address (these
        // lie in the band: row y, columns l..=r).
        unsafe {
            _mm_prefetch::<_MM_HINT_T0>(color.as_ptr().wrapping_add(base + x).cast());
            if let Some(d) = depth {
                _mm_prefetch::<_MM_HINT_T0>(d.as_ptr().wrapping_add(base + x).cast());
            }
        }
        if x == r {
            break;
        }
        x = (x + 16).min(r);
    }
}

/// Below this many bounding-box pixels a batch is rasterized on the calling thread alone.
pub const PARALLEL_MIN_PIXELS: i64 = 32 * 1024;
/// Rows per band when a batch is rasterized on several threads (bands are dealt to the
/// threads round-robin).
pub const BAND_ROWS: usize = 32;

/// The number of threads batches are rasterized on (the machine's available parallelism,
/// at most 8; the `FIXEDGL_THREADS` environment variable overrides it).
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

/// The [`raster_threads`] worker threads that rasterization and the `gl` crate's parallel
/// stages run on (created on first use).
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

/// Rasterizes set-up triangles (from [`setup_triangles`]) in order with the fragment
/// operations of `st`. Large batches are rasterized on [`raster_threads`] threads, each
/// owning disjoint bands of rows and walking the triangles in order, so every pixel sees
/// its fragments in primitive order and the result does not depend on the thread count.
pub fn rasterize_triangles(
    fb: &mut Framebuffer,
    st: &RasterState,
    sh: &dyn Shader,
    tris: &[TriangleSetup],
) {
    rasterize_triangles_on(fb, st, sh, tris, raster_threads());
}

/// [`rasterize_triangles`] on `threads` threads (when the batch is large enough).
pub fn rasterize_triangles_on(
    fb: &mut Framebuffer,
    st: &RasterState,
    sh: &dyn Shader,
    tris: &[TriangleSetup],
    threads: usize,
) {
    let Some(region) = st.draw_region(fb) else {
        return;
    };
    let ops = FragmentOps::new(st, fb);
    let threads = threads.max(1);
    let rows_of = |t: &TriangleSetup| {
        let b = t.coverage.bbox;
        (b.1.max(region.1), b.3.min(region.3 - 1))
    };
    let work: i64 = tris
        .iter()
        .map(|t| {
            let b = t.coverage.bbox;
            let w = (b.2.min(region.2 - 1) - b.0.max(region.0) + 1).max(0) as i64;
            let (y0, y1) = rows_of(t);
            w * (y1 - y0 + 1).max(0) as i64
        })
        .sum();
    if work < PARALLEL_MIN_PIXELS || fb.height <= BAND_ROWS {
        let mut target = fb.target();
        for t in tris {
            rasterize_triangle(&mut target, &ops, t, sh, region);
        }
        return;
    }
    // Band-major: each thread bins the triangles into its bands, then rasterizes band after
    // band, so that a band's colour and depth rows stay in cache across the triangles.
    let threads = if threads < 2 { 1 } else { threads };
    let mut groups: Vec<Vec<Target>> = (0..threads).map(|_| Vec::new()).collect();
    for (i, band) in fb.target().split_rows(BAND_ROWS).into_iter().enumerate() {
        groups[i % threads].push(band);
    }
    let run = |tid: usize, mut bands: Vec<Target>| {
        let mut bins: Vec<Vec<u32>> = vec![Vec::new(); bands.len()];
        for (i, t) in tris.iter().enumerate() {
            let (y0, y1) = rows_of(t);
            if y0 > y1 {
                continue;
            }
            for bin in &mut bins[owned_bands(tid, threads, y0, y1)] {
                bin.push(i as u32);
            }
        }
        for (band, bin) in bands.iter_mut().zip(&bins) {
            for &i in bin {
                rasterize_triangle(band, &ops, &tris[i as usize], sh, region);
            }
        }
    };
    if threads == 1 {
        let g = groups.pop().expect("one group");
        return run(0, g);
    }
    let groups: Vec<_> = groups.into_iter().enumerate().collect();
    run_groups(groups, &|(tid, g)| run(tid, g));
}

/// Runs `run` on each group, on the worker threads: from a worker thread, the first group
/// there and the others on the other workers; from a thread outside the pool, all of them on
/// the workers while the calling thread blocks. (A worker woken while the calling thread
/// stays busy was often queued on the calling thread's CPU and waited there for
/// milliseconds while the other CPU idled: docs/performance-log.md, twelfth pass.)
fn run_groups<G: Send>(groups: Vec<G>, run: &(impl Fn(G) + Sync)) {
    fn spread<'s, G: Send + 's>(
        s: &rayon::Scope<'s>,
        groups: Vec<G>,
        run: &'s (impl Fn(G) + Sync),
    ) {
        let mut it = groups.into_iter();
        let first = it.next().expect("at least one group");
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

/// Where [`each_setup_prepared`] hands its triangles: each set-up, and (when the receiver
/// can draw them without one) unclipped triangles as they are.
pub trait TriangleSink {
    /// One set-up triangle, culling done.
    fn set_up(&mut self, t: &TriangleSetup);

    /// An unclipped triangle: the vertices' snapped positions, window positions and
    /// varyings (flat shading: the provoking vertex's, three times). True when handled
    /// (drawn, or nothing to draw); false: it is set up and passed to [`TriangleSink::set_up`].
    fn unclipped(
        &mut self,
        f: [[i64; 2]; 3],
        pos: [&WindowPos; 3],
        var: [&[f32; MAX_VARYINGS]; 3],
    ) -> bool {
        let _ = (f, pos, var);
        false
    }
}

impl<F: FnMut(&TriangleSetup)> TriangleSink for F {
    fn set_up(&mut self, t: &TriangleSetup) {
        self(t)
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

/// Which rows a rasterizing thread owns.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Own {
    /// Every row (one thread).
    All,
    /// Bands `tid`, `tid + threads`, … of [`BAND_ROWS`] rows each.
    Interleaved { tid: usize, threads: usize },
    /// GL rows `lo..=hi`, one band ([`balanced_cuts`]).
    Rows(i32, i32),
}

/// One thread's bands of rows and which rows they are.
pub(crate) struct BandSet<'f> {
    bands: Vec<Target<'f>>,
    pub(crate) own: Own,
    /// The small path's early depth rejection, for a thread with one band
    /// ([`crate::small::EarlyDepth`]).
    #[cfg(simd_kernel)]
    pub(crate) early_depth: Option<crate::small::EarlyDepth>,
    /// The last box whose neighbouring lines the small path asked for (x0, x1, y0, y1).
    #[cfg(simd_kernel)]
    pub(crate) prefetched: (i32, i32, i32, i32),
}

impl<'f> BandSet<'f> {
    /// The early depth test and the thread's bands.
    #[cfg(simd_kernel)]
    pub(crate) fn early_depth_and_band(
        &mut self,
    ) -> (Option<&mut crate::small::EarlyDepth>, &[Target<'f>]) {
        (self.early_depth.as_mut(), &self.bands)
    }
}

impl<'f> BandSet<'f> {
    /// This thread's bands that GL rows y0..=y1 (non-negative, y0 ≤ y1) reach.
    #[inline(always)]
    pub(crate) fn reached(&mut self, y0: i32, y1: i32) -> &mut [Target<'f>] {
        match self.own {
            Own::All => &mut self.bands[..],
            Own::Interleaved { tid, threads } => {
                let r = owned_bands(tid, threads, y0, y1);
                &mut self.bands[r]
            }
            Own::Rows(lo, hi) => {
                let n = (y1 >= lo && y0 <= hi) as usize;
                &mut self.bands[..n]
            }
        }
    }

    /// Whether GL rows y0..=y1 (y0 ≤ y1, non-negative) reach a band of this thread.
    #[inline(always)]
    fn reaches(&self, y0: i32, y1: i32) -> bool {
        match self.own {
            Own::All => true,
            Own::Interleaved { tid, threads } => !owned_bands(tid, threads, y0, y1).is_empty(),
            Own::Rows(lo, hi) => y1 >= lo && y0 <= hi,
        }
    }
}

/// The [`TriangleSink`] of one rasterizing thread of [`set_up_and_rasterize`] and [`draw_pieces`].
struct BandSink<'a, 'f> {
    bands: BandSet<'f>,
    region: (i32, i32, i32, i32),
    ops: &'a FragmentOps,
    sh: &'a dyn Shader,
    #[cfg(simd_kernel)]
    small: Option<&'a crate::small::SmallPath>,
    /// Where threads done with their rows ask for some of this thread's (runs of rows).
    handoff: Option<&'a Handoff<'f>>,
}

/// Rows handed from a rasterizing thread still drawing to one done with its own (runs of
/// rows, [`Layout::Cuts`]): the giver stops before triangle `start` at a row cut and hands
/// the rows above it, with every triangle before `start` drawn there, to the taker, which
/// draws the triangles from `start` on there. Each row still sees every triangle in order.
struct Handoff<'f> {
    /// A thread is waiting for rows.
    wanted: std::sync::atomic::AtomicBool,
    /// Rows handed over and not yet taken: (first triangle, the rows, their band).
    slot: std::sync::Mutex<Option<(usize, Own, Target<'f>)>>,
    /// Runs of rows being drawn or handed over and not yet taken.
    running: std::sync::atomic::AtomicUsize,
    /// A run panicked: nobody waits for rows any more (the panic continues in the caller).
    aborted: std::sync::atomic::AtomicBool,
}

/// Held while a run of rows is drawn: a panic in it counts the run done and stops the
/// waiting, so that the other threads finish and the panic reaches the caller.
struct RunUnwind<'h, 'f>(Option<&'h Handoff<'f>>);

impl Drop for RunUnwind<'_, '_> {
    fn drop(&mut self) {
        use std::sync::atomic::Ordering::{AcqRel, Release};
        if let (Some(h), true) = (self.0, std::thread::panicking()) {
            h.aborted.store(true, Release);
            h.running.fetch_sub(1, AcqRel);
        }
    }
}

/// Threads spinning while they wait for another worker's work (rows to take over, or a
/// lighting chunk another thread runs): see [`workers_waiting`].
static SPINNING: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// Whether a worker thread is spinning while it waits for another worker's work. The
/// application thread tests it at glEnd and yields its CPU when one is: with more threads
/// than CPUs, the worker being waited for may be queued behind it on its CPU.
pub fn workers_waiting() -> bool {
    SPINNING.load(std::sync::atomic::Ordering::Relaxed) > 0
}

/// Counts the calling thread in [`workers_waiting`] while the guard lives.
pub struct Spinning(());

impl Spinning {
    pub fn start() -> Spinning {
        SPINNING.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        Spinning(())
    }
}

impl Drop for Spinning {
    fn drop(&mut self) {
        SPINNING.fetch_sub(1, std::sync::atomic::Ordering::Relaxed);
    }
}

/// A thread hands rows over only with at least this many triangles left to draw (a mesh of
/// about a thousand large triangles, the 23 × 23 sphere at 1024², had one thread draw a third
/// more than the other while the other waited, with 1024 here).
const HANDOFF_MIN_TRIANGLES: usize = 128;
/// Triangles before a thread whose offer of rows was not taken offers again (then twice as
/// many after each offer not taken).
const HANDOFF_FIRST_GAP: usize = 1024;
/// The least rows each side of a handed-over cut keeps.
const HANDOFF_MIN_ROWS: i32 = 16;

impl<'f> Handoff<'f> {
    /// Called by a thread done with its run of rows: rows handed over to it, or None once
    /// no thread has any left to draw. Meanwhile the thread runs other pool work (lighting
    /// ahead) or yields.
    fn done_and_wait(&self) -> Option<(usize, Own, Target<'f>)> {
        use std::sync::atomic::Ordering::{AcqRel, Acquire, Release};
        self.running.fetch_sub(1, AcqRel);
        let _spinning = Spinning::start();
        loop {
            {
                // Under the slot's lock, as rows are handed over: asks only while the slot is
                // empty, so no rows are handed over to nobody.
                let mut slot = self
                    .slot
                    .lock()
                    .unwrap_or_else(std::sync::PoisonError::into_inner);
                if let Some(w) = slot.take() {
                    return Some(w);
                }
                // (Rows are handed over only while counted in `running`.)
                if self.running.load(Acquire) == 0 || self.aborted.load(Acquire) {
                    return None;
                }
                self.wanted.store(true, Release);
            }
            match rayon::yield_now() {
                Some(rayon::Yield::Executed) => {}
                _ => std::thread::yield_now(),
            }
        }
    }
}

impl BandSink<'_, '_> {
    /// Whether a thread waits for rows (cheap: tested every eight triangles).
    #[inline(always)]
    fn rows_wanted(&self) -> bool {
        self.handoff
            .is_some_and(|h| h.wanted.load(std::sync::atomic::Ordering::Relaxed))
    }

    /// With a thread waiting for rows, at triangle `start` of `n`: hands this thread's rows
    /// from GL row `cut(lo, hi)` up (its rows lo..=hi, both sides at least
    /// [`HANDOFF_MIN_ROWS`]) to that thread, which draws the triangles from `start` on there
    /// (every triangle before `start` is drawn). Returns the triangle from which to offer
    /// rows again: `start` after a hand-over, `gap` later after a cut not taken, `n` (never)
    /// when the run is too short to cut.
    fn offer_rows(
        &mut self,
        (start, n, gap): (usize, usize, usize),
        cut: impl FnOnce(i32, i32) -> usize,
    ) -> usize {
        use std::sync::atomic::Ordering::{AcqRel, Relaxed};
        let (Some(h), Own::Rows(lo, hi), 1) =
            (self.handoff, self.bands.own, self.bands.bands.len())
        else {
            return n;
        };
        if hi - lo + 1 < 2 * HANDOFF_MIN_ROWS {
            return n;
        }
        let not_taken = start + gap;
        let cut = cut(lo, hi) as i32;
        if !(lo + HANDOFF_MIN_ROWS..=hi + 1 - HANDOFF_MIN_ROWS).contains(&cut) {
            return not_taken;
        }
        let mut slot = h
            .slot
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        if slot.is_some() || !h.wanted.swap(false, AcqRel) {
            return not_taken;
        }
        let band = self.bands.bands.pop().expect("one band");
        let at = cut as usize - band.row0;
        let mut parts = band.split_at_rows([at]).into_iter();
        let (below, above) = (parts.next().expect("two"), parts.next().expect("two"));
        self.bands.bands.push(below);
        self.bands.own = Own::Rows(lo, cut - 1);
        h.running.fetch_add(1, Relaxed);
        *slot = Some((start, Own::Rows(cut, hi), above));
        #[cfg(test)]
        tests::HANDOFFS.fetch_add(1, Relaxed);
        start
    }
}

impl BandSink<'_, '_> {
    /// Whether GL rows y0..=y1 reach a band of this thread (inside the draw region).
    #[inline(always)]
    fn reaches(&self, y0: i32, y1: i32) -> bool {
        if self.bands.own == Own::All {
            return true;
        }
        let (y0, y1) = (y0.max(self.region.1), y1.min(self.region.3 - 1));
        y0 <= y1 && self.bands.reaches(y0, y1)
    }
}

impl TriangleSink for BandSink<'_, '_> {
    fn set_up(&mut self, t: &TriangleSetup) {
        let b = t.coverage.bbox;
        let (y0, y1) = (b.1.max(self.region.1), b.3.min(self.region.3 - 1));
        if y0 > y1 {
            return;
        }
        for band in self.bands.reached(y0, y1) {
            rasterize_triangle(band, self.ops, t, self.sh, self.region);
        }
    }

    #[cfg(simd_kernel)]
    fn unclipped(
        &mut self,
        f: [[i64; 2]; 3],
        pos: [&WindowPos; 3],
        var: [&[f32; MAX_VARYINGS]; 3],
    ) -> bool {
        let Some(s) = self.small else {
            return false;
        };
        let c = |k: usize, v: usize| i32::try_from(f[k][v]).ok();
        let (Some(x0), Some(x1), Some(x2), Some(y0), Some(y1), Some(y2)) =
            (c(0, 0), c(1, 0), c(2, 0), c(0, 1), c(1, 1), c(2, 1))
        else {
            return false;
        };
        let t = crate::small::Snapped::new([x0, x1, x2], [y0, y1, y2]);
        s.draw(&t, pos, var, &mut self.bands)
    }
}

/// Sets up and rasterizes `n` triangles in order, the set-up done by the rasterizing
/// threads themselves: each thread owns bands of rows (as in [`rasterize_triangles`]), walks
/// all triangles, and sets up (`set_up(i, sink)`: hands triangle `i` to `sink`, nothing when
/// it is culled or clipped away) and rasterizes only those that reach its bands.
/// `rows(i)`: a conservative range of GL rows (inclusive) that triangle `i` may cover, None
/// when unknown. No set-up buffer is written: each set-up is rasterized while in cache, and
/// small unclipped triangles in the plain state are drawn without one (crate::small).
pub fn set_up_and_rasterize(
    fb: &mut Framebuffer,
    st: &RasterState,
    sh: &dyn Shader,
    n: usize,
    rows: impl Fn(usize) -> Option<(i32, i32)> + Sync,
    set_up: impl Fn(usize, &mut dyn TriangleSink) + Sync,
) {
    set_up_and_rasterize_on(fb, st, sh, n, rows, set_up, raster_threads());
}

/// [`set_up_and_rasterize`] on `threads` threads.
pub fn set_up_and_rasterize_on(
    fb: &mut Framebuffer,
    st: &RasterState,
    sh: &dyn Shader,
    n: usize,
    rows: impl Fn(usize) -> Option<(i32, i32)> + Sync,
    set_up: impl Fn(usize, &mut dyn TriangleSink) + Sync,
    threads: usize,
) {
    on_band_threads(
        fb,
        st,
        sh,
        threads,
        Layout::Interleaved,
        false,
        |sink, _| {
            for i in 0..n {
                if let Some((y0, y1)) = rows(i) {
                    if !sink.reaches(y0, y1) {
                        continue;
                    }
                }
                set_up(i, sink);
            }
        },
    );
}

/// A queued triangle: its vertices' indices and its provoking vertex's.
pub type IndexedTriangle = ([u32; 3], u32);

/// The triangles [`draw_pieces`] draws, in order.
#[derive(Clone, Copy, Debug)]
pub enum Pieces<'a> {
    /// Each triangle's vertex indices and provoking vertex.
    Indexed(&'a [IndexedTriangle]),
    /// Independent triangles (GL_TRIANGLES) read straight from an index list: triangle `i`
    /// is `elements[3i..3i + 3]`, each index plus `base`, and its provoking vertex is the
    /// triple's `pv`-th (0 or 2). A trailing partial triple is not drawn.
    Triples {
        elements: &'a [u32],
        base: u32,
        pv: usize,
    },
}

impl Pieces<'_> {
    /// The number of triangles.
    pub fn len(&self) -> usize {
        match self {
            Pieces::Indexed(p) => p.len(),
            Pieces::Triples { elements, .. } => elements.len() / 3,
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Triangle `i`.
    #[inline(always)]
    pub fn get(&self, i: usize) -> IndexedTriangle {
        match *self {
            Pieces::Indexed(p) => p[i],
            Pieces::Triples { elements, base, pv } => {
                let v = elements.as_chunks::<3>().0[i].map(|k| k.wrapping_add(base));
                (v, if pv == 0 { v[0] } else { v[2] })
            }
        }
    }

    /// Triangles `i..i + 8` (all exist) where the vector kernel gathers their indices.
    #[cfg(simd_kernel)]
    #[inline(always)]
    fn words8(&self, i: usize) -> crate::simd::TriangleWords<'_> {
        match *self {
            Pieces::Indexed(p) => {
                crate::simd::TriangleWords::indexed(p[i..i + 8].try_into().expect("8"))
            }
            Pieces::Triples { elements, base, .. } => {
                let t: &[u32; 24] = elements[3 * i..3 * i + 24].try_into().expect("24");
                crate::simd::TriangleWords::triples(t, base)
            }
        }
    }
}

/// Sets up and rasterizes the triangles `pieces` of the vertices `verts` (prepared as
/// `prepared`, [`prepare_vertices`]) in order, as [`set_up_and_rasterize`] does with
/// [`each_setup_prepared`] for each, but reading the prepared vertices directly: the rows a
/// triangle reaches, its snapped positions and (small path) its drawing come from one
/// look-up of its vertices. `clipped(i, sink)` sets up triangle `i` when a vertex of it lies
/// outside the view volume (the caller's clipping path; its varyings already flat for flat
/// shading).
pub fn draw_pieces(
    fb: &mut Framebuffer,
    st: &RasterState,
    sh: &dyn Shader,
    verts: &[Vertex],
    prepared: &[PreparedVertex],
    pieces: Pieces<'_>,
    clipped: impl Fn(usize, &mut dyn TriangleSink) + Sync,
) {
    draw_pieces_on(
        fb,
        st,
        sh,
        (verts, prepared, pieces),
        clipped,
        raster_threads(),
    );
}

/// [`draw_pieces`] on `threads` threads.
pub fn draw_pieces_on(
    fb: &mut Framebuffer,
    st: &RasterState,
    sh: &dyn Shader,
    (verts, prepared, pieces): (&[Vertex], &[PreparedVertex], Pieces<'_>),
    clipped: impl Fn(usize, &mut dyn TriangleSink) + Sync,
    threads: usize,
) {
    if st.cull == Some(CullFace::FrontAndBack) {
        return;
    }
    let (nv, fb_height) = (st.num_varyings.min(MAX_VARYINGS), fb.height);
    let (front_ccw, flat) = (st.front_ccw, st.flat_shading);
    // Each window of triangles is cut into one run of rows per thread, of about equal work
    // (fewer triangles reach two threads than with interleaved bands).
    let layout = match (band_threads(threads, fb_height), st.draw_region(fb)) {
        #[cfg(test)]
        (t, Some(_)) if t > 1 && tests::FORCED_CUT.get() > 0 => {
            let c = tests::FORCED_CUT.get().min(fb_height - t);
            Layout::Cuts((0..t - 1).map(|k| c + k).collect())
        }
        (t, Some(r)) if t > 1 => Layout::Cuts(balanced_cuts(
            prepared,
            &pieces,
            0..pieces.len(),
            fb_height,
            (r.1, r.3 - 1),
            t,
        )),
        _ => Layout::Interleaved,
    };
    on_band_threads(fb, st, sh, threads, layout, true, |sink, start| {
        #[cfg(simd_kernel)]
        let mut rs = crate::simd::RejectState {
            region: sink.region,
            own: sink.bands.own,
            front_ccw,
            cull: st.cull,
        };
        // Batches of eight whose triangles certainly draw nothing here are skipped before
        // any per-triangle work (simd::reject8); the rest are drawn in order.
        #[cfg(simd_kernel)]
        let gather_ok = prepared.len() < i32::MAX as usize / PREPARED_WORDS;
        #[cfg_attr(not(simd_kernel), allow(unused_mut))]
        let mut skip = 0u32;
        #[cfg(simd_kernel)]
        let mut batch: Option<crate::simd::Reject8> = None;
        // Batches left untested after one that neither skipped nor drew a triangle (meshes of
        // large triangles).
        #[cfg(simd_kernel)]
        let mut rest = 0u32;
        let n = pieces.len();
        // No rows handed over before this triangle (after a cut that was not taken), and the
        // triangles to the next offer after one more is not taken: doubled after each, so
        // that a thread walking a long tail of triangles outside its rows (whose cuts are
        // never taken: no work there) does not sample the tail again every 1024 triangles.
        let mut next_offer = start;
        let mut offer_gap = HANDOFF_FIRST_GAP;
        let mut left = start..n;
        while let Some(i) = left.next() {
            // A thread done with its rows takes some of these (start is a multiple of 8).
            if i % 8 == 0 && i >= next_offer && n - i >= HANDOFF_MIN_TRIANGLES && sink.rows_wanted()
            {
                next_offer = sink.offer_rows((i, n, offer_gap), |lo, hi| {
                    balanced_cuts(prepared, &pieces, i..n, fb_height, (lo, hi), 2)[0]
                });
                offer_gap = if next_offer == i {
                    HANDOFF_FIRST_GAP
                } else {
                    offer_gap.saturating_mul(2)
                };
                #[cfg(simd_kernel)]
                {
                    rs.own = sink.bands.own;
                }
            }
            #[cfg(simd_kernel)]
            if i % 8 == 0 {
                skip = 0;
                batch = None;
                if rest > 0 {
                    rest -= 1;
                } else if gather_ok && i + 8 <= n {
                    let tris = pieces.words8(i);
                    // SAFETY: this module's vector kernel exists only when the build enables
                    // AVX2 and FMA; reject8 checks the indices against `prepared`.
                    if let Some(r) = unsafe { crate::simd::reject8(tris, prepared, &rs) } {
                        skip = r.skip;
                        if skip == 0xFF {
                            // None of the eight draws here.
                            left = i + 8..n;
                            continue;
                        }
                        if skip == 0 && r.known == 0 {
                            rest = 3;
                        }
                        batch = Some(r);
                    }
                }
            }
            if skip >> (i % 8) & 1 != 0 {
                continue;
            }
            let (idx, pv) = pieces.get(i);
            let p = idx.map(|k| &prepared[k as usize]);
            #[cfg(simd_kernel)]
            if let (Some(r), Some(s)) = (&batch, sink.small) {
                let l = i % 8;
                if r.known >> l & 1 != 0 {
                    let var = if flat {
                        [&verts[pv as usize].var; 3]
                    } else {
                        idx.map(|k| &verts[k as usize].var)
                    };
                    let pos = [&p[0].pos, &p[1].pos, &p[2].pos];
                    let known = (r.x0[l], r.y0[l], r.cover[l], r.ccw >> l & 1 != 0);
                    if s.draw_known(known, pos, var, &mut sink.bands) {
                        continue;
                    }
                }
            }
            if !(p[0].inside() && p[1].inside() && p[2].inside()) {
                if let Some((y0, y1)) = clipped_rows(p) {
                    if !sink.reaches(y0, y1) {
                        continue;
                    }
                }
                clipped(i, sink);
                continue;
            }
            let (Some(f0), Some(f1), Some(f2)) = (p[0].fixed32(), p[1].fixed32(), p[2].fixed32())
            else {
                continue;
            };
            #[cfg(simd_kernel)]
            let t = crate::small::Snapped::new([f0[0], f1[0], f2[0]], [f0[1], f1[1], f2[1]]);
            #[cfg(simd_kernel)]
            let (lo, hi) = (t.ylo, t.yhi);
            #[cfg(not(simd_kernel))]
            let (lo, hi) = (f0[1].min(f1[1]).min(f2[1]), f0[1].max(f1[1]).max(f2[1]));
            let (y0, y1) = pixel_centres(lo as i64, hi as i64);
            if !sink.reaches(y0, y1) {
                continue;
            }
            let var = if flat {
                [&verts[pv as usize].var; 3]
            } else {
                idx.map(|k| &verts[k as usize].var)
            };
            let pos = [&p[0].pos, &p[1].pos, &p[2].pos];
            #[cfg(simd_kernel)]
            if let Some(s) = sink.small {
                if s.draw(&t, pos, var, &mut sink.bands) {
                    continue;
                }
            }
            let f = [f0, f1, f2].map(|v| v.map(|c| c as i64));
            let pos = [p[0].pos, p[1].pos, p[2].pos];
            if let Some(s) = TriangleSetup::from_fixed(f, pos, var, front_ccw, nv, fb_height, flat)
            {
                if !is_culled(st.cull, s.front_facing) {
                    sink.set_up(&s);
                }
            }
        }
    });
}

/// Rows (GL, inclusive) that a triangle needing clipping may cover, when every vertex has
/// w > 0: the clipped polygon lies inside the triangle, whose projection (w > 0 throughout)
/// is the triangle of the projected vertices, so their window y bound it (two rows of margin
/// for the clipped vertices' rounding). None when a w is not positive or a y is huge.
#[inline]
fn clipped_rows(p: [&PreparedVertex; 3]) -> Option<(i32, i32)> {
    if !p
        .iter()
        .all(|v| v.pos.inv_w > 0.0 && v.pos.inv_w.is_finite())
    {
        return None;
    }
    let y = p.map(|v| v.pos.y);
    let (lo, hi) = (y[0].min(y[1]).min(y[2]), y[0].max(y[1]).max(y[2]));
    (lo > -1.0e7 && hi < 1.0e7).then(|| (lo.floor() as i32 - 2, hi.ceil() as i32 + 2))
}

/// The number of threads [`on_band_threads`] runs on for `threads` asked (one when the
/// framebuffer is no taller than a band).
fn band_threads(threads: usize, fb_height: usize) -> usize {
    if threads < 2 || fb_height <= BAND_ROWS {
        1
    } else {
        threads
    }
}

/// How [`on_band_threads`] deals the rows to its threads.
enum Layout {
    /// Bands of [`BAND_ROWS`] rows dealt round-robin.
    Interleaved,
    /// Thread k owns rows `cuts[k - 1]..cuts[k]` (from 0, to the framebuffer's height):
    /// one cut fewer than threads ([`balanced_cuts`]).
    Cuts(Vec<usize>),
}

/// Runs `body` on each of `threads` rasterizing threads ([`band_threads`]) with that
/// thread's [`BandSink`]: each thread owns its rows (`layout`) and draws only there, so that
/// every pixel sees its fragments in primitive order whatever the thread count.
fn on_band_threads(
    fb: &mut Framebuffer,
    st: &RasterState,
    sh: &dyn Shader,
    threads: usize,
    layout: Layout,
    early_depth: bool,
    body: impl Fn(&mut BandSink<'_, '_>, usize) + Sync,
) {
    #[cfg(not(simd_kernel))]
    let _ = early_depth;
    let Some(region) = st.draw_region(fb) else {
        return;
    };
    let ops = FragmentOps::new(st, fb);
    let fb_height = fb.height;
    let threads = band_threads(threads, fb.height);
    let mut groups: Vec<(Own, Vec<Target>)> = Vec::with_capacity(threads);
    let runs_of_rows = threads > 1 && matches!(layout, Layout::Cuts(_));
    match layout {
        _ if threads == 1 => groups.push((Own::All, vec![fb.target()])),
        Layout::Interleaved => {
            groups.extend((0..threads).map(|tid| (Own::Interleaved { tid, threads }, Vec::new())));
            for (i, band) in fb.target().split_rows(BAND_ROWS).into_iter().enumerate() {
                groups[i % threads].1.push(band);
            }
        }
        Layout::Cuts(cuts) => {
            debug_assert_eq!(cuts.len() + 1, threads);
            for band in fb.target().split_at_rows(cuts) {
                let rows = (band.row0 as i32, (band.row0 + band.rows) as i32 - 1);
                groups.push((Own::Rows(rows.0, rows.1), vec![band]));
            }
        }
    }
    #[cfg(simd_kernel)]
    let small = groups[0]
        .1
        .first()
        .and_then(|t| crate::small::SmallPath::new(st, &ops, sh, t, fb_height, region));
    #[cfg(not(simd_kernel))]
    let _ = fb_height;
    // Runs of rows hand rows over to the threads done first.
    let handoff = runs_of_rows.then(|| Handoff {
        wanted: false.into(),
        slot: std::sync::Mutex::new(None),
        running: groups.len().into(),
        aborted: false.into(),
    });
    let run = |group| {
        let (own, bands): (Own, Vec<_>) = group;
        let mut work = Some((0, own, bands));
        while let Some((start, own, bands)) = work.take() {
            #[cfg(simd_kernel)]
            let early_depth = match (small.as_ref(), &bands[..]) {
                (Some(s), [band]) if early_depth => crate::small::EarlyDepth::new(s, band),
                _ => None,
            };
            let mut sink = BandSink {
                bands: BandSet {
                    bands,
                    own,
                    #[cfg(simd_kernel)]
                    early_depth,
                    #[cfg(simd_kernel)]
                    prefetched: (0, -1, 0, -1),
                },
                region,
                ops: &ops,
                sh,
                #[cfg(simd_kernel)]
                small: small.as_ref(),
                handoff: handoff.as_ref(),
            };
            let unwind = RunUnwind(handoff.as_ref());
            body(&mut sink, start);
            drop(unwind);
            work = handoff
                .as_ref()
                .and_then(|h| h.done_and_wait())
                .map(|(start, own, band)| (start, own, vec![band]));
        }
    };
    if threads == 1 {
        let g = groups.pop().expect("one group");
        return run(g);
    }
    run_groups(groups, &run);
}

/// Rows of a [`balanced_cuts`] bucket.
const CUT_ROWS: usize = 4;
/// Triangles [`balanced_cuts`] samples at most.
const CUT_SAMPLES: usize = 1024;
/// A triangle's cost in [`balanced_cuts`], in pixels, besides its pixels (set-up and walk).
const TRIANGLE_PIXELS: u64 = 64;

/// Where to cut a framebuffer `height` rows high (draw region rows `region`, GL rows
/// inclusive) so that each of `threads` threads gets about the same work of drawing the
/// triangles `pieces` of the vertices `prepared`: a sample of the triangles, each costing
/// [`TRIANGLE_PIXELS`] plus its bounding box's pixels spread evenly over its rows; triangles
/// without snapped positions (clipped or not drawable) are left out. `threads - 1` cuts,
/// increasing, each inside 1..height.
fn balanced_cuts(
    prepared: &[PreparedVertex],
    pieces: &Pieces<'_>,
    range: std::ops::Range<usize>,
    height: usize,
    region: (i32, i32),
    threads: usize,
) -> Vec<usize> {
    let buckets = height.div_ceil(CUT_ROWS);
    // Per bucket, the change of the cost per bucket from the one before (×256 for the shares).
    let mut diff = vec![0i64; buckets + 1];
    let step = range.len().div_ceil(CUT_SAMPLES).max(1);
    for i in range.step_by(step) {
        let (idx, _) = pieces.get(i);
        let [Some(a), Some(b), Some(c)] = idx.map(|k| prepared.get(k as usize)?.fixed32()) else {
            continue;
        };
        let f = [a, b, c];
        let (x0, x1) = (
            f[0][0].min(f[1][0]).min(f[2][0]),
            f[0][0].max(f[1][0]).max(f[2][0]),
        );
        let (y0, y1) = (
            f[0][1].min(f[1][1]).min(f[2][1]),
            f[0][1].max(f[1][1]).max(f[2][1]),
        );
        let (r0, r1) = (
            (y0 >> FIXED_ORDER).max(region.0),
            (y1 >> FIXED_ORDER).min(region.1),
        );
        if r0 > r1 {
            continue;
        }
        let (b0, b1) = (r0 as usize / CUT_ROWS, r1 as usize / CUT_ROWS);
        let cols = ((x1 as i64 - x0 as i64) >> FIXED_ORDER) as u64 + 1;
        let cost = TRIANGLE_PIXELS + cols * (r1 - r0 + 1) as u64 / 2;
        let share = (cost * 256 / (b1 - b0 + 1) as u64) as i64;
        diff[b0] += share;
        diff[b1 + 1] -= share;
    }
    let mut cost = Vec::with_capacity(buckets);
    let mut c = 0i64;
    for d in &diff[..buckets] {
        c += d;
        cost.push(c.max(0) as u64);
    }
    let total: u64 = cost.iter().sum();
    let mut cuts = Vec::with_capacity(threads - 1);
    let (mut sum, mut b) = (0u64, 0usize);
    for k in 1..threads {
        let goal = total * k as u64 / threads as u64;
        while b < buckets && sum + cost[b] / 2 < goal {
            sum += cost[b];
            b += 1;
        }
        // At least one row per thread.
        let lo = cuts.last().map_or(1, |&c: &usize| c + 1);
        let hi = height - (threads - k);
        cuts.push((b * CUT_ROWS).clamp(lo, hi));
    }
    cuts
}

/// Whether a triangle of the given facing is culled (glCullFace).
#[inline]
pub fn is_culled(cull: Option<CullFace>, front_facing: bool) -> bool {
    match cull {
        None => false,
        Some(CullFace::FrontAndBack) => true,
        Some(CullFace::Front) => front_facing,
        Some(CullFace::Back) => !front_facing,
    }
}

/// Clips a triangle and sets up the resulting fan, culled triangles removed
/// (the per-triangle half of [`draw_triangle`], for binning callers).
pub fn setup_triangles(
    st: &RasterState,
    fb_height: usize,
    v: [&Vertex; 3],
    out: &mut Vec<TriangleSetup>,
) {
    for_each_setup(st, fb_height, v, |s| out.push(s));
}

/// A vertex prepared once for all the triangles that share it: its window position and,
/// when it is inside the view volume, its snapped position ([`fixed_position`]), packed in
/// 28 bytes (the rasterizing threads read three per triangle; `repr(C)` for the vector
/// kernel's gathers, `simd::reject8`).
#[derive(Clone, Copy, Debug)]
#[repr(C)]
pub struct PreparedVertex {
    pub pos: WindowPos,
    /// The snapped position (|value| < 2^30 + rows · 256), or [`OUTSIDE`] / [`UNSNAPPED`]
    /// in the first component.
    fixed: [i32; 2],
}

/// `PreparedVertex::fixed[0]` of a vertex outside the view volume.
const OUTSIDE: i32 = i32::MIN;
/// `PreparedVertex::fixed[0]` of a vertex inside the view volume without a snapped position
/// (a coordinate not finite or out of range: triangles using it are not drawn).
pub(crate) const UNSNAPPED: i32 = i32::MIN + 1;
/// [`PreparedVertex`]'s size and the offset of its snapped position, in i32 words.
pub(crate) const PREPARED_WORDS: usize = std::mem::size_of::<PreparedVertex>() / 4;
pub(crate) const PREPARED_FIXED_WORD: usize = std::mem::offset_of!(PreparedVertex, fixed) / 4;
const _: () = assert!(std::mem::size_of::<PreparedVertex>().is_multiple_of(4));

impl PreparedVertex {
    /// Prepares `pos` (the window position of a vertex inside the view volume when
    /// `inside`) on a framebuffer `fb_height` rows high.
    #[inline]
    pub fn new(inside: bool, pos: WindowPos, fb_height: usize) -> PreparedVertex {
        let fixed = if !inside {
            [OUTSIDE, 0]
        } else {
            fixed_position(&pos, fb_height)
                .and_then(|[x, y]| Some([i32::try_from(x).ok()?, i32::try_from(y).ok()?]))
                .unwrap_or([UNSNAPPED, 0])
        };
        PreparedVertex { pos, fixed }
    }

    /// Whether the vertex lies inside the view volume (no clip plane cuts it).
    #[inline(always)]
    pub fn inside(&self) -> bool {
        self.fixed[0] != OUTSIDE
    }

    /// The snapped position of a vertex inside the view volume (None: not drawable, or
    /// outside).
    #[inline(always)]
    pub fn fixed(&self) -> Option<[i64; 2]> {
        self.fixed32().map(|[x, y]| [x as i64, y as i64])
    }

    /// [`PreparedVertex::fixed`] as stored.
    #[inline(always)]
    pub(crate) fn fixed32(&self) -> Option<[i32; 2]> {
        (self.fixed[0] > UNSNAPPED).then_some(self.fixed)
    }
}

/// [`prepare_vertices`]' step for one vertex, for a raster state and framebuffer height
/// (for callers that prepare each vertex as they produce it).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Preparer {
    xform: ([f32; 4], [f32; 4]),
    fb_height: usize,
}

impl Preparer {
    pub fn new(st: &RasterState, fb_height: usize) -> Preparer {
        Preparer {
            xform: st.viewport_xform(fb_height),
            fb_height,
        }
    }

    /// The prepared form of `v`.
    #[inline]
    pub fn prepare(&self, v: &Vertex) -> PreparedVertex {
        PreparedVertex::new(
            clip_mask(&v.clip) == 0,
            window_position(v, &self.xform, true),
            self.fb_height,
        )
    }
}

/// Prepares `verts` for [`each_setup_prepared`] (appends to `out`).
pub fn prepare_vertices(
    st: &RasterState,
    fb_height: usize,
    verts: &[Vertex],
    out: &mut Vec<PreparedVertex>,
) {
    let p = Preparer::new(st, fb_height);
    let prepare = |v: &Vertex| p.prepare(v);
    if verts.len() < PREPARE_PARALLEL_MIN || raster_threads() < 2 {
        out.extend(verts.iter().map(prepare));
    } else {
        use rayon::prelude::*;
        pool().install(|| out.par_extend(verts.par_iter().with_min_len(4096).map(prepare)));
    }
}

/// Batches of at least this many vertices are prepared on the worker threads.
const PREPARE_PARALLEL_MIN: usize = 16 * 1024;

/// [`setup_triangles`] with the vertices' prepared data, handing each set-up to `f`: a
/// triangle inside the view volume is set up from the prepared window positions and the
/// varyings `var` (for flat shading the provoking vertex's, three times); others go through
/// the clipper with `v` (whose varyings the caller has already made flat). Same set-ups as
/// [`setup_triangles`]; unclipped triangles are offered to [`TriangleSink::unclipped`] first.
pub fn each_setup_prepared(
    st: &RasterState,
    fb_height: usize,
    v: [&Vertex; 3],
    p: [&PreparedVertex; 3],
    var: [&[f32; MAX_VARYINGS]; 3],
    sink: &mut dyn TriangleSink,
) {
    if st.cull == Some(CullFace::FrontAndBack) {
        return;
    }
    if p.iter().all(|p| p.inside()) {
        let nv = st.num_varyings.min(MAX_VARYINGS);
        let (Some(f0), Some(f1), Some(f2)) = (p[0].fixed(), p[1].fixed(), p[2].fixed()) else {
            return;
        };
        if sink.unclipped([f0, f1, f2], [&p[0].pos, &p[1].pos, &p[2].pos], var) {
            return;
        }
        let pos = [p[0].pos, p[1].pos, p[2].pos];
        let (fr, flat) = (st.front_ccw, st.flat_shading);
        if let Some(s) = TriangleSetup::from_fixed([f0, f1, f2], pos, var, fr, nv, fb_height, flat)
        {
            if !is_culled(st.cull, s.front_facing) {
                sink.set_up(&s);
            }
        }
        return;
    }
    for_each_setup(st, fb_height, v, |s| sink.set_up(&s));
}

/// Calls `f` with the set-up of each visible triangle of the clipped fan.
fn for_each_setup(
    st: &RasterState,
    fb_height: usize,
    v: [&Vertex; 3],
    mut f: impl FnMut(TriangleSetup),
) {
    if st.cull == Some(CullFace::FrontAndBack) {
        return;
    }
    let nv = st.num_varyings.min(MAX_VARYINGS);
    let emit = |w: [WindowVertex; 3], f: &mut dyn FnMut(TriangleSetup)| {
        let s = TriangleSetup::new(
            [&w[0], &w[1], &w[2]],
            st.front_ccw,
            nv,
            fb_height,
            st.flat_shading,
        );
        if let Some(s) = s {
            if !is_culled(st.cull, s.front_facing) {
                f(s);
            }
        }
    };
    if v.iter().all(|v| clip_mask(&v.clip) == 0) {
        // Inside the view volume: the clipper passes the triangle on unchanged.
        let xform = st.viewport_xform(fb_height);
        let pos = v.map(|v| window_position(v, &xform, true));
        let var = v.map(|v| &v.var);
        let setup =
            TriangleSetup::from_parts(pos, var, st.front_ccw, nv, fb_height, st.flat_shading);
        if let Some(s) = setup {
            if !is_culled(st.cull, s.front_facing) {
                f(s);
            }
        }
        return;
    }
    let Some(poly) = clip_triangle(v, nv) else {
        return;
    };
    let win = |i: usize| {
        if poly.generated[i] {
            st.to_window_clipped(&poly.verts[i], fb_height)
        } else {
            st.to_window(&poly.verts[i], fb_height)
        }
    };
    for [a, b, c] in poly.fan_indices() {
        emit([win(a), win(b), win(c)], &mut f);
    }
}

/// Clips, culls and rasterizes one triangle given in clip coordinates.
pub fn draw_triangle(fb: &mut Framebuffer, st: &RasterState, sh: &dyn Shader, v: [&Vertex; 3]) {
    draw_triangle_edges(fb, st, sh, v, [true; 3]);
}

/// [`draw_triangle`] with edge flags for glPolygonMode GL_LINE/GL_POINT: `edges[i]` says
/// whether the edge from v[i] to v[(i+1) % 3] is a boundary edge to draw (the caller folds
/// glEdgeFlag and the internal edges of quads and polygons into it). Filled polygons ignore
/// it.
///
/// Unfilled polygons follow gallium draw's pipeline (draw_pipe_clip.c → cull → unfilled):
/// each triangle handed on by the clipper is culled and given its facing by the f32
/// determinant of its y-down window coordinates, and then, in
/// draw_pipe_unfilled.c's order, draws its flagged edges as lines (v2→v0, v0→v1, v1→v2
/// for an unclipped triangle) or its flagged vertices as points (v0, v1, v2), through the
/// llvmpipe line and point rules without further clipping.
pub fn draw_triangle_edges(
    fb: &mut Framebuffer,
    st: &RasterState,
    sh: &dyn Shader,
    v: [&Vertex; 3],
    edges: [bool; 3],
) {
    let Some(region) = st.draw_region(fb) else {
        return;
    };
    let height = fb.height;
    if st.polygon_mode == [PolygonMode::Fill; 2] {
        let ops = FragmentOps::new(st, fb);
        let mut target = fb.target();
        for_each_setup(st, height, v, |t| {
            rasterize_triangle(&mut target, &ops, &t, sh, region)
        });
        return;
    }
    if st.cull == Some(CullFace::FrontAndBack) {
        return;
    }
    let nv = st.num_varyings.min(MAX_VARYINGS);
    let Some(poly) = clip_triangle_edges(v, nv, edges) else {
        return;
    };
    let n = poly.len;
    let mut w = [st.to_window(&poly.verts[0], height); MAX_CLIPPED_VERTICES];
    for (i, wi) in w.iter_mut().enumerate().take(n) {
        *wi = if poly.generated[i] {
            st.to_window_clipped(&poly.verts[i], height)
        } else {
            st.to_window(&poly.verts[i], height)
        };
    }
    let ops = FragmentOps::new(st, fb);
    let (mut last_tri_was_null, mut tri_was_not_null) = (false, false);
    for (t, [a, b, c]) in poly.fan_indices().enumerate() {
        let tri = [&w[a], &w[b], &w[c]];
        // Edge flags per header edge: FLAG_0 = v0→v1, FLAG_1 = v1→v2, FLAG_2 = v2→v0.
        let flags = if !poly.clipped {
            [poly.edge[0], poly.edge[1], poly.edge[2]]
        } else {
            // draw_pipe_clip.c emit_poly, last-vertex convention: header (inlist[i-1],
            // inlist[i], inlist[0]); FLAG_0 is the polygon edge i-1 → i, FLAG_1 the closing
            // edge n-1 → 0 on the last triangle, FLAG_2 the edge 0 → 1 on the first. Null
            // triangles after a non-null one, or after another null one, are skipped.
            let tri_null = is_tri_null(tri);
            if (tri_was_not_null || last_tri_was_null) && tri_null {
                last_tri_was_null = tri_null;
                continue;
            }
            last_tri_was_null = tri_null;
            tri_was_not_null |= !tri_null;
            let i = t + 2;
            [
                poly.edge[i - 1],
                i == n - 1 && poly.edge[i],
                t == 0 && poly.edge[0],
            ]
        };
        let vflag = [
            poly.vertex_edge[a],
            poly.vertex_edge[b],
            poly.vertex_edge[c],
        ];
        // draw's cull stage (after the clipper): the determinant of this triangle's y-down
        // window positions; det < 0 is counter-clockwise in GL window coordinates, det = 0
        // counts as clockwise and is not culled (Mesa draws such slivers in GL_LINE mode).
        let det = window_det(tri);
        if !det.is_finite() {
            continue;
        }
        let front = (det < 0.0) == st.front_ccw;
        if det != 0.0 && is_culled(st.cull, front) {
            continue;
        }
        let mode = st.polygon_mode[if front { 0 } else { 1 }];
        match mode {
            PolygonMode::Fill => {
                let s = TriangleSetup::new(tri, st.front_ccw, nv, height, st.flat_shading);
                if let Some(s) = s {
                    if !is_culled(st.cull, s.front_facing) {
                        rasterize_triangle(&mut fb.target(), &ops, &s, sh, region);
                    }
                }
            }
            // draw_pipe_unfilled.c: lines v2→v0, v0→v1, v1→v2; points v0, v1, v2; each when
            // its header flag and the starting vertex's edge flag are set (a vertex where the
            // polygon leaves the view volume has its flag cleared, hiding the edge along the
            // frustum plane).
            PolygonMode::Line => {
                for e in [2usize, 0, 1] {
                    if flags[e] && vflag[e] {
                        rasterize_line(fb, st, sh, tri[e], tri[(e + 1) % 3], front, region);
                    }
                }
            }
            PolygonMode::Point => {
                for k in 0..3 {
                    if flags[k] && vflag[k] {
                        rasterize_point(fb, st, sh, tri[k], front, region);
                    }
                }
            }
        }
    }
}

/// draw_pipe_cull.c's determinant of y-down window positions (< 0: counter-clockwise in GL
/// window coordinates).
fn window_det(t: [&WindowVertex; 3]) -> f32 {
    let ex = t[0].x - t[2].x;
    let ey = t[0].y_down - t[2].y_down;
    let fx = t[1].x - t[2].x;
    let fy = t[1].y_down - t[2].y_down;
    ex * fy - ey * fx
}

/// draw_pipe_clip.c `is_tri_null`: the 3-D cross product of the window-space edges is zero.
fn is_tri_null(t: [&WindowVertex; 3]) -> bool {
    let (x1, y1, z1) = (t[1].x - t[0].x, t[1].y_down - t[0].y_down, t[1].z - t[0].z);
    let (x2, y2, z2) = (t[2].x - t[0].x, t[2].y_down - t[0].y_down, t[2].z - t[0].z);
    let vx = y1 * z2 - z1 * y2;
    let vy = x1 * z2 - z1 * x2;
    let vz = x1 * y2 - y1 * x2;
    vx * vx + vy * vy + vz * vz == 0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    /// xorshift32: the tests' reproducible random numbers.
    fn xorshift(mut seed: u32) -> impl FnMut() -> u32 {
        move || {
            seed ^= seed << 13;
            seed ^= seed >> 17;
            seed ^= seed << 5;
            seed
        }
    }

    /// Uniform in [0, 1) in steps of 10⁻⁵.
    fn unit_random(seed: u32) -> impl FnMut() -> f32 {
        let mut next = xorshift(seed);
        move || (next() % 100_000) as f32 / 100_000.0
    }

    /// A clip-space vertex: w in [0.5, 2.5), x and y in ±xy·w, z in ±z·w, and seven
    /// varyings `var(r)` of uniform r (drawn in the order w, varyings, x, y, z).
    fn random_vertex(
        rnd: &mut impl FnMut() -> f32,
        var: impl Fn(f32) -> f32,
        xy: f32,
        z: f32,
    ) -> Vertex {
        let w = 0.5 + 2.0 * rnd();
        let mut v = [0.0; MAX_VARYINGS];
        for a in v.iter_mut().take(7) {
            *a = var(rnd());
        }
        let mut coord = |h: f32| (rnd() * (2.0 * h) - h) * w;
        let (x, y, z) = (coord(xy), coord(xy), coord(z));
        Vertex {
            clip: [x, y, z, w],
            var: v,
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
            let mut got = Vec::new();
            c.for_each_span(rect, |y, lo, hi| got.push((y, lo, hi)));
            assert_eq!(
                got,
                spans_by_division(&c, rect),
                "case {case}: {xs:?} {ys:?} {rect:?}"
            );
        }
    }

    fn wv(x: f32, y: f32, iw: f32, c: f32) -> WindowVertex {
        let mut var = [0.0; MAX_VARYINGS];
        var[0] = c;
        WindowVertex {
            x,
            y,
            y_down: 64.0 - y,
            z: 0.5,
            inv_w: iw,
            var,
        }
    }

    /// The double-precision model of probes/ref_raster.c (perspective-correct barycentrics
    /// from the unsnapped window positions at the pixel centre); within 1 LSB of llvmpipe.
    fn model_f64(w: [&WindowVertex; 3], x: i32, y: i32) -> f32 {
        let (wx, wy) = (w.map(|v| v.x as f64), w.map(|v| v.y as f64));
        let (dx10, dy10) = (wx[1] - wx[0], wy[1] - wy[0]);
        let (dx20, dy20) = (wx[2] - wx[0], wy[2] - wy[0]);
        let inv_den = 1.0 / (dx10 * dy20 - dx20 * dy10);
        let px = x as f64 + 0.5 - wx[0];
        let py = y as f64 + 0.5 - wy[0];
        let l1 = (px * dy20 - dx20 * py) * inv_den;
        let l2 = (dx10 * py - px * dy10) * inv_den;
        let l = [1.0 - l1 - l2, l1, l2];
        let q: [f64; 3] = std::array::from_fn(|k| l[k] * w[k].inv_w as f64);
        let r = 1.0 / (q[0] + q[1] + q[2]);
        ((0..3).map(|k| q[k] * r * w[k].var[0] as f64).sum::<f64>()) as f32
    }

    #[test]
    fn f32_planes_agree_with_the_f64_model() {
        let a = wv(3.25, 4.5, 1.0, 0.0);
        let b = wv(60.5, 10.0, 0.4, 1.0);
        let c = wv(20.0, 61.75, 1.7, 0.3);
        let s = TriangleSetup::new([&a, &b, &c], true, 1, 64, false).unwrap();
        let mut p = [0.0; MAX_VARYINGS];
        let mut q = [0.0f32; 1];
        let mut n = 0;
        s.coverage.for_each_pixel((0, 0, 64, 64), |x, y| {
            s.varyings_at(x, y, &mut p);
            q[0] = model_f64([&a, &b, &c], x, y);
            assert!(
                (p[0] - q[0]).abs() < 1e-5,
                "({x},{y}): {} vs {}",
                p[0],
                q[0]
            );
            n += 1;
        });
        assert!(n > 1000);
    }

    #[test]
    fn fma_f32_is_correctly_rounded() {
        // Against the hardware/libm fused multiply-add on a deterministic pseudo-random set,
        // plus products that land on rounding midpoints.
        let mut x = 0x1234_5678u32;
        let mut next = || {
            x ^= x << 13;
            x ^= x >> 17;
            x ^= x << 5;
            f32::from_bits((x & 0x807f_ffff) | ((x % 40 + 107) << 23))
        };
        for _ in 0..200_000 {
            let (a, b, c) = (next(), next(), next());
            assert_eq!(
                fma_f32(a, b, c).to_bits(),
                a.mul_add(b, c).to_bits(),
                "{a} {b} {c}"
            );
        }
        let e = f32::EPSILON;
        for (a, b, c) in [
            (1.0 + e, 1.0 - e, -1.0),
            (1.0 + e, 1.0 + e, 0.5 * e),
            (3.0, 1.0 + e, -3.0),
        ] {
            assert_eq!(fma_f32(a, b, c).to_bits(), a.mul_add(b, c).to_bits());
        }
    }

    /// A colour sum of varyings 0..4 and 4..7, with or without announcing it.
    struct Sum(bool);
    impl Shader for Sum {
        fn shade(&self, _: bool, v: &[f32]) -> [f32; 4] {
            [v[0] + v[4], v[1] + v[5], v[2] + v[6], v[3]]
        }
        fn color_sum(&self, _: bool) -> Option<ColorSum> {
            self.0.then_some(ColorSum {
                primary: 0,
                secondary: Some(4),
            })
        }
    }

    #[test]
    fn color_sum_path_matches_the_generic_shader_path() {
        use crate::CompareFunc::{Greater, Lequal, Less};
        let mut rnd = unit_random(0x9e37_79b9u32);
        // (fb width, height, depth bits, depth test, function, depth writes): the vector
        // span path's depth modes (none, GL_LESS and GL_LEQUAL with writes, any other), and
        // a framebuffer tall enough for spans of more than one chunk of SPAN_CHUNK rows.
        let cases = [
            (64, 48, 24, true, Lequal, true),
            (160, 150, 24, true, Less, true),
            (160, 150, 24, true, Lequal, true),
            (160, 150, 24, true, Less, false),
            (160, 150, 24, true, Greater, true),
            (160, 150, 0, false, Less, true),
        ];
        for (w, h, bits, test, func, write) in cases {
            for flat in [false, true] {
                let mut st = RasterState {
                    viewport: crate::Rect {
                        x: 0,
                        y: 0,
                        width: w,
                        height: h,
                    },
                    depth_test: test,
                    num_varyings: 7,
                    flat_shading: flat,
                    ..RasterState::default()
                };
                st.depth_func = func;
                st.depth_mask = write;
                let mut fbs = [true, false].map(|_| {
                    Framebuffer::new(w as usize, h as usize, crate::ColorFormat::Rgba8, bits, 0)
                });
                for fb in &mut fbs {
                    fb.clear(
                        &crate::framebuffer::ClearRequest {
                            depth: Some(if func == Greater { 0.0 } else { 1.0 }),
                            ..Default::default()
                        },
                        None,
                        [true; 4],
                    );
                }
                let mut tall = 0;
                for _ in 0..200 {
                    let v: [Vertex; 3] =
                        std::array::from_fn(|_| random_vertex(&mut rnd, |r| r * 0.7, 1.2, 1.0));
                    let ys = v.map(|v| (v.clip[1] / v.clip[3]).clamp(-1.0, 1.0));
                    let rows = (ys[0].max(ys[1]).max(ys[2]) - ys[0].min(ys[1]).min(ys[2]))
                        * h as f32
                        / 2.0;
                    tall += (rows > 70.0) as usize;
                    // The same triangle again in other colours: its depths tie with the
                    // first's (GL_LESS keeps the first, GL_LEQUAL the second).
                    let again = v.map(|mut v| {
                        v.var.iter_mut().for_each(|a| *a = 0.9 - *a);
                        v
                    });
                    for (fb, announce) in fbs.iter_mut().zip([true, false]) {
                        draw_triangle(fb, &st, &Sum(announce), [&v[0], &v[1], &v[2]]);
                        draw_triangle(fb, &st, &Sum(announce), [&again[0], &again[1], &again[2]]);
                    }
                }
                let what = format!("{w}×{h}, depth {bits} {test} {func:?} {write}, flat {flat}");
                assert_eq!(fbs[0].color, fbs[1].color, "{what}");
                assert_eq!(fbs[0].depth, fbs[1].depth, "{what}");
                let lit = fbs[0].read_rgba8(crate::Rect {
                    x: 0,
                    y: 0,
                    width: w,
                    height: h,
                });
                assert!(lit.iter().filter(|p| p[3] > 0).count() > 1000, "{what}");
                assert!(h < 100 || tall > 20, "{what}: {tall} tall triangles");
            }
        }
    }

    #[test]
    fn threaded_batches_match_one_thread() {
        let mut rnd = unit_random(0x2545_f491u32);
        let st = RasterState {
            viewport: crate::Rect {
                x: 0,
                y: 0,
                width: 200,
                height: 150,
            },
            depth_test: true,
            num_varyings: 7,
            ..RasterState::default()
        };
        let mut tris = Vec::new();
        for _ in 0..300 {
            let v: [Vertex; 3] =
                std::array::from_fn(|_| random_vertex(&mut rnd, |r| r * 0.7, 1.2, 1.0));
            setup_triangles(&st, 150, [&v[0], &v[1], &v[2]], &mut tris);
        }
        let render = |threads: usize| {
            let mut fb = Framebuffer::new(200, 150, crate::ColorFormat::Rgba8, 24, 0);
            fb.clear(
                &crate::framebuffer::ClearRequest {
                    depth: Some(1.0),
                    ..Default::default()
                },
                None,
                [true; 4],
            );
            rasterize_triangles_on(&mut fb, &st, &Sum(true), &tris, threads);
            fb
        };
        let one = render(1);
        // One thread draws triangle by triangle as draw_triangle does.
        let mut fb = Framebuffer::new(200, 150, crate::ColorFormat::Rgba8, 24, 0);
        fb.clear(
            &crate::framebuffer::ClearRequest {
                depth: Some(1.0),
                ..Default::default()
            },
            None,
            [true; 4],
        );
        let ops = FragmentOps::new(&st, &fb);
        for t in &tris {
            rasterize_triangle(&mut fb.target(), &ops, t, &Sum(true), (0, 0, 200, 150));
        }
        assert_eq!(one.color, fb.color);
        for n in [2, 3] {
            let many = render(n);
            assert_eq!(one.color, many.color, "{n} threads");
            assert_eq!(one.depth, many.depth, "{n} threads");
        }
        // Set-up done by the rasterizing threads: the same image for any thread count, with
        // the rows of some triangles known (a margin of a row) and of others not.
        for n in [1, 2, 3] {
            let mut fused = Framebuffer::new(200, 150, crate::ColorFormat::Rgba8, 24, 0);
            fused.clear(
                &crate::framebuffer::ClearRequest {
                    depth: Some(1.0),
                    ..Default::default()
                },
                None,
                [true; 4],
            );
            let rows = |i: usize| {
                let b = tris[i].coverage.bbox;
                i.is_multiple_of(2).then_some((b.1 - 1, b.3 + 1))
            };
            let set_up = |i: usize, f: &mut dyn TriangleSink| f.set_up(&tris[i]);
            set_up_and_rasterize_on(&mut fused, &st, &Sum(true), tris.len(), rows, set_up, n);
            assert_eq!(one.color, fused.color, "fused, {n} threads");
            assert_eq!(one.depth, fused.depth, "fused, {n} threads");
        }
    }

    /// A colour-sum shader without a secondary colour whose primary colour depends on the
    /// facing (as two-sided lighting's does): varyings 0–3 front, 3–6 back.
    struct Primary;
    impl Shader for Primary {
        fn shade(&self, front: bool, v: &[f32]) -> [f32; 4] {
            let p = if front { 0 } else { 3 };
            [v[p], v[p + 1], v[p + 2], v[p + 3]]
        }
        fn color_sum(&self, front: bool) -> Option<ColorSum> {
            Some(ColorSum {
                primary: if front { 0 } else { 3 },
                secondary: None,
            })
        }
    }

    #[test]
    fn balanced_cuts_split_the_work_into_runs_of_rows() {
        // 64 GL rows; equal small triangles, 36 a row in rows 0..16 and 4 a row above.
        let (w, h) = (40usize, 64usize);
        let st = RasterState {
            viewport: crate::Rect {
                x: 0,
                y: 0,
                width: w as i32,
                height: h as i32,
            },
            ..RasterState::default()
        };
        let tri = |row: f32, col: f32| {
            let at = |dx: f32, dy: f32| Vertex {
                clip: [
                    (col + dx) / w as f32 * 2.0 - 1.0,
                    (row + dy) / h as f32 * 2.0 - 1.0,
                    0.0,
                    1.0,
                ],
                var: [0.0; MAX_VARYINGS],
            };
            [at(0.2, 0.2), at(1.8, 0.3), at(0.5, 1.7)]
        };
        let mut verts = Vec::new();
        for r in 0..16 {
            for c in 0..36 {
                verts.extend(tri(r as f32, c as f32));
            }
        }
        for r in 16..64 {
            for c in 0..4 {
                verts.extend(tri(r as f32, (9 * c) as f32));
            }
        }
        let mut prepared = Vec::new();
        prepare_vertices(&st, h, &verts, &mut prepared);
        let pieces = consecutive_pieces(verts.len() / 3);
        // The triangles below a cut.
        let rows_below = |r: usize| -> usize {
            if r <= 16 {
                36 * r
            } else {
                36 * 16 + 4 * (r - 16)
            }
        };
        let total = rows_below(64);
        for threads in [2usize, 3, 5] {
            let cuts = balanced_cuts(
                &prepared,
                &Pieces::Indexed(&pieces),
                0..pieces.len(),
                h,
                (0, 63),
                threads,
            );
            assert_eq!(cuts.len(), threads - 1);
            assert!(cuts.windows(2).all(|c| c[0] < c[1]), "{cuts:?}");
            assert!(cuts.iter().all(|&c| (1..h).contains(&c)), "{cuts:?}");
            // Each run within a bucket of rows (4 rows of 36 triangles) of its share.
            for (k, &c) in cuts.iter().enumerate() {
                let goal = total * (k + 1) / threads;
                let got = rows_below(c);
                assert!(
                    got.abs_diff(goal) <= 4 * 36,
                    "{threads} threads: cuts {cuts:?}"
                );
            }
        }
        // The framebuffer is cut the same way when nothing is drawable.
        let none = balanced_cuts(&[], &Pieces::Indexed(&[]), 0..0, h, (0, 63), 4);
        assert!(
            none.windows(2).all(|c| c[0] < c[1]) && none.len() == 3,
            "{none:?}"
        );
    }

    /// A framebuffer of RGBA8 and 24 depth bits, depth cleared to `depth`.
    fn cleared(fw: usize, fh: usize, depth: f64) -> Framebuffer {
        let mut fb = Framebuffer::new(fw, fh, crate::ColorFormat::Rgba8, 24, 0);
        fb.clear(
            &crate::framebuffer::ClearRequest {
                depth: Some(depth),
                ..Default::default()
            },
            None,
            [true; 4],
        );
        fb
    }

    /// The state of a `fw` × `fh` viewport testing depth with `func`, `nv` varyings.
    fn depth_tested(fw: usize, fh: usize, func: CompareFunc, nv: usize) -> RasterState {
        RasterState {
            viewport: crate::Rect {
                x: 0,
                y: 0,
                width: fw as i32,
                height: fh as i32,
            },
            depth_test: true,
            depth_func: func,
            num_varyings: nv,
            ..RasterState::default()
        }
    }

    /// `verts` (consecutive triples) drawn one by one the general way (`draw_triangle`) on
    /// a `fw` × `fh` framebuffer cleared to depth 1.
    fn drawn_in_order(st: &RasterState, fw: usize, fh: usize, verts: &[Vertex]) -> Framebuffer {
        let mut fb = cleared(fw, fh, 1.0);
        for v in verts.chunks(3) {
            draw_triangle(&mut fb, st, &Primary, [&v[0], &v[1], &v[2]]);
        }
        fb
    }

    /// Triangle i of `n` as vertices 3i, 3i + 1, 3i + 2, provoking vertex 3i.
    fn consecutive_pieces(n: usize) -> Vec<IndexedTriangle> {
        (0..n as u32)
            .map(|i| ([3 * i, 3 * i + 1, 3 * i + 2], 3 * i))
            .collect()
    }

    /// Sets up triangle i of `verts` (consecutive triples, prepared as `prepared`).
    fn set_up_consecutive<'a>(
        st: &'a RasterState,
        fh: usize,
        verts: &'a [Vertex],
        prepared: &'a [PreparedVertex],
    ) -> impl Fn(usize, &mut dyn TriangleSink) + Sync + Copy + 'a {
        move |i, sink| {
            let v = [&verts[3 * i], &verts[3 * i + 1], &verts[3 * i + 2]];
            let p = [&prepared[3 * i], &prepared[3 * i + 1], &prepared[3 * i + 2]];
            let var = [&v[0].var, &v[1].var, &v[2].var];
            each_setup_prepared(st, fh, v, p, var, sink);
        }
    }

    thread_local! {
        /// A cut draw_pieces_on uses instead of balanced_cuts' (0: none), on this thread.
        pub(super) static FORCED_CUT: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
    }
    /// Rows handed over between rasterizing threads (Handoff), by every test.
    pub(super) static HANDOFFS: std::sync::atomic::AtomicUsize =
        std::sync::atomic::AtomicUsize::new(0);

    #[test]
    fn handed_over_rows_match_the_general_path() {
        // Every triangle in rows 90..250 of a 64 × 256 framebuffer, the first run of rows
        // cut at row 8: its thread is done at once and asks for rows, which the others hand
        // over (several times); the picture is drawing's in order, with 2 and 3 threads.
        let (fw, fh) = (64usize, 256usize);
        let mut rnd = unit_random(0x1b87_3593u32);
        let verts: Vec<Vertex> = (0..6000)
            .flat_map(|_| {
                let (cx, cy) = (rnd() * 1.8 - 0.9, rnd() * 1.2 - 0.3);
                let z = rnd() * 1.6 - 0.8;
                let mut r = || rnd();
                let tri: [Vertex; 3] = std::array::from_fn(|_| {
                    let mut var = [0.0; MAX_VARYINGS];
                    for a in var.iter_mut().take(7) {
                        *a = r();
                    }
                    Vertex {
                        clip: [
                            cx + (r() - 0.5) * 20.0 / fw as f32,
                            cy + (r() - 0.5) * 20.0 / fh as f32,
                            z + (r() - 0.5) * 0.2,
                            1.0,
                        ],
                        var,
                    }
                });
                tri
            })
            .collect();
        let n = verts.len() / 3;
        for func in [CompareFunc::Less, CompareFunc::Always] {
            let st = depth_tested(fw, fh, func, 7);
            let general = drawn_in_order(&st, fw, fh, &verts);
            let mut prepared = Vec::new();
            prepare_vertices(&st, fh, &verts, &mut prepared);
            let pieces = consecutive_pieces(n);
            let set_up = set_up_consecutive(&st, fh, &verts, &prepared);
            for threads in [2, 3] {
                // A thread done with its rows asks for more as soon as it is: the others
                // nearly always have rows left then; tried a few times to be sure of one.
                let mut handed = 0;
                for _ in 0..5 {
                    let before = HANDOFFS.load(std::sync::atomic::Ordering::Relaxed);
                    let mut fb = cleared(fw, fh, 1.0);
                    FORCED_CUT.set(8);
                    draw_pieces_on(
                        &mut fb,
                        &st,
                        &Primary,
                        (&verts, &prepared, Pieces::Indexed(&pieces)),
                        set_up,
                        threads,
                    );
                    FORCED_CUT.set(0);
                    assert_eq!(fb.color, general.color, "{func:?}, {threads} threads");
                    assert_eq!(fb.depth, general.depth, "{func:?}, {threads} threads");
                    handed += HANDOFFS.load(std::sync::atomic::Ordering::Relaxed) - before;
                    if handed > 0 {
                        break;
                    }
                }
                assert!(handed > 0, "no rows handed over, {threads} threads");
            }
        }
    }

    #[test]
    fn a_panic_while_rows_are_handed_over_reaches_the_caller() {
        // As above, with one triangle reaching past the view volume whose clipping panics (as a
        // bug would): the draw ends with the panic on the calling thread instead of hanging in
        // threads waiting for rows; tried from another thread with a time limit.
        let (fw, fh) = (64usize, 256usize);
        let mut rnd = unit_random(0x68e3_1da4u32);
        let mut verts: Vec<Vertex> = (0..3 * 6000)
            .map(|k| {
                let t = k / 3;
                let (cx, cy) = ((t % 61) as f32 / 34.0 - 0.9, (t % 47) as f32 / 40.0 - 0.3);
                let mut var = [0.0; MAX_VARYINGS];
                var[..4].iter_mut().for_each(|a| *a = rnd());
                Vertex {
                    clip: [cx + rnd() * 0.3, cy + rnd() * 0.1, rnd() - 0.5, 1.0],
                    var,
                }
            })
            .collect();
        verts[3 * 3000].clip[0] = 3.0;
        let st = depth_tested(fw, fh, CompareFunc::Less, 4);
        let mut prepared = Vec::new();
        prepare_vertices(&st, fh, &verts, &mut prepared);
        let (tx, rx) = std::sync::mpsc::channel();
        std::thread::spawn(move || {
            let pieces = consecutive_pieces(verts.len() / 3);
            let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                let mut fb = cleared(fw, fh, 1.0);
                FORCED_CUT.set(8);
                draw_pieces_on(
                    &mut fb,
                    &st,
                    &Primary,
                    (&verts, &prepared, Pieces::Indexed(&pieces)),
                    |i, _| panic!("clipping triangle {i}"),
                    2,
                );
            }));
            let _ = tx.send(r.is_err());
        });
        let panicked = rx
            .recv_timeout(std::time::Duration::from_secs(60))
            .expect("the draw hung after a panic");
        assert!(panicked, "the panic did not reach the caller");
    }

    #[test]
    #[cfg(simd_kernel)]
    fn early_depth_rejection_matches_the_general_path() {
        // A layer of small triangles at depth ±0.3 about 0.0, then small triangles anywhere
        // in depth (behind the layer, in front, through it; some with steep depth slopes),
        // then the layer again, drawn from prepared vertices (crate::small's early depth
        // test) and the general way.
        let (fw, fh) = (70usize, 50usize);
        let mut rnd = unit_random(0x2545_f491u32);
        let triangle = |(cz, dz): (f32, f32),
                        (reach, size): (f32, f32),
                        r: &mut dyn FnMut() -> f32|
         -> [Vertex; 3] {
            let (cx, cy) = ((r() * 2.0 - 1.0) * reach, (r() * 2.0 - 1.0) * reach);
            std::array::from_fn(|_| {
                let mut var = [0.0; MAX_VARYINGS];
                for a in var.iter_mut().take(7) {
                    *a = r();
                }
                Vertex {
                    clip: [
                        cx + (r() - 0.5) * size / fw as f32,
                        cy + (r() - 0.5) * size / fh as f32,
                        cz + (r() - 0.5) * dz,
                        1.0,
                    ],
                    var,
                }
            })
        };
        let small =
            |cz: f32, dz: f32, r: &mut dyn FnMut() -> f32| triangle((cz, dz), (1.05, 24.0), r);
        let mut tris: Vec<[Vertex; 3]> = (0..3000).map(|_| small(0.0, 0.6, &mut rnd)).collect();
        for k in 0..3000 {
            let (cz, dz) = match k % 4 {
                0 => (0.5, 0.2),
                1 => (-0.5, 0.2),
                2 => (0.0, 0.4),
                _ => (0.3, 1.6),
            };
            let mut r2 = unit_random(k as u32 + 7);
            tris.push(small(cz, dz, &mut r2));
        }
        // The layer again in other colours: depth ties, which GL_LEQUAL draws (not rejected).
        let again: Vec<[Vertex; 3]> = tris[..3000]
            .iter()
            .map(|t| {
                t.map(|mut v| {
                    v.var.iter_mut().for_each(|a| *a = 1.0 - *a);
                    v
                })
            })
            .collect();
        tris.extend(again);
        // First, in front of all that: a quad over columns 0..35, then triangles 30 pixels
        // wide across its right edge, hidden at their box's centre and in its first 16
        // columns but not in the rest (the early test looks at windows of 16 columns).
        let at = |x: f32, y: f32, z: f32| Vertex {
            clip: [x / fw as f32 * 2.0 - 1.0, y / fh as f32 * 2.0 - 1.0, z, 1.0],
            var: [0.25; MAX_VARYINGS],
        };
        let mut front = vec![
            [
                at(0.0, 0.0, -0.6),
                at(35.0, 0.0, -0.6),
                at(35.0, 50.0, -0.6),
            ],
            [
                at(0.0, 0.0, -0.6),
                at(35.0, 50.0, -0.6),
                at(0.0, 50.0, -0.6),
            ],
        ];
        for k in 0..40 {
            let y = 2.0 + k as f32;
            let mut v = [
                at(15.3, y, -0.45),
                at(45.6, y + 2.2, -0.4),
                at(28.1, y + 6.7, -0.5),
            ];
            v[k % 3].var = [0.9; MAX_VARYINGS];
            front.push(v);
        }
        tris.splice(0..0, front);
        let verts: Vec<Vertex> = tris.iter().flatten().copied().collect();
        let n = tris.len();
        for func in [CompareFunc::Less, CompareFunc::Lequal] {
            let st = depth_tested(fw, fh, func, 7);
            let general = drawn_in_order(&st, fw, fh, &verts);
            let mut prepared = Vec::new();
            prepare_vertices(&st, fh, &verts, &mut prepared);
            let pieces = consecutive_pieces(n);
            let set_up = set_up_consecutive(&st, fh, &verts, &prepared);
            for threads in [1, 2, 3] {
                let hits = crate::small::EARLY_HITS.load(std::sync::atomic::Ordering::Relaxed);
                let mut fb = cleared(fw, fh, 1.0);
                draw_pieces_on(
                    &mut fb,
                    &st,
                    &Primary,
                    (&verts, &prepared, Pieces::Indexed(&pieces)),
                    set_up,
                    threads,
                );
                assert_eq!(fb.color, general.color, "{func:?}, {threads} threads");
                assert_eq!(fb.depth, general.depth, "{func:?}, {threads} threads");
                // (Other tests may count too: at least this many were this test's.)
                let now = crate::small::EARLY_HITS.load(std::sync::atomic::Ordering::Relaxed);
                assert!(now - hits > 500, "{} triangles rejected early", now - hits);
            }
        }
    }

    #[test]
    fn small_path_matches_the_general_path() {
        // Unclipped triangles drawn from prepared vertices (crate::small under the vector
        // kernel) against draw_triangle's set-up + rasterize_triangle, pixel for pixel.
        let mut rnd = unit_random(0x5851_f42du32);
        let sizes = [0.6, 1.5, 3.0, 4.5, 7.5, 9.0, 14.0, 40.0, 22.0, 58.0];
        for (fw, fh) in [(83usize, 61usize), (8, 40), (150, 140)] {
            let tris: Vec<[Vertex; 3]> = (0..700)
                .map(|t| {
                    let px = sizes[t % sizes.len()];
                    let (sx, sy) = match t % 3 {
                        0 => (px, px),
                        1 => (px * 0.5, px * 2.0),
                        _ => (px * 2.0, px * 0.4),
                    };
                    // Centres anywhere, some beyond the edges (clipped or scissored).
                    let (cx, cy) = (rnd() * 2.3 - 1.15, rnd() * 2.3 - 1.15);
                    std::array::from_fn(|_| {
                        let w = 0.5 + 2.0 * rnd();
                        let mut var = [0.0; MAX_VARYINGS];
                        for a in var.iter_mut().take(7) {
                            *a = rnd() * 1.4 - 0.2;
                        }
                        let x = cx + (rnd() - 0.5) * 2.0 * sx / fw as f32;
                        let y = cy + (rnd() - 0.5) * 2.0 * sy / fh as f32;
                        Vertex {
                            clip: [x * w, y * w, (rnd() * 1.8 - 0.9) * w, w],
                            var,
                        }
                    })
                })
                .collect();
            // A vertex on the centre of pixel (px, py), with random varyings and depth.
            let on_centre = |px: i32, py: i32, rnd: &mut dyn FnMut() -> f32| {
                let mut var = [0.0; MAX_VARYINGS];
                for a in var.iter_mut().take(7) {
                    *a = rnd();
                }
                let wx = (px as f32 + 0.5) / fw as f32 * 2.0 - 1.0;
                let wy = (py as f32 + 0.5) / fh as f32 * 2.0 - 1.0;
                Vertex {
                    clip: [wx, wy, rnd() * 1.8 - 0.9, 1.0],
                    var,
                }
            };
            // Grid triangles with vertices on pixel centres (1 and 2 pixels apart, both
            // diagonals), whose edges pass exactly through centres: the tie rule decides.
            let mut tris = tris;
            for (k, (gx, gy)) in (0..8).flat_map(|a| (0..6).map(move |b| (a, b))).enumerate() {
                let step = 1 + (k % 2) as i32;
                let mut corner = |dx: i32, dy: i32| {
                    on_centre(3 + gx * 2 + dx * step, 2 + gy * 2 + dy * step, &mut rnd)
                };
                let (a, b, c, d) = (corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1));
                // Both diagonals, and every other pair of cells clockwise.
                let pair = if k % 4 < 2 {
                    [[a, b, c], [a, c, d]]
                } else {
                    [[a, b, d], [b, c, d]]
                };
                for [p, q, r] in pair {
                    tris.push(if k % 8 < 4 { [p, q, r] } else { [p, r, q] });
                }
            }
            // Larger triangles with vertices on pixel centres (up to 24 pixels apart, any
            // slope), drawn through boxes of strips: their edges reach 0 exactly at centres
            // in the first and last rows a strip covers.
            let offsets: Vec<[i32; 4]> = (0..120)
                .map(|_| std::array::from_fn(|_| (rnd() * 49.0) as i32 - 24))
                .collect();
            for (k, &[a, b, c, d]) in offsets.iter().enumerate() {
                let mut centre = |px: i32, py: i32| on_centre(px, py, &mut rnd);
                let (x0, y0) = ((k * 7) as i32 % fw as i32, (k * 11) as i32 % fh as i32);
                tris.push([
                    centre(x0, y0),
                    centre(x0 + a, y0 + b),
                    centre(x0 + c, y0 + d),
                ]);
            }
            let states = [
                (true, CompareFunc::Less, None, true, None),
                (true, CompareFunc::Lequal, Some(CullFace::Back), false, None),
                (true, CompareFunc::Greater, None, true, Some((3, 2, 60, 30))),
                (true, CompareFunc::Always, Some(CullFace::Front), true, None),
                (false, CompareFunc::Less, None, false, Some((1, 5, 7, 33))),
            ];
            for (depth_test, func, cull, front_ccw, scissor) in states {
                for flat in [false, true] {
                    let st = RasterState {
                        viewport: crate::Rect {
                            x: 0,
                            y: 0,
                            width: fw as i32,
                            height: fh as i32,
                        },
                        depth_test,
                        depth_func: func,
                        cull,
                        front_ccw,
                        scissor: scissor.map(|(x, y, width, height)| crate::Rect {
                            x,
                            y,
                            width,
                            height,
                        }),
                        flat_shading: flat,
                        num_varyings: 7,
                        ..RasterState::default()
                    };
                    // The triangles, then again with other colours (depth ties); flat
                    // shading copies the provoking (last) vertex's varyings, as callers do.
                    let verts: Vec<Vertex> = tris
                        .iter()
                        .chain(&tris)
                        .enumerate()
                        .flat_map(|(i, v)| {
                            let mut v = *v;
                            if i >= tris.len() {
                                for x in v.iter_mut() {
                                    x.var.iter_mut().for_each(|a| *a = 1.0 - *a);
                                }
                            }
                            if flat {
                                let pv = v[2].var;
                                v.iter_mut().for_each(|x| x.var = pv);
                            }
                            v
                        })
                        .collect();
                    let depth = if func == CompareFunc::Greater {
                        0.0
                    } else {
                        1.0
                    };
                    let fresh = || cleared(fw, fh, depth);
                    let mut general = fresh();
                    for v in verts.chunks(3) {
                        draw_triangle(&mut general, &st, &Primary, [&v[0], &v[1], &v[2]]);
                    }
                    let mut prepared = Vec::new();
                    prepare_vertices(&st, fh, &verts, &mut prepared);
                    let small = prepared
                        .chunks(3)
                        .filter(|p| {
                            let ys = p.iter().filter_map(|p| p.fixed().map(|f| f[1]));
                            let (lo, hi) = (ys.clone().min(), ys.max());
                            p.iter().all(|p| p.inside())
                                && matches!((lo, hi), (Some(a), Some(b)) if b - a < 6 * 256)
                        })
                        .count();
                    assert!(small > verts.len() / 3 / 5, "{small} small triangles");
                    // Boxes wider than 16 or taller than 32 pixels (more strips, row chunks).
                    let big = prepared
                        .chunks(3)
                        .filter(|p| {
                            let f: Vec<[i64; 2]> = p.iter().filter_map(|p| p.fixed()).collect();
                            let span = |k: usize| {
                                let v = f.iter().map(|f| f[k]);
                                v.clone().max().unwrap_or(0) - v.min().unwrap_or(0)
                            };
                            p.iter().all(|p| p.inside())
                                && f.len() == 3
                                && (span(0) > 17 * 256 || span(1) > 33 * 256)
                        })
                        .count();
                    if fw == 150 {
                        assert!(big > 20, "{big} large unclipped triangles");
                    }
                    let set_up = set_up_consecutive(&st, fh, &verts, &prepared);
                    for threads in [1, 2, 3] {
                        let mut fb = fresh();
                        let n = verts.len() / 3;
                        set_up_and_rasterize_on(
                            &mut fb,
                            &st,
                            &Primary,
                            n,
                            |_| None,
                            set_up,
                            threads,
                        );
                        let what = format!(
                            "{fw}×{fh} {func:?} {depth_test} {cull:?} {front_ccw} {scissor:?} \
                             flat {flat}, {threads} threads"
                        );
                        assert_eq!(fb.color, general.color, "{what}");
                        assert_eq!(fb.depth, general.depth, "{what}");
                        // The same triangles as indexed pieces (provoking vertex: the first,
                        // whose varyings flat shading reads above).
                        let mut fb = fresh();
                        let pieces = consecutive_pieces(n);
                        draw_pieces_on(
                            &mut fb,
                            &st,
                            &Primary,
                            (&verts, &prepared, Pieces::Indexed(&pieces)),
                            set_up,
                            threads,
                        );
                        assert_eq!(fb.color, general.color, "pieces, {what}");
                        assert_eq!(fb.depth, general.depth, "pieces, {what}");
                        // And as index triples, stored 5 too high with a base that wraps
                        // them back (and a partial triple at the end, not drawn).
                        let mut fb = fresh();
                        let elements: Vec<u32> = (0..3 * n as u32 + 2).map(|k| k + 5).collect();
                        let triples = Pieces::Triples {
                            elements: &elements,
                            base: 5u32.wrapping_neg(),
                            pv: 0,
                        };
                        assert_eq!(triples.len(), n);
                        draw_pieces_on(
                            &mut fb,
                            &st,
                            &Primary,
                            (&verts, &prepared, triples),
                            set_up,
                            threads,
                        );
                        assert_eq!(fb.color, general.color, "triples, {what}");
                        assert_eq!(fb.depth, general.depth, "triples, {what}");
                    }
                }
            }
        }
    }

    #[test]
    fn prepared_set_up_matches_set_up() {
        let mut rnd = unit_random(0x7f4a_7c15u32);
        let verts: Vec<Vertex> = (0..600)
            .map(|_| random_vertex(&mut rnd, |r| r, 1.3, 1.1))
            .collect();
        for flat in [false, true] {
            let st = RasterState {
                viewport: crate::Rect {
                    x: 3,
                    y: -2,
                    width: 90,
                    height: 70,
                },
                num_varyings: 7,
                flat_shading: flat,
                cull: Some(CullFace::Back),
                ..RasterState::default()
            };
            let mut prepared = Vec::new();
            prepare_vertices(&st, 64, &verts, &mut prepared);
            let (mut a, mut b) = (Vec::new(), Vec::new());
            let mut clipped = 0;
            for (c, t) in verts.chunks(3).enumerate() {
                let v = [&t[0], &t[1], &t[2]];
                let k = 3 * c;
                let p = [&prepared[k], &prepared[k + 1], &prepared[k + 2]];
                clipped += !p.iter().all(|p| p.inside()) as usize;
                setup_triangles(&st, 64, v, &mut a);
                let var = [&t[0].var, &t[1].var, &t[2].var];
                each_setup_prepared(&st, 64, v, p, var, &mut |s: &TriangleSetup| {
                    b.push(s.clone())
                });
            }
            assert!(clipped > 20 && a.len() > 50, "{clipped} {}", a.len());
            assert_eq!(a.len(), b.len());
            for (x, y) in a.iter().zip(&b) {
                assert_eq!(x.coverage.edges, y.coverage.edges);
                assert_eq!(x.coverage.bbox, y.coverage.bbox);
                assert_eq!(x.front_facing, y.front_facing);
                assert_eq!(x.flat, y.flat);
                assert_eq!(x.zplane.map(f32::to_bits), y.zplane.map(f32::to_bits));
                assert_eq!(x.wplane.map(f32::to_bits), y.wplane.map(f32::to_bits));
                {
                    assert_eq!(x.vplanes, y.vplanes);
                }
            }
        }
    }

    #[test]
    fn plain_rgba8_spans_match_the_fragment_pipeline() {
        // Blending with (ONE, ZERO) leaves the source unchanged but takes the general
        // per-fragment path; without blending the plain span path runs.
        let mut rnd = unit_random(0x3c6e_f372u32);
        // Large triangles, narrow ones (a few pixels wide: the vector kernel's row pairs) and
        // tiny ones (a pixel or two).
        let tris: Vec<[Vertex; 3]> = (0..900)
            .map(|t| {
                let (cx, cy) = (rnd() * 2.2 - 1.1, rnd() * 2.2 - 1.1);
                let (size, tall) = [(1.2, 1.0), (0.06, 4.0), (0.05, 1.0)][t % 3];
                std::array::from_fn(|_| {
                    let w = 0.5 + 2.0 * rnd();
                    let mut var = [0.0; MAX_VARYINGS];
                    for a in var.iter_mut().take(7) {
                        *a = rnd() * 1.4 - 0.2;
                    }
                    let (x, y) = if size > 1.0 {
                        (rnd() * 2.4 - 1.2, rnd() * 2.4 - 1.2)
                    } else {
                        (cx + (rnd() - 0.5) * size, cy + (rnd() - 0.5) * size * tall)
                    };
                    Vertex {
                        clip: [x * w, y * w, (rnd() * 2.0 - 1.0) * w, w],
                        var,
                    }
                })
            })
            .collect();
        for (depth_test, func) in [
            (true, crate::CompareFunc::Less),
            (true, crate::CompareFunc::Lequal),
            (true, crate::CompareFunc::Greater),
            (true, crate::CompareFunc::Gequal),
            (true, crate::CompareFunc::Equal),
            (true, crate::CompareFunc::Notequal),
            (true, crate::CompareFunc::Always),
            (true, crate::CompareFunc::Never),
            (false, crate::CompareFunc::Less),
        ] {
            for (shader, flat) in [(true, false), (false, false), (true, true), (false, true)] {
                let render = |blend: Option<(crate::BlendFactor, crate::BlendFactor)>| {
                    let st = RasterState {
                        viewport: crate::Rect {
                            x: 0,
                            y: 0,
                            width: 80,
                            height: 60,
                        },
                        depth_test,
                        depth_func: func,
                        blend,
                        flat_shading: flat,
                        num_varyings: 7,
                        ..RasterState::default()
                    };
                    let mut fb = Framebuffer::new(80, 60, crate::ColorFormat::Rgba8, 24, 0);
                    fb.clear(
                        &crate::framebuffer::ClearRequest {
                            depth: Some(if func == crate::CompareFunc::Greater {
                                0.0
                            } else {
                                1.0
                            }),
                            ..Default::default()
                        },
                        None,
                        [true; 4],
                    );
                    for v in &tris {
                        draw_triangle(&mut fb, &st, &Sum(shader), [&v[0], &v[1], &v[2]]);
                    }
                    // The same triangles again with other colours: depth ties everywhere.
                    for v in &tris {
                        let v2 = v.map(|mut x| {
                            x.var.iter_mut().for_each(|a| *a = 1.0 - *a);
                            x
                        });
                        draw_triangle(&mut fb, &st, &Sum(shader), [&v2[0], &v2[1], &v2[2]]);
                    }
                    fb
                };
                let plain = render(None);
                let general = render(Some((crate::BlendFactor::One, crate::BlendFactor::Zero)));
                assert_eq!(plain.color, general.color, "{func:?} {depth_test} {flat}");
                assert_eq!(plain.depth, general.depth, "{func:?} {depth_test} {flat}");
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
}
