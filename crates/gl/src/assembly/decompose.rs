//! Primitive decomposition (GL 2.1 §2.6.1, table 2.12): the ten primitive types as points,
//! lines and triangles, with the provoking vertex and llvmpipe's quad and polygon splits
//! (mesa-behaviour.md §4.1).

use raster::schedule::IndexedTriangle;
use raster::setup::{PreparedVertex, Preparer};
use raster::{Vertex, WideVertex};

use crate::enums::*;
use crate::tnl::VertexAttribs;
use crate::types::*;

/// Which entry point issued the vertices: llvmpipe splits quads differently per path.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum DrawPath {
    /// glBegin/glEnd and glDrawArrays.
    Sequential,
    /// glDrawElements (and display lists in Mesa).
    Indexed,
}

/// A primitive being assembled between glBegin and glEnd.
#[derive(Clone, Debug)]
pub(crate) struct Primitive {
    pub mode: GLenum,
    pub vertices: Verts,
    /// glEdgeFlag of each vertex (empty: all true), for glPolygonMode GL_LINE / GL_POINT;
    /// kept only when the mode [`takes_edge_flags`].
    pub edge_flags: Vec<bool>,
    /// Vertices not yet transformed and lit, issued after `vertices` (see
    /// [`Primitive::defer`]).
    pub attribs: Vec<VertexAttribs>,
    /// Vertices are kept as attributes and lit in batches when the primitive is drawn (or
    /// earlier, when a glMaterial / colour-material change needs the earlier ones lit first:
    /// [`Context::settle_vertices`]).
    pub defer: bool,
}

/// Processed vertices of one width: [`Vertex`] for draws whose varyings fit in
/// [`raster::MAX_VARYINGS`], [`WideVertex`] for those that carry texture coordinates.
#[derive(Clone, Debug)]
pub(crate) enum Verts {
    Narrow(Vec<Vertex>),
    Wide(Vec<WideVertex>),
}

impl Verts {
    /// No vertices, of the width `wide` says.
    pub(crate) fn new(narrow: Vec<Vertex>, wide: bool) -> Verts {
        if wide {
            Verts::Wide(Vec::new())
        } else {
            Verts::Narrow(narrow)
        }
    }

    pub(crate) fn is_wide(&self) -> bool {
        matches!(self, Verts::Wide(_))
    }

    pub(crate) fn len(&self) -> usize {
        match self {
            Verts::Narrow(v) => v.len(),
            Verts::Wide(v) => v.len(),
        }
    }

    /// Appends `o`'s vertices (of the same width; false, nothing appended, otherwise).
    pub(crate) fn append(&mut self, o: Verts) -> bool {
        match (self, o) {
            (Verts::Narrow(a), Verts::Narrow(b)) => a.extend(b),
            (Verts::Wide(a), Verts::Wide(b)) => a.extend(b),
            _ => return false,
        }
        true
    }

    /// The vertices as a draw's.
    pub(crate) fn into_draw(self) -> DrawVertices {
        match self {
            Verts::Narrow(v) => DrawVertices::Processed(v),
            Verts::Wide(v) => DrawVertices::Wide(v),
        }
    }
}

/// The vertices of a draw: transformed and lit, or attributes still to be.
pub(crate) enum DrawVertices {
    Processed(Vec<Vertex>),
    /// Processed, with texture coordinates (never deferred).
    Wide(Vec<WideVertex>),
    /// Processed, and already prepared for rasterization with the given preparer (which the
    /// draw's raster state and framebuffer must give).
    Prepared(Vec<Vertex>, Vec<PreparedVertex>, Preparer),
    Deferred(Vec<VertexAttribs>),
}

/// True for the ten primitive modes of glBegin.
pub(crate) fn valid_mode(mode: GLenum) -> bool {
    mode <= GL_POLYGON
}

/// A primitive to rasterize: vertex indices into the batch plus the provoking vertex.
pub(crate) enum Piece {
    Point(usize),
    Line([usize; 2], usize),
    /// Vertex indices and provoking vertex (unfilled polygons' edges:
    /// [`draw_pipeline_triangles`]).
    Triangle([usize; 3], usize),
}

/// Decomposes `n` vertices of `mode` (table 2.12; mesa-behaviour.md §4.1 splits), handing
/// each piece to `out` in order.
#[inline]
pub(crate) fn decompose<F: FnMut(Piece)>(
    mode: GLenum,
    n: usize,
    path: DrawPath,
    flat: bool,
    first: bool,
    out: &mut F,
) {
    let tri = |a: usize, b: usize, c: usize, first_pv: usize, out: &mut F| {
        out(Piece::Triangle([a, b, c], if first { first_pv } else { c }));
    };
    match mode {
        GL_POINTS => (0..n).for_each(|i| out(Piece::Point(i))),
        GL_LINES => {
            for i in (0..n / 2 * 2).step_by(2) {
                out(Piece::Line([i, i + 1], if first { i } else { i + 1 }));
            }
        }
        GL_LINE_STRIP | GL_LINE_LOOP => {
            if n < 2 {
                return;
            }
            for i in 0..n - 1 {
                out(Piece::Line([i, i + 1], if first { i } else { i + 1 }));
            }
            if mode == GL_LINE_LOOP {
                out(Piece::Line([n - 1, 0], if first { n - 1 } else { 0 }));
            }
        }
        GL_TRIANGLES => {
            for i in (0..n / 3 * 3).step_by(3) {
                tri(i, i + 1, i + 2, i, out);
            }
        }
        GL_TRIANGLE_STRIP => {
            for i in 0..n.saturating_sub(2) {
                if i % 2 == 0 {
                    tri(i, i + 1, i + 2, i, out);
                } else {
                    tri(i + 1, i, i + 2, i, out);
                }
            }
        }
        GL_TRIANGLE_FAN => {
            for i in 1..n.saturating_sub(1) {
                tri(0, i, i + 1, i, out);
            }
        }
        GL_QUADS => {
            // Provoking vertex v3 for both halves, whatever glProvokingVertex says
            // (GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION = FALSE).
            for q in (0..n / 4 * 4).step_by(4) {
                let (v0, v1, v2, v3) = (q, q + 1, q + 2, q + 3);
                if path == DrawPath::Sequential && !flat && !first {
                    // llvmpipe's rect path: diagonal v0–v2.
                    out(Piece::Triangle([v0, v1, v2], v3));
                    out(Piece::Triangle([v0, v2, v3], v3));
                } else {
                    out(Piece::Triangle([v0, v1, v3], v3));
                    out(Piece::Triangle([v1, v2, v3], v3));
                }
            }
        }
        GL_QUAD_STRIP => {
            let mut i = 0;
            while i + 3 < n {
                let (s0, s1, s2, s3) = (i, i + 1, i + 2, i + 3);
                out(Piece::Triangle([s0, s1, s3], s3));
                out(Piece::Triangle([s2, s0, s3], s3));
                i += 2;
            }
        }
        GL_POLYGON => {
            // Fan around v0 with v0 emitted last; provoking vertex v0.
            for i in 2..n {
                out(Piece::Triangle([i - 1, i, 0], 0));
            }
        }
        _ => {}
    }
}

/// One triangle as gallium draw's pipeline receives it (draw_decompose_tmp.h): vertex
/// positions in the primitive in the order emitted, the provoking vertex, the edge flags of
/// the decomposition (edge i runs v[i] → v[i+1]) and whether it restarts the line stipple.
pub(crate) struct DrawTriangle {
    pub pos: [usize; 3],
    pub pv: usize,
    pub edges: [bool; 3],
    pub reset: bool,
}

/// The triangles of `n` vertices of triangle mode `mode` in draw_decompose_tmp.h's order, for
/// primitives that go through the draw module's pipeline stages (unfilled, stippled or
/// offset polygons there depend on the vertex order and the stipple resets). `first`:
/// glProvokingVertex(GL_FIRST_VERTEX_CONVENTION); quads always take their last vertex
/// (llvmpipe: PIPE_CAP_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION is 0). The provoking vertex
/// is the emitted v0 with `first`, else v2. False for the other modes.
pub(crate) fn draw_pipeline_triangles(
    mode: GLenum,
    n: usize,
    first: bool,
    out: &mut impl FnMut(DrawTriangle),
) -> bool {
    const ALL: [bool; 3] = [true; 3];
    let mut tri = |pos: [usize; 3], edges: [bool; 3], reset: bool| {
        let pv = if first { pos[0] } else { pos[2] };
        out(DrawTriangle {
            pos,
            pv,
            edges,
            reset,
        })
    };
    match mode {
        GL_TRIANGLES => {
            for i in (0..n / 3 * 3).step_by(3) {
                tri([i, i + 1, i + 2], ALL, true);
            }
        }
        GL_TRIANGLE_STRIP => {
            for i in 0..n.saturating_sub(2) {
                let pos = match (first, i & 1 == 1) {
                    (false, true) => [i + 1, i, i + 2],
                    (true, true) => [i, i + 2, i + 1],
                    _ => [i, i + 1, i + 2],
                };
                tri(pos, ALL, true);
            }
        }
        GL_TRIANGLE_FAN => {
            for i in 0..n.saturating_sub(2) {
                let pos = if first {
                    [i + 1, i + 2, 0]
                } else {
                    [0, i + 1, i + 2]
                };
                tri(pos, ALL, true);
            }
        }
        GL_QUADS => {
            for q in (0..n / 4 * 4).step_by(4) {
                let [v0, v1, v2, v3] = [q, q + 1, q + 2, q + 3];
                if first {
                    tri([v3, v0, v1], [true, true, false], true);
                    tri([v3, v1, v2], [false, true, true], false);
                } else {
                    tri([v0, v1, v3], [true, false, true], true);
                    tri([v1, v2, v3], [true, true, false], false);
                }
            }
        }
        GL_QUAD_STRIP => {
            let mut i = 0;
            while i + 3 < n {
                let [s0, s1, s2, s3] = [i, i + 1, i + 2, i + 3];
                if first {
                    tri([s3, s2, s0], [true, true, false], true);
                    tri([s3, s0, s1], [false, true, true], false);
                } else {
                    tri([s2, s0, s3], [true, false, true], true);
                    tri([s0, s1, s3], [true, true, false], false);
                }
                i += 2;
            }
        }
        GL_POLYGON => {
            for i in 0..n.saturating_sub(2) {
                let (start, last) = (i == 0, i + 3 == n);
                if first {
                    tri([0, i + 1, i + 2], [start, true, last], start);
                } else {
                    tri([i + 1, i + 2, 0], [true, last, start], start);
                }
            }
        }
        _ => return false,
    }
    true
}

/// Whether the edges of `mode`'s polygons take edge flags: independent triangles, quads and
/// polygons (§2.6.2; strips and fans have none).
pub(crate) fn takes_edge_flags(mode: GLenum) -> bool {
    matches!(mode, GL_TRIANGLES | GL_QUADS | GL_POLYGON)
}

/// [`decompose`]'s triangles of a triangle strip or a quad strip whose vertices have the
/// slots `slots` (offset by `b`), appended to `pieces` in one pass over the slots (no call
/// per piece); false for the other modes. Provoking vertex: the first of each strip
/// triangle with `first` (glProvokingVertex), else its last; a quad's last vertex for quad
/// strips.
pub(crate) fn strip_pieces(
    mode: GLenum,
    slots: &[u32],
    b: u32,
    first: bool,
    pieces: &mut Vec<IndexedTriangle>,
) -> bool {
    match mode {
        GL_TRIANGLE_STRIP => {
            // (i, i+1, i+2), odd ones (i+1, i, i+2).
            pieces.extend(slots.windows(3).enumerate().map(|(i, w)| {
                let (v0, v1) = if i % 2 == 0 {
                    (w[0], w[1])
                } else {
                    (w[1], w[0])
                };
                let pv = if first { w[0] } else { w[2] };
                ([v0 + b, v1 + b, w[2] + b], pv + b)
            }));
        }
        GL_QUAD_STRIP => {
            // Per quad (s0, s1, s2, s3): (s0, s1, s3) and (s2, s0, s3), provoking s3.
            let quads = slots.len().saturating_sub(2) / 2;
            pieces.reserve(2 * quads);
            for w in slots.windows(4).step_by(2).take(quads) {
                let (s0, s1, s2, s3) = (w[0] + b, w[1] + b, w[2] + b, w[3] + b);
                pieces.push(([s0, s1, s3], s3));
                pieces.push(([s2, s0, s3], s3));
            }
        }
        _ => return false,
    }
    true
}

/// Flat shading copies the provoking vertex's first `nflat` varyings (the colours) into the
/// primitive's vertices; the others (texture coordinates, fog) stay each vertex's own.
pub(crate) fn flat_copy<const K: usize, const N: usize>(
    idx: &[usize; K],
    pv: usize,
    verts: &[Vertex<N>],
    nflat: usize,
) -> [Vertex<N>; K] {
    let nflat = nflat.min(N);
    std::array::from_fn(|k| {
        let mut v = verts[idx[k]];
        v.var[..nflat].copy_from_slice(&verts[pv].var[..nflat]);
        v
    })
}

/// Vertices with a NaN or infinite coordinate are not drawn (a clean no-draw).
pub(crate) fn finite<const N: usize>(v: &Vertex<N>) -> bool {
    v.clip.iter().all(|c| c.is_finite())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tris(mode: GLenum, n: usize, path: DrawPath, flat: bool) -> Vec<([usize; 3], usize)> {
        let mut out = Vec::new();
        decompose(mode, n, path, flat, false, &mut |p| out.push(p));
        out.into_iter()
            .filter_map(|p| match p {
                Piece::Triangle(t, pv) => Some((t, pv)),
                _ => None,
            })
            .collect()
    }

    #[test]
    fn quad_splits_follow_llvmpipe_per_path() {
        // mesa-behaviour.md §4.1 table.
        assert_eq!(
            tris(GL_QUADS, 4, DrawPath::Sequential, false),
            vec![([0, 1, 2], 3), ([0, 2, 3], 3)]
        );
        assert_eq!(
            tris(GL_QUADS, 4, DrawPath::Indexed, false),
            vec![([0, 1, 3], 3), ([1, 2, 3], 3)]
        );
        assert_eq!(
            tris(GL_QUADS, 4, DrawPath::Sequential, true),
            vec![([0, 1, 3], 3), ([1, 2, 3], 3)]
        );
        assert_eq!(
            tris(GL_QUAD_STRIP, 6, DrawPath::Sequential, false),
            vec![
                ([0, 1, 3], 3),
                ([2, 0, 3], 3),
                ([2, 3, 5], 5),
                ([4, 2, 5], 5)
            ]
        );
    }

    #[test]
    fn strip_pieces_match_decompose() {
        // Slots that are not the identity, a base, both provoking conventions, and strips too
        // short for a triangle.
        for mode in [GL_TRIANGLE_STRIP, GL_QUAD_STRIP] {
            for first in [false, true] {
                for n in 0..12usize {
                    let slots: Vec<u32> = (0..n as u32).map(|i| 3 * i + 7).collect();
                    let mut want = Vec::new();
                    decompose(mode, n, DrawPath::Sequential, false, first, &mut |p| {
                        if let Piece::Triangle(t, pv) = p {
                            let at = |i: usize| slots[i] + 100;
                            want.push((t.map(at), at(pv)));
                        }
                    });
                    let mut got = vec![([0, 0, 0], 0)];
                    assert!(strip_pieces(mode, &slots, 100, first, &mut got));
                    assert_eq!(got[1..], want[..], "mode {mode:#x}, first {first}, n {n}");
                }
            }
        }
        assert!(!strip_pieces(
            GL_TRIANGLE_FAN,
            &[0, 1, 2],
            0,
            false,
            &mut Vec::new()
        ));
    }

    #[test]
    fn polygon_is_a_fan_with_v0_last_and_provoking() {
        assert_eq!(
            tris(GL_POLYGON, 5, DrawPath::Sequential, false),
            vec![([1, 2, 0], 0), ([2, 3, 0], 0), ([3, 4, 0], 0)]
        );
    }

    #[test]
    fn strips_and_fans_provoke_with_their_last_vertex() {
        assert_eq!(
            tris(GL_TRIANGLE_STRIP, 5, DrawPath::Sequential, false),
            vec![([0, 1, 2], 2), ([2, 1, 3], 3), ([2, 3, 4], 4)]
        );
        assert_eq!(
            tris(GL_TRIANGLE_FAN, 4, DrawPath::Sequential, false),
            vec![([0, 1, 2], 2), ([0, 2, 3], 3)]
        );
        assert_eq!(tris(GL_TRIANGLES, 7, DrawPath::Sequential, false).len(), 2);
    }

    /// The flagged edges of the draw-module decomposition, as (from, to) vertex pairs in the
    /// order draw_pipe_unfilled.c draws them (FLAG_2, FLAG_0, FLAG_1).
    fn draw_edges(mode: GLenum, n: usize, first: bool) -> (Vec<(usize, usize)>, Vec<bool>) {
        let (mut edges, mut resets) = (Vec::new(), Vec::new());
        assert!(draw_pipeline_triangles(mode, n, first, &mut |t| {
            for k in [2, 0, 1] {
                if t.edges[k] {
                    edges.push((t.pos[k], t.pos[(k + 1) % 3]));
                }
            }
            resets.push(t.reset);
            let pv = if first { t.pos[0] } else { t.pos[2] };
            assert_eq!(t.pv, pv);
        }));
        (edges, resets)
    }

    #[test]
    fn draw_pipeline_polygons_flag_their_outline_once() {
        for first in [false, true] {
            // A quad's and a polygon's outline, each edge once, in draw_decompose's order.
            let (e, r) = draw_edges(GL_QUADS, 4, first);
            let mut sorted: Vec<_> = e.iter().map(|&(a, b)| (a.min(b), a.max(b))).collect();
            sorted.sort();
            assert_eq!(sorted, vec![(0, 1), (0, 3), (1, 2), (2, 3)]);
            assert_eq!(r, vec![true, false]);
            let (e, r) = draw_edges(GL_POLYGON, 6, first);
            let mut sorted: Vec<_> = e.iter().map(|&(a, b)| (a.min(b), a.max(b))).collect();
            sorted.sort();
            assert_eq!(sorted, vec![(0, 1), (0, 5), (1, 2), (2, 3), (3, 4), (4, 5)]);
            assert_eq!(r, vec![true, false, false, false]);
            let (e, r) = draw_edges(GL_QUAD_STRIP, 6, first);
            assert_eq!(e.len(), 8);
            assert_eq!(r, vec![true, false, true, false]);
            // Strips and fans flag every edge of every triangle and restart at each.
            let (e, r) = draw_edges(GL_TRIANGLE_FAN, 5, first);
            assert_eq!((e.len(), r), (9, vec![true; 3]));
        }
        // The last-vertex quad strip emits (s2, s0, s3) first: its edges s3→s2 then s2→s0.
        assert_eq!(draw_edges(GL_QUAD_STRIP, 4, false).0[..2], [(3, 2), (2, 0)]);
    }
}
