//! The raster queue: the filled triangles of consecutive draws that share the raster state
//! and Gouraud shader, with their vertices (processed, or attributes still to be lit), drawn
//! together at the next flush point or when full (on the worker threads, as a framebuffer
//! job: `crate::raster_job`). Every state change flushes it first
//! ([`Context::flush_vertices`]).

use raster::schedule::{IndexedTriangle, Pieces, Window};
use raster::setup::{PreparedVertex, Preparer};
use raster::{RasterState, Shader, Vertex, WideVertex, MAX_VARYINGS, WIDE_VARYINGS};
use std::sync::Arc;

use super::decompose::{decompose, strip_pieces, DrawPath, Piece};
use crate::context::Context;
use crate::enums::*;
use crate::raster_job::Ahead;
use crate::tnl::VertexAttribs;
use crate::types::*;

impl Context {
    /// Queues the filled triangles of a draw whose vertices are still to be lit: the
    /// attributes join the queue's and are lit in one batch (on the worker threads) before
    /// the queue is rasterized.
    pub(crate) fn queue_deferred(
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
    pub(crate) fn process_queue_raw<const N: usize>(&mut self, q: &mut RasterQueue<N>)
    where
        raster::Widths: raster::Width<N>,
    {
        q.light_raw(&self.vertex_program());
    }

    /// Lights every deferred vertex (queued and in the open primitive) before a change of
    /// the material they were issued with.
    pub(crate) fn settle_vertices(&mut self) {
        self.wide_program = None;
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
            // Deferred primitives have narrow vertices.
            if let super::Verts::Narrow(v) = &mut p.vertices {
                self.process_vertices(&p.attribs, v, None);
            }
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
    pub(crate) fn take_queue<const N: usize>(
        &mut self,
        st: RasterState,
        phong: bool,
        shader: Box<dyn Shader>,
    ) -> RasterQueue<N>
    where
        Context: QueueSlot<N>,
        raster::Widths: raster::Width<N>,
    {
        // The application thread is about to add to a queue while the workers may still be
        // drawing the one before: one of them may wait for another queued behind this thread
        // on its CPU.
        raster::threads::yield_to_spinning_workers();
        let key = (!phong).then(|| self.gouraud_key());
        match <Context as QueueSlot<N>>::slot(self).take() {
            Some(q) if key.is_some() && q.key == key && q.st == st => q,
            q => {
                if let Some(q) = q {
                    self.rasterize_queue(q);
                }
                // A queue of the other width goes first (draws stay in order).
                self.flush_raster_queue();
                RasterQueue {
                    st,
                    key,
                    shader,
                    height: self.fb.info().height,
                    verts: <Context as QueueSlot<N>>::vertex_buffer(self),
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
    fn rasterize_queue<const N: usize>(&mut self, mut q: RasterQueue<N>)
    where
        Context: QueueSlot<N>,
        raster::Widths: raster::Width<N>,
    {
        let prog = (!q.raw.is_empty()).then(|| self.vertex_program());
        let (prog, ahead) = match prog {
            Some(prog)
                if q.raw.len() >= AHEAD_MIN_VERTICES && raster::threads::raster_threads() > 1 =>
            {
                (
                    None,
                    Some(q.light_ahead(prog, <Context as QueueSlot<N>>::lit_buffers(self))),
                )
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
            <Context as QueueSlot<N>>::recyclable(q)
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
        if let Some(q) = self.wide_queue.take() {
            self.rasterize_queue(q);
        }
    }
}

/// The context's queue and buffers for vertices of width `N`: narrow queues hand their
/// buffers back for the next queue; wide ones (texturing) are rarer and allocate afresh.
pub(crate) trait QueueSlot<const N: usize> {
    /// The waiting queue of this width.
    fn slot(&mut self) -> &mut Option<RasterQueue<N>>;
    /// An empty vertex buffer for a new queue or draw.
    fn vertex_buffer(&mut self) -> Vec<Vertex<N>>;
    /// Keeps a draw's vertex buffer for the next one.
    fn keep_vertices(&mut self, verts: Vec<Vertex<N>>);
    /// The queue a finished job hands back to be recycled.
    fn recyclable(q: RasterQueue<N>) -> Option<RasterQueue>;
    /// Buffers for vertices lit ahead.
    fn lit_buffers(&mut self) -> &mut Vec<LitChunk<N>>;
}

impl QueueSlot<MAX_VARYINGS> for Context {
    fn slot(&mut self) -> &mut Option<RasterQueue> {
        &mut self.raster_queue
    }
    fn vertex_buffer(&mut self) -> Vec<Vertex> {
        std::mem::take(&mut self.scratch.verts)
    }
    fn keep_vertices(&mut self, verts: Vec<Vertex>) {
        self.scratch.keep_vertices(verts);
    }
    fn recyclable(q: RasterQueue) -> Option<RasterQueue> {
        Some(q)
    }
    fn lit_buffers(&mut self) -> &mut Vec<LitChunk> {
        &mut self.scratch.lit
    }
}

impl QueueSlot<WIDE_VARYINGS> for Context {
    fn slot(&mut self) -> &mut Option<RasterQueue<WIDE_VARYINGS>> {
        &mut self.wide_queue
    }
    fn vertex_buffer(&mut self) -> Vec<WideVertex> {
        Vec::new()
    }
    fn keep_vertices(&mut self, _verts: Vec<WideVertex>) {}
    fn recyclable(_q: RasterQueue<WIDE_VARYINGS>) -> Option<RasterQueue> {
        None
    }
    fn lit_buffers(&mut self) -> &mut Vec<LitChunk<WIDE_VARYINGS>> {
        &mut self.scratch.wide_lit
    }
}

/// A queue with this many vertices to light is lit ahead (`RasterQueue::light_ahead`).
const AHEAD_MIN_VERTICES: usize = 2048;
/// Vertices per chunk lit ahead.
const AHEAD_CHUNK: usize = 1024;

/// Queued triangles rasterized at once (about 0.5 MB of indices).
const WINDOW: usize = 16 * 1024;
/// A queue holding this many vertices is rasterized at the end of the draw.
const QUEUE_MAX_VERTICES: usize = 256 * 1024;

/// Filled triangles waiting to be set up and rasterized, with the state they were drawn in.
/// Consecutive draws with the same raster state and Gouraud shader share one queue, so that
/// many small glBegin/glEnd blocks are rasterized together (on several threads); every state
/// change flushes it first ([`Context::flush_vertices`]).
pub(crate) struct RasterQueue<const N: usize = MAX_VARYINGS> {
    st: RasterState,
    /// The Gouraud shader's (two-sided, secondary); None (Phong) never joins another draw.
    key: Option<(bool, bool)>,
    shader: Box<dyn Shader>,
    /// The framebuffer height the positions were prepared for.
    height: usize,
    /// Processed vertices of the queued draws, their clip masks and window positions.
    verts: Vec<Vertex<N>>,
    /// Vertices still to be lit, numbered after `verts`.
    raw: Vec<VertexAttribs>,
    /// Finds the previous primitive's raw vertices again (shared rows of strips).
    raw_index: RawIndex,
    prepared: Vec<PreparedVertex>,
    /// Triangles not yet rasterized: vertex indices and provoking vertex (the queue holds
    /// fewer than 2^32 vertices: one draw's count is a GLsizei, the queue's earlier draws
    /// fewer than QUEUE_MAX_VERTICES).
    pieces: Vec<IndexedTriangle>,
    /// The buffers of the chunks lit ahead, to be reused.
    lit: Vec<LitChunk<N>>,
}

/// A chunk of a queue's raw vertices, lit, and their prepared forms.
pub(crate) type LitChunk<const N: usize = MAX_VARYINGS> = (Vec<Vertex<N>>, Vec<PreparedVertex>);

/// A queue's raw vertices being lit ahead, chunk by chunk.
struct LitAhead<const N: usize> {
    raw: Arc<Vec<VertexAttribs>>,
    chunks: Vec<Arc<Ahead<LitChunk<N>>>>,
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
}

impl<const N: usize> RasterQueue<N>
where
    raster::Widths: raster::Width<N>,
{
    /// Starts lighting the raw vertices with `prog` (their state) in chunks on the worker
    /// threads (`crate::raster_job::Ahead`), into buffers from `bufs`.
    fn light_ahead(
        &mut self,
        prog: crate::tnl::VertexProgram,
        bufs: &mut Vec<LitChunk<N>>,
    ) -> LitAhead<N> {
        let prep = Preparer::new(&self.st, self.height);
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
    fn take_lit(&mut self, a: LitAhead<N>) {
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
        let prep = Preparer::new(&self.st, self.height);
        prog.light(
            &self.raw,
            &mut self.verts,
            Some((&mut self.prepared, &prep)),
        );
        self.raw.clear();
        self.raw_index.clear();
    }

    /// The queue's raster state.
    pub(crate) fn state(&self) -> &RasterState {
        &self.st
    }

    /// Whether vertices wait to be lit.
    pub(crate) fn has_raw(&self) -> bool {
        !self.raw.is_empty()
    }

    /// Appends a draw's processed vertices (taking the buffer when the queue has none yet:
    /// `verts` then holds the queue's empty one); returns the slot of the first.
    pub(crate) fn append_vertices(&mut self, verts: &mut Vec<Vertex<N>>) -> usize {
        let base = self.verts.len();
        if base == 0 {
            std::mem::swap(&mut self.verts, verts);
        } else {
            self.verts.extend_from_slice(verts);
        }
        base
    }

    /// Appends the prepared forms of the vertices just appended (`p` is left empty, to be
    /// reused).
    pub(crate) fn append_prepared(&mut self, p: &mut Vec<PreparedVertex>) {
        if self.prepared.is_empty() {
            std::mem::swap(&mut self.prepared, p);
        } else {
            self.prepared.extend_from_slice(p);
        }
        p.clear();
    }

    /// Prepares the vertices from slot `base` on.
    pub(crate) fn prepare_from(&mut self, base: usize) {
        raster::prepare_vertices(
            &self.st,
            self.height,
            &self.verts[base..],
            &mut self.prepared,
        );
    }

    /// Queues one triangle, drawing the queue when it holds a window of them.
    #[inline]
    pub(crate) fn push_piece(&mut self, fb: &mut raster::Framebuffer, piece: IndexedTriangle) {
        self.pieces.push(piece);
        if self.pieces.len() >= WINDOW {
            self.rasterize_pieces(fb);
        }
    }

    /// Queues independent triangles given as index triples `e` (each index plus `base`;
    /// provoking vertex the `pv`-th), window by window without a call per triangle.
    pub(crate) fn push_triples(
        &mut self,
        fb: &mut raster::Framebuffer,
        e: &[u32],
        base: usize,
        pv: usize,
    ) {
        for tris in e[..e.len() / 3 * 3].chunks(3 * WINDOW) {
            let room = WINDOW.saturating_sub(self.pieces.len());
            let (now, later) = tris.split_at((3 * room).min(tris.len()));
            for part in [now, later] {
                self.pieces.extend(part.chunks_exact(3).map(|t| {
                    let v = [t[0], t[1], t[2]].map(|i| (base + i as usize) as u32);
                    (v, v[pv])
                }));
                if self.pieces.len() >= WINDOW {
                    self.rasterize_pieces(fb);
                }
            }
        }
    }

    /// Whether the queue holds enough vertices to be drawn now.
    pub(crate) fn is_full(&self) -> bool {
        self.verts.len() >= QUEUE_MAX_VERTICES
    }

    /// Rasterizes independent triangles given as index triples (each index plus `base`;
    /// provoking vertex the `pv`-th), read in place.
    pub(crate) fn rasterize_triples(
        &self,
        fb: &mut raster::Framebuffer,
        elements: &[u32],
        base: u32,
        pv: usize,
    ) {
        let pieces = Pieces::Triples { elements, base, pv };
        self.rasterize(fb, pieces);
    }

    /// Rasterizes the pending triangles in order.
    pub(crate) fn rasterize_pieces(&mut self, fb: &mut raster::Framebuffer) {
        if self.pieces.is_empty() {
            return;
        }
        let pieces = std::mem::take(&mut self.pieces);
        self.rasterize(fb, Pieces::Indexed(&pieces));
        self.pieces = pieces;
        self.pieces.clear();
    }

    fn rasterize(&self, fb: &mut raster::Framebuffer, pieces: Pieces<'_>) {
        let w = Window {
            verts: &self.verts,
            prepared: &self.prepared,
            pieces,
        };
        raster::draw_pieces(fb, &self.st, self.shader.as_ref(), w);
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
