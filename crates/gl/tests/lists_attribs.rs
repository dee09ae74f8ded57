//! Display lists (GL 2.1 §5.4) and attribute stacks (§6.1.14): what a list replays and what a
//! pop restores, checked against the same calls made directly.

use gl::*;

fn scene(c: &mut Context) {
    c.begin(GL_TRIANGLES);
    c.color_3f(1.0, 0.0, 0.0);
    c.vertex_2f(-0.8, -0.8);
    c.color_3f(0.0, 1.0, 0.0);
    c.vertex_2f(0.8, -0.8);
    c.color_3f(0.0, 0.0, 1.0);
    c.vertex_2f(0.0, 0.8);
    c.end();
}

#[test]
fn a_compiled_list_replays_its_commands() {
    let mut direct = Context::new(24, 24);
    direct.translate_f(0.1, 0.0, 0.0);
    scene(&mut direct);

    let mut c = Context::new(24, 24);
    let l = c.gen_lists(2);
    assert_eq!(l, 1);
    c.new_list(l, GL_COMPILE);
    c.translate_f(0.1, 0.0, 0.0);
    scene(&mut c);
    c.end_list();
    assert_eq!(
        c.to_image(),
        Context::new(24, 24).to_image(),
        "GL_COMPILE draws nothing"
    );
    let mut v = [0.0f32; 16];
    c.get_floatv(GL_MODELVIEW_MATRIX, &mut v);
    assert_eq!(v[12], 0.0, "GL_COMPILE does not execute");
    c.call_list(l);
    assert_eq!(c.to_image(), direct.to_image());
    assert_eq!(c.get_error(), GL_NO_ERROR);
    assert_eq!(c.is_list(l), GL_TRUE);
    c.delete_lists(l, 1);
    assert_eq!(c.is_list(l), GL_FALSE);
}

#[test]
fn compile_and_execute_runs_while_recording() {
    let mut c = Context::new(24, 24);
    c.new_list(5, GL_COMPILE_AND_EXECUTE);
    scene(&mut c);
    let mut idx = [0i32];
    c.get_integerv(GL_LIST_INDEX, &mut idx);
    assert_eq!(idx[0], 5);
    c.end_list();
    let mut direct = Context::new(24, 24);
    scene(&mut direct);
    assert_eq!(c.to_image(), direct.to_image());
}

#[test]
fn vertex_arrays_are_dereferenced_at_compile_time() {
    let mut c = Context::new(24, 24);
    c.enable_client_state(GL_VERTEX_ARRAY);
    c.vertex_pointer(
        2,
        GL_FLOAT,
        0,
        ArraySource::from_f32(&[-0.8, -0.8, 0.8, -0.8, 0.0, 0.8]),
    );
    c.new_list(1, GL_COMPILE);
    c.draw_arrays(GL_TRIANGLES, 0, 3);
    c.end_list();
    // Changing the array afterwards does not change the list.
    c.vertex_pointer(2, GL_FLOAT, 0, ArraySource::from_f32(&[0.0; 6]));
    c.call_list(1);
    let mut direct = Context::new(24, 24);
    direct.begin(GL_TRIANGLES);
    direct.vertex_2f(-0.8, -0.8);
    direct.vertex_2f(0.8, -0.8);
    direct.vertex_2f(0.0, 0.8);
    direct.end();
    assert_eq!(c.to_image(), direct.to_image());
}

#[test]
fn list_errors() {
    let mut c = Context::new(4, 4);
    c.new_list(0, GL_COMPILE);
    assert_eq!(c.get_error(), GL_INVALID_VALUE);
    c.new_list(1, GL_RENDER);
    assert_eq!(c.get_error(), GL_INVALID_ENUM);
    c.end_list();
    assert_eq!(c.get_error(), GL_INVALID_OPERATION);
    c.new_list(1, GL_COMPILE);
    c.new_list(2, GL_COMPILE);
    assert_eq!(c.get_error(), GL_INVALID_OPERATION);
    c.end_list();
    c.gen_lists(-1);
    assert_eq!(c.get_error(), GL_INVALID_VALUE);
    // A list calling itself stops at the nesting limit instead of recursing forever.
    c.new_list(3, GL_COMPILE);
    c.call_list(3);
    c.end_list();
    c.call_list(3);
    assert_eq!(c.get_error(), GL_NO_ERROR);
}

#[test]
fn pop_attrib_restores_the_pushed_groups_only() {
    let mut c = Context::new(4, 4);
    c.push_attrib(GL_LIGHTING_BIT | GL_ENABLE_BIT);
    c.enable(GL_LIGHTING);
    c.enable(GL_DEPTH_TEST);
    c.shade_model(GL_FLAT);
    c.light_fv(GL_LIGHT0, GL_DIFFUSE, &[0.5, 0.5, 0.5, 1.0]);
    c.point_size(3.0);
    c.pop_attrib();
    assert_eq!(c.is_enabled(GL_LIGHTING), GL_FALSE);
    assert_eq!(c.is_enabled(GL_DEPTH_TEST), GL_FALSE);
    let mut v = [0i32];
    c.get_integerv(GL_SHADE_MODEL, &mut v);
    assert_eq!(v[0] as GLenum, GL_SMOOTH);
    let mut d = [0.0f32; 4];
    c.get_light_fv(GL_LIGHT0, GL_DIFFUSE, &mut d);
    assert_eq!(d, [1.0; 4]);
    let mut p = [0.0f32];
    c.get_floatv(GL_POINT_SIZE, &mut p);
    assert_eq!(p[0], 3.0, "GL_POINT_BIT was not pushed");
    assert_eq!(c.get_error(), GL_NO_ERROR);
}

#[test]
fn attrib_stack_limits() {
    let mut c = Context::new(4, 4);
    c.pop_attrib();
    assert_eq!(c.get_error(), GL_STACK_UNDERFLOW);
    for _ in 0..16 {
        c.push_attrib(GL_ALL_ATTRIB_BITS);
    }
    assert_eq!(c.get_error(), GL_NO_ERROR);
    c.push_attrib(GL_ALL_ATTRIB_BITS);
    assert_eq!(c.get_error(), GL_STACK_OVERFLOW);
    c.pop_client_attrib();
    assert_eq!(c.get_error(), GL_STACK_UNDERFLOW);
    c.enable_client_state(GL_VERTEX_ARRAY);
    c.push_client_attrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    c.disable_client_state(GL_VERTEX_ARRAY);
    c.pop_client_attrib();
    assert_eq!(c.is_enabled(GL_VERTEX_ARRAY), GL_TRUE);
}

#[test]
fn stencil_test_and_operations() {
    // GL 2.1 §4.1.5: draw a quad writing 5 where it covers, then draw only where stencil == 5.
    let mut c = Context::new(8, 8);
    c.clear_stencil(1);
    c.clear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    c.enable(GL_STENCIL_TEST);
    c.stencil_func(GL_ALWAYS, 5, 0xff);
    c.stencil_op(GL_KEEP, GL_KEEP, GL_REPLACE);
    c.color_mask(0, 0, 0, 0);
    c.rect_f(-1.0, -1.0, 0.0, 0.0); // lower-left quarter
    c.color_mask(1, 1, 1, 1);
    c.stencil_func(GL_EQUAL, 5, 0xff);
    c.stencil_op(GL_KEEP, GL_KEEP, GL_KEEP);
    c.color_3f(1.0, 0.0, 0.0);
    c.rect_f(-1.0, -1.0, 1.0, 1.0);
    let mut px = [0u8; 8 * 8 * 4];
    c.read_pixels(0, 0, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, &mut px);
    let red = |x: usize, y: usize| px[(y * 8 + x) * 4] == 255;
    assert!(red(1, 1) && red(3, 3), "inside the stencilled quarter");
    assert!(!red(5, 5) && !red(1, 6), "outside it");
    let mut st = [0u8; 64];
    c.read_pixels(0, 0, 8, 8, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &mut st);
    assert_eq!((st[0], st[63]), (5, 1));
    // A partial write mask keeps the other bits, for draws and for glClear.
    c.stencil_mask(0x0f);
    c.clear_stencil(0xff);
    c.clear(GL_STENCIL_BUFFER_BIT);
    c.read_pixels(0, 0, 8, 8, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &mut st);
    assert_eq!((st[0], st[63]), (0x0f, 0x0f));
    c.stencil_op(GL_INCR, GL_INCR, GL_INCR);
    assert_eq!(c.get_error(), GL_NO_ERROR);
    c.stencil_op(GL_ADD, GL_KEEP, GL_KEEP);
    assert_eq!(c.get_error(), GL_INVALID_ENUM);
    let mut v = [0i32];
    c.get_integerv(GL_STENCIL_WRITEMASK, &mut v);
    assert_eq!(v[0], 0x0f);
}
