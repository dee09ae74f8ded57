//! Drawing a batch of vertices as one primitive mode: filled triangles join the raster queue
//! (`super::queue`); points, lines and unfilled polygons are drawn at once, after it.

use raster::setup::{PreparedVertex, Preparer};
use raster::{RasterState, Shader, Vertex};

use super::decompose::{
    decompose, draw_pipeline_triangles, finite, flat_copy, takes_edge_flags, DrawPath,
    DrawTriangle, DrawVertices, Piece, Verts,
};
use super::queue::{QueueSlot, RasterQueue};
use crate::context::Context;
use crate::enums::*;
use crate::types::*;

/// A draw of at least this many independent triangles from an index list
/// (glDrawElements(GL_TRIANGLES)) is rasterized from the list itself, read in place, instead
/// of being copied into the queue first.
const IN_PLACE_MIN_TRIANGLES: usize = 1024;

/// Whether `mode` draws points or lines.
fn lines_or_points(mode: GLenum) -> bool {
    matches!(mode, GL_POINTS | GL_LINES | GL_LINE_STRIP | GL_LINE_LOOP)
}

impl Context {
    /// Rasterizes a batch of processed vertices as `mode`; `edge_flags` holds each vertex's
    /// glEdgeFlag (empty: all true).
    pub(crate) fn draw_batch(
        &mut self,
        mode: GLenum,
        verts: Verts,
        edge_flags: &[bool],
        path: DrawPath,
    ) {
        self.draw_batch_elements(mode, verts.into_draw(), None, edge_flags, path)
    }

    /// [`Context::draw_batch`] where the primitive's vertices are `elements` (indices into
    /// `verts`, each processed vertex stored once); None: `verts` in order. `edge_flags` are
    /// indexed by position in the primitive.
    pub(crate) fn draw_batch_elements(
        &mut self,
        mode: GLenum,
        verts: DrawVertices,
        elements: Option<&[u32]>,
        edge_flags: &[bool],
        path: DrawPath,
    ) {
        self.validate_clip_planes();
        if self.render.mode != GL_RENDER {
            return self.feedback_draw(mode, verts, elements, edge_flags);
        }
        self.flush_bitmaps();
        self.fb_generation += 1;
        let (verts, ready) = match verts {
            DrawVertices::Deferred(attrs) if self.fills_triangles(mode) => {
                return self.queue_deferred(mode, attrs, elements, path);
            }
            DrawVertices::Deferred(attrs) => {
                let mut v = std::mem::take(&mut self.scratch.verts);
                self.process_vertices(&attrs, &mut v, None);
                (v, None)
            }
            DrawVertices::Processed(v) => (v, None),
            DrawVertices::Prepared(v, p, prep) => (v, Some((p, prep))),
            DrawVertices::Wide(v) => {
                return self.draw_processed(mode, v, None, elements, edge_flags, path);
            }
        };
        self.draw_processed(mode, verts, ready, elements, edge_flags, path)
    }

    /// [`Context::draw_batch_elements`] of processed vertices of any width.
    fn draw_processed<const N: usize>(
        &mut self,
        mode: GLenum,
        mut verts: Vec<Vertex<N>>,
        ready: Option<(Vec<PreparedVertex>, Preparer)>,
        elements: Option<&[u32]>,
        edge_flags: &[bool],
        path: DrawPath,
    ) where
        Context: QueueSlot<N>,
        raster::Widths: raster::Width<N>,
    {
        // A draw with any vertex outside the view volume (or a user clip plane) goes through
        // the draw module's clip pipeline, which splits quads as the indexed path does
        // (observed on llvmpipe: conformance cases quad_split_clipped,
        // quad_split_merged_draws); so does one whose triangles go through its pipeline
        // stages.
        let planes = self.user_clip_planes();
        let outside = |v: &Vertex<N>| raster::clip::clip_mask(&v.clip, &planes) != 0;
        let through_draw = self.triangles_through_draw();
        let path = if mode == GL_QUADS
            && path == DrawPath::Sequential
            && (through_draw || verts.iter().any(outside))
        {
            DrawPath::Indexed
        } else {
            path
        };
        let lines_or_points = lines_or_points(mode);
        if self.phong_active() && lines_or_points {
            // GL_WIN_phong_shading lights points and lines at their vertices.
            self.light_phong_vertices(&mut verts);
        }
        let phong = self.phong_active() && !lines_or_points;
        let (shader, nvar) = if phong {
            self.fragment_shader()
        } else {
            self.gouraud_shader()
        };
        let mut st = self.raster_state(nvar);
        if self.point_attenuated() {
            // Each vertex carries its point size in its last varying, interpolated where the
            // clipper makes the vertices of a polygon drawn as points.
            st.point_size_varying = Some(N - 1);
            if !lines_or_points && st.polygon_mode.contains(&raster::PolygonMode::Point) {
                st.num_varyings = N;
            }
        }
        if !st.triangles_through_draw() && !lines_or_points {
            let q = self.take_queue::<N>(st, phong, shader);
            self.queue_filled(q, mode, verts, ready, elements, path);
        } else {
            // Points, lines and unfilled polygons are drawn here, after the queued triangles.
            self.flush_raster_queue();
            self.draw_unqueued(
                mode,
                &verts,
                elements,
                edge_flags,
                path,
                &st,
                shader.as_ref(),
            );
            Context::keep_vertices(self, verts);
        }
    }

    /// Appends the filled triangles of a draw to queue `q` (its vertices processed, and
    /// prepared when `ready` holds them with the preparer the queue's state gives), drawing
    /// the queue each time it holds a window of triangles.
    #[allow(clippy::too_many_arguments)]
    fn queue_filled<const N: usize>(
        &mut self,
        mut q: RasterQueue<N>,
        mode: GLenum,
        mut verts: Vec<Vertex<N>>,
        ready: Option<(Vec<PreparedVertex>, Preparer)>,
        elements: Option<&[u32]>,
        path: DrawPath,
    ) where
        Context: QueueSlot<N>,
        raster::Widths: raster::Width<N>,
    {
        let flat = self.lighting.shade_model == GL_FLAT;
        let first = self.raster.provoking_first;
        let n = elements.map_or(verts.len(), |e| e.len());
        if q.has_raw() {
            self.process_queue_raw(&mut q);
        }
        let base = q.append_vertices(&mut verts);
        // Clip masks and window positions once per vertex, shared by its triangles (computed
        // with the vertices when the caller could).
        let height = self.fb.info().height;
        match ready {
            Some((mut p, prep)) if prep == Preparer::new(q.state(), height) => {
                q.append_prepared(&mut p);
                self.scratch.array_prepared = p;
            }
            _ => q.prepare_from(base),
        }
        self.join_raster();
        let fb = self.fb.get_mut();
        let pv = if first { 0 } else { 2 };
        match (mode, elements) {
            (GL_TRIANGLES, Some(e)) if e.len() / 3 >= IN_PLACE_MIN_TRIANGLES => {
                // Many independent triangles: the rasterizing threads read them from the
                // index list itself, after the triangles queued before them.
                q.rasterize_pieces(fb);
                q.rasterize_triples(fb, e, base as u32, pv);
            }
            (GL_TRIANGLES, Some(e)) => q.push_triples(fb, e, base, pv),
            _ => {
                let vertex_of = |i: usize| elements.map_or(i, |e| e[i] as usize);
                decompose(mode, n, path, flat, first, &mut |p| {
                    if let Piece::Triangle(idx, pv) = p {
                        let at = |i: usize| (base + vertex_of(i)) as u32;
                        q.push_piece(fb, (idx.map(at), at(pv)));
                    }
                })
            }
        }
        let full = q.is_full();
        *<Context as QueueSlot<N>>::slot(self) = Some(q);
        if full {
            self.flush_raster_queue();
        }
        Context::keep_vertices(self, verts);
    }

    /// Draws points, lines and unfilled polygons of `mode` at once (no queue).
    #[allow(clippy::too_many_arguments)]
    fn draw_unqueued<const N: usize>(
        &mut self,
        mode: GLenum,
        verts: &[Vertex<N>],
        elements: Option<&[u32]>,
        edge_flags: &[bool],
        path: DrawPath,
        st: &RasterState,
        shader: &dyn Shader,
    ) where
        raster::Widths: raster::Width<N>,
    {
        let flat = self.lighting.shade_model == GL_FLAT;
        let first = self.raster.provoking_first;
        let n = elements.map_or(verts.len(), |e| e.len());
        let vertex_of = |i: usize| elements.map_or(i, |e| e[i] as usize);
        self.join_raster();
        let ps = &mut self.draw_pipeline;
        ps.begin_draw();
        let fb = self.fb.get_mut();
        // draw_decompose_tmp.h's DRAW_PIPE_RESET_STIPPLE for lines: every GL_LINES segment
        // and the first of a strip or loop.
        let mut lines = 0usize;
        let triangle =
            |fb: &mut raster::Framebuffer, ps: &mut raster::DrawPipelineState, t: DrawTriangle| {
                // Edge flags are indexed by position in the primitive.
                let flagged = takes_edge_flags(mode);
                let edges: [bool; 3] = std::array::from_fn(|k| {
                    t.edges[k] && (!flagged || edge_flags.get(t.pos[k]).copied().unwrap_or(true))
                });
                let (idx, pv) = (t.pos.map(vertex_of), vertex_of(t.pv));
                if !idx.iter().all(|&i| finite(&verts[i])) {
                    return;
                }
                let copy;
                let tri = if flat {
                    copy = flat_copy(&idx, pv, verts, st.flat_count(st.num_varyings));
                    [&copy[0], &copy[1], &copy[2]]
                } else {
                    idx.map(|i| &verts[i])
                };
                raster::draw_triangle_in(fb, st, shader, tri, edges, ps, t.reset);
            };
        if draw_pipeline_triangles(mode, n, first, &mut |t| triangle(fb, ps, t)) {
            return;
        }
        decompose(mode, n, path, flat, first, &mut |p| match p {
            Piece::Point(i) => {
                let i = vertex_of(i);
                if finite(&verts[i]) {
                    raster::draw_point_in(fb, st, shader, &verts[i], ps);
                }
            }
            Piece::Line(idx, pv) => {
                let reset = mode == GL_LINES || lines == 0;
                lines += 1;
                let (idx, pv) = (idx.map(vertex_of), vertex_of(pv));
                let copy;
                let v = if flat {
                    copy = flat_copy(&idx, pv, verts, st.flat_count(st.num_varyings));
                    [&copy[0], &copy[1]]
                } else {
                    idx.map(|i| &verts[i])
                };
                if v.iter().all(|v| finite(v)) {
                    raster::draw_line_in(fb, st, shader, v, ps, reset);
                }
            }
            // Triangle modes were drawn above.
            Piece::Triangle(..) => {}
        });
    }
}
