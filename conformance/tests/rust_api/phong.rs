//! Ports of the per-pixel lighting cases (`conformance/cases/phong_*.c`, GL_WIN_phong_shading through
//! `shade_model(GL_PHONG_WIN)`); the Mesa references come from the GLSL program in `phong.h`.

use super::harness::{begin, Case};
use gl::*;

const PI_F: f32 = std::f64::consts::PI as f32;

/// phong_on, native path: the extension must be listed, then the hint and GL_PHONG_WIN.
fn phong_on(c: &mut Case) {
    let ext = c.get_string(GL_EXTENSIONS).unwrap_or("");
    assert!(
        ext.contains("GL_WIN_phong_shading"),
        "the Rust API does not list GL_WIN_phong_shading in GL_EXTENSIONS"
    );
    c.hint(GL_PHONG_HINT_WIN, GL_NICEST);
    c.shade_model(GL_PHONG_WIN);
}

/// phong_off, native path.
fn phong_off(c: &mut Case) {
    let _ = c.get_string(GL_EXTENSIONS);
    c.shade_model(GL_SMOOTH);
}

/// phong_sphere: slices × stacks quads as triangle strips, float math as in phong.h.
fn phong_sphere(c: &mut Case, r: f32, slices: i32, stacks: i32) {
    for i in 0..stacks {
        let t0 = PI_F * i as f32 / stacks as f32 - PI_F / 2.0;
        let t1 = PI_F * (i + 1) as f32 / stacks as f32 - PI_F / 2.0;
        c.begin(GL_TRIANGLE_STRIP);
        for j in 0..=slices {
            let p = 2.0 * PI_F * j as f32 / slices as f32;
            let (x0, y0, z0) = (t0.cos() * p.cos(), t0.sin(), t0.cos() * p.sin());
            let (x1, y1, z1) = (t1.cos() * p.cos(), t1.sin(), t1.cos() * p.sin());
            c.normal_3f(x1, y1, z1);
            c.vertex_3f(r * x1, r * y1, r * z1);
            c.normal_3f(x0, y0, z0);
            c.vertex_3f(r * x0, r * y0, r * z0);
        }
        c.end();
    }
}

/// phong_view.
fn phong_view(c: &mut Case) {
    c.matrix_mode(GL_PROJECTION);
    c.load_identity();
    c.frustum(-1.0, 1.0, -1.0, 1.0, 2.0, 10.0);
    c.matrix_mode(GL_MODELVIEW);
    c.load_identity();
    c.translate_f(0.0, 0.0, -4.0);
    c.clear_color(0.05, 0.05, 0.1, 1.0);
    c.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    c.enable(GL_DEPTH_TEST);
}

fn white_specular_40(c: &mut Case) {
    c.material_fv(GL_FRONT_AND_BACK, GL_SPECULAR, &[1.0, 1.0, 1.0, 1.0]);
    c.material_f(GL_FRONT_AND_BACK, GL_SHININESS, 40.0);
}

#[test]
fn phong_diffuse_only() {
    let mut c = begin("phong_diffuse_only", 96, 96);
    phong_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    c.light_fv(GL_LIGHT0, GL_POSITION, &[1.0, 1.0, 2.0, 0.0]);
    phong_on(&mut c);
    phong_sphere(&mut c, 1.3, 16, 12);
    phong_off(&mut c);
    c.finish();
}

#[test]
fn phong_sphere_20x20() {
    let mut c = begin("phong_sphere_20x20", 96, 96);
    phong_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    c.light_fv(GL_LIGHT0, GL_POSITION, &[1.0, 1.0, 2.0, 0.0]);
    white_specular_40(&mut c);
    phong_on(&mut c);
    phong_sphere(&mut c, 1.3, 20, 20);
    phong_off(&mut c);
    c.finish();
}

#[test]
fn phong_spot_cutoff() {
    let mut c = begin("phong_spot_cutoff", 96, 96);
    phong_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    c.light_fv(GL_LIGHT0, GL_POSITION, &[0.0, 0.0, 3.0, 1.0]);
    c.light_fv(GL_LIGHT0, GL_SPOT_DIRECTION, &[0.0, 0.0, -1.0]);
    c.light_f(GL_LIGHT0, GL_SPOT_CUTOFF, 15.0);
    white_specular_40(&mut c);
    phong_on(&mut c);
    phong_sphere(&mut c, 1.3, 16, 12);
    phong_off(&mut c);
    c.finish();
}

#[test]
fn phong_separate_specular() {
    let mut c = begin("phong_separate_specular", 96, 96);
    phong_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    c.light_fv(GL_LIGHT0, GL_POSITION, &[1.5, 1.0, 1.5, 1.0]);
    c.material_fv(GL_FRONT, GL_SPECULAR, &[0.2, 0.4, 1.0, 1.0]);
    c.material_fv(GL_FRONT, GL_DIFFUSE, &[0.8, 0.3, 0.1, 1.0]);
    c.material_f(GL_FRONT, GL_SHININESS, 20.0);
    c.light_model_i(
        GL_LIGHT_MODEL_COLOR_CONTROL,
        GL_SEPARATE_SPECULAR_COLOR as GLint,
    );
    phong_on(&mut c);
    phong_sphere(&mut c, 1.3, 16, 12);
    phong_off(&mut c);
    c.finish();
}

#[test]
fn phong_two_sided() {
    let mut c = begin("phong_two_sided", 96, 96);
    phong_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    c.light_fv(GL_LIGHT0, GL_POSITION, &[1.5, 1.0, 1.5, 1.0]);
    white_specular_40(&mut c);
    c.light_model_i(GL_LIGHT_MODEL_TWO_SIDE, 1);
    c.material_fv(GL_BACK, GL_DIFFUSE, &[0.2, 0.8, 0.3, 1.0]);
    c.material_f(GL_BACK, GL_SHININESS, 10.0);
    phong_on(&mut c);
    c.rotate_f(60.0, 1.0, 0.3, 0.0);
    c.begin(GL_TRIANGLES);
    for i in 0..6 {
        let (a0, a1) = (i as f32 * 1.047, (i + 1) as f32 * 1.047);
        c.normal_3f(0.0, 0.0, 1.0);
        c.vertex_3f(0.0, 0.0, 0.3);
        c.normal_3f(a0.cos() * 0.5, a0.sin() * 0.5, 0.7);
        c.vertex_3f(1.4 * a0.cos(), 1.4 * a0.sin(), 0.0);
        c.normal_3f(a1.cos() * 0.5, a1.sin() * 0.5, 0.7);
        c.vertex_3f(1.4 * a1.cos(), 1.4 * a1.sin(), 0.0);
    }
    c.end();
    c.begin(GL_TRIANGLES);
    for i in 0..6 {
        let (a0, a1) = (i as f32 * 1.047, (i + 1) as f32 * 1.047);
        c.normal_3f(0.0, 0.0, 1.0);
        c.vertex_3f(0.0, 0.0, -0.3);
        c.normal_3f(a1.cos() * 0.5, a1.sin() * 0.5, 0.7);
        c.vertex_3f(0.9 * a1.cos(), 0.9 * a1.sin(), -0.5);
        c.normal_3f(a0.cos() * 0.5, a0.sin() * 0.5, 0.7);
        c.vertex_3f(0.9 * a0.cos(), 0.9 * a0.sin(), -0.5);
    }
    c.end();
    phong_off(&mut c);
    c.finish();
}

#[test]
// The C case's literals (0.5236, 3.1416, `* -1`) are kept as written.
#[allow(clippy::approx_constant, clippy::neg_multiply)]
fn phong_quads_strip_fan() {
    let mut c = begin("phong_quads_strip_fan", 96, 96);
    phong_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    c.light_fv(GL_LIGHT0, GL_POSITION, &[1.5, 1.0, 1.5, 1.0]);
    white_specular_40(&mut c);
    phong_on(&mut c);
    c.begin(GL_QUADS);
    c.normal_3f(-0.3, 0.0, 1.0);
    c.vertex_3f(-1.8, 0.2, 0.0);
    c.normal_3f(0.3, 0.0, 1.0);
    c.vertex_3f(-0.2, 0.2, 0.0);
    c.normal_3f(0.3, 0.3, 1.0);
    c.vertex_3f(-0.2, 1.8, 0.0);
    c.normal_3f(-0.3, 0.3, 1.0);
    c.vertex_3f(-1.8, 1.8, 0.0);
    c.end();
    c.begin(GL_QUAD_STRIP);
    for i in 0..=4 {
        let x = 0.2f32 + 0.4 * i as f32;
        c.normal_3f(x - 1.0, 0.2, 1.0);
        c.vertex_3f(x, 0.2, 0.0);
        c.normal_3f(x - 1.0, -0.2, 1.0);
        c.vertex_3f(x, 1.8, 0.0);
    }
    c.end();
    c.begin(GL_TRIANGLE_FAN);
    c.normal_3f(0.0, 0.0, 1.0);
    c.vertex_3f(0.0, -1.0, 0.2);
    for i in 0..=6 {
        let a = i as f32 * 0.5236 + 3.1416;
        c.normal_3f(a.cos() * 0.4, a.sin() * 0.4, 0.9);
        c.vertex_3f(1.6 * a.cos() * 0.6, -1.0 + 0.8 * a.sin() * -1.0, 0.0);
    }
    c.end();
    phong_off(&mut c);
    c.finish();
}

/// phong_on_fixed, native path (points and lines: GL_PHONG_WIN without the hint).
fn phong_on_fixed(c: &mut Case) {
    let ext = c.get_string(GL_EXTENSIONS).unwrap_or("");
    assert!(
        ext.contains("GL_WIN_phong_shading"),
        "the Rust API does not list GL_WIN_phong_shading in GL_EXTENSIONS"
    );
    c.shade_model(GL_PHONG_WIN);
}

/// The common opening of most phong_* cases: phong_view, LIGHT0 at `pos`, optional white
/// specular with shininess 40 on both faces.
fn phong_setup(name: &'static str, pos: [f32; 4], white40: bool) -> Case {
    let mut c = begin(name, 96, 96);
    phong_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    c.light_fv(GL_LIGHT0, GL_POSITION, &pos);
    if white40 {
        white_specular_40(&mut c);
    }
    c
}

/// phong_on, a phong_sphere, phong_off, case_finish.
fn phong_sphere_case(mut c: Case, r: f32, slices: i32, stacks: i32) {
    phong_on(&mut c);
    phong_sphere(&mut c, r, slices, stacks);
    phong_off(&mut c);
    c.finish();
}

/// phong_sphere_NxN.c and phong_positional_light.c: the sphere under the standard light.
macro_rules! phong_sphere_cases {
    ($($name:ident: $pos:expr, $n:expr, $m:expr;)+) => {
        $(
            #[test]
            fn $name() {
                let c = phong_setup(stringify!($name), $pos, true);
                phong_sphere_case(c, 1.3, $n, $m);
            }
        )+
    };
}

phong_sphere_cases! {
    phong_sphere_10x10: [1.0, 1.0, 2.0, 0.0], 10, 10;
    phong_sphere_30x30: [1.0, 1.0, 2.0, 0.0], 30, 30;
    phong_sphere_40x40: [1.0, 1.0, 2.0, 0.0], 40, 40;
    phong_sphere_60x60: [1.0, 1.0, 2.0, 0.0], 60, 60;
    phong_positional_light: [1.5, 1.0, 1.5, 1.0], 16, 12;
}

#[test]
fn phong_lighting_disabled() {
    let mut c = begin("phong_lighting_disabled", 96, 96);
    phong_view(&mut c);
    phong_on(&mut c);
    c.begin(GL_TRIANGLES);
    c.color_3f(1.0, 0.0, 0.0);
    c.vertex_3f(-1.5, -1.2, 0.0);
    c.color_3f(0.0, 1.0, 0.0);
    c.vertex_3f(1.5, -1.2, 0.0);
    c.color_3f(0.0, 0.0, 1.0);
    c.vertex_3f(0.0, 1.5, 0.0);
    c.end();
    phong_off(&mut c);
    c.finish();
}

#[test]
fn phong_big_quad_highlight() {
    let mut c = phong_setup("phong_big_quad_highlight", [0.2, 0.3, 1.0, 1.0], true);
    phong_on(&mut c);
    c.begin(GL_TRIANGLES);
    c.normal_3f(0.0, 0.0, 1.0);
    c.vertex_3f(-1.8, -1.8, 0.0);
    c.vertex_3f(1.8, -1.8, 0.0);
    c.vertex_3f(1.8, 1.8, 0.0);
    c.vertex_3f(-1.8, -1.8, 0.0);
    c.vertex_3f(1.8, 1.8, 0.0);
    c.vertex_3f(-1.8, 1.8, 0.0);
    c.end();
    phong_off(&mut c);
    c.finish();
}

#[test]
fn phong_clipped_near() {
    let mut c = phong_setup("phong_clipped_near", [1.5, 1.0, 1.5, 1.0], true);
    phong_on(&mut c);
    c.translate_f(0.0, 0.0, 1.6);
    phong_sphere(&mut c, 1.2, 24, 16);
    phong_off(&mut c);
    c.finish();
}

#[test]
fn phong_depth_two_spheres() {
    let mut c = phong_setup("phong_depth_two_spheres", [1.5, 1.0, 1.5, 1.0], true);
    phong_on(&mut c);
    c.translate_f(-0.5, 0.0, 0.0);
    phong_sphere(&mut c, 1.0, 16, 12);
    c.translate_f(1.0, 0.2, -0.4);
    phong_sphere(&mut c, 1.0, 16, 12);
    phong_off(&mut c);
    c.finish();
}

#[test]
#[allow(clippy::approx_constant)] // the C case's literal 0.785398f
fn phong_eight_lights() {
    let mut c = begin("phong_eight_lights", 96, 96);
    phong_view(&mut c);
    c.enable(GL_LIGHTING);
    for i in 0..8u32 {
        let fi = i as f32;
        let a = fi * 0.785398;
        let p = [2.0 * a.cos(), 2.0 * a.sin(), 1.5, (i % 2) as f32];
        let col = [0.08 + 0.04 * fi, 0.35 - 0.04 * fi, 0.1 + 0.02 * fi, 1.0];
        c.light_fv(GL_LIGHT0 + i, GL_POSITION, &p);
        c.light_fv(GL_LIGHT0 + i, GL_DIFFUSE, &col);
        c.light_fv(GL_LIGHT0 + i, GL_SPECULAR, &col);
        c.light_f(GL_LIGHT0 + i, GL_QUADRATIC_ATTENUATION, 0.05 * fi);
        c.enable(GL_LIGHT0 + i);
    }
    white_specular_40(&mut c);
    phong_sphere_case(c, 1.3, 16, 12);
}

#[test]
fn phong_emission_scene_ambient() {
    let mut c = phong_setup("phong_emission_scene_ambient", [1.0, 1.0, 2.0, 0.0], false);
    c.material_fv(GL_FRONT, GL_EMISSION, &[0.1, 0.0, 0.2, 1.0]);
    c.light_model_fv(GL_LIGHT_MODEL_AMBIENT, &[0.3, 0.4, 0.2, 1.0]);
    c.material_fv(GL_FRONT, GL_AMBIENT, &[0.5, 0.5, 0.9, 1.0]);
    phong_sphere_case(c, 1.3, 16, 12);
}

#[test]
fn phong_lines_points_vertex_lit() {
    let mut c = phong_setup("phong_lines_points_vertex_lit", [1.5, 1.0, 1.5, 1.0], true);
    phong_on_fixed(&mut c);
    c.line_width(2.0);
    c.begin(GL_LINE_STRIP);
    for i in 0..12 {
        let a = i as f32 * 0.55;
        c.normal_3f(a.cos(), a.sin(), 0.5);
        c.vertex_3f(1.5 * a.cos(), 1.5 * a.sin(), 0.0);
    }
    c.end();
    c.point_size(3.0);
    c.begin(GL_POINTS);
    for i in 0..12 {
        let a = i as f32 * 0.55 + 0.2;
        c.normal_3f(a.cos(), a.sin(), 0.5);
        c.vertex_3f(0.8 * a.cos(), 0.8 * a.sin(), 0.0);
    }
    c.end();
    phong_off(&mut c);
    c.finish();
}

#[test]
fn phong_specular_shininess_128() {
    let mut c = phong_setup("phong_specular_shininess_128", [1.0, 1.0, 2.0, 0.0], false);
    c.material_fv(GL_FRONT, GL_SPECULAR, &[1.0, 1.0, 1.0, 1.0]);
    c.material_f(GL_FRONT, GL_SHININESS, 128.0);
    phong_sphere_case(c, 1.3, 16, 12);
}

#[test]
fn phong_spot_exponent() {
    let mut c = begin("phong_spot_exponent", 96, 96);
    phong_view(&mut c);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    c.light_fv(GL_LIGHT0, GL_POSITION, &[-2.0, 2.0, 2.0, 1.0]);
    c.light_fv(GL_LIGHT0, GL_SPOT_DIRECTION, &[0.55, -0.62, -0.66]);
    c.light_f(GL_LIGHT0, GL_SPOT_CUTOFF, 30.0);
    c.light_f(GL_LIGHT0, GL_SPOT_EXPONENT, 20.0);
    white_specular_40(&mut c);
    phong_sphere_case(c, 1.3, 16, 12);
}

#[test]
fn phong_attenuation() {
    let mut c = phong_setup("phong_attenuation", [1.5, 1.0, 1.5, 1.0], true);
    c.light_f(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.5);
    c.light_f(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.3);
    c.light_f(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.2);
    phong_sphere_case(c, 1.3, 16, 12);
}

#[test]
fn phong_color_material() {
    let mut c = phong_setup("phong_color_material", [1.0, 1.0, 2.0, 0.0], true);
    c.color_material(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    c.enable(GL_COLOR_MATERIAL);
    phong_on(&mut c);
    c.begin(GL_TRIANGLES);
    c.color_3f(1.0, 0.0, 0.0);
    c.normal_3f(-0.5, -0.5, 0.7);
    c.vertex_3f(-1.5, -1.2, 0.0);
    c.color_3f(0.0, 1.0, 0.0);
    c.normal_3f(0.5, -0.5, 0.7);
    c.vertex_3f(1.5, -1.2, 0.0);
    c.color_3f(0.0, 0.0, 1.0);
    c.normal_3f(0.0, 0.6, 0.8);
    c.vertex_3f(0.0, 1.5, 0.0);
    c.end();
    phong_off(&mut c);
    c.finish();
}

#[test]
fn phong_cull_back() {
    let mut c = phong_setup("phong_cull_back", [1.0, 1.0, 2.0, 0.0], true);
    c.enable(GL_CULL_FACE);
    phong_on(&mut c);
    c.translate_f(0.0, 0.0, 0.5);
    phong_sphere(&mut c, 1.3, 12, 10);
    phong_off(&mut c);
    c.finish();
}

#[test]
fn phong_light_ambient_colors() {
    let mut c = phong_setup("phong_light_ambient_colors", [1.5, 1.0, 1.5, 1.0], true);
    c.light_fv(GL_LIGHT0, GL_AMBIENT, &[0.1, 0.2, 0.0, 1.0]);
    c.light_fv(GL_LIGHT0, GL_DIFFUSE, &[0.9, 0.6, 0.2, 1.0]);
    c.light_fv(GL_LIGHT0, GL_SPECULAR, &[0.3, 0.5, 1.0, 1.0]);
    phong_sphere_case(c, 1.3, 16, 12);
}

#[test]
fn phong_local_viewer() {
    let mut c = phong_setup("phong_local_viewer", [1.5, 1.0, 1.5, 1.0], true);
    c.light_model_i(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
    phong_sphere_case(c, 1.3, 16, 12);
}

#[test]
fn phong_normalize_scaled() {
    let mut c = phong_setup("phong_normalize_scaled", [1.0, 1.0, 2.0, 0.0], true);
    c.enable(GL_NORMALIZE);
    phong_on(&mut c);
    c.scale_f(0.6, 1.2, 0.8);
    phong_sphere(&mut c, 1.3, 16, 12);
    phong_off(&mut c);
    c.finish();
}
