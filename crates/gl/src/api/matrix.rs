//! Matrix stacks and the matrix commands (GL 2.1 §2.11.2), computed in float the way Mesa's
//! m_matrix.c does (rotation from sinf/cosf with axis-aligned special cases).

use glam::{Mat4, Vec4};

use crate::api::list::record;
use crate::context::{dirty, Context};
use crate::enums::*;
use crate::state::MatrixStack;
use crate::types::*;

impl Context {
    fn stack_mut(&mut self) -> &mut MatrixStack {
        let t = &mut self.transform;
        match t.matrix_mode {
            GL_PROJECTION => &mut t.projection,
            GL_TEXTURE => &mut t.texture,
            GL_COLOR => &mut t.color,
            _ => &mut t.modelview,
        }
    }

    fn matrix_changed(&mut self) {
        if matches!(self.transform.matrix_mode, GL_MODELVIEW | GL_PROJECTION) {
            self.dirty |= dirty::MATRIX;
        }
        if self.transform.matrix_mode == GL_PROJECTION {
            self.projection_changed();
        }
    }

    /// Replaces the top of the current stack.
    fn set_top(&mut self, m: Mat4) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        *self.stack_mut().top_mut() = m;
        self.matrix_changed();
    }

    /// Multiplies the top of the current stack on the right by `m`.
    fn mult(&mut self, m: Mat4) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        let top = self.stack_mut().top_mut();
        *top *= m;
        self.matrix_changed();
    }

    /// glMatrixMode.
    pub fn matrix_mode(&mut self, mode: GLenum) {
        record!(self, move |c: &mut Context| c.matrix_mode(mode));
        if self.inside_begin_end_else_flush() {
            return;
        }
        if !matches!(mode, GL_MODELVIEW | GL_PROJECTION | GL_TEXTURE) {
            return self.set_error(GL_INVALID_ENUM);
        }
        self.transform.matrix_mode = mode;
    }

    /// glLoadIdentity.
    pub fn load_identity(&mut self) {
        record!(self, move |c: &mut Context| c.load_identity());
        self.set_top(Mat4::IDENTITY);
    }

    /// glLoadMatrixf (column-major).
    pub fn load_matrix_f(&mut self, m: &[GLfloat; 16]) {
        record!(self, {
            let m = *m;
            move |c: &mut Context| c.load_matrix_f(&m)
        });
        self.set_top(Mat4::from_cols_array(m));
    }

    /// glLoadMatrixd.
    pub fn load_matrix_d(&mut self, m: &[GLdouble; 16]) {
        self.load_matrix_f(&m.map(|v| v as f32));
    }

    /// glMultMatrixf.
    pub fn mult_matrix_f(&mut self, m: &[GLfloat; 16]) {
        record!(self, {
            let m = *m;
            move |c: &mut Context| c.mult_matrix_f(&m)
        });
        self.mult(Mat4::from_cols_array(m));
    }

    /// glMultMatrixd.
    pub fn mult_matrix_d(&mut self, m: &[GLdouble; 16]) {
        self.mult_matrix_f(&m.map(|v| v as f32));
    }

    /// glLoadTransposeMatrixf (GL 1.3).
    pub fn load_transpose_matrix_f(&mut self, m: &[GLfloat; 16]) {
        record!(self, {
            let m = *m;
            move |c: &mut Context| c.load_transpose_matrix_f(&m)
        });
        self.set_top(Mat4::from_cols_array(m).transpose());
    }

    /// glLoadTransposeMatrixd.
    pub fn load_transpose_matrix_d(&mut self, m: &[GLdouble; 16]) {
        self.load_transpose_matrix_f(&m.map(|v| v as f32));
    }

    /// glMultTransposeMatrixf.
    pub fn mult_transpose_matrix_f(&mut self, m: &[GLfloat; 16]) {
        record!(self, {
            let m = *m;
            move |c: &mut Context| c.mult_transpose_matrix_f(&m)
        });
        self.mult(Mat4::from_cols_array(m).transpose());
    }

    /// glMultTransposeMatrixd.
    pub fn mult_transpose_matrix_d(&mut self, m: &[GLdouble; 16]) {
        self.mult_transpose_matrix_f(&m.map(|v| v as f32));
    }

    /// glPushMatrix: GL_STACK_OVERFLOW at the stack's maximum depth.
    pub fn push_matrix(&mut self) {
        record!(self, move |c: &mut Context| c.push_matrix());
        if self.inside_begin_end_else_flush() {
            return;
        }
        let s = self.stack_mut();
        if s.stack.len() >= s.max_depth {
            return self.set_error(GL_STACK_OVERFLOW);
        }
        let top = *s.top();
        s.stack.push(top);
    }

    /// glPopMatrix: GL_STACK_UNDERFLOW at depth 1.
    pub fn pop_matrix(&mut self) {
        record!(self, move |c: &mut Context| c.pop_matrix());
        if self.inside_begin_end_else_flush() {
            return;
        }
        let s = self.stack_mut();
        if s.stack.len() <= 1 {
            return self.set_error(GL_STACK_UNDERFLOW);
        }
        s.stack.pop();
        self.matrix_changed();
    }

    /// glTranslatef.
    pub fn translate_f(&mut self, x: GLfloat, y: GLfloat, z: GLfloat) {
        record!(self, move |c: &mut Context| c.translate_f(x, y, z));
        self.mult(Mat4::from_translation(glam::Vec3::new(x, y, z)));
    }

    /// glTranslated.
    pub fn translate_d(&mut self, x: GLdouble, y: GLdouble, z: GLdouble) {
        self.translate_f(x as f32, y as f32, z as f32);
    }

    /// glScalef.
    pub fn scale_f(&mut self, x: GLfloat, y: GLfloat, z: GLfloat) {
        record!(self, move |c: &mut Context| c.scale_f(x, y, z));
        self.mult(Mat4::from_scale(glam::Vec3::new(x, y, z)));
    }

    /// glScaled.
    pub fn scale_d(&mut self, x: GLdouble, y: GLdouble, z: GLdouble) {
        self.scale_f(x as f32, y as f32, z as f32);
    }

    /// glRotatef: `angle` degrees about (x, y, z).
    pub fn rotate_f(&mut self, angle: GLfloat, x: GLfloat, y: GLfloat, z: GLfloat) {
        record!(self, move |c: &mut Context| c.rotate_f(angle, x, y, z));
        match rotation(angle, x, y, z) {
            Some(m) => self.mult(m),
            // A zero axis leaves the matrix unchanged; the Begin/End check still applies.
            None => {
                self.inside_begin_end_else_flush();
            }
        }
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
        let x = (2.0 * n) / (r - l);
        let y = (2.0 * n) / (t - b);
        let a = (r + l) / (r - l);
        let bb = (t + b) / (t - b);
        let c = -(f + n) / (f - n);
        let d = -(2.0 * f * n) / (f - n);
        self.mult(Mat4::from_cols(
            Vec4::new(x, 0.0, 0.0, 0.0),
            Vec4::new(0.0, y, 0.0, 0.0),
            Vec4::new(a, bb, c, -1.0),
            Vec4::new(0.0, 0.0, d, 0.0),
        ));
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
        self.mult(Mat4::from_cols(
            Vec4::new(2.0 / (r - l), 0.0, 0.0, 0.0),
            Vec4::new(0.0, 2.0 / (t - b), 0.0, 0.0),
            Vec4::new(0.0, 0.0, -2.0 / (f - n), 0.0),
            Vec4::new(
                -(r + l) / (r - l),
                -(t + b) / (t - b),
                -(f + n) / (f - n),
                1.0,
            ),
        ));
    }
}

/// The rotation matrix of Mesa's `_math_matrix_rotate`; None for a near-zero axis (no-op).
pub(crate) fn rotation(angle: f32, x: f32, y: f32, z: f32) -> Option<Mat4> {
    let rad = (angle as f64 * std::f64::consts::PI / 180.0) as f32;
    let (mut s, c) = (rad.sin(), rad.cos());
    let mut m = Mat4::IDENTITY;
    // m.col(c)[r] is M(r, c).
    if x == 0.0 && y == 0.0 {
        if z == 0.0 {
            return None;
        }
        if z < 0.0 {
            s = -s;
        }
        m.x_axis = Vec4::new(c, s, 0.0, 0.0);
        m.y_axis = Vec4::new(-s, c, 0.0, 0.0);
        return Some(m);
    }
    if x == 0.0 && z == 0.0 {
        if y < 0.0 {
            s = -s;
        }
        m.x_axis = Vec4::new(c, 0.0, -s, 0.0);
        m.z_axis = Vec4::new(s, 0.0, c, 0.0);
        return Some(m);
    }
    if y == 0.0 && z == 0.0 {
        if x < 0.0 {
            s = -s;
        }
        m.y_axis = Vec4::new(0.0, c, s, 0.0);
        m.z_axis = Vec4::new(0.0, -s, c, 0.0);
        return Some(m);
    }
    let mag = (x * x + y * y + z * z).sqrt();
    if mag <= 1.0e-4 {
        return None;
    }
    let (x, y, z) = (x / mag, y / mag, z / mag);
    let (xx, yy, zz, xy, yz, zx) = (x * x, y * y, z * z, x * y, y * z, z * x);
    let (xs, ys, zs) = (x * s, y * s, z * s);
    let one_c = 1.0 - c;
    m.x_axis = Vec4::new(one_c * xx + c, one_c * xy + zs, one_c * zx - ys, 0.0);
    m.y_axis = Vec4::new(one_c * xy - zs, one_c * yy + c, one_c * yz + xs, 0.0);
    m.z_axis = Vec4::new(one_c * zx + ys, one_c * yz - xs, one_c * zz + c, 0.0);
    Some(m)
}
