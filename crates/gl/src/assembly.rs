//! Primitive assembly (GL 2.1 §2.6.1): the ten primitive types decomposed into points, lines
//! and triangles, with the provoking vertex of table 2.12 and llvmpipe's quad and polygon
//! splits (mesa-behaviour.md §4.1), then handed to the rasterizer.

use crate::raster_job::Ahead;
use raster::triangle::{TriangleSetup, TriangleSink};
use raster::{RasterState, Shader, Vertex};
use std::sync::Arc;

use crate::tnl::VertexAttribs;

use crate::context::Context;
use crate::enums::*;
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
    pub vertices: Vec<Vertex>,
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

/// The vertices of a draw: transformed and lit, or attributes still to be.
pub(crate) enum DrawVertices {
    Processed(Vec<Vertex>),
    /// Processed, and already prepared for rasterization with the given preparer (which the
    /// draw's raster state and framebuffer must give).
    Prepared(
        Vec<Vertex>,
        Vec<raster::triangle::PreparedVertex>,
        raster::triangle::Preparer,
    ),
    Deferred(Vec<VertexAttribs>),
}

/// True for the ten primitive modes of glBegin.
pub(crate) fn valid_mode(mode: GLenum) -> bool {
    mode <= GL_POLYGON
}

/// A primitive to rasterize: vertex indices into the batch plus the provoking vertex.
enum Piece {
    Point(usize),
    Line([usize; 2], usize),
    /// Vertex indices, provoking vertex, and which edges (v[i] → v[i+1]) are polygon boundary.
    Triangle([usize; 3], usize, [bool; 3]),
}

/// Decomposes `n` vertices of `mode` (table 2.12; mesa-behaviour.md §4.1 splits), handing
/// each piece to `out` in order.
#[inline]
fn decompose<F: FnMut(Piece)>(
    mode: GLenum,
    n: usize,
    path: DrawPath,
    flat: bool,
    first: bool,
    out: &mut F,
) {
    let tri = |a: usize, b: usize, c: usize, first_pv: usize, out: &mut F| {
        out(Piece::Triangle(
            [a, b, c],
            if first { first_pv } else { c },
            [true; 3],
        ));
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
                    out(Piece::Triangle([v0, v1, v2], v3, [true, true, false]));
                    out(Piece::Triangle([v0, v2, v3], v3, [false, true, true]));
                } else {
                    out(Piece::Triangle([v0, v1, v3], v3, [true, false, true]));
                    out(Piece::Triangle([v1, v2, v3], v3, [true, true, false]));
                }
            }
        }
        GL_QUAD_STRIP => {
            let mut i = 0;
            while i + 3 < n {
                let (s0, s1, s2, s3) = (i, i + 1, i + 2, i + 3);
                out(Piece::Triangle([s0, s1, s3], s3, [true, true, false]));
                out(Piece::Triangle([s2, s0, s3], s3, [true, false, true]));
                i += 2;
            }
        }
        GL_POLYGON => {
            // Fan around v0 with v0 emitted last; provoking vertex v0.
            for i in 2..n {
                out(Piece::Triangle(
                    [i - 1, i, 0],
                    0,
                    [true, i == n - 1, i == 2],
                ));
            }
        }
        _ => {}
    }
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
fn strip_pieces(
    mode: GLenum,
    slots: &[u32],
    b: u32,
    first: bool,
    pieces: &mut Vec<raster::triangle::IndexedTriangle>,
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

impl Context {
    /// Whether `mode` draws filled triangles in the current polygon mode (they are
    /// rasterized from prepared vertices).
    pub(crate) fn fills_triangles(&self, mode: GLenum) -> bool {
        self.raster.polygon_mode == [GL_FILL; 2]
            && !matches!(mode, GL_POINTS | GL_LINES | GL_LINE_STRIP | GL_LINE_LOOP)
    }

    /// GL_CLAMP_FRAGMENT_COLOR in effect: TRUE, FALSE, or FIXED_ONLY (clamped for a
    /// fixed-point colour buffer).
    pub(crate) fn fragment_clamped(&self) -> bool {
        match self.raster.clamp_fragment_color {
            GL_FALSE_ENUM => false,
            GL_TRUE_ENUM => true,
            _ => self.fb.info().format == raster::ColorFormat::Rgba8,
        }
    }

    /// Snapshot of the rasterizer's state.
    pub(crate) fn raster_state(&self, num_varyings: usize) -> RasterState {
        let r = &self.raster;
        let rect = |v: [GLint; 4]| raster::Rect {
            x: v[0],
            y: v[1],
            width: v[2],
            height: v[3],
        };
        RasterState {
            viewport: rect(r.viewport),
            depth_range: (r.depth_range[0] as f32, r.depth_range[1] as f32),
            depth_range_f64: Some((r.depth_range[0], r.depth_range[1])),
            flat_shading: self.lighting.shade_model == GL_FLAT,
            depth_test: r.depth_test && self.fb.info().depth_bits > 0,
            depth_func: compare_func(r.depth_func),
            depth_mask: r.depth_mask,
            color_mask: r.color_mask,
            scissor: r.scissor_test.then(|| rect(r.scissor)),
            blend: r
                .blend
                .then(|| (blend_factor(r.blend_src), blend_factor(r.blend_dst))),
            alpha_test: r
                .alpha_test
                .then(|| (compare_func(r.alpha_func), r.alpha_ref)),
            stencil: (r.stencil_test && self.fb.info().stencil).then(|| raster::StencilState {
                func: compare_func(r.stencil_func),
                reference: r.stencil_ref.clamp(0, 255) as u8,
                value_mask: r.stencil_value_mask as u8,
                fail: stencil_op(r.stencil_fail),
                depth_fail: stencil_op(r.stencil_depth_fail),
                depth_pass: stencil_op(r.stencil_depth_pass),
                write_mask: r.stencil_write_mask as u8,
            }),
            cull: r.cull_face.then_some(match r.cull_face_mode {
                GL_FRONT => raster::CullFace::Front,
                GL_BACK => raster::CullFace::Back,
                _ => raster::CullFace::FrontAndBack,
            }),
            polygon_mode: r.polygon_mode.map(|m| match m {
                GL_POINT => raster::PolygonMode::Point,
                GL_LINE => raster::PolygonMode::Line,
                _ => raster::PolygonMode::Fill,
            }),
            front_ccw: r.front_face == GL_CCW,
            point_size: r.point_size,
            line_width: r.line_width,
            num_varyings,
            clamp_fragment: self.fragment_clamped(),
        }
    }

    /// Rasterizes a batch of processed vertices as `mode`; `edge_flags` holds each vertex's
    /// glEdgeFlag (empty: all true).
    pub(crate) fn draw_batch(
        &mut self,
        mode: GLenum,
        verts: Vec<Vertex>,
        edge_flags: &[bool],
        path: DrawPath,
    ) {
        self.draw_batch_elements(mode, DrawVertices::Processed(verts), None, edge_flags, path)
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
        self.fb_generation += 1;
        let filled_tris = self.fills_triangles(mode);
        let mut ready = None;
        let mut verts = match verts {
            DrawVertices::Deferred(attrs) if filled_tris => {
                return self.queue_deferred(mode, attrs, elements, path);
            }
            DrawVertices::Deferred(attrs) => {
                let mut v = std::mem::take(&mut self.scratch.verts);
                self.process_vertices(&attrs, &mut v, None);
                v
            }
            DrawVertices::Processed(v) => v,
            DrawVertices::Prepared(v, p, prep) => {
                ready = Some((p, prep));
                v
            }
        };
        let flat = self.lighting.shade_model == GL_FLAT;
        let first = self.raster.provoking_first;
        // A draw with any vertex outside the view volume goes through the draw module's clip
        // pipeline, which splits quads as the indexed path does (observed on llvmpipe:
        // conformance cases quad_split_clipped, quad_split_merged_draws).
        let path =
            if mode == GL_QUADS && path == DrawPath::Sequential && verts.iter().any(needs_clipping)
            {
                DrawPath::Indexed
            } else {
                path
            };
        if self.phong_active()
            && matches!(mode, GL_POINTS | GL_LINES | GL_LINE_STRIP | GL_LINE_LOOP)
        {
            // GL_WIN_phong_shading lights points and lines at their vertices.
            self.light_phong_vertices(&mut verts);
        }
        let lines_or_points = matches!(mode, GL_POINTS | GL_LINES | GL_LINE_STRIP | GL_LINE_LOOP);
        let phong = self.phong_active() && !lines_or_points;
        let (shader, nvar) = if phong {
            self.fragment_shader()
        } else {
            self.gouraud_shader()
        };
        let st = self.raster_state(nvar);
        let filled = st.polygon_mode == [raster::PolygonMode::Fill; 2];
        let n = elements.map_or(verts.len(), |e| e.len());
        let vertex_of = |i: usize| elements.map_or(i, |e| e[i] as usize);
        if filled && !lines_or_points {
            let mut q = self.take_queue(st, phong, shader);
            if !q.raw.is_empty() {
                self.process_queue_raw(&mut q);
            }
            let base = q.verts.len();
            if base == 0 {
                std::mem::swap(&mut q.verts, &mut verts);
            } else {
                q.verts.extend_from_slice(&verts);
            }
            // Clip masks and window positions once per vertex, shared by its triangles
            // (computed with the vertices when the caller could).
            let height = self.fb.info().height;
            match ready {
                Some((mut p, prep)) if prep == raster::triangle::Preparer::new(&st, height) => {
                    if q.prepared.is_empty() {
                        std::mem::swap(&mut q.prepared, &mut p);
                    } else {
                        q.prepared.extend_from_slice(&p);
                    }
                    p.clear();
                    self.scratch.array_prepared = p;
                }
                _ => raster::triangle::prepare_vertices(
                    &st,
                    height,
                    &q.verts[base..],
                    &mut q.prepared,
                ),
            }
            self.join_raster();
            let fb = self.fb.get_mut();
            match (mode, elements) {
                (GL_TRIANGLES, Some(e)) if e.len() / 3 >= FUSED_MIN_PIECES => {
                    // Many independent triangles: the rasterizing threads read them from the
                    // index list itself, after the triangles queued before them.
                    if !q.pieces.is_empty() {
                        q.rasterize_pieces(fb);
                    }
                    let pv = if first { 0 } else { 2 };
                    q.rasterize_triples(fb, e, base as u32, pv);
                }
                (GL_TRIANGLES, Some(e)) => {
                    // decompose's independent triangles, window by window without a call
                    // per piece: (v0, v1, v2), provoking v0 or v2.
                    let pv = if first { 0 } else { 2 };
                    for tris in e[..e.len() / 3 * 3].chunks(3 * WINDOW) {
                        let room = WINDOW.saturating_sub(q.pieces.len());
                        let (now, later) = tris.split_at((3 * room).min(tris.len()));
                        for part in [now, later] {
                            q.pieces.extend(part.chunks_exact(3).map(|t| {
                                let v = [t[0], t[1], t[2]].map(|i| (base + i as usize) as u32);
                                (v, v[pv])
                            }));
                            if q.pieces.len() >= WINDOW {
                                q.rasterize_pieces(fb);
                            }
                        }
                    }
                }
                _ => decompose(mode, n, path, flat, first, &mut |p| {
                    if let Piece::Triangle(idx, pv, _) = p {
                        let at = |i: usize| (base + vertex_of(i)) as u32;
                        q.pieces.push((idx.map(at), at(pv)));
                        if q.pieces.len() >= WINDOW {
                            q.rasterize_pieces(fb);
                        }
                    }
                }),
            }
            self.raster_queue = Some(q);
            if self
                .raster_queue
                .as_ref()
                .is_some_and(|q| q.verts.len() >= QUEUE_MAX_VERTICES)
            {
                self.flush_raster_queue();
            }
            self.scratch.keep_vertices(verts);
            return;
        }
        // Points, lines and unfilled polygons are drawn here, after the queued triangles.
        self.flush_raster_queue();
        let shader: &dyn Shader = shader.as_ref();
        self.join_raster();
        let fb = self.fb.get_mut();
        decompose(mode, n, path, flat, first, &mut |p| match p {
            Piece::Point(i) => {
                let i = vertex_of(i);
                if finite(&verts[i]) {
                    raster::point::draw_point(fb, &st, shader, &verts[i]);
                }
            }
            Piece::Line(idx, pv) => {
                let (idx, pv) = (idx.map(vertex_of), vertex_of(pv));
                let copy;
                let v = if flat {
                    copy = flat_copy(&idx, pv, &verts);
                    [&copy[0], &copy[1]]
                } else {
                    idx.map(|i| &verts[i])
                };
                if v.iter().all(|v| finite(v)) {
                    raster::line::draw_line(fb, &st, shader, v);
                }
            }
            Piece::Triangle(pos, pv, boundary) => {
                // Edge flags are indexed by position in the primitive.
                let flagged = takes_edge_flags(mode);
                let edges: [bool; 3] = std::array::from_fn(|k| {
                    boundary[k] && (!flagged || edge_flags.get(pos[k]).copied().unwrap_or(true))
                });
                let (idx, pv) = (pos.map(vertex_of), vertex_of(pv));
                if !idx.iter().all(|&i| finite(&verts[i])) {
                    return;
                }
                let copy;
                let tri = if flat {
                    copy = flat_copy(&idx, pv, &verts);
                    [&copy[0], &copy[1], &copy[2]]
                } else {
                    idx.map(|i| &verts[i])
                };
                raster::triangle::draw_triangle_edges(fb, &st, shader, tri, edges);
            }
        });
        self.scratch.keep_vertices(verts);
    }

    /// Queues the filled triangles of a draw whose vertices are still to be lit: the
    /// attributes join the queue's and are lit in one batch (on the worker threads) before
    /// the queue is rasterized.
    fn queue_deferred(
        &mut self,
        mode: GLenum,
        attrs: Vec<VertexAttribs>,
        elements: Option<&[u32]>,
        path: DrawPath,
    ) {
        let flat = self.lighting.shade_model == GL_FLAT;
        let first = self.raster.provoking_first;
        let phong = self.phong_active();
        let (shader, nvar) = self.fragment_shader();
        let st = self.raster_state(nvar);
        let mut q = self.take_queue(st, phong, shader);
        // Each vertex's slot among the queue's raw vertices: one already waiting with the
        // same attributes (the row two consecutive strips share), or a new one.
        let mut slots = std::mem::take(&mut self.scratch.slots);
        q.raw_index.add(&mut q.raw, &attrs, &mut slots);
        let mut a = attrs;
        a.clear();
        // The buffer goes back to the next glBegin.
        self.scratch.attribs = a;
        let base = q.verts.len();
        let n = elements.map_or(slots.len(), |e| e.len());
        let strip =
            elements.is_none() && strip_pieces(mode, &slots, base as u32, first, &mut q.pieces);
        if !strip {
            let vertex_of = |i: usize| base + slots[elements.map_or(i, |e| e[i] as usize)] as usize;
            decompose(mode, n, path, flat, first, &mut |p| {
                if let Piece::Triangle(idx, pv, _) = p {
                    let at = |i: usize| vertex_of(i) as u32;
                    q.pieces.push((idx.map(at), at(pv)));
                }
            });
        }
        slots.clear();
        self.scratch.slots = slots;
        let full = q.pieces.len() >= WINDOW || q.verts.len() + q.raw.len() >= QUEUE_MAX_VERTICES;
        if full {
            self.rasterize_queue(q);
        } else {
            self.raster_queue = Some(q);
        }
    }

    /// Lights the queue's deferred vertices (with the current state, which is theirs: state
    /// changes flush the queue, material changes call [`Context::settle_vertices`]).
    fn process_queue_raw(&mut self, q: &mut RasterQueue) {
        q.light_raw(&self.vertex_program());
    }

    /// Lights every deferred vertex (queued and in the open primitive) before a change of
    /// the material they were issued with.
    pub(crate) fn settle_vertices(&mut self) {
        if let Some(mut q) = self.raster_queue.take() {
            if !q.raw.is_empty() {
                self.process_queue_raw(&mut q);
            }
            self.raster_queue = Some(q);
        }
        if self
            .primitive
            .as_ref()
            .is_some_and(|p| !p.attribs.is_empty())
        {
            let mut p = self.primitive.take().expect("checked above");
            self.process_vertices(&p.attribs, &mut p.vertices, None);
            p.attribs.clear();
            p.defer = false;
            self.primitive = Some(p);
        } else if let Some(p) = self.primitive.as_mut() {
            p.defer = false;
        }
    }

    /// The queue the filled triangles of a draw with raster state `st` join: the waiting one
    /// when it has the same state and Gouraud shader, else a new one (the waiting one is
    /// rasterized first). Phong (`phong`) draws never join another.
    fn take_queue(&mut self, st: RasterState, phong: bool, shader: Box<dyn Shader>) -> RasterQueue {
        let key = (!phong).then(|| self.gouraud_key());
        match self.raster_queue.take() {
            Some(q) if key.is_some() && q.key == key && q.st == st => q,
            q => {
                if let Some(q) = q {
                    self.rasterize_queue(q);
                }
                RasterQueue {
                    st,
                    key,
                    shader,
                    height: self.fb.info().height,
                    verts: std::mem::take(&mut self.scratch.verts),
                    raw: std::mem::take(&mut self.scratch.raw),
                    raw_index: std::mem::take(&mut self.scratch.raw_index),
                    prepared: std::mem::take(&mut self.scratch.prepared),
                    pieces: std::mem::take(&mut self.scratch.pieces),
                    lit: Vec::new(),
                }
            }
        }
    }

    /// Lights (with the current state, which is its vertices') and rasterizes a queue on the
    /// worker threads, after the queue before it; returns at once (`crate::raster_job`).
    /// On several threads, chunks of its vertices are lit as soon as a thread is free (while
    /// the queue before is still being rasterized), the rest by the job itself.
    fn rasterize_queue(&mut self, mut q: RasterQueue) {
        let prog = (!q.raw.is_empty()).then(|| self.vertex_program());
        let (prog, ahead) = match prog {
            Some(prog)
                if q.raw.len() >= AHEAD_MIN_VERTICES && raster::triangle::raster_threads() > 1 =>
            {
                (None, Some(q.light_ahead(prog, &mut self.scratch.lit)))
            }
            prog => (prog, None),
        };
        self.spawn_framebuffer_job(move |fb| {
            if let Some(a) = ahead {
                q.take_lit(a);
            } else if let Some(prog) = prog {
                q.light_raw(&prog);
            }
            q.rasterize_pieces(fb);
            Some(q)
        });
    }

    /// Runs `job` with the framebuffer on the worker threads after the job before it (whose
    /// queue, if it drew one, is recycled first); returns at once.
    pub(crate) fn spawn_framebuffer_job(
        &mut self,
        job: impl FnOnce(&mut raster::framebuffer::Framebuffer) -> Option<RasterQueue> + Send + 'static,
    ) {
        let scratch = &mut self.scratch;
        self.fb.spawn(
            |done| {
                if let Some(q) = done {
                    q.recycle_into(scratch)
                }
            },
            job,
        );
    }

    /// Waits for the queue being rasterized on the worker threads, keeping its buffers.
    pub(crate) fn join_raster(&mut self) {
        if let Some(Some(q)) = self.fb.wait() {
            q.recycle_into(&mut self.scratch);
        }
    }

    /// Rasterizes the queued triangles (part of Mesa's FLUSH_VERTICES here).
    pub(crate) fn flush_raster_queue(&mut self) {
        if let Some(q) = self.raster_queue.take() {
            self.rasterize_queue(q);
        }
    }
}

/// Flat shading copies the provoking vertex's varyings into the primitive's vertices.
fn flat_copy<const N: usize>(idx: &[usize; N], pv: usize, verts: &[Vertex]) -> [Vertex; N] {
    std::array::from_fn(|k| Vertex {
        clip: verts[idx[k]].clip,
        var: verts[pv].var,
    })
}

/// A queue with this many vertices to light is lit ahead (`RasterQueue::light_ahead`).
const AHEAD_MIN_VERTICES: usize = 2048;
/// Vertices per chunk lit ahead.
const AHEAD_CHUNK: usize = 1024;

/// Queued triangles rasterized at once (about 0.5 MB of indices).
const WINDOW: usize = 16 * 1024;
/// A queue holding this many vertices is rasterized at the end of the draw.
const QUEUE_MAX_VERTICES: usize = 256 * 1024;
/// Below this many triangles a window is set up first and rasterized band by band
/// ([`raster::triangle::rasterize_triangles`], best for few large triangles); otherwise the
/// rasterizing threads set up what they draw ([`raster::triangle::draw_pieces`]).
const FUSED_MIN_PIECES: usize = 1024;

/// Filled triangles waiting to be set up and rasterized, with the state they were drawn in.
/// Consecutive draws with the same raster state and Gouraud shader share one queue, so that
/// many small glBegin/glEnd blocks are rasterized together (on several threads); every state
/// change flushes it first ([`Context::flush_vertices`]).
pub(crate) struct RasterQueue {
    st: RasterState,
    /// The Gouraud shader's (two-sided, secondary); None (Phong) never joins another draw.
    key: Option<(bool, bool)>,
    shader: Box<dyn Shader>,
    /// The framebuffer height the positions were prepared for.
    height: usize,
    /// Processed vertices of the queued draws, their clip masks and window positions.
    verts: Vec<Vertex>,
    /// Vertices still to be lit, numbered after `verts`.
    raw: Vec<VertexAttribs>,
    /// Finds the previous primitive's raw vertices again (shared rows of strips).
    raw_index: RawIndex,
    prepared: Vec<raster::triangle::PreparedVertex>,
    /// Triangles not yet rasterized: vertex indices and provoking vertex (the queue holds
    /// fewer than 2^32 vertices: one draw's count is a GLsizei, the queue's earlier draws
    /// fewer than QUEUE_MAX_VERTICES).
    pieces: Vec<raster::triangle::IndexedTriangle>,
    /// The buffers of the chunks lit ahead, to be reused.
    lit: Vec<LitChunk>,
}

/// A chunk of a queue's raw vertices, lit, and their prepared forms.
pub(crate) type LitChunk = (Vec<Vertex>, Vec<raster::triangle::PreparedVertex>);

/// A queue's raw vertices being lit ahead, chunk by chunk.
struct LitAhead {
    raw: Arc<Vec<VertexAttribs>>,
    chunks: Vec<Arc<Ahead<LitChunk>>>,
}

impl RasterQueue {
    /// Hands the queue's buffers, emptied, to `s` for the next queue.
    fn recycle_into(mut self, s: &mut crate::context::Scratch) {
        self.raw.clear();
        self.raw_index.clear();
        self.prepared.clear();
        self.pieces.clear();
        s.keep_vertices(self.verts);
        (s.raw, s.raw_index, s.prepared, s.pieces) =
            (self.raw, self.raw_index, self.prepared, self.pieces);
        s.lit.append(&mut self.lit);
    }

    /// Starts lighting the raw vertices with `prog` (their state) in chunks on the worker
    /// threads (`crate::raster_job::Ahead`), into buffers from `bufs`.
    fn light_ahead(
        &mut self,
        prog: crate::tnl::VertexProgram,
        bufs: &mut Vec<LitChunk>,
    ) -> LitAhead {
        let prep = raster::triangle::Preparer::new(&self.st, self.height);
        let raw = Arc::new(std::mem::take(&mut self.raw));
        let prog = Arc::new(prog);
        let n = raw.len();
        let chunks = (0..n)
            .step_by(AHEAD_CHUNK)
            .map(|start| {
                let (raw, prog) = (Arc::clone(&raw), Arc::clone(&prog));
                let (mut v, mut p) = bufs.pop().unwrap_or_default();
                let end = (start + AHEAD_CHUNK).min(n);
                Ahead::spawn(move || {
                    prog.light_here(&raw[start..end], &mut v, Some((&mut p, &prep)));
                    (v, p)
                })
            })
            .collect();
        LitAhead { raw, chunks }
    }

    /// Appends the vertices lit ahead and their prepared forms after the processed ones (as
    /// [`RasterQueue::light_raw`] does), lighting the chunks no thread has started.
    fn take_lit(&mut self, a: LitAhead) {
        for c in a.chunks {
            let (mut v, mut p) = c.take();
            self.verts.extend_from_slice(&v);
            self.prepared.extend_from_slice(&p);
            v.clear();
            p.clear();
            self.lit.push((v, p));
        }
        // Every chunk's work is done, and with it its share of the raw vertices.
        self.raw = Arc::try_unwrap(a.raw).unwrap_or_default();
        self.raw.clear();
        self.raw_index.clear();
    }

    /// Lights the raw vertices with `prog` (their state), appending them and their prepared
    /// forms after the processed ones.
    fn light_raw(&mut self, prog: &crate::tnl::VertexProgram) {
        let prep = raster::triangle::Preparer::new(&self.st, self.height);
        prog.light(
            &self.raw,
            &mut self.verts,
            Some((&mut self.prepared, &prep)),
        );
        self.raw.clear();
        self.raw_index.clear();
    }

    /// Sets up one triangle (clipping it when needed), handing each set-up to `f`.
    fn set_up_piece(&self, (idx, pv): raster::triangle::IndexedTriangle, f: &mut dyn TriangleSink) {
        let (idx, pv) = (idx.map(|i| i as usize), pv as usize);
        let v = &self.verts;
        let p = idx.map(|i| &self.prepared[i]);
        // Triangles inside the view volume need no finiteness check here: a non-finite
        // coordinate leaves the prepared vertex without a snapped position, and set-up
        // drops the triangle.
        if !p.iter().all(|p| p.inside()) && !idx.iter().all(|&i| finite(&v[i])) {
            return;
        }
        let flat = self.st.flat_shading;
        let var = if flat {
            [&v[pv].var; 3]
        } else {
            idx.map(|i| &v[i].var)
        };
        let (st, h) = (&self.st, self.height);
        if flat && !p.iter().all(|p| p.inside()) {
            let c = flat_copy(&idx, pv, v);
            raster::triangle::each_setup_prepared(st, h, [&c[0], &c[1], &c[2]], p, var, f);
        } else {
            // Unclipped triangles read only the prepared positions.
            let tri = idx.map(|i| &v[i]);
            raster::triangle::each_setup_prepared(st, h, tri, p, var, f);
        }
    }

    /// Sets up and rasterizes independent triangles given as index triples (each index plus
    /// `base`; provoking vertex the `pv`-th), at least [`FUSED_MIN_PIECES`] of them.
    fn rasterize_triples(
        &self,
        fb: &mut raster::Framebuffer,
        elements: &[u32],
        base: u32,
        pv: usize,
    ) {
        let pieces = raster::triangle::Pieces::Triples { elements, base, pv };
        raster::triangle::draw_pieces(
            fb,
            &self.st,
            self.shader.as_ref(),
            &self.verts,
            &self.prepared,
            pieces,
            |i, f| self.set_up_piece(pieces.get(i), f),
        );
    }

    /// Sets up and rasterizes the pending triangles in order.
    fn rasterize_pieces(&mut self, fb: &mut raster::Framebuffer) {
        let shader = self.shader.as_ref();
        if self.pieces.len() < FUSED_MIN_PIECES {
            let mut setups = Vec::with_capacity(self.pieces.len());
            for &piece in &self.pieces {
                self.set_up_piece(piece, &mut |t: &TriangleSetup| setups.push(t.clone()));
            }
            raster::triangle::rasterize_triangles(fb, &self.st, shader, &setups);
            self.pieces.clear();
            return;
        }
        // Triangles inside the view volume are read from the prepared vertices; the others
        // (clipped) through set_up_piece.
        let pieces = &self.pieces;
        raster::triangle::draw_pieces(
            fb,
            &self.st,
            shader,
            &self.verts,
            &self.prepared,
            raster::triangle::Pieces::Indexed(pieces),
            |i, f| self.set_up_piece(pieces[i], f),
        );
        self.pieces.clear();
    }
}

/// Finds, for each vertex of a glBegin/glEnd primitive joining a queue, a raw vertex of the
/// primitive queued just before with the same attributes (bit for bit) at the neighbouring
/// position (the row two consecutive strips or quad strips share, as gluSphere and
/// gluCylinder issue them), so that the vertex shares its slot: it would be transformed and
/// lit to the same result, since every raw vertex of a queue is lit with the same state
/// (state changes flush the queue, glMaterial lights what waits first).
#[derive(Default)]
pub(crate) struct RawIndex {
    /// The previous primitive's vertex slots among the raw vertices.
    prev: Vec<u32>,
}

impl RawIndex {
    /// Appends the vertices of `attrs` not found in `raw` to it, writing each vertex's slot
    /// in `raw` to `slots`.
    fn add(&mut self, raw: &mut Vec<VertexAttribs>, attrs: &[VertexAttribs], slots: &mut Vec<u32>) {
        slots.reserve(attrs.len());
        raw.reserve(attrs.len());
        let prev = &self.prev;
        for (i, a) in attrs.iter().enumerate() {
            let same = |j: usize| {
                let s = *prev.get(j)?;
                raw[s as usize].same_bits(a).then_some(s)
            };
            let slot = same(i + 1).or_else(|| same(i.wrapping_sub(1)));
            slots.push(slot.unwrap_or_else(|| {
                raw.push(*a);
                raw.len() as u32 - 1
            }));
        }
        self.prev.clear();
        self.prev.extend_from_slice(slots);
    }

    /// Forgets the previous primitive (its raw vertices were lit).
    fn clear(&mut self) {
        self.prev.clear();
    }
}

/// True when a vertex lies outside one of the six clip planes (§2.12).
fn needs_clipping(v: &Vertex) -> bool {
    let [x, y, z, w] = v.clip;
    x < -w || x > w || y < -w || y > w || z < -w || z > w
}

/// Vertices with a NaN or infinite coordinate are not drawn (a clean no-draw).
fn finite(v: &Vertex) -> bool {
    v.clip.iter().all(|c| c.is_finite())
}

const GL_FALSE_ENUM: GLenum = GL_FALSE as GLenum;
const GL_TRUE_ENUM: GLenum = GL_TRUE as GLenum;

pub(crate) fn compare_func(f: GLenum) -> raster::CompareFunc {
    use raster::CompareFunc::*;
    match f {
        GL_NEVER => Never,
        GL_LESS => Less,
        GL_EQUAL => Equal,
        GL_LEQUAL => Lequal,
        GL_GREATER => Greater,
        GL_NOTEQUAL => Notequal,
        GL_GEQUAL => Gequal,
        _ => Always,
    }
}

pub(crate) fn stencil_op(op: GLenum) -> raster::StencilOp {
    use raster::StencilOp::*;
    match op {
        GL_ZERO => Zero,
        GL_REPLACE => Replace,
        GL_INCR => Incr,
        GL_DECR => Decr,
        GL_INVERT => Invert,
        GL_INCR_WRAP => IncrWrap,
        GL_DECR_WRAP => DecrWrap,
        _ => Keep,
    }
}

pub(crate) fn blend_factor(f: GLenum) -> raster::BlendFactor {
    use raster::BlendFactor::*;
    match f {
        GL_ZERO => Zero,
        GL_ONE => One,
        GL_SRC_COLOR => SrcColor,
        GL_ONE_MINUS_SRC_COLOR => OneMinusSrcColor,
        GL_DST_COLOR => DstColor,
        GL_ONE_MINUS_DST_COLOR => OneMinusDstColor,
        GL_SRC_ALPHA => SrcAlpha,
        GL_ONE_MINUS_SRC_ALPHA => OneMinusSrcAlpha,
        GL_DST_ALPHA => DstAlpha,
        GL_ONE_MINUS_DST_ALPHA => OneMinusDstAlpha,
        _ => SrcAlphaSaturate,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tris(mode: GLenum, n: usize, path: DrawPath, flat: bool) -> Vec<([usize; 3], usize)> {
        let mut out = Vec::new();
        decompose(mode, n, path, flat, false, &mut |p| out.push(p));
        out.into_iter()
            .filter_map(|p| match p {
                Piece::Triangle(t, pv, _) => Some((t, pv)),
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
                        if let Piece::Triangle(t, pv, _) = p {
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
}

#[cfg(test)]
mod raw_index_tests {
    use super::*;
    use glam::{Vec3, Vec4};

    fn attribs(x: f32, red: f32) -> VertexAttribs {
        VertexAttribs {
            position: Vec4::new(x, 0.5, 0.0, 1.0),
            normal: Vec3::Z,
            color: Vec4::new(red, 0.0, 0.0, 1.0),
            secondary: Vec4::ZERO,
            color_varies: false,
        }
    }

    #[test]
    fn a_vertex_of_the_previous_primitive_shares_its_slot_until_the_index_is_cleared() {
        let mut index = RawIndex::default();
        let (mut raw, mut slots) = (Vec::new(), Vec::new());
        let (a, b, c) = (attribs(0.25, 1.0), attribs(0.75, 1.0), attribs(0.5, 1.0));
        // Same position and normal as `a`, another colour; and -0.0 against 0.0.
        let (a_red, zero, minus_zero) = (attribs(0.25, 0.5), attribs(0.0, 1.0), attribs(-0.0, 1.0));
        // Within one primitive nothing is shared.
        index.add(&mut raw, &[a, b, a, zero], &mut slots);
        assert_eq!(slots, [0, 1, 2, 3]);
        slots.clear();
        // The neighbours one before and one after in the previous primitive.
        index.add(&mut raw, &[b, a_red, b, minus_zero, zero, c], &mut slots);
        assert_eq!(slots, [1, 4, 1, 5, 3, 6]);
        slots.clear();
        assert_eq!(raw.len(), 7);
        // After the raw vertices are lit the index starts again.
        index.clear();
        raw.clear();
        index.add(&mut raw, &[minus_zero, c], &mut slots);
        assert_eq!(slots, [0, 1]);
    }
}
