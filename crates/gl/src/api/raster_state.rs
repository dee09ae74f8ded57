//! Rasterization, per-fragment and framebuffer-control commands (GL 2.1 §2.11.1, §3.3–3.5,
//! §4.1–4.2): viewport, depth, culling, point/line size, scissor, blending, clears.

use raster::framebuffer::ClearRequest;

use crate::api::list::record;
use crate::context::Context;
use crate::enums::*;
use crate::types::*;

/// Largest viewport dimension (GL_MAX_VIEWPORT_DIMS), as llvmpipe.
pub const MAX_VIEWPORT: GLint = 16384;

fn is_compare_func(f: GLenum) -> bool {
    (GL_NEVER..=GL_ALWAYS).contains(&f)
}

fn is_blend_factor(f: GLenum, dst: bool) -> bool {
    matches!(
        f,
        GL_ZERO
            | GL_ONE
            | GL_SRC_COLOR
            | GL_ONE_MINUS_SRC_COLOR
            | GL_DST_COLOR
            | GL_ONE_MINUS_DST_COLOR
            | GL_SRC_ALPHA
            | GL_ONE_MINUS_SRC_ALPHA
            | GL_DST_ALPHA
            | GL_ONE_MINUS_DST_ALPHA
    ) || (!dst && f == GL_SRC_ALPHA_SATURATE)
}

impl Context {
    /// glViewport: negative sizes are GL_INVALID_VALUE; sizes clamp to GL_MAX_VIEWPORT_DIMS.
    pub fn viewport(&mut self, x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
        record!(self, move |c: &mut Context| c.viewport(x, y, width, height));
        if self.inside_begin_end_else_flush() {
            return;
        }
        if width < 0 || height < 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        self.raster.viewport = [x, y, width.min(MAX_VIEWPORT), height.min(MAX_VIEWPORT)];
    }

    /// glDepthRange: both values clamp to [0, 1].
    pub fn depth_range(&mut self, near: GLclampd, far: GLclampd) {
        record!(self, move |c: &mut Context| c.depth_range(near, far));
        if self.inside_begin_end_else_flush() {
            return;
        }
        // Stored as floats, as Mesa's gl_viewport_attrib (glGetDoublev returns the float).
        let f = |v: f64| v.clamp(0.0, 1.0) as f32 as f64;
        self.raster.depth_range = [f(near), f(far)];
    }

    /// glDepthFunc.
    pub fn depth_func(&mut self, func: GLenum) {
        record!(self, move |c: &mut Context| c.depth_func(func));
        if self.inside_begin_end_else_flush() {
            return;
        }
        if !is_compare_func(func) {
            return self.set_error(GL_INVALID_ENUM);
        }
        self.raster.depth_func = func;
    }

    /// glDepthMask.
    pub fn depth_mask(&mut self, flag: GLboolean) {
        record!(self, move |c: &mut Context| c.depth_mask(flag));
        if self.inside_begin_end_else_flush() {
            return;
        }
        self.raster.depth_mask = flag != 0;
    }

    /// glColorMask.
    pub fn color_mask(&mut self, r: GLboolean, g: GLboolean, b: GLboolean, a: GLboolean) {
        record!(self, move |c: &mut Context| c.color_mask(r, g, b, a));
        if self.inside_begin_end_else_flush() {
            return;
        }
        self.raster.color_mask = [r != 0, g != 0, b != 0, a != 0];
    }

    /// glClearColor: stored unclamped (a float buffer clears to the raw values); glGet
    /// returns it clamped while fragment colours are clamped, as Mesa's get.c does.
    pub fn clear_color(&mut self, r: GLclampf, g: GLclampf, b: GLclampf, a: GLclampf) {
        record!(self, move |c: &mut Context| c.clear_color(r, g, b, a));
        if self.inside_begin_end_else_flush() {
            return;
        }
        self.raster.clear_color = glam::Vec4::new(r, g, b, a);
    }

    /// glClearDepth: clamps to [0, 1].
    pub fn clear_depth(&mut self, depth: GLclampd) {
        record!(self, move |c: &mut Context| c.clear_depth(depth));
        if self.inside_begin_end_else_flush() {
            return;
        }
        self.raster.clear_depth = depth.clamp(0.0, 1.0);
    }

    /// glClearStencil.
    pub fn clear_stencil(&mut self, s: GLint) {
        record!(self, move |c: &mut Context| c.clear_stencil(s));
        if self.inside_begin_end_else_flush() {
            return;
        }
        self.raster.clear_stencil = s;
    }

    /// glClear (§4.2.3): honours the scissor box and the colour mask.
    pub fn clear(&mut self, mask: GLbitfield) {
        record!(self, move |c: &mut Context| c.clear(mask));
        let known =
            GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
        if mask & !known != 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        if self.inside_begin_end_else_flush() {
            return;
        }
        if self.render.mode != GL_RENDER {
            return;
        }
        self.flush_current();
        self.flush_bitmaps();
        if mask & GL_ACCUM_BUFFER_BIT != 0 {
            self.clear_accum_buffer();
        }
        let r = &self.raster;
        let color = mask & GL_COLOR_BUFFER_BIT != 0 && self.buffers.draw != GL_NONE;
        let req = ClearRequest {
            color: color.then_some(r.clear_color.to_array()),
            depth: (mask & GL_DEPTH_BUFFER_BIT != 0 && r.depth_mask).then_some(r.clear_depth),
            stencil: (mask & GL_STENCIL_BUFFER_BIT != 0).then_some(r.clear_stencil as u8),
        };
        let scissor = r.scissor_test.then(|| raster::Rect {
            x: r.scissor[0],
            y: r.scissor[1],
            width: r.scissor[2],
            height: r.scissor[3],
        });
        let cm = r.color_mask;
        let stencil_mask = r.stencil_write_mask as u8;
        let mut req = req;
        // glStencilMask applies to glClear (§4.2.3): a partial mask keeps the other bits.
        let masked_stencil = req.stencil.filter(|_| stencil_mask != 0xff);
        if masked_stencil.is_some() {
            req.stencil = None;
        }
        self.fb_generation += 1;
        // A job on the worker threads after the queue before it (`crate::raster_job`), so
        // that the application issues the next vertices meanwhile.
        self.spawn_framebuffer_job(move |fb| {
            clear_framebuffer(fb, &req, scissor, cm, masked_stencil, stencil_mask);
            None
        });
    }

    /// glCullFace.
    pub fn cull_face(&mut self, mode: GLenum) {
        record!(self, move |c: &mut Context| c.cull_face(mode));
        if self.inside_begin_end_else_flush() {
            return;
        }
        if !matches!(mode, GL_FRONT | GL_BACK | GL_FRONT_AND_BACK) {
            return self.set_error(GL_INVALID_ENUM);
        }
        self.raster.cull_face_mode = mode;
    }

    /// glFrontFace.
    pub fn front_face(&mut self, mode: GLenum) {
        record!(self, move |c: &mut Context| c.front_face(mode));
        if self.inside_begin_end_else_flush() {
            return;
        }
        if !matches!(mode, GL_CW | GL_CCW) {
            return self.set_error(GL_INVALID_ENUM);
        }
        self.raster.front_face = mode;
    }

    /// glPointSize: size ≤ 0 is GL_INVALID_VALUE.
    pub fn point_size(&mut self, size: GLfloat) {
        record!(self, move |c: &mut Context| c.point_size(size));
        if self.inside_begin_end_else_flush() {
            return;
        }
        if size.is_nan() || size <= 0.0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        self.raster.point_size = size;
    }

    /// glLineWidth: width ≤ 0 is GL_INVALID_VALUE.
    pub fn line_width(&mut self, width: GLfloat) {
        record!(self, move |c: &mut Context| c.line_width(width));
        if self.inside_begin_end_else_flush() {
            return;
        }
        if width.is_nan() || width <= 0.0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        self.raster.line_width = width;
    }

    /// glScissor: negative sizes are GL_INVALID_VALUE.
    pub fn scissor(&mut self, x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
        record!(self, move |c: &mut Context| c.scissor(x, y, width, height));
        if self.inside_begin_end_else_flush() {
            return;
        }
        if width < 0 || height < 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        // Batched bitmaps are drawn first when the scissor box changes while it is used.
        if self.raster.scissor_test && self.raster.scissor != [x, y, width, height] {
            self.flush_bitmaps();
        }
        self.raster.scissor = [x, y, width, height];
    }

    /// glBlendFunc.
    pub fn blend_func(&mut self, src: GLenum, dst: GLenum) {
        record!(self, move |c: &mut Context| c.blend_func(src, dst));
        if self.inside_begin_end_else_flush() {
            return;
        }
        if !is_blend_factor(src, false) || !is_blend_factor(dst, true) {
            return self.set_error(GL_INVALID_ENUM);
        }
        self.raster.blend_src = src;
        self.raster.blend_dst = dst;
    }

    /// glStencilFunc (§4.1.5): the reference is clamped to [0, 2^s − 1] when used.
    pub fn stencil_func(&mut self, func: GLenum, reference: GLint, mask: GLuint) {
        record!(self, move |c: &mut Context| c
            .stencil_func(func, reference, mask));
        if self.inside_begin_end_else_flush() {
            return;
        }
        if !is_compare_func(func) {
            return self.set_error(GL_INVALID_ENUM);
        }
        self.raster.stencil_func = func;
        self.raster.stencil_ref = reference;
        self.raster.stencil_value_mask = mask;
    }

    /// glStencilOp (§4.1.5, with GL 1.4's GL_INCR_WRAP / GL_DECR_WRAP).
    pub fn stencil_op(&mut self, fail: GLenum, zfail: GLenum, zpass: GLenum) {
        record!(self, move |c: &mut Context| c
            .stencil_op(fail, zfail, zpass));
        if self.inside_begin_end_else_flush() {
            return;
        }
        let ok = |op: GLenum| {
            matches!(
                op,
                GL_KEEP
                    | GL_ZERO
                    | GL_REPLACE
                    | GL_INCR
                    | GL_DECR
                    | GL_INVERT
                    | GL_INCR_WRAP
                    | GL_DECR_WRAP
            )
        };
        if !ok(fail) || !ok(zfail) || !ok(zpass) {
            return self.set_error(GL_INVALID_ENUM);
        }
        self.raster.stencil_fail = fail;
        self.raster.stencil_depth_fail = zfail;
        self.raster.stencil_depth_pass = zpass;
    }

    /// glStencilMask (§4.2.2).
    pub fn stencil_mask(&mut self, mask: GLuint) {
        record!(self, move |c: &mut Context| c.stencil_mask(mask));
        if self.inside_begin_end_else_flush() {
            return;
        }
        self.raster.stencil_write_mask = mask;
    }

    /// glAlphaFunc: the reference clamps to [0, 1].
    pub fn alpha_func(&mut self, func: GLenum, reference: GLclampf) {
        record!(self, move |c: &mut Context| c.alpha_func(func, reference));
        if self.inside_begin_end_else_flush() {
            return;
        }
        if !is_compare_func(func) {
            return self.set_error(GL_INVALID_ENUM);
        }
        self.raster.alpha_func = func;
        self.raster.alpha_ref = reference.clamp(0.0, 1.0);
    }

    /// glHint: targets of GL 1.x plus GL_PHONG_HINT_WIN; hints change nothing here.
    pub fn hint(&mut self, target: GLenum, mode: GLenum) {
        record!(self, move |c: &mut Context| c.hint(target, mode));
        if self.inside_begin_end_else_flush() {
            return;
        }
        if !matches!(mode, GL_FASTEST | GL_NICEST | GL_DONT_CARE) {
            return self.set_error(GL_INVALID_ENUM);
        }
        let slot = match target {
            GL_PERSPECTIVE_CORRECTION_HINT => 0,
            GL_POINT_SMOOTH_HINT => 1,
            GL_LINE_SMOOTH_HINT => 2,
            GL_POLYGON_SMOOTH_HINT => 3,
            GL_FOG_HINT => 4,
            GL_PHONG_HINT_WIN => {
                self.raster.phong_hint = mode;
                return;
            }
            GL_GENERATE_MIPMAP_HINT => 5,
            GL_TEXTURE_COMPRESSION_HINT => 6,
            _ => return self.set_error(GL_INVALID_ENUM),
        };
        self.raster.hints[slot] = mode;
    }

    /// glProvokingVertex (GL 3.2; Mesa exposes it in compatibility contexts).
    pub fn provoking_vertex(&mut self, mode: GLenum) {
        record!(self, move |c: &mut Context| c.provoking_vertex(mode));
        if self.inside_begin_end_else_flush() {
            return;
        }
        match mode {
            GL_FIRST_VERTEX_CONVENTION => self.raster.provoking_first = true,
            GL_LAST_VERTEX_CONVENTION => self.raster.provoking_first = false,
            _ => self.set_error(GL_INVALID_ENUM),
        }
    }

    /// glClampColor (GL 3.0 / ARB_color_buffer_float): vertex and fragment colour clamping.
    pub fn clamp_color(&mut self, target: GLenum, clamp: GLenum) {
        record!(self, move |c: &mut Context| c.clamp_color(target, clamp));
        if self.inside_begin_end_else_flush() {
            return;
        }
        let ok =
            clamp == GL_TRUE as GLenum || clamp == GL_FALSE as GLenum || clamp == GL_FIXED_ONLY;
        if !ok {
            return self.set_error(GL_INVALID_ENUM);
        }
        match target {
            GL_CLAMP_VERTEX_COLOR => {
                self.lighting.clamp_vertex_color = clamp != GL_FALSE as GLenum;
                self.dirty |= crate::context::dirty::LIGHTING;
            }
            GL_CLAMP_FRAGMENT_COLOR => self.raster.clamp_fragment_color = clamp,
            GL_CLAMP_READ_COLOR => {}
            _ => self.set_error(GL_INVALID_ENUM),
        }
    }

    /// glPolygonMode: stored; only GL_FILL is rasterized (GL_LINE/GL_POINT are not implemented).
    pub fn polygon_mode(&mut self, face: GLenum, mode: GLenum) {
        record!(self, move |c: &mut Context| c.polygon_mode(face, mode));
        if self.inside_begin_end_else_flush() {
            return;
        }
        if !matches!(face, GL_FRONT | GL_BACK | GL_FRONT_AND_BACK)
            || !matches!(mode, GL_POINT | GL_LINE | GL_FILL)
        {
            return self.set_error(GL_INVALID_ENUM);
        }
        if face != GL_BACK {
            self.raster.polygon_mode[0] = mode;
        }
        if face != GL_FRONT {
            self.raster.polygon_mode[1] = mode;
        }
    }
}

/// glClear's work on the framebuffer (`Context::clear` checked the call and captured the
/// state): `req` inside `scissor` under the colour mask `cm`, then a stencil value cleared
/// under a partial glStencilMask, which keeps the other bits (§4.2.3).
fn clear_framebuffer(
    fb: &mut raster::framebuffer::Framebuffer,
    req: &ClearRequest,
    scissor: Option<raster::Rect>,
    cm: [bool; 4],
    masked_stencil: Option<u8>,
    stencil_mask: u8,
) {
    fb.clear(req, scissor, cm);
    let (Some(v), Some((x0, y0, x1, y1))) = (masked_stencil, fb.clip_rect(scissor)) else {
        return;
    };
    let stride = fb.stride;
    if let Some(st) = fb.stencil.as_mut() {
        for y in y0..y1 {
            for s in &mut st[y * stride + x0..y * stride + x1] {
                *s = (*s & !stencil_mask) | (v & stencil_mask);
            }
        }
    }
}
