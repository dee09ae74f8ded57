//! Ports of the matrix, state-query and error cases (`conformance/cases/{matrix,query,errors}_*.c`;
//! GL 2.1 §2.5 errors, §2.11.2 matrices, §6.2 state tables), compared mostly as text.

use super::glu;
use super::harness::{begin, g};
use gl::*;

#[test]
fn matrix_load_mult() {
    const M: [f32; 16] = [
        1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 14.0, 15.0, 16.0,
    ];
    const SHEAR: [f64; 16] = [
        1.0, 0.0, 0.0, 0.0, 0.5, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.1, -0.2, 0.0, 1.0,
    ];
    let mut c = begin("matrix_load_mult", 64, 64);
    c.matrix_mode(GL_MODELVIEW);
    c.load_matrix_f(&M);
    c.print_matrix("load", GL_MODELVIEW_MATRIX);
    c.mult_matrix_f(&M);
    c.print_matrix("load*mult", GL_MODELVIEW_MATRIX);
    c.load_transpose_matrix_f(&M);
    c.print_matrix("load transpose", GL_MODELVIEW_MATRIX);
    let mut t = [0f32; 16];
    c.get_floatv(GL_TRANSPOSE_MODELVIEW_MATRIX, &mut t);
    c.print4f("GL_TRANSPOSE_MODELVIEW_MATRIX row0", &t);
    c.load_identity();
    c.mult_matrix_d(&SHEAR);
    let mut dm = [0f64; 16];
    c.get_doublev(GL_MODELVIEW_MATRIX, &mut dm);
    c.print(format!(
        "double: {} {} {} {}\n",
        g(dm[4], 9),
        g(dm[12], 9),
        g(dm[13], 9),
        g(dm[15], 9)
    ));
    c.begin(GL_TRIANGLES);
    c.color_3f(1.0, 0.0, 0.0);
    c.vertex_2f(-0.8, -0.8);
    c.color_3f(0.0, 1.0, 0.0);
    c.vertex_2f(0.6, -0.7);
    c.color_3f(0.0, 0.0, 1.0);
    c.vertex_2f(-0.3, 0.7);
    c.end();
    c.finish();
}

#[test]
fn query_defaults() {
    let mut c = begin("query_defaults", 40, 30);
    let mut iv = [0i32; 4];
    let mut fv = [0f32; 4];
    c.get_integerv(GL_VIEWPORT, &mut iv);
    c.print4i("GL_VIEWPORT", &iv);
    c.get_floatv(GL_DEPTH_RANGE, &mut fv);
    let s = format!(
        "GL_DEPTH_RANGE: {} {}\n",
        g(fv[0].into(), 6),
        g(fv[1].into(), 6)
    );
    c.print(s);
    c.get_floatv(GL_CURRENT_COLOR, &mut fv);
    c.print4f("GL_CURRENT_COLOR", &fv);
    c.get_floatv(GL_CURRENT_NORMAL, &mut fv);
    let s = format!(
        "GL_CURRENT_NORMAL: {} {} {}\n",
        g(fv[0].into(), 6),
        g(fv[1].into(), 6),
        g(fv[2].into(), 6)
    );
    c.print(s);
    c.get_floatv(GL_COLOR_CLEAR_VALUE, &mut fv);
    c.print4f("GL_COLOR_CLEAR_VALUE", &fv);
    c.get_floatv(GL_DEPTH_CLEAR_VALUE, &mut fv);
    let s = format!("GL_DEPTH_CLEAR_VALUE: {}\n", g(fv[0].into(), 6));
    c.print(s);
    let ints: [(GLenum, &str); 20] = [
        (GL_MAX_LIGHTS, "GL_MAX_LIGHTS"),
        (GL_MAX_CLIP_PLANES, "GL_MAX_CLIP_PLANES"),
        (GL_MAX_MODELVIEW_STACK_DEPTH, "GL_MAX_MODELVIEW_STACK_DEPTH"),
        (
            GL_MAX_PROJECTION_STACK_DEPTH,
            "GL_MAX_PROJECTION_STACK_DEPTH",
        ),
        (GL_SHADE_MODEL, "GL_SHADE_MODEL"),
        (GL_FRONT_FACE, "GL_FRONT_FACE"),
        (GL_CULL_FACE_MODE, "GL_CULL_FACE_MODE"),
        (GL_DEPTH_FUNC, "GL_DEPTH_FUNC"),
        (GL_MATRIX_MODE, "GL_MATRIX_MODE"),
        (GL_MODELVIEW_STACK_DEPTH, "GL_MODELVIEW_STACK_DEPTH"),
        (GL_RED_BITS, "GL_RED_BITS"),
        (GL_GREEN_BITS, "GL_GREEN_BITS"),
        (GL_BLUE_BITS, "GL_BLUE_BITS"),
        (GL_ALPHA_BITS, "GL_ALPHA_BITS"),
        (GL_DEPTH_BITS, "GL_DEPTH_BITS"),
        (GL_STENCIL_BITS, "GL_STENCIL_BITS"),
        (GL_SUBPIXEL_BITS, "GL_SUBPIXEL_BITS"),
        (GL_POLYGON_MODE, "GL_POLYGON_MODE"),
        (GL_BLEND_SRC, "GL_BLEND_SRC"),
        (GL_BLEND_DST, "GL_BLEND_DST"),
    ];
    for (e, n) in ints {
        let mut v = [-7i32, -7];
        c.get_integerv(e, &mut v);
        c.print(format!("{n}: {}\n", v[0]));
    }
    let caps: [(GLenum, &str); 11] = [
        (GL_DEPTH_TEST, "GL_DEPTH_TEST"),
        (GL_CULL_FACE, "GL_CULL_FACE"),
        (GL_LIGHTING, "GL_LIGHTING"),
        (GL_LIGHT0, "GL_LIGHT0"),
        (GL_NORMALIZE, "GL_NORMALIZE"),
        (GL_RESCALE_NORMAL, "GL_RESCALE_NORMAL"),
        (GL_COLOR_MATERIAL, "GL_COLOR_MATERIAL"),
        (GL_SCISSOR_TEST, "GL_SCISSOR_TEST"),
        (GL_BLEND, "GL_BLEND"),
        (GL_DITHER, "GL_DITHER"),
        (GL_POINT_SMOOTH, "GL_POINT_SMOOTH"),
    ];
    for (e, n) in caps {
        let on = c.is_enabled(e);
        c.print(format!("glIsEnabled({n}): {on}\n"));
    }
    let mut b = [0u8; 4];
    c.get_booleanv(GL_COLOR_WRITEMASK, &mut b);
    c.print(format!(
        "GL_COLOR_WRITEMASK: {} {} {} {}\n",
        b[0], b[1], b[2], b[3]
    ));
    c.finish();
}

#[test]
fn errors_sticky_first() {
    let mut c = begin("errors_sticky_first", 16, 16);
    c.enable(0x1234);
    c.viewport(0, 0, -1, -1);
    c.pop_matrix();
    let e1 = c.get_error();
    let e2 = c.get_error();
    let e3 = c.get_error();
    c.print(format!(
        "first 0x{e1:04x}, then 0x{e2:04x}, then 0x{e3:04x}\n"
    ));
    c.depth_func(0x1234);
    let mut f = [0i32; 1];
    c.get_integerv(GL_DEPTH_FUNC, &mut f);
    c.print(format!("GL_DEPTH_FUNC after bad call: 0x{:04x}\n", f[0]));
    c.errors("end");
    c.finish();
}

#[test]
fn errors_stack_overflow_underflow() {
    let mut c = begin("errors_stack_overflow_underflow", 16, 16);
    const MODES: [GLenum; 3] = [GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE];
    const DEPTHS: [GLenum; 3] = [
        GL_MODELVIEW_STACK_DEPTH,
        GL_PROJECTION_STACK_DEPTH,
        GL_TEXTURE_STACK_DEPTH,
    ];
    for m in 0..3 {
        c.matrix_mode(MODES[m]);
        c.pop_matrix();
        c.errors("pop at depth 1");
        let mut pushes = 0;
        for i in 0..40 {
            c.push_matrix();
            let e = c.get_error();
            if e != GL_NO_ERROR {
                c.print(format!(
                    "mode 0x{:04x}: push {} gives 0x{e:04x}\n",
                    MODES[m],
                    i + 1
                ));
                break;
            }
            pushes += 1;
        }
        let mut d = [0i32; 1];
        c.get_integerv(DEPTHS[m], &mut d);
        c.print(format!(
            "mode 0x{:04x}: {pushes} pushes succeeded, depth {}\n",
            MODES[m], d[0]
        ));
        c.translate_f(1.0, 0.0, 0.0);
        for _ in 0..pushes {
            c.pop_matrix();
        }
        c.get_integerv(DEPTHS[m], &mut d);
        c.print(format!("after pops depth {}\n", d[0]));
        c.errors("pops");
    }
    c.finish();
}

#[test]
fn matrix_frustum_ortho() {
    let mut c = begin("matrix_frustum_ortho", 64, 64);
    c.matrix_mode(GL_PROJECTION);
    c.load_identity();
    c.frustum(-1.0, 2.0, -0.5, 1.5, 1.0, 11.0);
    c.print_matrix("frustum", GL_PROJECTION_MATRIX);
    c.load_identity();
    c.ortho(-2.0, 6.0, -1.0, 3.0, -4.0, 12.0);
    c.print_matrix("ortho", GL_PROJECTION_MATRIX);
    c.load_identity();
    glu::perspective(&mut c, 45.0, 1.5, 0.5, 50.0);
    c.print_matrix("gluPerspective", GL_PROJECTION_MATRIX);
    c.load_identity();
    glu::ortho_2d(&mut c, 0.0, 64.0, 0.0, 64.0);
    c.print_matrix("gluOrtho2D", GL_PROJECTION_MATRIX);
    c.frustum(-1.0, 1.0, -1.0, 1.0, 0.0, 10.0);
    c.errors("glFrustum near=0");
    c.frustum(-1.0, -1.0, -1.0, 1.0, 1.0, 10.0);
    c.errors("glFrustum left=right");
    c.ortho(0.0, 1.0, 2.0, 2.0, 0.0, 1.0);
    c.errors("glOrtho bottom=top");
    c.load_identity();
    c.frustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0);
    c.matrix_mode(GL_MODELVIEW);
    c.begin(GL_TRIANGLES);
    c.color_3f(1.0, 0.0, 0.0);
    c.vertex_3f(-1.0, -1.0, -2.0);
    c.color_3f(0.0, 1.0, 0.0);
    c.vertex_3f(1.5, -1.0, -4.0);
    c.color_3f(0.0, 0.0, 1.0);
    c.vertex_3f(0.0, 2.0, -6.0);
    c.end();
    c.finish();
}

#[test]
fn query_matrices_after_transforms() {
    let mut c = begin("query_matrices_after_transforms", 64, 64);
    c.matrix_mode(GL_PROJECTION);
    glu::perspective(&mut c, 50.0, 1.0, 0.5, 20.0);
    c.print_matrix("projection", GL_PROJECTION_MATRIX);
    c.matrix_mode(GL_MODELVIEW);
    glu::look_at(&mut c, 2.0, 3.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    c.print_matrix("view", GL_MODELVIEW_MATRIX);
    c.translate_f(0.5, -0.25, 0.1);
    c.rotate_f(33.0, 0.2, 1.0, 0.1);
    c.scale_f(1.5, 0.75, 1.0);
    c.print_matrix("view*model", GL_MODELVIEW_MATRIX);
    c.enable(GL_DEPTH_TEST);
    c.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    const COL: [[f32; 3]; 6] = [
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [1.0, 1.0, 0.0],
        [0.0, 1.0, 1.0],
        [1.0, 0.0, 1.0],
    ];
    for (f, col) in COL.iter().enumerate() {
        let ax = f / 2;
        let s: f32 = if f & 1 != 0 { 1.0 } else { -1.0 };
        c.color_3fv(col);
        c.begin(GL_QUADS);
        for k in 0..4 {
            let u: f32 = if k == 1 || k == 2 { 1.0 } else { -1.0 };
            let v: f32 = if k >= 2 { 1.0 } else { -1.0 };
            let mut p = [0f32; 3];
            p[ax] = s;
            p[(ax + 1) % 3] = u * s;
            p[(ax + 2) % 3] = v;
            c.vertex_3fv(&p);
        }
        c.end();
    }
    c.finish();
}

#[test]
fn errors_inside_begin_end() {
    let mut c = begin("errors_inside_begin_end", 32, 32);
    c.end();
    c.errors("glEnd without glBegin");
    c.begin(GL_TRIANGLES);
    c.color_3f(1.0, 0.0, 0.0);
    c.vertex_2f(-0.8, -0.8);
    c.enable(GL_DEPTH_TEST);
    c.viewport(0, 0, 4, 4);
    c.matrix_mode(GL_PROJECTION);
    c.load_identity();
    c.clear(GL_COLOR_BUFFER_BIT);
    c.shade_model(GL_FLAT);
    c.begin(GL_POINTS);
    c.vertex_2f(0.8, -0.8);
    c.color_3f(0.0, 1.0, 0.0);
    c.vertex_2f(0.0, 0.8);
    c.end();
    c.errors("calls inside Begin/End (first error is kept)");
    let (mut mode, mut vp) = ([0i32; 1], [0i32; 4]);
    c.get_integerv(GL_MATRIX_MODE, &mut mode);
    c.get_integerv(GL_VIEWPORT, &mut vp);
    let depth = c.is_enabled(GL_DEPTH_TEST);
    c.print(format!(
        "after: matrix mode 0x{:04x}, depth test {depth}, shade model flat? ",
        mode[0]
    ));
    c.get_integerv(GL_SHADE_MODEL, &mut mode);
    c.print(format!("{}\n", i32::from(mode[0] == GL_FLAT as i32)));
    c.print4i("viewport", &vp);
    c.begin(GL_TRIANGLES);
    c.get_integerv(GL_VIEWPORT, &mut vp);
    c.end();
    c.errors("glGetIntegerv inside Begin/End");
    c.begin(GL_LINES);
    let e = c.get_error();
    c.end();
    c.print(format!("glGetError inside Begin/End returns 0x{e:04x}\n"));
    c.errors("after glGetError inside Begin/End");
    c.finish();
}

#[test]
fn normal_conv() {
    fn show(c: &mut super::harness::Case, what: &str) {
        let mut n = [0f32; 3];
        c.get_floatv(GL_CURRENT_NORMAL, &mut n);
        let s = format!(
            "{what:<28} -> {} {} {}\n",
            g(n[0].into(), 7),
            g(n[1].into(), 7),
            g(n[2].into(), 7)
        );
        c.print(s);
    }
    let mut c = begin("normal_conv", 8, 8);
    c.normal_3b(0, 127, -128);
    show(&mut c, "glNormal3b(0,127,-128)");
    c.normal_3b(64, -1, 1);
    show(&mut c, "glNormal3b(64,-1,1)");
    c.normal_3s(0, 32767, -16384);
    show(&mut c, "glNormal3s(0,32767,-16384)");
    c.normal_3i(0, 2147483647, 1073741824);
    show(&mut c, "glNormal3i(0,INT_MAX,2^30)");
    c.normal_3f(3.0, 4.0, 0.0);
    show(&mut c, "glNormal3f(3,4,0)");
    c.normal_3d(0.1, -0.2, 0.3);
    show(&mut c, "glNormal3d(0.1,-0.2,0.3)");
    c.normal_3bv(&[10, -20, 30]);
    show(&mut c, "glNormal3bv(10,-20,30)");
    c.finish();
}

#[test]
fn matrix_mode_texture_color() {
    let mut c = begin("matrix_mode_texture_color", 16, 16);
    let (mut mode, mut d) = ([0i32; 1], [0i32; 1]);
    c.get_integerv(GL_MATRIX_MODE, &mut mode);
    c.print(format!("default GL_MATRIX_MODE 0x{:04x}\n", mode[0]));
    c.matrix_mode(GL_TEXTURE);
    c.translate_f(0.25, 0.5, 0.0);
    c.push_matrix();
    c.get_integerv(GL_TEXTURE_STACK_DEPTH, &mut d);
    c.print(format!("texture depth {}\n", d[0]));
    c.print_matrix("texture", GL_TEXTURE_MATRIX);
    c.pop_matrix();
    c.matrix_mode(GL_LIGHT0);
    c.errors("glMatrixMode(GL_LIGHT0)");
    c.get_integerv(GL_MATRIX_MODE, &mut mode);
    c.print(format!("GL_MATRIX_MODE 0x{:04x}\n", mode[0]));
    c.print_matrix("modelview untouched", GL_MODELVIEW_MATRIX);
    c.finish();
}

#[test]
fn errors_bad_enums() {
    let mut c = begin("errors_bad_enums", 16, 16);
    c.begin(0x1234);
    c.errors("glBegin(0x1234)");
    c.end();
    c.errors("glEnd after failed glBegin");
    c.enable(0x1234);
    c.errors("glEnable(0x1234)");
    c.disable(GL_LIGHT0 + 8);
    c.errors("glDisable(GL_LIGHT8)");
    c.shade_model(GL_LINE);
    c.errors("glShadeModel(GL_LINE)");
    c.depth_func(GL_FRONT);
    c.errors("glDepthFunc(GL_FRONT)");
    c.cull_face(GL_LEFT);
    c.errors("glCullFace(GL_LEFT)");
    c.front_face(GL_FRONT);
    c.errors("glFrontFace(GL_FRONT)");
    let mut v = [-3i32];
    c.get_integerv(0x1234, &mut v);
    c.errors("glGetIntegerv(0x1234)");
    c.print(format!("value untouched: {}\n", v[0]));
    c.matrix_mode(GL_FRONT);
    c.errors("glMatrixMode(GL_FRONT)");
    c.draw_arrays(0x99, 0, 3);
    c.errors("glDrawArrays(0x99)");
    // The C case passes a NULL index pointer: no index bytes.
    c.draw_elements(GL_TRIANGLES, 3, GL_FLOAT, &[]);
    c.errors("glDrawElements type GL_FLOAT");
    c.enable_client_state(GL_LIGHT0);
    c.errors("glEnableClientState(GL_LIGHT0)");
    let on = c.is_enabled(0x1234);
    c.print(format!("glIsEnabled(0x1234): {on}\n"));
    c.errors("glIsEnabled(0x1234)");
    let none = c.get_string(0x1234).is_none();
    c.print(format!(
        "glGetString(0x1234) is NULL: {}\n",
        i32::from(none)
    ));
    c.errors("glGetString(0x1234)");
    c.hint(GL_PERSPECTIVE_CORRECTION_HINT, GL_LESS);
    c.errors("glHint bad mode");
    c.polygon_mode(GL_FRONT, GL_TRIANGLES);
    c.errors("glPolygonMode bad mode");
    c.finish();
}

#[test]
fn errors_negative_sizes() {
    let mut c = begin("errors_negative_sizes", 16, 16);
    let mut px = [0u8; 4];
    c.viewport(0, 0, -1, 4);
    c.errors("glViewport width -1");
    c.scissor(0, 0, 4, -1);
    c.errors("glScissor height -1");
    c.line_width(0.0);
    c.errors("glLineWidth(0)");
    c.line_width(-1.0);
    c.errors("glLineWidth(-1)");
    c.point_size(0.0);
    c.errors("glPointSize(0)");
    c.point_size(-2.0);
    c.errors("glPointSize(-2)");
    c.draw_arrays(GL_TRIANGLES, 0, -1);
    c.errors("glDrawArrays count -1");
    c.draw_elements(GL_TRIANGLES, -1, GL_UNSIGNED_BYTE, &px);
    c.errors("glDrawElements count -1");
    c.read_pixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, &mut px);
    c.errors("glReadPixels width -1");
    c.vertex_pointer(5, GL_FLOAT, 0, ArraySource::owned(&px));
    c.errors("glVertexPointer size 5");
    c.vertex_pointer(3, GL_FLOAT, -4, ArraySource::owned(&px));
    c.errors("glVertexPointer stride -4");
    c.color_pointer(2, GL_FLOAT, 0, ArraySource::owned(&px));
    c.errors("glColorPointer size 2");
    c.gen_lists(-1);
    c.errors("glGenLists(-1)");
    c.delete_lists(1, -1);
    c.errors("glDeleteLists range -1");
    let (mut lw, mut ps) = ([0f32], [0f32]);
    c.get_floatv(GL_LINE_WIDTH, &mut lw);
    c.get_floatv(GL_POINT_SIZE, &mut ps);
    c.print(format!(
        "line width {} point size {} (unchanged)\n",
        g(lw[0].into(), 6),
        g(ps[0].into(), 6)
    ));
    c.finish();
}

#[test]
fn query_after_calls() {
    let mut c = begin("query_after_calls", 32, 32);
    c.color_4f(0.5, 0.25, 1.0, 0.75);
    c.normal_3f(0.3, -2.0, 0.0);
    c.depth_range(0.2, 0.9);
    c.viewport(1, 2, 30, 28);
    c.clear_color(0.1, 0.9, -0.5, 1.5);
    let mut f = [0f32; 4];
    let mut i = [0i32; 4];
    let mut d = [0f64; 4];
    let mut b = [0u8; 4];
    c.get_floatv(GL_CURRENT_COLOR, &mut f);
    c.print4f("color float", &f);
    c.get_integerv(GL_CURRENT_COLOR, &mut i);
    c.print4i("color int", &i);
    c.get_doublev(GL_CURRENT_COLOR, &mut d);
    let s = format!(
        "color double: {} {} {} {}\n",
        g(d[0], 9),
        g(d[1], 9),
        g(d[2], 9),
        g(d[3], 9)
    );
    c.print(s);
    c.get_booleanv(GL_CURRENT_COLOR, &mut b);
    c.print(format!("color bool: {} {} {} {}\n", b[0], b[1], b[2], b[3]));
    c.get_floatv(GL_CURRENT_NORMAL, &mut f);
    let s = format!(
        "normal float: {} {} {}\n",
        g(f[0].into(), 6),
        g(f[1].into(), 6),
        g(f[2].into(), 6)
    );
    c.print(s);
    c.get_integerv(GL_CURRENT_NORMAL, &mut i);
    c.print(format!("normal int: {} {} {}\n", i[0], i[1], i[2]));
    c.get_integerv(GL_DEPTH_RANGE, &mut i);
    c.print(format!("depth range int: {} {}\n", i[0], i[1]));
    c.get_doublev(GL_DEPTH_RANGE, &mut d);
    let s = format!("depth range double: {} {}\n", g(d[0], 9), g(d[1], 9));
    c.print(s);
    c.get_floatv(GL_VIEWPORT, &mut f);
    c.print4f("viewport float", &f);
    c.get_booleanv(GL_VIEWPORT, &mut b);
    c.print(format!(
        "viewport bool: {} {} {} {}\n",
        b[0], b[1], b[2], b[3]
    ));
    c.get_floatv(GL_COLOR_CLEAR_VALUE, &mut f);
    c.print4f("clear colour (clamped on store?)", &f);
    c.get_integerv(GL_COLOR_CLEAR_VALUE, &mut i);
    c.print4i("clear colour int", &i);
    c.shade_model(GL_FLAT);
    c.get_integerv(GL_SHADE_MODEL, &mut i);
    c.print(format!("GL_SHADE_MODEL: 0x{:04x}\n", i[0]));
    c.line_width(3.5);
    c.get_integerv(GL_LINE_WIDTH, &mut i);
    c.print(format!("GL_LINE_WIDTH int: {}\n", i[0]));
    c.begin(GL_POINTS);
    c.color_3ub(10, 20, 30);
    c.end();
    c.get_floatv(GL_CURRENT_COLOR, &mut f);
    c.print4f("colour set inside Begin/End", &f);
    c.finish();
}
