//! Contexts sharing objects (GLX/EGL share lists, OSMesa's sharelist): a list compiled in one
//! context is called, listed and deleted in the other; an unshared context sees none of it.

use gl::*;

fn triangle(c: &mut Context) {
    c.begin(GL_TRIANGLES);
    c.color_3f(1.0, 0.5, 0.0);
    c.vertex_2f(-0.8, -0.8);
    c.vertex_2f(0.8, -0.8);
    c.vertex_2f(0.0, 0.8);
    c.end();
}

#[test]
fn display_lists_are_shared_between_contexts_that_share_objects() {
    let mut a = Context::new(16, 16);
    let mut b = Context::new(16, 16);
    b.use_shared_objects(a.share_objects());
    assert!(a.share_objects().same(&b.share_objects()));
    let mut alone = Context::new(16, 16);
    assert!(!alone.share_objects().same(&a.share_objects()));

    let l = a.gen_lists(1);
    a.new_list(l, GL_COMPILE);
    triangle(&mut a);
    a.end_list();
    assert_eq!(b.is_list(l), GL_TRUE);
    assert_eq!(alone.is_list(l), GL_FALSE);
    // b's next name skips the shared one.
    assert_eq!(b.gen_lists(1), l + 1);

    let mut direct = Context::new(16, 16);
    triangle(&mut direct);
    b.call_list(l);
    assert_eq!(b.to_image(), direct.to_image());
    alone.call_list(l);
    assert_eq!(alone.to_image(), Context::new(16, 16).to_image());

    b.delete_lists(l, 1);
    assert_eq!(a.is_list(l), GL_FALSE);
    for c in [&mut a, &mut b, &mut alone] {
        assert_eq!(c.get_error(), GL_NO_ERROR);
    }
}

#[test]
fn replace_framebuffer_keeps_state_and_returns_what_was_drawn() {
    let mut c = Context::new(16, 16);
    c.clear_color(0.0, 0.0, 1.0, 1.0);
    c.clear(GL_COLOR_BUFFER_BIT);
    triangle(&mut c);
    let mut direct = Context::new(16, 16);
    direct.clear_color(0.0, 0.0, 1.0, 1.0);
    direct.clear(GL_COLOR_BUFFER_BIT);
    triangle(&mut direct);
    let other = raster::Framebuffer::new(8, 4, ColorFormat::Rgba8, 24, 8);
    let drawn = c.replace_framebuffer(other);
    assert_eq!(drawn.width, 16);
    assert_eq!(c.framebuffer().width, 8);
    let back = c.replace_framebuffer(drawn);
    assert_eq!((back.width, back.height), (8, 4));
    assert_eq!(c.to_image(), direct.to_image());
    let mut cc = [0.0f32; 4];
    c.get_floatv(GL_COLOR_CLEAR_VALUE, &mut cc);
    assert_eq!(cc, [0.0, 0.0, 1.0, 1.0], "state is kept");
}

#[test]
fn copy_attribs_from_copies_only_the_named_groups() {
    let mut src = Context::new(4, 4);
    src.clear_color(0.25, 0.5, 0.75, 1.0);
    src.enable(GL_LIGHTING);
    src.color_4f(0.1, 0.2, 0.3, 0.4);
    let mut dst = Context::new(4, 4);
    dst.copy_attribs_from(&mut src, GL_COLOR_BUFFER_BIT);
    let mut cc = [0.0f32; 4];
    dst.get_floatv(GL_COLOR_CLEAR_VALUE, &mut cc);
    assert_eq!(cc, [0.25, 0.5, 0.75, 1.0]);
    assert_eq!(
        dst.is_enabled(GL_LIGHTING),
        GL_FALSE,
        "GL_ENABLE_BIT not named"
    );
    dst.copy_attribs_from(&mut src, GL_ENABLE_BIT | GL_CURRENT_BIT);
    assert_eq!(dst.is_enabled(GL_LIGHTING), GL_TRUE);
    dst.get_floatv(GL_CURRENT_COLOR, &mut cc);
    assert_eq!(cc, [0.1, 0.2, 0.3, 0.4]);
    let mut depth = [0i32; 1];
    dst.get_integerv(GL_ATTRIB_STACK_DEPTH, &mut depth);
    assert_eq!(depth[0], 0, "the attribute stack is untouched");
    assert_eq!(dst.get_error(), GL_NO_ERROR);
}
