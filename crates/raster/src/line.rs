//! Line rasterization (GL 2.1 §3.4) by llvmpipe's rules (mesa-behaviour.md §4.4).
//!
//! A port of llvmpipe's `try_setup_line` (lp_setup_line.c, non-rectangular lines): the
//! segment becomes a parallelogram, ±width/2 in y for x-major lines and in x for y-major
//! ones (width = util_iround(lineWidth): half away from zero, so 2.5 → 3; at least 1),
//! after moving the end points by the
//! "diamond exit" tests so that the first pixel is drawn and the last one is not. The
//! tests run in f32 in gallium's y-down window space (OSMesa renders Y_0_TOP, with
//! `bottom_edge_rule`); the parallelogram is then flipped to GL window coordinates and
//! covered with the same edge functions and tie rule as triangles. Each segment stands
//! alone: the end rule is what keeps strip joints from being drawn twice.
//!
//! Varyings follow llvmpipe's "wide-lines formula": they vary along the major axis only,
//! perspective-correctly (planes of a/w and 1/w in f32); depth varies linearly along it.

use crate::clip::clip_line_generated;
use crate::convert::fma_f32;
use crate::fragment::Pipeline;
use crate::framebuffer::Framebuffer;
use crate::setup::plane::plane_at;
use crate::setup::{Coverage, TriangleSetup, WindowVertex, MAX_FIXED_COORD};
use crate::state::{DrawPipelineState, RasterState, Shader, Vertex};

/// gallium's `util_iround` on x86-64 (u_math.h, generic branch): `(int)(f + 0.5f)` for
/// f ≥ 0, `(int)(f − 0.5f)` otherwise, in f32: round half away from zero.
#[inline]
pub fn util_iround(f: f32) -> i64 {
    if f >= 0.0 {
        (f + 0.5) as i64
    } else {
        (f - 0.5) as i64
    }
}

/// llvmpipe's `subpixel_snap`: `util_iround(256·a)`. None when out of range.
#[inline]
pub fn subpixel_snap(a: f32) -> Option<i64> {
    let s = a * 256.0;
    (s.is_finite() && s.abs() < MAX_FIXED_COORD as f32).then(|| util_iround(s))
}

/// llvmpipe's `sign`: true for x ≥ 0.
#[inline]
fn sign(x: f32) -> bool {
    x >= 0.0
}

#[inline]
fn fracf(f: f32) -> f32 {
    f - f.floor()
}

/// The parallelogram of a line from `(x1, y1)` to `(x2, y2)` in y-down window coordinates,
/// as four fixed-point vertices (y-down), exactly as llvmpipe's try_setup_line computes
/// them. None for zero-length or non-finite lines. (Kept branch for branch with the C, hence
/// the allowed lints.)
#[allow(clippy::if_same_then_else, clippy::manual_range_contains)]
pub fn line_parallelogram(
    x1: f32,
    y1: f32,
    x2: f32,
    y2: f32,
    line_width: f32,
) -> Option<([i64; 4], [i64; 4])> {
    let dx = x1 - x2;
    let dy = y1 - y2;
    let area = dx * dx + dy * dy;
    if area == 0.0 || !area.is_finite() {
        return None;
    }
    let pixel_offset = 0.5f32;
    let width = line_width.max(1.0);
    let (mut x_offset, mut y_offset) = (0.0f32, 0.0f32);
    let (mut x_offset_end, mut y_offset_end) = (0.0f32, 0.0f32);
    let x1diff = x1 - x1.floor() - 0.5;
    let y1diff = y1 - y1.floor() - 0.5;
    let mut x2diff = x2 - x2.floor() - 0.5;
    let mut y2diff = y2 - y2.floor() - 0.5;
    let fixed_width = util_iround(width.min(1.0e6)) * 256;
    // After the swap below, (a) is the parallelogram's first end and (b) its second.
    let (ax, ay, bx, by);
    let (xs, ys);
    if dx.abs() >= dy.abs() {
        // x-major
        let dydx = dy / dx;
        if y2diff == -0.5 && dy < 0.0 {
            y2diff = 0.5;
        }
        let draw_start = if x1diff.abs() + y1diff.abs() < 0.5 {
            true
        } else if sign(x1diff) == sign(-dx) {
            false
        } else if sign(-y1diff) != sign(dy) {
            true
        } else {
            let yintersect = fracf(y1) + x1diff * dydx;
            yintersect < 1.0 && yintersect > 0.0
        };
        let draw_end = if x2diff.abs() + y2diff.abs() < 0.5 {
            false
        } else if sign(x2diff) != sign(-dx) {
            false
        } else if sign(-y2diff) == sign(dy) {
            true
        } else {
            let yintersect = fracf(y2) + x2diff * dydx;
            yintersect < 1.0 && yintersect > 0.0
        };
        if dx < 0.0 {
            // v2 is to the right of v1: swap.
            (ax, ay, bx, by) = (x2, y2, x1, y1);
            let will_draw_start = x1diff <= 0.0;
            if will_draw_start != draw_start {
                x_offset_end = -x1diff - 0.5;
                y_offset_end = x_offset_end * dydx;
            }
            // An end exactly on a pixel-centre column counts as drawn (`|| x2diff == 0`).
            let will_draw_end = x2diff >= 0.0;
            if will_draw_end != draw_end {
                x_offset = -x2diff - 0.5;
                y_offset = x_offset * dydx;
            }
        } else {
            (ax, ay, bx, by) = (x1, y1, x2, y2);
            let will_draw_start = x1diff > 0.0;
            if will_draw_start != draw_start {
                x_offset = -x1diff + 0.5;
                y_offset = x_offset * dydx;
            }
            let will_draw_end = x2diff <= 0.0;
            if will_draw_end != draw_end {
                x_offset_end = -x2diff + 0.5;
                y_offset_end = x_offset_end * dydx;
            }
        }
        let xa = subpixel_snap(ax + x_offset - pixel_offset)?;
        let xb = subpixel_snap(bx + x_offset_end - pixel_offset)?;
        let ya = subpixel_snap(ay + y_offset - pixel_offset)?;
        let yb = subpixel_snap(by + y_offset_end - pixel_offset)?;
        xs = [xa, xb, xb, xa];
        ys = [
            ya - fixed_width / 2,
            yb - fixed_width / 2,
            yb + fixed_width / 2,
            ya + fixed_width / 2,
        ];
    } else {
        // y-major
        let dxdy = dx / dy;
        if x2diff == -0.5 && dx < 0.0 {
            x2diff = 0.5;
        }
        let draw_start = if x1diff.abs() + y1diff.abs() < 0.5 {
            true
        } else if sign(-y1diff) == sign(dy) {
            false
        } else if sign(x1diff) != sign(-dx) {
            true
        } else {
            let xintersect = fracf(x1) + y1diff * dxdy;
            xintersect < 1.0 && xintersect > 0.0
        };
        let draw_end = if x2diff.abs() + y2diff.abs() < 0.5 {
            false
        } else if sign(-y2diff) != sign(dy) {
            false
        } else if sign(x2diff) == sign(-dx) {
            true
        } else {
            let xintersect = fracf(x2) + y2diff * dxdy;
            xintersect < 1.0 && xintersect >= 0.0
        };
        if dy > 0.0 {
            // v2 is above v1 (y down): swap. bottom_edge_rule is set.
            (ax, ay, bx, by) = (x2, y2, x1, y1);
            // Mesa 22.3 (observed): an end exactly on a pixel centre row counts as drawn
            // (`<=`), which the newer source's bottom_edge_rule branch writes as `<`. The probe
            // line (75.5,36)→(81.5,55.5) width 2 needs this (tests/mesa_fixture.rs).
            let will_draw_start = y1diff >= 0.0;
            let will_draw_end = y2diff <= 0.0;
            if will_draw_start != draw_start {
                y_offset_end = -y1diff + 0.5;
                x_offset_end = y_offset_end * dxdy;
            }
            if will_draw_end != draw_end {
                y_offset = -y2diff + 0.5;
                x_offset = y_offset * dxdy;
            }
        } else {
            (ax, ay, bx, by) = (x1, y1, x2, y2);
            let will_draw_start = y1diff < 0.0;
            let will_draw_end = y2diff >= 0.0;
            if will_draw_start != draw_start {
                y_offset = -y1diff - 0.5;
                x_offset = y_offset * dxdy;
            }
            if will_draw_end != draw_end {
                y_offset_end = -y2diff - 0.5;
                x_offset_end = y_offset_end * dxdy;
            }
        }
        let xa = subpixel_snap(ax + x_offset - pixel_offset)?;
        let xb = subpixel_snap(bx + x_offset_end - pixel_offset)?;
        let ya = subpixel_snap(ay + y_offset - pixel_offset)?;
        let yb = subpixel_snap(by + y_offset_end - pixel_offset)?;
        xs = [
            xa - fixed_width / 2,
            xb - fixed_width / 2,
            xb + fixed_width / 2,
            xa + fixed_width / 2,
        ];
        ys = [ya, yb, yb, ya];
    }
    Some((xs, ys))
}

/// llvmpipe's plane of an attribute along a line (lp_setup_line.c `linear_coef` with the
/// "wide-lines" dx/dy, in f32, y-down space): (a0, da/dx, da/dy) about the pixel-centre
/// origin, from the ends (x1, y1, z1) and (x2, y2, z2) in their original order. The fragment
/// shader evaluates it with two fused multiply-adds. Used for depth, 1/w and a·(1/w).
pub fn line_depth_plane(x1: f32, y1: f32, z1: f32, x2: f32, y2: f32, z2: f32) -> [f32; 3] {
    let dx = x1 - x2;
    let dy = y1 - y2;
    let oneoverarea = 1.0 / (dx * dx + dy * dy);
    let (info_dx, info_dy) = if dx.abs() >= dy.abs() {
        let dydx = dy / dx;
        (dx * (1.0 + dydx * dydx), 0.0)
    } else {
        let dxdy = dx / dy;
        (0.0, dy * (1.0 + dxdy * dxdy))
    };
    let da21 = z1 - z2;
    let dadx = da21 * info_dx * oneoverarea;
    let dady = da21 * info_dy * oneoverarea;
    let a0 = z1 - (dadx * (x1 - 0.5) + dady * (y1 - 0.5));
    [a0, dadx, dady]
}

/// Clips and rasterizes one line segment given in clip coordinates; `reset` restarts the
/// line stipple (the first segment of a strip or loop, every GL_LINES segment), when the
/// segment survives clipping (the flag travels with it through draw's clip stage).
pub(crate) fn line<const N: usize>(
    fb: &mut Framebuffer,
    st: &RasterState,
    sh: &dyn Shader,
    v: [&Vertex<N>; 2],
    ps: &mut DrawPipelineState,
    reset: bool,
) {
    let nv = st.num_varyings.min(N);
    let Some(([c0, c1], generated)) = clip_line_generated(v, nv, &st.clip_planes) else {
        return;
    };
    let Some(region) = st.draw_region(fb.width, fb.height) else {
        return;
    };
    let win = |c: &Vertex<N>, generated: bool| {
        if generated {
            st.to_window_clipped(c, fb.height)
        } else {
            st.to_window(c, fb.height)
        }
    };
    let w0 = win(&c0, generated[0]);
    let w1 = win(&c1, generated[1]);
    if reset {
        ps.stipple_counter = 0;
    }
    draw_window_line(fb, st, sh, [&w0, &w1], true, region, ps);
}

/// A line between window-space vertices after clipping, through the draw module's line
/// stages: the line stipple (draw_pipe_stipple.c) cuts it into the segments it draws, each
/// an ordinary llvmpipe line ([`rasterize_line`]) or, with GL_LINE_SMOOTH, an antialiased
/// one ([`smooth_line`]).
pub fn draw_window_line<const N: usize>(
    fb: &mut Framebuffer,
    st: &RasterState,
    sh: &dyn Shader,
    [w0, w1]: [&WindowVertex<N>; 2],
    front_facing: bool,
    region: (i32, i32, i32, i32),
    ps: &mut DrawPipelineState,
) {
    let Some(stipple) = st.line_stipple.filter(|s| s.pattern != 0xFFFF) else {
        return line_segment(fb, st, sh, w0, w1, front_facing, region);
    };
    let (x0, y0, x1, y1) = (w0.x, w0.y_down, w1.x, w1.y_down);
    let length = if st.line_smooth {
        let (dx, dy) = (x1 - x0, y1 - y0);
        (dx * dx + dy * dy).sqrt()
    } else {
        let dx = if x0 > x1 { x0 - x1 } else { x1 - x0 };
        let dy = if y0 > y1 { y0 - y1 } else { y1 - y0 };
        // MAX2(dx, dy).
        if dx > dy {
            dx
        } else {
            dy
        }
    };
    let n = if length.is_finite() {
        length.ceil() as i64
    } else {
        0
    };
    let nv = st.num_varyings.min(N);
    let mut emit = |t0: f32, t1: f32| {
        let a = if t0 > 0.0 {
            screen_interp(w0, w1, t0, nv)
        } else {
            *w0
        };
        let b = if t1 < 1.0 {
            screen_interp(w0, w1, t1, nv)
        } else {
            *w1
        };
        line_segment(fb, st, sh, &a, &b, front_facing, region);
    };
    let (mut start, mut on) = (0.0f32, false);
    let counter = ps.stipple_counter;
    for i in 0..n {
        let bit = (counter.wrapping_add(i as u32) / stipple.factor) & 15;
        let result = stipple.pattern >> bit & 1 != 0;
        if result != on {
            if on {
                emit(start / length, i as f32 / length);
            } else {
                start = i as f32;
            }
            on = result;
        }
    }
    if on && start < length {
        emit(start / length, 1.0);
    }
    ps.stipple_counter = counter.wrapping_add(n as u32);
}

/// draw_pipe_stipple.c `screen_interp`: every window attribute `a0 + t·(a1 − a0)` in f32
/// (1/w and the varyings linearly in window space).
fn screen_interp<const N: usize>(
    a: &WindowVertex<N>,
    b: &WindowVertex<N>,
    t: f32,
    nv: usize,
) -> WindowVertex<N> {
    let l = |p: f32, q: f32| p + t * (q - p);
    let mut v = *a;
    v.x = l(a.x, b.x);
    v.y = l(a.y, b.y);
    v.y_down = l(a.y_down, b.y_down);
    v.z = l(a.z, b.z);
    v.inv_w = l(a.inv_w, b.inv_w);
    for k in 0..nv {
        v.var[k] = l(a.var[k], b.var[k]);
    }
    v
}

/// One line segment: smooth or not.
fn line_segment<const N: usize>(
    fb: &mut Framebuffer,
    st: &RasterState,
    sh: &dyn Shader,
    w0: &WindowVertex<N>,
    w1: &WindowVertex<N>,
    front_facing: bool,
    region: (i32, i32, i32, i32),
) {
    if st.line_smooth {
        smooth_line(fb, st, sh, w0, w1, front_facing, region);
    } else {
        rasterize_line(fb, st, sh, w0, w1, front_facing, region);
    }
}

/// An antialiased line (GL 2.1 §3.4.2) as the draw module draws it (draw_pipe_aaline.c with
/// nir_lower_aaline_fs): a quad around the segment, half a pixel longer at each end and
/// `max(1, width/2 + 1/2)` wide on each side, along the direction from glibc's
/// atan2f/cosf/sinf, drawn as the triangles (q2, q1, q0), (q3, q1, q2) without culling or
/// stipple, each fragment's alpha multiplied by its coverage
/// `sat(hw − |u|) · sat(hl − |v|)` from the perspective-interpolated quad coordinates.
pub fn smooth_line<const N: usize>(
    fb: &mut Framebuffer,
    st: &RasterState,
    sh: &dyn Shader,
    w0: &WindowVertex<N>,
    w1: &WindowVertex<N>,
    front_facing: bool,
    region: (i32, i32, i32, i32),
) {
    let hw = if st.line_width <= 1.0 {
        1.0
    } else {
        0.5 * st.line_width + 0.5
    };
    let (dx, dy) = (w1.x - w0.x, w1.y_down - w0.y_down);
    let a = dy.atan2(dx);
    let (c, s) = (a.cos(), a.sin());
    let mut hl = 0.5 * (dx * dx + dy * dy).sqrt();
    hl = if hl < 0.5 { 2.0 * hl } else { hl + 0.5 };
    let tl = 0.5f32;
    let mut q = [*w0, *w0, *w1, *w1];
    let offsets = [
        (-tl * c - hw * s, -tl * s + hw * c),
        (-tl * c - -hw * s, -tl * s + -hw * c),
        (tl * c - hw * s, tl * s + hw * c),
        (tl * c - -hw * s, tl * s + -hw * c),
    ];
    let h = fb.height as f32;
    for (v, (ox, oy)) in q.iter_mut().zip(offsets) {
        v.x += ox;
        v.y_down += oy;
        v.y = h - v.y_down;
    }
    let aa = [
        [-hw, hw, -hl, hl],
        [hw, hw, -hl, hl],
        [-hw, hw, hl, hl],
        [hw, hw, hl, hl],
    ];
    let coverage = |a: [f32; 4]| {
        let sat = |x: f32| if x.is_nan() { 0.0 } else { x.clamp(0.0, 1.0) };
        sat(a[1] - a[0].abs()) * sat(a[3] - a[2].abs())
    };
    for [i, j, k] in [[2, 1, 0], [3, 1, 2]] {
        covered_triangle(
            fb,
            st,
            sh,
            [&q[i], &q[j], &q[k]],
            [aa[i], aa[j], aa[k]],
            front_facing,
            region,
            |a| Some(coverage(a)),
        );
    }
}

/// One triangle of a smooth point's or line's quad (`v`, with the quad coordinates `aa`)
/// through llvmpipe's set-up without culling, offset or stipple; `coverage(aa)` at a
/// fragment gives the factor of its alpha, or None to discard it.
#[allow(clippy::too_many_arguments)]
pub(crate) fn covered_triangle<const N: usize>(
    fb: &mut Framebuffer,
    st: &RasterState,
    sh: &dyn Shader,
    v: [&WindowVertex<N>; 3],
    aa: [[f32; 4]; 3],
    front_facing: bool,
    region: (i32, i32, i32, i32),
    coverage: impl Fn([f32; 4]) -> Option<f32>,
) {
    let nv = st.num_varyings.min(N);
    let Some(s) = TriangleSetup::new(v, true, nv, fb.height, st.flat_count(nv)) else {
        return;
    };
    let planes = s.extra_planes([&v[0].pos(), &v[1].pos(), &v[2].pos()], aa);
    let yd_max = fb.height as i32 - 1;
    let fb_height = fb.height as i32;
    let mut t = fb.target();
    let mut p = Pipeline::for_target(st, &t);
    p.stipple = None;
    let bound = p.bind_program();
    let at = |x: i32, y: i32, out: &mut [f32]| s.varyings_at(x, y, out);
    let flat = s.flat.then(|| s.flat_values());
    let mut var = [0.0f32; N];
    s.coverage.for_each_pixel(region, |x, y| {
        let (xf, yf) = (x as f32, (yd_max - y) as f32);
        let oow = s.one_over_inv_w(x, y);
        let a = planes.map(|q| plane_at(&q, xf, yf) * oow);
        let Some(cov) = coverage(a) else {
            return;
        };
        let z = p.depth_fixed(s.depth_at(x, y));
        let idx = t.index(x, y);
        p.run(&mut t, idx, z, || {
            let v = match &flat {
                Some(f) => &f[..nv],
                None => {
                    s.varyings_at(x, y, &mut var);
                    &var[..nv]
                }
            };
            let colors = sh.colors(front_facing, v);
            match &bound {
                Some(b) => p.shade_via_covered(
                    colors,
                    || b.shade(colors, v, (x, y), fb_height, &at, nv),
                    Some(cov),
                ),
                None => p.shade_via_covered(colors, || colors.0, Some(cov)),
            }
        });
    });
}

/// Rasterizes a line between two window-space vertices (no clipping) within `region`,
/// shading with `front_facing` (true for GL lines; the polygon's facing for the edges of a
/// polygon in GL_LINE mode).
pub fn rasterize_line<const N: usize>(
    fb: &mut Framebuffer,
    st: &RasterState,
    sh: &dyn Shader,
    w0: &WindowVertex<N>,
    w1: &WindowVertex<N>,
    front_facing: bool,
    region: (i32, i32, i32, i32),
) {
    let nv = st.num_varyings.min(N);
    let (c0, c1) = (w0, w1);
    let yd0 = w0.y_down;
    let yd1 = w1.y_down;
    let Some((xs, ys_down)) = line_parallelogram(w0.x, yd0, w1.x, yd1, st.line_width) else {
        return;
    };
    // y-down fixed → GL fixed: sample row j_d ↔ GL row H−1−j_d.
    let flip = (fb.height as i64 - 1) * 256;
    let ys = ys_down.map(|y| flip - y);
    let Some((cov, _)) = Coverage::new(&xs, &ys) else {
        return;
    };

    // Interpolation along the major axis (lp_setup_line.c linear_coef/perspective_coef with
    // the wide-lines dx/dy), f32 planes.
    let plane = |a0: f32, a1: f32| line_depth_plane(w0.x, yd0, a0, w1.x, yd1, a1);
    let zplane = plane(w0.z, w1.z);
    // perspective_coef: the planes of a·(1/w) and of 1/w.
    let wplane = plane(w0.inv_w, w1.inv_w);
    let mut vplanes = [[0.0f32; 3]; N];
    for (k, p) in vplanes.iter_mut().enumerate().take(nv) {
        *p = plane(c0.var[k] * w0.inv_w, c1.var[k] * w1.inv_w);
    }
    let yd_max = fb.height as i32 - 1;
    // Flat shading: the leading (colour) varyings are the first vertex's as they are.
    let nflat = st.flat_count(nv);
    let at = |x: i32, y: i32, out: &mut [f32]| {
        let (xf, yf) = (x as f32, (yd_max - y) as f32);
        let ev = |p: &[f32; 3]| fma_f32(p[2], yf, fma_f32(p[1], xf, p[0]));
        out[..nflat].copy_from_slice(&c0.var[..nflat]);
        if nflat < nv {
            let oow = 1.0 / ev(&wplane);
            for (o, p) in out.iter_mut().zip(&vplanes).take(nv).skip(nflat) {
                *o = ev(p) * oow;
            }
        }
    };
    let fb_height = fb.height as i32;
    let mut t = fb.target();
    let p = Pipeline::for_target(st, &t);
    let bound = p.bind_program();
    cov.for_each_pixel(region, |x, y| {
        let (xf, yf) = (x as f32, (yd_max - y) as f32);
        let z = p.depth_fixed(fma_f32(zplane[2], yf, fma_f32(zplane[1], xf, zplane[0])));
        let idx = t.index(x, y);
        p.run(&mut t, idx, z, || {
            let mut var = [0.0f32; N];
            at(x, y, &mut var[..nv]);
            let colors = sh.colors(front_facing, &var[..nv]);
            match &bound {
                Some(b) => p.shade_program(b, colors, &var[..nv], (x, y), fb_height, &at, nv),
                None => p.shade(colors),
            }
        });
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Pixels (GL coords) a width-1 line between GL window points covers on a 16×16 buffer.
    fn pixels(a: (f32, f32), b: (f32, f32), width: f32) -> Vec<(i32, i32)> {
        let (xs, yd) = line_parallelogram(a.0, 16.0 - a.1, b.0, 16.0 - b.1, width).unwrap();
        let ys = yd.map(|y| 15 * 256 - y);
        let (cov, _) = Coverage::new(&xs, &ys).unwrap();
        let mut out = Vec::new();
        cov.for_each_pixel((0, 0, 16, 16), |x, y| out.push((x, y)));
        out
    }

    #[test]
    fn horizontal_line_drops_last_pixel() {
        // mesa-behaviour.md §4.4: (1.5,1.5)→(13.5,1.5) lights x = 1..12.
        let p = pixels((1.5, 1.5), (13.5, 1.5), 1.0);
        assert_eq!(p, (1..=12).map(|x| (x, 1)).collect::<Vec<_>>());
    }

    #[test]
    fn vertical_line_downwards() {
        // A vertical line from y = 8.5 down to 1.5 lights y = 2..8.
        let mut p = pixels((5.5, 8.5), (5.5, 1.5), 1.0);
        p.sort();
        assert_eq!(p, (2..=8).map(|y| (5, y)).collect::<Vec<_>>());
    }
}
