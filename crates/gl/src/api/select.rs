//! Selection and feedback (GL 2.1 §5.2–5.3) as Mesa 22.3.6 does them on llvmpipe
//! (main/feedback.c, st_cb_feedback.c and the gallium draw module's pipeline; see
//! docs/mesa-findings.md "Selection and feedback"): primitives are decomposed as draw does,
//! clipped, culled, two-sided, unfilled, and then either written as feedback tokens
//! (window x, y, z, 1/(1/w), the vertex colour and texture coordinates) or recorded as hits
//! (window z of every vertex reaching the end of the pipeline). Hit records store
//! (GLuint)(z·f32(2^32 − 1)), which wraps to 0 for z = 1.

use raster::clip::{clip_line_generated, clip_triangle_edges, point_visible};
use raster::Vertex;

use crate::api::list::record;
use crate::assembly::DrawVertices;
use crate::context::Context;
use crate::convert::c_to_u32;
use crate::enums::*;
use crate::tnl::gouraud;
use crate::types::*;

/// GL_MAX_NAME_STACK_DEPTH.
pub const MAX_NAME_STACK_DEPTH: usize = 64;

/// The render mode with the feedback and selection state.
#[derive(Clone, Debug)]
pub(crate) struct RenderState {
    pub mode: GLenum,
    pub feedback_type: GLenum,
    /// Whether each vertex carries z, w, colour and texture coordinates.
    fb_mask: (bool, bool, bool, bool),
    pub feedback_size: usize,
    /// The values written (at most `feedback_size`).
    feedback: Vec<f32>,
    /// Values generated, including those past the end.
    feedback_count: usize,
    /// The feedback stage's "reset stipple counter" flag: the next line is
    /// GL_LINE_RESET_TOKEN. Set by unfilled triangles, kept across feedback sessions.
    line_reset: bool,
    pub select_size: usize,
    select: Vec<GLuint>,
    select_count: usize,
    hits: GLint,
    pub names: Vec<GLuint>,
    hit_flag: bool,
    hit_min: f32,
    hit_max: f32,
    /// glEdgeFlag was called inside glBegin/glEnd since the vertices were last flushed.
    pub edge_flag_sticky: bool,
}

impl Default for RenderState {
    fn default() -> Self {
        RenderState {
            mode: GL_RENDER,
            feedback_type: GL_2D,
            fb_mask: (false, false, false, false),
            feedback_size: 0,
            feedback: Vec::new(),
            feedback_count: 0,
            line_reset: false,
            select_size: 0,
            select: Vec::new(),
            select_count: 0,
            hits: 0,
            names: Vec::new(),
            hit_flag: false,
            hit_min: 1.0,
            hit_max: 0.0,
            edge_flag_sticky: false,
        }
    }
}

impl RenderState {
    fn token(&mut self, v: f32) {
        if self.feedback_count < self.feedback_size {
            self.feedback.push(v);
        }
        self.feedback_count += 1;
    }

    fn record(&mut self, v: GLuint) {
        if self.select_count < self.select_size {
            self.select.push(v);
        }
        self.select_count += 1;
    }

    fn update_hit(&mut self, z: f32) {
        self.hit_flag = true;
        if z < self.hit_min {
            self.hit_min = z;
        }
        if z > self.hit_max {
            self.hit_max = z;
        }
    }

    /// Writes the pending hit record, if any (feedback.c update_hit_record).
    fn write_hit(&mut self) {
        if !self.hit_flag {
            return;
        }
        let scale = u32::MAX as f32;
        let zmin = c_to_u32((scale * self.hit_min) as f64);
        let zmax = c_to_u32((scale * self.hit_max) as f64);
        self.record(self.names.len() as GLuint);
        self.record(zmin);
        self.record(zmax);
        for i in 0..self.names.len() {
            let n = self.names[i];
            self.record(n);
        }
        self.hit_flag = false;
        self.hit_min = 1.0;
        self.hit_max = -1.0;
        self.hits += 1;
    }

    fn reset_names(&mut self) {
        self.names.clear();
        self.hit_flag = false;
        self.hit_min = 1.0;
        self.hit_max = 0.0;
    }

    /// One feedback vertex: window x, y (y up), then z, w, colour, texture coordinates as
    /// the type asks.
    fn vertex(&mut self, win: [f32; 4], color: [f32; 4], tex: [f32; 4]) {
        let (z3, w4, col, tx) = self.fb_mask;
        self.token(win[0]);
        self.token(win[1]);
        if z3 {
            self.token(win[2]);
        }
        if w4 {
            self.token(win[3]);
        }
        if col {
            color.iter().for_each(|&c| self.token(c));
        }
        if tx {
            tex.iter().for_each(|&c| self.token(c));
        }
    }
}

/// A vertex at the end of the draw pipeline: window position (x, y up, z, 1/(1/w)), colour.
#[derive(Clone, Copy, Debug)]
struct FbVertex {
    win: [f32; 4],
    /// y in gallium's y-down space (for the facing determinant).
    y_down: f32,
    front: [f32; 4],
    back: [f32; 4],
    edge: bool,
}

impl Context {
    /// glFeedbackBuffer: `null` says the C pointer was NULL (GL_INVALID_VALUE with a
    /// positive size, and the size becomes 0). The values are kept by the context
    /// ([`Context::feedback_values`]); executed at once while a list is compiled. True when
    /// the buffer was accepted.
    pub fn feedback_buffer(&mut self, size: GLsizei, ty: GLenum, null: bool) -> bool {
        if self.inside_begin_end_else_flush() {
            return false;
        }
        let r = &mut self.render;
        if r.mode == GL_FEEDBACK {
            self.set_error(GL_INVALID_OPERATION);
            return false;
        }
        if size < 0 {
            self.set_error(GL_INVALID_VALUE);
            return false;
        }
        if null && size > 0 {
            r.feedback_size = 0;
            self.set_error(GL_INVALID_VALUE);
            return false;
        }
        r.fb_mask = match ty {
            GL_2D => (false, false, false, false),
            GL_3D => (true, false, false, false),
            GL_3D_COLOR => (true, false, true, false),
            GL_3D_COLOR_TEXTURE => (true, false, true, true),
            GL_4D_COLOR_TEXTURE => (true, true, true, true),
            _ => {
                self.set_error(GL_INVALID_ENUM);
                return false;
            }
        };
        r.feedback_type = ty;
        r.feedback_size = size as usize;
        r.feedback.clear();
        r.feedback_count = 0;
        true
    }

    /// The current render mode (GL_RENDER, GL_SELECT or GL_FEEDBACK).
    pub fn render_mode_now(&self) -> GLenum {
        self.render.mode
    }

    /// The feedback values written so far (after glRenderMode: the last session's).
    pub fn feedback_values(&self) -> &[GLfloat] {
        &self.render.feedback
    }

    /// glSelectBuffer (executed at once while a list is compiled). The records are kept by
    /// the context ([`Context::selection_values`]). True when the buffer was accepted.
    pub fn select_buffer(&mut self, size: GLsizei) -> bool {
        if self.inside_begin_end_else_flush() {
            return false;
        }
        if size < 0 {
            self.set_error(GL_INVALID_VALUE);
            return false;
        }
        let r = &mut self.render;
        if r.mode == GL_SELECT {
            self.set_error(GL_INVALID_OPERATION);
            return false;
        }
        r.select_size = size as usize;
        r.select.clear();
        r.select_count = 0;
        r.hit_flag = false;
        r.hit_min = 1.0;
        r.hit_max = 0.0;
        true
    }

    /// The selection records written so far.
    pub fn selection_values(&self) -> &[GLuint] {
        &self.render.select
    }

    /// glRenderMode: returns the hit count or feedback value count of the mode left (−1 on
    /// overflow). Entering GL_SELECT / GL_FEEDBACK without a buffer records
    /// GL_INVALID_OPERATION but enters the mode, as Mesa does.
    pub fn render_mode(&mut self, mode: GLenum) -> GLint {
        if self.inside_begin_end_else_flush() {
            return 0;
        }
        self.flush_current();
        self.flush_bitmaps();
        if !matches!(mode, GL_RENDER | GL_SELECT | GL_FEEDBACK) {
            self.set_error(GL_INVALID_ENUM);
            return 0;
        }
        let r = &mut self.render;
        let result = match r.mode {
            GL_SELECT => {
                r.write_hit();
                let res = if r.select_count > r.select_size {
                    -1
                } else {
                    r.hits
                };
                r.select_count = 0;
                r.hits = 0;
                r.reset_names();
                res
            }
            GL_FEEDBACK => {
                let res = if r.feedback_count > r.feedback_size {
                    -1
                } else {
                    r.feedback_count as GLint
                };
                r.feedback_count = 0;
                res
            }
            _ => 0,
        };
        match mode {
            GL_SELECT => {
                r.select.clear();
                if r.select_size == 0 {
                    self.set_error(GL_INVALID_OPERATION);
                }
            }
            GL_FEEDBACK => {
                r.feedback.clear();
                if r.feedback_size == 0 {
                    self.set_error(GL_INVALID_OPERATION);
                }
            }
            _ => {}
        }
        self.render.mode = mode;
        result
    }

    /// glInitNames (ignored outside GL_SELECT).
    pub fn init_names(&mut self) {
        record!(self, move |c: &mut Context| c.init_names());
        if self.inside_begin_end_else_flush() || self.render.mode != GL_SELECT {
            return;
        }
        self.render.write_hit();
        self.render.reset_names();
    }

    /// glLoadName: GL_INVALID_OPERATION with an empty stack.
    pub fn load_name(&mut self, name: GLuint) {
        record!(self, move |c: &mut Context| c.load_name(name));
        if self.inside_begin_end_else_flush() || self.render.mode != GL_SELECT {
            return;
        }
        if self.render.names.is_empty() {
            return self.set_error(GL_INVALID_OPERATION);
        }
        self.render.write_hit();
        if let Some(top) = self.render.names.last_mut() {
            *top = name;
        }
    }

    /// glPushName: GL_STACK_OVERFLOW beyond GL_MAX_NAME_STACK_DEPTH.
    pub fn push_name(&mut self, name: GLuint) {
        record!(self, move |c: &mut Context| c.push_name(name));
        if self.inside_begin_end_else_flush() || self.render.mode != GL_SELECT {
            return;
        }
        if self.render.names.len() >= MAX_NAME_STACK_DEPTH {
            return self.set_error(GL_STACK_OVERFLOW);
        }
        self.render.write_hit();
        self.render.names.push(name);
    }

    /// glPopName: GL_STACK_UNDERFLOW on an empty stack.
    pub fn pop_name(&mut self) {
        record!(self, move |c: &mut Context| c.pop_name());
        if self.inside_begin_end_else_flush() || self.render.mode != GL_SELECT {
            return;
        }
        if self.render.names.is_empty() {
            return self.set_error(GL_STACK_UNDERFLOW);
        }
        self.render.write_hit();
        self.render.names.pop();
    }

    /// glPassThrough (feedback mode only).
    pub fn pass_through(&mut self, token: GLfloat) {
        record!(self, move |c: &mut Context| c.pass_through(token));
        if self.inside_begin_end_else_flush() || self.render.mode != GL_FEEDBACK {
            return;
        }
        self.render.token(GL_PASS_THROUGH_TOKEN as f32);
        self.render.token(token);
    }

    /// Records window depth `z` as a hit in selection mode (glRasterPos, glWindowPos).
    pub(crate) fn select_hit(&mut self, z: f32) {
        if self.render.mode == GL_SELECT {
            self.render.update_hit(z);
        }
    }

    /// The feedback of a pixel operation: its token and the raster position, colour and
    /// texture coordinates.
    pub(crate) fn feedback_raster(&mut self, token: GLenum) {
        let rp = self.raster_pos;
        self.render.token(token as f32);
        self.render.vertex(
            rp.position.to_array(),
            rp.color.to_array(),
            rp.tex_coord[0].to_array(),
        );
    }

    /// The texture coordinates of feedback vertices (st_cb_feedback.c feedback_vertex): the
    /// vertex program's TEX0 output when it has one, else the current texture coordinates
    /// as given (no texture matrix). Without texturing the fixed-function program writes no
    /// texture coordinates. Texturing hook: when a texture unit 0 is enabled and complete,
    /// this becomes each vertex's transformed coordinates.
    fn feedback_tex_coord(&self) -> [f32; 4] {
        self.current.tex_coord[0].to_array()
    }

    /// A draw in selection or feedback mode: nothing reaches the framebuffer.
    pub(crate) fn feedback_draw(
        &mut self,
        mode: GLenum,
        verts: DrawVertices,
        elements: Option<&[u32]>,
        edge_flags: &[bool],
    ) {
        let verts = match verts {
            DrawVertices::Processed(v) | DrawVertices::Prepared(v, _, _) => v,
            // Feedback reads positions and colours only (the texture coordinates are the
            // current ones, see `tex` below): the narrow prefix of each wide vertex.
            DrawVertices::Wide(w) => w
                .iter()
                .map(|v| Vertex {
                    clip: v.clip,
                    var: std::array::from_fn(|i| v.var[i]),
                })
                .collect(),
            DrawVertices::Deferred(attrs) => {
                let mut v = Vec::new();
                self.process_vertices(&attrs, &mut v, None);
                v
            }
        };
        let order: Vec<usize> = match elements {
            Some(e) => e.iter().map(|&i| i as usize).collect(),
            None => (0..verts.len()).collect(),
        };
        // Edge flags are indexed by position in the primitive.
        let edge = |pos: usize| edge_flags.get(pos).copied().unwrap_or(true);
        let st = self.raster_state(gouraud::COUNT);
        let fbh = self.fb.info().height;
        let tex = self.feedback_tex_coord();
        let two_side = self.lighting.lighting && self.lighting.two_side && !self.phong_active();
        let cull = self.raster.cull_face.then_some(self.raster.cull_face_mode);
        let front_ccw = self.raster.front_face == GL_CCW;
        let unfilled = self.raster.polygon_mode;
        let first = self.raster.provoking_first;
        let color_of = |v: &Vertex, back: bool| -> [f32; 4] {
            let o = if back { gouraud::BACK } else { gouraud::FRONT };
            [v.var[o], v.var[o + 1], v.var[o + 2], v.var[o + 3]]
        };
        let win = |v: &Vertex, generated: bool, e: bool| -> FbVertex {
            let w = if generated {
                st.to_window_clipped(v, fbh)
            } else {
                st.to_window(v, fbh)
            };
            FbVertex {
                win: [w.x, fbh as f32 - w.y_down, w.z, 1.0 / w.inv_w],
                y_down: w.y_down,
                front: color_of(v, false),
                back: color_of(v, true),
                edge: e,
            }
        };
        let mut out = FeedbackSink {
            r: &mut self.render,
            tex,
        };
        for_each_prim(mode, order.len(), !first, &mut |p| match p {
            DrawPrim::Point(i) => {
                let v = &verts[order[i]];
                if point_visible(v) {
                    out.point(&win(v, false, true));
                }
            }
            DrawPrim::Line(a, b) => {
                let va = &verts[order[a]];
                let vb = &verts[order[b]];
                if let Some((l, g)) = clip_line_generated([va, vb], gouraud::COUNT) {
                    out.line(&win(&l[0], g[0], true), &win(&l[1], g[1], true));
                }
            }
            DrawPrim::Tri(idx, flags) => {
                let vs = idx.map(|i| &verts[order[i]]);
                // An edge is drawn when the primitive's flag and its first vertex's
                // glEdgeFlag allow it.
                let eflags: [bool; 3] =
                    std::array::from_fn(|k| flags & (1 << k) != 0 && edge(idx[k]));
                let Some(poly) = clip_triangle_edges(vs, gouraud::COUNT, eflags) else {
                    return;
                };
                let tris: Vec<([FbVertex; 3], u32)> = if !poly.clipped {
                    let fv: [FbVertex; 3] =
                        std::array::from_fn(|k| win(vs[k], false, edge(idx[k])));
                    vec![(fv, flags)]
                } else {
                    emit_poly(&poly, first, |k| {
                        win(&poly.verts[k], poly.generated[k], poly.vertex_edge[k])
                    })
                };
                for (t, f) in tris {
                    out.tri(t, f, cull, front_ccw, two_side, unfilled);
                }
            }
        });
    }
}

/// DRAW_PIPE_RESET_STIPPLE; bits 0–2 are DRAW_PIPE_EDGE_FLAG_0..2 (edges v0→v1, v1→v2,
/// v2→v0).
const RESET: u32 = 8;

enum DrawPrim {
    Point(usize),
    Line(usize, usize),
    /// Vertex positions and flags.
    Tri([usize; 3], u32),
}

/// The draw module's decomposition (draw_decompose_tmp.h) of `n` vertices of `mode`;
/// `last` is the last-vertex provoking convention. Quads use the "flat-shade last" order
/// (GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION is false).
fn for_each_prim(mode: GLenum, n: usize, last: bool, out: &mut impl FnMut(DrawPrim)) {
    const ALL: u32 = 7;
    match mode {
        GL_POINTS => (0..n).for_each(|i| out(DrawPrim::Point(i))),
        GL_LINES => (0..n / 2).for_each(|k| out(DrawPrim::Line(2 * k, 2 * k + 1))),
        GL_LINE_STRIP | GL_LINE_LOOP if n >= 2 => {
            (1..n).for_each(|i| out(DrawPrim::Line(i - 1, i)));
            if mode == GL_LINE_LOOP {
                out(DrawPrim::Line(n - 1, 0));
            }
        }
        GL_TRIANGLES => {
            (0..n / 3).for_each(|k| out(DrawPrim::Tri([3 * k, 3 * k + 1, 3 * k + 2], RESET | ALL)))
        }
        GL_TRIANGLE_STRIP => {
            for i in 0..n.saturating_sub(2) {
                let t = if last {
                    if i & 1 == 1 {
                        [i + 1, i, i + 2]
                    } else {
                        [i, i + 1, i + 2]
                    }
                } else if i & 1 == 1 {
                    [i, i + 2, i + 1]
                } else {
                    [i, i + 1, i + 2]
                };
                out(DrawPrim::Tri(t, RESET | ALL));
            }
        }
        GL_TRIANGLE_FAN => {
            for i in 0..n.saturating_sub(2) {
                let t = if last {
                    [0, i + 1, i + 2]
                } else {
                    [i + 1, i + 2, 0]
                };
                out(DrawPrim::Tri(t, RESET | ALL));
            }
        }
        GL_QUADS => {
            for q in 0..n / 4 {
                let (v0, v1, v2, v3) = (4 * q, 4 * q + 1, 4 * q + 2, 4 * q + 3);
                if last {
                    out(DrawPrim::Tri([v0, v1, v3], RESET | 1 | 4));
                    out(DrawPrim::Tri([v1, v2, v3], 1 | 2));
                } else {
                    out(DrawPrim::Tri([v3, v0, v1], RESET | 1 | 2));
                    out(DrawPrim::Tri([v3, v1, v2], 2 | 4));
                }
            }
        }
        GL_QUAD_STRIP => {
            let mut i = 0;
            while i + 3 < n {
                let (v0, v1, v2, v3) = (i, i + 1, i + 2, i + 3);
                if last {
                    out(DrawPrim::Tri([v2, v0, v3], RESET | 1 | 4));
                    out(DrawPrim::Tri([v0, v1, v3], 1 | 2));
                } else {
                    out(DrawPrim::Tri([v3, v2, v0], RESET | 1 | 2));
                    out(DrawPrim::Tri([v3, v0, v1], 2 | 4));
                }
                i += 2;
            }
        }
        GL_POLYGON if n >= 3 => {
            let (mut flags, next, finish) = if last {
                (RESET | 1 | 4, 1, 2)
            } else {
                (RESET | 2 | 1, 2, 4)
            };
            for i in 0..n - 2 {
                if i + 3 == n {
                    flags |= finish;
                }
                let t = if last {
                    [i + 1, i + 2, 0]
                } else {
                    [0, i + 1, i + 2]
                };
                out(DrawPrim::Tri(t, flags));
                flags = next;
            }
        }
        _ => {}
    }
}

/// draw_pipe_clip.c emit_poly: the clipped polygon as a fan around its first vertex with
/// the edge flags of the polygon's edges.
fn emit_poly(
    poly: &raster::clip::ClippedPolygon,
    first: bool,
    win: impl Fn(usize) -> FbVertex,
) -> Vec<([FbVertex; 3], u32)> {
    let n = poly.len;
    let (edge_first, edge_middle, edge_last) = if first { (1, 2, 4) } else { (4, 1, 2) };
    let edge_first = if poly.edge[0] { edge_first } else { 0 };
    let mut flags = RESET | edge_first | edge_middle;
    let mut out = Vec::new();
    for i in 2..n {
        let t = if first {
            [win(0), win(i - 1), win(i)]
        } else {
            [win(i - 1), win(i), win(0)]
        };
        if !poly.edge[i - 1] {
            flags &= !edge_middle;
        }
        if i == n - 1 && poly.edge[i] {
            flags |= edge_last;
        }
        out.push((t, flags));
        flags = edge_middle;
    }
    out
}

/// The stages after the clipper: cull, two-side, unfilled, and the feedback or select end.
struct FeedbackSink<'a> {
    r: &'a mut RenderState,
    tex: [f32; 4],
}

impl FeedbackSink<'_> {
    fn point(&mut self, v: &FbVertex) {
        if self.r.mode == GL_SELECT {
            return self.r.update_hit(v.win[2]);
        }
        self.r.token(GL_POINT_TOKEN as f32);
        self.r.vertex(v.win, v.front, self.tex);
    }

    fn line(&mut self, a: &FbVertex, b: &FbVertex) {
        if self.r.mode == GL_SELECT {
            self.r.update_hit(a.win[2]);
            return self.r.update_hit(b.win[2]);
        }
        let tok = if std::mem::take(&mut self.r.line_reset) {
            GL_LINE_RESET_TOKEN
        } else {
            GL_LINE_TOKEN
        };
        self.r.token(tok as f32);
        self.r.vertex(a.win, a.front, self.tex);
        self.r.vertex(b.win, b.front, self.tex);
    }

    fn tri(
        &mut self,
        t: [FbVertex; 3],
        flags: u32,
        cull: Option<GLenum>,
        front_ccw: bool,
        two_side: bool,
        mode: [GLenum; 2],
    ) {
        let need_det = cull.is_some() || two_side || mode != [GL_FILL; 2];
        let mut t = t;
        let mut back_facing = false;
        if need_det {
            // draw_pipe_cull.c: the determinant in gallium's y-down window space.
            let ex = t[0].win[0] - t[2].win[0];
            let ey = t[0].y_down - t[2].y_down;
            let fx = t[1].win[0] - t[2].win[0];
            let fy = t[1].y_down - t[2].y_down;
            let det = ex * fy - ey * fx;
            if det == 0.0 || det.is_nan() {
                return;
            }
            let ccw = det < 0.0;
            back_facing = ccw != front_ccw;
            let culled = match cull {
                Some(GL_FRONT) => !back_facing,
                Some(GL_BACK) => back_facing,
                Some(_) => true,
                None => false,
            };
            if culled {
                return;
            }
            if two_side && back_facing {
                for v in t.iter_mut() {
                    v.front = v.back;
                }
            }
        }
        match mode[back_facing as usize] {
            GL_LINE => {
                if flags & RESET != 0 {
                    self.r.line_reset = true;
                }
                if flags & 4 != 0 && t[2].edge {
                    self.line(&t[2], &t[0]);
                }
                if flags & 1 != 0 && t[0].edge {
                    self.line(&t[0], &t[1]);
                }
                if flags & 2 != 0 && t[1].edge {
                    self.line(&t[1], &t[2]);
                }
            }
            GL_POINT => {
                if flags & 1 != 0 && t[0].edge {
                    self.point(&t[0]);
                }
                if flags & 2 != 0 && t[1].edge {
                    self.point(&t[1]);
                }
                if flags & 4 != 0 && t[2].edge {
                    self.point(&t[2]);
                }
            }
            _ => {
                if self.r.mode == GL_SELECT {
                    for v in &t {
                        self.r.update_hit(v.win[2]);
                    }
                    return;
                }
                self.r.token(GL_POLYGON_TOKEN as f32);
                self.r.token(3.0);
                for v in &t {
                    self.r.vertex(v.win, v.front, self.tex);
                }
            }
        }
    }
}
