//! Ports of the lighting-pitfall cases (`conformance/cases/pitfall_*.c`, one per pitfall of
//! `peers.md` §4; GL 2.1 §2.14.1–§2.14.3, §2.11.3).

use super::harness::{begin, Case};
use super::lc::{self, black_material, light4, mat4, model4, sphere_at3, sphere_view, Grid};
use gl::*;
use std::f64::consts::PI;

#[test]
fn pitfall_01_spot_direction_eye_space() {
    let mut c = begin("pitfall_01_spot_direction_eye_space", 64, 64);
    sphere_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.9, 0.9, 0.7, 1.0);
    mat4(&mut c, GL_FRONT, GL_AMBIENT, 0.3, 0.3, 0.5, 1.0);
    light4(&mut c, GL_LIGHT0, GL_AMBIENT, 0.3, 0.3, 0.3, 1.0);
    model4(&mut c, GL_LIGHT_MODEL_AMBIENT, 0.2, 0.2, 0.2, 1.0);
    c.translate_f(0.0, 0.0, -3.0);
    c.rotate_f(25.0, 0.0, 1.0, 0.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 0.2, 2.5, 1.0);
    light4(&mut c, GL_LIGHT0, GL_SPOT_DIRECTION, 0.0, 0.0, -1.0, 0.0);
    c.light_f(GL_LIGHT0, GL_SPOT_CUTOFF, 12.0);
    let mut d = [0f32; 4];
    c.get_light_fv(GL_LIGHT0, GL_SPOT_DIRECTION, &mut d);
    lc::print(&mut c, "eye-space spot direction", &d, 3);
    lc::sphere(&mut c, 1.0);
    c.finish();
}

#[test]
fn pitfall_02_spot_sign() {
    let mut c = begin("pitfall_02_spot_sign", 64, 32);
    let mut g = lc::grid(&mut c, 4, 2, 16);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.4, 0.9, 0.5, 1.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 0.0, 0.0, 1.0);
    light4(&mut c, GL_LIGHT0, GL_SPOT_DIRECTION, 1.0, 0.0, -0.3, 0.0);
    c.light_f(GL_LIGHT0, GL_SPOT_CUTOFF, 45.0);
    c.light_f(GL_LIGHT0, GL_SPOT_EXPONENT, 2.0);
    g.prepare(&mut c);
    for i in 0..8 {
        let x = ((i % 4) as f32 - 1.5) * 1.5;
        let y = (i / 4) as f32 * 0.5;
        let len = (x * x + y * y + 1.0).sqrt();
        c.normal_3f(-x / len, -y / len, 1.0 / len);
        g.cell(&mut c, i % 4, i / 4, (x, y, -1.0, 1.0), false);
    }
    c.finish();
}

#[test]
fn pitfall_03_spot_ambient() {
    let mut c = begin("pitfall_03_spot_ambient", 64, 64);
    sphere_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_AMBIENT, 1.0, 1.0, 1.0, 1.0);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.3, 0.1, 0.1, 1.0);
    light4(&mut c, GL_LIGHT0, GL_AMBIENT, 0.2, 0.6, 0.9, 1.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 0.0, -6.0, 1.0);
    light4(&mut c, GL_LIGHT0, GL_SPOT_DIRECTION, 0.0, 0.0, 1.0, 0.0);
    c.light_f(GL_LIGHT0, GL_SPOT_CUTOFF, 12.0);
    c.light_f(GL_LIGHT0, GL_SPOT_EXPONENT, 1.0);
    sphere_at3(&mut c, 1.0);
    c.finish();
}

#[test]
fn pitfall_04_half_vector_infinite() {
    let mut c = begin("pitfall_04_half_vector_infinite", 64, 64);
    sphere_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.1, 0.2, 0.4, 1.0);
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 1.0, 1.0, 1.0, 1.0);
    c.material_f(GL_FRONT, GL_SHININESS, 40.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 1.0, 0.2, 0.4, 0.0);
    sphere_at3(&mut c, 1.0);
    c.finish();
}

#[test]
fn pitfall_05_local_viewer() {
    let mut c = begin("pitfall_05_local_viewer", 128, 64);
    c.matrix_mode(GL_PROJECTION);
    c.load_identity();
    c.frustum(-0.9, 0.9, -0.45, 0.45, 1.0, 10.0);
    c.matrix_mode(GL_MODELVIEW);
    c.load_identity();
    c.clear_color(0.1, 0.1, 0.2, 1.0);
    c.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    c.enable(GL_DEPTH_TEST);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.3, 0.1, 0.1, 1.0);
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 1.0, 1.0, 1.0, 1.0);
    c.material_f(GL_FRONT, GL_SHININESS, 30.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 2.0, 2.0, 1.0);
    c.light_model_i(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE as GLint);
    for k in -1..=1 {
        c.push_matrix();
        c.translate_f(1.7 * k as f32, 0.0, -3.0);
        lc::sphere(&mut c, 0.75);
        c.pop_matrix();
    }
    c.finish();
}

#[test]
fn pitfall_06_params_not_clamped() {
    let mut c = begin("pitfall_06_params_not_clamped", 64, 32);
    let g = lc::grid(&mut c, 4, 2, 16);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    light4(&mut c, GL_LIGHT0, GL_DIFFUSE, 3.0, 3.0, 3.0, 1.0);
    light4(&mut c, GL_LIGHT0, GL_AMBIENT, -0.5, 0.0, 0.0, 1.0);
    mat4(&mut c, GL_FRONT, GL_AMBIENT, 1.0, 1.0, 1.0, 1.0);
    let mut v = [0f32; 4];
    c.get_light_fv(GL_LIGHT0, GL_DIFFUSE, &mut v);
    lc::print(&mut c, "light diffuse", &v, 4);
    c.normal_3f(0.0, 0.0, 1.0);
    for i in 0..8 {
        let m = 0.04f32 * (i + 1) as f32;
        mat4(&mut c, GL_FRONT, GL_DIFFUSE, m, 0.3 - m, 0.1, 1.0);
        g.cell(&mut c, i % 4, i / 4, (0.0, 0.0, -3.0, 1.0), false);
    }
    c.finish();
}

#[test]
fn pitfall_07_back_material() {
    let mut c = begin("pitfall_07_back_material", 64, 64);
    sphere_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.8, 0.3, 0.1, 1.0);
    mat4(&mut c, GL_BACK, GL_DIFFUSE, 0.1, 0.5, 0.8, 1.0);
    mat4(&mut c, GL_BACK, GL_EMISSION, 0.1, 0.1, 0.0, 1.0);
    mat4(&mut c, GL_BACK, GL_SPECULAR, 0.7, 0.7, 0.7, 1.0);
    c.material_f(GL_BACK, GL_SHININESS, 20.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 0.0, 1.0, 0.0);
    c.light_model_i(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE as GLint);
    c.enable(GL_CULL_FACE);
    c.cull_face(GL_FRONT);
    sphere_at3(&mut c, 1.0);
    c.cull_face(GL_BACK);
    c.enable(GL_SCISSOR_TEST);
    c.scissor(0, 0, 64, 24);
    sphere_at3(&mut c, 1.0);
    c.disable(GL_SCISSOR_TEST);
    c.finish();
}

#[test]
fn pitfall_08_rescale_not_normalize() {
    let mut c = begin("pitfall_08_rescale_not_normalize", 128, 64);
    sphere_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.4, 0.3, 0.2, 1.0);
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 0.3, 0.3, 0.3, 1.0);
    c.material_f(GL_FRONT, GL_SHININESS, 8.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, -1.0, 1.0, 1.0, 0.0);
    for k in 0..2 {
        c.viewport(64 * k, 0, 64, 64);
        if k == 0 {
            c.enable(GL_RESCALE_NORMAL);
            c.disable(GL_NORMALIZE);
        } else {
            c.disable(GL_RESCALE_NORMAL);
            c.enable(GL_NORMALIZE);
        }
        c.push_matrix();
        c.translate_f(0.0, 0.0, -3.0);
        c.scale_f(0.5, 0.5, 0.5);
        lc::sphere_ns(&mut c, 2.0, 2.0);
        c.pop_matrix();
    }
    c.finish();
}

#[test]
fn pitfall_09_normal_matrix() {
    let mut c = begin("pitfall_09_normal_matrix", 64, 64);
    sphere_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    c.enable(GL_NORMALIZE);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.5, 0.7, 0.9, 1.0);
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 0.6, 0.6, 0.6, 1.0);
    c.material_f(GL_FRONT, GL_SHININESS, 20.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 1.0, 1.0, 1.5, 0.0);
    c.translate_f(0.0, 0.0, -3.0);
    c.rotate_f(30.0, 0.0, 0.0, 1.0);
    c.scale_f(1.6, 0.6, 1.0);
    c.rotate_f(40.0, 0.0, 1.0, 0.0);
    lc::sphere(&mut c, 0.8);
    c.finish();
}

#[test]
fn pitfall_10_colormaterial_on_enable() {
    let mut c = begin("pitfall_10_colormaterial_on_enable", 64, 64);
    sphere_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, -1.0, 1.0, 1.0, 0.0);
    c.color_4f(0.2, 0.9, 0.3, 1.0);
    lc::flush_material(&mut c);
    c.color_material(GL_FRONT_AND_BACK, GL_DIFFUSE);
    c.enable(GL_COLOR_MATERIAL);
    let mut m = [0f32; 4];
    c.get_material_fv(GL_FRONT, GL_DIFFUSE, &mut m);
    lc::print(&mut c, "front diffuse after glEnable", &m, 4);
    sphere_at3(&mut c, 1.0);
    c.finish();
}

#[test]
fn pitfall_11_initial_colour_normal() {
    let mut c = begin("pitfall_11_initial_colour_normal", 64, 32);
    let g = lc::grid(&mut c, 2, 1, 32);
    let mut v = [0f32; 4];
    c.get_floatv(GL_CURRENT_COLOR, &mut v);
    lc::print(&mut c, "current colour", &v, 4);
    c.get_floatv(GL_CURRENT_NORMAL, &mut v);
    lc::print(&mut c, "current normal", &v, 3);
    g.cell(&mut c, 0, 0, (0.0, 0.0, -3.0, 1.0), false);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.6, 0.0, 0.8, 0.0);
    g.cell(&mut c, 1, 0, (0.0, 0.0, -3.0, 1.0), false);
    c.finish();
}

#[test]
fn pitfall_12_directional_unnormalized() {
    let mut c = begin("pitfall_12_directional_unnormalized", 64, 64);
    let g = lc::grid(&mut c, 4, 4, 16);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.9, 0.6, 0.3, 1.0);
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 0.3, 0.3, 0.3, 1.0);
    c.material_f(GL_FRONT, GL_SHININESS, 4.0);
    const LEN: [f32; 4] = [5.0, 1.0, 0.2, 1.0];
    for i in 0..16 {
        let l = LEN[(i / 4) as usize];
        light4(&mut c, GL_LIGHT0, GL_POSITION, 0.6 * l, 0.0, 0.8 * l, 0.0);
        let a = (f64::from(i % 4) * 0.35) as f32;
        c.normal_3f(-a.sin(), 0.0, a.cos());
        g.cell(&mut c, i % 4, i / 4, (0.0, 0.0, -3.0, 1.0), false);
    }
    c.finish();
}

/// pitfall_13's nv(): a normal, then a vertex at z = -3.
fn nv(c: &mut Case, nx: f32, ny: f32, nz: f32, x: f32, y: f32) {
    c.normal_3f(nx, ny, nz);
    c.vertex_3f(x, y, -3.0);
}

#[test]
fn pitfall_13_flat_provoking_lit() {
    let mut c = begin("pitfall_13_flat_provoking_lit", 64, 64);
    c.matrix_mode(GL_PROJECTION);
    c.ortho(0.0, 64.0, 0.0, 64.0, 1.0, 10.0);
    c.matrix_mode(GL_MODELVIEW);
    c.clear_color(0.25, 0.25, 0.25, 1.0);
    c.clear(GL_COLOR_BUFFER_BIT);
    c.shade_model(GL_FLAT);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    c.enable(GL_LIGHT1);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 1.0, 1.0, 1.0, 1.0);
    light4(&mut c, GL_LIGHT0, GL_DIFFUSE, 0.9, 0.2, 0.1, 1.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 1.0, 0.0, 0.05, 0.0);
    light4(&mut c, GL_LIGHT1, GL_DIFFUSE, 0.1, 0.3, 0.9, 1.0);
    light4(&mut c, GL_LIGHT1, GL_POSITION, -1.0, 0.0, 0.05, 0.0);
    c.begin(GL_TRIANGLES);
    nv(&mut c, -1.0, 0.0, 0.0, 2.3, 34.2);
    nv(&mut c, 0.0, 0.0, 1.0, 29.6, 34.4);
    nv(&mut c, 1.0, 0.0, 0.0, 3.1, 61.7);
    c.end();
    c.begin(GL_TRIANGLE_STRIP);
    nv(&mut c, 1.0, 0.0, 0.0, 34.2, 34.3);
    nv(&mut c, 0.0, 0.0, 1.0, 34.4, 61.6);
    nv(&mut c, -1.0, 0.0, 0.0, 47.6, 34.1);
    nv(&mut c, 1.0, 0.0, 0.0, 47.3, 61.8);
    nv(&mut c, -1.0, 0.0, 0.0, 61.7, 34.6);
    nv(&mut c, 0.0, 0.0, 1.0, 61.2, 61.9);
    c.end();
    c.begin(GL_TRIANGLE_FAN);
    nv(&mut c, -1.0, 0.0, 0.0, 16.1, 16.3);
    nv(&mut c, 1.0, 0.0, 0.0, 29.7, 2.2);
    nv(&mut c, 0.0, 0.0, 1.0, 29.4, 29.8);
    nv(&mut c, -1.0, 0.0, 0.0, 2.3, 29.6);
    c.end();
    c.begin(GL_POLYGON);
    nv(&mut c, 1.0, 0.0, 0.0, 34.3, 2.4);
    nv(&mut c, -1.0, 0.0, 0.0, 61.6, 2.2);
    nv(&mut c, -1.0, 0.0, 0.0, 61.8, 29.7);
    nv(&mut c, 0.0, 0.0, 1.0, 34.6, 29.5);
    c.end();
    c.finish();
}

#[test]
fn pitfall_14_perspective_lit_colour() {
    let mut c = begin("pitfall_14_perspective_lit_colour", 64, 64);
    c.matrix_mode(GL_PROJECTION);
    c.frustum(-0.5, 0.5, -0.5, 0.5, 1.0, 40.0);
    c.matrix_mode(GL_MODELVIEW);
    c.clear_color(0.1, 0.1, 0.2, 1.0);
    c.clear(GL_COLOR_BUFFER_BIT);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    c.enable(GL_LIGHT1);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 1.0, 1.0, 1.0, 1.0);
    light4(&mut c, GL_LIGHT0, GL_DIFFUSE, 1.0, 0.1, 0.1, 1.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 1.0, 0.0, 0.0);
    light4(&mut c, GL_LIGHT1, GL_DIFFUSE, 0.1, 0.3, 1.0, 1.0);
    light4(&mut c, GL_LIGHT1, GL_POSITION, 0.0, 0.0, 1.0, 0.0);
    c.begin(GL_TRIANGLES);
    c.normal_3f(0.0, 1.0, 0.0);
    c.vertex_3f(-0.2, -0.55, -1.2);
    c.normal_3f(0.0, 0.0, 1.0);
    c.vertex_3f(14.0, -6.0, -30.0);
    c.normal_3f(0.0, 0.2, 1.0);
    c.vertex_3f(-16.0, 12.0, -30.0);
    c.end();
    c.finish();
}

#[test]
fn pitfall_15_zero_and_default_normal() {
    let mut c = begin("pitfall_15_zero_and_default_normal", 128, 64);
    sphere_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    mat4(&mut c, GL_FRONT, GL_EMISSION, 0.1, 0.05, 0.0, 1.0);
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 0.5, 0.5, 0.5, 1.0);
    c.material_f(GL_FRONT, GL_SHININESS, 10.0);
    light4(&mut c, GL_LIGHT0, GL_AMBIENT, 0.1, 0.2, 0.2, 1.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, -1.0, 1.0, 1.0, 0.0);
    c.viewport(0, 0, 64, 64);
    c.push_matrix();
    c.translate_f(0.0, 0.0, -3.0);
    lc::sphere_ns(&mut c, 1.0, 0.0);
    c.pop_matrix();
    c.viewport(0, 0, 128, 64);
    let g = Grid::new(8, 4, 16);
    c.shade_model(GL_FLAT);
    c.disable(GL_DEPTH_TEST);
    c.normal_3f(0.0, 0.0, 1.0);
    for i in 0..16 {
        let a = (f64::from(i) * PI / 30.0) as f32;
        light4(&mut c, GL_LIGHT0, GL_POSITION, -a.sin(), 0.0, a.cos(), 0.0);
        g.cell(&mut c, 4 + i % 4, i / 4, (0.0, 0.0, -3.0, 1.0), false);
    }
    c.finish();
}
