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

/// GL_SRC1_COLOR and its relatives (ARB_blend_func_extended, which llvmpipe exposes: the
/// factors are accepted; without a second fragment colour they read as zero).
pub(crate) const GL_SRC1_COLOR: GLenum = 0x88F9;
pub(crate) const GL_ONE_MINUS_SRC1_COLOR: GLenum = 0x88FA;
pub(crate) const GL_ONE_MINUS_SRC1_ALPHA: GLenum = 0x88FB;

/// A blend factor glBlendFunc[Separate] accepts (blend.c legal_src_factor /
/// legal_dst_factor on a desktop context with ARB_blend_func_extended: the same set for
/// source and destination, GL_SRC_ALPHA_SATURATE included).
fn is_blend_factor(f: GLenum) -> bool {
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
            | GL_SRC_ALPHA_SATURATE
            | GL_CONSTANT_COLOR
            | GL_ONE_MINUS_CONSTANT_COLOR
            | GL_CONSTANT_ALPHA
            | GL_ONE_MINUS_CONSTANT_ALPHA
            | GL_SRC1_COLOR
            | GL_SRC1_ALPHA
            | GL_ONE_MINUS_SRC1_COLOR
            | GL_ONE_MINUS_SRC1_ALPHA
    )
}

const GL_POINT_SPRITE_COORD_ORIGIN: GLenum = 0x8CA0;
const GL_LOWER_LEFT: GLenum = 0x8CA1;
const GL_UPPER_LEFT: GLenum = 0x8CA2;

/// A blend equation glBlendEquation[Separate] accepts.
fn is_blend_equation(e: GLenum) -> bool {
    matches!(
        e,
        GL_FUNC_ADD | GL_FUNC_SUBTRACT | GL_FUNC_REVERSE_SUBTRACT | GL_MIN | GL_MAX
    )
}

/// The sixteen glLogicOp opcodes are GL_CLEAR ..= GL_SET.
fn is_logic_op(op: GLenum) -> bool {
    (GL_CLEAR..=GL_SET).contains(&op)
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

    /// glBlendFunc: both factor pairs.
    pub fn blend_func(&mut self, src: GLenum, dst: GLenum) {
        record!(self, move |c: &mut Context| c.blend_func(src, dst));
        if self.inside_begin_end_else_flush() {
            return;
        }
        self.set_blend_factors([src, dst, src, dst]);
    }

    /// glBlendFuncSeparate (GL 1.4).
    pub fn blend_func_separate(
        &mut self,
        src_rgb: GLenum,
        dst_rgb: GLenum,
        src_alpha: GLenum,
        dst_alpha: GLenum,
    ) {
        record!(self, move |c: &mut Context| c
            .blend_func_separate(src_rgb, dst_rgb, src_alpha, dst_alpha));
        if self.inside_begin_end_else_flush() {
            return;
        }
        self.set_blend_factors([src_rgb, dst_rgb, src_alpha, dst_alpha]);
    }

    /// blend.c `validate_blend_factors` then the store: RGB source, RGB destination, then
    /// the alpha ones where they differ from the RGB ones; GL_INVALID_ENUM for the first
    /// illegal one.
    fn set_blend_factors(&mut self, f: [GLenum; 4]) {
        let r = &self.raster;
        if [
            r.blend_src,
            r.blend_dst,
            r.blend_src_alpha,
            r.blend_dst_alpha,
        ] == f
        {
            return;
        }
        let bad = !is_blend_factor(f[0])
            || !is_blend_factor(f[1])
            || (f[2] != f[0] && !is_blend_factor(f[2]))
            || (f[3] != f[1] && !is_blend_factor(f[3]));
        if bad {
            return self.set_error(GL_INVALID_ENUM);
        }
        let r = &mut self.raster;
        [
            r.blend_src,
            r.blend_dst,
            r.blend_src_alpha,
            r.blend_dst_alpha,
        ] = f;
    }

    /// glBlendEquation (GL 1.4 / ARB_imaging): the RGB and alpha equations.
    pub fn blend_equation(&mut self, mode: GLenum) {
        record!(self, move |c: &mut Context| c.blend_equation(mode));
        if self.inside_begin_end_else_flush() {
            return;
        }
        if self.raster.blend_equation == [mode; 2] {
            return;
        }
        if !is_blend_equation(mode) {
            return self.set_error(GL_INVALID_ENUM);
        }
        self.raster.blend_equation = [mode; 2];
    }

    /// glBlendEquationSeparate (GL 2.0; Mesa exposes it with EXT_blend_equation_separate).
    pub fn blend_equation_separate(&mut self, rgb: GLenum, alpha: GLenum) {
        record!(self, move |c: &mut Context| c
            .blend_equation_separate(rgb, alpha));
        if self.inside_begin_end_else_flush() {
            return;
        }
        if self.raster.blend_equation == [rgb, alpha] {
            return;
        }
        if !is_blend_equation(rgb) || !is_blend_equation(alpha) {
            return self.set_error(GL_INVALID_ENUM);
        }
        self.raster.blend_equation = [rgb, alpha];
    }

    /// glBlendColor: stored unclamped (see [`crate::state::RasterControl::blend_color`]).
    pub fn blend_color(&mut self, r: GLclampf, g: GLclampf, b: GLclampf, a: GLclampf) {
        record!(self, move |c: &mut Context| c.blend_color(r, g, b, a));
        if self.inside_begin_end_else_flush() {
            return;
        }
        self.raster.blend_color = glam::Vec4::new(r, g, b, a);
    }

    /// glLogicOp: the operation of GL_COLOR_LOGIC_OP.
    pub fn logic_op(&mut self, opcode: GLenum) {
        record!(self, move |c: &mut Context| c.logic_op(opcode));
        if self.inside_begin_end_else_flush() {
            return;
        }
        if self.raster.logic_op == opcode {
            return;
        }
        if !is_logic_op(opcode) {
            return self.set_error(GL_INVALID_ENUM);
        }
        self.raster.logic_op = opcode;
    }

    /// glPolygonOffset (GL 1.1): no error for any value.
    pub fn polygon_offset(&mut self, factor: GLfloat, units: GLfloat) {
        record!(self, move |c: &mut Context| c.polygon_offset(factor, units));
        if self.inside_begin_end_else_flush() {
            return;
        }
        self.raster.polygon_offset_factor = factor;
        self.raster.polygon_offset_units = units;
    }

    /// glLineStipple: the factor clamps to [1, 256].
    pub fn line_stipple(&mut self, factor: GLint, pattern: GLushort) {
        record!(self, move |c: &mut Context| c.line_stipple(factor, pattern));
        if self.inside_begin_end_else_flush() {
            return;
        }
        self.raster.line_stipple_factor = factor.clamp(1, 256);
        self.raster.line_stipple_pattern = pattern;
    }

    /// glPolygonStipple: `pattern` is the caller's 32 × 32 bitmap under the unpack state
    /// (None: a NULL pointer, which changes nothing, as in Mesa). A display list records the
    /// pattern unpacked at compile time (dlist.c save_PolygonStipple).
    pub fn polygon_stipple(&mut self, pattern: Option<&[u8]>) {
        let unpacked = pattern.and_then(|p| self.unpack_stipple(p));
        record!(self, move |c: &mut Context| c.set_polygon_stipple(unpacked));
        self.set_polygon_stipple(unpacked);
    }

    fn set_polygon_stipple(&mut self, unpacked: Option<[u8; 128]>) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        if let Some(p) = unpacked {
            self.raster.polygon_stipple_pattern = p;
        }
    }

    /// A 32 × 32 GL_BITMAP image under the unpack state, as 32 rows of 4 bytes, most
    /// significant bit leftmost (pack.c `_mesa_unpack_polygon_stipple`).
    fn unpack_stipple(&self, data: &[u8]) -> Option<[u8; 128]> {
        let img = crate::pixel::unpack::ClientImage::new(
            data,
            32,
            32,
            GL_COLOR_INDEX,
            GL_BITMAP,
            &self.pixel.unpack,
        )?;
        let mut out = [0u8; 128];
        for r in 0..32 {
            for c in 0..32 {
                if img.bit(r, c) {
                    out[r * 4 + c / 8] |= 0x80 >> (c % 8);
                }
            }
        }
        Some(out)
    }

    /// glGetPolygonStipple: the pattern into `out` (the caller's memory from its pointer)
    /// under the pack state (pack.c `_mesa_pack_bitmap`).
    pub fn get_polygon_stipple(&mut self, out: &mut [u8]) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        let st = self.pixel.pack;
        let Some(layout) =
            crate::pixel::format::Layout::new(32, 32, GL_COLOR_INDEX, GL_BITMAP, &st)
        else {
            return;
        };
        let pat = self.raster.polygon_stipple_pattern;
        for r in 0..32 {
            // The bytes a row touches are written whole (their other bits cleared).
            let (first, _) = layout.bit(r, 0);
            let (last, _) = layout.bit(r, 31);
            for o in out.iter_mut().take(last + 1).skip(first) {
                *o = 0;
            }
            for c in 0..32 {
                let (byte, b) = layout.bit(r, c);
                let Some(o) = out.get_mut(byte) else {
                    continue;
                };
                if pat[r * 4 + c / 8] & (0x80 >> (c % 8)) != 0 {
                    *o |= if st.lsb_first { 1 << b } else { 0x80 >> b };
                }
            }
        }
    }

    /// glPointParameterf (GL 1.4): the scalar form; GL_POINT_DISTANCE_ATTENUATION takes
    /// (param, 0, 0).
    pub fn point_parameter_f(&mut self, pname: GLenum, param: GLfloat) {
        self.point_parameter_fv(pname, &[param, 0.0, 0.0]);
    }

    /// glPointParameteri.
    pub fn point_parameter_i(&mut self, pname: GLenum, param: GLint) {
        self.point_parameter_fv(pname, &[param as f32, 0.0, 0.0]);
    }

    /// glPointParameteriv.
    pub fn point_parameter_iv(&mut self, pname: GLenum, params: &[GLint]) {
        let v: Vec<f32> = params.iter().take(3).map(|&p| p as f32).collect();
        self.point_parameter_fv(pname, &v);
    }

    /// glPointParameterfv (points.c): negative GL_POINT_SIZE_MIN / _MAX /
    /// GL_POINT_FADE_THRESHOLD_SIZE are GL_INVALID_VALUE, an unknown pname
    /// GL_INVALID_ENUM. GL_POINT_SPRITE_COORD_ORIGIN (GL 2.0, which Mesa's context is) is
    /// accepted and stored.
    pub fn point_parameter_fv(&mut self, pname: GLenum, params: &[GLfloat]) {
        record!(self, {
            let p = params.to_vec();
            move |c: &mut Context| c.point_parameter_fv(pname, &p)
        });
        if self.inside_begin_end_else_flush() {
            return;
        }
        let at = |i: usize| params.get(i).copied().unwrap_or(0.0);
        let r = &mut self.raster;
        match pname {
            GL_POINT_DISTANCE_ATTENUATION => {
                r.point_distance_attenuation = [at(0), at(1), at(2)];
                self.dirty |= crate::context::dirty::LIGHTING;
            }
            GL_POINT_SIZE_MIN | GL_POINT_SIZE_MAX | GL_POINT_FADE_THRESHOLD_SIZE if at(0) < 0.0 => {
                self.set_error(GL_INVALID_VALUE)
            }
            GL_POINT_SIZE_MIN => r.point_size_min = at(0),
            GL_POINT_SIZE_MAX => r.point_size_max = at(0),
            GL_POINT_FADE_THRESHOLD_SIZE => r.point_fade_threshold = at(0),
            GL_POINT_SPRITE_COORD_ORIGIN => {
                let v = at(0) as GLenum;
                if v != GL_LOWER_LEFT && v != GL_UPPER_LEFT {
                    return self.set_error(GL_INVALID_VALUE);
                }
                r.point_sprite_coord_origin = v;
            }
            _ => self.set_error(GL_INVALID_ENUM),
        }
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
