//! OSMesaCreateContext's sharelist shares display lists (probed on Mesa 22.3.6: the same calls print
//! "shared 1", the pixel 0 255 0 255, "alone 0"):
//! a list compiled in one context is called from the other; a context created without one sees
//! none of it.

use std::ffi::c_void;

use gl::*;
use OSMesa::osmesa::*;
use OSMesa::*;

#[test]
fn a_sharelist_context_calls_the_lists_of_the_other() {
    let mut a_buf = [0u8; 16 * 16 * 4];
    let mut b_buf = [0u8; 16 * 16 * 4];
    // SAFETY: live contexts, buffers of 16×16 RGBA8 pixels that outlive their use.
    unsafe {
        let a = OSMesaCreateContext(OSMESA_RGBA, std::ptr::null_mut());
        let b = OSMesaCreateContext(OSMESA_RGBA, a);
        let alone = OSMesaCreateContext(OSMESA_RGBA, std::ptr::null_mut());
        assert!(!a.is_null() && !b.is_null() && !alone.is_null());
        assert_eq!(
            OSMesaMakeCurrent(
                a,
                a_buf.as_mut_ptr() as *mut c_void,
                GL_UNSIGNED_BYTE,
                16,
                16
            ),
            1
        );
        let list = glGenLists(1);
        glNewList(list, GL_COMPILE);
        glColor3f(0.0, 1.0, 0.0);
        glRectf(-1.0, -1.0, 1.0, 1.0);
        glEndList();
        assert_eq!(
            OSMesaMakeCurrent(
                b,
                b_buf.as_mut_ptr() as *mut c_void,
                GL_UNSIGNED_BYTE,
                16,
                16
            ),
            1
        );
        assert_eq!(glIsList(list), GL_TRUE);
        glCallList(list);
        glFinish();
        assert_eq!(&b_buf[..4], &[0, 255, 0, 255], "drawn by the shared list");
        assert_eq!(glGetError(), GL_NO_ERROR);
        assert_eq!(
            OSMesaMakeCurrent(
                alone,
                b_buf.as_mut_ptr() as *mut c_void,
                GL_UNSIGNED_BYTE,
                16,
                16
            ),
            1
        );
        assert_eq!(glIsList(list), GL_FALSE);
        OSMesaMakeCurrent(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0);
        for c in [a, b, alone] {
            OSMesaDestroyContext(c);
        }
    }
}
