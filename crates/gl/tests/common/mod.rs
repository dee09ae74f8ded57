//! Helpers shared by the integration tests.

use gl::*;

/// glReadPixels of the `w` × `h` framebuffer as RGBA8, bottom row first.
pub fn read_rgba(c: &mut Context, w: usize, h: usize) -> Vec<u8> {
    let mut out = vec![0u8; w * h * 4];
    c.read_pixels(
        0,
        0,
        w as GLsizei,
        h as GLsizei,
        GL_RGBA,
        GL_UNSIGNED_BYTE,
        &mut out,
    );
    out
}
