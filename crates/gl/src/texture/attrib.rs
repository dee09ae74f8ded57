//! The texture state of glPushAttrib / glPopAttrib (Mesa main/attrib.c): GL_TEXTURE_BIT
//! saves the active unit, the fixed-function units (enables included), the LOD biases and
//! the bindings and parameters of the units used so far and of the default objects;
//! GL_ENABLE_BIT the per-unit enables. The vertex-array group carries the coordinate arrays
//! (`crate::arrays::ClientArrays`).

use super::object::{lock, TexParams};
use super::unit::FixedUnit;
use super::{target_enum, MAX_TEXTURE_COORD_UNITS, TARGETS};
use crate::context::Context;
use crate::enums::*;
use crate::types::*;

/// What GL_TEXTURE_BIT saves.
#[derive(Clone, Debug)]
pub(crate) struct TextureAttrib {
    active_unit: usize,
    fixed: [FixedUnit; MAX_TEXTURE_COORD_UNITS],
    lod_bias: Vec<f32>,
    /// Per unit used, per target: the bound name and, for named objects, its parameters.
    bound: Vec<[(GLuint, TexParams); 4]>,
    defaults: [TexParams; 4],
}

/// What GL_ENABLE_BIT saves of the texture units.
#[derive(Clone, Copy, Debug)]
pub(crate) struct TextureEnables {
    enabled: [u8; MAX_TEXTURE_COORD_UNITS],
    gen: [u8; MAX_TEXTURE_COORD_UNITS],
}

impl Context {
    pub(crate) fn save_texture_attrib(&self) -> TextureAttrib {
        let t = &self.texture;
        let used = t.num_used;
        let defaults = self.shared_textures().defaults.clone();
        TextureAttrib {
            active_unit: t.active_unit,
            fixed: t.fixed,
            lod_bias: t.units[..used].iter().map(|u| u.lod_bias).collect(),
            bound: t.units[..used]
                .iter()
                .map(|u| {
                    std::array::from_fn(|i| {
                        let o = lock(&u.bound[i]);
                        (o.name, o.params)
                    })
                })
                .collect(),
            defaults: std::array::from_fn(|i| lock(&defaults[i]).params),
        }
    }

    pub(crate) fn save_texture_enables(&self) -> TextureEnables {
        let f = &self.texture.fixed;
        TextureEnables {
            enabled: std::array::from_fn(|i| f[i].enabled),
            gen: std::array::from_fn(|i| f[i].gen_enabled),
        }
    }

    pub(crate) fn restore_texture_enables(&mut self, e: &TextureEnables) {
        for (i, f) in self.texture.fixed.iter_mut().enumerate() {
            f.enabled = e.enabled[i];
            f.gen_enabled = e.gen[i];
        }
    }

    /// pop_texture_group: bindings restored by name (glBindTexture, so a deleted object's
    /// name gets a new object), parameters copied back, units bound since the push reset
    /// to the default objects, then glActiveTexture of the saved unit.
    pub(crate) fn restore_texture_attrib(&mut self, s: &TextureAttrib) {
        let saved_unit = s.active_unit;
        self.texture.fixed = s.fixed;
        for (u, &b) in s.lod_bias.iter().enumerate() {
            self.texture.units[u].lod_bias = b;
        }
        let defaults = self.shared_textures().defaults.clone();
        for (u, targets) in s.bound.iter().enumerate() {
            self.texture.active_unit = u;
            for (i, (name, params)) in targets.iter().enumerate() {
                let cur = lock(&self.texture.units[u].bound[i]).name;
                if cur != *name {
                    self.bind_texture_now(target_enum(TARGETS[i]), *name);
                }
                let obj = self.texture.units[u].bound[i].clone();
                let mut o = lock(&obj);
                if o.name == 0 {
                    continue;
                }
                o.params = if *name == 0 { s.defaults[i] } else { *params };
                o.touch();
            }
        }
        for u in s.bound.len()..self.texture.num_used {
            self.texture.active_unit = u;
            for (i, t) in TARGETS.iter().enumerate() {
                if lock(&self.texture.units[u].bound[i]).name != 0 {
                    self.bind_texture_now(target_enum(*t), 0);
                }
            }
        }
        for (i, d) in defaults.iter().enumerate() {
            let mut o = lock(d);
            o.params = s.defaults[i];
            o.touch();
        }
        // _mesa_ActiveTexture: returns early (keeping the texture matrix stack pointer) when
        // the unit is already current.
        if self.texture.active_unit != saved_unit {
            self.texture.active_unit = saved_unit;
            if self.transform.matrix_mode == GL_TEXTURE {
                self.transform.texture_unit = saved_unit;
            }
        }
    }

    /// glBindTexture outside display-list recording (attribute restores).
    fn bind_texture_now(&mut self, target: GLenum, name: GLuint) {
        let recording = self.lists.recording();
        if recording {
            self.lists.suspend_recording();
        }
        self.bind_texture(target, name);
        if recording {
            self.lists.resume_recording();
        }
    }

    /// glPopAttrib(GL_TRANSFORM_BIT)'s matrix mode: glMatrixMode only when it differs.
    pub(crate) fn restore_matrix_mode(&mut self, mode: GLenum) {
        if self.transform.matrix_mode != mode {
            if mode == GL_TEXTURE {
                self.transform.texture_unit = self.texture.active_unit;
            }
            self.transform.matrix_mode = mode;
        }
    }
}
