//! Attribute stacks (GL 2.1 §6.1.14): glPushAttrib / glPopAttrib and
//! glPushClientAttrib / glPopClientAttrib, restoring the groups named by the mask.

use crate::api::list::record;
use crate::arrays::ClientArrays;
use crate::context::{dirty, Context};
use crate::enums::*;
use crate::state::{Current, LightingState, RasterControl};
use crate::types::*;

/// GL_MAX_ATTRIB_STACK_DEPTH and GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, as Mesa.
pub const MAX_ATTRIB_STACK_DEPTH: usize = 16;

/// The state saved by one glPushAttrib: every group, restored by mask.
#[derive(Clone, Debug)]
pub(crate) struct AttribSnapshot {
    mask: GLbitfield,
    lighting: LightingState,
    raster: RasterControl,
    fog: crate::api::fog::FogState,
    current: Current,
    matrix_mode: GLenum,
    other_caps: crate::api::enable::OtherCaps,
    transfer: crate::pixel::PixelTransfer,
    buffers: crate::pixel::Buffers,
    raster_pos: crate::pixel::RasterPos,
    accum_clear: [f32; 4],
    /// GL_TEXTURE_BIT's state (saved only when asked for: it copies object parameters).
    texture: Option<crate::texture::attrib::TextureAttrib>,
    texture_enables: crate::texture::attrib::TextureEnables,
    eval_grids: crate::api::eval::Grids,
}

/// The state saved by one glPushClientAttrib.
#[derive(Clone, Debug)]
pub(crate) struct ClientAttribSnapshot {
    mask: GLbitfield,
    arrays: ClientArrays,
    pack: crate::pixel::PixelStore,
    unpack: crate::pixel::PixelStore,
}

impl Context {
    /// glPushAttrib.
    pub fn push_attrib(&mut self, mask: GLbitfield) {
        record!(self, move |c: &mut Context| c.push_attrib(mask));
        if self.inside_begin_end_else_flush() {
            return;
        }
        if self.attrib_stack.len() >= MAX_ATTRIB_STACK_DEPTH {
            return self.set_error(GL_STACK_OVERFLOW);
        }
        let s = self.attrib_snapshot(mask);
        self.attrib_stack.push(s);
    }

    /// The server state groups of `mask`, as glPushAttrib saves them.
    fn attrib_snapshot(&mut self, mask: GLbitfield) -> AttribSnapshot {
        self.flush_current();
        AttribSnapshot {
            mask,
            lighting: self.lighting.clone(),
            raster: self.raster.clone(),
            fog: self.fog,
            current: self.current,
            matrix_mode: self.transform.matrix_mode,
            other_caps: self.other_caps.clone(),
            transfer: self.pixel.transfer,
            buffers: self.buffers,
            raster_pos: self.raster_pos,
            accum_clear: self.accum.clear_value,
            texture: (mask & GL_TEXTURE_BIT != 0).then(|| self.save_texture_attrib()),
            texture_enables: self.save_texture_enables(),
            eval_grids: self.eval.grids,
        }
    }

    /// glXCopyContext: the groups of `mask` (glPushAttrib bits) copied from `src`, applied as
    /// glPopAttrib applies them. Not recorded in a display list.
    pub fn copy_attribs_from(&mut self, src: &mut Context, mask: GLbitfield) {
        if src.in_primitive() || self.in_primitive() {
            return;
        }
        let snap = src.attrib_snapshot(mask);
        let saved = std::mem::take(&mut self.attrib_stack);
        let compiling = self.lists.compiling_for_copy();
        self.attrib_stack.push(snap);
        self.pop_attrib();
        self.attrib_stack = saved;
        self.lists.restore_compiling(compiling);
    }

    /// glPopAttrib: restores the groups pushed by the matching glPushAttrib.
    pub fn pop_attrib(&mut self) {
        record!(self, move |c: &mut Context| c.pop_attrib());
        if self.inside_begin_end_else_flush() {
            return;
        }
        let Some(s) = self.attrib_stack.pop() else {
            return self.set_error(GL_STACK_UNDERFLOW);
        };
        self.flush_current();
        let m = s.mask;
        let (l, sl) = (&mut self.lighting, &s.lighting);
        let (r, sr) = (&mut self.raster, &s.raster);
        if m & GL_CURRENT_BIT != 0 {
            self.current = s.current;
            self.raster_pos = s.raster_pos;
        }
        if m & GL_PIXEL_MODE_BIT != 0 {
            // The pixel maps are not part of the group (p_state 3).
            self.pixel.transfer = s.transfer;
            self.buffers.read = s.buffers.read;
        }
        if m & GL_ACCUM_BUFFER_BIT != 0 {
            self.accum.clear_value = s.accum_clear;
        }
        if m & GL_FOG_BIT != 0 {
            self.fog = s.fog;
        }
        if m & GL_LIGHTING_BIT != 0 {
            let (normalize, rescale) = (l.normalize, l.rescale_normal);
            *l = sl.clone();
            l.normalize = normalize;
            l.rescale_normal = rescale;
        }
        if m & GL_ENABLE_BIT != 0 {
            l.lighting = sl.lighting;
            for (d, s) in l.lights.iter_mut().zip(sl.lights.iter()) {
                d.enabled = s.enabled;
            }
            l.normalize = sl.normalize;
            l.rescale_normal = sl.rescale_normal;
            l.color_material = sl.color_material;
            r.depth_test = sr.depth_test;
            r.cull_face = sr.cull_face;
            r.scissor_test = sr.scissor_test;
            r.blend = sr.blend;
            r.alpha_test = sr.alpha_test;
            r.stencil_test = sr.stencil_test;
            r.dither = sr.dither;
            r.color_sum = sr.color_sum;
            r.multisample = sr.multisample;
            r.point_smooth = sr.point_smooth;
            r.line_smooth = sr.line_smooth;
            r.polygon_smooth = sr.polygon_smooth;
            r.line_stipple = sr.line_stipple;
            r.polygon_stipple = sr.polygon_stipple;
            r.polygon_offset_fill = sr.polygon_offset_fill;
            r.polygon_offset_line = sr.polygon_offset_line;
            r.polygon_offset_point = sr.polygon_offset_point;
            r.color_logic_op = sr.color_logic_op;
            r.index_logic_op = sr.index_logic_op;
            self.other_caps = s.other_caps.clone();
            self.fog.enabled = s.fog.enabled;
            self.restore_texture_enables(&s.texture_enables);
        }
        if m & GL_EVAL_BIT != 0 {
            // The grids and the map enables; the maps themselves are not in the group.
            let eval = crate::api::eval::is_eval_cap;
            self.eval.grids = s.eval_grids;
            self.other_caps.retain(|&c| !eval(c));
            let saved = s.other_caps.iter().copied().filter(|&c| eval(c));
            self.other_caps.extend(saved);
        }
        let (l, sl) = (&mut self.lighting, &s.lighting);
        if m & GL_TRANSFORM_BIT != 0 {
            l.normalize = sl.normalize;
            l.rescale_normal = sl.rescale_normal;
            self.restore_matrix_mode(s.matrix_mode);
        }
        if let Some(t) = &s.texture {
            self.restore_texture_attrib(t);
        }
        let r = &mut self.raster;
        let sr = &s.raster;
        if m & GL_DEPTH_BUFFER_BIT != 0 {
            r.depth_test = sr.depth_test;
            r.depth_func = sr.depth_func;
            r.clear_depth = sr.clear_depth;
            r.depth_mask = sr.depth_mask;
        }
        if m & GL_COLOR_BUFFER_BIT != 0 {
            r.alpha_test = sr.alpha_test;
            r.alpha_func = sr.alpha_func;
            r.alpha_ref = sr.alpha_ref;
            r.blend = sr.blend;
            r.blend_src = sr.blend_src;
            r.blend_dst = sr.blend_dst;
            r.blend_src_alpha = sr.blend_src_alpha;
            r.blend_dst_alpha = sr.blend_dst_alpha;
            r.blend_equation = sr.blend_equation;
            r.blend_color = sr.blend_color;
            r.logic_op = sr.logic_op;
            r.color_logic_op = sr.color_logic_op;
            r.index_logic_op = sr.index_logic_op;
            r.dither = sr.dither;
            r.color_mask = sr.color_mask;
            r.clear_color = sr.clear_color;
            self.buffers.draw = s.buffers.draw;
            r.clamp_fragment_color = sr.clamp_fragment_color;
        }
        if m & GL_POLYGON_BIT != 0 {
            r.cull_face = sr.cull_face;
            r.cull_face_mode = sr.cull_face_mode;
            r.front_face = sr.front_face;
            r.polygon_mode = sr.polygon_mode;
            r.polygon_offset_factor = sr.polygon_offset_factor;
            r.polygon_offset_units = sr.polygon_offset_units;
            r.polygon_smooth = sr.polygon_smooth;
            r.polygon_stipple = sr.polygon_stipple;
            r.polygon_offset_fill = sr.polygon_offset_fill;
            r.polygon_offset_line = sr.polygon_offset_line;
            r.polygon_offset_point = sr.polygon_offset_point;
        }
        if m & GL_POLYGON_STIPPLE_BIT != 0 {
            r.polygon_stipple_pattern = sr.polygon_stipple_pattern;
        }
        if m & GL_VIEWPORT_BIT != 0 {
            r.viewport = sr.viewport;
            r.depth_range = sr.depth_range;
        }
        if m & GL_SCISSOR_BIT != 0 {
            r.scissor_test = sr.scissor_test;
            r.scissor = sr.scissor;
        }
        if m & GL_POINT_BIT != 0 {
            r.point_size = sr.point_size;
            r.point_smooth = sr.point_smooth;
            r.point_distance_attenuation = sr.point_distance_attenuation;
            r.point_size_min = sr.point_size_min;
            r.point_size_max = sr.point_size_max;
            r.point_fade_threshold = sr.point_fade_threshold;
            r.point_sprite_coord_origin = sr.point_sprite_coord_origin;
        }
        if m & GL_LINE_BIT != 0 {
            r.line_width = sr.line_width;
            r.line_smooth = sr.line_smooth;
            r.line_stipple = sr.line_stipple;
            r.line_stipple_factor = sr.line_stipple_factor;
            r.line_stipple_pattern = sr.line_stipple_pattern;
        }
        if m & GL_HINT_BIT != 0 {
            r.hints = sr.hints;
            r.phong_hint = sr.phong_hint;
        }
        if m & GL_STENCIL_BUFFER_BIT != 0 {
            r.clear_stencil = sr.clear_stencil;
            r.stencil_test = sr.stencil_test;
            r.stencil_func = sr.stencil_func;
            r.stencil_ref = sr.stencil_ref;
            r.stencil_value_mask = sr.stencil_value_mask;
            r.stencil_fail = sr.stencil_fail;
            r.stencil_depth_fail = sr.stencil_depth_fail;
            r.stencil_depth_pass = sr.stencil_depth_pass;
            r.stencil_write_mask = sr.stencil_write_mask;
        }
        // Clip planes, in attrib.c's order: the enables of GL_ENABLE_BIT, then
        // GL_TRANSFORM_BIT's eye planes and enables. A clip-space plane is recomputed only
        // where an enable changes; the others keep the value they had.
        if m & GL_ENABLE_BIT != 0 {
            self.restore_clip_enables(s.raster.clip_enabled);
        }
        if m & GL_TRANSFORM_BIT != 0 {
            self.raster.clip_eye = s.raster.clip_eye;
            self.restore_clip_enables(s.raster.clip_enabled);
        }
        self.dirty |= dirty::LIGHTING;
    }

    /// glPopAttrib's restore of the clip-plane enables: each plane whose enable changes
    /// goes through glEnable / glDisable (enabling computes its clip-space plane).
    fn restore_clip_enables(&mut self, enabled: u8) {
        for p in 0..crate::api::clip_plane::MAX_CLIP_PLANES {
            self.set_clip_plane_enabled(p, enabled >> p & 1 != 0);
        }
    }

    /// glPushClientAttrib.
    pub fn push_client_attrib(&mut self, mask: GLbitfield) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        if self.client_attrib_stack.len() >= MAX_ATTRIB_STACK_DEPTH {
            return self.set_error(GL_STACK_OVERFLOW);
        }
        self.client_attrib_stack.push(ClientAttribSnapshot {
            mask,
            arrays: self.arrays.clone(),
            pack: self.pixel.pack,
            unpack: self.pixel.unpack,
        });
    }

    /// glPopClientAttrib.
    pub fn pop_client_attrib(&mut self) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        let Some(s) = self.client_attrib_stack.pop() else {
            return self.set_error(GL_STACK_UNDERFLOW);
        };
        if s.mask & GL_CLIENT_VERTEX_ARRAY_BIT != 0 {
            self.arrays = s.arrays;
        }
        if s.mask & GL_CLIENT_PIXEL_STORE_BIT != 0 {
            self.pixel.pack = s.pack;
            self.pixel.unpack = s.unpack;
        }
    }

    /// Depths of the attribute stacks (GL_ATTRIB_STACK_DEPTH, GL_CLIENT_ATTRIB_STACK_DEPTH).
    pub(crate) fn attrib_depths(&self) -> (usize, usize) {
        (self.attrib_stack.len(), self.client_attrib_stack.len())
    }
}
