//! glEnable / glDisable / glIsEnabled (GL 2.1 §2.13–4.1, table 6.x "enable" entries).
//!
//! Texture targets and coordinate generation are per texture unit (`crate::texture::query`).
//! Capabilities fixedgl does not implement (multisample coverage) are accepted and queryable
//! but change nothing in rendering; docs/api-coverage.md lists them. The evaluator enables
//! are kept with them (`crate::api::eval::is_eval_cap`) and read by the evaluators.
//! GL_POLYGON_SMOOTH and GL_INDEX_LOGIC_OP are stored and, as on llvmpipe with an RGBA
//! context, change nothing.

use std::collections::BTreeSet;

use crate::api::clip_plane::plane_index as clip_plane_index;
use crate::api::list::record;
use crate::context::{dirty, Context};
use crate::enums::*;
use crate::types::*;

/// Capabilities that are accepted and stored but not implemented by the renderer.
pub const UNIMPLEMENTED_CAPS: &[GLenum] = &[
    GL_SAMPLE_ALPHA_TO_COVERAGE,
    GL_SAMPLE_ALPHA_TO_ONE,
    GL_SAMPLE_COVERAGE,
];

/// Storage for the unimplemented capabilities' enables.
pub(crate) type OtherCaps = BTreeSet<GLenum>;

impl Context {
    fn set_cap(&mut self, cap: GLenum, on: bool) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        if self.set_texture_cap(cap, on).is_some() {
            self.dirty |= dirty::LIGHTING;
            return;
        }
        let r = &mut self.raster;
        let l = &mut self.lighting;
        match cap {
            GL_LIGHTING => l.lighting = on,
            GL_LIGHT0..=GL_LIGHT7 => l.lights[(cap - GL_LIGHT0) as usize].enabled = on,
            GL_NORMALIZE => l.normalize = on,
            GL_RESCALE_NORMAL => l.rescale_normal = on,
            GL_COLOR_MATERIAL => {
                let was = l.color_material;
                l.color_material = on;
                if on && !was {
                    // Takes the current colour now; pending glMaterial values still override
                    // it at the next flush (mesa-behaviour.md §1.4.6).
                    self.apply_color_material();
                }
            }
            GL_DEPTH_TEST => r.depth_test = on,
            GL_CULL_FACE => r.cull_face = on,
            GL_SCISSOR_TEST => {
                if r.scissor_test != on {
                    // Batched bitmaps are drawn with the scissor state they were given.
                    self.flush_bitmaps();
                }
                self.raster.scissor_test = on;
            }
            GL_BLEND => r.blend = on,
            GL_ALPHA_TEST => r.alpha_test = on,
            GL_STENCIL_TEST => r.stencil_test = on,
            GL_DITHER => r.dither = on,
            GL_COLOR_SUM => r.color_sum = on,
            GL_MULTISAMPLE => r.multisample = on,
            GL_POINT_SMOOTH => r.point_smooth = on,
            GL_LINE_SMOOTH => r.line_smooth = on,
            GL_POLYGON_SMOOTH => r.polygon_smooth = on,
            GL_LINE_STIPPLE => r.line_stipple = on,
            GL_POLYGON_STIPPLE => r.polygon_stipple = on,
            GL_POLYGON_OFFSET_FILL => r.polygon_offset_fill = on,
            GL_POLYGON_OFFSET_LINE => r.polygon_offset_line = on,
            GL_POLYGON_OFFSET_POINT => r.polygon_offset_point = on,
            GL_COLOR_LOGIC_OP => r.color_logic_op = on,
            GL_INDEX_LOGIC_OP => r.index_logic_op = on,
            _ if clip_plane_index(cap).is_some() => {
                let p = clip_plane_index(cap).unwrap_or(0);
                self.set_clip_plane_enabled(p, on);
            }
            GL_FOG => self.fog.enabled = on,
            // Mesa's glEnable/glDisable take the client arrays too, as
            // glEnable/DisableClientState (case `client_array_caps`).
            GL_VERTEX_ARRAY
            | GL_NORMAL_ARRAY
            | GL_COLOR_ARRAY
            | GL_INDEX_ARRAY
            | GL_TEXTURE_COORD_ARRAY
            | GL_EDGE_FLAG_ARRAY
            | GL_FOG_COORD_ARRAY
            | GL_SECONDARY_COLOR_ARRAY => return self.client_state(cap, on),
            _ if UNIMPLEMENTED_CAPS.contains(&cap) || crate::api::eval::is_eval_cap(cap) => {
                if on {
                    self.other_caps.insert(cap);
                } else {
                    self.other_caps.remove(&cap);
                }
            }
            _ => return self.set_error(GL_INVALID_ENUM),
        }
        self.dirty |= dirty::LIGHTING;
    }

    /// glEnable.
    pub fn enable(&mut self, cap: GLenum) {
        record!(self, move |c: &mut Context| c.enable(cap));
        self.set_cap(cap, true)
    }

    /// glDisable.
    pub fn disable(&mut self, cap: GLenum) {
        record!(self, move |c: &mut Context| c.disable(cap));
        self.set_cap(cap, false)
    }

    /// glIsEnabled (capabilities and client arrays).
    pub fn is_enabled(&mut self, cap: GLenum) -> GLboolean {
        if self.inside_begin_end_else_flush() {
            return GL_FALSE;
        }
        if let Some(b) = self.texture_cap_enabled(cap) {
            return b as GLboolean;
        }
        match self.cap_enabled(cap) {
            Some(b) => b as GLboolean,
            None => {
                self.set_error(GL_INVALID_ENUM);
                GL_FALSE
            }
        }
    }

    /// The value of an enable, or None for an unknown capability.
    pub(crate) fn cap_enabled(&self, cap: GLenum) -> Option<bool> {
        let r = &self.raster;
        let l = &self.lighting;
        let a = &self.arrays;
        Some(match cap {
            GL_LIGHTING => l.lighting,
            GL_LIGHT0..=GL_LIGHT7 => l.lights[(cap - GL_LIGHT0) as usize].enabled,
            GL_NORMALIZE => l.normalize,
            GL_RESCALE_NORMAL => l.rescale_normal,
            GL_COLOR_MATERIAL => l.color_material,
            GL_DEPTH_TEST => r.depth_test,
            GL_CULL_FACE => r.cull_face,
            GL_SCISSOR_TEST => r.scissor_test,
            GL_BLEND => r.blend,
            GL_ALPHA_TEST => r.alpha_test,
            GL_STENCIL_TEST => r.stencil_test,
            GL_DITHER => r.dither,
            GL_COLOR_SUM => r.color_sum,
            GL_MULTISAMPLE => r.multisample,
            GL_POINT_SMOOTH => r.point_smooth,
            GL_LINE_SMOOTH => r.line_smooth,
            GL_POLYGON_SMOOTH => r.polygon_smooth,
            GL_LINE_STIPPLE => r.line_stipple,
            GL_POLYGON_STIPPLE => r.polygon_stipple,
            GL_POLYGON_OFFSET_FILL => r.polygon_offset_fill,
            GL_POLYGON_OFFSET_LINE => r.polygon_offset_line,
            GL_POLYGON_OFFSET_POINT => r.polygon_offset_point,
            GL_COLOR_LOGIC_OP => r.color_logic_op,
            GL_INDEX_LOGIC_OP => r.index_logic_op,
            _ if clip_plane_index(cap).is_some() => {
                r.clip_enabled >> clip_plane_index(cap).unwrap_or(0) & 1 != 0
            }
            GL_FOG => self.fog.enabled,
            GL_VERTEX_ARRAY => a.vertex.enabled,
            GL_NORMAL_ARRAY => a.normal.enabled,
            GL_COLOR_ARRAY => a.color.enabled,
            GL_SECONDARY_COLOR_ARRAY => a.secondary_color.enabled,
            GL_TEXTURE_COORD_ARRAY => a.active_tex_coord().enabled,
            GL_INDEX_ARRAY => a.index.enabled,
            GL_FOG_COORD_ARRAY => a.fog_coord.enabled,
            GL_EDGE_FLAG_ARRAY => a.edge_flag.enabled,
            // Mesa answers glIsEnabled for it (glEnable refuses it).
            GL_SAMPLE_COVERAGE_INVERT => false,
            _ if UNIMPLEMENTED_CAPS.contains(&cap) || crate::api::eval::is_eval_cap(cap) => {
                self.other_caps.contains(&cap)
            }
            _ => return None,
        })
    }

    /// Unimplemented capabilities currently enabled (they do not affect rendering).
    pub fn unimplemented_caps_enabled(&self) -> Vec<GLenum> {
        self.other_caps
            .iter()
            .copied()
            .filter(|c| UNIMPLEMENTED_CAPS.contains(c))
            .collect()
    }
}
