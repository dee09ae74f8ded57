//! The C ABI called directly from Rust (the rlib of crates/capi): OSMesaGetProcAddress for every
//! exported name, panics contained at the boundary, null array pointers, calls without a
//! current context, and unimplemented entry points. These are fixedgl's own guarantees (issue 3),
//! not Mesa behaviour: Mesa crashes on most of these null pointers.

use std::ffi::{c_void, CString};

use gl::*;
use OSMesa::osmesa::*;
use OSMesa::*;

/// A current 4×4 RGBA8 context on this thread (each test runs on its own thread).
fn context(buf: &mut [u8; 64]) -> OSMesaContext {
    // SAFETY: no sharelist.
    let c = unsafe { OSMesaCreateContext(OSMESA_RGBA, std::ptr::null_mut()) };
    assert!(!c.is_null());
    // SAFETY: a live context and a 4×4×4-byte buffer.
    assert_eq!(
        unsafe { OSMesaMakeCurrent(c, buf.as_mut_ptr() as *mut c_void, GL_UNSIGNED_BYTE, 4, 4) },
        GL_TRUE
    );
    c
}

fn error() -> GLenum {
    // SAFETY: plain GL call.
    unsafe { glGetError() }
}

#[test]
fn get_proc_address_every_exported_name_and_null_for_unknown() {
    for name in GL_ENTRY_POINTS.iter().chain(&[
        "OSMesaCreateContext",
        "OSMesaGetProcAddress",
        "OSMesaColorClamp",
    ]) {
        let n = CString::new(*name).unwrap();
        // SAFETY: NUL-terminated name.
        assert!(
            !unsafe { OSMesaGetProcAddress(n.as_ptr()) }.is_null(),
            "{name}"
        );
    }
    for bogus in ["glBogusFunctionXYZ", "glBegin2", "", "OSMesaNothing"] {
        let n = CString::new(bogus).unwrap();
        // SAFETY: NUL-terminated name.
        assert!(
            unsafe { OSMesaGetProcAddress(n.as_ptr()) }.is_null(),
            "{bogus}"
        );
    }
    let n = CString::new("glVertex3f").unwrap();
    // SAFETY: NUL-terminated name.
    assert_eq!(
        unsafe { OSMesaGetProcAddress(n.as_ptr()) },
        glVertex3f as *const c_void
    );
}

#[test]
fn a_panic_in_the_core_is_contained_and_recorded() {
    let mut buf = [0u8; 64];
    let c = context(&mut buf);
    let r: u32 = OSMesa::entry::call("test", |_| -> Result<u32, GLenum> { panic!("boom") });
    assert_eq!(r, 0);
    assert_eq!(error(), GL_INVALID_OPERATION);
    assert_eq!(error(), GL_NO_ERROR);
    // SAFETY: live context.
    unsafe { OSMesaDestroyContext(c) };
}

#[test]
fn null_array_pointers_record_invalid_value_and_draw_nothing() {
    let mut buf = [0u8; 64];
    let c = context(&mut buf);
    // SAFETY: GL calls with deliberately null pointers; fixedgl checks them.
    unsafe {
        glLightfv(GL_LIGHT0, GL_POSITION, std::ptr::null());
        assert_eq!(error(), GL_INVALID_VALUE);
        glVertex3fv(std::ptr::null());
        assert_eq!(error(), GL_INVALID_VALUE);
        glLoadMatrixf(std::ptr::null());
        assert_eq!(error(), GL_INVALID_VALUE);
        glGetFloatv(GL_MODELVIEW_MATRIX, std::ptr::null_mut());
        assert_eq!(error(), GL_INVALID_VALUE);
        glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, std::ptr::null_mut());
        assert_eq!(error(), GL_INVALID_VALUE);

        glClearColor(0.0, 0.0, 1.0, 1.0);
        glClear(GL_COLOR_BUFFER_BIT);
        glVertexPointer(2, GL_FLOAT, 0, std::ptr::null());
        glEnableClientState(GL_VERTEX_ARRAY);
        assert_eq!(error(), GL_NO_ERROR);
        glColor3f(1.0, 0.0, 0.0);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        assert_eq!(error(), GL_INVALID_VALUE);
        let idx = [0u8, 1, 2];
        glDrawElements(
            GL_TRIANGLES,
            3,
            GL_UNSIGNED_BYTE,
            idx.as_ptr() as *const c_void,
        );
        assert_eq!(error(), GL_INVALID_VALUE);
        let v = [-1.0f32, -1.0, 3.0, -1.0, -1.0, 3.0];
        glVertexPointer(2, GL_FLOAT, 0, v.as_ptr() as *const c_void);
        glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, std::ptr::null());
        assert_eq!(error(), GL_INVALID_VALUE);
        glFinish();
    }
    assert!(
        buf.chunks_exact(4).all(|p| p == [0, 0, 255, 255]),
        "nothing drawn: {buf:?}"
    );
    // The same draw with a real array covers the buffer.
    let v = [-1.0f32, -1.0, 3.0, -1.0, -1.0, 3.0];
    // SAFETY: a 3-vertex array.
    unsafe {
        glVertexPointer(2, GL_FLOAT, 0, v.as_ptr() as *const c_void);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glFinish();
    }
    assert_eq!(error(), GL_NO_ERROR);
    assert!(
        buf.chunks_exact(4).all(|p| p == [255, 0, 0, 255]),
        "drawn: {buf:?}"
    );
    // SAFETY: live context.
    unsafe { OSMesaDestroyContext(c) };
}

#[test]
fn without_a_current_context_gl_calls_do_nothing() {
    assert!(OSMesaGetCurrentContext().is_null());
    // SAFETY: GL calls with no current context are no-ops.
    unsafe {
        glClear(GL_COLOR_BUFFER_BIT);
        glLightfv(GL_LIGHT0, GL_POSITION, std::ptr::null());
        glAccum(GL_ACCUM, 1.0);
        assert!(glGetString(GL_VENDOR).is_null());
    }
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn unimplemented_entry_points_record_invalid_operation() {
    let mut buf = [0u8; 64];
    let c = context(&mut buf);
    // SAFETY: plain GL calls.
    unsafe {
        glAccum(GL_ACCUM, 1.0);
        assert_eq!(error(), GL_INVALID_OPERATION);
        assert_eq!(glRenderMode(GL_SELECT), 0);
        assert_eq!(error(), GL_INVALID_OPERATION);
        let v = std::ffi::CStr::from_ptr(glGetString(GL_VENDOR) as *const std::ffi::c_char);
        assert_eq!(v.to_str().unwrap(), "fixedgl");
        OSMesaDestroyContext(c);
    }
    assert!(
        OSMesaGetCurrentContext().is_null(),
        "destroying the current context releases it"
    );
}

/// One value for every parameter: `num` for numbers, `addr` for pointers (`len` bytes, zeroed
/// again before each pointer is handed out, since output entry points such as glGenTextures
/// write into it and a later call would read what they wrote as pointers).
struct Arg {
    num: i64,
    addr: usize,
    len: usize,
}

impl OSMesa::entry::SmokeArg for Arg {
    fn num<T: OSMesa::entry::FromSmoke>(&self) -> T {
        T::from_i64(self.num)
    }
    fn ptr<T: OSMesa::entry::FromSmokePtr>(&self) -> T {
        if self.addr != 0 {
            // SAFETY: `addr` addresses the test's scratch of `len` bytes, not borrowed now.
            unsafe { std::ptr::write_bytes(self.addr as *mut u8, 0, self.len) };
        }
        T::from_addr(self.addr)
    }
}

/// Every one of the 484 entry points, called with null pointers and zeros, then with other
/// numbers and pointers into a zeroed scratch area, outside and inside glBegin/glEnd: no crash,
/// no panic out of the library, and the context still renders afterwards.
#[test]
fn every_entry_point_survives_null_and_junk_arguments() {
    std::env::set_var("FIXEDGL_QUIET", "1");
    let mut buf = [0u8; 64];
    let c = context(&mut buf);
    // 4 MiB of zeros, 16-byte aligned: larger than anything the calls below can address (the
    // largest is glBitmap(0x1401, 0x1401, ...): 5121 rows of 641 bytes).
    let mut scratch = vec![0u128; 1 << 18];
    let len = std::mem::size_of_val(&scratch[..]);
    let s = scratch.as_mut_ptr() as usize;
    // Numbers: zero, small, negative, GL_UNSIGNED_BYTE (a valid type) and a large count.
    for (num, addr) in [(0, 0), (1, s), (3, s), (-1, s), (0x1401, s), (1000, s)] {
        for inside in [false, true] {
            // SAFETY: the pointers are null (checked by fixedgl) or address the zeroed scratch.
            unsafe {
                if inside {
                    glBegin(GL_TRIANGLES);
                }
                call_every_entry_point(&Arg { num, addr, len });
                glEnd();
                while glGetError() != GL_NO_ERROR {}
                // The context is still current (calls above may release it: make it current).
                OSMesaMakeCurrent(c, buf.as_mut_ptr() as *mut c_void, GL_UNSIGNED_BYTE, 4, 4);
            }
        }
    }
    // Still a working context (the zero arguments above selected GL_NONE as the draw buffer).
    // SAFETY: plain GL calls on the current context.
    unsafe {
        glRenderMode(GL_RENDER);
        glDrawBuffer(GL_FRONT);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glViewport(0, 0, 4, 4);
        glDisable(GL_LIGHTING);
        glDisable(GL_DEPTH_TEST);
        glClearColor(0.0, 0.0, 0.0, 1.0);
        glClear(GL_COLOR_BUFFER_BIT);
        glColor3f(0.0, 1.0, 0.0);
        glRectf(-1.0, -1.0, 1.0, 1.0);
        glFinish();
    }
    assert_eq!(&buf[..4], &[0, 255, 0, 255]);
    // SAFETY: live context.
    unsafe { OSMesaDestroyContext(c) };
}

/// The entry points of every extension GL_EXTENSIONS advertises resolve (by their extension
/// names) through OSMesaGetProcAddress; an advertised extension without a list here fails.
#[test]
fn advertised_extensions_have_their_entry_points() {
    let mut buf = [0u8; 64];
    let c = context(&mut buf);
    // SAFETY: glGetString returns a NUL-terminated static string.
    let ext =
        unsafe { std::ffi::CStr::from_ptr(glGetString(GL_EXTENSIONS) as *const std::ffi::c_char) };
    let ext = ext.to_str().unwrap().to_string();
    let entry_points: &[(&str, &[&str])] = &[
        ("GL_WIN_phong_shading", &[]),
        ("GL_EXT_separate_specular_color", &[]),
        ("GL_EXT_rescale_normal", &[]),
        ("GL_EXT_bgra", &[]),
        ("GL_EXT_abgr", &[]),
        ("GL_EXT_packed_pixels", &[]),
        ("GL_EXT_stencil_wrap", &[]),
        ("GL_EXT_draw_range_elements", &["glDrawRangeElementsEXT"]),
        (
            "GL_EXT_multi_draw_arrays",
            &["glMultiDrawArraysEXT", "glMultiDrawElementsEXT"],
        ),
        (
            "GL_ARB_window_pos",
            &[
                "glWindowPos2dARB",
                "glWindowPos2fvARB",
                "glWindowPos2iARB",
                "glWindowPos2svARB",
                "glWindowPos3dvARB",
                "glWindowPos3fARB",
                "glWindowPos3ivARB",
                "glWindowPos3sARB",
            ],
        ),
        ("GL_ARB_provoking_vertex", &["glProvokingVertex"]),
        ("GL_EXT_provoking_vertex", &["glProvokingVertexEXT"]),
        (
            "GL_ARB_transpose_matrix",
            &[
                "glLoadTransposeMatrixfARB",
                "glLoadTransposeMatrixdARB",
                "glMultTransposeMatrixfARB",
                "glMultTransposeMatrixdARB",
            ],
        ),
        (
            "GL_EXT_secondary_color",
            &[
                "glSecondaryColor3fEXT",
                "glSecondaryColor3ubvEXT",
                "glSecondaryColorPointerEXT",
            ],
        ),
        (
            "GL_ARB_vertex_buffer_object",
            &[
                "glBindBufferARB",
                "glBufferDataARB",
                "glMapBufferARB",
                "glGetBufferPointervARB",
            ],
        ),
        (
            "GL_ARB_multitexture",
            &[
                "glActiveTextureARB",
                "glClientActiveTextureARB",
                "glMultiTexCoord1dARB",
            ],
        ),
        (
            "GL_EXT_fog_coord",
            &["glFogCoordfEXT", "glFogCoordfvEXT", "glFogCoorddEXT"],
        ),
        (
            "GL_ARB_point_parameters",
            &["glPointParameterfARB", "glPointParameterfvARB"],
        ),
        (
            "GL_EXT_point_parameters",
            &["glPointParameterfEXT", "glPointParameterfvEXT"],
        ),
        ("GL_EXT_blend_color", &["glBlendColorEXT"]),
        ("GL_EXT_blend_minmax", &["glBlendEquationEXT"]),
        ("GL_EXT_blend_func_separate", &["glBlendFuncSeparateEXT"]),
        (
            "GL_ARB_texture_compression",
            &[
                "glCompressedTexImage1DARB",
                "glCompressedTexImage2DARB",
                "glCompressedTexImage3DARB",
            ],
        ),
        (
            "GL_EXT_texture3D",
            &["glTexImage3DEXT", "glTexSubImage3DEXT"],
        ),
        ("GL_EXT_blend_subtract", &[]),
        ("GL_ARB_texture_cube_map", &[]),
        ("GL_EXT_texture_lod_bias", &[]),
        ("GL_ARB_texture_env_combine", &[]),
        ("GL_ARB_texture_env_dot3", &[]),
        ("GL_ARB_texture_env_crossbar", &[]),
        ("GL_ARB_texture_env_add", &[]),
        ("GL_EXT_texture_env_add", &[]),
        ("GL_EXT_texture_env_combine", &[]),
        ("GL_EXT_texture_env_dot3", &[]),
        ("GL_ARB_depth_texture", &[]),
        ("GL_ARB_shadow", &[]),
        ("GL_ARB_texture_border_clamp", &[]),
        ("GL_ARB_texture_mirrored_repeat", &[]),
        ("GL_SGIS_generate_mipmap", &[]),
        ("GL_SGIS_texture_edge_clamp", &[]),
        ("GL_EXT_texture_edge_clamp", &[]),
        ("GL_SGIS_texture_lod", &[]),
        ("GL_ARB_texture_non_power_of_two", &[]),
        ("GL_EXT_texture_compression_s3tc", &[]),
        (
            "GL_ARB_occlusion_query",
            &[
                "glGenQueriesARB",
                "glBeginQueryARB",
                "glGetQueryObjectuivARB",
            ],
        ),
    ];
    for e in ext.split_whitespace() {
        let Some((_, names)) = entry_points.iter().find(|(n, _)| *n == e) else {
            panic!("{e} is advertised but this test does not know its entry points");
        };
        for name in *names {
            let n = CString::new(*name).unwrap();
            // SAFETY: NUL-terminated name.
            assert!(
                !unsafe { OSMesaGetProcAddress(n.as_ptr()) }.is_null(),
                "{e}: {name}"
            );
        }
    }
    // SAFETY: live context.
    unsafe { OSMesaDestroyContext(c) };
}

#[test]
fn a_buffer_of_64_mb_is_written_whole_at_glfinish() {
    // 4096 × 4096 RGBA8: the size from which glFinish's copy uses streaming stores.
    let (w, h) = (4096usize, 4096usize);
    let mut buf = vec![0xEEu8; w * h * 4];
    // SAFETY: no sharelist.
    let c = unsafe { OSMesaCreateContext(OSMESA_RGBA, std::ptr::null_mut()) };
    assert!(!c.is_null());
    // SAFETY: a live context and a w×h×4-byte buffer that outlives its use below.
    unsafe {
        assert_eq!(
            OSMesaMakeCurrent(
                c,
                buf.as_mut_ptr() as *mut c_void,
                GL_UNSIGNED_BYTE,
                w as i32,
                h as i32
            ),
            GL_TRUE
        );
        glClearColor(0.2, 0.4, 0.6, 0.8);
        glClear(GL_COLOR_BUFFER_BIT);
        // A scissored band of another colour, starting at an odd column.
        glEnable(GL_SCISSOR_TEST);
        glScissor(1001, 2000, 1234, 77);
        glClearColor(1.0, 0.0, 0.5, 1.0);
        glClear(GL_COLOR_BUFFER_BIT);
        glFinish();
    }
    let mut read = vec![0u8; w * h * 4];
    // SAFETY: `read` holds w×h RGBA8 pixels (pack alignment 4 divides the 16 KB rows).
    unsafe {
        glReadPixels(
            0,
            0,
            w as i32,
            h as i32,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            read.as_mut_ptr().cast(),
        );
    }
    assert_eq!(error(), GL_NO_ERROR);
    // Row 0 of the buffer is the bottom row (OSMESA_Y_UP), as glReadPixels returns it.
    assert!(buf == read, "the user buffer differs from glReadPixels");
    let px = |x: usize, y: usize| &buf[(y * w + x) * 4..(y * w + x) * 4 + 4];
    assert_eq!(px(0, 0), [51, 102, 153, 204]);
    assert_eq!(px(1001, 2000), [255, 0, 128, 255]);
    assert_eq!(px(1000, 2000), [51, 102, 153, 204]);
    assert_eq!(px(2234, 2076), [255, 0, 128, 255]);
    assert_eq!(px(2235, 2076), [51, 102, 153, 204]);
    // SAFETY: the context is live and no longer used.
    unsafe { OSMesaDestroyContext(c) };
}
