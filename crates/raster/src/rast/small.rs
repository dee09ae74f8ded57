//! The small path ([`crate::FastPaths::SMALL`]): small unclipped triangles in the plain state
//! drawn straight from their vertices' window positions, with no `TriangleSetup` built —
//! edges in i32 over the triangle's box of pixels (at most 64 × 64), the attribute planes
//! computed only when a pixel is covered (eight attributes at once), boxes of at most
//! [`KNOWN_BOX`]² centres pixel by pixel, larger ones through the box kernel.
//!
//! Every value is computed with the reference path's operations: the same edge rules
//! ([`crate::setup::edge`] on i32 about the box's first centre: exact, as every value stays
//! below 2^31), the same unfused plane arithmetic per lane, the same per-pixel fused
//! evaluation, division and conversions (tests/equivalence.rs).

use super::{Band, Rasterizer};
use crate::convert::{pack_rgba8, unorm};
use crate::framebuffer::{ColorRows, Target};
use crate::kernels::boxes::{self, BoxEdges, BoxLayout, BoxTarget, Cover};
use crate::kernels::Colors;
use crate::setup::batch::KNOWN_BOX;
use crate::setup::edge::{area2, covered, triangle_edges, FIXED_ONE, FIXED_ORDER};
use crate::setup::plane::{colour_attributes8, colour_of8, lane_plane, planes8_at, set_up_order};
use crate::setup::{front_facing, is_culled, pixel_centres, PlaneGeometry, Snapped, WindowPos};
use crate::state::{ColorVaryings, CompareFunc};
use crate::wide::{map3, map4, prefetch, F32x8};

/// The small path takes triangles whose vertices span less than this (fixed point, 64 pixels)
/// in x and in y (a smaller span than any box it draws, unless the box was clipped to the
/// draw region), their edges computed in i32: coordinates about a pixel centre of the box
/// below 2^14, edge values there below 2^29, steps per pixel below 2^22, so that every lane
/// of a box (at most 71 columns and 65 rows from that centre, counting a window moved left
/// and the step past the last row) stays below 2^29 + 136·2^22 < 2^31.
const SPAN: i64 = 64 * FIXED_ONE;

/// Columns per strip of a box (the lanes of one row group).
const MAX_STRIP: i32 = 8;

/// Draws the triangle with snapped positions `t`, window positions `pos` and varyings `var`
/// (for flat shading the provoking vertex's, three times) into `band`; true when done (drawn,
/// or nothing to draw), false when the triangle is not small or its colours are not ones the
/// small path draws (the caller sets it up).
pub fn draw<const N: usize>(
    r: &Rasterizer<'_>,
    band: &mut Band<'_>,
    t: &Snapped,
    pos: [&WindowPos; 3],
    var: [&[f32; N]; 3],
) -> bool {
    let (xs, ys) = (t.xs, t.ys);
    let (minx, maxx) = (xs[0].min(xs[1]).min(xs[2]), xs[0].max(xs[1]).max(xs[2]));
    let (miny, maxy) = (t.ylo, t.yhi);
    // Coverage::new's box of pixel centres, clipped to the region.
    let ((bx0, bx1), (by0, by1)) = (
        pixel_centres(minx as i64, maxx as i64),
        pixel_centres(miny as i64, maxy as i64),
    );
    let g = r.region;
    let (x0, x1) = (bx0.max(g.0), bx1.min(g.2 - 1));
    let (y0, y1) = (by0.max(g.1), by1.min(g.3 - 1));
    if x0 > x1 || y0 > y1 {
        // No pixel centre (zero-area triangles included).
        return true;
    }
    let (w, h) = (x1 - x0 + 1, y1 - y0 + 1);
    // Vertices under SPAN apart, which bounds the box to 64 × 64 centres. Others are not
    // small, or reach past the draw region (their box was clipped to it): the caller sets
    // them up.
    let span = |lo: i32, hi: i32| (hi as i64 - lo as i64) < SPAN;
    if !(span(minx, maxx) && span(miny, maxy)) {
        return false;
    }
    // The edges in i32 about the first centre (|coordinate| < SPAN there, as the centre lies
    // in minx..=maxx × miny..=maxy); boxes of at most KNOWN_BOX × KNOWN_BOX centres tested
    // before anything else.
    let (ox, oy) = (x0 << FIXED_ORDER, y0 << FIXED_ORDER);
    let rx = map3(xs, |x| x - ox);
    let ry = map3(ys, |y| y - oy);
    let a2 = area2(rx, ry);
    if a2 == 0 {
        return true;
    }
    let ccw = a2 > 0;
    let front = front_facing(ccw, r.st.front_ccw);
    if is_culled(r.st.cull, front) {
        return true;
    }
    let step = FIXED_ONE as i32;
    if w <= KNOWN_BOX as i32 && h <= KNOWN_BOX as i32 {
        let edges = triangle_edges(rx, ry, ccw);
        // The covered centres (bit dx + KNOWN_BOX·dy).
        let mut bits = 0;
        for dy in 0..h {
            for dx in 0..w {
                let e = map3(edges, |(c, a, b)| c + dx * a * step + dy * b * step);
                bits |= (covered(e) as u32) << (dx + KNOWN_BOX as i32 * dy);
            }
        }
        if bits == 0 {
            return true;
        }
        return draw_known(r, band, (x0, y0, bits, ccw), pos, var);
    }
    let Some(cs) = r.plain_colors(front, r.st.flat_shading, false) else {
        return false;
    };
    let geo = PlaneGeometry::of_winding(ccw, pos);
    // The lines beside the box asked for unless those of a box in the same rows, at most a
    // few columns from it, were just asked for (the other triangle of a strip's quad). A
    // triangle the early depth test rejects asks for the depth lines only.
    let hidden = occluded(r, band, (ccw, front), pos, &geo, (x0, x1, y0, y1));
    let p = band.prefetched;
    let again = y0 >= p.2 && y1 <= p.3 && (x0 - p.0).abs() <= 4 && (x1 - p.1).abs() <= 4;
    if !again {
        prefetch_beside(&band.target, (x0, x1, y0, y1), !hidden);
        band.prefetched = (x0, x1, y0, y1);
    }
    if hidden {
        return true;
    }
    let tg = &mut band.target;
    let (lo, hi) = (
        y0.max(tg.row0 as i32),
        (y1 + 1).min((tg.row0 + tg.rows) as i32),
    );
    if lo >= hi {
        return true;
    }
    // (The edges after the early depth test: most triangles it rejects need none.)
    let edges = triangle_edges(rx, ry, ccw);
    let (e0, sx, sy) = (
        map3(edges, |e| e.0),
        map3(edges, |e| e.1 * step),
        map3(edges, |e| e.2 * step),
    );
    let mut planes: Option<Planes> = None;
    let plain = r.plan.small.expect("the small path is planned");
    let ds = Rasterizer::kernel_depth(plain);
    // Columns in strips of at most eight.
    let mut sx0 = x0;
    while sx0 <= x1 {
        let dx = sx0 - x0;
        let be = BoxEdges {
            x0: sx0,
            y0,
            w: (x1 - sx0 + 1).min(MAX_STRIP),
            e0: map3([0, 1, 2], |k| e0[k] + dx * sx[k]),
            sx,
            sy,
        };
        sx0 += MAX_STRIP;
        let layout = BoxLayout::new(&be, hi - lo, tg.stride);
        // Pairs of rows through their masks (an empty strip skipped); rows through the
        // edges, tested as the strip is drawn.
        let cover = if layout.pairs {
            let masks = boxes::box_masks(&be, layout, (lo, hi));
            if masks == 0 {
                continue;
            }
            Cover::Masks(masks)
        } else {
            Cover::Edges(&be)
        };
        let p = planes.get_or_insert_with(|| pixel_planes(r, ccw, pos, var, cs, &geo).planes());
        let colors = match &p.color {
            PlaneColor::Flat(c) => Colors::Flat(*c),
            PlaneColor::Persp { w, rgba } => Colors::Persp {
                w,
                rgba,
                secondary: None,
            },
        };
        let (stride, row0) = (tg.stride, tg.row0);
        let ColorRows::Rgba8(color) = &mut tg.color else {
            return false;
        };
        let depth = tg.depth.as_deref_mut().zip(ds);
        let bt = BoxTarget {
            color,
            depth,
            stride,
            row0,
            fb_height: r.fb_height as i32,
        };
        boxes::draw_box(bt, layout, (lo, hi), cover, &p.z, &colors);
    }
    true
}

/// [`draw`] for a triangle whose box of at most [`KNOWN_BOX`] × [`KNOWN_BOX`] centres from
/// (x0, y0), covered centres `bits` (non-zero) and winding are known (by [`draw`] or
/// [`crate::setup::batch::reject8`], the same arithmetic), not culled: false when its colours
/// are not ones the small path draws (the caller sets it up).
pub fn draw_known<const N: usize>(
    r: &Rasterizer<'_>,
    band: &mut Band<'_>,
    (x0, y0, bits, ccw): (i32, i32, u32, bool),
    pos: [&WindowPos; 3],
    var: [&[f32; N]; 3],
) -> bool {
    let front = front_facing(ccw, r.st.front_ccw);
    let Some(cs) = r.plain_colors(front, r.st.flat_shading, false) else {
        return false;
    };
    // (No early depth test: such a box has too few pixels for it to pay.)
    let p = pixel_planes(r, ccw, pos, var, cs, &PlaneGeometry::of_winding(ccw, pos));
    let plain = r.plan.small.expect("the small path is planned");
    draw_pixels(r, &mut band.target, (x0, y0), bits, &p, plain);
    true
}

/// Whether every pixel of columns x0..=x1 and rows y0..=y1 of the band that the triangle
/// with window positions `pos`, winding and facing (`ccw`, `front`) and plane geometry `g`
/// covers fails the depth test ([`EarlyDepth`]; false without one, or when the test is
/// skipped).
#[inline(always)]
fn occluded(
    r: &Rasterizer<'_>,
    band: &mut Band<'_>,
    (ccw, front): (bool, bool),
    pos: [&WindowPos; 3],
    g: &PlaneGeometry,
    b: (i32, i32, i32, i32),
) -> bool {
    let Some(early) = band.early_depth.as_mut() else {
        return false;
    };
    if !early.worth_testing(front) {
        return false;
    }
    // The depth plane as pixel_planes computes it.
    let o = set_up_order(ccw, pos);
    let z = g.plane([o[0].z, o[1].z, o[2].z]);
    let scale = crate::convert::depth_scale(r.pipeline.depth_bits);
    let hit = least_depth(&z, b, r.fb_height as i32, scale)
        .is_some_and(|lo| early.fails(&band.target, b, lo));
    early.record(front, hit);
    #[cfg(test)]
    if hit {
        EARLY_HITS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    }
    hit
}

/// Draws the covered centres `bits` (bit dx + KNOWN_BOX·dy: pixel (x0 + dx, y0 + dy)) of a
/// box of at most [`KNOWN_BOX`] × [`KNOWN_BOX`] one by one, with the kernels' per-pixel
/// operations in scalar form (the same fused multiply-adds, division, unorm conversions and
/// depth test).
#[inline(always)]
fn draw_pixels(
    r: &Rasterizer<'_>,
    t: &mut Target<'_>,
    (x0, y0): (i32, i32),
    mut bits: u32,
    p: &PixelPlanes,
    plain: crate::fragment::PlainState,
) {
    let ds = Rasterizer::kernel_depth(plain);
    let k = KNOWN_BOX as u32;
    let (lo, hi) = (t.row0 as i32, (t.row0 + t.rows) as i32);
    let fb_height = r.fb_height as i32;
    while bits != 0 {
        let b = bits.trailing_zeros();
        bits &= bits - 1;
        let (x, y) = (x0 + (b % k) as i32, y0 + (b / k) as i32);
        if y < lo || y >= hi {
            continue;
        }
        let o = t.index(x, y);
        let (xf, yd) = (x as f32, (fb_height - 1 - y) as f32);
        // The depth at the pixel and its colour source: Gouraud, the eight planes' values
        // there.
        let (zv, colour) = match p {
            PixelPlanes::Lanes(q) => {
                let v = planes8_at(q, xf, yd);
                (v.lane0(), Colour::Lanes(v))
            }
            PixelPlanes::Flat { z, c } => {
                (crate::setup::plane::plane_at(z, xf, yd), Colour::Packed(*c))
            }
        };
        if let (Some(d), Some(ds)) = (t.depth.as_deref_mut(), ds) {
            let z = unorm(zv, ds.scale);
            if !ds.func.test(z, d[o]) {
                continue;
            }
            if ds.write {
                d[o] = z;
            }
        }
        let px = match colour {
            Colour::Lanes(v) => colour_of8(v),
            Colour::Packed(c) => c,
        };
        // (Always RGBA8: the plain state.)
        if let ColorRows::Rgba8(color) = &mut t.color {
            color[o] = px.to_le_bytes();
        }
    }
}

/// A pixel's colour source in [`draw_pixels`].
enum Colour {
    Lanes(F32x8),
    Packed(u32),
}

/// A triangle's planes as computed, with its geometry `g`: flat shading's depth plane and
/// packed colour, or the eight planes of [`colour_attributes8`] (z, 1/w, RGBA/w).
#[inline(always)]
fn pixel_planes<const N: usize>(
    r: &Rasterizer<'_>,
    ccw: bool,
    pos: [&WindowPos; 3],
    var: [&[f32; N]; 3],
    cs: ColorVaryings,
    g: &PlaneGeometry,
) -> PixelPlanes {
    let o = set_up_order(ccw, pos);
    let ov = set_up_order(ccw, var);
    if r.st.flat_shading {
        // The colour sum of the first vertex's varyings, those from nv on read as 0 (as a
        // flat set-up's planes hold them).
        let (p, s) = cs.colors_of(var[0], r.nv);
        let c = match s {
            Some(q) => [p[0] + q[0], p[1] + q[1], p[2] + q[2], p[3]],
            None => p,
        };
        return PixelPlanes::Flat {
            z: g.plane([o[0].z, o[1].z, o[2].z]),
            c: pack_rgba8(c),
        };
    }
    let p = cs.primary;
    // The vertices' z, 1/w and RGBA/w (plain_colors checked p + 4 ≤ nv), built in registers.
    let a = map3([0, 1, 2], |k| {
        let rgba: &[f32; 4] = ov[k][p..p + 4].try_into().expect("four colour varyings");
        colour_attributes8(o[k].z, o[k].inv_w, rgba)
    });
    PixelPlanes::Lanes(g.planes8(a))
}

/// The planes [`draw_pixels`] evaluates.
enum PixelPlanes {
    /// The depth plane and the packed RGBA8 colour.
    Flat { z: [f32; 3], c: u32 },
    /// z, 1/w, RGBA/w, two unused.
    Lanes([F32x8; 3]),
}

impl PixelPlanes {
    /// The depth plane and the colour planes, for the box kernel.
    fn planes(&self) -> Planes {
        match self {
            PixelPlanes::Flat { z, c } => Planes {
                z: *z,
                color: PlaneColor::Flat(*c),
            },
            PixelPlanes::Lanes(q) => Planes {
                z: lane_plane(q, 0),
                color: PlaneColor::Persp {
                    w: lane_plane(q, 1),
                    rgba: map4([2, 3, 4, 5], |k| lane_plane(q, k)),
                },
            },
        }
    }
}

/// A small triangle's planes: depth, then colour.
struct Planes {
    z: [f32; 3],
    color: PlaneColor,
}

enum PlaneColor {
    /// Packed RGBA8.
    Flat(u32),
    /// 1/w and the perspective RGBA planes.
    Persp { w: [f32; 3], rgba: [[f32; 3]; 4] },
}

/// Asks for the depth lines (and with `color` the colour lines) 16 pixels left and right of
/// a box's rows (x0..=x1, y0..=y1) in the band, which the next triangles of a strip will
/// touch: drawn, or read by the early depth test (a triangle it rejected asks for depth
/// only).
#[inline(always)]
fn prefetch_beside(t: &Target<'_>, (x0, x1, y0, y1): (i32, i32, i32, i32), color: bool) {
    let (lo, hi) = (y0.max(t.row0 as i32), y1.min((t.row0 + t.rows) as i32 - 1));
    if lo > hi {
        return;
    }
    let ColorRows::Rgba8(c) = &t.color else {
        return;
    };
    let (l, r) = (
        (x0 - 16).max(0) as usize,
        (x1 + 16).min(t.width as i32 - 1) as usize,
    );
    let first = (lo as usize - t.row0) * t.stride;
    let mut cp = c.as_ptr().wrapping_add(first);
    let mut dp = t.depth.as_deref().map(|d| d.as_ptr().wrapping_add(first));
    for _ in lo..=hi {
        if color {
            prefetch(cp.wrapping_add(l));
            prefetch(cp.wrapping_add(r));
        }
        if let Some(d) = dp {
            prefetch(d.wrapping_add(l));
            prefetch(d.wrapping_add(r));
        }
        cp = cp.wrapping_add(t.stride);
        dp = dp.map(|d| d.wrapping_add(t.stride));
    }
}

/// The least depth value, as stored (`unorm` with `scale`), that the depth plane `z` (a0,
/// dz/dx, dz/dy, evaluated at pixel (x, y) as fma(dz/dy, H − 1 − y, fma(dz/dx, x, a0)) on a
/// framebuffer H = `fb_height` rows high) can give a pixel of columns x0..=x1 and rows
/// y0..=y1; None when the plane is not finite there. The affine plane is least at a corner
/// of the box; each pixel's two fused roundings are within 2^-23·S of the exact value (S:
/// the sum of the terms' magnitudes), so the least corner value as computed, less 2^-20·S
/// (which also covers this subtraction's and S's own roundings and an ulp in each
/// coefficient), is below every pixel's value, and `unorm` never decreases.
#[inline(always)]
fn least_depth(
    z: &[f32; 3],
    (x0, x1, y0, y1): (i32, i32, i32, i32),
    fb_height: i32,
    scale: f32,
) -> Option<u32> {
    let [a0, dx, dy] = *z;
    let (xa, xb) = (x0 as f32, x1 as f32);
    let (ya, yb) = ((fb_height - 1 - y0) as f32, (fb_height - 1 - y1) as f32);
    let at = |x: f32, y: f32| dy.mul_add(y, dx.mul_add(x, a0));
    let lo = at(xa, ya).min(at(xb, ya)).min(at(xa, yb)).min(at(xb, yb));
    let size = a0.abs() + dx.abs() * xa.max(xb) + dy.abs() * ya.abs().max(yb.abs());
    let l = lo - size * (1.0 / (1u32 << 20) as f32);
    if !l.is_finite() {
        return None;
    }
    Some(unorm(l, scale))
}

/// The depth test under which a small triangle can be found to draw nothing before it is
/// drawn ([`crate::FastPaths::EARLY_DEPTH`]): GL_LESS or GL_LEQUAL with depth writes, where
/// a fragment whose depth is at least (GL_LESS) or above (GL_LEQUAL) every value stored under
/// its triangle's box fails (exact: its fragments would all fail and have no other effect in
/// the plain state).
pub struct EarlyDepth {
    /// GL_LESS, else GL_LEQUAL.
    strict: bool,
    /// Per facing (back, front), how well the test has paid lately: up by [`EARLY_HIT`] for
    /// a triangle found to draw nothing, down by one for one not.
    score: [i32; 2],
    /// Tests counted, to try one in [`EARLY_PROBE`] of a facing whose score is low.
    tick: u32,
}

/// Triangles the early depth test found to draw nothing (for tests).
#[cfg(test)]
pub static EARLY_HITS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// [`EarlyDepth`]'s score: a hit (saving a set-up and its box's pixels, about ten times the
/// test) counts this much, a miss one; below [`EARLY_LOW`] only one in [`EARLY_PROBE`]
/// triangles of that facing is tested.
const EARLY_HIT: i32 = 8;
const EARLY_LOW: i32 = -32;
const EARLY_PROBE: u32 = 16;
const EARLY_CAP: i32 = 64;

impl EarlyDepth {
    /// The test of rasterizer `r` drawing into `band`, when its plan has one and the band
    /// a depth buffer.
    pub fn new(r: &Rasterizer<'_>, band: &Target<'_>) -> Option<EarlyDepth> {
        if !r.plan.early_depth {
            return None;
        }
        band.depth.as_ref()?;
        let (func, _) = r.plan.small?.depth?;
        Some(EarlyDepth {
            strict: func == CompareFunc::Less,
            score: [0; 2],
            tick: 0,
        })
    }

    /// Whether to test a triangle of this facing.
    #[inline]
    fn worth_testing(&mut self, front: bool) -> bool {
        self.tick = self.tick.wrapping_add(1);
        self.score[front as usize] >= EARLY_LOW || self.tick.is_multiple_of(EARLY_PROBE)
    }

    #[inline]
    fn record(&mut self, front: bool, hit: bool) {
        let s = &mut self.score[front as usize];
        *s = if hit {
            (*s + EARLY_HIT).min(EARLY_CAP)
        } else {
            (*s - 1).max(-EARLY_CAP)
        };
    }

    /// Whether a fragment of depth `lo` or more fails against every value stored in columns
    /// x0..=x1 of the band's rows among y0..=y1.
    #[inline(always)]
    fn fails(&self, band: &Target<'_>, (x0, x1, y0, y1): (i32, i32, i32, i32), lo: u32) -> bool {
        let Some(d) = band.depth.as_deref() else {
            return false;
        };
        let (r0, r1) = (
            y0.max(band.row0 as i32),
            y1.min((band.row0 + band.rows) as i32 - 1),
        );
        if r0 > r1 {
            return false;
        }
        let fails = |stored: u32| {
            if self.strict {
                lo >= stored
            } else {
                lo > stored
            }
        };
        // The value at the box's centre first: most triangles that draw are found there.
        let (xc, yc) = ((x0 + x1) >> 1, (r0 + r1) >> 1);
        if !fails(d[band.index(xc, yc)]) {
            return false;
        }
        // In windows of at most 16 columns (box_depth_max's), each of which must fail.
        let mut c = x0;
        loop {
            let c1 = x1.min(c + 15);
            let max = boxes::box_depth_max(d, (band.stride, band.row0), (c, c1, r0, r1));
            if !fails(max) {
                return false;
            }
            if c1 == x1 {
                return true;
            }
            c = c1 + 1;
        }
    }
}
