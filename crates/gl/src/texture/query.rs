//! glGet of the texture state (get.c / get_hash_params.py: per active unit, with Mesa's unit
//! checks) and glEnable / glDisable / glIsEnabled of the texture targets and coordinate
//! generation (enable.c).

use super::{object::lock, target_bit, target_index, TARGETS};
use super::{MAX_COMBINED_TEXTURE_IMAGE_UNITS, MAX_TEXTURE_COORD_UNITS};
use crate::api::query::Value;
use crate::context::Context;
use crate::enums::*;
use crate::types::*;

/// The compressed formats llvmpipe lists (GL_COMPRESSED_TEXTURE_FORMATS): FXT1, S3TC
/// (without RGBA DXT1), ETC2/EAC.
pub const COMPRESSED_FORMATS: [i64; 12] = [
    0x86B0, 0x86B1, 0x83F0, 0x83F2, 0x83F3, 0x9274, 0x9278, 0x9270, 0x9272, 0x9271, 0x9273, 0x9276,
];

fn mat(m: &glam::Mat4, transpose: bool) -> Value {
    let m = if transpose { m.transpose() } else { *m };
    Value::Norm(m.to_cols_array().iter().map(|&v| v as f64).collect())
}

impl Context {
    /// The value of a texture pname, Some(Err) for Mesa's unit errors, None when `pname` is
    /// not a texture pname.
    pub(crate) fn texture_value(&self, pname: GLenum) -> Option<Result<Value, GLenum>> {
        use Value::*;
        let unit = self.texture.active_unit;
        let fixed = self.texture.fixed.get(unit);
        let coord_unit = || {
            if unit < MAX_TEXTURE_COORD_UNITS {
                Ok(unit)
            } else {
                Err(GL_INVALID_OPERATION)
            }
        };
        let i = |v: i64| Some(Ok(Int(vec![v])));
        let a = self.arrays.active_tex_coord();
        Some(match pname {
            GL_TEXTURE_1D | GL_TEXTURE_2D | GL_TEXTURE_3D | GL_TEXTURE_CUBE_MAP => {
                let t = super::object_target(pname).expect("texture target");
                Ok(Bool(vec![
                    fixed.is_some_and(|f| f.enabled & target_bit(t) != 0)
                ]))
            }
            GL_TEXTURE_GEN_S | GL_TEXTURE_GEN_T | GL_TEXTURE_GEN_R | GL_TEXTURE_GEN_Q => {
                // LOC_TEXUNIT: GL_INVALID_VALUE beyond the fixed-function units.
                match fixed {
                    Some(f) => Ok(Bool(vec![
                        f.gen_enabled & (1 << (pname - GL_TEXTURE_GEN_S)) != 0,
                    ])),
                    None => Err(GL_INVALID_VALUE),
                }
            }
            GL_TEXTURE_BINDING_1D
            | GL_TEXTURE_BINDING_2D
            | GL_TEXTURE_BINDING_3D
            | GL_TEXTURE_BINDING_CUBE_MAP => {
                let t = match pname {
                    GL_TEXTURE_BINDING_1D => super::Target::D1,
                    GL_TEXTURE_BINDING_2D => super::Target::D2,
                    GL_TEXTURE_BINDING_3D => super::Target::D3,
                    _ => super::Target::Cube,
                };
                let name = lock(&self.texture.units[unit].bound[target_index(t)]).name;
                Ok(Int(vec![name as i64]))
            }
            GL_ACTIVE_TEXTURE => Ok(Int(vec![(GL_TEXTURE0 as usize + unit) as i64])),
            GL_CLIENT_ACTIVE_TEXTURE => Ok(Int(vec![
                (GL_TEXTURE0 as usize + self.arrays.client_active_texture) as i64,
            ])),
            GL_CURRENT_TEXTURE_COORDS => coord_unit().map(|u| {
                Float(
                    self.current.tex_coord[u]
                        .to_array()
                        .iter()
                        .map(|&v| v as f64)
                        .collect(),
                )
            }),
            GL_CURRENT_RASTER_TEXTURE_COORDS => coord_unit().map(|u| {
                Float(
                    self.raster_pos.tex_coord[u]
                        .to_array()
                        .iter()
                        .map(|&v| v as f64)
                        .collect(),
                )
            }),
            GL_TEXTURE_MATRIX => coord_unit().map(|u| mat(self.transform.texture[u].top(), false)),
            // Mesa reads the first texture stack whatever the active unit (its
            // CONTEXT_MATRIX_T(TextureMatrixStack) names the array's first element).
            GL_TRANSPOSE_TEXTURE_MATRIX => Ok(mat(self.transform.texture[0].top(), true)),
            GL_TEXTURE_STACK_DEPTH => {
                coord_unit().map(|u| Int(vec![self.transform.texture[u].stack.len() as i64]))
            }
            GL_MAX_TEXTURE_STACK_DEPTH => Ok(Int(vec![self.transform.texture[0].max_depth as i64])),
            GL_TEXTURE_COORD_ARRAY => Ok(Bool(vec![a.enabled])),
            GL_TEXTURE_COORD_ARRAY_SIZE => Ok(Int(vec![a.size as i64])),
            GL_TEXTURE_COORD_ARRAY_TYPE => Ok(Int(vec![a.ty as i64])),
            GL_TEXTURE_COORD_ARRAY_STRIDE => Ok(Int(vec![a.stride as i64])),
            GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING => {
                return i(self.buffer_binding_value(pname).unwrap_or(0) as i64)
            }
            GL_MAX_TEXTURE_SIZE | GL_MAX_CUBE_MAP_TEXTURE_SIZE => {
                return i(super::MAX_TEXTURE_SIZE as i64)
            }
            GL_MAX_3D_TEXTURE_SIZE => return i(super::MAX_3D_TEXTURE_SIZE as i64),
            GL_MAX_TEXTURE_UNITS | GL_MAX_TEXTURE_COORDS => {
                return i(MAX_TEXTURE_COORD_UNITS as i64)
            }
            GL_MAX_TEXTURE_IMAGE_UNITS => return i(32),
            GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS => {
                return i(MAX_COMBINED_TEXTURE_IMAGE_UNITS as i64)
            }
            GL_MAX_TEXTURE_LOD_BIAS => Ok(Float(vec![super::MAX_TEXTURE_LOD_BIAS as f64])),
            GL_NUM_COMPRESSED_TEXTURE_FORMATS => return i(COMPRESSED_FORMATS.len() as i64),
            GL_COMPRESSED_TEXTURE_FORMATS => Ok(Int(COMPRESSED_FORMATS.to_vec())),
            _ => return None,
        })
    }

    /// glEnable / glDisable of a texture capability: Some(()) when `cap` is one (done or
    /// the error recorded), None otherwise. Targets on units without fixed-function state
    /// change nothing; coordinate generation there is GL_INVALID_OPERATION.
    pub(crate) fn set_texture_cap(&mut self, cap: GLenum, on: bool) -> Option<()> {
        let unit = self.texture.active_unit;
        let bit = match cap {
            GL_TEXTURE_1D | GL_TEXTURE_2D | GL_TEXTURE_3D | GL_TEXTURE_CUBE_MAP => {
                let t = super::object_target(cap).expect("texture target");
                if let Some(f) = self.texture.fixed.get_mut(unit) {
                    if on {
                        f.enabled |= target_bit(t);
                    } else {
                        f.enabled &= !target_bit(t);
                    }
                }
                return Some(());
            }
            GL_TEXTURE_GEN_S | GL_TEXTURE_GEN_T | GL_TEXTURE_GEN_R | GL_TEXTURE_GEN_Q => {
                1u8 << (cap - GL_TEXTURE_GEN_S)
            }
            _ => return None,
        };
        match self.texture.fixed.get_mut(unit) {
            Some(f) if on => f.gen_enabled |= bit,
            Some(f) => f.gen_enabled &= !bit,
            None => self.set_error(GL_INVALID_OPERATION),
        }
        Some(())
    }

    /// glIsEnabled of a texture capability (None when `cap` is not one).
    pub(crate) fn texture_cap_enabled(&mut self, cap: GLenum) -> Option<bool> {
        let f = self.texture.fixed.get(self.texture.active_unit).copied();
        match cap {
            GL_TEXTURE_1D | GL_TEXTURE_2D | GL_TEXTURE_3D | GL_TEXTURE_CUBE_MAP => {
                let t = super::object_target(cap).expect("texture target");
                Some(f.is_some_and(|f| f.enabled & target_bit(t) != 0))
            }
            GL_TEXTURE_GEN_S | GL_TEXTURE_GEN_T | GL_TEXTURE_GEN_R | GL_TEXTURE_GEN_Q => match f {
                Some(f) => Some(f.gen_enabled & (1 << (cap - GL_TEXTURE_GEN_S)) != 0),
                None => {
                    self.set_error(GL_INVALID_OPERATION);
                    Some(false)
                }
            },
            _ => None,
        }
    }

    /// The enabled target a unit samples (§3.8.16: cube map, then 3D, 2D, 1D), ignoring
    /// completeness; None when none is enabled.
    pub fn enabled_texture_target(&self, unit: usize) -> Option<super::Target> {
        let f = self.texture.fixed.get(unit)?;
        TARGETS
            .into_iter()
            .find(|&t| f.enabled & target_bit(t) != 0)
    }
}

/// Values a glTexEnv/glTexGen/glTexParameter pname takes or returns when more than one (none
/// of them is also a glGet pname).
pub(crate) fn texture_param_pname_count(pname: GLenum) -> Option<usize> {
    match pname {
        GL_TEXTURE_ENV_COLOR | GL_TEXTURE_BORDER_COLOR | GL_OBJECT_PLANE | GL_EYE_PLANE => Some(4),
        _ => None,
    }
}

/// Values a texture pname of [`Context::texture_value`] returns when more than one.
pub(crate) fn texture_pname_count(pname: GLenum) -> Option<usize> {
    Some(match pname {
        GL_TEXTURE_MATRIX | GL_TRANSPOSE_TEXTURE_MATRIX => 16,
        GL_CURRENT_TEXTURE_COORDS | GL_CURRENT_RASTER_TEXTURE_COORDS => 4,
        GL_COMPRESSED_TEXTURE_FORMATS => COMPRESSED_FORMATS.len(),
        _ => return None,
    })
}
