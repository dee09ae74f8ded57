//! Homogeneous clipping against the six frustum planes and the user clip planes (GL 2.1
//! §2.12), no guard band.
//!
//! Follows gallium's draw_pipe_clip.c as mesa-behaviour.md §4.1 describes it: Sutherland–
//! Hodgman against the planes in draw's order (w−x, w+x, w−y, w+y, w+z, w−z), a new vertex
//! computed from whichever end is nearer the plane (`near + t·(far − near)`,
//! `t = dp_near / (dp_near − dp_far)`; §4.1 gives the inside-vertex form, which Mesa 22.3
//! uses only when the inside end is nearer or on ties), every varying interpolated in clip
//! space (which is
//! perspective-correct), NaN/∞ distances discard the primitive. Lines clip parametrically
//! from both ends; points are kept or dropped by their centre. The enabled user planes come
//! after the frustum planes as planes 6 + i, with the same clipper (draw_pipe_clip.c's
//! `ffs(clipmask)` order); an edge created along a user plane is drawn by unfilled polygon
//! modes, one along a frustum plane is not.

use crate::convert::fma_f32;
use crate::state::{UserClipPlanes, Vertex, MAX_USER_CLIP_PLANES, MAX_VARYINGS};

/// The clip planes as (a, b, c, d) on (x, y, z, w), in gallium draw's order
/// (draw_context.c: plane 4 is z ≥ −w, plane 5 z ≤ w).
pub const CLIP_PLANES: [[f32; 4]; 6] = [
    [-1.0, 0.0, 0.0, 1.0],
    [1.0, 0.0, 0.0, 1.0],
    [0.0, -1.0, 0.0, 1.0],
    [0.0, 1.0, 0.0, 1.0],
    [0.0, 0.0, 1.0, 1.0],
    [0.0, 0.0, -1.0, 1.0],
];

/// Most vertices a triangle can have after clipping against the six frustum planes and
/// every user plane.
pub const MAX_CLIPPED_VERTICES: usize = 3 + 6 + MAX_USER_CLIP_PLANES;

/// Signed distance of `c` to plane `p` (0–5: [`CLIP_PLANES`], 6 + i: user plane i) as
/// draw's dot4 computes it in f32, unfused.
#[inline]
pub fn plane_distance(c: &[f32; 4], p: usize, user: &UserClipPlanes) -> f32 {
    let q = if p < 6 {
        &CLIP_PLANES[p]
    } else {
        &user.planes[p - 6]
    };
    c[0] * q[0] + c[1] * q[1] + c[2] * q[2] + c[3] * q[3]
}

/// The user-plane bits (6 + i) of [`clip_mask`]: draw's vertex stage evaluates each enabled
/// plane as `fma(p3, w, fma(p2, z, fma(p1, y, p0·x)))` and sets the bit when `0 > s`
/// (draw_llvm.c `generate_clipmask`).
#[inline]
pub fn user_clip_mask(c: &[f32; 4], user: &UserClipPlanes) -> u32 {
    let mut m = 0;
    let mut bits = user.enabled;
    while bits != 0 {
        let i = bits.trailing_zeros() as usize;
        bits &= bits - 1;
        let p = &user.planes[i];
        let s = fma_f32(
            p[3],
            c[3],
            fma_f32(p[2], c[2], fma_f32(p[1], c[1], p[0] * c[0])),
        );
        m |= ((0.0 > s) as u32) << (6 + i);
    }
    m
}

/// The view-volume outcodes of a clip-space position (GL 2.1 §2.12), as draw's vertex stage
/// computes them (draw_llvm.c `generate_clipmask`): bit p set when the position is outside
/// plane p of [`CLIP_PLANES`] (w − x < 0, x + w < 0, w − y < 0, y + w < 0, z + w < 0,
/// w − z < 0, the draw module's x > w … z > w), and bit 6 + i when it is outside enabled
/// user plane i ([`user_clip_mask`]). The comparisons are ordered: a NaN coordinate sets no
/// bit, and its primitives are dropped later (no snapped position, or the clipper's NaN
/// rule). This is the one test of "outside the view volume": the clipper, the rasterizer's
/// prepared vertices and the `gl` crate's choice of Mesa's draw path all use it.
#[inline]
pub fn clip_mask(c: &[f32; 4], user: &UserClipPlanes) -> u32 {
    let [x, y, z, w] = *c;
    // The planes' distances (plane_distance for finite values), compared ordered.
    let d = [w - x, x + w, w - y, y + w, z + w, w - z];
    let mut m = 0;
    for (p, &dp) in d.iter().enumerate() {
        m |= ((dp < 0.0) as u32) << p;
    }
    if user.enabled != 0 {
        m |= user_clip_mask(c, user);
    }
    m
}

/// `a + t·(b − a)` on clip position and the first `nv` varyings (draw's LINTERP).
#[inline]
fn lerp_vertex<const N: usize>(a: &Vertex<N>, b: &Vertex<N>, t: f32, nv: usize) -> Vertex<N> {
    let mut out = Vertex {
        clip: [0.0; 4],
        var: [0.0; N],
    };
    for k in 0..4 {
        out.clip[k] = a.clip[k] + t * (b.clip[k] - a.clip[k]);
    }
    for k in 0..nv.min(N) {
        out.var[k] = a.var[k] + t * (b.var[k] - a.var[k]);
    }
    out
}

/// A clipped convex polygon (at most [`MAX_CLIPPED_VERTICES`] vertices).
#[derive(Clone, Debug)]
pub struct ClippedPolygon<const N: usize = MAX_VARYINGS> {
    pub verts: [Vertex<N>; MAX_CLIPPED_VERTICES],
    pub len: usize,
    /// False when no vertex was outside: the triangle is passed on as given.
    pub clipped: bool,
    /// Which vertices the clipper created (their window coordinates come from
    /// draw_pipe_clip.c's unfused C viewport transform).
    pub generated: [bool; MAX_CLIPPED_VERTICES],
    /// Edge flag of the edge starting at each vertex (draw_pipe_clip.c `inEdges`).
    pub edge: [bool; MAX_CLIPPED_VERTICES],
    /// Per-vertex edge flag (`vertex_header::edgeflag`): false for a vertex where the
    /// polygon leaves the view volume, so the edge along the clip plane is not drawn.
    pub vertex_edge: [bool; MAX_CLIPPED_VERTICES],
}

impl<const N: usize> ClippedPolygon<N> {
    pub fn as_slice(&self) -> &[Vertex<N>] {
        &self.verts[..self.len]
    }

    /// The triangles of the polygon as draw's clip stage passes them on: an unclipped
    /// triangle unchanged, a clipped polygon as emit_poly's fan for the last-vertex
    /// provoking convention, `(v[i−1], v[i], v[0])` for i = 2..n. (The order decides
    /// llvmpipe's float set-up, e.g. the depth plane.)
    pub fn fan(&self) -> impl Iterator<Item = [&Vertex<N>; 3]> + '_ {
        self.fan_indices()
            .map(move |[a, b, c]| [&self.verts[a], &self.verts[b], &self.verts[c]])
    }

    /// [`ClippedPolygon::fan`] as vertex indices.
    pub fn fan_indices(&self) -> impl Iterator<Item = [usize; 3]> + '_ {
        let unclipped = !self.clipped;
        (2..self.len).map(move |i| if unclipped { [0, 1, 2] } else { [i - 1, i, 0] })
    }
}

/// Clips a triangle. Returns None when it is entirely outside or a distance is NaN/∞;
/// an unclipped triangle comes back as its three vertices unchanged. `nv` varyings are
/// interpolated.
pub fn clip_triangle<const N: usize>(
    v: [&Vertex<N>; 3],
    nv: usize,
    user: &UserClipPlanes,
) -> Option<ClippedPolygon<N>> {
    clip_triangle_edges(v, nv, [true; 3], user)
}

/// [`clip_triangle`] carrying edge flags (`edges[i]`: the edge from v[i] to v[i+1 mod 3])
/// through the clipper as draw_pipe_clip.c does, for glPolygonMode.
pub fn clip_triangle_edges<const N: usize>(
    v: [&Vertex<N>; 3],
    nv: usize,
    edges: [bool; 3],
    user: &UserClipPlanes,
) -> Option<ClippedPolygon<N>> {
    let masks = [
        clip_mask(&v[0].clip, user),
        clip_mask(&v[1].clip, user),
        clip_mask(&v[2].clip, user),
    ];
    if masks[0] & masks[1] & masks[2] != 0 {
        // Outside one plane with every vertex (before the polygon is built).
        return None;
    }
    let mut poly = ClippedPolygon {
        verts: [Vertex::default(); MAX_CLIPPED_VERTICES],
        len: 3,
        clipped: false,
        generated: [false; MAX_CLIPPED_VERTICES],
        edge: [true; MAX_CLIPPED_VERTICES],
        vertex_edge: [true; MAX_CLIPPED_VERTICES],
    };
    poly.edge[..3].copy_from_slice(&edges);
    poly.verts[0] = *v[0];
    poly.verts[1] = *v[1];
    poly.verts[2] = *v[2];
    let any = masks[0] | masks[1] | masks[2];
    if any == 0 {
        return Some(poly);
    }
    poly.clipped = true;
    let mut scratch = [Vertex::default(); MAX_CLIPPED_VERTICES + 1];
    let mut scratch_gen = [false; MAX_CLIPPED_VERTICES + 1];
    let mut scratch_edge = [true; MAX_CLIPPED_VERTICES + 1];
    let mut scratch_vedge = [true; MAX_CLIPPED_VERTICES + 1];
    for p in 0..6 + MAX_USER_CLIP_PLANES {
        if any & (1 << p) == 0 {
            continue;
        }
        if poly.len < 3 {
            return None;
        }
        let n = poly.len;
        let mut out = 0usize;
        let mut prev = poly.verts[0];
        let mut prev_gen = poly.generated[0];
        let (mut prev_edge, mut prev_vedge) = (poly.edge[0], poly.vertex_edge[0]);
        let mut dp_prev = plane_distance(&prev.clip, p, user);
        if !dp_prev.is_finite() {
            return None;
        }
        for i in 1..=n {
            let cur = poly.verts[i % n];
            let cur_gen = poly.generated[i % n];
            let (cur_edge, cur_vedge) = (poly.edge[i % n], poly.vertex_edge[i % n]);
            let dp = plane_distance(&cur.clip, p, user);
            if !dp.is_finite() {
                return None;
            }
            if dp_prev >= 0.0 {
                scratch[out] = prev;
                scratch_gen[out] = prev_gen;
                scratch_edge[out] = prev_edge;
                scratch_vedge[out] = prev_vedge;
                out += 1;
            }
            if (dp_prev >= 0.0) != (dp >= 0.0) {
                // From the vertex nearer the plane (draw_pipe_clip.c do_clip_tri in 22.3:
                // `-dp < dp_prev`); ties from the inside one. Matching Mesa's depth values
                // on near/far-clipped triangles needs exactly this (tests/mesa_fixture.rs);
                // mesa-behaviour.md §4.1 says "from the inside vertex", which is the tie case.
                let (inside, outside, d_in, d_out) = if dp_prev >= 0.0 {
                    (&prev, &cur, dp_prev, dp)
                } else {
                    (&cur, &prev, dp, dp_prev)
                };
                scratch[out] = if -d_out < d_in {
                    lerp_vertex(outside, inside, d_out / (d_out - d_in), nv)
                } else {
                    lerp_vertex(inside, outside, d_in / (d_in - d_out), nv)
                };
                scratch_gen[out] = true;
                // Going out: an edge along a user plane is drawn, none along a frustum
                // plane; coming in: the previous vertex's flags.
                let (e, ve) = match (dp < 0.0, p >= 6) {
                    (true, true) => (true, true),
                    (true, false) => (prev_edge, false),
                    (false, _) => (prev_edge, prev_vedge),
                };
                scratch_edge[out] = e;
                scratch_vedge[out] = ve;
                out += 1;
            }
            prev = cur;
            prev_gen = cur_gen;
            prev_edge = cur_edge;
            prev_vedge = cur_vedge;
            dp_prev = dp;
        }
        if out > MAX_CLIPPED_VERTICES {
            return None;
        }
        poly.verts[..out].copy_from_slice(&scratch[..out]);
        poly.generated[..out].copy_from_slice(&scratch_gen[..out]);
        poly.edge[..out].copy_from_slice(&scratch_edge[..out]);
        poly.vertex_edge[..out].copy_from_slice(&scratch_vedge[..out]);
        poly.len = out;
    }
    (poly.len >= 3).then_some(poly)
}

/// Clips a line segment (draw_pipe_clip.c do_clip_line): the parameters t0 (from v0) and
/// t1 (from v1) are the largest over the planes each end is outside of; the segment is
/// dropped when t0 + t1 ≥ 1. A clipped end becomes `v_end + t·(v_other − v_end)`.
pub fn clip_line<const N: usize>(
    v: [&Vertex<N>; 2],
    nv: usize,
    user: &UserClipPlanes,
) -> Option<[Vertex<N>; 2]> {
    clip_line_generated(v, nv, user).map(|(l, _)| l)
}

/// [`clip_line`], also saying which end the clipper moved.
pub fn clip_line_generated<const N: usize>(
    v: [&Vertex<N>; 2],
    nv: usize,
    user: &UserClipPlanes,
) -> Option<([Vertex<N>; 2], [bool; 2])> {
    let m0 = clip_mask(&v[0].clip, user);
    let m1 = clip_mask(&v[1].clip, user);
    if m0 | m1 == 0 {
        return Some(([*v[0], *v[1]], [false, false]));
    }
    if m0 & m1 != 0 {
        return None;
    }
    let (mut t0, mut t1) = (0.0f32, 0.0f32);
    for p in 0..6 + MAX_USER_CLIP_PLANES {
        if (m0 | m1) & (1 << p) == 0 {
            continue;
        }
        let dp0 = plane_distance(&v[0].clip, p, user);
        let dp1 = plane_distance(&v[1].clip, p, user);
        if !dp0.is_finite() || !dp1.is_finite() {
            return None;
        }
        if dp1 < 0.0 {
            t1 = t1.max(dp1 / (dp1 - dp0));
        }
        if dp0 < 0.0 {
            t0 = t0.max(dp0 / (dp0 - dp1));
        }
        if t0 + t1 >= 1.0 {
            return None;
        }
    }
    let a = if m0 != 0 {
        lerp_vertex(v[0], v[1], t0, nv)
    } else {
        *v[0]
    };
    let b = if m1 != 0 {
        lerp_vertex(v[1], v[0], t1, nv)
    } else {
        *v[1]
    };
    Some(([a, b], [m0 != 0, m1 != 0]))
}

/// A point survives clipping when its centre is inside all six planes and the enabled user
/// planes (mesa-behaviour.md §4.1: points are clipped by their centre).
pub fn point_visible<const N: usize>(v: &Vertex<N>, user: &UserClipPlanes) -> bool {
    v.clip.iter().all(|c| c.is_finite()) && clip_mask(&v.clip, user) == 0
}

#[cfg(test)]
mod tests {
    use super::*;

    const N0: UserClipPlanes = UserClipPlanes::NONE;

    #[test]
    fn user_planes_clip_after_the_frustum() {
        // x >= 0 as user plane 2 cuts (-0.5,0) (0.5,0) (0.25,0.5) at (0,0) and (0,1/3); the
        // edge along x = 0 starts at the vertex where the polygon leaves, and is drawn in
        // unfilled modes.
        let mut user = UserClipPlanes::NONE;
        user.planes[2] = [1.0, 0.0, 0.0, 0.0];
        user.enabled = 1 << 2;
        let a = vtx(-0.5, 0.0, 0.0, 1.0, 0.0);
        let b = vtx(0.5, 0.0, 0.0, 1.0, 1.0);
        let c = vtx(0.25, 0.5, 0.0, 1.0, 0.5);
        assert_eq!(clip_mask(&a.clip, &user), 1 << 8);
        assert_eq!(clip_mask(&b.clip, &user), 0);
        let p = clip_triangle([&a, &b, &c], 1, &user).unwrap();
        assert_eq!(p.len, 4);
        let v = p.as_slice();
        assert_eq!(v[0].clip, [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(v[0].var[0], 0.5);
        assert_eq!((v[1].clip, v[2].clip), (b.clip, c.clip));
        assert_eq!(v[3].clip[0], 0.0);
        assert!(p.edge[..4].iter().all(|&e| e));
        assert!(p.vertex_edge[..4].iter().all(|&e| e));
        // The right frustum plane instead: the new vertex where it leaves hides its edge.
        let d = vtx(1.5, 0.0, 0.0, 1.0, 0.0);
        let p = clip_triangle([&c, &a, &d], 1, &N0).unwrap();
        assert_eq!(p.vertex_edge[..p.len].iter().filter(|&&e| !e).count(), 1);
        // A point exactly on the plane is kept (0 > s is false).
        assert!(point_visible(&vtx(0.0, 0.2, 0.0, 1.0, 0.0), &user));
        assert!(!point_visible(&vtx(-1e-6, 0.2, 0.0, 1.0, 0.0), &user));
        let [q, _] = clip_line([&a, &b], 1, &user).unwrap();
        assert_eq!(q.clip[0], 0.0);
    }

    fn vtx(x: f32, y: f32, z: f32, w: f32, c: f32) -> Vertex {
        let mut v = Vertex {
            clip: [x, y, z, w],
            ..Default::default()
        };
        v.var[0] = c;
        v
    }

    #[test]
    fn inside_triangle_is_unchanged() {
        let a = vtx(0.0, 0.0, 0.0, 1.0, 0.0);
        let b = vtx(0.5, 0.0, 0.0, 1.0, 1.0);
        let c = vtx(0.0, 0.5, 0.0, 1.0, 0.5);
        let p = clip_triangle([&a, &b, &c], 1, &UserClipPlanes::NONE).unwrap();
        assert_eq!(p.as_slice(), &[a, b, c]);
    }

    #[test]
    fn fully_outside_is_dropped() {
        let a = vtx(2.0, 0.0, 0.0, 1.0, 0.0);
        let b = vtx(3.0, 0.0, 0.0, 1.0, 0.0);
        let c = vtx(2.0, 0.5, 0.0, 1.0, 0.0);
        assert!(clip_triangle([&a, &b, &c], 1, &UserClipPlanes::NONE).is_none());
    }

    #[test]
    fn one_vertex_past_right_plane_gives_quad() {
        // (0,0) (2,0) (0,1): the x = 1 plane cuts edges v0-v1 at (1,0) and v1-v2 at (1,0.5).
        let a = vtx(0.0, 0.0, 0.0, 1.0, 0.0);
        let b = vtx(2.0, 0.0, 0.0, 1.0, 1.0);
        let c = vtx(0.0, 1.0, 0.0, 1.0, 0.0);
        let p = clip_triangle([&a, &b, &c], 1, &UserClipPlanes::NONE).unwrap();
        assert_eq!(p.len, 4);
        let v = p.as_slice();
        assert_eq!(v[0].clip, [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(v[1].clip, [1.0, 0.0, 0.0, 1.0]);
        assert_eq!(v[1].var[0], 0.5);
        assert_eq!(v[2].clip, [1.0, 0.5, 0.0, 1.0]);
        assert_eq!(v[2].var[0], 0.5);
        assert_eq!(v[3].clip, [0.0, 1.0, 0.0, 1.0]);
        // Fan from the first vertex, provoking-last order.
        let tris: Vec<_> = p.fan().map(|t| [t[0].clip, t[1].clip, t[2].clip]).collect();
        assert_eq!(tris.len(), 2);
        assert_eq!(tris[0], [v[1].clip, v[2].clip, v[0].clip]);
        assert_eq!(tris[1], [v[2].clip, v[3].clip, v[0].clip]);
    }

    #[test]
    fn near_plane_interpolates_in_clip_space() {
        // An edge from w=1 (z=0) to w=3 with z = -5 crosses z = -w where z + w = 0.
        let a = vtx(0.0, 0.0, 0.0, 1.0, 0.0);
        let b = vtx(0.0, 0.0, -5.0, 3.0, 1.0);
        let c = vtx(0.5, 0.0, 0.0, 1.0, 0.0);
        let p = clip_triangle([&a, &b, &c], 1, &UserClipPlanes::NONE).unwrap();
        // dp(a) = 1, dp(b) = -2 → t = 1/3 from a.
        let nv = p.as_slice().iter().find(|v| v.var[0] > 0.0).unwrap();
        assert!((nv.var[0] - 1.0 / 3.0).abs() < 1e-6);
        assert!((nv.clip[2] + nv.clip[3]).abs() < 1e-6);
    }

    #[test]
    fn line_clipping() {
        let a = vtx(-3.0, 0.0, 0.0, 1.0, 0.0);
        let b = vtx(1.0, 0.0, 0.0, 1.0, 1.0);
        let [p, q] = clip_line([&a, &b], 1, &UserClipPlanes::NONE).unwrap();
        assert_eq!(p.clip[0], -1.0);
        assert_eq!(p.var[0], 0.5);
        assert_eq!(q, b);
        let c = vtx(-3.0, 0.0, 0.0, 1.0, 0.0);
        let d = vtx(-2.0, 5.0, 0.0, 1.0, 0.0);
        assert!(clip_line([&c, &d], 1, &UserClipPlanes::NONE).is_none());
    }

    #[test]
    fn points_by_centre() {
        assert!(point_visible(&vtx(1.0, -1.0, 0.0, 1.0, 0.0), &N0));
        assert!(!point_visible(&vtx(1.0001, 0.0, 0.0, 1.0, 0.0), &N0));
        assert!(!point_visible(&vtx(0.0, 0.0, 0.0, -1.0, 0.0), &N0));
        assert!(!point_visible(&vtx(f32::NAN, 0.0, 0.0, 1.0, 0.0), &N0));
    }
}
