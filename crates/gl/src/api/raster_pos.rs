//! The raster position (GL 2.1 §2.13, GL 1.4 glWindowPos): glRasterPos transforms, clips
//! and lights a point as Mesa's core does (rastpos.c, not the vertex pipeline), and
//! glWindowPos sets window coordinates directly (docs/mesa-findings.md "Pixel path" §1).
//! All arithmetic is f32 with each operation rounded, in Mesa's order.

use glam::Vec4;

use crate::api::list::record;
use crate::context::Context;
use crate::types::*;

/// Q = M·P in TRANSFORM_POINT's order (column-major M, unfused f32).
fn transform_point(m: &[f32; 16], p: [f32; 4]) -> [f32; 4] {
    std::array::from_fn(|i| m[i] * p[0] + m[4 + i] * p[1] + m[8 + i] * p[2] + m[12 + i] * p[3])
}

/// N·MAT (row vector), TRANSFORM_NORMAL.
fn transform_normal(n: [f32; 3], m: &[f32; 16]) -> [f32; 3] {
    [
        n[0] * m[0] + n[1] * m[1] + n[2] * m[2],
        n[0] * m[4] + n[1] * m[5] + n[2] * m[6],
        n[0] * m[8] + n[1] * m[9] + n[2] * m[10],
    ]
}

fn dot3(a: [f32; 3], b: [f32; 3]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// NORMALIZE_3FV: v·(1/sqrtf(|v|²)) unless |v|² is 0.
fn normalize3(v: [f32; 3]) -> [f32; 3] {
    let len = dot3(v, v);
    if len != 0.0 {
        let l = 1.0 / len.sqrt();
        [v[0] * l, v[1] * l, v[2] * l]
    } else {
        v
    }
}

fn clamp01(v: f32) -> f32 {
    v.clamp(0.0, 1.0)
}

impl Context {
    /// glRasterPos4f; the other glRasterPos forms convert to it.
    pub fn raster_pos_4f(&mut self, x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) {
        record!(self, move |c: &mut Context| c.raster_pos_4f(x, y, z, w));
        if self.inside_begin_end_else_flush() {
            return;
        }
        self.flush_current();
        self.validate_clip_planes();
        let v = [x, y, z, w];
        let mv = self.transform.modelview.top().to_cols_array();
        let proj = self.transform.projection.top().to_cols_array();
        let eye = transform_point(&mv, v);
        let clip = transform_point(&proj, eye);
        // View volume, edges inclusive (DEPTH_CLAMP is not a GL 1.5 capability).
        let inside = !(clip[2] < -clip[3]
            || clip[2] > clip[3]
            || clip[0] > clip[3]
            || clip[0] < -clip[3]
            || clip[1] > clip[3]
            || clip[1] < -clip[3]);
        if !inside || !self.inside_user_planes(clip) {
            self.raster_pos.valid = false;
            return;
        }
        let d = if clip[3] == 0.0 { 1.0 } else { 1.0 / clip[3] };
        let ndc = [clip[0] * d, clip[1] * d, clip[2] * d];
        let [vx, vy, vw, vh] = self.raster.viewport;
        let (half_w, half_h) = (0.5f32 * vw as f32, 0.5f32 * vh as f32);
        let (n, f) = (self.raster.depth_range[0], self.raster.depth_range[1]);
        let scale = [half_w, half_h, (0.5 * (f - n)) as f32];
        let translate = [
            half_w + vx as f32,
            half_h + vy as f32,
            (0.5 * (n + f)) as f32,
        ];
        let rp = &mut self.raster_pos;
        rp.position = Vec4::new(
            ndc[0] * scale[0] + translate[0],
            ndc[1] * scale[1] + translate[1],
            ndc[2] * scale[2] + translate[2],
            clip[3],
        );
        rp.distance = (eye[0] * eye[0] + eye[1] * eye[1] + eye[2] * eye[2]).sqrt();
        if self.lighting.lighting {
            self.transform.modelview.top_matrix_mut().analyse();
            let (c, s) = self.shade_raster_pos(v, &mv);
            self.raster_pos.color = c;
            self.raster_pos.secondary_color = s;
        } else {
            self.raster_pos.color = self.current.color;
            self.raster_pos.secondary_color = self.current.secondary_color;
        }
        // Each unit's current coordinates through its texture matrix (texture coordinate
        // generation is not applied to the raster position yet).
        for u in 0..crate::texture::MAX_TEXTURE_COORD_UNITS {
            let tm = self.transform.texture[u].top().to_cols_array();
            let tc = transform_point(&tm, self.current.tex_coord[u].to_array());
            self.raster_pos.tex_coord[u] = Vec4::from_array(tc);
        }
        self.raster_pos.valid = true;
        let z = self.raster_pos.position.z;
        self.select_hit(z);
    }

    /// The lit raster colour and secondary colour (rastpos.c shade_rastpos): front material
    /// only, the normal never normalized, and in eye-coordinate mode the object-space vertex
    /// used as the eye-space one (Mesa's behaviour, p_rastpos_light: 3000/3000 exact).
    fn shade_raster_pos(&self, v_obj: [f32; 4], mv: &[f32; 16]) -> (Vec4, Vec4) {
        let l = &self.lighting;
        let mat = &l.material[0];
        // Mesa's modelview with its history: flags and inverse (crate::matrix).
        let m = self.transform.modelview.top_matrix();
        let enabled: Vec<usize> = (0..l.lights.len())
            .filter(|&i| l.lights[i].enabled)
            .collect();
        let any_positional_or_spot = enabled
            .iter()
            .any(|&i| l.lights[i].position.w != 0.0 || l.lights[i].spot_cutoff != 180.0);
        let need_eye = any_positional_or_spot
            || l.separate_specular
            || l.local_viewer
            || !m.is_length_preserving();
        let inv = *m.inverse();
        let objnorm = self.current.normal.to_array();
        let normal = if need_eye {
            transform_normal(objnorm, &inv)
        } else {
            objnorm
        };
        let eye_z = if need_eye {
            [0.0, 0.0, 1.0]
        } else {
            transform_normal([0.0, 0.0, 1.0], mv)
        };
        let ma = mat.ambient.to_array();
        let md = mat.diffuse.to_array();
        let ms = mat.specular.to_array();
        let me = mat.emission.to_array();
        let am = l.model_ambient.to_array();
        let mut diffuse = [
            me[0] + ma[0] * am[0],
            me[1] + ma[1] * am[1],
            me[2] + ma[2] * am[2],
            clamp01(md[3]),
        ];
        let mut specular = [0.0f32, 0.0, 0.0, 1.0];
        let vertex = [v_obj[0], v_obj[1], v_obj[2]];
        for &i in &enabled {
            let li = &l.lights[i];
            let la = li.ambient.to_array();
            let ld = li.diffuse.to_array();
            let ls = li.specular.to_array();
            let mat_amb = [la[0] * ma[0], la[1] * ma[1], la[2] * ma[2]];
            let mat_dif = [ld[0] * md[0], ld[1] * md[1], ld[2] * md[2]];
            let mat_spe = [ls[0] * ms[0], ls[1] * ms[1], ls[2] * ms[2]];
            let positional = li.position.w != 0.0;
            let spot = li.spot_cutoff != 180.0;
            let cos_cutoff = {
                let c = ((li.spot_cutoff as f64 * std::f64::consts::PI / 180.0) as f32).cos();
                if spot {
                    c.max(0.0)
                } else {
                    0.0
                }
            };
            let eye_pos = li.position.to_array();
            let pos = if need_eye {
                eye_pos
            } else {
                transform_point(&inv, eye_pos)
            };
            let spot_dir = {
                let sd = li.spot_direction.to_array();
                let d = if need_eye {
                    normalize3(sd)
                } else {
                    transform_normal(normalize3(sd), mv)
                };
                normalize3(d)
            };
            let mut attenuation;
            let mut vp;
            if !positional {
                vp = normalize3([pos[0], pos[1], pos[2]]);
                attenuation = 1.0;
                if spot {
                    let pv = -dot3(vp, spot_dir);
                    attenuation = if pv > cos_cutoff {
                        pv.powf(li.spot_exponent)
                    } else {
                        0.0
                    };
                }
            } else {
                let w_inv = 1.0 / pos[3];
                let p = [pos[0] * w_inv, pos[1] * w_inv, pos[2] * w_inv];
                vp = [p[0] - vertex[0], p[1] - vertex[1], p[2] - vertex[2]];
                let d = dot3(vp, vp).sqrt();
                if d > 1.0e-6 {
                    let invd = 1.0 / d;
                    vp = [vp[0] * invd, vp[1] * invd, vp[2] * invd];
                }
                attenuation = 1.0
                    / (li.constant_attenuation
                        + d * (li.linear_attenuation + d * li.quadratic_attenuation));
                if spot {
                    let pv = -dot3(vp, spot_dir);
                    if pv < cos_cutoff {
                        continue;
                    }
                    attenuation *= pv.powf(li.spot_exponent);
                }
            }
            if attenuation < 1e-3 {
                continue;
            }
            let n_dot_vp = dot3(normal, vp);
            if n_dot_vp < 0.0 {
                for k in 0..3 {
                    diffuse[k] += attenuation * mat_amb[k];
                }
                continue;
            }
            let mut dc = mat_amb;
            for k in 0..3 {
                dc[k] += n_dot_vp * mat_dif[k];
            }
            let mut sc = [0.0f32; 3];
            let h = if l.local_viewer {
                let v = normalize3(vertex);
                normalize3([vp[0] - v[0], vp[1] - v[1], vp[2] - v[2]])
            } else if positional {
                normalize3([vp[0] + eye_z[0], vp[1] + eye_z[1], vp[2] + eye_z[2]])
            } else {
                let vp_inf = normalize3([pos[0], pos[1], pos[2]]);
                normalize3([
                    vp_inf[0] + eye_z[0],
                    vp_inf[1] + eye_z[1],
                    vp_inf[2] + eye_z[2],
                ])
            };
            let n_dot_h = dot3(normal, h);
            if n_dot_h > 0.0 {
                let spec = n_dot_h.powf(mat.shininess);
                if spec > 1.0e-10 {
                    let target = if l.separate_specular {
                        &mut sc
                    } else {
                        &mut dc
                    };
                    for k in 0..3 {
                        target[k] += spec * mat_spe[k];
                    }
                }
            }
            for k in 0..3 {
                diffuse[k] += attenuation * dc[k];
                specular[k] += attenuation * sc[k];
            }
        }
        (
            Vec4::from_array(diffuse.map(clamp01)),
            Vec4::from_array(specular.map(clamp01)),
        )
    }

    /// glWindowPos3f (GL 1.4): window coordinates as given, z = clamp01(z)·(far − near) +
    /// near, w = 1, always valid; colours are the current ones clamped, texture coordinates
    /// the current ones (no texture matrix), distance 0.
    pub fn window_pos_3f(&mut self, x: GLfloat, y: GLfloat, z: GLfloat) {
        record!(self, move |c: &mut Context| c.window_pos_3f(x, y, z));
        if self.inside_begin_end_else_flush() {
            return;
        }
        self.flush_current();
        let (n, f) = (
            self.raster.depth_range[0] as f32,
            self.raster.depth_range[1] as f32,
        );
        let z2 = clamp01(z) * (f - n) + n;
        let rp = &mut self.raster_pos;
        rp.position = Vec4::new(x, y, z2, 1.0);
        rp.valid = true;
        rp.distance = 0.0;
        rp.color = self.current.color.clamp(Vec4::ZERO, Vec4::ONE);
        rp.secondary_color = self.current.secondary_color.clamp(Vec4::ZERO, Vec4::ONE);
        rp.tex_coord = self.current.tex_coord;
        self.select_hit(z2);
    }

    /// The current raster position state.
    pub fn raster_position(&self) -> &crate::pixel::RasterPos {
        &self.raster_pos
    }
}

/// Generates glRasterPos / glWindowPos forms: `name(args)` and `namev(&[T; N])` converting
/// each component to f32 and calling `target` with the missing components filled in.
macro_rules! pos_family {
    ($target:ident; $( $name:ident, $namev:ident, $t:ty, [$($a:ident),+], [$($fill:expr),*] );+ $(;)?) => {
        impl Context {
            $(
                #[doc = concat!("The GL entry point `", stringify!($name), "` (converts to `", stringify!($target), "`).")]
                pub fn $name(&mut self, $($a: $t),+) {
                    self.$target($($a as f32),+ $(, $fill)*);
                }
                #[doc = concat!("The vector form of `", stringify!($name), "`.")]
                pub fn $namev(&mut self, v: &[$t; pos_family!(@count $($a)+)]) {
                    let [$($a),+] = *v;
                    self.$name($($a),+);
                }
            )+
        }
    };
    (@count $($a:ident)+) => { <[()]>::len(&[$(pos_family!(@unit $a)),+]) };
    (@unit $a:ident) => { () };
}

pos_family! { raster_pos_4f;
    raster_pos_2f, raster_pos_2fv, GLfloat, [x, y], [0.0, 1.0];
    raster_pos_3f, raster_pos_3fv, GLfloat, [x, y, z], [1.0];
    raster_pos_2d, raster_pos_2dv, GLdouble, [x, y], [0.0, 1.0];
    raster_pos_3d, raster_pos_3dv, GLdouble, [x, y, z], [1.0];
    raster_pos_4d, raster_pos_4dv, GLdouble, [x, y, z, w], [];
    raster_pos_2i, raster_pos_2iv, GLint, [x, y], [0.0, 1.0];
    raster_pos_3i, raster_pos_3iv, GLint, [x, y, z], [1.0];
    raster_pos_4i, raster_pos_4iv, GLint, [x, y, z, w], [];
    raster_pos_2s, raster_pos_2sv, GLshort, [x, y], [0.0, 1.0];
    raster_pos_3s, raster_pos_3sv, GLshort, [x, y, z], [1.0];
    raster_pos_4s, raster_pos_4sv, GLshort, [x, y, z, w], [];
}

pos_family! { window_pos_3f;
    window_pos_2f, window_pos_2fv, GLfloat, [x, y], [0.0];
    window_pos_2d, window_pos_2dv, GLdouble, [x, y], [0.0];
    window_pos_3d, window_pos_3dv, GLdouble, [x, y, z], [];
    window_pos_2i, window_pos_2iv, GLint, [x, y], [0.0];
    window_pos_3i, window_pos_3iv, GLint, [x, y, z], [];
    window_pos_2s, window_pos_2sv, GLshort, [x, y], [0.0];
    window_pos_3s, window_pos_3sv, GLshort, [x, y, z], [];
}

impl Context {
    /// The vector form of `raster_pos_4f`.
    pub fn raster_pos_4fv(&mut self, v: &[GLfloat; 4]) {
        self.raster_pos_4f(v[0], v[1], v[2], v[3]);
    }
    /// The vector form of `window_pos_3f`.
    pub fn window_pos_3fv(&mut self, v: &[GLfloat; 3]) {
        self.window_pos_3f(v[0], v[1], v[2]);
    }
}
