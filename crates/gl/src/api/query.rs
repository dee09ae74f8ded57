//! State queries: glGetBooleanv / glGetIntegerv / glGetFloatv / glGetDoublev, glGetString,
//! glGetPointerv (GL 2.1 §6.1.1–6.1.2 with the type conversions of §6.1.2; limits as
//! Mesa 22.3.6 llvmpipe reports them).

use glam::Mat4;

use crate::api::lighting::{light_model_pname_count, light_pname_count, material_pname_count};
use crate::context::Context;
use crate::convert::float_to_int;
use crate::enums::*;
use crate::types::*;

/// A queried value with its natural type, which decides the conversions of §6.1.2.
pub(crate) enum Value {
    Bool(Vec<bool>),
    /// Integers and enums.
    Int(Vec<i64>),
    /// Floats; glGetIntegerv rounds them.
    Float(Vec<f64>),
    /// Normalized values (colours, depths, normals); glGetIntegerv maps [−1, 1] linearly onto
    /// the integer range.
    Norm(Vec<f64>),
    /// Unsigned integers (Mesa's TYPE_UINT): glGetIntegerv clamps them to INT_MAX.
    UInt(Vec<u32>),
}

/// A matrix: glGetIntegerv maps its entries as normalized values (Mesa's TYPE_MATRIX uses
/// FLOAT_TO_INT: the identity reads 2147483647).
fn mat(m: &Mat4, transpose: bool) -> Value {
    let m = if transpose { m.transpose() } else { *m };
    Value::Norm(m.to_cols_array().iter().map(|&v| v as f64).collect())
}

fn v4(v: glam::Vec4) -> Vec<f64> {
    v.to_array().iter().map(|&c| c as f64).collect()
}

/// Defines each glGetString string as `&str` and as NUL-terminated bytes for the C ABI.
macro_rules! gl_strings {
    ($($(#[$m:meta])* $name:ident, $cname:ident = $s:expr;)*) => {
        $($(#[$m])* pub const $name: &str = $s;
        $(#[$m])* pub const $cname: &[u8] = concat!($s, "\0").as_bytes();)*
    };
}

gl_strings! {
    /// GL_VENDOR.
    VENDOR, VENDOR_C = "fixedgl";
    /// GL_RENDERER.
    RENDERER, RENDERER_C = "fixedgl (software fixed-function GL 1.x, Mesa llvmpipe rules)";
    /// GL_VERSION: the API fixedgl exports.
    VERSION, VERSION_C = concat!("1.5 fixedgl ", env!("CARGO_PKG_VERSION"));
    /// GL_EXTENSIONS: only extensions whose functionality works, named as Mesa names them
    /// (crates/capi/tests/c/extensions.c resolves every entry point of each).
    EXTENSIONS, EXTENSIONS_C = concat!(
        "GL_WIN_phong_shading GL_EXT_abgr GL_EXT_bgra GL_EXT_draw_range_elements ",
        "GL_EXT_packed_pixels GL_EXT_rescale_normal GL_EXT_separate_specular_color ",
        "GL_ARB_transpose_matrix GL_EXT_multi_draw_arrays GL_EXT_secondary_color ",
        "GL_ARB_window_pos GL_EXT_stencil_wrap GL_ARB_provoking_vertex GL_EXT_provoking_vertex ",
        "GL_ARB_vertex_buffer_object GL_ARB_occlusion_query ",
        "GL_ARB_multitexture GL_EXT_fog_coord GL_ARB_point_parameters ",
        "GL_EXT_point_parameters GL_EXT_blend_color GL_EXT_blend_minmax ",
        "GL_EXT_blend_func_separate GL_ARB_texture_compression GL_EXT_texture3D ",
        "GL_EXT_blend_subtract GL_ARB_texture_cube_map GL_EXT_texture_lod_bias ",
        "GL_ARB_texture_env_combine GL_ARB_texture_env_dot3 GL_ARB_texture_env_crossbar ",
        "GL_ARB_texture_env_add GL_EXT_texture_env_add GL_EXT_texture_env_combine ",
        "GL_EXT_texture_env_dot3 GL_ARB_depth_texture GL_ARB_shadow ",
        "GL_ARB_texture_border_clamp GL_ARB_texture_mirrored_repeat ",
        "GL_SGIS_generate_mipmap GL_SGIS_texture_edge_clamp GL_EXT_texture_edge_clamp ",
        "GL_SGIS_texture_lod GL_ARB_texture_non_power_of_two ",
        "GL_EXT_texture_compression_s3tc"
    );
}

impl Context {
    fn value(&mut self, pname: GLenum) -> Option<Value> {
        use Value::*;
        if let Some(b) = self.cap_enabled(pname) {
            return Some(Bool(vec![b]));
        }
        if let Some(v) = self.fog_value(pname) {
            return Some(match pname {
                GL_FOG_COLOR => Norm(v),
                GL_FOG_MODE | GL_FOG_COORD_SRC | crate::api::fog::GL_FOG_DISTANCE_MODE_NV => {
                    Int(v.iter().map(|&x| x as i64).collect())
                }
                _ => Float(v),
            });
        }
        if let Some(v) = self.state_value(pname) {
            return Some(v);
        }
        let r = &self.raster;
        let l = &self.lighting;
        let t = &self.transform;
        let a = &self.arrays;
        let c = &self.current;
        let fb = *self.fb.info();
        let i = |v: &[i64]| Some(Int(v.to_vec()));
        let e = |v: GLenum| Some(Int(vec![v as i64]));
        let f = |v: &[f64]| Some(Float(v.to_vec()));
        let color_bits = self.color_bits.unwrap_or(match fb.format {
            raster::ColorFormat::Rgba8 => [8; 4],
            raster::ColorFormat::RgbaF32 => [32; 4],
        });
        match pname {
            GL_CURRENT_COLOR => Some(Norm(v4(c.color))),
            GL_CURRENT_SECONDARY_COLOR => Some(Norm(v4(c.secondary_color))),
            GL_CURRENT_NORMAL => Some(Norm(
                c.normal.to_array().iter().map(|&v| v as f64).collect(),
            )),
            GL_CURRENT_INDEX => f(&[c.index as f64]),
            GL_EDGE_FLAG => Some(Bool(vec![c.edge_flag])),
            GL_MODELVIEW_MATRIX => Some(mat(t.modelview.top(), false)),
            GL_PROJECTION_MATRIX => Some(mat(t.projection.top(), false)),
            GL_TRANSPOSE_MODELVIEW_MATRIX => Some(mat(t.modelview.top(), true)),
            GL_TRANSPOSE_PROJECTION_MATRIX => Some(mat(t.projection.top(), true)),
            GL_MODELVIEW_STACK_DEPTH => i(&[t.modelview.stack.len() as i64]),
            GL_PROJECTION_STACK_DEPTH => i(&[t.projection.stack.len() as i64]),
            GL_MAX_MODELVIEW_STACK_DEPTH => i(&[t.modelview.max_depth as i64]),
            GL_MAX_PROJECTION_STACK_DEPTH => i(&[t.projection.max_depth as i64]),
            GL_MATRIX_MODE => e(t.matrix_mode),
            GL_VIEWPORT => i(&r.viewport.map(|v| v as i64)),
            GL_MAX_VIEWPORT_DIMS => i(&[16384, 16384]),
            GL_DEPTH_RANGE => Some(Norm(r.depth_range.to_vec())),
            GL_MAX_LIGHTS => i(&[crate::state::MAX_LIGHTS as i64]),
            GL_MAX_CLIP_PLANES => i(&[8]),
            GL_SHADE_MODEL => e(l.shade_model),
            GL_LIGHT_MODEL_AMBIENT => Some(Norm(v4(l.model_ambient))),
            GL_LIGHT_MODEL_LOCAL_VIEWER => Some(Bool(vec![l.local_viewer])),
            GL_LIGHT_MODEL_TWO_SIDE => Some(Bool(vec![l.two_side])),
            GL_LIGHT_MODEL_COLOR_CONTROL => e(if l.separate_specular {
                GL_SEPARATE_SPECULAR_COLOR
            } else {
                GL_SINGLE_COLOR
            }),
            GL_COLOR_MATERIAL_FACE => e(l.color_material_face),
            GL_COLOR_MATERIAL_PARAMETER => e(l.color_material_mode),
            GL_CLAMP_VERTEX_COLOR => Some(Bool(vec![l.clamp_vertex_color])),
            GL_CLAMP_FRAGMENT_COLOR => e(r.clamp_fragment_color),
            GL_FRONT_FACE => e(r.front_face),
            GL_CULL_FACE_MODE => e(r.cull_face_mode),
            GL_POLYGON_MODE => i(&r.polygon_mode.map(|m| m as i64)),
            GL_DEPTH_FUNC => e(r.depth_func),
            GL_DEPTH_WRITEMASK => Some(Bool(vec![r.depth_mask])),
            GL_DEPTH_CLEAR_VALUE => Some(Norm(vec![r.clear_depth])),
            GL_COLOR_CLEAR_VALUE => Some(Norm(v4(if self.fragment_clamped() {
                r.clear_color.clamp(glam::Vec4::ZERO, glam::Vec4::ONE)
            } else {
                r.clear_color
            }))),
            GL_STENCIL_CLEAR_VALUE => i(&[r.clear_stencil as i64]),
            GL_STENCIL_FUNC => e(r.stencil_func),
            GL_STENCIL_FAIL => e(r.stencil_fail),
            GL_STENCIL_PASS_DEPTH_FAIL => e(r.stencil_depth_fail),
            GL_STENCIL_PASS_DEPTH_PASS => e(r.stencil_depth_pass),
            GL_COLOR_WRITEMASK => Some(Bool(r.color_mask.to_vec())),
            GL_POINT_SIZE => f(&[r.point_size as f64]),
            GL_LINE_WIDTH => f(&[r.line_width as f64]),
            GL_POINT_SIZE_RANGE
            | GL_ALIASED_POINT_SIZE_RANGE
            | GL_LINE_WIDTH_RANGE
            | GL_ALIASED_LINE_WIDTH_RANGE => f(&[1.0, 255.0]),
            GL_POINT_SIZE_GRANULARITY | GL_LINE_WIDTH_GRANULARITY => f(&[0.1f32 as f64]),
            GL_SCISSOR_BOX => i(&r.scissor.map(|v| v as i64)),
            GL_BLEND_SRC => e(r.blend_src),
            GL_BLEND_DST => e(r.blend_dst),
            GL_ALPHA_TEST_FUNC => e(r.alpha_func),
            GL_ALPHA_TEST_REF => Some(Norm(vec![r.alpha_ref as f64])),
            GL_RED_BITS => i(&[color_bits[0] as i64]),
            GL_GREEN_BITS => i(&[color_bits[1] as i64]),
            GL_BLUE_BITS => i(&[color_bits[2] as i64]),
            GL_ALPHA_BITS => i(&[color_bits[3] as i64]),
            GL_DEPTH_BITS => i(&[fb.depth_bits as i64]),
            GL_STENCIL_BITS => i(&[if fb.stencil { 8 } else { 0 }]),
            GL_INDEX_BITS | GL_AUX_BUFFERS | GL_SAMPLE_BUFFERS | GL_SAMPLES => i(&[0]),
            GL_SUBPIXEL_BITS => i(&[8]),
            GL_RGBA_MODE => Some(Bool(vec![true])),
            GL_INDEX_MODE | GL_DOUBLEBUFFER | GL_STEREO => Some(Bool(vec![false])),
            GL_PERSPECTIVE_CORRECTION_HINT => e(r.hints[0]),
            GL_POINT_SMOOTH_HINT => e(r.hints[1]),
            GL_LINE_SMOOTH_HINT => e(r.hints[2]),
            GL_POLYGON_SMOOTH_HINT => e(r.hints[3]),
            GL_FOG_HINT => e(r.hints[4]),
            GL_PHONG_HINT_WIN => e(r.phong_hint),
            GL_PROVOKING_VERTEX => e(if r.provoking_first {
                GL_FIRST_VERTEX_CONVENTION
            } else {
                GL_LAST_VERTEX_CONVENTION
            }),
            GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION => Some(Bool(vec![false])),
            GL_VERTEX_ARRAY_SIZE => i(&[a.vertex.size as i64]),
            GL_VERTEX_ARRAY_TYPE => e(a.vertex.ty),
            GL_VERTEX_ARRAY_STRIDE => i(&[a.vertex.stride as i64]),
            GL_NORMAL_ARRAY_TYPE => e(a.normal.ty),
            GL_NORMAL_ARRAY_STRIDE => i(&[a.normal.stride as i64]),
            GL_COLOR_ARRAY_SIZE => i(&[a.color.size as i64]),
            GL_COLOR_ARRAY_TYPE => e(a.color.ty),
            GL_COLOR_ARRAY_STRIDE => i(&[a.color.stride as i64]),
            GL_SECONDARY_COLOR_ARRAY_SIZE => i(&[a.secondary_color.size as i64]),
            GL_SECONDARY_COLOR_ARRAY_TYPE => e(a.secondary_color.ty),
            GL_SECONDARY_COLOR_ARRAY_STRIDE => i(&[a.secondary_color.stride as i64]),
            GL_MAX_ELEMENTS_VERTICES | GL_MAX_ELEMENTS_INDICES => i(&[3000]),
            GL_MAX_ATTRIB_STACK_DEPTH | GL_MAX_CLIENT_ATTRIB_STACK_DEPTH => i(&[16]),
            GL_ATTRIB_STACK_DEPTH => i(&[self.attrib_depths().0 as i64]),
            GL_CLIENT_ATTRIB_STACK_DEPTH => i(&[self.attrib_depths().1 as i64]),
            GL_MAX_LIST_NESTING => i(&[crate::api::list::MAX_LIST_NESTING as i64]),
            GL_LIST_INDEX => i(&[self.list_state().0 as i64]),
            GL_LIST_MODE => e(self.list_state().1),
            GL_LIST_BASE => i(&[self.lists.base as i64]),
            _ => None,
        }
    }

    fn query(&mut self, pname: GLenum, n: usize) -> Option<Value> {
        if self.inside_begin_end_else_flush() {
            return None;
        }
        self.flush_current();
        let v = match self.texture_value(pname) {
            Some(Ok(v)) => v,
            Some(Err(e)) => {
                self.set_error(e);
                return None;
            }
            None => {
                let Some(v) = self.value(pname) else {
                    self.set_error(GL_INVALID_ENUM);
                    return None;
                };
                v
            }
        };
        if n < get_pname_count(pname).unwrap_or(0) {
            self.set_error(GL_INVALID_VALUE);
            return None;
        }
        Some(v)
    }

    /// glGetBooleanv: non-zero values are GL_TRUE.
    pub fn get_booleanv(&mut self, pname: GLenum, params: &mut [GLboolean]) {
        let Some(v) = self.query(pname, params.len()) else {
            return;
        };
        let out: Vec<bool> = match v {
            Value::Bool(b) => b,
            Value::Int(x) => x.iter().map(|&v| v != 0).collect(),
            Value::Float(x) | Value::Norm(x) => x.iter().map(|&v| v != 0.0).collect(),
            Value::UInt(x) => x.iter().map(|&v| v != 0).collect(),
        };
        for (p, b) in params.iter_mut().zip(out) {
            *p = b as GLboolean;
        }
    }

    /// glGetIntegerv: floats round to nearest; normalized values map linearly onto the
    /// integer range (Mesa's FLOAT_TO_INT).
    pub fn get_integerv(&mut self, pname: GLenum, params: &mut [GLint]) {
        let Some(v) = self.query(pname, params.len()) else {
            return;
        };
        let out: Vec<i32> = match v {
            Value::Bool(b) => b.iter().map(|&v| v as i32).collect(),
            Value::Int(x) => x.iter().map(|&v| v as i32).collect(),
            Value::Float(x) => x.iter().map(|&v| lroundf(v as f32)).collect(),
            Value::Norm(x) => x.iter().map(|&v| float_to_int(v as f32)).collect(),
            Value::UInt(x) => x.iter().map(|&v| v.min(i32::MAX as u32) as i32).collect(),
        };
        for (p, b) in params.iter_mut().zip(out) {
            *p = b;
        }
    }

    /// glGetDoublev.
    pub fn get_doublev(&mut self, pname: GLenum, params: &mut [GLdouble]) {
        let Some(v) = self.query(pname, params.len()) else {
            return;
        };
        let out: Vec<f64> = match v {
            Value::Bool(b) => b.iter().map(|&v| v as i32 as f64).collect(),
            Value::Int(x) => x.iter().map(|&v| v as f64).collect(),
            Value::Float(x) | Value::Norm(x) => x,
            Value::UInt(x) => x.iter().map(|&v| v as f64).collect(),
        };
        for (p, b) in params.iter_mut().zip(out) {
            *p = b;
        }
    }

    /// glGetFloatv.
    pub fn get_floatv(&mut self, pname: GLenum, params: &mut [GLfloat]) {
        let mut d = vec![0.0f64; params.len()];
        let before = self.error;
        self.get_doublev(pname, &mut d);
        if before == GL_NO_ERROR && self.error != GL_NO_ERROR {
            return;
        }
        for (p, v) in params.iter_mut().zip(d) {
            *p = v as f32;
        }
    }

    /// glGetString: vendor, renderer and version name fixedgl; GL_EXTENSIONS lists only
    /// what works. Unknown names record GL_INVALID_ENUM.
    pub fn get_string(&mut self, name: GLenum) -> Option<&'static str> {
        if self.inside_begin_end_else_flush() {
            return None;
        }
        match name {
            GL_VENDOR => Some(VENDOR),
            GL_RENDERER => Some(RENDERER),
            GL_VERSION => Some(VERSION),
            GL_EXTENSIONS => Some(EXTENSIONS),
            _ => {
                self.set_error(GL_INVALID_ENUM);
                None
            }
        }
    }

    /// glGetPointerv: the address recorded by a client-memory array pointer (0 otherwise);
    /// None (nothing to write) for a bad pname or between glBegin and glEnd.
    pub fn get_pointerv(&mut self, pname: GLenum) -> Option<usize> {
        if self.begin_end_nop() {
            return None;
        }
        let a = &self.arrays;
        Some(match pname {
            GL_VERTEX_ARRAY_POINTER => a.vertex.source.address(),
            GL_NORMAL_ARRAY_POINTER => a.normal.source.address(),
            GL_COLOR_ARRAY_POINTER => a.color.source.address(),
            GL_SECONDARY_COLOR_ARRAY_POINTER => a.secondary_color.source.address(),
            GL_TEXTURE_COORD_ARRAY_POINTER => a.active_tex_coord().source.address(),
            GL_INDEX_ARRAY_POINTER => a.index.source.address(),
            GL_EDGE_FLAG_ARRAY_POINTER => a.edge_flag.source.address(),
            GL_FOG_COORD_ARRAY_POINTER => a.fog_coord.source.address(),
            // The caller's selection and feedback memory is the C layer's; KHR_debug's
            // callback pointers (answered by Mesa's glGetPointerv) are never set.
            GL_FEEDBACK_BUFFER_POINTER
            | GL_SELECTION_BUFFER_POINTER
            | 0x8244 // GL_DEBUG_CALLBACK_FUNCTION
            | 0x8245 => 0, // GL_DEBUG_CALLBACK_USER_PARAM
            _ => {
                self.set_error(GL_INVALID_ENUM);
                return None;
            }
        })
    }
}

/// C's lroundf truncated to int, as glGetIntegerv rounds float state (get.c).
fn lroundf(v: f32) -> i32 {
    let r = v.round();
    if r.is_nan() {
        0
    } else {
        r.clamp(i64::MIN as f32, i64::MAX as f32) as i64 as i32
    }
}

/// Values returned by a glGet pname (None for pnames fixedgl does not know).
pub fn get_pname_count(pname: GLenum) -> Option<usize> {
    if let Some(n) = crate::api::query_state::state_pname_count(pname) {
        return Some(n);
    }
    if let Some(n) = crate::texture::query::texture_pname_count(pname) {
        return Some(n);
    }
    Some(match pname {
        GL_MODELVIEW_MATRIX
        | GL_PROJECTION_MATRIX
        | GL_TEXTURE_MATRIX
        | GL_TRANSPOSE_MODELVIEW_MATRIX
        | GL_TRANSPOSE_PROJECTION_MATRIX
        | GL_TRANSPOSE_TEXTURE_MATRIX => 16,
        GL_CURRENT_COLOR
        | GL_CURRENT_SECONDARY_COLOR
        | GL_CURRENT_TEXTURE_COORDS
        | GL_VIEWPORT
        | GL_LIGHT_MODEL_AMBIENT
        | GL_COLOR_CLEAR_VALUE
        | GL_COLOR_WRITEMASK
        | GL_SCISSOR_BOX => 4,
        GL_CURRENT_NORMAL => 3,
        GL_MAX_VIEWPORT_DIMS
        | GL_DEPTH_RANGE
        | GL_POLYGON_MODE
        | GL_POINT_SIZE_RANGE
        | GL_ALIASED_POINT_SIZE_RANGE
        | GL_LINE_WIDTH_RANGE
        | GL_ALIASED_LINE_WIDTH_RANGE => 2,
        _ => 1,
    })
}

/// The number of values a light, material, light-model or glGet pname takes or returns:
/// what the C ABI uses to turn a pointer into a slice. Light and material pnames win over
/// glGet pnames with the same value.
pub fn pname_count(pname: GLenum) -> usize {
    light_pname_count(pname)
        .or_else(|| crate::api::fog::fog_pname_count(pname))
        .or_else(|| material_pname_count(pname))
        .or_else(|| light_model_pname_count(pname))
        .or_else(|| crate::texture::query::texture_param_pname_count(pname))
        .or_else(|| get_pname_count(pname))
        .unwrap_or(1)
}
