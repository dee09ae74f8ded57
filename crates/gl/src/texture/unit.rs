//! Texture units (GL 2.1 §3.8.13–§3.8.16, §2.11.4): bindings and the LOD bias of every unit
//! glActiveTexture can select, and the fixed-function state of the first
//! [`MAX_TEXTURE_COORD_UNITS`]: enables, environment (glTexEnv, main/texenv.c) and
//! coordinate generation (glTexGen, main/texgen.c).

use glam::Vec4;

use super::object::TextureRef;
use super::{int_to_float, MAX_COMBINED_TEXTURE_IMAGE_UNITS, MAX_TEXTURE_COORD_UNITS};
use crate::api::list::record;
use crate::context::Context;
use crate::convert::float_to_int;
use crate::enums::*;
use crate::types::*;

/// glTexEnv state of one unit (table 6.22), GL_COMBINE's included. Mesa's default combine
/// state: MODULATE, sources (TEXTURE, PREVIOUS, CONSTANT), operands (SRC_COLOR, SRC_COLOR,
/// SRC_ALPHA) and SRC_ALPHA for alpha, scales 1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexEnv {
    pub mode: GLenum,
    /// GL_TEXTURE_ENV_COLOR as given; rendering uses it clamped to [0, 1].
    pub color: Vec4,
    pub combine_rgb: GLenum,
    pub combine_alpha: GLenum,
    pub source_rgb: [GLenum; 3],
    pub source_alpha: [GLenum; 3],
    pub operand_rgb: [GLenum; 3],
    pub operand_alpha: [GLenum; 3],
    /// log2 of GL_RGB_SCALE / GL_ALPHA_SCALE (0, 1, 2).
    pub rgb_shift: u32,
    pub alpha_shift: u32,
}

impl Default for TexEnv {
    fn default() -> Self {
        TexEnv {
            mode: GL_MODULATE,
            color: Vec4::ZERO,
            combine_rgb: GL_MODULATE,
            combine_alpha: GL_MODULATE,
            source_rgb: [GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT],
            source_alpha: [GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT],
            operand_rgb: [GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA],
            operand_alpha: [GL_SRC_ALPHA; 3],
            rgb_shift: 0,
            alpha_shift: 0,
        }
    }
}

impl TexEnv {
    /// GL_TEXTURE_ENV_COLOR clamped to [0, 1] (Mesa's EnvColor).
    pub fn color_clamped(&self) -> Vec4 {
        self.color.clamp(Vec4::ZERO, Vec4::ONE)
    }
}

/// The generation function of one coordinate (s, t, r or q).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexGen {
    pub mode: GLenum,
    pub object_plane: [f32; 4],
    /// The plane as stored: the given plane times the inverse of the modelview current at
    /// the glTexGen call (`_mesa_transform_vector`).
    pub eye_plane: [f32; 4],
}

/// The fixed-function state of one texture unit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FixedUnit {
    /// Enabled targets, bits [`super::target_bit`].
    pub enabled: u8,
    /// GL_TEXTURE_GEN_S/T/R/Q, bits 0–3.
    pub gen_enabled: u8,
    pub env: TexEnv,
    /// s, t, r, q.
    pub gen: [TexGen; 4],
}

impl Default for FixedUnit {
    fn default() -> Self {
        let plane = |i: usize| {
            let mut p = [0.0; 4];
            if i < 2 {
                p[i] = 1.0;
            }
            p
        };
        FixedUnit {
            enabled: 0,
            gen_enabled: 0,
            env: TexEnv::default(),
            gen: std::array::from_fn(|i| TexGen {
                mode: GL_EYE_LINEAR,
                object_plane: plane(i),
                eye_plane: plane(i),
            }),
        }
    }
}

/// What every texture unit has: the bound objects (indexed as [`super::TARGETS`]) and the
/// unit's GL_TEXTURE_LOD_BIAS.
#[derive(Clone, Debug)]
pub struct UnitBindings {
    pub bound: [TextureRef; 4],
    pub lod_bias: f32,
}

/// The texture state of a context.
#[derive(Clone, Debug)]
pub struct TextureState {
    /// glActiveTexture's unit (0 … [`MAX_COMBINED_TEXTURE_IMAGE_UNITS`] − 1).
    pub active_unit: usize,
    pub units: Vec<UnitBindings>,
    pub fixed: [FixedUnit; MAX_TEXTURE_COORD_UNITS],
    /// The proxy objects (per context), indexed as [`super::TARGETS`].
    pub proxies: [TextureRef; 4],
    /// GL_COORD_REPLACE per unit (glTexEnv GL_POINT_SPRITE; stored, not rendered).
    pub coord_replace: u32,
    /// Units bound to since the context was made (Mesa's NumCurrentTexUsed): what
    /// glPushAttrib(GL_TEXTURE_BIT) saves.
    pub num_used: usize,
}

impl TextureState {
    /// State bound to the default objects `defaults`.
    pub fn new(defaults: &[TextureRef; 4]) -> Self {
        let proxies = super::TARGETS.map(|t| {
            std::sync::Arc::new(std::sync::Mutex::new(super::TextureObject::new(0, Some(t))))
        });
        TextureState {
            active_unit: 0,
            units: (0..MAX_COMBINED_TEXTURE_IMAGE_UNITS)
                .map(|_| UnitBindings {
                    bound: defaults.clone(),
                    lod_bias: 0.0,
                })
                .collect(),
            fixed: [FixedUnit::default(); MAX_TEXTURE_COORD_UNITS],
            proxies,
            coord_replace: 0,
            num_used: 0,
        }
    }

    /// The active unit's fixed-function state, if it has one.
    pub fn active_fixed(&self) -> Option<&FixedUnit> {
        self.fixed.get(self.active_unit)
    }
}

/// The term index of a GL_SOURCEn_RGB / _ALPHA or GL_OPERANDn pname, and whether it is alpha.
fn combiner_term(pname: GLenum, rgb0: GLenum, alpha0: GLenum) -> Option<(usize, bool)> {
    if (rgb0..rgb0 + 3).contains(&pname) {
        Some(((pname - rgb0) as usize, false))
    } else if (alpha0..alpha0 + 3).contains(&pname) {
        Some(((pname - alpha0) as usize, true))
    } else {
        None
    }
}

impl Context {
    /// glActiveTexture: GL_INVALID_ENUM beyond GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS.
    pub fn active_texture(&mut self, texture: GLenum) {
        record!(self, move |c: &mut Context| c.active_texture(texture));
        if self.inside_begin_end_else_flush() {
            return;
        }
        let unit = texture.wrapping_sub(GL_TEXTURE0) as usize;
        if unit == self.texture.active_unit {
            return;
        }
        if unit >= MAX_COMBINED_TEXTURE_IMAGE_UNITS {
            return self.set_error(GL_INVALID_ENUM);
        }
        self.texture.active_unit = unit;
        if self.transform.matrix_mode == GL_TEXTURE {
            self.transform.texture_unit = unit;
        }
    }

    /// The active unit's fixed-function state for glTexEnv(GL_TEXTURE_ENV), None for the
    /// units beyond GL_MAX_TEXTURE_COORDS (Mesa ignores those calls).
    fn env_unit(&mut self) -> Option<&mut FixedUnit> {
        let u = self.texture.active_unit;
        self.texture.fixed.get_mut(u)
    }

    /// glTexEnvfv: GL_TEXTURE_ENV (mode, colour, GL_COMBINE state), GL_TEXTURE_FILTER_CONTROL
    /// (GL_TEXTURE_LOD_BIAS) and GL_POINT_SPRITE (GL_COORD_REPLACE). Errors as
    /// texenv.c: GL_INVALID_ENUM for a bad target, pname or value, GL_INVALID_VALUE for a
    /// scale other than 1, 2, 4 or a COORD_REPLACE other than GL_TRUE/GL_FALSE.
    pub fn tex_env_fv(&mut self, target: GLenum, pname: GLenum, params: &[GLfloat]) {
        let mut p = [0.0f32; 4];
        let n = params.len().min(4);
        p[..n].copy_from_slice(&params[..n]);
        record!(self, move |c: &mut Context| c.tex_env_fv(target, pname, &p));
        if self.inside_begin_end_else_flush() {
            return;
        }
        if pname == GL_TEXTURE_ENV_COLOR && params.len() < 4 {
            return self.set_error(GL_INVALID_VALUE);
        }
        self.tex_env(target, pname, p);
    }

    fn tex_env(&mut self, target: GLenum, pname: GLenum, p: [f32; 4]) {
        let ip = p[0] as GLint;
        let e = ip as GLenum;
        match target {
            GL_TEXTURE_ENV => {
                // Mesa fetches the unit first: nothing happens (and no error) on units
                // without fixed-function state.
                if self.env_unit().is_none() {
                    return;
                }
                let mut err = GL_NO_ERROR;
                {
                    let Some(u) = self.env_unit() else { return };
                    let env = &mut u.env;
                    match pname {
                        GL_TEXTURE_ENV_MODE => {
                            if env.mode != e {
                                match e {
                                    GL_MODULATE | GL_BLEND | GL_DECAL | GL_REPLACE | GL_ADD
                                    | GL_COMBINE => env.mode = e,
                                    // EXT_texture's GL_REPLACE_EXT means GL_REPLACE.
                                    GL_REPLACE_EXT => env.mode = GL_REPLACE,
                                    _ => err = GL_INVALID_ENUM,
                                }
                            }
                        }
                        GL_TEXTURE_ENV_COLOR => env.color = Vec4::from_array(p),
                        GL_COMBINE_RGB | GL_COMBINE_ALPHA => {
                            let legal = match e {
                                GL_REPLACE | GL_MODULATE | GL_ADD | GL_ADD_SIGNED
                                | GL_INTERPOLATE | GL_SUBTRACT => true,
                                GL_DOT3_RGB | GL_DOT3_RGBA => pname == GL_COMBINE_RGB,
                                _ => false,
                            };
                            if !legal {
                                err = GL_INVALID_ENUM;
                            } else if pname == GL_COMBINE_RGB {
                                env.combine_rgb = e;
                            } else {
                                env.combine_alpha = e;
                            }
                        }
                        _ => {
                            if let Some((term, alpha)) =
                                combiner_term(pname, GL_SOURCE0_RGB, GL_SOURCE0_ALPHA)
                            {
                                let legal = matches!(
                                    e,
                                    GL_TEXTURE | GL_CONSTANT | GL_PRIMARY_COLOR | GL_PREVIOUS
                                ) || (GL_TEXTURE0
                                    ..GL_TEXTURE0 + MAX_TEXTURE_COORD_UNITS as u32)
                                    .contains(&e);
                                if !legal {
                                    err = GL_INVALID_ENUM;
                                } else if alpha {
                                    env.source_alpha[term] = e;
                                } else {
                                    env.source_rgb[term] = e;
                                }
                            } else if let Some((term, alpha)) =
                                combiner_term(pname, GL_OPERAND0_RGB, GL_OPERAND0_ALPHA)
                            {
                                let legal = match e {
                                    GL_SRC_COLOR | GL_ONE_MINUS_SRC_COLOR => !alpha,
                                    GL_SRC_ALPHA | GL_ONE_MINUS_SRC_ALPHA => true,
                                    _ => false,
                                };
                                if !legal {
                                    err = GL_INVALID_ENUM;
                                } else if alpha {
                                    env.operand_alpha[term] = e;
                                } else {
                                    env.operand_rgb[term] = e;
                                }
                            } else if pname == GL_RGB_SCALE || pname == GL_ALPHA_SCALE {
                                let shift = if p[0] == 1.0 {
                                    Some(0)
                                } else if p[0] == 2.0 {
                                    Some(1)
                                } else if p[0] == 4.0 {
                                    Some(2)
                                } else {
                                    None
                                };
                                match shift {
                                    None => err = GL_INVALID_VALUE,
                                    Some(s) if pname == GL_RGB_SCALE => env.rgb_shift = s,
                                    Some(s) => env.alpha_shift = s,
                                }
                            } else {
                                err = GL_INVALID_ENUM;
                            }
                        }
                    }
                }
                if err != GL_NO_ERROR {
                    self.set_error(err);
                }
            }
            GL_TEXTURE_FILTER_CONTROL => {
                if pname == GL_TEXTURE_LOD_BIAS {
                    let u = self.texture.active_unit;
                    self.texture.units[u].lod_bias = p[0];
                } else {
                    self.set_error(GL_INVALID_ENUM);
                }
            }
            GL_POINT_SPRITE => {
                let u = self.texture.active_unit;
                if pname != GL_COORD_REPLACE {
                    return self.set_error(GL_INVALID_ENUM);
                }
                if u >= MAX_TEXTURE_COORD_UNITS {
                    return self.set_error(GL_INVALID_OPERATION);
                }
                match ip {
                    1 => self.texture.coord_replace |= 1 << u,
                    0 => self.texture.coord_replace &= !(1 << u),
                    _ => self.set_error(GL_INVALID_VALUE),
                }
            }
            _ => self.set_error(GL_INVALID_ENUM),
        }
    }

    /// glTexEnvf: as glTexEnvfv with (param, 0, 0, 0).
    pub fn tex_env_f(&mut self, target: GLenum, pname: GLenum, param: GLfloat) {
        self.tex_env_fv(target, pname, &[param, 0.0, 0.0, 0.0]);
    }

    /// glTexEnvi: as glTexEnvfv with (param as float, 0, 0, 0).
    pub fn tex_env_i(&mut self, target: GLenum, pname: GLenum, param: GLint) {
        self.tex_env_fv(target, pname, &[param as f32, 0.0, 0.0, 0.0]);
    }

    /// glTexEnviv: GL_TEXTURE_ENV_COLOR by Mesa's INT_TO_FLOAT, the rest as floats.
    pub fn tex_env_iv(&mut self, target: GLenum, pname: GLenum, params: &[GLint]) {
        if pname == GL_TEXTURE_ENV_COLOR {
            if params.len() < 4 {
                if self.inside_begin_end_else_flush() {
                    return;
                }
                return self.set_error(GL_INVALID_VALUE);
            }
            let p = [0, 1, 2, 3].map(|i| int_to_float(params[i]));
            self.tex_env_fv(target, pname, &p);
        } else {
            let v = params.first().copied().unwrap_or(0);
            self.tex_env_fv(target, pname, &[v as f32, 0.0, 0.0, 0.0]);
        }
    }

    /// The glGetTexEnv value of a GL_TEXTURE_ENV enum pname, or the error.
    fn env_value(env: &TexEnv, pname: GLenum) -> Result<GLint, GLenum> {
        let e = |v: GLenum| Ok(v as GLint);
        match pname {
            GL_TEXTURE_ENV_MODE => e(env.mode),
            GL_COMBINE_RGB => e(env.combine_rgb),
            GL_COMBINE_ALPHA => e(env.combine_alpha),
            GL_RGB_SCALE => Ok(1 << env.rgb_shift),
            GL_ALPHA_SCALE => Ok(1 << env.alpha_shift),
            _ => {
                if let Some((t, a)) = combiner_term(pname, GL_SOURCE0_RGB, GL_SOURCE0_ALPHA) {
                    e(if a {
                        env.source_alpha[t]
                    } else {
                        env.source_rgb[t]
                    })
                } else if let Some((t, a)) =
                    combiner_term(pname, GL_OPERAND0_RGB, GL_OPERAND0_ALPHA)
                {
                    e(if a {
                        env.operand_alpha[t]
                    } else {
                        env.operand_rgb[t]
                    })
                } else {
                    Err(GL_INVALID_ENUM)
                }
            }
        }
    }

    /// glGetTexEnv as floats or ints (`int`): the common part of the getters.
    fn get_tex_env(&mut self, target: GLenum, pname: GLenum, int: bool) -> Option<[f64; 4]> {
        if self.inside_begin_end_else_flush() {
            return None;
        }
        let u = self.texture.active_unit;
        match target {
            GL_TEXTURE_ENV => {
                let env = self.texture.fixed.get(u)?.env;
                if pname == GL_TEXTURE_ENV_COLOR {
                    let c = if int || self.fragment_clamped() {
                        env.color_clamped()
                    } else {
                        env.color
                    };
                    let c = c.to_array();
                    return Some(if int {
                        c.map(|v| float_to_int(v) as f64)
                    } else {
                        c.map(|v| v as f64)
                    });
                }
                match Self::env_value(&env, pname) {
                    Ok(v) => Some([v as f64, 0.0, 0.0, 0.0]),
                    Err(e) => {
                        self.set_error(e);
                        None
                    }
                }
            }
            GL_TEXTURE_FILTER_CONTROL if pname == GL_TEXTURE_LOD_BIAS => {
                let b = self.texture.units[u].lod_bias;
                Some([
                    if int { (b as GLint) as f64 } else { b as f64 },
                    0.0,
                    0.0,
                    0.0,
                ])
            }
            GL_TEXTURE_FILTER_CONTROL => {
                self.set_error(GL_INVALID_ENUM);
                None
            }
            GL_POINT_SPRITE => {
                if pname != GL_COORD_REPLACE {
                    self.set_error(GL_INVALID_ENUM);
                    return None;
                }
                if u >= MAX_TEXTURE_COORD_UNITS {
                    self.set_error(GL_INVALID_OPERATION);
                    return None;
                }
                let on = self.texture.coord_replace & (1 << u) != 0;
                Some([on as i32 as f64, 0.0, 0.0, 0.0])
            }
            _ => {
                self.set_error(GL_INVALID_ENUM);
                None
            }
        }
    }

    /// glGetTexEnvfv: GL_TEXTURE_ENV_COLOR clamped while fragment colours are.
    pub fn get_tex_env_fv(&mut self, target: GLenum, pname: GLenum, params: &mut [GLfloat]) {
        let Some(v) = self.get_tex_env(target, pname, false) else {
            return;
        };
        let n = if pname == GL_TEXTURE_ENV_COLOR { 4 } else { 1 };
        for (o, x) in params.iter_mut().zip(v).take(n) {
            *o = x as f32;
        }
    }

    /// glGetTexEnviv: GL_TEXTURE_ENV_COLOR clamped, by FLOAT_TO_INT.
    pub fn get_tex_env_iv(&mut self, target: GLenum, pname: GLenum, params: &mut [GLint]) {
        let Some(v) = self.get_tex_env(target, pname, true) else {
            return;
        };
        let n = if pname == GL_TEXTURE_ENV_COLOR { 4 } else { 1 };
        for (o, x) in params.iter_mut().zip(v).take(n) {
            *o = x as GLint;
        }
    }

    /// The texgen unit for glTexGen / glGetTexGen (texgen.c get_texgen): GL_INVALID_OPERATION
    /// for a unit beyond GL_MAX_TEXTURE_COORDS, then GL_INVALID_ENUM for a bad coordinate.
    fn texgen_coord(&mut self, coord: GLenum) -> Option<(usize, usize)> {
        let u = self.texture.active_unit;
        if u >= MAX_TEXTURE_COORD_UNITS {
            self.set_error(GL_INVALID_OPERATION);
            return None;
        }
        match coord {
            GL_S | GL_T | GL_R | GL_Q => Some((u, (coord - GL_S) as usize)),
            _ => {
                self.set_error(GL_INVALID_ENUM);
                None
            }
        }
    }

    /// glTexGenfv: GL_TEXTURE_GEN_MODE, GL_OBJECT_PLANE, GL_EYE_PLANE (stored through the
    /// inverse of the modelview current now).
    pub fn tex_gen_fv(&mut self, coord: GLenum, pname: GLenum, params: &[GLfloat]) {
        let mut p = [0.0f32; 4];
        let n = params.len().min(4);
        p[..n].copy_from_slice(&params[..n]);
        record!(self, move |c: &mut Context| c.tex_gen_fv(coord, pname, &p));
        if self.inside_begin_end_else_flush() {
            return;
        }
        if matches!(pname, GL_OBJECT_PLANE | GL_EYE_PLANE) && params.len() < 4 {
            return self.set_error(GL_INVALID_VALUE);
        }
        self.tex_gen(coord, pname, p);
    }

    fn tex_gen(&mut self, coord: GLenum, pname: GLenum, p: [f32; 4]) {
        let Some((u, i)) = self.texgen_coord(coord) else {
            return;
        };
        match pname {
            GL_TEXTURE_GEN_MODE => {
                let mode = p[0] as GLint as GLenum;
                if self.texture.fixed[u].gen[i].mode == mode {
                    return;
                }
                let legal = match mode {
                    GL_OBJECT_LINEAR | GL_EYE_LINEAR => true,
                    GL_SPHERE_MAP => coord == GL_S || coord == GL_T,
                    GL_REFLECTION_MAP | GL_NORMAL_MAP => coord != GL_Q,
                    _ => false,
                };
                if !legal {
                    return self.set_error(GL_INVALID_ENUM);
                }
                self.texture.fixed[u].gen[i].mode = mode;
            }
            GL_OBJECT_PLANE => self.texture.fixed[u].gen[i].object_plane = p,
            GL_EYE_PLANE => {
                let inv = *self.transform.modelview.top_matrix_mut().analysed_inverse();
                self.texture.fixed[u].gen[i].eye_plane =
                    crate::matrix::transform_row_vector(p, &inv);
            }
            _ => self.set_error(GL_INVALID_ENUM),
        }
    }

    /// glTexGenf (no check that the pname is a scalar one: planes become (param, 0, 0, 0)).
    pub fn tex_gen_f(&mut self, coord: GLenum, pname: GLenum, param: GLfloat) {
        self.tex_gen_fv(coord, pname, &[param, 0.0, 0.0, 0.0]);
    }

    /// glTexGeni.
    pub fn tex_gen_i(&mut self, coord: GLenum, pname: GLenum, param: GLint) {
        self.tex_gen_fv(coord, pname, &[param as f32, 0.0, 0.0, 0.0]);
    }

    /// glTexGend.
    pub fn tex_gen_d(&mut self, coord: GLenum, pname: GLenum, param: GLdouble) {
        self.tex_gen_fv(coord, pname, &[param as f32, 0.0, 0.0, 0.0]);
    }

    /// glTexGeniv: values converted to float.
    pub fn tex_gen_iv(&mut self, coord: GLenum, pname: GLenum, params: &[GLint]) {
        let p: Vec<f32> = params.iter().take(4).map(|&v| v as f32).collect();
        self.tex_gen_fv(coord, pname, &p);
    }

    /// glTexGendv: values converted to float.
    pub fn tex_gen_dv(&mut self, coord: GLenum, pname: GLenum, params: &[GLdouble]) {
        let p: Vec<f32> = params.iter().take(4).map(|&v| v as f32).collect();
        self.tex_gen_fv(coord, pname, &p);
    }

    /// The glGetTexGen values of `pname` (1 or 4), or None after recording the error.
    fn get_tex_gen(&mut self, coord: GLenum, pname: GLenum) -> Option<(TexGen, usize)> {
        if self.inside_begin_end_else_flush() {
            return None;
        }
        let (u, i) = self.texgen_coord(coord)?;
        let g = self.texture.fixed[u].gen[i];
        match pname {
            GL_TEXTURE_GEN_MODE => Some((g, 1)),
            GL_OBJECT_PLANE | GL_EYE_PLANE => Some((g, 4)),
            _ => {
                self.set_error(GL_INVALID_ENUM);
                None
            }
        }
    }

    fn tex_gen_values(g: &TexGen, pname: GLenum) -> [f32; 4] {
        match pname {
            GL_OBJECT_PLANE => g.object_plane,
            GL_EYE_PLANE => g.eye_plane,
            _ => [g.mode as GLint as f32, 0.0, 0.0, 0.0],
        }
    }

    /// glGetTexGenfv.
    pub fn get_tex_gen_fv(&mut self, coord: GLenum, pname: GLenum, params: &mut [GLfloat]) {
        if let Some((g, n)) = self.get_tex_gen(coord, pname) {
            let v = Self::tex_gen_values(&g, pname);
            for (o, x) in params.iter_mut().zip(v).take(n) {
                *o = x;
            }
        }
    }

    /// glGetTexGendv.
    pub fn get_tex_gen_dv(&mut self, coord: GLenum, pname: GLenum, params: &mut [GLdouble]) {
        if let Some((g, n)) = self.get_tex_gen(coord, pname) {
            let v = Self::tex_gen_values(&g, pname);
            for (o, x) in params.iter_mut().zip(v).take(n) {
                *o = x as f64;
            }
        }
    }

    /// glGetTexGeniv: planes truncated to int, the mode as its enum.
    pub fn get_tex_gen_iv(&mut self, coord: GLenum, pname: GLenum, params: &mut [GLint]) {
        if let Some((g, n)) = self.get_tex_gen(coord, pname) {
            if pname == GL_TEXTURE_GEN_MODE {
                if let Some(o) = params.first_mut() {
                    *o = g.mode as GLint;
                }
                return;
            }
            let v = Self::tex_gen_values(&g, pname);
            for (o, x) in params.iter_mut().zip(v).take(n) {
                *o = crate::convert::c_to_i32(x as f64);
            }
        }
    }

    /// The fixed-function texture state (enables, environment, coordinate generation) of
    /// every unit, for the vertex and fragment stages.
    pub fn texture_units(&self) -> &[FixedUnit; MAX_TEXTURE_COORD_UNITS] {
        &self.texture.fixed
    }
}
