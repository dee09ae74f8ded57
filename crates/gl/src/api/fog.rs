//! Fog (GL 2.1 §3.10, GL 1.4's fog coordinate, NV_fog_distance): glFog* and the state the
//! vertex stage (the fog coordinate, `crate::tnl`) and the fragment program
//! (`raster::fragment::fog`) read. Errors and conversions as Mesa's main/fog.c.

use glam::Vec4;

use crate::api::list::record;
use crate::context::Context;
use crate::convert::int_to_float;
use crate::enums::*;
use crate::types::*;

/// GL_FOG_DISTANCE_MODE_NV's default: |eye z|.
pub const GL_EYE_PLANE_ABSOLUTE_NV: GLenum = 0x855C;
/// GL_FOG_DISTANCE_MODE_NV.
pub const GL_FOG_DISTANCE_MODE_NV: GLenum = 0x855A;
/// The eye distance √(x² + y² + z²).
pub const GL_EYE_RADIAL_NV: GLenum = 0x855B;

/// The GL_FOG_BIT state (table 6.12).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct FogState {
    /// GL_FOG.
    pub enabled: bool,
    pub mode: GLenum,
    pub density: f32,
    pub start: f32,
    pub end: f32,
    pub index: f32,
    /// GL_FOG_COLOR clamped to [0, 1] (what fog blends with, and what glGet returns while
    /// fragment colours are clamped).
    pub color: Vec4,
    pub color_unclamped: Vec4,
    /// GL_FOG_COORD_SRC: GL_FRAGMENT_DEPTH or GL_FOG_COORD.
    pub coord_src: GLenum,
    /// GL_FOG_DISTANCE_MODE_NV.
    pub distance_mode: GLenum,
}

impl Default for FogState {
    fn default() -> Self {
        FogState {
            enabled: false,
            mode: GL_EXP,
            density: 1.0,
            start: 0.0,
            end: 1.0,
            index: 0.0,
            color: Vec4::ZERO,
            color_unclamped: Vec4::ZERO,
            coord_src: GL_FRAGMENT_DEPTH,
            distance_mode: GL_EYE_PLANE_ABSOLUTE_NV,
        }
    }
}

/// Values glFogfv/glFogiv read for `pname` (4 for GL_FOG_COLOR, 1 for the others; unknown
/// pnames read 1 and are refused).
pub fn fog_pname_count(pname: GLenum) -> Option<usize> {
    match pname {
        GL_FOG_COLOR => Some(4),
        GL_FOG_MODE
        | GL_FOG_DENSITY
        | GL_FOG_START
        | GL_FOG_END
        | GL_FOG_INDEX
        | GL_FOG_COORD_SRC
        | GL_FOG_DISTANCE_MODE_NV => Some(1),
        _ => None,
    }
}

impl Context {
    /// Whether GL_FOG is enabled.
    pub(crate) fn fog_enabled(&self) -> bool {
        self.fog.enabled
    }

    /// glFogfv (`params` holds at least the values of [`fog_pname_count`]; missing ones read
    /// 0).
    pub fn fog_fv(&mut self, pname: GLenum, params: &[GLfloat]) {
        record!(self, {
            let params = params.to_vec();
            move |c: &mut Context| c.fog_fv(pname, &params)
        });
        if self.inside_begin_end_else_flush() {
            return;
        }
        let p = |i: usize| params.get(i).copied().unwrap_or(0.0);
        let f = &mut self.fog;
        match pname {
            GL_FOG_MODE => {
                let m = p(0) as GLint as GLenum;
                if !matches!(m, GL_LINEAR | GL_EXP | GL_EXP2) {
                    return self.set_error(GL_INVALID_ENUM);
                }
                f.mode = m;
            }
            GL_FOG_DENSITY => {
                if p(0) < 0.0 {
                    return self.set_error(GL_INVALID_VALUE);
                }
                f.density = p(0);
            }
            GL_FOG_START => f.start = p(0),
            GL_FOG_END => f.end = p(0),
            GL_FOG_INDEX => f.index = p(0),
            GL_FOG_COLOR => {
                let c = Vec4::new(p(0), p(1), p(2), p(3));
                f.color_unclamped = c;
                f.color = c.clamp(Vec4::ZERO, Vec4::ONE);
            }
            GL_FOG_COORD_SRC => {
                let s = p(0) as GLint as GLenum;
                if !matches!(s, GL_FOG_COORD | GL_FRAGMENT_DEPTH) {
                    return self.set_error(GL_INVALID_ENUM);
                }
                f.coord_src = s;
            }
            GL_FOG_DISTANCE_MODE_NV => {
                let m = p(0) as GLint as GLenum;
                if !matches!(
                    m,
                    GL_EYE_RADIAL_NV | GL_EYE_PLANE | GL_EYE_PLANE_ABSOLUTE_NV
                ) {
                    return self.set_error(GL_INVALID_ENUM);
                }
                f.distance_mode = m;
            }
            _ => self.set_error(GL_INVALID_ENUM),
        }
    }

    /// glFogf (the scalar form accepts any pname glFogfv does, reading (param, 0, 0, 0)).
    pub fn fog_f(&mut self, pname: GLenum, param: GLfloat) {
        self.fog_fv(pname, &[param, 0.0, 0.0, 0.0]);
    }

    /// glFogi.
    pub fn fog_i(&mut self, pname: GLenum, param: GLint) {
        self.fog_fv(pname, &[param as f32, 0.0, 0.0, 0.0]);
    }

    /// glFogiv: the colour converts as a signed normalized integer, the rest plainly.
    pub fn fog_iv(&mut self, pname: GLenum, params: &[GLint]) {
        let p = |i: usize| params.get(i).copied().unwrap_or(0);
        let f = match pname {
            GL_FOG_COLOR => [0, 1, 2, 3].map(|i| int_to_float(p(i))),
            _ if fog_pname_count(pname).is_some() => [p(0) as f32, 0.0, 0.0, 0.0],
            _ => [0.0; 4],
        };
        self.fog_fv(pname, &f);
    }

    /// The glGet value of a fog pname (None: not one): GL_FOG_COLOR clamped while fragment
    /// colours are clamped (Mesa's get.c).
    pub(crate) fn fog_value(&self, pname: GLenum) -> Option<Vec<f64>> {
        let f = &self.fog;
        let color = if self.fragment_clamped() {
            f.color
        } else {
            f.color_unclamped
        };
        Some(match pname {
            GL_FOG_MODE => vec![f.mode as f64],
            GL_FOG_DENSITY => vec![f.density as f64],
            GL_FOG_START => vec![f.start as f64],
            GL_FOG_END => vec![f.end as f64],
            GL_FOG_INDEX => vec![f.index as f64],
            GL_FOG_COLOR => color.to_array().map(|c| c as f64).to_vec(),
            GL_FOG_COORD_SRC => vec![f.coord_src as f64],
            GL_FOG_DISTANCE_MODE_NV => vec![f.distance_mode as f64],
            _ => return None,
        })
    }
}
