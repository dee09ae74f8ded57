//! User clip planes (GL 2.1 §2.12): glClipPlane / glGetClipPlane and the clip-space planes
//! the rasterizer clips against, kept as Mesa keeps them (clip.c, matrix.c, enable.c): the
//! eye plane is the equation, in float, times the modelview's inverse at the call; the
//! clip-space plane (Mesa's _ClipUserPlane) is the eye plane times the projection's inverse,
//! recomputed when a plane is enabled, when glClipPlane changes an enabled plane, and at
//! the next draw or glRasterPos after a projection change — and not when glPopAttrib
//! restores an eye plane (docs/mesa-findings.md "User clip planes").

use crate::api::list::record;
use crate::context::Context;
use crate::enums::*;
use crate::matrix::transform_row_vector as transform_vector;
use crate::types::*;

/// GL_MAX_CLIP_PLANES, as llvmpipe.
pub const MAX_CLIP_PLANES: usize = raster::MAX_USER_CLIP_PLANES;

/// The plane index of `plane` (GL_CLIP_PLANE0 + i), None outside 0..MAX_CLIP_PLANES.
pub(crate) fn plane_index(plane: GLenum) -> Option<usize> {
    let p = plane.wrapping_sub(GL_CLIP_PLANE0) as usize;
    (p < MAX_CLIP_PLANES).then_some(p)
}

impl Context {
    /// glClipPlane.
    pub fn clip_plane(&mut self, plane: GLenum, equation: &[GLdouble; 4]) {
        record!(self, {
            let e = *equation;
            move |c: &mut Context| c.clip_plane(plane, &e)
        });
        if self.inside_begin_end_else_flush() {
            return;
        }
        let Some(p) = plane_index(plane) else {
            return self.set_error(GL_INVALID_ENUM);
        };
        let eq = equation.map(|v| v as f32);
        // Mesa's modelview inverse, by the matrix's type and flags (crate::matrix).
        let inv = *self.transform.modelview.top_matrix_mut().analysed_inverse();
        let eye = transform_vector(eq, &inv);
        if self.raster.clip_eye[p] == eye {
            return;
        }
        self.raster.clip_eye[p] = eye;
        if self.raster.clip_enabled & (1 << p) != 0 {
            self.update_clip_plane(p);
        }
    }

    /// glGetClipPlane: the eye-space plane, as stored.
    pub fn get_clip_plane(&mut self, plane: GLenum, equation: &mut [GLdouble]) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        let Some(p) = plane_index(plane) else {
            return self.set_error(GL_INVALID_ENUM);
        };
        for (o, &v) in equation.iter_mut().zip(&self.raster.clip_eye[p]) {
            *o = v as f64;
        }
    }

    /// Enables or disables user plane `p`; enabling computes its clip-space plane.
    pub(crate) fn set_clip_plane_enabled(&mut self, p: usize, on: bool) {
        let bit = 1u8 << p;
        if (self.raster.clip_enabled & bit != 0) == on {
            return;
        }
        if on {
            self.raster.clip_enabled |= bit;
            self.update_clip_plane(p);
        } else {
            self.raster.clip_enabled &= !bit;
        }
    }

    /// Mesa's `_mesa_update_clip_plane`: clip-space plane p from its eye plane and the
    /// current projection.
    fn update_clip_plane(&mut self, p: usize) {
        let inv = *self
            .transform
            .projection
            .top_matrix_mut()
            .analysed_inverse();
        self.raster.clip_space[p] = transform_vector(self.raster.clip_eye[p], &inv);
    }

    /// The projection matrix changed: the enabled planes' clip-space forms are recomputed at
    /// the next state validation (Mesa's `update_projection` on _NEW_PROJECTION).
    pub(crate) fn projection_changed(&mut self) {
        self.raster.clip_projection_stale = true;
    }

    /// Brings the clip-space planes up to date before a draw or glRasterPos.
    pub(crate) fn validate_clip_planes(&mut self) {
        if !self.raster.clip_projection_stale {
            return;
        }
        self.raster.clip_projection_stale = false;
        let mut mask = self.raster.clip_enabled;
        while mask != 0 {
            let p = mask.trailing_zeros() as usize;
            mask &= mask - 1;
            self.update_clip_plane(p);
        }
    }

    /// The enabled planes in clip space, as the rasterizer clips against them (as
    /// [`Context::validate_clip_planes`] would leave them).
    pub(crate) fn user_clip_planes(&self) -> raster::UserClipPlanes {
        let r = &self.raster;
        let mut planes = r.clip_space;
        if r.clip_projection_stale && r.clip_enabled != 0 {
            // The analysis validation would make (on a copy: this is a query).
            let mut proj = *self.transform.projection.top_matrix();
            let inv = *proj.analysed_inverse();
            for (p, q) in planes.iter_mut().enumerate() {
                if r.clip_enabled & (1 << p) != 0 {
                    *q = transform_vector(r.clip_eye[p], &inv);
                }
            }
        }
        raster::UserClipPlanes {
            planes,
            enabled: r.clip_enabled,
        }
    }

    /// Whether clip-space position `clip` is inside every enabled plane (rastpos.c
    /// `userclip_point`: `x·a + y·b + z·c + w·d < 0` clips, unfused).
    pub(crate) fn inside_user_planes(&self, clip: [f32; 4]) -> bool {
        let r = &self.raster;
        (0..MAX_CLIP_PLANES)
            .filter(|&p| r.clip_enabled & (1 << p) != 0)
            .all(|p| {
                let q = r.clip_space[p];
                let dot = clip[0] * q[0] + clip[1] * q[1] + clip[2] * q[2] + clip[3] * q[3];
                // NaN does not clip.
                dot >= 0.0 || dot.is_nan()
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn planes_go_through_the_inverse_modelview_at_the_call() {
        // clip_validate: MV = T(1,2,3)·S(2), (1,2,3,4) → (0.5, 1, 1.5, −3), kept after the
        // modelview changes.
        let mut c = Context::new(8, 8);
        c.translate_f(1.0, 2.0, 3.0);
        c.scale_f(2.0, 2.0, 2.0);
        c.clip_plane(GL_CLIP_PLANE1, &[1.0, 2.0, 3.0, 4.0]);
        c.load_identity();
        let mut e = [0.0; 4];
        c.get_clip_plane(GL_CLIP_PLANE1, &mut e);
        assert_eq!(e, [0.5, 1.0, 1.5, -3.0]);
        c.clip_plane(GL_CLIP_PLANE0 + 8, &[1.0; 4]);
        assert_eq!(c.get_error(), GL_INVALID_ENUM);
    }
}
