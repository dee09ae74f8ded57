//! Point rasterization (GL 2.1 §3.3) by llvmpipe's rules (mesa-behaviour.md §4.4).
//!
//! llvmpipe's legacy (non-sprite) points, lp_setup_point.c: the size is rounded to an
//! integer (round half down, minimum 1); size 1 lights pixel (floor x, floor y); an odd
//! size is a square centred on the centre of that pixel; an even size a square centred on
//! (floor(x+½), floor(y+½)). Computed in gallium's y-down space on the 1/256 grid
//! (`subpixel_snap` without the half-pixel offset, minus one for the bottom-edge rule).
//! The point is clipped by its centre (§4.1) and then bounded only by the framebuffer and
//! scissor. The colour and depth are the vertex's (a smooth varying goes through llvmpipe's
//! a·(1/w)·(1/(1/w)) round trip in f32).

use crate::clip::point_visible;
use crate::fragment::Pipeline;
use crate::framebuffer::Framebuffer;
use crate::line::util_iround;
use crate::setup::WindowVertex;
use crate::state::{DrawPipelineState, RasterState, Shader, Vertex};

/// The rounded size llvmpipe uses: `max(1, (subpixel_snap(size) + 127) & !255) / 256`.
pub fn point_int_size(size: f32) -> i64 {
    // try_setup_point clamps to LP_MAX_POINT_WIDTH (255) first.
    let size = if size.is_nan() {
        1.0
    } else {
        size.clamp(0.0, 255.0)
    };
    let s = util_iround(size * 256.0);
    (((s + 127) & !255).max(256)) >> 8
}

/// The pixel rectangle (x0, y0, x1, y1), inclusive, in GL window coordinates (y up), that
/// a point at window position (x, y_down) covers; `y_down` is gallium's y-down coordinate
/// and `fb_height` the framebuffer height. None for non-finite input.
pub fn point_rect(
    x: f32,
    y_down: f32,
    size: f32,
    fb_height: usize,
) -> Option<(i64, i64, i64, i64)> {
    if !x.is_finite() || !y_down.is_finite() || x.abs() > 1.0e7 || y_down.abs() > 1.0e7 {
        return None;
    }
    let x0 = util_iround(x * 256.0);
    let y0 = util_iround(y_down * 256.0) - 1; // adj for bottom_edge_rule
    let w = point_int_size(size);
    let (bx, by) = if w == 1 {
        (x0 >> 8, y0 >> 8)
    } else if w & 1 == 1 {
        ((x0 >> 8) - (w - 1) / 2, (y0 >> 8) - (w - 1) / 2)
    } else {
        (((x0 + 128) >> 8) - w / 2, ((y0 + 128) >> 8) - w / 2)
    };
    // y-down rows by..by+w-1 → GL rows.
    let h = fb_height as i64;
    Some((bx, h - 1 - (by + w - 1), bx + w - 1, h - 1 - by))
}

/// Clips (by centre) and rasterizes one point given in clip coordinates.
pub(crate) fn point<const N: usize>(
    fb: &mut Framebuffer,
    st: &RasterState,
    sh: &dyn Shader,
    v: &Vertex<N>,
    ps: &mut DrawPipelineState,
) {
    if !point_visible(v, &st.clip_planes) {
        return;
    }
    let Some(region) = st.draw_region(fb.width, fb.height) else {
        return;
    };
    // The line stipple stage restarts at every point it sees.
    ps.stipple_counter = 0;
    let win = st.to_window(v, fb.height);
    draw_window_point(fb, st, sh, &win, true, region);
}

/// The size of the point at `win`: its own (point parameters' attenuation) or the state's.
#[inline]
fn size_of<const N: usize>(st: &RasterState, win: &WindowVertex<N>) -> f32 {
    match st.point_size_varying {
        Some(k) if k < N => win.var[k],
        _ => st.point_size,
    }
}

/// A point at a window-space vertex after clipping: an ordinary llvmpipe point
/// ([`rasterize_point`]) or, with GL_POINT_SMOOTH, an antialiased one ([`smooth_point`]).
pub fn draw_window_point<const N: usize>(
    fb: &mut Framebuffer,
    st: &RasterState,
    sh: &dyn Shader,
    win: &WindowVertex<N>,
    front_facing: bool,
    region: (i32, i32, i32, i32),
) {
    if st.point_smooth {
        smooth_point(fb, st, sh, win, front_facing, region);
    } else {
        rasterize_point(fb, st, sh, win, front_facing, region);
    }
}

/// An antialiased point as the draw module draws it (draw_pipe_aapoint.c with
/// nir_lower_aapoint_fs): radius r = size/2 for a per-vertex size, else 1 up to size 2 and
/// size/2 above; a square ±r around the centre as the triangles (0, 1, 2), (0, 2, 3) with
/// the coordinates (±1, ±1, k, 1), k = 1 − 2/r + 1/r²; a fragment with s² + t² > 1 is
/// discarded and the others keep their alpha where s² + t² > k and multiply it by
/// (1 − s² − t²)/(1 − k) inside. (Mesa 22.3's lowering has the selection that way round, so
/// the rim is hard and the centre saturates: docs/mesa-findings.md "Smooth points".)
pub fn smooth_point<const N: usize>(
    fb: &mut Framebuffer,
    st: &RasterState,
    sh: &dyn Shader,
    win: &WindowVertex<N>,
    front_facing: bool,
    region: (i32, i32, i32, i32),
) {
    let size = size_of(st, win);
    let r = if st.point_size_varying.is_some() {
        0.5 * size
    } else if size <= 2.0 {
        1.0
    } else {
        0.5 * size
    };
    let k = 1.0 / r;
    let k = 1.0 - 2.0 * k + k * k;
    let h = fb.height as f32;
    let mut q = [*win; 4];
    let corners = [(-r, -r), (r, -r), (r, r), (-r, r)];
    for (v, (dx, dy)) in q.iter_mut().zip(corners) {
        v.x += dx;
        v.y_down += dy;
        v.y = h - v.y_down;
    }
    let aa = [
        [-1.0, -1.0, k, 1.0],
        [1.0, -1.0, k, 1.0],
        [1.0, 1.0, k, 1.0],
        [-1.0, 1.0, k, 1.0],
    ];
    let coverage = |a: [f32; 4]| {
        let (s, t, kk, one) = (a[0], a[1], a[2], a[3]);
        let d = s * s + t * t;
        if one < d {
            return None;
        }
        let cov = (1.0 / (one - kk)) * (one - d);
        Some(if kk >= d { cov } else { one })
    };
    for [i, j, l] in [[0, 1, 2], [0, 2, 3]] {
        crate::line::covered_triangle(
            fb,
            st,
            sh,
            [&q[i], &q[j], &q[l]],
            [aa[i], aa[j], aa[l]],
            front_facing,
            region,
            coverage,
        );
    }
}

/// Rasterizes a point at a window-space vertex (no clipping) within `region`, shading with
/// `front_facing` (true for GL points; the polygon's facing in GL_POINT polygon mode).
pub fn rasterize_point<const N: usize>(
    fb: &mut Framebuffer,
    st: &RasterState,
    sh: &dyn Shader,
    win: &WindowVertex<N>,
    front_facing: bool,
    region: (i32, i32, i32, i32),
) {
    let y_down = win.y_down;
    let size = size_of(st, win);
    let Some((x0, y0, x1, y1)) = point_rect(win.x, y_down, size, fb.height) else {
        return;
    };
    let x0 = x0.max(region.0 as i64);
    let y0 = y0.max(region.1 as i64);
    let x1 = x1.min(region.2 as i64 - 1);
    let y1 = y1.min(region.3 as i64 - 1);
    if x0 > x1 || y0 > y1 {
        return;
    }
    let fb_height = fb.height as i32;
    let mut t = fb.target();
    let p = Pipeline::for_target(st, &t);
    let nv = st.num_varyings.min(N);
    let z = p.depth_fixed(win.z);
    // lp_setup_point.c point_persp_coeff: a perspective varying is stored as a·(1/w) and the
    // fragment shader multiplies by 1/(1/w), in f32; flat varyings are used as they are.
    let mut var = win.var;
    let oow = 1.0 / win.inv_w;
    for a in var.iter_mut().take(nv).skip(st.flat_count(nv)) {
        *a = (*a * win.inv_w) * oow;
    }
    // A point's varyings are the same at every pixel (its texture coordinates too: their
    // derivatives are 0).
    let at = |_: i32, _: i32, out: &mut [f32]| out[..nv].copy_from_slice(&var[..nv]);
    let bound = p.bind_program();
    let mut shaded = None;
    for y in y0..=y1 {
        for x in x0..=x1 {
            let idx = t.index(x as i32, y as i32);
            p.run(&mut t, idx, z, || {
                let colors = sh.colors(front_facing, &var[..nv]);
                let (x, y) = (x as i32, y as i32);
                match &bound {
                    Some(b) => p.shade_program(b, colors, &var[..nv], (x, y), fb_height, &at, nv),
                    None => *shaded.get_or_insert_with(|| p.shade(colors)),
                }
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn size_rounding() {
        assert_eq!(point_int_size(0.1), 1);
        assert_eq!(point_int_size(1.0), 1);
        assert_eq!(point_int_size(1.5), 1);
        assert_eq!(point_int_size(1.51), 2);
        assert_eq!(point_int_size(2.5), 2);
        assert_eq!(point_int_size(3.0), 3);
    }

    // Window (x, y) in GL coordinates on a 16-row framebuffer.
    fn rect(x: f32, y: f32, size: f32) -> (i64, i64, i64, i64) {
        point_rect(x, 16.0 - y, size, 16).unwrap()
    }

    #[test]
    fn llvmpipe_examples() {
        // mesa-behaviour.md §4.4 and exp_raster 7a/7b.
        assert_eq!(rect(8.0, 3.0, 2.0), (7, 2, 8, 3));
        assert_eq!(rect(12.5, 3.5, 3.0), (11, 2, 13, 4));
        assert_eq!(rect(3.5, 3.5, 2.0), (3, 3, 4, 4));
        assert_eq!(rect(3.0, 3.0, 1.0), (3, 3, 3, 3));
        assert_eq!(rect(7.99, 3.01, 1.0), (7, 3, 7, 3));
        assert_eq!(rect(11.5, 3.5, 1.0), (11, 3, 11, 3));
    }
}
