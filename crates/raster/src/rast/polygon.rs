//! One triangle drawn on its own (outside a queued batch), in any polygon mode: filled, it is
//! clipped, set up and rasterized; in GL_LINE / GL_POINT mode (GL 2.1 §3.5.4) it follows
//! gallium draw's pipeline (draw_pipe_clip.c → cull → unfilled).

use super::{Band, Rasterizer};
use crate::clip::{clip_triangle_edges, MAX_CLIPPED_VERTICES};
use crate::framebuffer::Framebuffer;
use crate::line::rasterize_line;
use crate::point::rasterize_point;
use crate::setup::{clip_and_set_up, is_culled, TriangleSetup, WindowVertex};
use crate::state::{CullFace, PolygonMode, RasterState, Shader, Vertex};

/// Clips, culls and rasterizes one triangle given in clip coordinates, with edge flags for glPolygonMode GL_LINE/GL_POINT: `edges[i]` says
/// whether the edge from v[i] to v[(i+1) % 3] is a boundary edge to draw (the caller folds
/// glEdgeFlag and the internal edges of quads and polygons into it). Filled polygons ignore
/// it.
///
/// Unfilled polygons: each triangle handed on by the clipper is culled and given its facing
/// by the f32 determinant of its y-down window coordinates (draw_pipe_cull.c — not the
/// snapped area the rasterizer's set-up uses), and then, in draw_pipe_unfilled.c's order,
/// draws its flagged edges as lines (v2→v0, v0→v1, v1→v2 for an unclipped triangle) or its
/// flagged vertices as points (v0, v1, v2), through the llvmpipe line and point rules without
/// further clipping.
pub(crate) fn triangle_edges<const N: usize>(
    fb: &mut Framebuffer,
    st: &RasterState,
    sh: &dyn Shader,
    v: [&Vertex<N>; 3],
    edges: [bool; 3],
) {
    let height = fb.height;
    let Some(r) = Rasterizer::new(st, sh, &fb.target(), height) else {
        return;
    };
    if st.polygon_mode == [PolygonMode::Fill; 2] {
        let mut band = Band::new(fb.target(), &r);
        clip_and_set_up(st, height, v, |s| r.draw_setup(&mut band, &s));
        return;
    }
    if st.cull == Some(CullFace::FrontAndBack) {
        return;
    }
    let region = r.region;
    let nv = st.num_varyings.min(N);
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
        // det < 0 is counter-clockwise in GL window coordinates; det = 0 counts as clockwise
        // and is not culled (Mesa draws such slivers in GL_LINE mode).
        let det = window_det(tri);
        if !det.is_finite() {
            continue;
        }
        let front = (det < 0.0) == st.front_ccw;
        if det != 0.0 && is_culled(st.cull, front) {
            continue;
        }
        match st.polygon_mode[if front { 0 } else { 1 }] {
            PolygonMode::Fill => {
                let s = TriangleSetup::new(tri, st.front_ccw, nv, height, st.flat_count(nv));
                if let Some(s) = s {
                    if !is_culled(st.cull, s.front_facing) {
                        r.draw_setup(&mut Band::new(fb.target(), &r), &s);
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
