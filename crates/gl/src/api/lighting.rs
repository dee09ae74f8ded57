//! glLight*, glMaterial*, glLightModel*, glColorMaterial, glShadeModel and their queries
//! (GL 2.1 §2.14, §6.1.3; mesa-behaviour.md §2 for Mesa's validation and conversions).

use glam::{Vec3, Vec4};

use crate::api::list::record;
use crate::context::{dirty, Context, PendingMaterial};
use crate::convert::{float_to_int, int_to_float};
use crate::enums::*;
use crate::state::{mat_attr, set_material, FACE_BACK, FACE_FRONT};
use crate::types::*;

/// Pnames whose values are colours, converted with (2c+1)/(2^32−1) in the integer forms.
fn is_color_pname(pname: GLenum) -> bool {
    matches!(
        pname,
        GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_EMISSION | GL_AMBIENT_AND_DIFFUSE
    )
}

fn vec4(v: &[f32]) -> Vec4 {
    let g = |i: usize| v.get(i).copied().unwrap_or(0.0);
    Vec4::new(g(0), g(1), g(2), g(3))
}

impl Context {
    fn light_index(&mut self, light: GLenum) -> Option<usize> {
        let i = light.wrapping_sub(GL_LIGHT0) as usize;
        if i < crate::state::MAX_LIGHTS {
            Some(i)
        } else {
            self.set_error(GL_INVALID_ENUM);
            None
        }
    }

    /// glLightfv (§2.14.1). Position and spot direction are transformed by the modelview
    /// current now and stored in eye coordinates (mesa-behaviour.md §2).
    pub fn light_fv(&mut self, light: GLenum, pname: GLenum, params: &[GLfloat]) {
        record!(self, {
            let params = params.to_vec();
            move |c: &mut Context| c.light_fv(light, pname, &params)
        });
        if self.inside_begin_end_else_flush() {
            return;
        }
        let Some(i) = self.light_index(light) else {
            return;
        };
        let Some(n) = light_pname_count(pname) else {
            return self.set_error(GL_INVALID_ENUM);
        };
        if params.len() < n {
            return self.set_error(GL_INVALID_VALUE);
        }
        let mv = *self.transform.modelview.top();
        let l = &mut self.lighting.lights[i];
        let p0 = params[0];
        match pname {
            GL_AMBIENT => l.ambient = vec4(params),
            GL_DIFFUSE => l.diffuse = vec4(params),
            GL_SPECULAR => l.specular = vec4(params),
            GL_POSITION => l.position = mv * vec4(params),
            // Upper 3×3 of the modelview, not its inverse; stored unnormalized.
            GL_SPOT_DIRECTION => {
                l.spot_direction = glam::Mat3::from_mat4(mv) * Vec3::new(p0, params[1], params[2])
            }
            GL_SPOT_EXPONENT => {
                if !(0.0..=128.0).contains(&p0) {
                    return self.set_error(GL_INVALID_VALUE);
                }
                l.spot_exponent = p0;
            }
            GL_SPOT_CUTOFF => {
                if !((0.0..=90.0).contains(&p0) || p0 == 180.0) {
                    return self.set_error(GL_INVALID_VALUE);
                }
                l.spot_cutoff = p0;
            }
            _ => {
                if p0 < 0.0 || p0.is_nan() {
                    return self.set_error(GL_INVALID_VALUE);
                }
                match pname {
                    GL_CONSTANT_ATTENUATION => l.constant_attenuation = p0,
                    GL_LINEAR_ATTENUATION => l.linear_attenuation = p0,
                    _ => l.quadratic_attenuation = p0,
                }
            }
        }
        self.dirty |= dirty::LIGHTING;
    }

    /// glLightf. Mesa accepts vector pnames here and sets (v, 0, 0, 0) (mesa-behaviour.md §2).
    pub fn light_f(&mut self, light: GLenum, pname: GLenum, param: GLfloat) {
        self.light_fv(light, pname, &[param, 0.0, 0.0, 0.0]);
    }

    /// glLighti.
    pub fn light_i(&mut self, light: GLenum, pname: GLenum, param: GLint) {
        self.light_iv(light, pname, &[param, 0, 0, 0]);
    }

    /// glLightiv: colours convert with (2c+1)/(2^32−1), the rest plainly.
    pub fn light_iv(&mut self, light: GLenum, pname: GLenum, params: &[GLint]) {
        let f = int_params(pname, params);
        self.light_fv(light, pname, &f);
    }

    /// glGetLightfv.
    pub fn get_light_fv(&mut self, light: GLenum, pname: GLenum, params: &mut [GLfloat]) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        let Some(i) = self.light_index(light) else {
            return;
        };
        let Some(n) = light_pname_count(pname) else {
            return self.set_error(GL_INVALID_ENUM);
        };
        if params.len() < n {
            return self.set_error(GL_INVALID_VALUE);
        }
        let l = &self.lighting.lights[i];
        let v: Vec<f32> = match pname {
            GL_AMBIENT => l.ambient.to_array().to_vec(),
            GL_DIFFUSE => l.diffuse.to_array().to_vec(),
            GL_SPECULAR => l.specular.to_array().to_vec(),
            GL_POSITION => l.position.to_array().to_vec(),
            GL_SPOT_DIRECTION => l.spot_direction.to_array().to_vec(),
            GL_SPOT_EXPONENT => vec![l.spot_exponent],
            GL_SPOT_CUTOFF => vec![l.spot_cutoff],
            GL_CONSTANT_ATTENUATION => vec![l.constant_attenuation],
            GL_LINEAR_ATTENUATION => vec![l.linear_attenuation],
            _ => vec![l.quadratic_attenuation],
        };
        params[..n].copy_from_slice(&v);
    }

    /// glGetLightiv: colours by the inverse colour mapping, the rest truncated.
    pub fn get_light_iv(&mut self, light: GLenum, pname: GLenum, params: &mut [GLint]) {
        let mut f = [0.0f32; 4];
        let before = self.error;
        self.get_light_fv(light, pname, &mut f);
        if self.error != before && before == GL_NO_ERROR {
            return;
        }
        let n = light_pname_count(pname).unwrap_or(0);
        if params.len() < n {
            return self.set_error(GL_INVALID_VALUE);
        }
        for k in 0..n {
            params[k] = if is_color_pname(pname) {
                float_to_int(f[k])
            } else {
                f[k] as i32
            };
        }
    }

    fn face_bits(&mut self, face: GLenum) -> Option<u8> {
        match face {
            GL_FRONT => Some(FACE_FRONT),
            GL_BACK => Some(FACE_BACK),
            GL_FRONT_AND_BACK => Some(FACE_FRONT | FACE_BACK),
            _ => {
                self.set_error(GL_INVALID_ENUM);
                None
            }
        }
    }

    /// glMaterialfv (§2.14.2). Legal inside Begin/End (per-vertex material). Outside, the value
    /// waits for the next flush as in Mesa's vbo module (mesa-behaviour.md §1.4.6); attributes
    /// tracked by an enabled colour material are not changed.
    pub fn material_fv(&mut self, face: GLenum, pname: GLenum, params: &[GLfloat]) {
        record!(self, {
            let params = params.to_vec();
            move |c: &mut Context| c.material_fv(face, pname, &params)
        });
        let Some(faces) = self.face_bits(face) else {
            return;
        };
        let attrs = match pname {
            GL_AMBIENT => mat_attr::AMBIENT,
            GL_DIFFUSE => mat_attr::DIFFUSE,
            GL_SPECULAR => mat_attr::SPECULAR,
            GL_EMISSION => mat_attr::EMISSION,
            GL_SHININESS => mat_attr::SHININESS,
            GL_AMBIENT_AND_DIFFUSE => mat_attr::AMBIENT | mat_attr::DIFFUSE,
            // Colour indexes: accepted silently in RGBA mode (mesa-behaviour.md §2).
            GL_COLOR_INDEXES => 0,
            _ => return self.set_error(GL_INVALID_ENUM),
        };
        let n = material_pname_count(pname).unwrap_or(4);
        if params.len() < n {
            return self.set_error(GL_INVALID_VALUE);
        }
        if pname == GL_SHININESS && !(0.0..=128.0).contains(&params[0]) {
            return self.set_error(GL_INVALID_VALUE);
        }
        let value = if n == 1 {
            Vec4::splat(params[0])
        } else {
            vec4(params)
        };
        let tracked = self.lighting.tracked_material();
        for face in [FACE_FRONT, FACE_BACK] {
            if faces & face == 0 {
                continue;
            }
            let attrs = match tracked {
                Some((cm_faces, cm_attrs)) if cm_faces & face != 0 => attrs & !cm_attrs,
                _ => attrs,
            };
            if attrs == 0 {
                continue;
            }
            if self.primitive.is_some() {
                self.settle_vertices();
                set_material(&mut self.lighting.material, face, attrs, value);
                self.dirty |= dirty::LIGHTING;
            } else {
                self.pending_materials.push(PendingMaterial {
                    faces: face,
                    attrs,
                    value,
                });
            }
        }
    }

    /// glMaterialf; vector pnames set (v, 0, 0, 0) silently, as Mesa.
    pub fn material_f(&mut self, face: GLenum, pname: GLenum, param: GLfloat) {
        self.material_fv(face, pname, &[param, 0.0, 0.0, 0.0]);
    }

    /// glMateriali.
    pub fn material_i(&mut self, face: GLenum, pname: GLenum, param: GLint) {
        self.material_iv(face, pname, &[param, 0, 0, 0]);
    }

    /// glMaterialiv.
    pub fn material_iv(&mut self, face: GLenum, pname: GLenum, params: &[GLint]) {
        let f = int_params(pname, params);
        self.material_fv(face, pname, &f);
    }

    /// glGetMaterialfv: GL_FRONT or GL_BACK only.
    pub fn get_material_fv(&mut self, face: GLenum, pname: GLenum, params: &mut [GLfloat]) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        let f = match face {
            GL_FRONT => 0,
            GL_BACK => 1,
            _ => return self.set_error(GL_INVALID_ENUM),
        };
        let Some(n) = material_pname_count(pname).filter(|_| pname != GL_AMBIENT_AND_DIFFUSE)
        else {
            return self.set_error(GL_INVALID_ENUM);
        };
        if params.len() < n {
            return self.set_error(GL_INVALID_VALUE);
        }
        self.flush_current();
        let m = &self.lighting.material[f];
        let v: Vec<f32> = match pname {
            GL_AMBIENT => m.ambient.to_array().to_vec(),
            GL_DIFFUSE => m.diffuse.to_array().to_vec(),
            GL_SPECULAR => m.specular.to_array().to_vec(),
            GL_EMISSION => m.emission.to_array().to_vec(),
            GL_SHININESS => vec![m.shininess],
            _ => vec![0.0, 1.0, 1.0],
        };
        params[..n].copy_from_slice(&v);
    }

    /// glGetMaterialiv: colours by the inverse colour mapping, shininess rounded (lroundf).
    pub fn get_material_iv(&mut self, face: GLenum, pname: GLenum, params: &mut [GLint]) {
        let mut f = [0.0f32; 4];
        let before = self.error;
        self.get_material_fv(face, pname, &mut f);
        if self.error != before && before == GL_NO_ERROR {
            return;
        }
        let n = material_pname_count(pname).unwrap_or(0);
        if params.len() < n {
            return self.set_error(GL_INVALID_VALUE);
        }
        for k in 0..n {
            params[k] = match pname {
                GL_SHININESS => f[k].round() as i32,
                GL_COLOR_INDEXES => f[k] as i32,
                _ => float_to_int(f[k]),
            };
        }
    }

    /// glLightModelfv (§2.14.1, table 2.10).
    pub fn light_model_fv(&mut self, pname: GLenum, params: &[GLfloat]) {
        record!(self, {
            let params = params.to_vec();
            move |c: &mut Context| c.light_model_fv(pname, &params)
        });
        if self.inside_begin_end_else_flush() {
            return;
        }
        let Some(n) = light_model_pname_count(pname) else {
            return self.set_error(GL_INVALID_ENUM);
        };
        if params.len() < n {
            return self.set_error(GL_INVALID_VALUE);
        }
        let lm = &mut self.lighting;
        match pname {
            GL_LIGHT_MODEL_AMBIENT => lm.model_ambient = vec4(params),
            GL_LIGHT_MODEL_LOCAL_VIEWER => lm.local_viewer = params[0] != 0.0,
            GL_LIGHT_MODEL_TWO_SIDE => lm.two_side = params[0] != 0.0,
            _ => match params[0] as GLenum {
                GL_SINGLE_COLOR if params[0] == GL_SINGLE_COLOR as f32 => {
                    lm.separate_specular = false
                }
                GL_SEPARATE_SPECULAR_COLOR if params[0] == GL_SEPARATE_SPECULAR_COLOR as f32 => {
                    lm.separate_specular = true
                }
                _ => return self.set_error(GL_INVALID_ENUM),
            },
        }
        self.dirty |= dirty::LIGHTING;
    }

    /// glLightModelf.
    pub fn light_model_f(&mut self, pname: GLenum, param: GLfloat) {
        self.light_model_fv(pname, &[param, 0.0, 0.0, 0.0]);
    }

    /// glLightModeli.
    pub fn light_model_i(&mut self, pname: GLenum, param: GLint) {
        self.light_model_iv(pname, &[param, 0, 0, 0]);
    }

    /// glLightModeliv: the ambient colour converts with (2c+1)/(2^32−1).
    pub fn light_model_iv(&mut self, pname: GLenum, params: &[GLint]) {
        let f: Vec<f32> = if pname == GL_LIGHT_MODEL_AMBIENT {
            params.iter().map(|&c| int_to_float(c)).collect()
        } else {
            params.iter().map(|&c| c as f32).collect()
        };
        self.light_model_fv(pname, &f);
    }

    /// glColorMaterial (§2.14.3). While enabled, the new mode takes the current colour now.
    pub fn color_material(&mut self, face: GLenum, mode: GLenum) {
        record!(self, move |c: &mut Context| c.color_material(face, mode));
        if self.inside_begin_end_else_flush() {
            return;
        }
        if !matches!(face, GL_FRONT | GL_BACK | GL_FRONT_AND_BACK)
            || !matches!(
                mode,
                GL_EMISSION | GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_AMBIENT_AND_DIFFUSE
            )
        {
            return self.set_error(GL_INVALID_ENUM);
        }
        self.lighting.color_material_face = face;
        self.lighting.color_material_mode = mode;
        if self.lighting.color_material {
            self.flush_current();
            self.apply_color_material();
        }
    }

    /// Copies the current colour into the tracked material attributes.
    pub(crate) fn apply_color_material(&mut self) {
        let (faces, attrs) = self.lighting.color_material_bits();
        set_material(
            &mut self.lighting.material,
            faces,
            attrs,
            self.current.color,
        );
        self.dirty |= dirty::LIGHTING;
    }

    /// glShadeModel: GL_FLAT, GL_SMOOTH, or GL_PHONG_WIN (per-pixel lighting).
    pub fn shade_model(&mut self, mode: GLenum) {
        record!(self, move |c: &mut Context| c.shade_model(mode));
        if self.inside_begin_end_else_flush() {
            return;
        }
        if !matches!(mode, GL_FLAT | GL_SMOOTH | GL_PHONG_WIN) {
            return self.set_error(GL_INVALID_ENUM);
        }
        self.lighting.shade_model = mode;
    }
}

/// Integer parameters → float: colours by (2c+1)/(2^32−1), the rest plainly.
fn int_params(pname: GLenum, params: &[GLint]) -> Vec<f32> {
    if is_color_pname(pname) {
        params.iter().map(|&c| int_to_float(c)).collect()
    } else {
        params.iter().map(|&c| c as f32).collect()
    }
}

/// Values taken by a glLight pname.
pub fn light_pname_count(pname: GLenum) -> Option<usize> {
    match pname {
        GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_POSITION => Some(4),
        GL_SPOT_DIRECTION => Some(3),
        GL_SPOT_EXPONENT
        | GL_SPOT_CUTOFF
        | GL_CONSTANT_ATTENUATION
        | GL_LINEAR_ATTENUATION
        | GL_QUADRATIC_ATTENUATION => Some(1),
        _ => None,
    }
}

/// Values taken by a glMaterial pname.
pub fn material_pname_count(pname: GLenum) -> Option<usize> {
    match pname {
        GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_EMISSION | GL_AMBIENT_AND_DIFFUSE => Some(4),
        GL_SHININESS => Some(1),
        GL_COLOR_INDEXES => Some(3),
        _ => None,
    }
}

/// Values taken by a glLightModel pname.
pub fn light_model_pname_count(pname: GLenum) -> Option<usize> {
    match pname {
        GL_LIGHT_MODEL_AMBIENT => Some(4),
        GL_LIGHT_MODEL_LOCAL_VIEWER | GL_LIGHT_MODEL_TWO_SIDE | GL_LIGHT_MODEL_COLOR_CONTROL => {
            Some(1)
        }
        _ => None,
    }
}
