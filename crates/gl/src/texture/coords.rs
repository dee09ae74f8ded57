//! Texture coordinates (GL 2.1 §2.7, §2.8): glMultiTexCoord in every form (the unit is
//! `target & 7` with no error, as Mesa's vbo_attrib_tmp.h), glClientActiveTexture and
//! glTexCoordPointer (varray.c, with its check order).

use glam::Vec4;

use super::MAX_TEXTURE_COORD_UNITS;
use crate::api::list::record;
use crate::arrays::{ArrayPointer, ArraySource};
use crate::context::Context;
use crate::enums::*;
use crate::types::*;

impl Context {
    /// glMultiTexCoord4f; the other glMultiTexCoord forms convert to it.
    pub fn multi_tex_coord_4f(
        &mut self,
        target: GLenum,
        s: GLfloat,
        t: GLfloat,
        r: GLfloat,
        q: GLfloat,
    ) {
        record!(self, move |c: &mut Context| c
            .multi_tex_coord_4f(target, s, t, r, q));
        self.current.tex_coord[(target & 7) as usize] = Vec4::new(s, t, r, q);
    }

    /// The current texture coordinates of `unit` (glMultiTexCoord / glTexCoord).
    pub fn current_tex_coord(&self, unit: usize) -> Vec4 {
        self.current.tex_coord[unit]
    }

    /// glClientActiveTexture: GL_INVALID_ENUM beyond GL_MAX_TEXTURE_COORDS. Client state:
    /// never compiled into display lists.
    pub fn client_active_texture(&mut self, texture: GLenum) {
        let unit = texture.wrapping_sub(GL_TEXTURE0) as usize;
        if unit == self.arrays.client_active_texture {
            return;
        }
        if unit >= MAX_TEXTURE_COORD_UNITS {
            return self.set_error(GL_INVALID_ENUM);
        }
        self.arrays.client_active_texture = unit;
    }

    /// glTexCoordPointer for the client-active unit: size 1–4; SHORT, INT, FLOAT, DOUBLE.
    /// Mesa's order: a negative stride records GL_INVALID_VALUE and goes on (the pointer is
    /// still set), then the type (GL_INVALID_ENUM), then the size (GL_INVALID_VALUE).
    /// GL_HALF_FLOAT and the 2_10_10_10 types, which Mesa also takes, are not implemented
    /// (GL_INVALID_ENUM).
    pub fn tex_coord_pointer(
        &mut self,
        size: GLint,
        ty: GLenum,
        stride: GLsizei,
        src: ArraySource,
    ) {
        if stride < 0 {
            self.set_error(GL_INVALID_VALUE);
        }
        if !matches!(ty, GL_SHORT | GL_INT | GL_FLOAT | GL_DOUBLE) {
            return self.set_error(GL_INVALID_ENUM);
        }
        if !(1..=4).contains(&size) {
            return self.set_error(GL_INVALID_VALUE);
        }
        let source = self.array_source(src);
        let a = &mut self.arrays;
        let p = &mut a.tex_coord[a.client_active_texture];
        *p = ArrayPointer {
            enabled: p.enabled,
            size,
            ty,
            stride,
            source,
        };
    }
}

fn f(v: f32) -> f32 {
    v
}
fn d(v: f64) -> f32 {
    v as f32
}
fn i(v: i32) -> f32 {
    v as f32
}
fn s(v: i16) -> f32 {
    v as f32
}

/// Generates `name(target, args)` and `namev(target, &[T; N])` converting each component and
/// filling the missing ones, calling `multi_tex_coord_4f`.
macro_rules! multi_family {
    ($( $name:ident, $namev:ident, $t:ty, $conv:expr, [$($a:ident),+], [$($fill:expr),*] );+ $(;)?) => {
        impl Context {
            $(
                #[doc = concat!("The GL entry point `", stringify!($name), "` (converts to `multi_tex_coord_4f`).")]
                #[allow(clippy::redundant_closure_call)]
                #[inline]
                pub fn $name(&mut self, target: GLenum, $($a: $t),+) {
                    self.multi_tex_coord_4f(target, $($conv($a)),+ $(, $fill)*);
                }
                #[doc = concat!("The vector form of `", stringify!($name), "`.")]
                #[inline]
                pub fn $namev(&mut self, target: GLenum, v: &[$t; multi_family!(@count $($a)+)]) {
                    let [$($a),+] = *v;
                    self.$name(target, $($a),+);
                }
            )+
        }
    };
    (@count $($a:ident)+) => { <[()]>::len(&[$(multi_family!(@unit $a)),+]) };
    (@unit $a:ident) => { () };
}

multi_family! {
    multi_tex_coord_1f, multi_tex_coord_1fv, GLfloat, f, [s0], [0.0, 0.0, 1.0];
    multi_tex_coord_2f, multi_tex_coord_2fv, GLfloat, f, [s0, t0], [0.0, 1.0];
    multi_tex_coord_3f, multi_tex_coord_3fv, GLfloat, f, [s0, t0, r0], [1.0];
    multi_tex_coord_1d, multi_tex_coord_1dv, GLdouble, d, [s0], [0.0, 0.0, 1.0];
    multi_tex_coord_2d, multi_tex_coord_2dv, GLdouble, d, [s0, t0], [0.0, 1.0];
    multi_tex_coord_3d, multi_tex_coord_3dv, GLdouble, d, [s0, t0, r0], [1.0];
    multi_tex_coord_4d, multi_tex_coord_4dv, GLdouble, d, [s0, t0, r0, q0], [];
    multi_tex_coord_1i, multi_tex_coord_1iv, GLint, i, [s0], [0.0, 0.0, 1.0];
    multi_tex_coord_2i, multi_tex_coord_2iv, GLint, i, [s0, t0], [0.0, 1.0];
    multi_tex_coord_3i, multi_tex_coord_3iv, GLint, i, [s0, t0, r0], [1.0];
    multi_tex_coord_4i, multi_tex_coord_4iv, GLint, i, [s0, t0, r0, q0], [];
    multi_tex_coord_1s, multi_tex_coord_1sv, GLshort, s, [s0], [0.0, 0.0, 1.0];
    multi_tex_coord_2s, multi_tex_coord_2sv, GLshort, s, [s0, t0], [0.0, 1.0];
    multi_tex_coord_3s, multi_tex_coord_3sv, GLshort, s, [s0, t0, r0], [1.0];
    multi_tex_coord_4s, multi_tex_coord_4sv, GLshort, s, [s0, t0, r0, q0], [];
}

impl Context {
    /// The vector form of `multi_tex_coord_4f`.
    #[inline]
    pub fn multi_tex_coord_4fv(&mut self, target: GLenum, v: &[GLfloat; 4]) {
        self.multi_tex_coord_4f(target, v[0], v[1], v[2], v[3]);
    }
}
