//! Ports of the lighting cases (`conformance/cases/light_*.c`): every term, attenuation, spots, two-sided,
//! separate specular, colour material, normal processing, eight lights, local viewer, light position and
//! the state queries of transformed light parameters (GL 2.1 §2.14.1–§2.14.3).

use super::harness::begin;
use super::lc::{self, black_material, light4, mat4, model4, sphere_at3, sphere_view};
use gl::*;
use std::f64::consts::PI;

#[test]
fn light_emission() {
    let mut c = begin("light_emission", 64, 64);
    sphere_view(&mut c);
    c.enable(GL_LIGHTING);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_EMISSION, 0.8, 0.4, 0.2, 1.0);
    sphere_at3(&mut c, 1.0);
    c.finish();
}

#[test]
fn light_scene_ambient() {
    let mut c = begin("light_scene_ambient", 64, 64);
    sphere_view(&mut c);
    c.enable(GL_LIGHTING);
    black_material(&mut c);
    model4(&mut c, GL_LIGHT_MODEL_AMBIENT, 0.8, 0.6, 1.0, 1.0);
    mat4(&mut c, GL_FRONT, GL_AMBIENT, 1.0, 0.5, 0.2, 1.0);
    sphere_at3(&mut c, 1.0);
    c.finish();
}

#[test]
fn light_ambient_per_light() {
    let mut c = begin("light_ambient_per_light", 64, 64);
    sphere_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    light4(&mut c, GL_LIGHT0, GL_AMBIENT, 0.6, 0.8, 0.4, 1.0);
    light4(&mut c, GL_LIGHT0, GL_DIFFUSE, 0.0, 0.0, 0.0, 1.0);
    light4(&mut c, GL_LIGHT0, GL_SPECULAR, 0.0, 0.0, 0.0, 1.0);
    mat4(&mut c, GL_FRONT, GL_AMBIENT, 1.0, 0.5, 1.0, 1.0);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 1.0, 1.0, 1.0, 1.0);
    sphere_at3(&mut c, 1.0);
    c.finish();
}

#[test]
fn light_diffuse() {
    let mut c = begin("light_diffuse", 64, 64);
    sphere_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 1.0, 1.0, 1.0, 0.0);
    light4(&mut c, GL_LIGHT0, GL_DIFFUSE, 1.0, 0.8, 0.6, 1.0);
    light4(&mut c, GL_LIGHT0, GL_SPECULAR, 0.0, 0.0, 0.0, 1.0);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.4, 0.9, 1.0, 1.0);
    sphere_at3(&mut c, 1.0);
    c.finish();
}

#[test]
fn light_specular() {
    let mut c = begin("light_specular", 64, 64);
    sphere_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 1.0, 1.0, 1.0, 0.0);
    light4(&mut c, GL_LIGHT0, GL_DIFFUSE, 0.0, 0.0, 0.0, 1.0);
    light4(&mut c, GL_LIGHT0, GL_SPECULAR, 1.0, 0.9, 0.5, 1.0);
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 1.0, 1.0, 0.8, 1.0);
    c.material_f(GL_FRONT, GL_SHININESS, 20.0);
    sphere_at3(&mut c, 1.0);
    c.finish();
}

#[test]
fn light_atten_kc() {
    let mut c = begin("light_atten_kc", 64, 64);
    let mut g = lc::grid(&mut c, 4, 4, 16);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 1.0, 0.8, 0.5, 1.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 0.0, 0.0, 1.0);
    g.prepare(&mut c);
    c.normal_3f(0.0, 0.0, 1.0);
    for i in 0..16 {
        let d = 2.0f32;
        c.light_f(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.5 + 0.25 * i as f32);
        g.cell(&mut c, i % 4, i / 4, (0.0, 0.0, -d, 1.0), false);
    }
    c.finish();
}

#[test]
fn light_atten_kl() {
    let mut c = begin("light_atten_kl", 64, 64);
    let mut g = lc::grid(&mut c, 4, 4, 16);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 1.0, 0.8, 0.5, 1.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 0.0, 0.0, 1.0);
    g.prepare(&mut c);
    c.normal_3f(0.0, 0.0, 1.0);
    for i in 0..16 {
        let d = 1.5f32 + 0.6 * i as f32;
        c.light_f(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.0);
        c.light_f(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.4);
        g.cell(&mut c, i % 4, i / 4, (0.0, 0.0, -d, 1.0), false);
    }
    c.finish();
}

#[test]
fn light_atten_kq() {
    let mut c = begin("light_atten_kq", 64, 64);
    let mut g = lc::grid(&mut c, 4, 4, 16);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 1.0, 1.0, 1.0, 1.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 0.0, 0.0, 1.0);
    c.light_f(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.0);
    c.light_f(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.25);
    g.prepare(&mut c);
    c.normal_3f(0.0, 0.0, 1.0);
    for i in 0..16 {
        g.cell(
            &mut c,
            i % 4,
            i / 4,
            (0.0, 0.0, -(1.0f32 + 0.35 * i as f32), 1.0),
            false,
        );
    }
    c.finish();
}

#[test]
fn light_spot_cutoff() {
    let mut c = begin("light_spot_cutoff", 64, 64);
    sphere_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.9, 0.8, 0.6, 1.0);
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 0.6, 0.6, 0.6, 1.0);
    c.material_f(GL_FRONT, GL_SHININESS, 16.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 2.0, 2.0, 0.0, 1.0);
    light4(&mut c, GL_LIGHT0, GL_SPOT_DIRECTION, -2.0, -2.0, -2.2, 0.0);
    c.light_f(GL_LIGHT0, GL_SPOT_CUTOFF, 10.0);
    sphere_at3(&mut c, 1.0);
    c.finish();
}

#[test]
fn light_spot_exponent() {
    let mut c = begin("light_spot_exponent", 64, 64);
    let mut g = lc::grid(&mut c, 4, 4, 16);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.9, 0.8, 0.6, 1.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 0.0, 0.0, 1.0);
    light4(&mut c, GL_LIGHT0, GL_SPOT_DIRECTION, 0.0, 0.0, -1.0, 0.0);
    c.light_f(GL_LIGHT0, GL_SPOT_CUTOFF, 60.0);
    g.prepare(&mut c);
    const E: [f32; 16] = [
        0.0, 0.5, 1.0, 2.0, 3.0, 4.0, 6.0, 8.0, 12.0, 16.0, 24.0, 32.0, 48.0, 64.0, 96.0, 128.0,
    ];
    let a = (20.0 * PI / 180.0) as f32;
    for i in 0..16 {
        c.light_f(GL_LIGHT0, GL_SPOT_EXPONENT, E[i as usize]);
        c.normal_3f(-a.sin(), 0.0, a.cos());
        g.cell(
            &mut c,
            i % 4,
            i / 4,
            (2.0 * a.sin(), 0.0, -2.0 * a.cos(), 1.0),
            false,
        );
    }
    c.finish();
}

#[test]
fn light_spot_cone_edge_strict() {
    let mut c = begin("light_spot_cone_edge_strict", 64, 64);
    let mut g = lc::grid(&mut c, 4, 4, 16);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.9, 0.8, 0.6, 1.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 0.0, 0.0, 1.0);
    light4(&mut c, GL_LIGHT0, GL_SPOT_DIRECTION, 0.0, 0.0, -1.0, 0.0);
    c.light_f(GL_LIGHT0, GL_SPOT_CUTOFF, 90.0);
    g.prepare(&mut c);
    const Z: [f32; 4] = [0.5, 0.0, -0.01, -1.0];
    for i in 0..16 {
        let y = 0.25f32 * (i % 4) as f32;
        let zz = Z[(i / 4) as usize];
        let len = (1.0 + y * y + zz * zz).sqrt();
        c.normal_3f(-1.0 / len, -y / len, -zz / len);
        g.cell(&mut c, i % 4, i / 4, (1.0, y, zz, 1.0), false);
    }
    c.finish();
}

#[test]
fn light_twoside_back_material() {
    let mut c = begin("light_twoside_back_material", 64, 64);
    let g = lc::grid(&mut c, 4, 4, 16);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.9, 0.5, 0.2, 1.0);
    mat4(&mut c, GL_FRONT, GL_AMBIENT, 0.3, 0.1, 0.0, 1.0);
    mat4(&mut c, GL_BACK, GL_DIFFUSE, 0.2, 0.6, 0.9, 1.0);
    mat4(&mut c, GL_BACK, GL_AMBIENT, 0.0, 0.1, 0.3, 1.0);
    model4(&mut c, GL_LIGHT_MODEL_AMBIENT, 0.5, 0.5, 0.5, 1.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.3, 0.4, 1.0, 0.0);
    c.light_model_i(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE as GLint);
    for i in 0..16 {
        let back = i >= 8;
        let a = (f64::from(i % 8 - 4) * 15.0 * PI / 180.0) as f32;
        let s = if back { -1.0f32 } else { 1.0 };
        c.normal_3f(s * a.sin(), 0.0, s * a.cos());
        g.cell(&mut c, i % 4, i / 4, (0.0, 0.0, -3.0, 1.0), back);
    }
    c.finish();
}

#[test]
fn light_sepspec_saturation() {
    let mut c = begin("light_sepspec_saturation", 128, 64);
    sphere_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 1.3, 0.3, 0.2, 1.0);
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 0.7, 0.7, 0.7, 1.0);
    c.material_f(GL_FRONT, GL_SHININESS, 6.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 1.0, 1.0, 1.0, 0.0);
    c.viewport(0, 0, 64, 64);
    c.light_model_i(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR as GLint);
    sphere_at3(&mut c, 1.0);
    c.viewport(64, 0, 64, 64);
    c.light_model_i(
        GL_LIGHT_MODEL_COLOR_CONTROL,
        GL_SEPARATE_SPECULAR_COLOR as GLint,
    );
    sphere_at3(&mut c, 1.0);
    let mut cc = [0i32; 1];
    c.get_integerv(GL_LIGHT_MODEL_COLOR_CONTROL, &mut cc);
    c.print(format!("color control 0x{:04x}\n", cc[0]));
    c.finish();
}

/// The shared body of the light_cm_*_{front,fab} cases: untracked two-sided material, then tracked cells.
fn cm_case(name: &'static str, face: GLenum, mode: GLenum) {
    let mut c = begin(name, 64, 64);
    let g = lc::grid(&mut c, 4, 4, 16);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    c.light_model_i(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE as GLint);
    model4(&mut c, GL_LIGHT_MODEL_AMBIENT, 0.2, 0.2, 0.2, 1.0);
    light4(&mut c, GL_LIGHT0, GL_AMBIENT, 0.3, 0.3, 0.3, 1.0);
    light4(&mut c, GL_LIGHT0, GL_DIFFUSE, 0.5, 0.5, 0.5, 1.0);
    light4(&mut c, GL_LIGHT0, GL_SPECULAR, 0.6, 0.6, 0.6, 1.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 0.0, 1.0, 0.0);
    mat4(&mut c, GL_FRONT, GL_EMISSION, 0.05, 0.0, 0.0, 1.0);
    mat4(&mut c, GL_FRONT, GL_AMBIENT, 0.2, 0.1, 0.1, 1.0);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.4, 0.3, 0.3, 1.0);
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 0.3, 0.3, 0.2, 1.0);
    mat4(&mut c, GL_BACK, GL_EMISSION, 0.0, 0.0, 0.05, 1.0);
    mat4(&mut c, GL_BACK, GL_AMBIENT, 0.1, 0.1, 0.2, 1.0);
    mat4(&mut c, GL_BACK, GL_DIFFUSE, 0.3, 0.3, 0.4, 1.0);
    mat4(&mut c, GL_BACK, GL_SPECULAR, 0.2, 0.3, 0.3, 1.0);
    c.material_f(GL_FRONT_AND_BACK, GL_SHININESS, 10.0);
    lc::flush_material(&mut c);
    c.color_material(face, mode);
    c.enable(GL_COLOR_MATERIAL);
    const COL: [[f32; 4]; 8] = [
        [0.8, 0.0, 0.0, 1.0],
        [0.0, 0.8, 0.0, 1.0],
        [0.0, 0.0, 0.8, 1.0],
        [0.8, 0.8, 0.0, 1.0],
        [0.0, 0.8, 0.8, 1.0],
        [0.8, 0.0, 0.8, 1.0],
        [0.4, 0.4, 0.4, 1.0],
        [0.8, 0.4, 0.2, 1.0],
    ];
    for i in 0..16 {
        let back = i >= 8;
        let a = 0.35f32;
        let s = if back { -1.0f32 } else { 1.0 };
        c.normal_3f(s * a.sin(), 0.0, s * a.cos());
        g.cell_c(
            &mut c,
            i % 4,
            i / 4,
            (0.0, 0.0, -3.0, 1.0),
            back,
            Some(&COL[(i % 8) as usize]),
        );
    }
    // The C cases query GL_DIFFUSE when the tracked mode is GL_AMBIENT_AND_DIFFUSE, else the mode itself.
    let q = if mode == GL_AMBIENT_AND_DIFFUSE {
        GL_DIFFUSE
    } else {
        mode
    };
    let mut m = [0f32; 4];
    c.get_material_fv(GL_FRONT, q, &mut m);
    lc::print(&mut c, "front after draw", &m, 4);
    c.get_material_fv(GL_BACK, q, &mut m);
    lc::print(&mut c, "back after draw", &m, 4);
    c.finish();
}

#[test]
fn light_cm_diffuse_front() {
    cm_case("light_cm_diffuse_front", GL_FRONT, GL_DIFFUSE);
}

#[test]
fn light_cm_ambdiff_fab() {
    cm_case(
        "light_cm_ambdiff_fab",
        GL_FRONT_AND_BACK,
        GL_AMBIENT_AND_DIFFUSE,
    );
}

#[test]
fn light_normal_normalize_scaled() {
    let mut c = begin("light_normal_normalize_scaled", 64, 64);
    sphere_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.5, 0.7, 0.4, 1.0);
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 0.5, 0.5, 0.5, 1.0);
    c.material_f(GL_FRONT, GL_SHININESS, 10.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, -1.0, 1.0, 1.0, 0.0);
    c.enable(GL_NORMALIZE);
    c.translate_f(0.0, 0.0, -3.0);
    c.scale_f(2.0, 2.0, 2.0);
    lc::sphere(&mut c, 0.5);
    c.finish();
}

#[test]
fn light_normal_rescale_nonuniform() {
    let mut c = begin("light_normal_rescale_nonuniform", 64, 64);
    sphere_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.5, 0.7, 0.4, 1.0);
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 0.5, 0.5, 0.5, 1.0);
    c.material_f(GL_FRONT, GL_SHININESS, 10.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, -1.0, 1.0, 1.0, 0.0);
    c.enable(GL_RESCALE_NORMAL);
    c.translate_f(0.0, 0.0, -3.0);
    c.scale_f(1.0, 1.0, 0.5);
    lc::sphere(&mut c, 1.0);
    c.finish();
}

#[test]
fn light_shininess128() {
    let mut c = begin("light_shininess128", 64, 64);
    sphere_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.3, 0.4, 1.0, 0.0);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.2, 0.2, 0.6, 1.0);
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 1.0, 1.0, 1.0, 1.0);
    c.material_f(GL_FRONT, GL_SHININESS, 128.0);
    sphere_at3(&mut c, 1.0);
    c.finish();
}

#[test]
fn light_eight_lights() {
    let mut c = begin("light_eight_lights", 64, 64);
    sphere_view(&mut c);
    c.enable(GL_LIGHTING);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.8, 0.8, 0.8, 1.0);
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 0.4, 0.4, 0.4, 1.0);
    c.material_f(GL_FRONT, GL_SHININESS, 30.0);
    let mut max = [0i32; 1];
    c.get_integerv(GL_MAX_LIGHTS, &mut max);
    c.print(format!("max lights {}\n", max[0]));
    for i in 0..8u32 {
        let l = GL_LIGHT0 + i;
        let a = (f64::from(i) * PI / 4.0) as f32;
        let r = if i & 1 != 0 { 0.5f32 } else { 0.1 };
        let gg = if i & 2 != 0 { 0.5f32 } else { 0.1 };
        let b = if i & 4 != 0 { 0.5f32 } else { 0.1 };
        light4(&mut c, l, GL_DIFFUSE, r, gg, b, 1.0);
        light4(&mut c, l, GL_SPECULAR, r, gg, b, 1.0);
        if i % 2 != 0 {
            light4(
                &mut c,
                l,
                GL_POSITION,
                2.0 * a.cos(),
                2.0 * a.sin(),
                -2.0,
                1.0,
            );
        } else {
            light4(&mut c, l, GL_POSITION, a.cos(), a.sin(), 0.7, 0.0);
        }
        if i == 3 {
            light4(&mut c, l, GL_SPOT_DIRECTION, -a.cos(), -a.sin(), -1.0, 0.0);
            c.light_f(l, GL_SPOT_CUTOFF, 30.0);
        }
        if i == 5 {
            c.light_f(l, GL_LINEAR_ATTENUATION, 0.5);
        }
        c.enable(l);
    }
    sphere_at3(&mut c, 1.0);
    c.finish();
}

#[test]
fn light_local_viewer_on() {
    let mut c = begin("light_local_viewer_on", 64, 64);
    sphere_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.3, 0.3, 0.5, 1.0);
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 0.9, 0.9, 0.9, 1.0);
    c.material_f(GL_FRONT, GL_SHININESS, 24.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 0.0, 1.0, 0.0);
    c.light_model_i(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE as GLint);
    c.translate_f(0.6, 0.0, 0.0);
    sphere_at3(&mut c, 0.7);
    c.finish();
}

#[test]
fn light_pos_set_after_view() {
    let mut c = begin("light_pos_set_after_view", 64, 64);
    sphere_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.9, 0.8, 0.6, 1.0);
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 0.6, 0.6, 0.6, 1.0);
    c.material_f(GL_FRONT, GL_SHININESS, 16.0);
    c.translate_f(0.0, 0.0, -3.0);
    c.rotate_f(70.0, 0.0, 1.0, 0.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 1.0, 1.0, 1.0, 0.0);
    lc::sphere(&mut c, 1.0);
    c.finish();
}

#[test]
fn light_get_position_transformed() {
    let mut c = begin("light_get_position_transformed", 16, 16);
    let mut v = [0f32; 4];
    c.matrix_mode(GL_MODELVIEW);
    c.load_identity();
    c.translate_f(1.0, 2.0, 3.0);
    c.scale_f(2.0, 2.0, 2.0);
    light4(&mut c, GL_LIGHT1, GL_POSITION, 1.0, 1.0, 1.0, 1.0);
    c.get_light_fv(GL_LIGHT1, GL_POSITION, &mut v);
    lc::print(&mut c, "(1,1,1,1)", &v, 4);
    light4(&mut c, GL_LIGHT2, GL_POSITION, 1.0, 0.0, 0.0, 2.0);
    c.get_light_fv(GL_LIGHT2, GL_POSITION, &mut v);
    lc::print(&mut c, "(1,0,0,2)", &v, 4);
    light4(&mut c, GL_LIGHT3, GL_POSITION, 0.0, 0.0, 2.0, 0.0);
    c.get_light_fv(GL_LIGHT3, GL_POSITION, &mut v);
    lc::print(&mut c, "(0,0,2,0)", &v, 4);
    c.load_identity();
    c.get_light_fv(GL_LIGHT1, GL_POSITION, &mut v);
    lc::print(&mut c, "(1,1,1,1) after glLoadIdentity", &v, 4);
    c.rotate_f(90.0, 0.0, 0.0, 1.0);
    c.translate_f(0.0, 0.0, -5.0);
    light4(&mut c, GL_LIGHT4, GL_POSITION, 1.0, 2.0, 3.0, 1.0);
    c.get_light_fv(GL_LIGHT4, GL_POSITION, &mut v);
    lc::print(&mut c, "RotZ(90)·T(0,0,-5): (1,2,3,1)", &v, 4);
    light4(&mut c, GL_LIGHT5, GL_POSITION, 1.0, 2.0, 3.0, 0.0);
    c.get_light_fv(GL_LIGHT5, GL_POSITION, &mut v);
    lc::print(&mut c, "RotZ(90)·T(0,0,-5): (1,2,3,0)", &v, 4);
    c.load_identity();
    let m: [f32; 16] = [
        1.0, 0.0, 0.0, 0.5, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
    ];
    c.load_matrix_f(&m);
    light4(&mut c, GL_LIGHT6, GL_POSITION, 2.0, 1.0, 1.0, 1.0);
    c.get_light_fv(GL_LIGHT6, GL_POSITION, &mut v);
    lc::print(&mut c, "projective MV: (2,1,1,1)", &v, 4);
    c.load_identity();
    c.errors("queries");
    let mut g = lc::grid(&mut c, 1, 1, 16);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    g.prepare_identity();
    c.load_identity();
    g.cell(&mut c, 0, 0, (0.0, 0.0, -3.0, 1.0), false);
    c.finish();
}

#[test]
fn light_get_spot_direction_transformed() {
    let mut c = begin("light_get_spot_direction_transformed", 16, 16);
    let mut v = [0f32; 4];
    c.matrix_mode(GL_MODELVIEW);
    c.load_identity();
    c.scale_f(2.0, 2.0, 2.0);
    light4(&mut c, GL_LIGHT1, GL_SPOT_DIRECTION, 0.0, 0.0, -1.0, 0.0);
    c.get_light_fv(GL_LIGHT1, GL_SPOT_DIRECTION, &mut v);
    lc::print(&mut c, "S(2)", &v, 3);
    c.load_identity();
    c.rotate_f(90.0, 0.0, 1.0, 0.0);
    light4(&mut c, GL_LIGHT2, GL_SPOT_DIRECTION, 0.0, 0.0, -1.0, 0.0);
    c.get_light_fv(GL_LIGHT2, GL_SPOT_DIRECTION, &mut v);
    lc::print(&mut c, "RotY(90)", &v, 3);
    c.load_identity();
    c.translate_f(4.0, 5.0, 6.0);
    light4(&mut c, GL_LIGHT3, GL_SPOT_DIRECTION, 1.0, 2.0, 3.0, 0.0);
    c.get_light_fv(GL_LIGHT3, GL_SPOT_DIRECTION, &mut v);
    lc::print(&mut c, "T(4,5,6)", &v, 3);
    c.load_identity();
    c.scale_f(1.0, 3.0, 0.5);
    c.rotate_f(45.0, 1.0, 0.0, 0.0);
    light4(&mut c, GL_LIGHT4, GL_SPOT_DIRECTION, 0.0, 1.0, -1.0, 0.0);
    c.get_light_fv(GL_LIGHT4, GL_SPOT_DIRECTION, &mut v);
    lc::print(&mut c, "S(1,3,0.5)·RotX(45)", &v, 3);
    c.load_identity();
    light4(&mut c, GL_LIGHT5, GL_SPOT_DIRECTION, 0.0, 0.0, -7.0, 0.0);
    c.get_light_fv(GL_LIGHT5, GL_SPOT_DIRECTION, &mut v);
    lc::print(&mut c, "(0,0,-7) kept unnormalized", &v, 3);
    c.errors("queries");
    let mut g = lc::grid(&mut c, 1, 1, 16);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    g.prepare_identity();
    c.load_identity();
    g.cell(&mut c, 0, 0, (0.0, 0.0, -3.0, 1.0), false);
    c.finish();
}

#[test]
fn light_shininess0_directional() {
    let mut c = begin("light_shininess0_directional", 64, 64);
    let g = lc::grid(&mut c, 4, 4, 16);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 1.0, 0.0, 0.01, 0.0);
    light4(&mut c, GL_LIGHT0, GL_SPECULAR, 0.9, 0.6, 0.3, 1.0);
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 1.0, 1.0, 1.0, 1.0);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.0, 0.2, 0.4, 1.0);
    c.material_f(GL_FRONT, GL_SHININESS, 0.0);
    for i in 0..16 {
        let a = (PI * f64::from(i - 5) / 10.0) as f32;
        g.cell_n(&mut c, i % 4, i / 4, a.cos(), 0.0, -a.sin());
    }
    c.finish();
}

#[test]
fn light_twoside_flat_provoking() {
    let mut c = begin("light_twoside_flat_provoking", 64, 64);
    let g = lc::grid(&mut c, 4, 4, 16);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.9, 0.5, 0.2, 1.0);
    mat4(&mut c, GL_FRONT, GL_AMBIENT, 0.3, 0.1, 0.0, 1.0);
    mat4(&mut c, GL_BACK, GL_DIFFUSE, 0.2, 0.6, 0.9, 1.0);
    mat4(&mut c, GL_BACK, GL_AMBIENT, 0.0, 0.1, 0.3, 1.0);
    model4(&mut c, GL_LIGHT_MODEL_AMBIENT, 0.5, 0.5, 0.5, 1.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.3, 0.4, 1.0, 0.0);
    c.light_model_i(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE as GLint);
    for i in 0..16 {
        let back = i & 1 != 0;
        let a = (f64::from(i / 2) * 11.0 * PI / 180.0) as f32;
        let s = if back { -1.0f32 } else { 1.0 };
        let nc = [0.0, 0.0, -s];
        let np = [s * a.sin(), 0.0, s * a.cos()];
        g.cell_nn(&mut c, i % 4, i / 4, (0.0, 0.0, -3.0, 1.0), back, &nc, &np);
    }
    c.finish();
}

#[test]
fn light_get_defaults_light0() {
    let mut c = begin("light_get_defaults_light0", 16, 16);
    let mut v = [0f32; 4];
    let mut iv = [0i32; 4];
    let q: [(GLenum, &str, usize); 10] = [
        (GL_AMBIENT, "ambient", 4),
        (GL_DIFFUSE, "diffuse", 4),
        (GL_SPECULAR, "specular", 4),
        (GL_POSITION, "position", 4),
        (GL_SPOT_DIRECTION, "spot direction", 3),
        (GL_SPOT_EXPONENT, "spot exponent", 1),
        (GL_SPOT_CUTOFF, "spot cutoff", 1),
        (GL_CONSTANT_ATTENUATION, "kc", 1),
        (GL_LINEAR_ATTENUATION, "kl", 1),
        (GL_QUADRATIC_ATTENUATION, "kq", 1),
    ];
    for (p, n, k) in q {
        c.get_light_fv(GL_LIGHT0, p, &mut v);
        lc::print(&mut c, n, &v, k);
        c.get_light_iv(GL_LIGHT0, p, &mut iv);
        if p == GL_POSITION || k == 1 || p == GL_SPOT_DIRECTION {
            lc::printi(&mut c, n, &iv, k);
        }
    }
    let on = c.is_enabled(GL_LIGHT0);
    c.print(format!("light0 enabled {on}\n"));
    c.errors("queries");
    let mut g = lc::grid(&mut c, 1, 1, 16);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    g.prepare_identity();
    c.load_identity();
    g.cell(&mut c, 0, 0, (0.0, 0.0, -3.0, 1.0), false);
    c.finish();
}

#[test]
fn light_get_lightiv_truncation() {
    let mut c = begin("light_get_lightiv_truncation", 16, 16);
    let mut v = [0f32; 4];
    let mut iv = [0i32; 4];
    light4(&mut c, GL_LIGHT0, GL_POSITION, 1.7, -2.7, 3.5, 1.0);
    c.get_light_iv(GL_LIGHT0, GL_POSITION, &mut iv);
    lc::printi(&mut c, "position (1.7,-2.7,3.5,1)", &iv, 4);
    light4(&mut c, GL_LIGHT0, GL_SPOT_DIRECTION, 0.9, -0.9, -1.99, 0.0);
    c.get_light_iv(GL_LIGHT0, GL_SPOT_DIRECTION, &mut iv);
    lc::printi(&mut c, "spot direction (0.9,-0.9,-1.99)", &iv, 3);
    c.light_f(GL_LIGHT0, GL_SPOT_CUTOFF, 45.9);
    c.get_light_iv(GL_LIGHT0, GL_SPOT_CUTOFF, &mut iv);
    lc::printi(&mut c, "cutoff 45.9", &iv, 1);
    c.light_f(GL_LIGHT0, GL_SPOT_EXPONENT, 3.99);
    c.get_light_iv(GL_LIGHT0, GL_SPOT_EXPONENT, &mut iv);
    lc::printi(&mut c, "exponent 3.99", &iv, 1);
    c.light_f(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.75);
    c.get_light_iv(GL_LIGHT0, GL_CONSTANT_ATTENUATION, &mut iv);
    lc::printi(&mut c, "kc 0.75", &iv, 1);
    c.light_f(GL_LIGHT0, GL_LINEAR_ATTENUATION, 2.5);
    c.get_light_iv(GL_LIGHT0, GL_LINEAR_ATTENUATION, &mut iv);
    lc::printi(&mut c, "kl 2.5", &iv, 1);
    c.light_iv(GL_LIGHT0, GL_POSITION, &[3, -4, 5, 1]);
    c.get_light_fv(GL_LIGHT0, GL_POSITION, &mut v);
    lc::print(&mut c, "glLightiv position (3,-4,5,1)", &v, 4);
    c.light_i(GL_LIGHT0, GL_SPOT_CUTOFF, 30);
    c.get_light_fv(GL_LIGHT0, GL_SPOT_CUTOFF, &mut v);
    lc::print(&mut c, "glLighti cutoff 30", &v, 1);
    c.light_i(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 2);
    c.get_light_fv(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, &mut v);
    lc::print(&mut c, "glLighti kq 2", &v, 1);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 0.0, 1.0, 0.0);
    c.light_f(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0);
    c.light_f(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1.0);
    c.light_f(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.0);
    c.light_f(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.0);
    c.errors("queries");
    let mut g = lc::grid(&mut c, 1, 1, 16);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    g.prepare_identity();
    c.load_identity();
    g.cell(&mut c, 0, 0, (0.0, 0.0, -3.0, 1.0), false);
    c.finish();
}

#[test]
fn light_normal_byte() {
    let mut c = begin("light_normal_byte", 64, 64);
    let g = lc::grid(&mut c, 4, 4, 16);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    let mut n = [0f32; 4];
    let line = |label: &str, n: &[f32; 4]| {
        format!(
            "{label}: {:.6} {:.6} {:.6}\n",
            f64::from(n[0]),
            f64::from(n[1]),
            f64::from(n[2])
        )
    };
    c.normal_3b(0, 0, 127);
    c.get_floatv(GL_CURRENT_NORMAL, &mut n);
    c.print(line("normal3b(0,0,127)", &n));
    c.normal_3b(-128, 64, 0);
    c.get_floatv(GL_CURRENT_NORMAL, &mut n);
    c.print(line("normal3b(-128,64,0)", &n));
    c.normal_3s(0, 0, 32767);
    c.get_floatv(GL_CURRENT_NORMAL, &mut n);
    c.print(line("normal3s(0,0,32767)", &n));
    light4(&mut c, GL_LIGHT0, GL_POSITION, 1.0, 0.0, 0.0, 0.0);
    for i in 0..16 {
        let b = (i * 8 - 64) as i8;
        c.normal_3b(b, 0, 100);
        g.cell(&mut c, i % 4, i / 4, (0.0, 0.0, -3.0, 1.0), false);
    }
    c.finish();
}

#[test]
fn light_glu_sphere() {
    let mut c = begin("light_glu_sphere", 64, 64);
    sphere_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.7, 0.5, 0.3, 1.0);
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 0.8, 0.8, 0.8, 1.0);
    c.material_f(GL_FRONT, GL_SHININESS, 25.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, -2.0, 2.0, 1.0, 1.0);
    // gluNewQuadric: client-side state only.
    c.translate_f(0.0, 0.0, -3.0);
    c.rotate_f(-70.0, 1.0, 0.0, 0.0);
    super::glu::sphere(&mut c, 1.0, 20, 14);
    c.finish();
}

/// The remaining light_cm_<mode>_<face> cases (same body as light_cm_diffuse_front).
macro_rules! cm_cases {
    ($($name:ident: $face:expr, $mode:expr;)+) => {
        $(
            #[test]
            fn $name() {
                cm_case(stringify!($name), $face, $mode);
            }
        )+
    };
}

cm_cases! {
    light_cm_ambdiff_front: GL_FRONT, GL_AMBIENT_AND_DIFFUSE;
    light_cm_ambient_fab: GL_FRONT_AND_BACK, GL_AMBIENT;
    light_cm_ambient_front: GL_FRONT, GL_AMBIENT;
    light_cm_diffuse_fab: GL_FRONT_AND_BACK, GL_DIFFUSE;
    light_cm_emission_fab: GL_FRONT_AND_BACK, GL_EMISSION;
    light_cm_emission_front: GL_FRONT, GL_EMISSION;
    light_cm_specular_fab: GL_FRONT_AND_BACK, GL_SPECULAR;
    light_cm_specular_front: GL_FRONT, GL_SPECULAR;
}

#[test]
fn light_scene_ambient_default() {
    let mut c = begin("light_scene_ambient_default", 64, 64);
    sphere_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    sphere_at3(&mut c, 1.0);
    c.finish();
}

#[test]
fn light_no_lights_enabled() {
    let mut c = begin("light_no_lights_enabled", 64, 64);
    sphere_view(&mut c);
    c.enable(GL_LIGHTING);
    c.color_4f(1.0, 0.0, 0.0, 1.0);
    model4(&mut c, GL_LIGHT_MODEL_AMBIENT, 0.2, 0.6, 1.0, 1.0);
    mat4(&mut c, GL_FRONT, GL_AMBIENT, 1.0, 1.0, 0.5, 1.0);
    sphere_at3(&mut c, 1.0);
    c.finish();
}

/// The body shared by the positional/directional sphere cases: black material, diffuse (0.9,0.8,0.6),
/// specular 0.6, shininess 16, LIGHT0 at `pos`, the unit sphere at (0,0,-3).
fn pos_case(name: &'static str, pos: [f32; 4]) {
    let mut c = warm_setup(name);
    light4(
        &mut c,
        GL_LIGHT0,
        GL_POSITION,
        pos[0],
        pos[1],
        pos[2],
        pos[3],
    );
    sphere_at3(&mut c, 1.0);
    c.finish();
}

#[test]
fn light_directional_w0() {
    pos_case("light_directional_w0", [0.8, 0.8, 1.8, 0.0]);
}

#[test]
fn light_positional_negative_w() {
    pos_case("light_positional_negative_w", [-0.8, -0.8, 1.2, -1.0]);
}

#[test]
fn light_positional_w1() {
    pos_case("light_positional_w1", [0.8, 0.8, -1.2, 1.0]);
}

/// The body shared by the normal-processing sphere cases: black material, diffuse (0.5,0.7,0.4),
/// specular 0.5, shininess 10, directional LIGHT0 from (-1,1,1).
fn normal_case_setup(name: &'static str) -> super::harness::Case {
    let mut c = begin(name, 64, 64);
    sphere_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.5, 0.7, 0.4, 1.0);
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 0.5, 0.5, 0.5, 1.0);
    c.material_f(GL_FRONT, GL_SHININESS, 10.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, -1.0, 1.0, 1.0, 0.0);
    c
}

#[test]
fn light_flat_sphere() {
    let mut c = normal_case_setup("light_flat_sphere");
    c.shade_model(GL_FLAT);
    sphere_at3(&mut c, 1.0);
    c.finish();
}

#[test]
fn light_smooth_sphere() {
    let mut c = normal_case_setup("light_smooth_sphere");
    c.shade_model(GL_SMOOTH);
    sphere_at3(&mut c, 1.0);
    c.finish();
}

#[test]
fn light_normal_long() {
    let mut c = normal_case_setup("light_normal_long");
    c.translate_f(0.0, 0.0, -3.0);
    lc::sphere_ns(&mut c, 1.0, 1.6);
    c.finish();
}

#[test]
fn light_normal_short() {
    let mut c = normal_case_setup("light_normal_short");
    c.translate_f(0.0, 0.0, -3.0);
    lc::sphere_ns(&mut c, 1.0, 0.5);
    c.finish();
}

#[test]
fn light_local_viewer_positional() {
    let mut c = begin("light_local_viewer_positional", 64, 64);
    sphere_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.3, 0.3, 0.5, 1.0);
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 0.9, 0.9, 0.9, 1.0);
    c.material_f(GL_FRONT, GL_SHININESS, 24.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, -1.5, 1.0, -1.0, 1.0);
    c.light_model_i(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE as GLint);
    sphere_at3(&mut c, 1.0);
    c.finish();
}

#[test]
fn light_off_ignores_material() {
    let mut c = begin("light_off_ignores_material", 64, 32);
    let g = lc::grid(&mut c, 2, 1, 32);
    c.enable(GL_LIGHT0);
    mat4(&mut c, GL_FRONT, GL_EMISSION, 0.5, 0.0, 0.0, 1.0);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.0, 0.5, 0.0, 1.0);
    c.color_4f(0.2, 0.3, 0.9, 1.0);
    c.enable(GL_LIGHTING);
    g.cell(&mut c, 0, 0, (0.0, 0.0, -3.0, 1.0), false);
    c.disable(GL_LIGHTING);
    g.cell(&mut c, 1, 0, (0.0, 0.0, -3.0, 1.0), false);
    let on = c.is_enabled(GL_LIGHTING);
    c.print(format!("lighting enabled {on}\n"));
    c.finish();
}

/// sphere_view, LIGHTING and LIGHT0 on, black material with diffuse (0.9,0.8,0.6), specular 0.6 and
/// shininess 16: the opening of the light-position cases.
fn warm_setup(name: &'static str) -> super::harness::Case {
    let mut c = begin(name, 64, 64);
    sphere_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.9, 0.8, 0.6, 1.0);
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 0.6, 0.6, 0.6, 1.0);
    c.material_f(GL_FRONT, GL_SHININESS, 16.0);
    c
}

#[test]
fn light_cm_alpha_follows_colour() {
    let mut c = begin("light_cm_alpha_follows_colour", 64, 64);
    let g = lc::grid(&mut c, 4, 4, 16);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    lc::flush_material(&mut c);
    c.color_material(GL_FRONT_AND_BACK, GL_DIFFUSE);
    c.enable(GL_COLOR_MATERIAL);
    for i in 0..16 {
        let fi = i as f32;
        let col = [0.2 + 0.05 * fi, 0.6, 0.9 - 0.05 * fi, fi / 15.0];
        c.normal_3f(0.0, 0.0, 1.0);
        g.cell_c(
            &mut c,
            i % 4,
            i / 4,
            (0.0, 0.0, -3.0, 1.0),
            false,
            Some(&col),
        );
    }
    c.finish();
}

#[test]
fn light_local_viewer_off() {
    let mut c = begin("light_local_viewer_off", 64, 64);
    sphere_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.3, 0.3, 0.5, 1.0);
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 0.9, 0.9, 0.9, 1.0);
    c.material_f(GL_FRONT, GL_SHININESS, 24.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 0.0, 1.0, 0.0);
    c.light_model_i(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE as GLint);
    c.translate_f(0.6, 0.0, 0.0);
    sphere_at3(&mut c, 0.7);
    c.finish();
}

#[test]
fn light_negative_light() {
    let mut c = begin("light_negative_light", 64, 64);
    sphere_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    c.enable(GL_LIGHT1);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 1.0, 1.0, 1.0, 1.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 0.0, 1.0, 0.0);
    light4(&mut c, GL_LIGHT0, GL_DIFFUSE, 0.9, 0.8, 0.6, 1.0);
    light4(&mut c, GL_LIGHT1, GL_POSITION, 1.0, 1.0, 0.2, 0.0);
    light4(&mut c, GL_LIGHT1, GL_DIFFUSE, -0.5, -0.8, 0.2, 1.0);
    sphere_at3(&mut c, 1.0);
    c.finish();
}

/// normal_case_setup, then (optionally) a normal-processing cap, T(0,0,-3), a scale, lc_sphere(r).
fn scaled_sphere_case(name: &'static str, cap: Option<GLenum>, s: [f32; 3], r: f32) {
    let mut c = normal_case_setup(name);
    if let Some(cap) = cap {
        c.enable(cap);
    }
    c.translate_f(0.0, 0.0, -3.0);
    c.scale_f(s[0], s[1], s[2]);
    lc::sphere(&mut c, r);
    c.finish();
}

#[test]
fn light_normal_neither_nonuniform() {
    scaled_sphere_case(
        "light_normal_neither_nonuniform",
        None,
        [1.4, 0.7, 1.0],
        0.8,
    );
}

#[test]
fn light_normal_neither_scaled() {
    scaled_sphere_case("light_normal_neither_scaled", None, [2.0, 2.0, 2.0], 0.5);
}

#[test]
fn light_normal_normalize_nonuniform() {
    scaled_sphere_case(
        "light_normal_normalize_nonuniform",
        Some(GL_NORMALIZE),
        [1.4, 0.7, 1.0],
        0.8,
    );
}

#[test]
fn light_normal_rescale_scaled() {
    scaled_sphere_case(
        "light_normal_rescale_scaled",
        Some(GL_RESCALE_NORMAL),
        [2.0, 2.0, 2.0],
        0.5,
    );
}

#[test]
fn light_normal_normalize_unnormalized() {
    let mut c = normal_case_setup("light_normal_normalize_unnormalized");
    c.enable(GL_NORMALIZE);
    c.translate_f(0.0, 0.0, -3.0);
    lc::sphere_ns(&mut c, 1.0, 3.0);
    c.finish();
}

#[test]
fn light_normal_rotation() {
    let mut c = normal_case_setup("light_normal_rotation");
    c.translate_f(0.0, 0.0, -3.0);
    c.rotate_f(60.0, 1.0, 0.0, 0.0);
    c.rotate_f(30.0, 0.0, 0.0, 1.0);
    lc::sphere(&mut c, 1.0);
    c.finish();
}

#[test]
fn light_pos_set_before_view() {
    let mut c = warm_setup("light_pos_set_before_view");
    light4(&mut c, GL_LIGHT0, GL_POSITION, 1.0, 1.0, 1.0, 0.0);
    c.translate_f(0.0, 0.0, -3.0);
    c.rotate_f(70.0, 0.0, 1.0, 0.0);
    lc::sphere(&mut c, 1.0);
    c.finish();
}

#[test]
fn light_pos_translation() {
    let mut c = warm_setup("light_pos_translation");
    c.translate_f(-1.5, 0.5, -2.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 0.0, 0.0, 1.0);
    c.load_identity();
    sphere_at3(&mut c, 1.0);
    c.finish();
}

#[test]
fn light_positional_inside_sphere() {
    let mut c = warm_setup("light_positional_inside_sphere");
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 0.0, -3.0, 1.0);
    light4(&mut c, GL_LIGHT0, GL_AMBIENT, 0.3, 0.2, 0.1, 1.0);
    mat4(&mut c, GL_FRONT, GL_AMBIENT, 1.0, 1.0, 1.0, 1.0);
    sphere_at3(&mut c, 1.0);
    c.finish();
}

#[test]
fn light_shininess0_spot_quirk() {
    let mut c = begin("light_shininess0_spot_quirk", 64, 64);
    sphere_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 0.0, 0.0, 1.0);
    light4(&mut c, GL_LIGHT0, GL_SPOT_DIRECTION, 0.0, 0.0, -1.0, 0.0);
    c.light_f(GL_LIGHT0, GL_SPOT_CUTOFF, 60.0);
    light4(&mut c, GL_LIGHT0, GL_SPECULAR, 0.9, 0.9, 0.4, 1.0);
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 1.0, 1.0, 1.0, 1.0);
    c.material_f(GL_FRONT, GL_SHININESS, 0.0);
    sphere_at3(&mut c, 1.0);
    c.finish();
}

#[test]
fn light_shininess_fractional() {
    let mut c = begin("light_shininess_fractional", 64, 64);
    let g = lc::grid(&mut c, 4, 4, 16);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 1.0, 1.0, 1.0, 1.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 0.0, 1.0, 0.0);
    for i in 0..16 {
        c.material_f(GL_FRONT, GL_SHININESS, 0.25 * (i + 1) as f32);
        c.normal_3f(0.8, 0.0, 0.6);
        g.cell(&mut c, i % 4, i / 4, (0.0, 0.0, -3.0, 1.0), false);
    }
    c.finish();
}

#[test]
fn light_shininess_ramp() {
    const S: [f32; 16] = [
        1.0, 2.0, 3.0, 5.0, 8.0, 12.0, 16.0, 24.0, 32.0, 40.0, 50.0, 64.0, 80.0, 96.0, 112.0, 128.0,
    ];
    let mut c = begin("light_shininess_ramp", 64, 64);
    let g = lc::grid(&mut c, 4, 4, 16);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 0.0, 1.0, 0.0);
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 1.0, 1.0, 1.0, 1.0);
    for (i, &s) in S.iter().enumerate() {
        let i = i as i32;
        c.material_f(GL_FRONT, GL_SHININESS, s);
        g.cell_n(&mut c, i % 4, i / 4, 0.42262, 0.0, 0.90631);
    }
    c.finish();
}

#[test]
fn light_atten_ambient() {
    let mut c = begin("light_atten_ambient", 64, 64);
    let mut g = lc::grid(&mut c, 4, 4, 16);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_AMBIENT, 1.0, 1.0, 1.0, 1.0);
    light4(&mut c, GL_LIGHT0, GL_AMBIENT, 0.9, 0.5, 0.7, 1.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 0.0, 0.0, 1.0);
    c.light_f(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.2);
    c.light_f(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.3);
    g.prepare(&mut c);
    c.normal_3f(0.0, 0.0, -1.0);
    for i in 0..16 {
        g.cell(
            &mut c,
            i % 4,
            i / 4,
            (0.0, 0.0, -(0.5f32 + 0.6 * i as f32), 1.0),
            false,
        );
    }
    c.finish();
}

#[test]
fn light_pos_rotation_positional() {
    let mut c = warm_setup("light_pos_rotation_positional");
    c.translate_f(0.0, 0.0, -3.0);
    c.rotate_f(120.0, 0.0, 0.0, 1.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 1.5, 0.0, 1.0, 1.0);
    c.load_identity();
    sphere_at3(&mut c, 1.0);
    c.finish();
}

#[test]
fn light_pos_scale() {
    let mut c = warm_setup("light_pos_scale");
    c.translate_f(0.0, 0.0, -3.0);
    c.scale_f(0.5, 0.5, 0.5);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 2.4, 2.4, 3.0, 1.0);
    c.load_identity();
    sphere_at3(&mut c, 1.0);
    c.finish();
}

#[test]
fn light_positional_w2() {
    let mut c = warm_setup("light_positional_w2");
    light4(&mut c, GL_LIGHT0, GL_POSITION, 1.6, 1.6, -2.4, 2.0);
    let mut p = [0f32; 4];
    c.get_light_fv(GL_LIGHT0, GL_POSITION, &mut p);
    lc::print(&mut c, "position", &p, 4);
    sphere_at3(&mut c, 1.0);
    c.finish();
}

#[test]
fn light_spot_cutoff180_no_spot() {
    let mut c = warm_setup("light_spot_cutoff180_no_spot");
    light4(&mut c, GL_LIGHT0, GL_POSITION, -1.0, 1.0, 0.0, 1.0);
    light4(&mut c, GL_LIGHT0, GL_SPOT_DIRECTION, 1.0, 0.0, 0.0, 0.0);
    c.light_f(GL_LIGHT0, GL_SPOT_EXPONENT, 100.0);
    c.light_f(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0);
    sphere_at3(&mut c, 1.0);
    c.finish();
}

#[test]
fn light_spot_exponent_sphere() {
    let mut c = warm_setup("light_spot_exponent_sphere");
    light4(&mut c, GL_LIGHT0, GL_POSITION, 2.0, 2.0, 0.0, 1.0);
    light4(&mut c, GL_LIGHT0, GL_SPOT_DIRECTION, -2.0, -2.0, -2.6, 0.0);
    c.light_f(GL_LIGHT0, GL_SPOT_CUTOFF, 40.0);
    c.light_f(GL_LIGHT0, GL_SPOT_EXPONENT, 40.0);
    sphere_at3(&mut c, 1.0);
    c.finish();
}

#[test]
fn light_all_terms() {
    let mut c = begin("light_all_terms", 64, 64);
    sphere_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    model4(&mut c, GL_LIGHT_MODEL_AMBIENT, 0.1, 0.1, 0.3, 1.0);
    mat4(&mut c, GL_FRONT, GL_EMISSION, 0.1, 0.0, 0.0, 1.0);
    mat4(&mut c, GL_FRONT, GL_AMBIENT, 0.5, 0.5, 0.5, 1.0);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.2, 0.7, 0.3, 1.0);
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 0.8, 0.8, 0.8, 1.0);
    c.material_f(GL_FRONT, GL_SHININESS, 30.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, -2.0, 2.0, 1.0, 1.0);
    light4(&mut c, GL_LIGHT0, GL_AMBIENT, 0.2, 0.1, 0.0, 1.0);
    c.light_f(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.1);
    sphere_at3(&mut c, 1.0);
    c.finish();
}

#[test]
fn light_directional_unnormalized() {
    let mut c = warm_setup("light_directional_unnormalized");
    c.viewport(0, 0, 32, 64);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 9.0, 9.0, 0.0);
    sphere_at3(&mut c, 1.0);
    c.viewport(32, 0, 32, 64);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 1.0, 1.0, 0.0);
    sphere_at3(&mut c, 1.0);
    c.finish();
}

#[test]
fn light_normal_default() {
    let mut c = begin("light_normal_default", 64, 64);
    let g = lc::grid(&mut c, 4, 4, 16);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    let mut n = [0f32; 4];
    c.get_floatv(GL_CURRENT_NORMAL, &mut n);
    lc::print(&mut c, "current normal", &n, 3);
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 0.5, 0.5, 0.5, 1.0);
    c.material_f(GL_FRONT, GL_SHININESS, 4.0);
    for i in 0..16 {
        let a = (f64::from(i) * PI / 24.0) as f32;
        light4(&mut c, GL_LIGHT0, GL_POSITION, a.sin(), 0.0, a.cos(), 0.0);
        g.cell(&mut c, i % 4, i / 4, (0.0, 0.0, -3.0, 1.0), false);
    }
    c.finish();
}

#[test]
fn light_normal_normalize_beats_rescale() {
    let mut c = normal_case_setup("light_normal_normalize_beats_rescale");
    c.enable(GL_NORMALIZE);
    c.enable(GL_RESCALE_NORMAL);
    c.translate_f(0.0, 0.0, -3.0);
    c.scale_f(1.0, 1.0, 0.5);
    lc::sphere(&mut c, 1.0);
    c.finish();
}

#[test]
fn light_pos_push_pop() {
    let mut c = warm_setup("light_pos_push_pop");
    c.push_matrix();
    c.translate_f(0.0, 0.0, -3.0);
    c.rotate_f(-60.0, 1.0, 0.0, 0.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 0.0, 2.0, 1.0);
    c.pop_matrix();
    sphere_at3(&mut c, 1.0);
    c.finish();
}

#[test]
fn light_spot_cutoff90_sphere() {
    let mut c = warm_setup("light_spot_cutoff90_sphere");
    light4(&mut c, GL_LIGHT0, GL_POSITION, 1.6, 0.0, -2.0, 1.0);
    light4(&mut c, GL_LIGHT0, GL_SPOT_DIRECTION, 0.0, 1.0, 0.0, 0.0);
    c.light_f(GL_LIGHT0, GL_SPOT_CUTOFF, 90.0);
    light4(&mut c, GL_LIGHT0, GL_AMBIENT, 0.2, 0.2, 0.2, 1.0);
    mat4(&mut c, GL_FRONT, GL_AMBIENT, 0.4, 0.6, 1.0, 1.0);
    sphere_at3(&mut c, 1.0);
    c.finish();
}

#[test]
fn light_spot_with_attenuation() {
    let mut c = warm_setup("light_spot_with_attenuation");
    light4(&mut c, GL_LIGHT0, GL_POSITION, -1.5, 1.5, -1.0, 1.0);
    light4(&mut c, GL_LIGHT0, GL_SPOT_DIRECTION, 1.5, -1.5, -2.0, 0.0);
    c.light_f(GL_LIGHT0, GL_SPOT_CUTOFF, 35.0);
    c.light_f(GL_LIGHT0, GL_SPOT_EXPONENT, 8.0);
    c.light_f(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.4);
    sphere_at3(&mut c, 1.0);
    c.finish();
}

#[test]
fn light_twoside_back_alpha() {
    let mut c = begin("light_twoside_back_alpha", 64, 64);
    let g = lc::grid(&mut c, 4, 4, 16);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.8, 0.8, 0.2, 0.75);
    mat4(&mut c, GL_BACK, GL_DIFFUSE, 0.2, 0.8, 0.8, 0.25);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 0.0, 1.0, 0.0);
    c.light_model_i(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE as GLint);
    for i in 0..16 {
        let back = (i + i / 4) & 1 != 0;
        c.normal_3f(0.0, 0.0, if back { -1.0 } else { 1.0 });
        g.cell(&mut c, i % 4, i / 4, (0.0, 0.0, -3.0, 1.0), back);
    }
    c.finish();
}

#[test]
fn light_twoside_inside_view() {
    let mut c = begin("light_twoside_inside_view", 64, 64);
    sphere_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 1.0, 0.2, 0.2, 1.0);
    mat4(&mut c, GL_BACK, GL_DIFFUSE, 0.3, 0.9, 0.4, 1.0);
    mat4(&mut c, GL_BACK, GL_SPECULAR, 0.8, 0.8, 0.8, 1.0);
    c.material_f(GL_BACK, GL_SHININESS, 12.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.5, 0.5, -3.0, 1.0);
    c.light_model_i(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE as GLint);
    c.enable(GL_CULL_FACE);
    c.cull_face(GL_FRONT);
    sphere_at3(&mut c, 1.0);
    c.finish();
}

/// lc_grid(4,4,16), LIGHTING and LIGHT0 on, black material: the opening of most cell cases.
fn cells_setup(name: &'static str) -> (super::harness::Case, lc::Grid) {
    let mut c = begin(name, 64, 64);
    let g = lc::grid(&mut c, 4, 4, 16);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    black_material(&mut c);
    (c, g)
}

#[test]
fn light_atten_amplify() {
    let (mut c, mut g) = cells_setup("light_atten_amplify");
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 1.0, 0.8, 0.5, 1.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 0.0, 0.0, 1.0);
    g.prepare(&mut c);
    c.normal_3f(0.0, 0.0, 1.0);
    for i in 0..16 {
        let d = 1.0f32 + 0.5 * i as f32;
        mat4(
            &mut c,
            GL_FRONT,
            GL_DIFFUSE,
            0.05 * (i % 4 + 1) as f32,
            0.1,
            0.2,
            1.0,
        );
        c.light_f(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.25);
        g.cell(&mut c, i % 4, i / 4, (0.0, 0.0, -d, 1.0), false);
    }
    c.finish();
}

#[test]
fn light_atten_kc1_not_attenuated() {
    let (mut c, mut g) = cells_setup("light_atten_kc1_not_attenuated");
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 1.0, 0.8, 0.5, 1.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 0.0, 0.0, 1.0);
    g.prepare(&mut c);
    c.normal_3f(0.0, 0.0, 1.0);
    for i in 0..16 {
        let d = 1.0f32 + 3.0 * (i / 4) as f32;
        mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.6, 0.6, 0.6, 1.0);
        let kc = if (i % 4) < 2 { 1.0 } else { 0.8 };
        c.light_f(GL_LIGHT0, GL_CONSTANT_ATTENUATION, kc);
        g.cell(&mut c, i % 4, i / 4, (0.0, 0.0, -d, 1.0), false);
    }
    c.finish();
}

#[test]
fn light_eight_lights_cells() {
    let mut c = begin("light_eight_lights_cells", 64, 32);
    let g = lc::grid(&mut c, 4, 2, 16);
    c.enable(GL_LIGHTING);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 1.0, 1.0, 1.0, 1.0);
    for i in 0..8u32 {
        let l = GL_LIGHT0 + i;
        let (a, b, d) = (
            0.03 * (i + 1) as f32,
            0.11 * (i % 3) as f32,
            0.02 * (8 - i) as f32,
        );
        light4(&mut c, l, GL_DIFFUSE, a, b, d, 1.0);
        light4(&mut c, l, GL_POSITION, 0.0, 0.0, 1.0, 0.0);
    }
    c.normal_3f(0.0, 0.0, 1.0);
    for k in 0..8 {
        c.enable(GL_LIGHT0 + k as u32);
        g.cell(&mut c, k % 4, k / 4, (0.0, 0.0, -3.0, 1.0), false);
    }
    c.finish();
}

#[test]
fn light_half_vector_infinite() {
    let (mut c, mut g) = cells_setup("light_half_vector_infinite");
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 1.0, 1.0, 1.0, 1.0);
    c.material_f(GL_FRONT, GL_SHININESS, 30.0);
    g.prepare(&mut c);
    for i in 0..16 {
        let a = ((f64::from(i % 8) * 6.0) * PI / 180.0) as f32;
        light4(
            &mut c,
            GL_LIGHT0,
            GL_POSITION,
            3.0 * a.sin(),
            0.0,
            3.0 * a.cos(),
            0.0,
        );
        let b = if i < 8 { 0.0f32 } else { -0.1 };
        c.normal_3f(b.sin(), 0.0, b.cos());
        g.cell(&mut c, i % 4, i / 4, (0.0, 0.0, -3.0, 1.0), false);
    }
    c.finish();
}

#[test]
fn light_local_viewer_cells() {
    let (mut c, mut g) = cells_setup("light_local_viewer_cells");
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 1.0, 1.0, 1.0, 1.0);
    c.material_f(GL_FRONT, GL_SHININESS, 10.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 0.0, 1.0, 0.0);
    g.prepare(&mut c);
    for i in 0..16 {
        c.light_model_i(GL_LIGHT_MODEL_LOCAL_VIEWER, GLint::from(i >= 8));
        let x = -3.0f32 + 0.85 * (i % 8) as f32;
        c.normal_3f(0.0, 0.0, 1.0);
        g.cell(&mut c, i % 4, i / 4, (x, 0.5, -2.0, 1.0), false);
    }
    c.finish();
}

#[test]
fn light_nl_negative_no_specular() {
    let (mut c, mut g) = cells_setup("light_nl_negative_no_specular");
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 1.0, 1.0, 1.0, 1.0);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.2, 0.0, 0.0, 1.0);
    c.material_f(GL_FRONT, GL_SHININESS, 2.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 1.0, 0.0, -0.2, 0.0);
    g.prepare(&mut c);
    for i in 0..16 {
        let a = (f64::from(i - 8) * 3.0 * PI / 180.0) as f32;
        c.normal_3f(a.sin(), 0.0, a.cos());
        g.cell(&mut c, i % 4, i / 4, (0.0, 0.0, -3.0, 1.0), false);
    }
    c.finish();
}

#[test]
fn light_normal_rescale_rotation() {
    let mut c = begin("light_normal_rescale_rotation", 64, 64);
    sphere_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    c.enable(GL_RESCALE_NORMAL);
    black_material(&mut c);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.8, 0.5, 0.6, 1.0);
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 0.5, 0.5, 0.5, 1.0);
    c.material_f(GL_FRONT, GL_SHININESS, 12.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, -1.0, 1.0, 1.0, 0.0);
    c.translate_f(0.0, 0.0, -3.0);
    c.rotate_f(30.0, 0.0, 1.0, 0.0);
    c.rotate_f(20.0, 1.0, 0.0, 0.0);
    c.scale_f(3.0, 3.0, 3.0);
    lc::sphere(&mut c, 1.0f32 / 3.0);
    c.finish();
}

#[test]
fn light_normal_zero() {
    let mut c = begin("light_normal_zero", 64, 64);
    let g = lc::grid(&mut c, 4, 4, 16);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    mat4(&mut c, GL_FRONT, GL_EMISSION, 0.1, 0.0, 0.2, 1.0);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.5, 0.6, 0.4, 1.0);
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 0.3, 0.3, 0.3, 1.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.6, 0.0, 0.8, 0.0);
    c.material_f(GL_FRONT, GL_SHININESS, 10.0);
    light4(&mut c, GL_LIGHT0, GL_AMBIENT, 0.2, 0.3, 0.1, 1.0);
    for i in 0..16 {
        if (i / 4) & 1 != 0 {
            c.enable(GL_NORMALIZE);
        } else {
            c.disable(GL_NORMALIZE);
        }
        if i % 2 != 0 {
            c.normal_3f(0.0, 0.0, 0.0);
        } else {
            c.normal_3f(0.0, 0.0, 1.0);
        }
        g.cell(&mut c, i % 4, i / 4, (0.0, 0.0, -3.0, 1.0), false);
    }
    c.finish();
}

#[test]
fn light_pos_directional_translation_ignored() {
    let mut c = warm_setup("light_pos_directional_translation_ignored");
    c.translate_f(5.0, -7.0, 3.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, -1.0, 1.0, 1.0, 0.0);
    let mut p = [0f32; 4];
    c.get_light_fv(GL_LIGHT0, GL_POSITION, &mut p);
    lc::print(&mut c, "position", &p, 4);
    c.load_identity();
    sphere_at3(&mut c, 1.0);
    c.finish();
}

#[test]
fn light_pos_not_retransformed() {
    let mut c = warm_setup("light_pos_not_retransformed");
    light4(&mut c, GL_LIGHT0, GL_POSITION, 1.0, 0.0, 1.0, 0.0);
    c.translate_f(0.0, 0.0, -3.0);
    c.rotate_f(90.0, 0.0, 1.0, 0.0);
    let mut p = [0f32; 4];
    c.get_light_fv(GL_LIGHT0, GL_POSITION, &mut p);
    lc::print(&mut c, "position", &p, 4);
    lc::sphere(&mut c, 1.0);
    c.finish();
}

#[test]
fn light_spot_exponent0_hard_edge() {
    let (mut c, mut g) = cells_setup("light_spot_exponent0_hard_edge");
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.9, 0.8, 0.6, 1.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 0.0, 0.0, 1.0);
    light4(&mut c, GL_LIGHT0, GL_SPOT_DIRECTION, 0.0, 0.0, -1.0, 0.0);
    c.light_f(GL_LIGHT0, GL_SPOT_CUTOFF, 30.0);
    g.prepare(&mut c);
    for i in 0..16 {
        let a = ((1.0 + 3.0 * f64::from(i)) * PI / 180.0) as f32;
        c.normal_3f(0.0, 0.0, 1.0);
        g.cell(
            &mut c,
            i % 4,
            i / 4,
            (2.0 * a.sin(), 0.0, -2.0 * a.cos(), 1.0),
            false,
        );
    }
    c.finish();
}

#[test]
fn light_alpha_diffuse() {
    let mut c = begin("light_alpha_diffuse", 64, 64);
    let g = lc::grid(&mut c, 4, 4, 16);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    light4(&mut c, GL_LIGHT0, GL_DIFFUSE, 1.0, 1.0, 1.0, 0.0);
    light4(&mut c, GL_LIGHT0, GL_AMBIENT, 0.1, 0.1, 0.1, 0.0);
    model4(&mut c, GL_LIGHT_MODEL_AMBIENT, 0.2, 0.2, 0.2, 0.0);
    mat4(&mut c, GL_FRONT, GL_AMBIENT, 0.2, 0.2, 0.2, 0.1);
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 0.2, 0.2, 0.2, 0.2);
    mat4(&mut c, GL_FRONT, GL_EMISSION, 0.0, 0.0, 0.0, 0.3);
    for i in 0..16 {
        let fi = i as f32;
        mat4(
            &mut c,
            GL_FRONT,
            GL_DIFFUSE,
            0.5,
            0.04 * fi,
            0.6,
            -0.2 + 0.1 * fi,
        );
        c.normal_3f(0.0, 0.0, 1.0);
        g.cell(&mut c, i % 4, i / 4, (0.0, 0.0, -3.0, 1.0), false);
    }
    c.finish();
}

#[test]
fn light_atten_combined() {
    let (mut c, mut g) = cells_setup("light_atten_combined");
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 1.0, 0.8, 0.5, 1.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 0.0, 0.0, 1.0);
    g.prepare(&mut c);
    c.normal_3f(0.0, 0.0, 1.0);
    for i in 0..16 {
        let d = 0.5f32 + 0.5 * i as f32;
        c.light_f(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.5);
        c.light_f(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.2);
        c.light_f(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.05);
        g.cell(&mut c, i % 4, i / 4, (0.0, 0.0, -d, 1.0), false);
    }
    c.finish();
}

#[test]
fn light_atten_directional_ignored() {
    let (mut c, mut g) = cells_setup("light_atten_directional_ignored");
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.9, 0.7, 0.3, 1.0);
    g.prepare(&mut c);
    for i in 0..16 {
        let w = if i & 1 != 0 { 1.0 } else { 0.0 };
        light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 0.0, 1.0, w);
        c.light_f(
            GL_LIGHT0,
            GL_CONSTANT_ATTENUATION,
            0.5 + 0.5 * (i / 2) as f32,
        );
        c.light_f(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.1 * (i / 4) as f32);
        c.light_f(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.05 * (i / 8) as f32);
        c.normal_3f(0.0, 0.0, 1.0);
        g.cell(&mut c, i % 4, i / 4, (0.0, 0.0, -1.0, 1.0), false);
    }
    c.finish();
}

#[test]
fn light_atten_w2() {
    let (mut c, mut g) = cells_setup("light_atten_w2");
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.9, 0.9, 0.6, 1.0);
    c.light_f(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.2);
    c.light_f(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.15);
    g.prepare(&mut c);
    c.normal_3f(0.0, 0.0, 1.0);
    for i in 0..16 {
        if (i % 4) < 2 {
            light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 0.0, 4.0, 2.0);
        } else {
            light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 0.0, 2.0, 1.0);
        }
        let z = -0.5f32 * (i / 4) as f32 - 0.7 * (i % 2) as f32;
        g.cell(&mut c, i % 4, i / 4, (0.0, 0.0, z, 1.0), false);
    }
    c.finish();
}

#[test]
fn light_cm_lighting_off() {
    let mut c = begin("light_cm_lighting_off", 64, 32);
    let g = lc::grid(&mut c, 2, 1, 32);
    c.enable(GL_LIGHT0);
    lc::flush_material(&mut c);
    c.color_material(GL_FRONT_AND_BACK, GL_DIFFUSE);
    c.enable(GL_COLOR_MATERIAL);
    c.disable(GL_LIGHTING);
    const COL: [f32; 4] = [0.9, 0.3, 0.1, 1.0];
    g.cell_c(&mut c, 0, 0, (0.0, 0.0, -3.0, 1.0), false, Some(&COL));
    let mut m = [0f32; 4];
    c.get_material_fv(GL_FRONT, GL_DIFFUSE, &mut m);
    lc::print(&mut c, "front diffuse after an unlit draw", &m, 4);
    c.disable(GL_COLOR_MATERIAL);
    c.color_4f(0.0, 0.0, 1.0, 1.0);
    c.enable(GL_LIGHTING);
    g.cell(&mut c, 1, 0, (0.0, 0.0, -3.0, 1.0), false);
    c.finish();
}

#[test]
fn light_off_color_clamp() {
    const COL: [[f32; 4]; 16] = [
        [1.7, -0.3, 0.5, 2.0],
        [-1.0, -1.0, -1.0, -1.0],
        [2.0, 2.0, 2.0, 2.0],
        [0.25, 0.5, 0.75, 1.0],
        [1.0001, 0.0, -0.0001, 0.5],
        [0.6, 1e6, -1e6, 0.3],
        [0.2, 0.4, 0.6, 0.8],
        [3.0, 0.1, 0.1, 1.0],
        [0.1, 3.0, 0.1, 1.0],
        [0.1, 0.1, 3.0, 1.0],
        [-0.5, 0.5, 1.5, 1.0],
        [0.5, 0.5, 0.5, -2.0],
        [0.9, 0.1, 0.4, 1.0],
        [0.3, 0.9, 0.2, 1.0],
        [0.7, 0.7, 0.1, 1.0],
        [0.1, 0.6, 0.9, 1.0],
    ];
    let mut c = begin("light_off_color_clamp", 64, 64);
    let g = lc::grid(&mut c, 4, 4, 16);
    c.disable(GL_LIGHTING);
    for (i, col) in COL.iter().enumerate() {
        let i = i as i32;
        c.color_4fv(col);
        g.cell(&mut c, i % 4, i / 4, (0.0, 0.0, -3.0, 1.0), false);
    }
    let mut cur = [0f32; 4];
    c.color_4f(1.7, -0.3, 0.5, 2.0);
    c.get_floatv(GL_CURRENT_COLOR, &mut cur);
    lc::print(&mut c, "current colour (stored unclamped)", &cur, 4);
    c.finish();
}

#[test]
fn light_pow00_twoside_split() {
    let (mut c, g) = cells_setup("light_pow00_twoside_split");
    light4(&mut c, GL_LIGHT0, GL_POSITION, 1.0, 0.0, 0.01, 0.0);
    mat4(&mut c, GL_FRONT_AND_BACK, GL_SPECULAR, 1.0, 1.0, 1.0, 1.0);
    mat4(&mut c, GL_FRONT_AND_BACK, GL_DIFFUSE, 0.0, 0.0, 0.3, 1.0);
    c.material_f(GL_FRONT, GL_SHININESS, 0.0);
    c.material_f(GL_BACK, GL_SHININESS, 10.0);
    c.light_model_i(GL_LIGHT_MODEL_TWO_SIDE, 1);
    for i in 0..16 {
        let a = (PI * f64::from(i - 4) / 12.0) as f32;
        c.normal_3f(a.cos(), 0.0, -a.sin());
        g.cell(&mut c, i % 4, i / 4, (0.0, 0.0, -3.0, 1.0), false);
    }
    c.finish();
}

#[test]
fn light_sepspec_flat() {
    let (mut c, g) = cells_setup("light_sepspec_flat");
    mat4(&mut c, GL_FRONT, GL_EMISSION, -0.9, 0.0, 0.0, 1.0);
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.8, 0.3, 0.3, 1.0);
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 0.6, 0.6, 0.6, 1.0);
    c.material_f(GL_FRONT, GL_SHININESS, 5.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 0.0, 1.0, 0.0);
    for i in 0..16 {
        let cc = if (i / 4) & 1 != 0 {
            GL_SEPARATE_SPECULAR_COLOR
        } else {
            GL_SINGLE_COLOR
        };
        c.light_model_i(GL_LIGHT_MODEL_COLOR_CONTROL, cc as GLint);
        let a = (f64::from(i % 4) * 0.3 + f64::from(i / 8) * 0.15) as f32;
        c.normal_3f(a.sin(), 0.0, a.cos());
        g.cell(&mut c, i % 4, i / 4, (0.0, 0.0, -3.0, 1.0), false);
    }
    c.finish();
}

#[test]
fn light_shininess0_atten_quirk() {
    let (mut c, mut g) = cells_setup("light_shininess0_atten_quirk");
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 0.0, 8.0, 1.0);
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 1.0, 1.0, 1.0, 1.0);
    c.material_f(GL_FRONT, GL_SHININESS, 0.0);
    g.prepare(&mut c);
    for i in 0..16 {
        c.light_f(
            GL_LIGHT0,
            GL_CONSTANT_ATTENUATION,
            if i < 8 { 1.0 } else { 1.25 },
        );
        let a = (PI * 0.5 * f64::from(i % 8) / 8.0) as f32;
        c.normal_3f(a.sin(), 0.0, a.cos());
        g.cell(&mut c, i % 4, i / 4, (0.0, 0.0, -2.0, 1.0), false);
    }
    c.finish();
}

#[test]
fn light_shininess0_twoside_both() {
    let (mut c, g) = cells_setup("light_shininess0_twoside_both");
    light4(&mut c, GL_LIGHT0, GL_POSITION, 1.0, 0.0, 0.01, 0.0);
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 0.9, 0.6, 0.2, 1.0);
    mat4(&mut c, GL_BACK, GL_SPECULAR, 0.2, 0.6, 0.9, 1.0);
    c.material_f(GL_FRONT_AND_BACK, GL_SHININESS, 0.0);
    c.light_model_i(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE as GLint);
    for i in 0..16 {
        let back = i >= 8;
        let a = (PI * f64::from((i % 8) - 2) / 8.0) as f32;
        let s = if back { -1.0f32 } else { 1.0 };
        c.normal_3f(s * a.cos(), 0.0, -s * a.sin());
        g.cell(&mut c, i % 4, i / 4, (0.0, 0.0, -3.0, 1.0), back);
    }
    c.finish();
}

#[test]
fn light_spot_direction_unnormalized() {
    let (mut c, mut g) = cells_setup("light_spot_direction_unnormalized");
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.9, 0.8, 0.6, 1.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 0.0, 0.0, 1.0);
    c.light_f(GL_LIGHT0, GL_SPOT_CUTOFF, 50.0);
    c.light_f(GL_LIGHT0, GL_SPOT_EXPONENT, 4.0);
    g.prepare(&mut c);
    for i in 0..16 {
        let z = if (i % 4) < 2 { -7.0 } else { -1.0 };
        light4(&mut c, GL_LIGHT0, GL_SPOT_DIRECTION, 0.0, 0.0, z, 0.0);
        let a = ((5.0 + 5.0 * f64::from(i / 4) + 2.5 * f64::from(i % 2)) * PI / 180.0) as f32;
        c.normal_3f(0.0, 0.0, 1.0);
        g.cell(
            &mut c,
            i % 4,
            i / 4,
            (2.0 * a.sin(), 0.0, -2.0 * a.cos(), 1.0),
            false,
        );
    }
    c.finish();
}

#[test]
fn light_spot_directional() {
    let (mut c, mut g) = cells_setup("light_spot_directional");
    mat4(&mut c, GL_FRONT, GL_DIFFUSE, 0.9, 0.8, 0.6, 1.0);
    light4(&mut c, GL_LIGHT0, GL_POSITION, 0.0, 0.0, 1.0, 0.0);
    c.light_f(GL_LIGHT0, GL_SPOT_CUTOFF, 40.0);
    c.light_f(GL_LIGHT0, GL_SPOT_EXPONENT, 3.0);
    g.prepare(&mut c);
    for i in 0..16 {
        let a = ((4.0 * f64::from(i) + 1.5) * PI / 180.0) as f32;
        light4(
            &mut c,
            GL_LIGHT0,
            GL_SPOT_DIRECTION,
            a.sin(),
            0.0,
            -a.cos(),
            0.0,
        );
        c.normal_3f(0.0, 0.0, 1.0);
        g.cell(&mut c, i % 4, i / 4, (0.0, 0.0, -3.0, 1.0), false);
    }
    c.finish();
}
