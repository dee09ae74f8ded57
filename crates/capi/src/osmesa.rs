//! The OSMesa API (Mesa's include/GL/osmesa.h, behaving as mesa-behaviour.md §5 describes):
//! contexts, binding a caller's image buffer, writing the rendered image into it at
//! glFlush/glFinish, and the buffer queries.

use std::ffi::{c_char, c_void, CStr};
use std::sync::atomic::AtomicBool;

use gl::*;
use raster::framebuffer::ColorBuffer;
use raster::ColorFormat;

use crate::entry::{self, note_once};

pub const OSMESA_COLOR_INDEX: GLenum = GL_COLOR_INDEX;
pub const OSMESA_RGBA: GLenum = GL_RGBA;
pub const OSMESA_BGRA: GLenum = 0x1;
pub const OSMESA_ARGB: GLenum = 0x2;
pub const OSMESA_RGB: GLenum = GL_RGB;
pub const OSMESA_BGR: GLenum = 0x4;
pub const OSMESA_RGB_565: GLenum = 0x5;
pub const OSMESA_ROW_LENGTH: GLint = 0x10;
pub const OSMESA_Y_UP: GLint = 0x11;
pub const OSMESA_WIDTH: GLint = 0x20;
pub const OSMESA_HEIGHT: GLint = 0x21;
pub const OSMESA_FORMAT: GLint = 0x22;
pub const OSMESA_TYPE: GLint = 0x23;
pub const OSMESA_MAX_WIDTH: GLint = 0x24;
pub const OSMESA_MAX_HEIGHT: GLint = 0x25;
pub const OSMESA_DEPTH_BITS: i32 = 0x30;
pub const OSMESA_STENCIL_BITS: i32 = 0x31;
pub const OSMESA_ACCUM_BITS: i32 = 0x32;
pub const OSMESA_PROFILE: i32 = 0x33;
pub const OSMESA_CORE_PROFILE: i32 = 0x34;
pub const OSMESA_COMPAT_PROFILE: i32 = 0x35;
pub const OSMESA_CONTEXT_MAJOR_VERSION: i32 = 0x36;
pub const OSMESA_CONTEXT_MINOR_VERSION: i32 = 0x37;
/// SWRAST_MAX_WIDTH / HEIGHT.
pub const MAX_SIZE: GLint = 16384;

/// The depth/stencil buffer format Mesa picks for the requested sizes (osmesa.c).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DepthFormat {
    None,
    Z16,
    Z24X8,
    Z24S8,
    S8,
}

/// An OSMesa context: the core GL context plus the caller's buffer binding.
pub struct OsContext {
    pub gl: Option<gl::Context>,
    pub format: GLenum,
    pub depth: DepthFormat,
    pub accum_bits: i32,
    pub buffer: *mut c_void,
    pub ty: GLenum,
    pub width: i32,
    pub height: i32,
    pub row_length: i32,
    pub y_up: bool,
    /// OSMesaGetDepthBuffer's private copy (32-bit words, or 16-bit values in the low half).
    pub depth_copy: Option<Vec<u32>>,
    pub depth_copy16: Vec<u16>,
    /// An error recorded by the C layer itself (GL allows several error flags, §2.5).
    pub error: GLenum,
    /// The core's framebuffer generation last copied into the user buffer.
    pub written_generation: u64,
    /// The objects (display lists) this context shares with those created to share them.
    pub objects: gl::SharedObjects,
    /// The window-system binding of a GLX or EGL context (crate::winsys).
    pub ws: crate::winsys::Binding,
    /// glSelectBuffer's and glFeedbackBuffer's caller memory (filled when glRenderMode
    /// returns) and its length.
    pub select_buffer: (*mut GLuint, usize),
    pub feedback_buffer: (*mut GLfloat, usize),
}

impl OsContext {
    /// The core context (present once the context has been made current).
    pub fn core(&mut self) -> Result<&mut gl::Context, GLenum> {
        self.gl.as_mut().ok_or(GL_INVALID_OPERATION)
    }

    /// Records `e` in the C layer's error flag unless one is pending.
    pub fn record_error(&mut self, e: GLenum) {
        if self.error == GL_NO_ERROR {
            self.error = e;
        }
    }

    fn bytes_per_pixel(&self) -> usize {
        let comps = match self.format {
            OSMESA_RGB => 3,
            OSMESA_RGB_565 => 1,
            _ => 4,
        };
        comps
            * match self.ty {
                GL_UNSIGNED_BYTE => 1,
                GL_FLOAT => 4,
                _ => 2,
            }
    }

    /// Writes the framebuffer into the caller's buffer (Mesa's flush_front) and refreshes the
    /// OSMesaGetDepthBuffer copy if one was taken.
    pub fn write_user_buffer(&mut self) {
        if let Some(g) = self.gl.as_mut() {
            g.framebuffer();
        }
        let Some(g) = self.gl.as_ref() else { return };
        if self.buffer.is_null() {
            return;
        }
        // framebuffer() above waited for the rasterizing threads.
        let Some(fb) = g.framebuffer_as_drawn() else {
            return;
        };
        let (w, h) = (
            fb.width.min(self.width as usize),
            fb.height.min(self.height as usize),
        );
        let bpp = self.bytes_per_pixel();
        let row_px = if self.row_length > 0 {
            self.row_length as usize
        } else {
            self.width as usize
        };
        let stride = bpp * row_px;
        // Mesa reorders BGRA/ARGB only for 8-bit buffers; 16-bit and float buffers of those
        // formats receive RGBA order (observed on Mesa 22.3.6, examples/c/api.c).
        let order: [usize; 4] = match (self.format, self.ty) {
            (OSMESA_BGRA, GL_UNSIGNED_BYTE) => [2, 1, 0, 3],
            (OSMESA_ARGB, GL_UNSIGNED_BYTE) => [3, 0, 1, 2],
            _ => [0, 1, 2, 3],
        };
        if (self.format, self.ty) == (OSMESA_RGB, GL_UNSIGNED_SHORT) {
            // Mesa 22.3.6 writes zeros into an RGB/GL_UNSIGNED_SHORT buffer (examples/c/api.c);
            // fixedgl matches it.
            for y in 0..h {
                // SAFETY: as below: `height` rows of `stride` bytes.
                let row = unsafe {
                    std::slice::from_raw_parts_mut(
                        (self.buffer as *mut u8).add(y * stride),
                        bpp * w,
                    )
                };
                row.fill(0);
            }
            if self.depth_copy.is_some() {
                self.take_depth_copy();
            }
            return;
        }
        if let (ColorBuffer::Rgba8(v), OSMESA_RGBA, GL_UNSIGNED_BYTE) =
            (&fb.color, self.format, self.ty)
        {
            // Same layout: row copies, on the worker threads for large buffers.
            if h > 0 && w > 0 {
                // SAFETY: the caller's buffer holds `height` rows of `stride` bytes
                // (OSMesaMakeCurrent's contract, with OSMESA_ROW_LENGTH ≥ width when set); the
                // slice ends with the last row's `w` pixels (1 ≤ h ≤ height, 4·w ≤ stride).
                let dst = unsafe {
                    let len = (self.height as usize - 1) * stride + bpp * w;
                    std::slice::from_raw_parts_mut(self.buffer as *mut u8, len)
                };
                let (y_up, height, fw) = (self.y_up, self.height as usize, fb.stride);
                // Buffers of 64 MB and more are written with streaming stores: their lines
                // would leave the cache before the application reads them anyway, and
                // ordinary stores first read each line from memory.
                let streamed = bpp * w * h >= 64 << 20;
                let copy_row = |(r, row): (usize, &mut [u8])| {
                    // Buffer row r holds framebuffer row y.
                    let y = if y_up { r } else { height - 1 - r };
                    if y < h {
                        let src = v[y * fw..y * fw + w].as_flattened();
                        if streamed {
                            copy_streamed(&mut row[..bpp * w], src);
                        } else {
                            row[..bpp * w].copy_from_slice(src);
                        }
                    }
                };
                if h * w >= 1 << 20 && raster::threads::raster_threads() >= 2 {
                    use rayon::prelude::*;
                    raster::threads::pool()
                        .install(|| dst.par_chunks_mut(stride).enumerate().for_each(copy_row));
                } else {
                    dst.chunks_mut(stride).enumerate().for_each(copy_row);
                }
            }
            if self.depth_copy.is_some() {
                self.take_depth_copy();
            }
            return;
        }
        let comps = if self.format == OSMESA_RGB { 3 } else { 4 };
        for y in 0..h {
            let dst_row = if self.y_up {
                y
            } else {
                self.height as usize - 1 - y
            };
            // SAFETY: the caller's buffer holds `height` rows of `stride` bytes (OSMesaMakeCurrent's
            // contract, with OSMESA_ROW_LENGTH ≥ width when set).
            let row = unsafe {
                std::slice::from_raw_parts_mut(
                    (self.buffer as *mut u8).add(dst_row * stride),
                    bpp * w,
                )
            };
            for x in 0..w {
                let px = &mut row[x * bpp..(x + 1) * bpp];
                let i = fb.index(x, y);
                // The core's colour buffer matches the user type chosen at the first
                // MakeCurrent; a later MakeCurrent with another type converts from it.
                let rgba: [f32; 4] = match &fb.color {
                    ColorBuffer::Rgba8(v) if self.ty == GL_UNSIGNED_BYTE => {
                        for k in 0..comps {
                            px[k] = v[i][order[k]];
                        }
                        continue;
                    }
                    ColorBuffer::Rgba8(v) => v[i].map(|c| c as f32 / 255.0),
                    ColorBuffer::RgbaF32(v) => v[i],
                };
                let unorm = |c: f32, m: f32| (c.clamp(0.0, 1.0) * m).round_ties_even();
                match self.ty {
                    GL_UNSIGNED_BYTE => {
                        for k in 0..comps {
                            px[k] = unorm(rgba[order[k]], 255.0) as u8;
                        }
                    }
                    // Stored as rendered: fragment clamping is the core's (glClampColor).
                    GL_FLOAT => {
                        for k in 0..comps {
                            px[k * 4..k * 4 + 4].copy_from_slice(&rgba[order[k]].to_ne_bytes());
                        }
                    }
                    GL_UNSIGNED_SHORT_5_6_5 => {
                        let q = |c: f32, m: f32| unorm(c, m) as u16;
                        let p =
                            (q(rgba[0], 31.0) << 11) | (q(rgba[1], 63.0) << 5) | q(rgba[2], 31.0);
                        px.copy_from_slice(&p.to_ne_bytes());
                    }
                    _ => {
                        for k in 0..comps {
                            let c = unorm(rgba[order[k]], 65535.0) as u16;
                            px[k * 2..k * 2 + 2].copy_from_slice(&c.to_ne_bytes());
                        }
                    }
                }
            }
        }
        if self.depth_copy.is_some() {
            self.take_depth_copy();
        }
    }

    /// Copies the depth (and stencil) buffer into the private OSMesaGetDepthBuffer copy.
    pub fn take_depth_copy(&mut self) {
        let Some(g) = self.gl.as_mut() else { return };
        let fb = g.framebuffer();
        let n = fb.width * fb.height;
        let depth = fb.depth.as_ref();
        let copy = self.depth_copy.get_or_insert_with(Vec::new);
        copy.resize(n, 0);
        for (y, row) in copy.chunks_mut(fb.width.max(1)).enumerate() {
            for (x, w) in row.iter_mut().enumerate() {
                let i = fb.index(x, y);
                let d = depth.map_or(0, |d| d.values[i]);
                let s = fb.stencil.as_ref().map_or(0, |s| s[i] as u32);
                *w = match self.depth {
                    DepthFormat::Z24S8 => (d & 0xFF_FFFF) | (s << 24),
                    _ => d,
                };
            }
        }
        if self.depth == DepthFormat::Z16 {
            self.depth_copy16.clear();
            self.depth_copy16.extend(copy.iter().map(|&d| d as u16));
        }
    }
}

fn depth_format(depth: i32, stencil: i32) -> DepthFormat {
    if depth > 0 && stencil > 0 {
        DepthFormat::Z24S8
    } else if stencil > 0 {
        DepthFormat::S8
    } else if depth >= 24 {
        DepthFormat::Z24X8
    } else if depth >= 16 {
        DepthFormat::Z16
    } else {
        DepthFormat::None
    }
}

/// A new context (not yet current) sharing the objects of `share`, if not null.
///
/// # Safety
/// `share` is null or a live context.
pub unsafe fn create(
    format: GLenum,
    depth: i32,
    stencil: i32,
    accum: i32,
    share: OSMesaContext,
) -> *mut OsContext {
    if !matches!(
        format,
        OSMESA_COLOR_INDEX
            | OSMESA_RGBA
            | OSMESA_BGRA
            | OSMESA_ARGB
            | OSMESA_RGB
            | OSMESA_BGR
            | OSMESA_RGB_565
    ) {
        return std::ptr::null_mut();
    }
    Box::into_raw(Box::new(OsContext {
        gl: None,
        format,
        depth: depth_format(depth, stencil),
        accum_bits: accum,
        buffer: std::ptr::null_mut(),
        ty: 0,
        width: 0,
        height: 0,
        row_length: 0,
        y_up: true,
        depth_copy: None,
        depth_copy16: Vec::new(),
        error: GL_NO_ERROR,
        written_generation: 0,
        // SAFETY: `share` is null or a live context (the callers' contract).
        objects: unsafe { share.as_ref() }
            .map_or_else(gl::SharedObjects::new, |s| s.objects.clone()),
        ws: Default::default(),
        select_buffer: (std::ptr::null_mut(), 0),
        feedback_buffer: (std::ptr::null_mut(), 0),
    }))
}

/// Runs `f`, turning a panic into `fallback` (no panic crosses the C ABI).
fn guard<R>(fallback: R, f: impl FnOnce() -> R) -> R {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)).unwrap_or_else(|_| {
        eprintln!("fixedgl: internal error in the OSMesa layer");
        fallback
    })
}

pub type OSMesaContext = *mut OsContext;

/// # Safety
/// `sharelist` is null or a live context.
#[no_mangle]
pub unsafe extern "C" fn OSMesaCreateContext(
    format: GLenum,
    sharelist: OSMesaContext,
) -> OSMesaContext {
    // SAFETY: same contract.
    unsafe { OSMesaCreateContextExt(format, 24, 8, 0, sharelist) }
}

/// # Safety
/// `sharelist` is null or a live context.
#[no_mangle]
pub unsafe extern "C" fn OSMesaCreateContextExt(
    format: GLenum,
    depth_bits: GLint,
    stencil_bits: GLint,
    accum_bits: GLint,
    sharelist: OSMesaContext,
) -> OSMesaContext {
    guard(std::ptr::null_mut(), || {
        if depth_bits < 0 || stencil_bits < 0 || accum_bits < 0 {
            return std::ptr::null_mut();
        }
        // SAFETY: the caller's contract.
        unsafe { create(format, depth_bits, stencil_bits, accum_bits, sharelist) }
    })
}

/// # Safety
/// `attrib_list` is a zero-terminated list of (name, value) pairs.
#[no_mangle]
pub unsafe extern "C" fn OSMesaCreateContextAttribs(
    attrib_list: *const i32,
    sharelist: OSMesaContext,
) -> OSMesaContext {
    guard(std::ptr::null_mut(), || {
        let (mut format, mut depth, mut stencil, mut accum) = (OSMESA_RGBA, 0, 0, 0);
        let (mut major, mut minor) = (1, 0);
        let mut i = 0;
        while !attrib_list.is_null() {
            // SAFETY: the list is zero-terminated; a non-zero name is followed by its value.
            let name = unsafe { *attrib_list.add(i) };
            if name == 0 {
                break;
            }
            // SAFETY: as above.
            let value = unsafe { *attrib_list.add(i + 1) };
            match name {
                OSMESA_FORMAT_ATTR => format = value as GLenum,
                OSMESA_DEPTH_BITS => depth = value,
                OSMESA_STENCIL_BITS => stencil = value,
                OSMESA_ACCUM_BITS => accum = value,
                OSMESA_PROFILE => {
                    if value == OSMESA_CORE_PROFILE {
                        eprintln!("fixedgl: OSMESA_CORE_PROFILE is not available (fixedgl is OpenGL 1.5 compatibility)");
                        return std::ptr::null_mut();
                    } else if value != OSMESA_COMPAT_PROFILE {
                        return std::ptr::null_mut();
                    }
                }
                OSMESA_CONTEXT_MAJOR_VERSION => major = value,
                OSMESA_CONTEXT_MINOR_VERSION => minor = value,
                _ => {
                    eprintln!("Bad attribute in OSMesaCreateContextAttribs()");
                    return std::ptr::null_mut();
                }
            }
            if matches!(
                name,
                OSMESA_DEPTH_BITS | OSMESA_STENCIL_BITS | OSMESA_ACCUM_BITS
            ) && value < 0
            {
                return std::ptr::null_mut();
            }
            i += 2;
        }
        if (major, minor) > (1, 5) {
            eprintln!("fixedgl: OpenGL {major}.{minor} requested; fixedgl provides OpenGL 1.5");
            return std::ptr::null_mut();
        }
        // SAFETY: the caller's contract.
        unsafe { create(format, depth, stencil, accum, sharelist) }
    })
}

/// OSMESA_FORMAT in an attribute list (osmesa.h's 0x22, the same value as OSMESA_FORMAT).
const OSMESA_FORMAT_ATTR: i32 = 0x22;

/// # Safety
/// `ctx` is null or a context from OSMesaCreateContext* not yet destroyed.
#[no_mangle]
pub unsafe extern "C" fn OSMesaDestroyContext(ctx: OSMesaContext) {
    if ctx.is_null() {
        return;
    }
    if entry::current() == ctx {
        entry::set_current(std::ptr::null_mut());
    }
    entry::forget_context(ctx);
    guard((), || {
        // SAFETY: `ctx` came from Box::into_raw in `create` and is destroyed once.
        drop(unsafe { Box::from_raw(ctx) });
    })
}

/// `dst.copy_from_slice(src)` with non-temporal stores for the 16-byte-aligned part of `dst`
/// (fenced before returning).
fn copy_streamed(dst: &mut [u8], src: &[u8]) {
    assert_eq!(dst.len(), src.len(), "copy_streamed: equal lengths");
    #[cfg(target_arch = "x86_64")]
    {
        use std::arch::x86_64::{__m128i, _mm_loadu_si128, _mm_sfence, _mm_stream_si128};
        let head = dst.as_ptr().align_offset(16).min(dst.len());
        let body = (dst.len() - head) / 16 * 16;
        dst[..head].copy_from_slice(&src[..head]);
        // SAFETY: SSE2 is part of x86-64; dst[head..head + body] is 16-byte aligned and both
        // ranges lie inside their slices (body ≤ len − head); the loads are unaligned; the
        // fence orders the streaming stores before anything after the call.
        unsafe {
            let (d, s) = (dst.as_mut_ptr().add(head), src.as_ptr().add(head));
            for k in (0..body).step_by(16) {
                let x = _mm_loadu_si128(s.add(k) as *const __m128i);
                _mm_stream_si128(d.add(k) as *mut __m128i, x);
            }
            _mm_sfence();
        }
        dst[head + body..].copy_from_slice(&src[head + body..]);
    }
    #[cfg(not(target_arch = "x86_64"))]
    dst.copy_from_slice(src);
}

/// The core colour buffer format for a user buffer type, or None if Mesa rejects the pair.
fn color_format(format: GLenum, ty: GLenum) -> Option<ColorFormat> {
    match (format, ty) {
        (OSMESA_RGBA | OSMESA_BGRA | OSMESA_ARGB | OSMESA_RGB, GL_UNSIGNED_BYTE) => {
            Some(ColorFormat::Rgba8)
        }
        (OSMESA_RGBA | OSMESA_BGRA | OSMESA_ARGB | OSMESA_RGB, GL_UNSIGNED_SHORT | GL_FLOAT) => {
            Some(ColorFormat::RgbaF32)
        }
        (OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5) => Some(ColorFormat::RgbaF32),
        _ => None,
    }
}

/// # Safety
/// `ctx` is null or a live context; `buffer` holds `height` rows of the format's pixels.
#[no_mangle]
pub unsafe extern "C" fn OSMesaMakeCurrent(
    ctx: OSMesaContext,
    buffer: *mut c_void,
    ty: GLenum,
    width: GLsizei,
    height: GLsizei,
) -> GLboolean {
    if ctx.is_null() && buffer.is_null() {
        entry::set_current(std::ptr::null_mut());
        return GL_TRUE;
    }
    if ctx.is_null()
        || buffer.is_null()
        || width < 1
        || height < 1
        || width > MAX_SIZE
        || height > MAX_SIZE
    {
        return GL_FALSE;
    }
    // SAFETY: a live context, used by this thread only while current here.
    let c = unsafe { &mut *ctx };
    let Some(cf) = color_format(c.format, ty) else {
        eprintln!("OSMesaMakeCurrent(unsupported format/type)");
        return GL_FALSE;
    };
    guard(GL_FALSE, || {
        let (d, s) = match c.depth {
            DepthFormat::None => (0, 0),
            DepthFormat::Z16 => (16, 0),
            DepthFormat::Z24X8 => (24, 0),
            DepthFormat::Z24S8 => (24, 8),
            DepthFormat::S8 => (0, 8),
        };
        match c.gl.as_mut() {
            None => {
                let mut g = gl::Context::with_format(width as usize, height as usize, cf, d, s);
                g.use_shared_objects(c.objects.clone());
                if cf == ColorFormat::RgbaF32 && ty != GL_FLOAT {
                    // A fixed-point user buffer: fragment colours are clamped (GL 3.0 FIXED_ONLY).
                    g.clamp_color(GL_CLAMP_FRAGMENT_COLOR, GL_TRUE as GLenum);
                }
                if c.accum_bits > 0 {
                    g.set_accum_bits(16);
                }
                c.gl = Some(g);
            }
            Some(g) => {
                let fb = g.framebuffer();
                let have = match fb.color {
                    ColorBuffer::Rgba8(_) => ColorFormat::Rgba8,
                    ColorBuffer::RgbaF32(_) => ColorFormat::RgbaF32,
                };
                if have != cf {
                    static RETYPE: AtomicBool = AtomicBool::new(false);
                    note_once(
                        &RETYPE,
                        "OSMesaMakeCurrent with another buffer type keeps the colour precision of the first binding",
                    );
                }
                if fb.width != width as usize || fb.height != height as usize {
                    g.resize(width as usize, height as usize);
                }
            }
        }
        // The channel sizes glGet reports are the user buffer's, as Mesa's (examples/c/api.c).
        let bits = match ty {
            GL_UNSIGNED_SHORT_5_6_5 => [5, 6, 5, 0],
            GL_UNSIGNED_SHORT => [16; 4],
            GL_FLOAT => [32; 4],
            _ => [8; 4],
        };
        let alpha = if c.format == OSMESA_RGB { 0 } else { bits[3] };
        if let Some(g) = c.gl.as_mut() {
            g.set_reported_color_bits(Some([bits[0], bits[1], bits[2], alpha]));
        }
        c.buffer = buffer;
        c.ty = ty;
        c.width = width;
        c.height = height;
        entry::set_current(ctx);
        GL_TRUE
    })
}

#[no_mangle]
pub extern "C" fn OSMesaGetCurrentContext() -> OSMesaContext {
    entry::current()
}

#[no_mangle]
pub extern "C" fn OSMesaPixelStore(pname: GLint, value: GLint) {
    let p = entry::current();
    if p.is_null() {
        return;
    }
    // SAFETY: the current context of this thread.
    let c = unsafe { &mut *p };
    match pname {
        OSMESA_ROW_LENGTH => {
            if value < 0 {
                eprintln!("OSMesaPixelStore(value)");
            } else {
                c.row_length = value;
            }
        }
        OSMESA_Y_UP => c.y_up = value != 0,
        _ => eprintln!("OSMesaPixelStore(pname)"),
    }
}

/// # Safety
/// `value` is null or points at a writable GLint.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetIntegerv(pname: GLint, value: *mut GLint) {
    let p = entry::current();
    if value.is_null() {
        return;
    }
    // SAFETY: the current context of this thread, if any.
    let c = unsafe { p.as_ref() };
    let v = match pname {
        OSMESA_WIDTH => c.map_or(0, |c| c.width),
        OSMESA_HEIGHT => c.map_or(0, |c| c.height),
        OSMESA_FORMAT => c.map_or(0, |c| c.format as GLint),
        OSMESA_TYPE => c.map_or(0, |c| c.ty as GLint),
        OSMESA_ROW_LENGTH => c.map_or(0, |c| c.row_length),
        OSMESA_Y_UP => c.map_or(0, |c| c.y_up as GLint),
        OSMESA_MAX_WIDTH | OSMESA_MAX_HEIGHT => MAX_SIZE,
        _ => {
            eprintln!("OSMesaGetIntergerv(pname)");
            return;
        }
    };
    // SAFETY: checked non-null above.
    unsafe { *value = v };
}

/// # Safety
/// `c` is a live context; the out pointers are null or writable.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetDepthBuffer(
    c: OSMesaContext,
    width: *mut GLint,
    height: *mut GLint,
    bytes_per_value: *mut GLint,
    buffer: *mut *mut c_void,
) -> GLboolean {
    let put = |w: GLint, h: GLint, b: GLint, p: *mut c_void| {
        // SAFETY: each out pointer is checked for null before the write.
        unsafe {
            if !width.is_null() {
                *width = w;
            }
            if !height.is_null() {
                *height = h;
            }
            if !bytes_per_value.is_null() {
                *bytes_per_value = b;
            }
            if !buffer.is_null() {
                *buffer = p;
            }
        }
    };
    // SAFETY: a live context per the contract.
    let Some(ctx) = (unsafe { c.as_mut() }) else {
        put(0, 0, 0, std::ptr::null_mut());
        return GL_FALSE;
    };
    if ctx.gl.is_none() || matches!(ctx.depth, DepthFormat::None | DepthFormat::S8) {
        put(0, 0, 0, std::ptr::null_mut());
        return GL_FALSE;
    }
    guard(GL_FALSE, || {
        if ctx.depth_copy.is_none() {
            ctx.take_depth_copy();
        }
        let (w, h) = ctx.gl.as_mut().map_or((0, 0), |g| {
            let fb = g.framebuffer();
            (fb.width, fb.height)
        });
        if ctx.depth == DepthFormat::Z16 {
            put(
                w as GLint,
                h as GLint,
                2,
                ctx.depth_copy16.as_mut_ptr() as *mut c_void,
            );
        } else {
            let p = ctx
                .depth_copy
                .as_mut()
                .map_or(std::ptr::null_mut(), |v| v.as_mut_ptr());
            put(w as GLint, h as GLint, 4, p as *mut c_void);
        }
        GL_TRUE
    })
}

/// # Safety
/// `c` is a live context; the out pointers are null or writable.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetColorBuffer(
    c: OSMesaContext,
    width: *mut GLint,
    height: *mut GLint,
    format: *mut GLint,
    buffer: *mut *mut c_void,
) -> GLboolean {
    // SAFETY: a live context per the contract.
    let ctx = unsafe { c.as_ref() };
    let (w, h, f, b, ok) = match ctx {
        Some(x) if !x.buffer.is_null() => (x.width, x.height, x.format as GLint, x.buffer, GL_TRUE),
        _ => (0, 0, 0, std::ptr::null_mut(), GL_FALSE),
    };
    // SAFETY: each out pointer is checked for null before the write.
    unsafe {
        if !width.is_null() {
            *width = w;
        }
        if !height.is_null() {
            *height = h;
        }
        if !format.is_null() {
            *format = f;
        }
        if !buffer.is_null() {
            *buffer = b;
        }
    }
    ok
}

/// OSMesa's own entry points, by name (for OSMesaGetProcAddress).
fn osmesa_proc(name: &[u8]) -> Option<*const c_void> {
    Some(match name {
        b"OSMesaCreateContext" => OSMesaCreateContext as *const c_void,
        b"OSMesaCreateContextExt" => OSMesaCreateContextExt as *const c_void,
        b"OSMesaCreateContextAttribs" => OSMesaCreateContextAttribs as *const c_void,
        b"OSMesaDestroyContext" => OSMesaDestroyContext as *const c_void,
        b"OSMesaMakeCurrent" => OSMesaMakeCurrent as *const c_void,
        b"OSMesaGetCurrentContext" => OSMesaGetCurrentContext as *const c_void,
        b"OSMesaPixelStore" => OSMesaPixelStore as *const c_void,
        b"OSMesaGetIntegerv" => OSMesaGetIntegerv as *const c_void,
        b"OSMesaGetDepthBuffer" => OSMesaGetDepthBuffer as *const c_void,
        b"OSMesaGetColorBuffer" => OSMesaGetColorBuffer as *const c_void,
        b"OSMesaGetProcAddress" => OSMesaGetProcAddress as *const c_void,
        b"OSMesaColorClamp" => OSMesaColorClamp as *const c_void,
        b"OSMesaPostprocess" => OSMesaPostprocess as *const c_void,
        _ => return None,
    })
}

/// A real pointer for every exported name, NULL for any other name (Mesa returns a stub for
/// unknown names; fixedgl tells the caller the truth).
///
/// # Safety
/// `name` is null or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetProcAddress(name: *const c_char) -> *const c_void {
    if name.is_null() {
        return std::ptr::null();
    }
    // SAFETY: NUL-terminated per the contract.
    let n = unsafe { CStr::from_ptr(name) }.to_bytes();
    osmesa_proc(n)
        .or_else(|| crate::gl_proc_address(n))
        .unwrap_or(std::ptr::null())
}

/// OSMesaColorClamp(b) = glClampColor(GL_CLAMP_FRAGMENT_COLOR, b ? GL_TRUE : GL_FIXED_ONLY).
#[no_mangle]
pub extern "C" fn OSMesaColorClamp(enable: GLboolean) {
    entry::call("OSMesaColorClamp", |c| {
        let g = c.core()?;
        g.clamp_color(
            GL_CLAMP_FRAGMENT_COLOR,
            if enable != 0 {
                GL_TRUE as GLenum
            } else {
                GL_FIXED_ONLY
            },
        );
        Ok(())
    })
}

/// Mesa's gallium post-processing filters are not implemented; the call is accepted and ignored
/// (with a note), and refused after the first MakeCurrent as Mesa does.
///
/// # Safety
/// `filter` is null or NUL-terminated.
#[no_mangle]
pub unsafe extern "C" fn OSMesaPostprocess(
    ctx: OSMesaContext,
    filter: *const c_char,
    enable_value: u32,
) {
    // SAFETY: a live context per the contract.
    let Some(c) = (unsafe { ctx.as_ref() }) else {
        return;
    };
    if c.gl.is_some() {
        eprintln!("Calling OSMesaPostprocess() after OSMesaMakeCurrent() is not supported.");
        return;
    }
    static NOTE: AtomicBool = AtomicBool::new(false);
    let name = if filter.is_null() {
        String::new()
    } else {
        // SAFETY: NUL-terminated per the contract.
        unsafe { CStr::from_ptr(filter) }
            .to_string_lossy()
            .into_owned()
    };
    if enable_value != 0 {
        note_once(
            &NOTE,
            &format!("OSMesaPostprocess(\"{name}\") is not implemented; the filter is ignored"),
        );
    }
}

#[cfg(test)]
mod tests {
    use super::copy_streamed;

    /// Every alignment of the destination and every length around the 16-byte steps: the
    /// bytes copied, nothing written outside.
    #[test]
    fn copy_streamed_copies_exactly() {
        let src: Vec<u8> = (0..300u32).map(|i| (i * 7 + 3) as u8).collect();
        for offset in 0..32 {
            for len in [0, 1, 15, 16, 17, 31, 32, 33, 100, 255] {
                let mut buf = vec![0xEEu8; 320];
                copy_streamed(&mut buf[offset..offset + len], &src[5..5 + len]);
                assert_eq!(
                    &buf[offset..offset + len],
                    &src[5..5 + len],
                    "{offset} {len}"
                );
                assert!(
                    buf[..offset].iter().all(|&b| b == 0xEE),
                    "{offset} {len}: before"
                );
                assert!(
                    buf[offset + len..].iter().all(|&b| b == 0xEE),
                    "{offset} {len}: after"
                );
            }
        }
    }
}
