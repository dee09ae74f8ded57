//! One triangle drawn on its own (outside a queued batch), in any polygon mode: without the
//! draw module's pipeline it is clipped, set up and rasterized; through it (unfilled modes
//! GL 2.1 §3.5.4, polygon stipple, polygon offset or two-sided colours under
//! [`RasterState::uses_draw_pipeline`]) it follows gallium draw's stages: clip → cull →
//! two-side → offset → unfilled → llvmpipe's set-up.

use super::{Band, Rasterizer};
use crate::clip::{clip_triangle_edges, MAX_CLIPPED_VERTICES};
use crate::framebuffer::Framebuffer;
use crate::line::draw_window_line;
use crate::point::draw_window_point;
use crate::setup::{clip_and_set_up, is_culled, vertex_offset, TriangleSetup, WindowVertex};
use crate::state::{CullFace, DrawPipelineState, PolygonMode, RasterState, Shader, Vertex};

/// Clips, culls and rasterizes one triangle given in clip coordinates, with edge flags for
/// glPolygonMode GL_LINE/GL_POINT: `edges[i]` says whether the edge from v[i] to
/// v[(i+1) % 3] is a boundary edge to draw (the caller folds glEdgeFlag and the internal
/// edges of quads and polygons into it). Filled polygons ignore it. `reset`: the primitive
/// restarts the line stipple (draw_decompose_tmp.h's DRAW_PIPE_RESET_STIPPLE: every
/// triangle, the first of a quad, the first of a polygon); `ps` is the pipeline state of the
/// draw.
///
/// Through the draw module each triangle handed on by the clipper is culled and given its
/// facing by the f32 determinant of its y-down window coordinates (draw_pipe_cull.c — not
/// the snapped area the rasterizer's set-up uses; a zero determinant is a back face for
/// culling), offset per vertex (draw_pipe_offset.c) and then, in draw_pipe_unfilled.c's
/// order, draws its flagged edges as lines (v2→v0, v0→v1, v1→v2) or its flagged vertices as
/// points (v0, v1, v2) without further clipping, or is filled by llvmpipe's set-up (which
/// culls again by its snapped area) with the polygon stipple.
pub(crate) fn triangle_edges<const N: usize>(
    fb: &mut Framebuffer,
    st: &RasterState,
    sh: &dyn Shader,
    v: [&Vertex<N>; 3],
    edges: [bool; 3],
    ps: &mut DrawPipelineState,
    reset: bool,
) {
    let height = fb.height;
    let Some(r) = Rasterizer::new(st, sh, &fb.target(), height) else {
        return;
    };
    if !st.triangles_through_draw() {
        let mut band = Band::new(fb.target(), &r);
        clip_and_set_up(st, height, v, |s| r.draw_setup(&mut band, &s));
        return;
    }
    if st.cull == Some(CullFace::FrontAndBack) {
        return;
    }
    let region = r.region;
    let nv = st.num_varyings.min(N);
    let Some(poly) = clip_triangle_edges(v, nv, edges, &st.clip_planes) else {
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
    let (mut last_tri_was_null, mut tri_was_not_null) = (false, false);
    for (t, [a, b, c]) in poly.fan_indices().enumerate() {
        // draw_pipe_clip.c emit_poly with the first-vertex convention: (v0, v[i-1], v[i]).
        let [a, b, c] = if poly.clipped && st.provoking_first {
            [c, a, b]
        } else {
            [a, b, c]
        };
        let mut tri = [w[a], w[b], w[c]];
        // Edge flags per header edge: FLAG_0 = v0→v1, FLAG_1 = v1→v2, FLAG_2 = v2→v0.
        let (flags, reset) = if !poly.clipped {
            ([poly.edge[0], poly.edge[1], poly.edge[2]], reset)
        } else {
            // draw_pipe_clip.c emit_poly, last-vertex convention: header (inlist[i-1],
            // inlist[i], inlist[0]); FLAG_0 is the polygon edge i-1 → i, FLAG_1 the closing
            // edge n-1 → 0 on the last triangle, FLAG_2 the edge 0 → 1 on the first, which
            // also restarts the line stipple. Null triangles after a non-null one, or after
            // another null one, are skipped.
            let tri_null = is_tri_null([&tri[0], &tri[1], &tri[2]]);
            if (tri_was_not_null || last_tri_was_null) && tri_null {
                last_tri_was_null = tri_null;
                continue;
            }
            last_tri_was_null = tri_null;
            tri_was_not_null |= !tri_null;
            let i = t + 2;
            let (first, middle, last) = (
                t == 0 && poly.edge[0],
                poly.edge[i - 1],
                i == n - 1 && poly.edge[i],
            );
            // With the first-vertex convention FLAG_0 is the edge 0 → 1 (first triangle),
            // FLAG_1 the polygon edge i-1 → i, FLAG_2 the closing edge.
            let flags = if st.provoking_first {
                [first, middle, last]
            } else {
                [middle, last, first]
            };
            (flags, t == 0)
        };
        let vflag = [
            poly.vertex_edge[a],
            poly.vertex_edge[b],
            poly.vertex_edge[c],
        ];
        // det < 0 is counter-clockwise in GL window coordinates.
        let det = window_det([&tri[0], &tri[1], &tri[2]]);
        if !det.is_finite() {
            continue;
        }
        // draw_pipe_cull.c: a zero determinant is a back face.
        let cull_front = det != 0.0 && (det < 0.0) == st.front_ccw;
        if is_culled(st.cull, cull_front) {
            continue;
        }
        // The unfilled and offset stages' facing (det ≥ 0 is clockwise), and the two-side
        // stage's (back colours only where det has the back faces' sign).
        let front = (det < 0.0) == st.front_ccw;
        let colour_front = if st.front_ccw { det <= 0.0 } else { det >= 0.0 };
        let mode = st.polygon_mode[if front { 0 } else { 1 }];
        if st.polygon_offset.any() {
            let on = *ps
                .offset
                .get_or_insert_with(|| st.polygon_offset.applies(mode));
            let o = &st.polygon_offset;
            let (factor, units) = if on { (o.factor, o.units) } else { (0.0, 0.0) };
            let zo = vertex_offset([&tri[0].pos(), &tri[1].pos(), &tri[2].pos()], factor, units);
            for v in tri.iter_mut() {
                v.z = saturate(v.z + zo);
            }
        }
        let tri = [&tri[0], &tri[1], &tri[2]];
        match mode {
            PolygonMode::Fill => {
                // The line stipple stage restarts at every triangle it sees.
                ps.stipple_counter = 0;
                let s = TriangleSetup::new(tri, st.front_ccw, nv, height, st.flat_count(nv));
                if let Some(mut s) = s {
                    if !is_culled(st.cull, s.front_facing) {
                        s.front_facing = colour_front;
                        r.draw_setup(&mut Band::new(fb.target(), &r), &s);
                    }
                }
            }
            // draw_pipe_unfilled.c: lines v2→v0, v0→v1, v1→v2; points v0, v1, v2; each when
            // its header flag and the starting vertex's edge flag are set (a vertex where the
            // polygon leaves the view volume has its flag cleared, hiding the edge along the
            // frustum plane).
            PolygonMode::Line => {
                if reset {
                    ps.stipple_counter = 0;
                }
                for e in [2usize, 0, 1] {
                    if flags[e] && vflag[e] {
                        let (p, q) = (tri[e], tri[(e + 1) % 3]);
                        draw_window_line(fb, st, sh, [p, q], colour_front, region, ps);
                    }
                }
            }
            PolygonMode::Point => {
                ps.stipple_counter = 0;
                for k in 0..3 {
                    if flags[k] && vflag[k] {
                        draw_window_point(fb, st, sh, tri[k], colour_front, region);
                    }
                }
            }
        }
    }
}

/// gallium's SATURATE: [0, 1], NaN kept.
#[inline]
fn saturate(x: f32) -> f32 {
    x.clamp(0.0, 1.0)
}

/// draw_pipe_cull.c's determinant of y-down window positions (< 0: counter-clockwise in GL
/// window coordinates).
fn window_det<const N: usize>(t: [&WindowVertex<N>; 3]) -> f32 {
    let ex = t[0].x - t[2].x;
    let ey = t[0].y_down - t[2].y_down;
    let fx = t[1].x - t[2].x;
    let fy = t[1].y_down - t[2].y_down;
    ex * fy - ey * fx
}

/// draw_pipe_clip.c `is_tri_null`: the 3-D cross product of the window-space edges is zero.
fn is_tri_null<const N: usize>(t: [&WindowVertex<N>; 3]) -> bool {
    let (x1, y1, z1) = (t[1].x - t[0].x, t[1].y_down - t[0].y_down, t[1].z - t[0].z);
    let (x2, y2, z2) = (t[2].x - t[0].x, t[2].y_down - t[0].y_down, t[2].z - t[0].z);
    let vx = y1 * z2 - z1 * y2;
    let vy = x1 * z2 - z1 * x2;
    let vz = x1 * y2 - y1 * x2;
    vx * vx + vy * vy + vz * vz == 0.0
}
