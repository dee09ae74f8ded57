//! An OSMesa implementation loaded with dlopen (RTLD_LOCAL | RTLD_NOW): Mesa's libOSMesa.so.8 or
//! fixedgl's drop-in, both in the same process. Every symbol is looked up in its own library, so
//! the two never see each other's entry points. This is the crate's only `unsafe` code: C calls
//! through the resolved function pointers, with the signatures of GL 1.5 / osmesa.h.

use gl::{GLbitfield, GLboolean, GLdouble, GLenum, GLfloat, GLint, GLsizei};
use libloading::os::unix::{Library, RTLD_LOCAL, RTLD_NOW};
use std::ffi::{c_char, c_void, CStr};
use std::rc::Rc;
use std::sync::Arc;

type OsMesaContext = *mut c_void;

macro_rules! gl_table {
    ($( $field:ident = $sym:literal : fn($($arg:ident : $ty:ty),*) $(-> $ret:ty)? ; )*) => {
        /// The entry points the scenes call, resolved in one library.
        #[derive(Clone, Copy)]
        struct Table {
            $( $field: unsafe extern "C" fn($($ty),*) $(-> $ret)?, )*
        }

        impl Table {
            fn load(lib: &Library) -> Result<Table, String> {
                Ok(Table {
                    $( $field: {
                        // SAFETY: the symbol is the C function of that name in osmesa.h / gl.h,
                        // declared here with that prototype; the pointer is used only while
                        // `lib` is alive (Implementation keeps it in an Rc).
                        let s = unsafe {
                            lib.get::<unsafe extern "C" fn($($ty),*) $(-> $ret)?>(
                                concat!($sym, "\0").as_bytes(),
                            )
                        };
                        *s.map_err(|e| format!("{}: {e}", $sym))?
                    }, )*
                })
            }
        }
    };
}

gl_table! {
    create_context_ext = "OSMesaCreateContextExt": fn(f: GLenum, d: GLint, s: GLint, a: GLint, share: OsMesaContext) -> OsMesaContext;
    make_current = "OSMesaMakeCurrent": fn(c: OsMesaContext, buf: *mut c_void, ty: GLenum, w: GLsizei, h: GLsizei) -> GLboolean;
    destroy_context = "OSMesaDestroyContext": fn(c: OsMesaContext);
    get_string = "glGetString": fn(name: GLenum) -> *const u8;
    get_error = "glGetError": fn() -> GLenum;
    enable = "glEnable": fn(cap: GLenum);
    enable_client_state = "glEnableClientState": fn(a: GLenum);
    matrix_mode = "glMatrixMode": fn(m: GLenum);
    load_identity = "glLoadIdentity": fn();
    push_matrix = "glPushMatrix": fn();
    pop_matrix = "glPopMatrix": fn();
    frustum = "glFrustum": fn(l: GLdouble, r: GLdouble, b: GLdouble, t: GLdouble, n: GLdouble, f: GLdouble);
    ortho = "glOrtho": fn(l: GLdouble, r: GLdouble, b: GLdouble, t: GLdouble, n: GLdouble, f: GLdouble);
    translate_f = "glTranslatef": fn(x: GLfloat, y: GLfloat, z: GLfloat);
    rotate_f = "glRotatef": fn(a: GLfloat, x: GLfloat, y: GLfloat, z: GLfloat);
    light_fv = "glLightfv": fn(l: GLenum, p: GLenum, v: *const GLfloat);
    light_f = "glLightf": fn(l: GLenum, p: GLenum, v: GLfloat);
    light_model_i = "glLightModeli": fn(p: GLenum, v: GLint);
    material_fv = "glMaterialfv": fn(f: GLenum, p: GLenum, v: *const GLfloat);
    material_f = "glMaterialf": fn(f: GLenum, p: GLenum, v: GLfloat);
    shade_model = "glShadeModel": fn(m: GLenum);
    clear_color = "glClearColor": fn(r: GLfloat, g: GLfloat, b: GLfloat, a: GLfloat);
    clear = "glClear": fn(m: GLbitfield);
    begin = "glBegin": fn(m: GLenum);
    end = "glEnd": fn();
    normal_3f = "glNormal3f": fn(x: GLfloat, y: GLfloat, z: GLfloat);
    vertex_3f = "glVertex3f": fn(x: GLfloat, y: GLfloat, z: GLfloat);
    vertex_pointer = "glVertexPointer": fn(size: GLint, ty: GLenum, stride: GLsizei, p: *const c_void);
    normal_pointer = "glNormalPointer": fn(ty: GLenum, stride: GLsizei, p: *const c_void);
    draw_elements = "glDrawElements": fn(m: GLenum, n: GLsizei, ty: GLenum, idx: *const c_void);
    finish = "glFinish": fn();
    pixel_store_i = "glPixelStorei": fn(p: GLenum, v: GLint);
    gen_textures = "glGenTextures": fn(n: GLsizei, out: *mut u32);
    gen_buffers = "glGenBuffers": fn(n: GLsizei, out: *mut u32);
    bind_buffer = "glBindBuffer": fn(target: GLenum, b: u32);
    buffer_data = "glBufferData": fn(target: GLenum, size: isize, data: *const c_void, usage: GLenum);
    bind_texture = "glBindTexture": fn(target: GLenum, t: u32);
    tex_image_2d = "glTexImage2D": fn(target: GLenum, level: GLint, internal: GLint, w: GLsizei, h: GLsizei, border: GLint, f: GLenum, ty: GLenum, data: *const c_void);
    tex_parameter_i = "glTexParameteri": fn(target: GLenum, p: GLenum, v: GLint);
    tex_env_i = "glTexEnvi": fn(target: GLenum, p: GLenum, v: GLint);
    active_texture = "glActiveTexture": fn(unit: GLenum);
    tex_coord_2f = "glTexCoord2f": fn(s: GLfloat, t: GLfloat);
    multi_tex_coord_2f = "glMultiTexCoord2f": fn(unit: GLenum, s: GLfloat, t: GLfloat);
    fog_i = "glFogi": fn(p: GLenum, v: GLint);
    fog_f = "glFogf": fn(p: GLenum, v: GLfloat);
    fog_fv = "glFogfv": fn(p: GLenum, v: *const GLfloat);
    read_pixels = "glReadPixels": fn(x: GLint, y: GLint, w: GLsizei, h: GLsizei, f: GLenum, ty: GLenum, out: *mut c_void);
}

/// One dlopen'ed libOSMesa.so.8.
#[derive(Clone)]
pub struct Implementation {
    /// Keeps the library loaded while its function pointers are in use.
    _lib: Rc<Library>,
    f: Table,
}

impl Implementation {
    /// dlopen `path` with RTLD_LOCAL | RTLD_NOW and resolve every entry point.
    pub fn open(path: &str) -> Result<Implementation, String> {
        // SAFETY: loading runs the library's initialisers; both candidates are OSMesa builds
        // whose initialisers have no preconditions. RTLD_LOCAL keeps their symbols apart.
        let lib = unsafe { Library::open(Some(path), RTLD_LOCAL | RTLD_NOW) }
            .map_err(|e| format!("dlopen {path}: {e}"))?;
        let f = Table::load(&lib)?;
        Ok(Implementation {
            _lib: Rc::new(lib),
            f,
        })
    }

    /// A current RGBA8 context with 24-bit depth and 8-bit stencil rendering into its own
    /// w×h buffer (the only context of this library alive: create one at a time).
    pub fn context(&self, w: usize, h: usize) -> Result<OsMesaGl, String> {
        let mut buffer = vec![0u8; w * h * 4];
        // SAFETY: plain values and a null share list, as osmesa.h allows.
        let ctx =
            unsafe { (self.f.create_context_ext)(gl::GL_RGBA, 24, 8, 0, std::ptr::null_mut()) };
        if ctx.is_null() {
            return Err("OSMesaCreateContextExt returned NULL".into());
        }
        // SAFETY: `buffer` holds w*h RGBA8 pixels and lives (unmoved on the heap) as long as
        // the context: OsMesaGl's Drop unbinds and destroys the context before freeing it.
        let ok = unsafe {
            (self.f.make_current)(
                ctx,
                buffer.as_mut_ptr().cast(),
                gl::GL_UNSIGNED_BYTE,
                w as GLsizei,
                h as GLsizei,
            )
        };
        let g = OsMesaGl {
            imp: self.clone(),
            ctx,
            _buffer: buffer,
            arrays: Vec::new(),
        };
        if ok == 0 {
            return Err("OSMesaMakeCurrent failed".into());
        }
        Ok(g)
    }
}

/// A current OSMesa context of one implementation, driven through its C entry points.
pub struct OsMesaGl {
    imp: Implementation,
    ctx: OsMesaContext,
    /// The colour buffer OSMesa renders into (owned here, read through glReadPixels).
    _buffer: Vec<u8>,
    /// Client arrays handed to gl*Pointer, kept alive while the context may read them.
    arrays: Vec<Arc<[f32]>>,
}

impl Drop for OsMesaGl {
    fn drop(&mut self) {
        // SAFETY: (NULL, NULL) unbinds; then the context we created is destroyed exactly once,
        // before `buffer` is freed.
        unsafe {
            (self.imp.f.make_current)(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0);
            (self.imp.f.destroy_context)(self.ctx);
        }
    }
}

macro_rules! forward {
    ($( $name:ident ( $($arg:ident : $ty:ty),* ) ; )*) => {
        $(
            #[inline]
            fn $name(&mut self, $($arg: $ty),*) {
                // SAFETY: a by-value GL call on this library's current context.
                unsafe { (self.imp.f.$name)($($arg),*) }
            }
        )*
    };
}

impl OsMesaGl {
    /// glGetString as text ("" for NULL).
    pub fn string(&mut self, name: GLenum) -> String {
        // SAFETY: glGetString returns NULL or a static NUL-terminated string.
        unsafe {
            let p = (self.imp.f.get_string)(name);
            if p.is_null() {
                String::new()
            } else {
                CStr::from_ptr(p as *const c_char)
                    .to_string_lossy()
                    .into_owned()
            }
        }
    }
}

impl crate::api::Gl for OsMesaGl {
    forward! {
        enable(cap: GLenum);
        enable_client_state(a: GLenum);
        matrix_mode(m: GLenum);
        load_identity();
        push_matrix();
        pop_matrix();
        frustum(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64);
        ortho(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64);
        translate_f(x: f32, y: f32, z: f32);
        rotate_f(a: f32, x: f32, y: f32, z: f32);
        light_f(l: GLenum, p: GLenum, v: f32);
        light_model_i(p: GLenum, v: GLint);
        material_f(f: GLenum, p: GLenum, v: f32);
        shade_model(m: GLenum);
        clear_color(r: f32, g: f32, b: f32, a: f32);
        clear(m: GLbitfield);
        begin(m: GLenum);
        end();
        normal_3f(x: f32, y: f32, z: f32);
        vertex_3f(x: f32, y: f32, z: f32);
        finish();
        tex_parameter_i(target: GLenum, p: GLenum, v: GLint);
        active_texture(unit: GLenum);
        tex_coord_2f(s: f32, t: f32);
        multi_tex_coord_2f(unit: GLenum, s: f32, t: f32);
        fog_i(p: GLenum, v: GLint);
        fog_f(p: GLenum, v: f32);
    }

    fn new_texture_2d(&mut self) {
        let mut t = 0u32;
        // SAFETY: one name written to `t`.
        unsafe {
            (self.imp.f.gen_textures)(1, &mut t);
            (self.imp.f.bind_texture)(gl::GL_TEXTURE_2D, t);
        }
    }

    fn tex_image_2d_rgba8(&mut self, w: usize, h: usize, rgba: &[u8]) {
        assert_eq!(rgba.len(), w * h * 4);
        // SAFETY: `rgba` holds w*h RGBA8 texels (asserted), read during the call only (unpack
        // alignment 4 divides a row of 4-byte texels).
        unsafe {
            (self.imp.f.tex_image_2d)(
                gl::GL_TEXTURE_2D,
                0,
                gl::GL_RGBA as GLint,
                w as GLsizei,
                h as GLsizei,
                0,
                gl::GL_RGBA,
                gl::GL_UNSIGNED_BYTE,
                rgba.as_ptr().cast(),
            )
        }
    }

    fn new_buffer(&mut self, target: GLenum, bytes: &[u8]) {
        let mut b = 0u32;
        // SAFETY: one name written to `b`; `bytes` is read during glBufferData only.
        unsafe {
            (self.imp.f.gen_buffers)(1, &mut b);
            (self.imp.f.bind_buffer)(target, b);
            (self.imp.f.buffer_data)(
                target,
                bytes.len() as isize,
                bytes.as_ptr().cast(),
                gl::GL_STATIC_DRAW,
            );
        }
    }

    fn vertex_pointer_offset(&mut self, size: GLint, offset: usize) {
        // SAFETY: with a buffer bound to GL_ARRAY_BUFFER the pointer is an offset into it.
        unsafe { (self.imp.f.vertex_pointer)(size, gl::GL_FLOAT, 0, offset as *const c_void) }
    }

    fn normal_pointer_offset(&mut self, offset: usize) {
        // SAFETY: with a buffer bound to GL_ARRAY_BUFFER the pointer is an offset into it.
        unsafe { (self.imp.f.normal_pointer)(gl::GL_FLOAT, 0, offset as *const c_void) }
    }

    fn draw_elements_buffer(&mut self, mode: GLenum, count: usize, offset: usize) {
        // SAFETY: with a buffer bound to GL_ELEMENT_ARRAY_BUFFER the pointer is an offset
        // into it, and the buffer holds `count` indices there (the scene's set-up).
        unsafe {
            (self.imp.f.draw_elements)(
                mode,
                count as GLsizei,
                gl::GL_UNSIGNED_INT,
                offset as *const c_void,
            )
        }
    }

    fn tex_env_i(&mut self, p: GLenum, v: GLint) {
        // SAFETY: a by-value GL call on this library's current context.
        unsafe { (self.imp.f.tex_env_i)(gl::GL_TEXTURE_ENV, p, v) }
    }

    fn fog_fv(&mut self, p: GLenum, v: &[f32; 4]) {
        // SAFETY: 4 readable floats, the most any fog pname reads.
        unsafe { (self.imp.f.fog_fv)(p, v.as_ptr()) }
    }

    fn light_fv(&mut self, l: GLenum, p: GLenum, v: &[f32; 4]) {
        // SAFETY: 4 readable floats, the most any light pname reads.
        unsafe { (self.imp.f.light_fv)(l, p, v.as_ptr()) }
    }

    fn material_fv(&mut self, f: GLenum, p: GLenum, v: &[f32; 4]) {
        // SAFETY: 4 readable floats, the most any material pname reads.
        unsafe { (self.imp.f.material_fv)(f, p, v.as_ptr()) }
    }

    fn vertex_pointer_f32(&mut self, size: GLint, data: Arc<[f32]>) {
        // SAFETY: the array is kept alive in `self.arrays` for the context's lifetime.
        unsafe { (self.imp.f.vertex_pointer)(size, gl::GL_FLOAT, 0, data.as_ptr().cast()) }
        self.arrays.push(data);
    }

    fn normal_pointer_f32(&mut self, data: Arc<[f32]>) {
        // SAFETY: the array is kept alive in `self.arrays` for the context's lifetime.
        unsafe { (self.imp.f.normal_pointer)(gl::GL_FLOAT, 0, data.as_ptr().cast()) }
        self.arrays.push(data);
    }

    fn draw_elements_u32(&mut self, mode: GLenum, idx: &crate::api::Indices) {
        // SAFETY: `idx.u32` holds `count` indices, each < the enabled arrays' length (the
        // meshes are built that way); GL reads them during the call only.
        unsafe {
            (self.imp.f.draw_elements)(
                mode,
                idx.u32.len() as GLsizei,
                gl::GL_UNSIGNED_INT,
                idx.u32.as_ptr().cast(),
            )
        }
    }

    fn read_rgba(&mut self, w: usize, h: usize) -> Vec<u8> {
        let mut out = vec![0u8; w * h * 4];
        // SAFETY: `out` holds w*h RGBA8 pixels with pack alignment 1.
        unsafe {
            (self.imp.f.pixel_store_i)(gl::GL_PACK_ALIGNMENT, 1);
            (self.imp.f.read_pixels)(
                0,
                0,
                w as GLsizei,
                h as GLsizei,
                gl::GL_RGBA,
                gl::GL_UNSIGNED_BYTE,
                out.as_mut_ptr().cast(),
            );
        }
        out
    }

    fn error(&mut self) -> GLenum {
        // SAFETY: no arguments.
        unsafe { (self.imp.f.get_error)() }
    }
}
