//! Ports of the display-list, polygon-mode, alpha-test, clear and depth-readback cases
//! (`conformance/cases/{display_lists,light_display_list,quad_split_displaylist,polygon_mode,alpha_test,
//! clear_buffers,readpixels_depth}.c`; GL 2.1 §5.4 display lists, §3.5.4 polygon mode, §4.1.4 alpha test,
//! §4.2.3 clear, §4.3.2 ReadPixels).

use super::harness::{begin, g6};
use super::lc::{self, light4, mat4, model4, sphere_at3, sphere_view};
use gl::*;

#[test]
fn quad_split_displaylist() {
    const POS: [[f32; 2]; 4] = [[6.2, 5.3], [57.4, 7.1], [59.1, 58.3], [4.6, 56.2]];
    const COL: [[f32; 3]; 4] = [
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [1.0, 1.0, 1.0],
    ];
    let mut c = begin("quad_split_displaylist", 64, 64);
    c.window_ortho();
    c.clear(GL_COLOR_BUFFER_BIT);
    let list = c.gen_lists(1);
    c.new_list(list, GL_COMPILE);
    c.begin(GL_QUADS);
    for o in 0..4 {
        c.color_3fv(&COL[o]);
        c.vertex_2fv(&POS[o]);
    }
    c.end();
    c.end_list();
    c.call_list(list);
    c.finish();
}

#[test]
fn display_lists() {
    let mut c = begin("display_lists", 64, 64);
    c.window_ortho();
    let base = c.gen_lists(3);
    c.new_list(base, GL_COMPILE);
    c.begin(GL_TRIANGLES);
    c.color_3f(1.0, 0.0, 0.0);
    c.vertex_2f(2.0, 2.0);
    c.color_3f(0.0, 1.0, 0.0);
    c.vertex_2f(18.0, 3.0);
    c.color_3f(0.0, 0.0, 1.0);
    c.vertex_2f(8.0, 17.0);
    c.end();
    c.end_list();
    c.new_list(base + 1, GL_COMPILE_AND_EXECUTE);
    c.translate_f(20.0, 0.0, 0.0);
    c.call_list(base);
    c.end_list();
    c.new_list(base + 2, GL_COMPILE);
    c.push_matrix();
    c.translate_f(0.0, 22.0, 0.0);
    c.shade_model(GL_FLAT);
    c.call_list(base + 1);
    c.pop_matrix();
    c.end_list();
    c.load_identity();
    c.call_list(base + 2);
    c.shade_model(GL_SMOOTH);
    c.load_identity();
    c.translate_f(0.0, 44.0, 0.0);
    c.list_base(base);
    const OFFS: [u8; 3] = [0, 1, 1];
    c.call_lists(3, GL_UNSIGNED_BYTE, &OFFS);
    let mut mode = [0i32; 1];
    c.get_integerv(GL_SHADE_MODEL, &mut mode);
    c.print(format!("shade model after lists 0x{:04x}\n", mode[0]));
    let (a, b, d) = (c.is_list(base), c.is_list(base + 2), c.is_list(base + 7));
    c.print(format!("glIsList {a} {b} {d}\n"));
    c.delete_lists(base, 1);
    let a = c.is_list(base);
    c.print(format!("after delete glIsList(base) {a}\n"));
    c.end_list();
    c.errors("glEndList without glNewList");
    c.new_list(0, GL_COMPILE);
    c.errors("glNewList(0)");
    c.finish();
}

#[test]
fn light_display_list() {
    let mut c = begin("light_display_list", 64, 64);
    sphere_view(&mut c);
    let l = c.gen_lists(1);
    c.new_list(l, GL_COMPILE);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT1);
    light4(&mut c, GL_LIGHT1, GL_DIFFUSE, 0.9, 0.7, 0.2, 1.0);
    light4(&mut c, GL_LIGHT1, GL_SPECULAR, 1.0, 1.0, 1.0, 1.0);
    light4(&mut c, GL_LIGHT1, GL_POSITION, -1.0, 1.0, 1.0, 0.0);
    mat4(&mut c, GL_FRONT, GL_SPECULAR, 0.7, 0.7, 0.7, 1.0);
    c.material_f(GL_FRONT, GL_SHININESS, 30.0);
    model4(&mut c, GL_LIGHT_MODEL_AMBIENT, 0.1, 0.1, 0.3, 1.0);
    c.end_list();
    let on = c.is_enabled(GL_LIGHTING);
    c.print(format!("lighting before glCallList {on}\n"));
    c.call_list(l);
    let on = c.is_enabled(GL_LIGHTING);
    c.print(format!("lighting after glCallList {on}\n"));
    let mut v = [0f32; 4];
    c.get_light_fv(GL_LIGHT1, GL_DIFFUSE, &mut v);
    lc::print(&mut c, "light1 diffuse", &v, 4);
    sphere_at3(&mut c, 1.0);
    c.delete_lists(l, 1);
    c.finish();
}

#[test]
fn polygon_mode() {
    let mut c = begin("polygon_mode", 64, 64);
    c.window_ortho();
    c.polygon_mode(GL_FRONT, GL_LINE);
    c.polygon_mode(GL_BACK, GL_POINT);
    c.point_size(3.0);
    c.begin(GL_TRIANGLES);
    c.color_3f(1.0, 0.0, 0.0);
    c.vertex_2f(4.3, 4.2);
    c.color_3f(0.0, 1.0, 0.0);
    c.vertex_2f(28.6, 6.1);
    c.color_3f(0.0, 0.0, 1.0);
    c.vertex_2f(12.2, 28.7);
    c.color_3f(1.0, 1.0, 0.0);
    c.vertex_2f(36.3, 4.2);
    c.color_3f(0.0, 1.0, 1.0);
    c.vertex_2f(44.2, 28.7);
    c.color_3f(1.0, 0.0, 1.0);
    c.vertex_2f(60.6, 6.1);
    c.end();
    c.polygon_mode(GL_FRONT_AND_BACK, GL_LINE);
    c.begin(GL_QUADS);
    c.color_3f(1.0, 1.0, 1.0);
    c.vertex_2f(6.5, 36.5);
    c.vertex_2f(30.5, 36.5);
    c.vertex_2f(30.5, 60.5);
    c.vertex_2f(6.5, 60.5);
    c.end();
    let mut pm = [0i32; 2];
    c.get_integerv(GL_POLYGON_MODE, &mut pm);
    c.print(format!("GL_POLYGON_MODE 0x{:04x} 0x{:04x}\n", pm[0], pm[1]));
    c.finish();
}

#[test]
fn alpha_test() {
    const FN: [GLenum; 8] = [
        GL_NEVER,
        GL_LESS,
        GL_EQUAL,
        GL_LEQUAL,
        GL_GREATER,
        GL_NOTEQUAL,
        GL_GEQUAL,
        GL_ALWAYS,
    ];
    let mut c = begin("alpha_test", 64, 64);
    c.window_ortho();
    c.enable(GL_ALPHA_TEST);
    for (i, &f) in FN.iter().enumerate() {
        let (fi, g) = (i as f32, i as f32 / 7.0);
        c.alpha_func(f, 0.5);
        c.begin(GL_TRIANGLE_STRIP);
        c.color_4f(1.0, g, 0.0, 0.0);
        c.vertex_2f(0.0, 8.0 * fi);
        c.color_4f(0.0, g, 1.0, 1.0);
        c.vertex_2f(64.0, 8.0 * fi);
        c.color_4f(1.0, g, 0.0, 0.0);
        c.vertex_2f(0.0, 8.0 * fi + 8.0);
        c.color_4f(0.0, g, 1.0, 1.0);
        c.vertex_2f(64.0, 8.0 * fi + 8.0);
        c.end();
    }
    let (mut f, mut r) = ([0i32; 1], [0f32; 1]);
    c.get_integerv(GL_ALPHA_TEST_FUNC, &mut f);
    c.get_floatv(GL_ALPHA_TEST_REF, &mut r);
    c.print(format!(
        "GL_ALPHA_TEST_FUNC 0x{:04x} GL_ALPHA_TEST_REF {}\n",
        f[0],
        g6(r[0])
    ));
    c.alpha_func(GL_LESS, 1.5);
    c.get_floatv(GL_ALPHA_TEST_REF, &mut r);
    c.print(format!("ref clamped: {}\n", g6(r[0])));
    c.finish();
}

#[test]
fn clear_buffers() {
    let mut c = begin("clear_buffers", 16, 16);
    c.clear_color(1.5, -0.5, 0.3, 0.7);
    c.clear_depth(0.3);
    c.clear_stencil(0x1FF);
    c.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    let (mut p, mut z, mut s) = ([0u8; 4], [0u8; 4], [0u8; 1]);
    c.read_pixels(3, 3, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, &mut p);
    c.read_pixels(3, 3, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &mut z);
    c.read_pixels(3, 3, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &mut s);
    c.print(format!(
        "colour {} {} {} {} depth 0x{:08x} stencil {}\n",
        p[0],
        p[1],
        p[2],
        p[3],
        u32::from_ne_bytes(z),
        s[0]
    ));
    c.clear(0x0000_0001);
    c.errors("glClear(1)");
    c.clear_color(0.0, 0.25, 0.0, 1.0);
    c.clear(GL_COLOR_BUFFER_BIT);
    let mut sv = [0i32; 1];
    c.get_integerv(GL_STENCIL_CLEAR_VALUE, &mut sv);
    c.print(format!("GL_STENCIL_CLEAR_VALUE {}\n", sv[0]));
    c.finish();
}

#[test]
fn readpixels_depth() {
    const ZS: [f32; 6] = [-1.0, -0.5, 0.0, 0.25, 0.5, 1.0];
    let mut c = begin("readpixels_depth", 12, 2);
    c.enable(GL_DEPTH_TEST);
    c.depth_func(GL_ALWAYS);
    c.clear_depth(0.75);
    c.clear(GL_DEPTH_BUFFER_BIT);
    c.window_ortho();
    for (i, &z) in ZS.iter().enumerate() {
        let x = 2.0f32 * i as f32;
        c.begin(GL_TRIANGLE_STRIP);
        c.vertex_3f(x, 0.0, -z);
        c.vertex_3f(x + 2.0, 0.0, -z);
        c.vertex_3f(x, 1.0, -z);
        c.vertex_3f(x + 2.0, 1.0, -z);
        c.end();
    }
    for (i, &z) in ZS.iter().enumerate() {
        let x = 2 * i as i32;
        let (mut f, mut u, mut s) = ([0u8; 4], [0u8; 4], [0u8; 2]);
        c.read_pixels(x, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &mut f);
        c.read_pixels(x, 0, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &mut u);
        c.read_pixels(x, 0, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, &mut s);
        c.print(format!(
            "z_ndc {:5.2}: float {:.8} uint 0x{:08x} ushort 0x{:04x}\n",
            f64::from(z),
            f64::from(f32::from_ne_bytes(f)),
            u32::from_ne_bytes(u),
            u16::from_ne_bytes(s)
        ));
    }
    let mut f = [0u8; 4];
    c.read_pixels(0, 1, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &mut f);
    c.print(format!(
        "cleared (0.75): {:.8}\n",
        f64::from(f32::from_ne_bytes(f))
    ));
    c.finish();
}
