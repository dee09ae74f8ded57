//! The Rust twin of `conformance/cases/light_common.h`: the lit sphere, the grid of flat cells and the
//! `%.4f` state printer, with the same double/float arithmetic as the C helpers.

use super::harness::Case;
use gl::*;
use std::f64::consts::PI;

/// lc_print: `%.4f` with |x| < 5e-5 printed as 0.
pub fn print(c: &mut Case, what: &str, v: &[f32], n: usize) {
    let mut s = format!("{what}:");
    for &x in &v[..n] {
        let x = if x.abs() < 5e-5 { 0.0f32 } else { x };
        s.push_str(&format!(" {:.4}", f64::from(x)));
    }
    s.push('\n');
    c.print(s);
}

/// lc_printi.
pub fn printi(c: &mut Case, what: &str, v: &[i32], n: usize) {
    let mut s = format!("{what}:");
    for &x in &v[..n] {
        s.push_str(&format!(" {x}"));
    }
    s.push('\n');
    c.print(s);
}

pub fn light4(c: &mut Case, light: GLenum, pname: GLenum, a: f32, b: f32, cc: f32, d: f32) {
    c.light_fv(light, pname, &[a, b, cc, d]);
}

pub fn mat4(c: &mut Case, face: GLenum, pname: GLenum, a: f32, b: f32, cc: f32, d: f32) {
    c.material_fv(face, pname, &[a, b, cc, d]);
}

pub fn model4(c: &mut Case, pname: GLenum, a: f32, b: f32, cc: f32, d: f32) {
    c.light_model_fv(pname, &[a, b, cc, d]);
}

/// lc_black_material.
pub fn black_material(c: &mut Case) {
    mat4(c, GL_FRONT_AND_BACK, GL_AMBIENT, 0.0, 0.0, 0.0, 1.0);
    mat4(c, GL_FRONT_AND_BACK, GL_DIFFUSE, 0.0, 0.0, 0.0, 1.0);
    mat4(c, GL_FRONT_AND_BACK, GL_SPECULAR, 0.0, 0.0, 0.0, 1.0);
    mat4(c, GL_FRONT_AND_BACK, GL_EMISSION, 0.0, 0.0, 0.0, 1.0);
    model4(c, GL_LIGHT_MODEL_AMBIENT, 0.0, 0.0, 0.0, 1.0);
}

/// lc_flush_material: a glGet.
pub fn flush_material(c: &mut Case) {
    let mut v = [0f32; 4];
    c.get_floatv(GL_CURRENT_COLOR, &mut v);
}

/// lc_sphere_view.
pub fn sphere_view(c: &mut Case) {
    c.matrix_mode(GL_PROJECTION);
    c.load_identity();
    c.frustum(-0.45, 0.45, -0.45, 0.45, 1.0, 10.0);
    c.matrix_mode(GL_MODELVIEW);
    c.load_identity();
    c.clear_color(0.1, 0.1, 0.2, 1.0);
    c.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    c.enable(GL_DEPTH_TEST);
}

/// lc_sphere_ns: 24 slices × 16 stacks of GL_TRIANGLES, normals × ns.
pub fn sphere_ns(c: &mut Case, r: f32, ns: f32) {
    let (slices, stacks) = (24, 16);
    c.begin(GL_TRIANGLES);
    for i in 0..stacks {
        let t0 = PI * f64::from(i) / f64::from(stacks);
        let t1 = PI * f64::from(i + 1) / f64::from(stacks);
        for j in 0..slices {
            let p0 = 2.0 * PI * f64::from(j) / f64::from(slices);
            let p1 = 2.0 * PI * f64::from(j + 1) / f64::from(slices);
            let q = [
                [t0.sin() * p0.cos(), t0.cos(), t0.sin() * p0.sin()],
                [t1.sin() * p0.cos(), t1.cos(), t1.sin() * p0.sin()],
                [t1.sin() * p1.cos(), t1.cos(), t1.sin() * p1.sin()],
                [t0.sin() * p1.cos(), t0.cos(), t0.sin() * p1.sin()],
            ];
            const TRI: [usize; 6] = [0, 2, 1, 0, 3, 2];
            for k in TRI {
                let v = q[k];
                let (ns, r) = (f64::from(ns), f64::from(r));
                c.normal_3f((v[0] * ns) as f32, (v[1] * ns) as f32, (v[2] * ns) as f32);
                c.vertex_3f((v[0] * r) as f32, (v[1] * r) as f32, (v[2] * r) as f32);
            }
        }
    }
    c.end();
}

pub fn sphere(c: &mut Case, r: f32) {
    sphere_ns(c, r, 1.0);
}

/// lc_sphere_at3.
pub fn sphere_at3(c: &mut Case, r: f32) {
    c.push_matrix();
    c.translate_f(0.0, 0.0, -3.0);
    sphere(c, r);
    c.pop_matrix();
}

/// The grid state of light_common.h (lc_cols, lc_rows, lc_cs, lc_mvinv).
pub struct Grid {
    pub cols: i32,
    pub rows: i32,
    pub cs: i32,
    pub mvinv: [f64; 16],
}

const IDENTITY: [f64; 16] = [
    1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
];

/// lc_grid.
pub fn grid(c: &mut Case, cols: i32, rows: i32, cs: i32) -> Grid {
    c.shade_model(GL_FLAT);
    c.disable(GL_DEPTH_TEST);
    c.clear_color(0.25, 0.25, 0.25, 1.0);
    c.clear(GL_COLOR_BUFFER_BIT);
    Grid {
        cols,
        rows,
        cs,
        mvinv: IDENTITY,
    }
}

/// lc_inverse: 4×4 inverse by cofactors, in double, the same expression order as the C.
#[rustfmt::skip]
pub fn inverse(m: &[f64; 16]) -> [f64; 16] {
    let mut t = [0f64; 16];
    t[0] = m[5] * m[10] * m[15] - m[5] * m[11] * m[14] - m[9] * m[6] * m[15] + m[9] * m[7] * m[14] + m[13] * m[6] * m[11] - m[13] * m[7] * m[10];
    t[4] = -m[4] * m[10] * m[15] + m[4] * m[11] * m[14] + m[8] * m[6] * m[15] - m[8] * m[7] * m[14] - m[12] * m[6] * m[11] + m[12] * m[7] * m[10];
    t[8] = m[4] * m[9] * m[15] - m[4] * m[11] * m[13] - m[8] * m[5] * m[15] + m[8] * m[7] * m[13] + m[12] * m[5] * m[11] - m[12] * m[7] * m[9];
    t[12] = -m[4] * m[9] * m[14] + m[4] * m[10] * m[13] + m[8] * m[5] * m[14] - m[8] * m[6] * m[13] - m[12] * m[5] * m[10] + m[12] * m[6] * m[9];
    t[1] = -m[1] * m[10] * m[15] + m[1] * m[11] * m[14] + m[9] * m[2] * m[15] - m[9] * m[3] * m[14] - m[13] * m[2] * m[11] + m[13] * m[3] * m[10];
    t[5] = m[0] * m[10] * m[15] - m[0] * m[11] * m[14] - m[8] * m[2] * m[15] + m[8] * m[3] * m[14] + m[12] * m[2] * m[11] - m[12] * m[3] * m[10];
    t[9] = -m[0] * m[9] * m[15] + m[0] * m[11] * m[13] + m[8] * m[1] * m[15] - m[8] * m[3] * m[13] - m[12] * m[1] * m[11] + m[12] * m[3] * m[9];
    t[13] = m[0] * m[9] * m[14] - m[0] * m[10] * m[13] - m[8] * m[1] * m[14] + m[8] * m[2] * m[13] + m[12] * m[1] * m[10] - m[12] * m[2] * m[9];
    t[2] = m[1] * m[6] * m[15] - m[1] * m[7] * m[14] - m[5] * m[2] * m[15] + m[5] * m[3] * m[14] + m[13] * m[2] * m[7] - m[13] * m[3] * m[6];
    t[6] = -m[0] * m[6] * m[15] + m[0] * m[7] * m[14] + m[4] * m[2] * m[15] - m[4] * m[3] * m[14] - m[12] * m[2] * m[7] + m[12] * m[3] * m[6];
    t[10] = m[0] * m[5] * m[15] - m[0] * m[7] * m[13] - m[4] * m[1] * m[15] + m[4] * m[3] * m[13] + m[12] * m[1] * m[7] - m[12] * m[3] * m[5];
    t[14] = -m[0] * m[5] * m[14] + m[0] * m[6] * m[13] + m[4] * m[1] * m[14] - m[4] * m[2] * m[13] - m[12] * m[1] * m[6] + m[12] * m[2] * m[5];
    t[3] = -m[1] * m[6] * m[11] + m[1] * m[7] * m[10] + m[5] * m[2] * m[11] - m[5] * m[3] * m[10] - m[9] * m[2] * m[7] + m[9] * m[3] * m[6];
    t[7] = m[0] * m[6] * m[11] - m[0] * m[7] * m[10] - m[4] * m[2] * m[11] + m[4] * m[3] * m[10] + m[8] * m[2] * m[7] - m[8] * m[3] * m[6];
    t[11] = -m[0] * m[5] * m[11] + m[0] * m[7] * m[9] + m[4] * m[1] * m[11] - m[4] * m[3] * m[9] - m[8] * m[1] * m[7] + m[8] * m[3] * m[5];
    t[15] = m[0] * m[5] * m[10] - m[0] * m[6] * m[9] - m[4] * m[1] * m[10] + m[4] * m[2] * m[9] + m[8] * m[1] * m[6] - m[8] * m[2] * m[5];
    let det = m[0] * t[0] + m[1] * t[4] + m[2] * t[8] + m[3] * t[12];
    let mut inv = [0f64; 16];
    for i in 0..16 {
        inv[i] = t[i] / det;
    }
    inv
}

impl Grid {
    /// The grid variables set directly (as pitfall_15 does), with lc_mvinv still the identity.
    pub fn new(cols: i32, rows: i32, cs: i32) -> Grid {
        Grid {
            cols,
            rows,
            cs,
            mvinv: IDENTITY,
        }
    }

    /// lc_prepare: reads the modelview (a glGet) and keeps its inverse.
    pub fn prepare(&mut self, c: &mut Case) {
        let mut m = [0f64; 16];
        c.get_doublev(GL_MODELVIEW_MATRIX, &mut m);
        self.mvinv = inverse(&m);
    }

    /// lc_prepare_identity.
    pub fn prepare_identity(&mut self) {
        self.mvinv = IDENTITY;
    }

    /// lc_cell_full.
    #[allow(clippy::too_many_arguments)]
    pub fn cell_full(
        &self,
        c: &mut Case,
        col: i32,
        row: i32,
        (x, y, z, w): (f32, f32, f32, f32),
        back: bool,
        colour: Option<&[f32; 4]>,
        ncorner: Option<&[f32; 3]>,
        ncentre: Option<&[f32; 3]>,
    ) {
        let big_w = f64::from(self.cols * self.cs);
        let big_h = f64::from(self.rows * self.cs);
        let x0 = f64::from(col * self.cs);
        let y0 = f64::from((self.rows - 1 - row) * self.cs);
        let cx = x0 + f64::from(self.cs) * 0.5 + 0.25;
        let cy = y0 + f64::from(self.cs) * 0.5 + 0.125;
        // float / float in C, then widened
        let ox = f64::from(x / w);
        let oy = f64::from(y / w);
        let ncx = 2.0 * cx / big_w - 1.0;
        let ncy = 2.0 * cy / big_h - 1.0;
        let cm: [f64; 16] = [
            1.0,
            0.0,
            0.0,
            0.0,
            0.0,
            1.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            ncx - ox,
            ncy - oy,
            0.0,
            1.0,
        ];
        let mut p = [0f64; 16];
        for cc in 0..4 {
            for r in 0..4 {
                let mut s = 0.0;
                for k in 0..4 {
                    s += cm[k * 4 + r] * self.mvinv[cc * 4 + k];
                }
                p[cc * 4 + r] = s;
            }
        }
        c.matrix_mode(GL_PROJECTION);
        c.load_matrix_d(&p);
        c.matrix_mode(GL_MODELVIEW);
        let cs = f64::from(self.cs);
        let cxs = [x0, x0 + cs, x0 + cs, x0];
        let cys = [y0, y0, y0 + cs, y0 + cs];
        c.begin(GL_TRIANGLES);
        for k in 0..4 {
            let (a, b) = if back {
                ((k + 1) % 4, k)
            } else {
                (k, (k + 1) % 4)
            };
            for v in [a, b] {
                let dx = ((cxs[v] - cx) * 2.0 / big_w) as f32;
                let dy = ((cys[v] - cy) * 2.0 / big_h) as f32;
                if let Some(col) = colour {
                    c.color_4fv(col);
                }
                if let Some(n) = ncorner {
                    c.normal_3fv(n);
                }
                c.vertex_4f(
                    (ox + f64::from(dx)) as f32 * w,
                    (oy + f64::from(dy)) as f32 * w,
                    z,
                    w,
                );
            }
            if let Some(col) = colour {
                c.color_4fv(col);
            }
            if let Some(n) = ncentre {
                c.normal_3fv(n);
            }
            c.vertex_4f(x, y, z, w);
        }
        c.end();
    }

    /// lc_cell_c.
    #[allow(clippy::too_many_arguments)]
    pub fn cell_c(
        &self,
        c: &mut Case,
        col: i32,
        row: i32,
        p: (f32, f32, f32, f32),
        back: bool,
        colour: Option<&[f32; 4]>,
    ) {
        self.cell_full(c, col, row, p, back, colour, None, None);
    }

    /// lc_cell_nn.
    #[allow(clippy::too_many_arguments)]
    pub fn cell_nn(
        &self,
        c: &mut Case,
        col: i32,
        row: i32,
        p: (f32, f32, f32, f32),
        back: bool,
        ncorner: &[f32; 3],
        ncentre: &[f32; 3],
    ) {
        self.cell_full(c, col, row, p, back, None, Some(ncorner), Some(ncentre));
    }

    /// lc_cell.
    pub fn cell(&self, c: &mut Case, col: i32, row: i32, p: (f32, f32, f32, f32), back: bool) {
        self.cell_c(c, col, row, p, back, None);
    }

    /// lc_cell_n: cell at (0,0,-3,1), front-facing, normal (nx,ny,nz).
    pub fn cell_n(&self, c: &mut Case, col: i32, row: i32, nx: f32, ny: f32, nz: f32) {
        c.normal_3f(nx, ny, nz);
        self.cell(c, col, row, (0.0, 0.0, -3.0, 1.0), false);
    }
}
