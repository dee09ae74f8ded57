//! glTexParameter, glGetTexParameter and glGetTexLevelParameter (GL 2.1 §3.8.4, §6.1.3;
//! Mesa main/texparam.c) for the GL 1.5 parameters. Parameters of later extensions that
//! Mesa also takes (swizzles, anisotropy, sRGB decode, …) are not implemented:
//! GL_INVALID_ENUM (docs/api-coverage.md).
//!
//! As in Mesa a display list records every form as glTexParameterfv (glTexParameteriv keeps
//! only its first value), and an unchanged value returns before any check of the value.

use super::object::{lock, TexFormat, TexImage};
use super::{image_target, lclampf, object_target, target_index};
use crate::context::Context;
use crate::convert::float_to_int;
use crate::enums::*;
use crate::types::*;

/// Integer-valued parameters (set_tex_parameteri).
fn is_int_pname(pname: GLenum) -> bool {
    matches!(
        pname,
        GL_TEXTURE_MIN_FILTER
            | GL_TEXTURE_MAG_FILTER
            | GL_TEXTURE_WRAP_S
            | GL_TEXTURE_WRAP_T
            | GL_TEXTURE_WRAP_R
            | GL_TEXTURE_BASE_LEVEL
            | GL_TEXTURE_MAX_LEVEL
            | GL_GENERATE_MIPMAP
            | GL_TEXTURE_COMPARE_MODE
            | GL_TEXTURE_COMPARE_FUNC
            | GL_DEPTH_TEXTURE_MODE
    )
}

/// `(GLint)(f ± 0.5)` saturated, as `_mesa_texture_parameterf` rounds a scalar.
fn round_param(f: f32) -> GLint {
    if f > 0.0 {
        if f > i32::MAX as f32 {
            i32::MAX
        } else {
            crate::convert::c_to_i32((f + 0.5) as f64)
        }
    } else if f < i32::MIN as f32 {
        i32::MIN
    } else {
        crate::convert::c_to_i32((f - 0.5) as f64)
    }
}

impl Context {
    /// The object glTexParameter / glGetTexParameter addresses: the active unit's binding for
    /// `target` (GL_INVALID_ENUM for another target).
    fn param_object(&mut self, target: GLenum) -> Option<super::TextureRef> {
        match object_target(target) {
            Some(t) => Some(self.bound_texture(self.texture.active_unit, t)),
            None => {
                self.set_error(GL_INVALID_ENUM);
                None
            }
        }
    }

    /// set_tex_parameteri: an integer parameter; false when nothing changed.
    fn set_param_i(&mut self, target: GLenum, pname: GLenum, v: GLint) {
        let Some(obj) = self.param_object(target) else {
            return;
        };
        let mut o = lock(&obj);
        let p = &mut o.params;
        let e = v as GLenum;
        let wrap_ok = |w: GLenum| {
            matches!(
                w,
                GL_CLAMP | GL_CLAMP_TO_EDGE | GL_CLAMP_TO_BORDER | GL_REPEAT | GL_MIRRORED_REPEAT
            )
        };
        let err = match pname {
            GL_TEXTURE_MIN_FILTER => {
                if p.min_filter == e {
                    return;
                }
                match e {
                    GL_NEAREST
                    | GL_LINEAR
                    | GL_NEAREST_MIPMAP_NEAREST
                    | GL_LINEAR_MIPMAP_NEAREST
                    | GL_NEAREST_MIPMAP_LINEAR
                    | GL_LINEAR_MIPMAP_LINEAR => {
                        p.min_filter = e;
                        None
                    }
                    _ => Some(GL_INVALID_ENUM),
                }
            }
            GL_TEXTURE_MAG_FILTER => {
                if p.mag_filter == e {
                    return;
                }
                match e {
                    GL_NEAREST | GL_LINEAR => {
                        p.mag_filter = e;
                        None
                    }
                    _ => Some(GL_INVALID_ENUM),
                }
            }
            GL_TEXTURE_WRAP_S | GL_TEXTURE_WRAP_T | GL_TEXTURE_WRAP_R => {
                let slot = match pname {
                    GL_TEXTURE_WRAP_S => &mut p.wrap_s,
                    GL_TEXTURE_WRAP_T => &mut p.wrap_t,
                    _ => &mut p.wrap_r,
                };
                if *slot == e {
                    return;
                }
                if wrap_ok(e) {
                    *slot = e;
                    None
                } else {
                    Some(GL_INVALID_ENUM)
                }
            }
            GL_TEXTURE_BASE_LEVEL => {
                if p.base_level == v {
                    return;
                }
                if v < 0 {
                    Some(GL_INVALID_VALUE)
                } else {
                    p.base_level = v;
                    None
                }
            }
            GL_TEXTURE_MAX_LEVEL => {
                if p.max_level == v {
                    return;
                }
                if v < 0 {
                    Some(GL_INVALID_VALUE)
                } else {
                    p.max_level = v;
                    None
                }
            }
            GL_GENERATE_MIPMAP => {
                p.generate_mipmap = v != 0;
                None
            }
            GL_TEXTURE_COMPARE_MODE => {
                if p.compare_mode == e {
                    return;
                }
                if e == GL_NONE || e == GL_COMPARE_R_TO_TEXTURE {
                    p.compare_mode = e;
                    None
                } else {
                    Some(GL_INVALID_ENUM)
                }
            }
            GL_TEXTURE_COMPARE_FUNC => {
                if p.compare_func == e {
                    return;
                }
                match e {
                    GL_LEQUAL | GL_GEQUAL | GL_EQUAL | GL_NOTEQUAL | GL_LESS | GL_GREATER
                    | GL_ALWAYS | GL_NEVER => {
                        p.compare_func = e;
                        None
                    }
                    _ => Some(GL_INVALID_ENUM),
                }
            }
            GL_DEPTH_TEXTURE_MODE => {
                if p.depth_texture_mode == e {
                    return;
                }
                // GL_RED too: llvmpipe has ARB_texture_rg (texparam.c:519).
                match e {
                    GL_LUMINANCE | GL_INTENSITY | GL_ALPHA | GL_RED => {
                        p.depth_texture_mode = e;
                        None
                    }
                    _ => Some(GL_INVALID_ENUM),
                }
            }
            _ => Some(GL_INVALID_ENUM),
        };
        match err {
            None => o.touch(),
            Some(e) => {
                drop(o);
                self.set_error(e);
            }
        }
    }

    /// set_tex_parameterf: a float parameter (`v[0]`, or the four of the border colour).
    fn set_param_f(&mut self, target: GLenum, pname: GLenum, v: [f32; 4]) {
        let Some(obj) = self.param_object(target) else {
            return;
        };
        let mut o = lock(&obj);
        let p = &mut o.params;
        match pname {
            GL_TEXTURE_MIN_LOD => p.min_lod = v[0],
            GL_TEXTURE_MAX_LOD => p.max_lod = v[0],
            GL_TEXTURE_PRIORITY => p.priority = v[0].clamp(0.0, 1.0),
            GL_TEXTURE_LOD_BIAS => p.lod_bias = v[0],
            GL_TEXTURE_BORDER_COLOR => p.border_color = v,
            _ => {
                drop(o);
                return self.set_error(GL_INVALID_ENUM);
            }
        }
        o.touch();
    }

    /// glTexParameterfv: integer parameters truncated (`(GLint) params[0]`).
    pub fn tex_parameter_fv(&mut self, target: GLenum, pname: GLenum, params: &[GLfloat]) {
        let mut p = [0.0f32; 4];
        let n = params.len().min(4);
        p[..n].copy_from_slice(&params[..n]);
        crate::api::list::record!(self, move |c: &mut Context| c
            .tex_parameter_fv(target, pname, &p));
        if self.inside_begin_end_else_flush() {
            return;
        }
        if pname == GL_TEXTURE_BORDER_COLOR && params.len() < 4 {
            return self.set_error(GL_INVALID_VALUE);
        }
        if is_int_pname(pname) {
            self.set_param_i(target, pname, crate::convert::c_to_i32(p[0] as f64));
        } else {
            self.set_param_f(target, pname, p);
        }
    }

    /// glTexParameterf: integer parameters rounded; the border colour is GL_INVALID_ENUM.
    pub fn tex_parameter_f(&mut self, target: GLenum, pname: GLenum, param: GLfloat) {
        if self.lists.recording() {
            return self.tex_parameter_fv(target, pname, &[param, 0.0, 0.0, 0.0]);
        }
        if self.inside_begin_end_else_flush() {
            return;
        }
        if pname == GL_TEXTURE_BORDER_COLOR {
            // Mesa looks the object up first.
            if self.param_object(target).is_some() {
                self.set_error(GL_INVALID_ENUM);
            }
            return;
        }
        if is_int_pname(pname) {
            self.set_param_i(target, pname, round_param(param));
        } else {
            self.set_param_f(target, pname, [param, 0.0, 0.0, 0.0]);
        }
    }

    /// glTexParameteri: float parameters converted; the border colour is GL_INVALID_ENUM.
    pub fn tex_parameter_i(&mut self, target: GLenum, pname: GLenum, param: GLint) {
        if self.lists.recording() {
            return self.tex_parameter_fv(target, pname, &[param as f32, 0.0, 0.0, 0.0]);
        }
        if self.inside_begin_end_else_flush() {
            return;
        }
        if pname == GL_TEXTURE_BORDER_COLOR {
            if self.param_object(target).is_some() {
                self.set_error(GL_INVALID_ENUM);
            }
            return;
        }
        if is_int_pname(pname) {
            self.set_param_i(target, pname, param);
        } else {
            self.set_param_f(target, pname, [param as f32, 0.0, 0.0, 0.0]);
        }
    }

    /// glTexParameteriv: the border colour by Mesa's INT_TO_FLOAT. In a display list only
    /// the first value is kept (Mesa's save_TexParameteriv).
    pub fn tex_parameter_iv(&mut self, target: GLenum, pname: GLenum, params: &[GLint]) {
        if self.lists.recording() {
            let v = params.first().copied().unwrap_or(0) as f32;
            return self.tex_parameter_fv(target, pname, &[v, 0.0, 0.0, 0.0]);
        }
        if self.inside_begin_end_else_flush() {
            return;
        }
        if pname == GL_TEXTURE_BORDER_COLOR {
            if params.len() < 4 {
                return self.set_error(GL_INVALID_VALUE);
            }
            let c = [0, 1, 2, 3].map(|i| super::int_to_float(params[i]));
            return self.set_param_f(target, pname, c);
        }
        let v = params.first().copied().unwrap_or(0);
        if is_int_pname(pname) {
            self.set_param_i(target, pname, v);
        } else {
            self.set_param_f(target, pname, [v as f32, 0.0, 0.0, 0.0]);
        }
    }

    /// The value of a texture parameter as Mesa's get_tex_parameterfv / iv return them, or
    /// GL_INVALID_ENUM. `int` selects the integer conversions.
    fn tex_parameter_value(
        &mut self,
        target: GLenum,
        pname: GLenum,
        int: bool,
    ) -> Option<Vec<f64>> {
        if self.inside_begin_end_else_flush() {
            return None;
        }
        let obj = self.param_object(target)?;
        let clamp_border = int || self.fragment_clamped();
        let o = lock(&obj);
        let p = &o.params;
        let e = |v: GLenum| Some(vec![v as GLint as f64]);
        let f = |v: f32| Some(vec![if int { lclampf(v) as f64 } else { v as f64 }]);
        let v = match pname {
            GL_TEXTURE_MAG_FILTER => e(p.mag_filter),
            GL_TEXTURE_MIN_FILTER => e(p.min_filter),
            GL_TEXTURE_WRAP_S => e(p.wrap_s),
            GL_TEXTURE_WRAP_T => e(p.wrap_t),
            GL_TEXTURE_WRAP_R => e(p.wrap_r),
            GL_TEXTURE_BORDER_COLOR => {
                let c = if clamp_border {
                    p.border_color.map(|v| v.clamp(0.0, 1.0))
                } else {
                    p.border_color
                };
                Some(
                    c.iter()
                        .map(|&v| {
                            if int {
                                float_to_int(v) as f64
                            } else {
                                v as f64
                            }
                        })
                        .collect(),
                )
            }
            GL_TEXTURE_RESIDENT => Some(vec![1.0]),
            GL_TEXTURE_PRIORITY => Some(vec![if int {
                float_to_int(p.priority) as f64
            } else {
                p.priority as f64
            }]),
            GL_TEXTURE_MIN_LOD => f(p.min_lod),
            GL_TEXTURE_MAX_LOD => f(p.max_lod),
            GL_TEXTURE_BASE_LEVEL => Some(vec![p.base_level as f64]),
            GL_TEXTURE_MAX_LEVEL => Some(vec![p.max_level as f64]),
            GL_GENERATE_MIPMAP => Some(vec![p.generate_mipmap as i32 as f64]),
            GL_TEXTURE_COMPARE_MODE => e(p.compare_mode),
            GL_TEXTURE_COMPARE_FUNC => e(p.compare_func),
            GL_DEPTH_TEXTURE_MODE => e(p.depth_texture_mode),
            GL_TEXTURE_LOD_BIAS => f(p.lod_bias),
            _ => None,
        };
        drop(o);
        if v.is_none() {
            self.set_error(GL_INVALID_ENUM);
        }
        v
    }

    /// glGetTexParameterfv: the border colour clamped while fragment colours are.
    pub fn get_tex_parameter_fv(&mut self, target: GLenum, pname: GLenum, params: &mut [GLfloat]) {
        if let Some(v) = self.tex_parameter_value(target, pname, false) {
            for (o, x) in params.iter_mut().zip(v) {
                *o = x as f32;
            }
        }
    }

    /// glGetTexParameteriv: LOD values rounded and saturated, colours by FLOAT_TO_INT.
    pub fn get_tex_parameter_iv(&mut self, target: GLenum, pname: GLenum, params: &mut [GLint]) {
        if let Some(v) = self.tex_parameter_value(target, pname, true) {
            for (o, x) in params.iter_mut().zip(v) {
                *o = x as GLint;
            }
        }
    }

    /// glGetTexLevelParameteriv (as integers); None after recording an error. Mesa checks the
    /// target, then the level (GL_INVALID_VALUE), then the pname.
    fn tex_level_parameter(
        &mut self,
        target: GLenum,
        level: GLint,
        pname: GLenum,
    ) -> Option<GLint> {
        if self.inside_begin_end_else_flush() {
            return None;
        }
        let it = match target {
            GL_TEXTURE_1D | GL_PROXY_TEXTURE_1D => image_target(target, 1),
            GL_TEXTURE_3D | GL_PROXY_TEXTURE_3D => image_target(target, 3),
            _ => image_target(target, 2),
        };
        let Some(it) = it else {
            self.set_error(GL_INVALID_ENUM);
            return None;
        };
        if level < 0 || level as usize >= super::max_levels(it.target) {
            self.set_error(GL_INVALID_VALUE);
            return None;
        }
        let obj = if it.proxy {
            self.texture.proxies[target_index(it.target)].clone()
        } else {
            self.bound_texture(self.texture.active_unit, it.target)
        };
        let o = lock(&obj);
        let img = o.image(level as usize, it.face).cloned();
        drop(o);
        let r = level_value(img.as_ref(), pname, it.proxy);
        match r {
            Ok(v) => Some(v),
            Err(e) => {
                self.set_error(e);
                None
            }
        }
    }

    /// glGetTexLevelParameteriv.
    pub fn get_tex_level_parameter_iv(
        &mut self,
        target: GLenum,
        level: GLint,
        pname: GLenum,
        params: &mut [GLint],
    ) {
        if let Some(v) = self.tex_level_parameter(target, level, pname) {
            if let Some(o) = params.first_mut() {
                *o = v;
            }
        }
    }

    /// glGetTexLevelParameterfv (the integer value as a float). Mesa writes the result even
    /// after an error (an uninitialized integer); fixedgl leaves `params` unchanged then.
    pub fn get_tex_level_parameter_fv(
        &mut self,
        target: GLenum,
        level: GLint,
        pname: GLenum,
        params: &mut [GLfloat],
    ) {
        if let Some(v) = self.tex_level_parameter(target, level, pname) {
            if let Some(o) = params.first_mut() {
                *o = v as f32;
            }
        }
    }
}

/// get_tex_level_parameter_image: one image's level parameter (an unspecified image reads
/// as Mesa's dummy image: size 0, internal format GL_RGBA, no components).
fn level_value(img: Option<&TexImage>, pname: GLenum, proxy: bool) -> Result<GLint, GLenum> {
    use raster::texture::Sizes;
    let sizes = match img.map(|i| i.format) {
        Some(TexFormat::Plain(f)) => f.sizes(),
        Some(TexFormat::Compressed(c)) => c.sizes(),
        None => Sizes::default(),
    };
    let base = img.map_or(GL_NONE, |i| i.base_format);
    let compressed = matches!(img.map(|i| i.format), Some(TexFormat::Compressed(_)));
    let has = |ch: GLenum| base_has_channel(base, ch);
    let v = match pname {
        GL_TEXTURE_WIDTH => img.map_or(0, |i| i.width as GLint),
        GL_TEXTURE_HEIGHT => img.map_or(0, |i| i.height as GLint),
        GL_TEXTURE_DEPTH => img.map_or(0, |i| i.depth as GLint),
        GL_TEXTURE_INTERNAL_FORMAT => match img {
            None => GL_RGBA as GLint,
            Some(i) => match i.format {
                TexFormat::Compressed(c) => c.gl_enum() as GLint,
                TexFormat::Plain(_) => super::compressed::generic_base_format(i.internal_format)
                    .unwrap_or(i.internal_format) as GLint,
            },
        },
        GL_TEXTURE_BORDER => img.map_or(0, |i| i.border as GLint),
        GL_TEXTURE_RED_SIZE => {
            if has(pname) {
                sizes.red as GLint
            } else {
                0
            }
        }
        GL_TEXTURE_GREEN_SIZE => {
            if has(pname) {
                sizes.green as GLint
            } else {
                0
            }
        }
        GL_TEXTURE_BLUE_SIZE => {
            if has(pname) {
                sizes.blue as GLint
            } else {
                0
            }
        }
        GL_TEXTURE_ALPHA_SIZE => {
            if has(pname) {
                sizes.alpha as GLint
            } else {
                0
            }
        }
        GL_TEXTURE_LUMINANCE_SIZE | GL_TEXTURE_INTENSITY_SIZE => {
            if !has(pname) {
                0
            } else {
                let own = if pname == GL_TEXTURE_LUMINANCE_SIZE {
                    sizes.luminance
                } else {
                    sizes.intensity
                };
                let mut v = own;
                if v == 0 {
                    v = sizes.red.min(sizes.green);
                }
                if v == 0 && pname == GL_TEXTURE_INTENSITY_SIZE {
                    v = sizes.alpha;
                }
                v as GLint
            }
        }
        GL_TEXTURE_DEPTH_SIZE => sizes.depth as GLint,
        // GL_TEXTURE_STENCIL_SIZE (EXT_packed_depth_stencil), which Mesa answers: no format
        // fixedgl stores has stencil bits.
        0x88F1 => 0,
        GL_TEXTURE_COMPRESSED => compressed as GLint,
        GL_TEXTURE_COMPRESSED_IMAGE_SIZE => match img {
            Some(TexImage {
                format: TexFormat::Compressed(c),
                width,
                height,
                depth,
                ..
            }) if !proxy => c.image_size(*width, *height, *depth) as GLint,
            _ => return Err(GL_INVALID_OPERATION),
        },
        _ => return Err(GL_INVALID_ENUM),
    };
    Ok(v)
}

/// `_mesa_base_format_has_channel`.
fn base_has_channel(base: GLenum, pname: GLenum) -> bool {
    match pname {
        GL_TEXTURE_RED_SIZE | GL_TEXTURE_GREEN_SIZE | GL_TEXTURE_BLUE_SIZE => {
            matches!(base, GL_RGB | GL_RGBA)
        }
        GL_TEXTURE_ALPHA_SIZE => matches!(base, GL_ALPHA | GL_LUMINANCE_ALPHA | GL_RGBA),
        GL_TEXTURE_LUMINANCE_SIZE => matches!(base, GL_LUMINANCE | GL_LUMINANCE_ALPHA),
        GL_TEXTURE_INTENSITY_SIZE => base == GL_INTENSITY,
        _ => false,
    }
}
