//! Matrix stacks and the matrix commands (GL 2.1 §2.11.2), as Mesa's main/matrix.c drives
//! math/m_matrix.c (`crate::matrix`): the same products, the same flags, and the same
//! no-op shortcuts (a glLoadMatrix of the current matrix, a glMultMatrix of the identity and a
//! glRotate by 0° change nothing, not even the flags).

use crate::api::list::record;
use crate::context::{dirty, Context};
use crate::enums::*;
use crate::matrix::{GlMatrix, IDENTITY};
use crate::state::{MatrixStack, TEXTURE_MATRIX_STACKS};
use crate::types::*;

impl Context {
    /// The current stack (Mesa's CurrentStack). A texture unit without a stack (Mesa indexes
    /// past its array there) has none.
    fn stack_mut(&mut self) -> Option<&mut MatrixStack> {
        let t = &mut self.transform;
        Some(match t.matrix_mode {
            GL_PROJECTION => &mut t.projection,
            GL_TEXTURE => t.texture.get_mut(t.texture_unit)?,
            GL_COLOR => &mut t.color,
            _ => &mut t.modelview,
        })
    }

    fn matrix_changed(&mut self) {
        if matches!(self.transform.matrix_mode, GL_MODELVIEW | GL_PROJECTION) {
            self.dirty |= dirty::MATRIX;
        }
        if self.transform.matrix_mode == GL_PROJECTION {
            self.projection_changed();
        }
    }

    /// Applies `op` to the top of the current stack, outside Begin/End.
    fn with_top(&mut self, op: impl FnOnce(&mut GlMatrix)) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        if let Some(s) = self.stack_mut() {
            op(s.top_matrix_mut());
        }
        self.matrix_changed();
    }

    /// glMatrixMode: GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE (the active unit's stack).
    /// GL_TEXTUREi names a stack Mesa accepts and ignores.
    pub fn matrix_mode(&mut self, mode: GLenum) {
        record!(self, move |c: &mut Context| c.matrix_mode(mode));
        if self.inside_begin_end_else_flush() {
            return;
        }
        if self.transform.matrix_mode == mode && mode != GL_TEXTURE {
            return;
        }
        let coords = crate::texture::MAX_TEXTURE_COORD_UNITS as GLenum;
        if (GL_TEXTURE0..GL_TEXTURE0 + coords).contains(&mode) {
            return;
        }
        if !matches!(mode, GL_MODELVIEW | GL_PROJECTION | GL_TEXTURE) {
            return self.set_error(GL_INVALID_ENUM);
        }
        if mode == GL_TEXTURE {
            self.transform.texture_unit = self.texture.active_unit;
        }
        self.transform.matrix_mode = mode;
    }

    /// glLoadIdentity: the geometry flags survive (`_math_matrix_set_identity`).
    pub fn load_identity(&mut self) {
        record!(self, move |c: &mut Context| c.load_identity());
        self.with_top(|m| m.set_identity());
    }

    /// glLoadMatrixf (column-major); nothing when it equals the current matrix.
    pub fn load_matrix_f(&mut self, m: &[GLfloat; 16]) {
        record!(self, {
            let m = *m;
            move |c: &mut Context| c.load_matrix_f(&m)
        });
        let m = *m;
        if self.primitive.is_some() {
            return self.set_error(GL_INVALID_OPERATION);
        }
        let same = self
            .stack_mut()
            .is_none_or(|s| same_bits(&s.top_matrix().array(), &m));
        if !same {
            // Mesa flushes only when the matrix changes.
            self.with_top(|t| t.load(&m));
        }
    }

    /// glLoadMatrixd.
    pub fn load_matrix_d(&mut self, m: &[GLdouble; 16]) {
        self.load_matrix_f(&m.map(|v| v as f32));
    }

    /// glMultMatrixf; nothing for the identity.
    pub fn mult_matrix_f(&mut self, m: &[GLfloat; 16]) {
        record!(self, {
            let m = *m;
            move |c: &mut Context| c.mult_matrix_f(&m)
        });
        let m = *m;
        if self.primitive.is_some() {
            return self.set_error(GL_INVALID_OPERATION);
        }
        if same_bits(&m, &IDENTITY) {
            // Mesa returns before its flush.
            return;
        }
        self.with_top(|t| t.mul_floats(&m));
    }

    /// glMultMatrixd.
    pub fn mult_matrix_d(&mut self, m: &[GLdouble; 16]) {
        self.mult_matrix_f(&m.map(|v| v as f32));
    }

    /// glLoadTransposeMatrixf (GL 1.3).
    pub fn load_transpose_matrix_f(&mut self, m: &[GLfloat; 16]) {
        self.load_matrix_f(&transpose(m));
    }

    /// glLoadTransposeMatrixd.
    pub fn load_transpose_matrix_d(&mut self, m: &[GLdouble; 16]) {
        self.load_transpose_matrix_f(&m.map(|v| v as f32));
    }

    /// glMultTransposeMatrixf.
    pub fn mult_transpose_matrix_f(&mut self, m: &[GLfloat; 16]) {
        self.mult_matrix_f(&transpose(m));
    }

    /// glMultTransposeMatrixd.
    pub fn mult_transpose_matrix_d(&mut self, m: &[GLdouble; 16]) {
        self.mult_transpose_matrix_f(&m.map(|v| v as f32));
    }

    /// glPushMatrix: GL_STACK_OVERFLOW at the stack's maximum depth; the pushed copy is
    /// analysed first (`_math_matrix_push_copy`).
    pub fn push_matrix(&mut self) {
        record!(self, move |c: &mut Context| c.push_matrix());
        if self.inside_begin_end_else_flush() {
            return;
        }
        let Some(s) = self.stack_mut() else {
            return;
        };
        if s.stack.len() >= s.max_depth {
            return self.set_error(GL_STACK_OVERFLOW);
        }
        let top = s.top_matrix_mut();
        if top.is_dirty() {
            top.analyse();
        }
        let copy = *top;
        s.stack.push(copy);
    }

    /// glPopMatrix: GL_STACK_UNDERFLOW at depth 1.
    pub fn pop_matrix(&mut self) {
        record!(self, move |c: &mut Context| c.pop_matrix());
        if self.inside_begin_end_else_flush() {
            return;
        }
        let Some(s) = self.stack_mut() else {
            return;
        };
        if s.stack.len() <= 1 {
            return self.set_error(GL_STACK_UNDERFLOW);
        }
        s.stack.pop();
        self.matrix_changed();
    }

    /// glTranslatef.
    pub fn translate_f(&mut self, x: GLfloat, y: GLfloat, z: GLfloat) {
        record!(self, move |c: &mut Context| c.translate_f(x, y, z));
        self.with_top(|m| m.translate(x, y, z));
    }

    /// glTranslated.
    pub fn translate_d(&mut self, x: GLdouble, y: GLdouble, z: GLdouble) {
        self.translate_f(x as f32, y as f32, z as f32);
    }

    /// glScalef.
    pub fn scale_f(&mut self, x: GLfloat, y: GLfloat, z: GLfloat) {
        record!(self, move |c: &mut Context| c.scale_f(x, y, z));
        self.with_top(|m| m.scale(x, y, z));
    }

    /// glScaled.
    pub fn scale_d(&mut self, x: GLdouble, y: GLdouble, z: GLdouble) {
        self.scale_f(x as f32, y as f32, z as f32);
    }

    /// glRotatef: `angle` degrees about (x, y, z); 0° and a near-zero axis change nothing.
    pub fn rotate_f(&mut self, angle: GLfloat, x: GLfloat, y: GLfloat, z: GLfloat) {
        record!(self, move |c: &mut Context| c.rotate_f(angle, x, y, z));
        self.with_top(|m| {
            if angle != 0.0 {
                m.rotate(angle, x, y, z);
            }
        });
    }

    /// glRotated.
    pub fn rotate_d(&mut self, angle: GLdouble, x: GLdouble, y: GLdouble, z: GLdouble) {
        self.rotate_f(angle as f32, x as f32, y as f32, z as f32);
    }

    /// glFrustum: GL_INVALID_VALUE for n ≤ 0, f ≤ 0, n = f, l = r or b = t.
    #[allow(clippy::too_many_arguments)]
    pub fn frustum(
        &mut self,
        l: GLdouble,
        r: GLdouble,
        b: GLdouble,
        t: GLdouble,
        n: GLdouble,
        f: GLdouble,
    ) {
        record!(self, move |c: &mut Context| c.frustum(l, r, b, t, n, f));
        if self.inside_begin_end_else_flush() {
            return;
        }
        if n <= 0.0 || f <= 0.0 || n == f || l == r || t == b {
            return self.set_error(GL_INVALID_VALUE);
        }
        let (l, r, b, t, n, f) = (l as f32, r as f32, b as f32, t as f32, n as f32, f as f32);
        self.with_top(|m| m.frustum(l, r, b, t, n, f));
    }

    /// glOrtho: GL_INVALID_VALUE for l = r, b = t or n = f.
    #[allow(clippy::too_many_arguments)]
    pub fn ortho(
        &mut self,
        l: GLdouble,
        r: GLdouble,
        b: GLdouble,
        t: GLdouble,
        n: GLdouble,
        f: GLdouble,
    ) {
        record!(self, move |c: &mut Context| c.ortho(l, r, b, t, n, f));
        if self.inside_begin_end_else_flush() {
            return;
        }
        if l == r || b == t || n == f {
            return self.set_error(GL_INVALID_VALUE);
        }
        let (l, r, b, t, n, f) = (l as f32, r as f32, b as f32, t as f32, n as f32, f as f32);
        self.with_top(|m| m.ortho(l, r, b, t, n, f));
    }

    /// The texture matrix of unit `unit` (identity for a unit without a stack).
    pub fn texture_matrix(&self, unit: usize) -> glam::Mat4 {
        self.transform
            .texture
            .get(unit)
            .map_or(glam::Mat4::IDENTITY, |s| *s.top())
    }

    /// The top of unit `unit`'s texture stack analysed (Mesa analyses the texture matrices at
    /// validation, `_mesa_update_texture_matrices`), for the vertex stage: whether it is the
    /// identity type (then the texture matrix is skipped) and its matrix.
    pub fn analysed_texture_matrix(&mut self, unit: usize) -> Option<GlMatrix> {
        let s = self
            .transform
            .texture
            .get_mut(unit.min(TEXTURE_MATRIX_STACKS - 1))?;
        let m = s.top_matrix_mut();
        if m.is_dirty() {
            m.analyse();
        }
        Some(*m)
    }
}

fn same_bits(a: &[f32; 16], b: &[f32; 16]) -> bool {
    a.iter()
        .zip(b.iter())
        .all(|(x, y)| x.to_bits() == y.to_bits())
}

fn transpose(m: &[f32; 16]) -> [f32; 16] {
    std::array::from_fn(|i| m[(i % 4) * 4 + i / 4])
}
