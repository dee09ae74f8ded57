//! Hand-written bodies of the table's `custom` entry points: the calls that involve the OSMesa
//! buffer (glFlush, glFinish), static strings (glGetString), the C layer's error flag
//! (glGetError), caller-owned vertex arrays (GL 2.1 §2.8) and glReadPixels (§4.3.2).

use std::ffi::c_void;

use gl::arrays::ClientMemory;
use gl::*;

use crate::entry::call;
use crate::osmesa::OsContext;

use gl::api::query::{EXTENSIONS_C, RENDERER_C, VENDOR_C, VERSION_C};

// The texture entry points' bodies (client images, compressed data, name arrays).
pub use crate::texture::*;

pub unsafe fn glGetString(name: GLenum) -> *const GLubyte {
    call("glGetString", |c| {
        // The core decides the strings and records the errors; the C layer hands out the
        // NUL-terminated static copies.
        if c.core()?.get_string(name).is_none() {
            return Ok(std::ptr::null());
        }
        let s: &'static [u8] = match name {
            GL_VENDOR => VENDOR_C,
            GL_RENDERER => RENDERER_C,
            GL_VERSION => VERSION_C,
            _ => EXTENSIONS_C,
        };
        Ok(s.as_ptr())
    })
}

pub unsafe fn glGetError() -> GLenum {
    call("glGetError", |c| {
        let g = c.core()?;
        // Inside Begin/End the core answers (GL_NO_ERROR, keeping the flags, as Mesa).
        if g.in_primitive() || c.error == GL_NO_ERROR {
            return Ok(c.core()?.get_error());
        }
        Ok(std::mem::replace(&mut c.error, GL_NO_ERROR))
    })
}

/// glFlush/glFinish, then the copy into the caller's buffer (Mesa's flush_front). Inside
/// Begin/End the core records GL_INVALID_OPERATION and nothing is written, as in Mesa.
fn flush(c: &mut OsContext, finish: bool) -> Result<(), GLenum> {
    let g = c.core()?;
    let inside = g.in_primitive();
    if finish {
        g.finish();
    } else {
        g.flush();
    }
    // Mesa copies to the user buffer only when something was rendered since the last copy
    // (conformance case osmesa_flush_semantics).
    let generation = c.core()?.framebuffer_generation();
    if !inside && generation != c.written_generation {
        c.write_user_buffer();
        c.written_generation = generation;
    }
    if !inside {
        crate::winsys::flushed(c);
    }
    Ok(())
}

pub unsafe fn glFlush() {
    call("glFlush", |c| flush(c, false))
}

pub unsafe fn glFinish() {
    call("glFinish", |c| flush(c, true))
}

pub unsafe fn glEnableClientState(array: GLenum) {
    call("glEnableClientState", |c| {
        c.core()?.enable_client_state(array);
        Ok(())
    })
}

pub unsafe fn glDisableClientState(array: GLenum) {
    call("glDisableClientState", |c| {
        c.core()?.disable_client_state(array);
        Ok(())
    })
}

pub unsafe fn glVertexPointer(size: GLint, type_: GLenum, stride: GLsizei, pointer: *const c_void) {
    call("glVertexPointer", |c| {
        c.core()?
            .vertex_pointer(size, type_, stride, ArraySource::Client(pointer as usize));
        Ok(())
    })
}

pub unsafe fn glNormalPointer(type_: GLenum, stride: GLsizei, pointer: *const c_void) {
    call("glNormalPointer", |c| {
        c.core()?
            .normal_pointer(type_, stride, ArraySource::Client(pointer as usize));
        Ok(())
    })
}

pub unsafe fn glColorPointer(size: GLint, type_: GLenum, stride: GLsizei, pointer: *const c_void) {
    call("glColorPointer", |c| {
        c.core()?
            .color_pointer(size, type_, stride, ArraySource::Client(pointer as usize));
        Ok(())
    })
}

pub unsafe fn glSecondaryColorPointer(
    size: GLint,
    type_: GLenum,
    stride: GLsizei,
    pointer: *const c_void,
) {
    call("glSecondaryColorPointer", |c| {
        c.core()?.secondary_color_pointer(
            size,
            type_,
            stride,
            ArraySource::Client(pointer as usize),
        );
        Ok(())
    })
}

/// The caller's bytes of every enabled client-memory array (the core's array state, GL 2.1
/// §2.8), long enough for elements 0..=max. A null pointer on an enabled array is
/// GL_INVALID_VALUE (nothing is drawn).
///
/// # Safety
/// Each enabled array's pointer addresses at least `bytes_needed(max)` readable bytes, as GL
/// requires of the caller for the elements it draws.
unsafe fn client_memory<'a>(c: &mut OsContext, max: usize) -> Result<ClientMemory<'a>, GLenum> {
    let arrays = c.core()?.client_arrays();
    let get = |a: &gl::arrays::ArrayPointer| -> Result<Option<&'a [u8]>, GLenum> {
        match a.source {
            ArraySource::Client(addr) if a.enabled => {
                if addr == 0 {
                    return Err(GL_INVALID_VALUE);
                }
                // SAFETY: see the function's contract.
                Ok(Some(unsafe {
                    std::slice::from_raw_parts(addr as *const u8, a.bytes_needed(max))
                }))
            }
            _ => Ok(None),
        }
    };
    Ok(ClientMemory {
        vertex: get(&arrays.vertex)?,
        normal: get(&arrays.normal)?,
        color: get(&arrays.color)?,
        secondary_color: get(&arrays.secondary_color)?,
        tex_coord: {
            let mut t = [None; gl::texture::MAX_TEXTURE_COORD_UNITS];
            for (o, a) in t.iter_mut().zip(arrays.tex_coord.iter()) {
                *o = get(a)?;
            }
            t
        },
        fog_coord: get(&arrays.fog_coord)?,
    })
}

pub unsafe fn glDrawArrays(mode: GLenum, first: GLint, count: GLsizei) {
    call("glDrawArrays", |c| {
        if first < 0 || count <= 0 {
            c.core()?.draw_arrays(mode, first, count);
            return Ok(());
        }
        // SAFETY: the caller's arrays hold elements first..first+count.
        let mem = unsafe { client_memory(c, (first + count - 1) as usize)? };
        c.core()?.draw_arrays_client(mode, first, count, &mem);
        Ok(())
    })
}

fn index_size(ty: GLenum) -> usize {
    match ty {
        GL_UNSIGNED_BYTE => 1,
        GL_UNSIGNED_SHORT => 2,
        GL_UNSIGNED_INT => 4,
        _ => 0,
    }
}

/// The index bytes of a glDrawElements call and the largest index among them.
///
/// # Safety
/// `indices` addresses `count` indices of type `ty`.
unsafe fn index_bytes<'a>(
    count: GLsizei,
    ty: GLenum,
    indices: *const c_void,
) -> Result<(&'a [u8], usize), GLenum> {
    let sz = index_size(ty);
    if indices.is_null() {
        return Err(GL_INVALID_VALUE);
    }
    // SAFETY: `count` indices of `sz` bytes (GL's contract for client-side indices).
    let bytes = unsafe { std::slice::from_raw_parts(indices as *const u8, count as usize * sz) };
    // One reduction per index type (vectorized; a size match per index was not).
    let max = match sz {
        1 => bytes.iter().copied().max().map_or(0, usize::from),
        2 => bytes
            .chunks_exact(2)
            .map(|b| u16::from_ne_bytes([b[0], b[1]]))
            .fold(0, u16::max) as usize,
        _ => bytes
            .chunks_exact(4)
            .map(|b| u32::from_ne_bytes([b[0], b[1], b[2], b[3]]))
            .fold(0, u32::max) as usize,
    };
    Ok((bytes, max))
}

pub unsafe fn glDrawElements(mode: GLenum, count: GLsizei, type_: GLenum, indices: *const c_void) {
    call("glDrawElements", |c| {
        if count <= 0 || index_size(type_) == 0 {
            c.core()?.draw_elements(mode, count, type_, &[]);
            return Ok(());
        }
        // With a buffer bound to GL_ELEMENT_ARRAY_BUFFER, `indices` is an offset into it.
        let len = count as usize * index_size(type_);
        let from_buffer = c.core()?.element_buffer_bytes(indices as usize, len);
        if let Some(b) = &from_buffer {
            if b.len() < len {
                // Outside the store: nothing is drawn (Mesa draws nothing, without an error).
                return Ok(());
            }
        }
        let (bytes, max) = match &from_buffer {
            // SAFETY: a slice of `count` indices.
            Some(b) => unsafe { index_bytes(count, type_, b.as_ptr().cast())? },
            // SAFETY: the caller passes `count` indices and arrays covering the largest.
            None => unsafe { index_bytes(count, type_, indices)? },
        };
        // SAFETY: as above.
        let mem = unsafe { client_memory(c, max)? };
        c.core()?
            .draw_elements_client(mode, count, type_, bytes, &mem);
        Ok(())
    })
}

pub unsafe fn glDrawRangeElements(
    mode: GLenum,
    start: GLuint,
    end: GLuint,
    count: GLsizei,
    type_: GLenum,
    indices: *const c_void,
) {
    if end < start {
        call("glDrawRangeElements", |_| -> Result<(), GLenum> {
            Err(GL_INVALID_VALUE)
        });
        return;
    }
    // SAFETY: same contract as glDrawElements.
    unsafe { glDrawElements(mode, count, type_, indices) }
}

pub unsafe fn glArrayElement(i: GLint) {
    call("glArrayElement", |c| {
        if i < 0 {
            c.core()?.array_element(i);
            return Ok(());
        }
        // SAFETY: the caller's arrays hold element i.
        let mem = unsafe { client_memory(c, i as usize)? };
        c.core()?.array_element_client(i, &mem);
        Ok(())
    })
}

/// Mesa's whole-call validation of the multi-draw commands (main/draw.c
/// `_mesa_validate_MultiDraw*`): drawcount < 0, then the mode (checked even for drawcount 0),
/// the index type, then any count[i] < 0; on an error nothing is drawn. NULL arrays with
/// drawcount > 0 (a crash on Mesa) are GL_INVALID_VALUE.
///
/// # Safety
/// `count` is null or holds `drawcount` entries.
unsafe fn multi_draw_error(
    mode: GLenum,
    ty: Option<GLenum>,
    count: *const GLsizei,
    drawcount: GLsizei,
    arrays_null: bool,
) -> Option<GLenum> {
    if drawcount < 0 {
        return Some(GL_INVALID_VALUE);
    }
    if mode > GL_POLYGON {
        return Some(GL_INVALID_ENUM);
    }
    if ty.is_some_and(|t| !matches!(t, GL_UNSIGNED_BYTE | GL_UNSIGNED_SHORT | GL_UNSIGNED_INT)) {
        return Some(GL_INVALID_ENUM);
    }
    if drawcount > 0 && arrays_null {
        return Some(GL_INVALID_VALUE);
    }
    // SAFETY: `drawcount` entries (caller).
    (0..drawcount as usize)
        .any(|i| unsafe { *count.add(i) } < 0)
        .then_some(GL_INVALID_VALUE)
}

pub unsafe fn glMultiDrawArrays(
    mode: GLenum,
    first: *const GLint,
    count: *const GLsizei,
    drawcount: GLsizei,
) {
    // While compiling, each draw is compiled as glDrawArrays would be.
    let compiling = call("glMultiDrawArrays", |c| Ok(c.core()?.list_compiling()));
    let null = first.is_null() || count.is_null();
    if compiling {
        // vbo_save_api.c save_MultiDrawArrays: the mode, then drawcount < 0, then any
        // count[i] < 0 are compile errors (_mesa_compile_error); otherwise each draw with a
        // positive count is compiled as glDrawArrays.
        let err = if mode > GL_POLYGON {
            Some(GL_INVALID_ENUM)
        } else if drawcount < 0 || drawcount > 0 && null {
            Some(GL_INVALID_VALUE)
        } else {
            // SAFETY: `drawcount` entries in `count`.
            (0..drawcount as usize)
                .any(|i| unsafe { *count.add(i) } < 0)
                .then_some(GL_INVALID_VALUE)
        };
        if let Some(e) = err {
            call("glMultiDrawArrays", |c| {
                c.core()?.compile_error(e);
                Ok(())
            });
            return;
        }
    } else {
        // SAFETY: `drawcount` entries in `count` when it is not null.
        if let Some(e) = unsafe { multi_draw_error(mode, None, count, drawcount, null) } {
            call("glMultiDrawArrays", |_| -> Result<(), GLenum> { Err(e) });
            return;
        }
    }
    for i in 0..drawcount as usize {
        // SAFETY: `drawcount` entries in each array.
        let (f, n) = unsafe { (*first.add(i), *count.add(i)) };
        if n > 0 || !compiling {
            // SAFETY: the caller's arrays hold elements f..f+n.
            unsafe { glDrawArrays(mode, f, n) };
        }
    }
}

pub unsafe fn glMultiDrawElements(
    mode: GLenum,
    count: *const GLsizei,
    type_: GLenum,
    indices: *const *const c_void,
    drawcount: GLsizei,
) {
    let null = count.is_null() || indices.is_null();
    let compiling = call("glMultiDrawElements", |c| Ok(c.core()?.list_compiling()));
    let err = if compiling {
        (drawcount < 0 || drawcount > 0 && null).then_some(GL_INVALID_VALUE)
    } else {
        // SAFETY: `drawcount` entries in `count` when it is not null.
        unsafe { multi_draw_error(mode, Some(type_), count, drawcount, null) }
    };
    if let Some(e) = err {
        call("glMultiDrawElements", |_| -> Result<(), GLenum> { Err(e) });
        return;
    }
    // Client indices: a NULL entry draws nothing at all. (With an element buffer bound the
    // entries are offsets into it, and 0 is one.)
    let offsets = call("glMultiDrawElements", |c| {
        Ok(c.core()?.element_buffer_bound())
    });
    // SAFETY: `drawcount` entries.
    let any_null = (0..drawcount as usize).any(|i| unsafe { *indices.add(i) }.is_null());
    if !compiling && !offsets && any_null {
        return;
    }
    for i in 0..drawcount as usize {
        // SAFETY: `drawcount` entries in each array.
        unsafe { glDrawElements(mode, *count.add(i), type_, *indices.add(i)) };
    }
}

pub unsafe fn glGetPointerv(pname: GLenum, params: *mut *mut c_void) {
    call("glGetPointerv", |c| {
        if params.is_null() {
            // Mesa returns without an error.
            return Ok(());
        }
        let a = match pname {
            GL_FEEDBACK_BUFFER_POINTER => c.feedback_buffer.0 as usize,
            GL_SELECTION_BUFFER_POINTER => c.select_buffer.0 as usize,
            _ => match c.core()?.get_pointerv(pname) {
                Some(a) => a,
                None => return Ok(()),
            },
        };
        // SAFETY: checked non-null; one pointer is written.
        unsafe { *params = a as *mut c_void };
        Ok(())
    })
}

/// The bytes of a client image under a pixel-store state, as a slice from `ptr`: None for a
/// NULL pointer, empty when the pair has no layout or the image is empty (the core then
/// records the error or does nothing).
///
/// # Safety
/// `ptr` addresses the image the GL call describes under `st`.
unsafe fn client_image<'a>(
    ptr: *const c_void,
    w: GLsizei,
    h: GLsizei,
    format: GLenum,
    ty: GLenum,
    st: &gl::PixelStore,
) -> Option<&'a [u8]> {
    if ptr.is_null() {
        return None;
    }
    let Some(len) = gl::image_bytes(w, h, format, ty, st).filter(|&n| n > 0) else {
        return Some(&[]);
    };
    // SAFETY: the caller's image spans `len` bytes from `ptr` under the unpack state.
    Some(unsafe { std::slice::from_raw_parts(ptr as *const u8, len) })
}

pub unsafe fn glReadPixels(
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *mut c_void,
) {
    call("glReadPixels", |c| {
        let g = c.core()?;
        // The caller's destination under the pack state (ROW_LENGTH, SKIP_*, ALIGNMENT).
        let st = *g.pack_state();
        let len = gl::image_bytes(width, height, format, type_, &st);
        let Some(len) = len.filter(|&n| n > 0 && width > 0 && height > 0) else {
            // Let the core record the error (or do nothing for an empty rectangle).
            g.read_pixels(x, y, width, height, format, type_, &mut []);
            return Ok(());
        };
        if pixels.is_null() {
            return Err(GL_INVALID_VALUE);
        }
        // SAFETY: the caller's buffer holds the image glReadPixels writes under the current pack
        // state, which is `len` bytes from `pixels`.
        let dst = unsafe { std::slice::from_raw_parts_mut(pixels as *mut u8, len) };
        g.read_pixels(x, y, width, height, format, type_, dst);
        Ok(())
    })
}

pub unsafe fn glDrawPixels(
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *const c_void,
) {
    call("glDrawPixels", |c| {
        let g = c.core()?;
        let st = *g.unpack_state();
        // SAFETY: the caller's image under the unpack state.
        let data = unsafe { client_image(pixels, width, height, format, type_, &st) };
        g.draw_pixels(width, height, format, type_, data);
        Ok(())
    })
}

#[allow(clippy::too_many_arguments)]
pub unsafe fn glBitmap(
    width: GLsizei,
    height: GLsizei,
    xorig: GLfloat,
    yorig: GLfloat,
    xmove: GLfloat,
    ymove: GLfloat,
    bitmap: *const GLubyte,
) {
    call("glBitmap", |c| {
        let g = c.core()?;
        let st = *g.unpack_state();
        // SAFETY: the caller's bitmap under the unpack state.
        let data = unsafe {
            client_image(
                bitmap as *const c_void,
                width,
                height,
                GL_COLOR_INDEX,
                GL_BITMAP,
                &st,
            )
        };
        g.bitmap(width, height, xorig, yorig, xmove, ymove, data);
        Ok(())
    })
}

/// The values of a glPixelMap call (`size` of them from `values`), or None for a size the
/// core refuses.
///
/// # Safety
/// `values` addresses `size` values.
unsafe fn map_values<'a, T>(size: GLsizei, values: *const T) -> Option<&'a [T]> {
    if !(1..=256).contains(&size) || values.is_null() {
        return None;
    }
    // SAFETY: the caller passes `size` values.
    Some(unsafe { std::slice::from_raw_parts(values, size as usize) })
}

pub unsafe fn glPixelMapfv(map: GLenum, mapsize: GLsizei, values: *const GLfloat) {
    call("glPixelMapfv", |c| {
        // SAFETY: `mapsize` values.
        let v = unsafe { map_values(mapsize, values) };
        c.core()?.pixel_map_fv(map, mapsize, v.unwrap_or(&[]));
        Ok(())
    })
}

pub unsafe fn glPixelMapuiv(map: GLenum, mapsize: GLsizei, values: *const GLuint) {
    call("glPixelMapuiv", |c| {
        // SAFETY: `mapsize` values.
        let v = unsafe { map_values(mapsize, values) };
        c.core()?.pixel_map_uiv(map, mapsize, v.unwrap_or(&[]));
        Ok(())
    })
}

pub unsafe fn glPixelMapusv(map: GLenum, mapsize: GLsizei, values: *const GLushort) {
    call("glPixelMapusv", |c| {
        // SAFETY: `mapsize` values.
        let v = unsafe { map_values(mapsize, values) };
        c.core()?.pixel_map_usv(map, mapsize, v.unwrap_or(&[]));
        Ok(())
    })
}

/// The caller's glGetPixelMap destination: as many values as the map has.
///
/// # Safety
/// `values` addresses room for the map's entries.
unsafe fn map_out<'a, T>(
    c: &mut OsContext,
    map: GLenum,
    values: *mut T,
) -> Result<&'a mut [T], GLenum> {
    let n = c.core()?.pixel_map_size(map).unwrap_or(0);
    if n == 0 || values.is_null() {
        return Ok(&mut []);
    }
    // SAFETY: the caller's array holds the map's entries.
    Ok(unsafe { std::slice::from_raw_parts_mut(values, n) })
}

pub unsafe fn glGetPixelMapfv(map: GLenum, values: *mut GLfloat) {
    call("glGetPixelMapfv", |c| {
        // SAFETY: room for the map's entries.
        let out = unsafe { map_out(c, map, values)? };
        c.core()?.get_pixel_map_fv(map, out);
        Ok(())
    })
}

pub unsafe fn glGetPixelMapuiv(map: GLenum, values: *mut GLuint) {
    call("glGetPixelMapuiv", |c| {
        // SAFETY: room for the map's entries.
        let out = unsafe { map_out(c, map, values)? };
        c.core()?.get_pixel_map_uiv(map, out);
        Ok(())
    })
}

pub unsafe fn glGetPixelMapusv(map: GLenum, values: *mut GLushort) {
    call("glGetPixelMapusv", |c| {
        // SAFETY: room for the map's entries.
        let out = unsafe { map_out(c, map, values)? };
        c.core()?.get_pixel_map_usv(map, out);
        Ok(())
    })
}

pub unsafe fn glFeedbackBuffer(size: GLsizei, type_: GLenum, buffer: *mut GLfloat) {
    call("glFeedbackBuffer", |c| {
        if c.core()?.feedback_buffer(size, type_, buffer.is_null()) {
            c.feedback_buffer = (buffer, size as usize);
        }
        Ok(())
    })
}

pub unsafe fn glSelectBuffer(size: GLsizei, buffer: *mut GLuint) {
    call("glSelectBuffer", |c| {
        if c.core()?.select_buffer(size) {
            c.select_buffer = (buffer, size as usize);
        }
        Ok(())
    })
}

/// glRenderMode, then the values of the mode left written into the caller's buffer.
pub unsafe fn glRenderMode(mode: GLenum) -> GLint {
    call("glRenderMode", |c| {
        let g = c.core()?;
        let left = g.render_mode_now();
        let r = g.render_mode(mode);
        let (sel, fbk) = (c.select_buffer, c.feedback_buffer);
        let g = c.core()?;
        match left {
            GL_SELECT => {
                let (p, n) = sel;
                let v = g.selection_values();
                if !p.is_null() {
                    let k = v.len().min(n);
                    // SAFETY: glSelectBuffer's caller memory holds `n` values.
                    unsafe { std::ptr::copy_nonoverlapping(v.as_ptr(), p, k) };
                }
            }
            GL_FEEDBACK => {
                let (p, n) = fbk;
                let v = g.feedback_values();
                if !p.is_null() {
                    let k = v.len().min(n);
                    // SAFETY: glFeedbackBuffer's caller memory holds `n` values.
                    unsafe { std::ptr::copy_nonoverlapping(v.as_ptr(), p, k) };
                }
            }
            _ => {}
        }
        Ok(r)
    })
}

/// glRect (GL 2.1 §2.10): Mesa issues Begin(GL_QUADS), Vertex2f(x1,y1), (x2,y1), (x2,y2),
/// (x1,y2), End, which decides the llvmpipe quad split (the core's rect_f).
pub fn rect(c: &mut OsContext, x1: f32, y1: f32, x2: f32, y2: f32) -> Result<(), GLenum> {
    c.core()?.rect_f(x1, y1, x2, y2);
    Ok(())
}

/// Names of the capabilities the core accepts but does not render (gl::UNIMPLEMENTED_CAPS).
fn cap_name(cap: GLenum) -> String {
    let n = match cap {
        GL_FOG => "GL_FOG",
        GL_STENCIL_TEST => "GL_STENCIL_TEST",
        GL_POINT_SMOOTH => "GL_POINT_SMOOTH",
        GL_LINE_SMOOTH => "GL_LINE_SMOOTH",
        GL_POLYGON_SMOOTH => "GL_POLYGON_SMOOTH",
        GL_LINE_STIPPLE => "GL_LINE_STIPPLE",
        GL_POLYGON_STIPPLE => "GL_POLYGON_STIPPLE",
        GL_COLOR_LOGIC_OP => "GL_COLOR_LOGIC_OP",
        GL_POLYGON_OFFSET_FILL => "GL_POLYGON_OFFSET_FILL",
        GL_POLYGON_OFFSET_LINE => "GL_POLYGON_OFFSET_LINE",
        GL_POLYGON_OFFSET_POINT => "GL_POLYGON_OFFSET_POINT",
        c if (GL_CLIP_PLANE0..=GL_CLIP_PLANE5).contains(&c) => {
            return format!("GL_CLIP_PLANE{}", c - GL_CLIP_PLANE0)
        }
        _ => return format!("0x{cap:04X}"),
    };
    n.to_string()
}

static NOTED_CAPS: std::sync::Mutex<Vec<GLenum>> = std::sync::Mutex::new(Vec::new());

/// glEnable: as the core's, plus one stderr note per capability the core stores but does not
/// render (fog, texturing, stencil test, …), so the user knows why the image lacks it.
pub unsafe fn glEnable(cap: GLenum) {
    call("glEnable", |c| {
        let unrendered = gl::UNIMPLEMENTED_CAPS.contains(&cap);
        if unrendered && !crate::entry::quiet() {
            let mut noted = NOTED_CAPS.lock().unwrap_or_else(|e| e.into_inner());
            if !noted.contains(&cap) {
                noted.push(cap);
                eprintln!(
                    "fixedgl: glEnable({}) is accepted but not implemented; it has no effect",
                    cap_name(cap)
                );
            }
        }
        c.core()?.enable(cap);
        Ok(())
    })
}

pub unsafe fn glPolygonStipple(mask: *const GLubyte) {
    call("glPolygonStipple", |c| {
        let g = c.core()?;
        let st = *g.unpack_state();
        // SAFETY: the caller's 32 × 32 bitmap under the unpack state.
        let data = unsafe {
            client_image(
                mask as *const c_void,
                32,
                32,
                GL_COLOR_INDEX,
                GL_BITMAP,
                &st,
            )
        };
        g.polygon_stipple(data);
        Ok(())
    })
}

pub unsafe fn glGetPolygonStipple(mask: *mut GLubyte) {
    call("glGetPolygonStipple", |c| {
        let g = c.core()?;
        let st = *g.pack_state();
        let len = gl::image_bytes(32, 32, GL_COLOR_INDEX, GL_BITMAP, &st).unwrap_or(0);
        if mask.is_null() || len == 0 {
            // Mesa writes nothing to a NULL destination (and raises no error).
            g.get_polygon_stipple(&mut []);
            return Ok(());
        }
        // SAFETY: the caller's buffer holds the bitmap under the current pack state, `len`
        // bytes from `mask`.
        let dst = unsafe { std::slice::from_raw_parts_mut(mask, len) };
        g.get_polygon_stipple(dst);
        Ok(())
    })
}

/// Bytes per list name of a glCallLists `type` (0 for an invalid type).
fn list_name_size(ty: GLenum) -> usize {
    match ty {
        GL_BYTE | GL_UNSIGNED_BYTE => 1,
        GL_SHORT | GL_UNSIGNED_SHORT | GL_2_BYTES => 2,
        GL_3_BYTES => 3,
        GL_INT | GL_UNSIGNED_INT | GL_FLOAT | GL_4_BYTES => 4,
        _ => 0,
    }
}

pub unsafe fn glCallLists(n: GLsizei, type_: GLenum, lists: *const c_void) {
    call("glCallLists", |c| {
        let size = list_name_size(type_);
        if n <= 0 || size == 0 {
            c.core()?.call_lists(n, type_, &[]);
            return Ok(());
        }
        if lists.is_null() {
            // Mesa calls nothing (after checking the type and count).
            c.core()?.call_lists(n, type_, &[]);
            return Ok(());
        }
        // SAFETY: the caller passes `n` names of `type_`; non-null checked above.
        let bytes = unsafe { std::slice::from_raw_parts(lists as *const u8, n as usize * size) };
        c.core()?.call_lists(n, type_, bytes);
        Ok(())
    })
}

pub unsafe fn glInterleavedArrays(format: GLenum, stride: GLsizei, pointer: *const c_void) {
    call("glInterleavedArrays", |c| {
        c.core()?
            .interleaved_arrays(format, stride, ArraySource::Client(pointer as usize));
        Ok(())
    })
}

/// GL_EXT_multi_draw_arrays' and GL_EXT_draw_range_elements' names.
pub use self::glDrawRangeElements as glDrawRangeElementsEXT;
pub use self::glMultiDrawArrays as glMultiDrawArraysEXT;
pub use self::glMultiDrawElements as glMultiDrawElementsEXT;
/// GL_EXT_secondary_color's name for glSecondaryColorPointer.
pub use self::glSecondaryColorPointer as glSecondaryColorPointerEXT;

/// glBufferData: `size` bytes from `data` (NULL: an uninitialised store, zeros here).
///
/// # Safety
/// `data` is null or addresses `size` readable bytes.
pub unsafe fn glBufferData(target: GLenum, size: isize, data: *const c_void, usage: GLenum) {
    call("glBufferData", |c| {
        let bytes = (!data.is_null() && size > 0).then(|| {
            // SAFETY: the caller's `size` bytes (GL's contract for glBufferData).
            unsafe { std::slice::from_raw_parts(data as *const u8, size as usize) }
        });
        c.core()?.buffer_data(target, size, bytes, usage);
        Ok(())
    })
}

/// glBufferSubData.
///
/// # Safety
/// `data` addresses `size` readable bytes.
pub unsafe fn glBufferSubData(target: GLenum, offset: isize, size: isize, data: *const c_void) {
    call("glBufferSubData", |c| {
        let bytes: &[u8] = if data.is_null() || size <= 0 {
            &[]
        } else {
            // SAFETY: the caller's `size` bytes (GL's contract for glBufferSubData).
            unsafe { std::slice::from_raw_parts(data as *const u8, size as usize) }
        };
        c.core()?.buffer_sub_data(target, offset, size, bytes);
        Ok(())
    })
}

/// glGetBufferSubData.
///
/// # Safety
/// `data` addresses `size` writable bytes.
pub unsafe fn glGetBufferSubData(target: GLenum, offset: isize, size: isize, data: *mut c_void) {
    call("glGetBufferSubData", |c| {
        let out: &mut [u8] = if data.is_null() || size <= 0 {
            &mut []
        } else {
            // SAFETY: the caller's `size` writable bytes (GL's contract).
            unsafe { std::slice::from_raw_parts_mut(data as *mut u8, size as usize) }
        };
        c.core()?.get_buffer_sub_data(target, offset, size, out);
        Ok(())
    })
}

/// glMapBuffer: the data store's address (NULL on error).
pub unsafe fn glMapBuffer(target: GLenum, access: GLenum) -> *mut c_void {
    call("glMapBuffer", |c| Ok(c.core()?.map_buffer(target, access))) as *mut c_void
}

/// glGetBufferParameteriv: nothing written on error.
///
/// # Safety
/// `params` is null or addresses one writable GLint.
pub unsafe fn glGetBufferParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    call("glGetBufferParameteriv", |c| {
        if let Some(v) = c.core()?.get_buffer_parameter(target, pname) {
            if params.is_null() {
                return Err(GL_INVALID_VALUE);
            }
            // SAFETY: one GLint (the GL signature).
            unsafe { params.write_unaligned(v) };
        }
        Ok(())
    })
}

/// glGetBufferPointerv(GL_BUFFER_MAP_POINTER): nothing written on error.
///
/// # Safety
/// `params` is null or addresses one writable pointer.
pub unsafe fn glGetBufferPointerv(target: GLenum, pname: GLenum, params: *mut *mut c_void) {
    call("glGetBufferPointerv", |c| {
        if let Some(p) = c.core()?.get_buffer_pointer(target, pname) {
            if params.is_null() {
                return Err(GL_INVALID_VALUE);
            }
            // SAFETY: one pointer (the GL signature).
            unsafe { params.write_unaligned(p as *mut c_void) };
        }
        Ok(())
    })
}
pub use self::glBufferData as glBufferDataARB;
pub use self::glBufferSubData as glBufferSubDataARB;
pub use self::glGetBufferParameteriv as glGetBufferParameterivARB;
pub use self::glGetBufferPointerv as glGetBufferPointervARB;
pub use self::glGetBufferSubData as glGetBufferSubDataARB;
pub use self::glMapBuffer as glMapBufferARB;
pub use crate::custom_eval::*;

pub unsafe fn glFogCoordPointer(type_: GLenum, stride: GLsizei, pointer: *const c_void) {
    call("glFogCoordPointer", |c| {
        c.core()?
            .fog_coord_pointer(type_, stride, ArraySource::Client(pointer as usize));
        Ok(())
    })
}

/// glGetQueryiv: nothing written on error.
///
/// # Safety
/// `params` is null or addresses one writable GLint.
pub unsafe fn glGetQueryiv(target: GLenum, pname: GLenum, params: *mut GLint) {
    call("glGetQueryiv", |c| {
        if let Some(v) = c.core()?.get_query(target, pname) {
            if params.is_null() {
                return Err(GL_INVALID_VALUE);
            }
            // SAFETY: one GLint (the GL signature).
            unsafe { params.write_unaligned(v) };
        }
        Ok(())
    })
}

/// glGetQueryObjectiv: the result clamped to GLint's range; nothing written on error.
///
/// # Safety
/// `params` is null or addresses one writable GLint.
pub unsafe fn glGetQueryObjectiv(id: GLuint, pname: GLenum, params: *mut GLint) {
    call("glGetQueryObjectiv", |c| {
        if let Some(v) = c.core()?.get_query_object(id, pname) {
            if params.is_null() {
                return Err(GL_INVALID_VALUE);
            }
            // SAFETY: one GLint (the GL signature).
            unsafe { params.write_unaligned(v.min(i32::MAX as u64) as GLint) };
        }
        Ok(())
    })
}

/// glGetQueryObjectuiv: the result clamped to GLuint's range; nothing written on error.
///
/// # Safety
/// `params` is null or addresses one writable GLuint.
pub unsafe fn glGetQueryObjectuiv(id: GLuint, pname: GLenum, params: *mut GLuint) {
    call("glGetQueryObjectuiv", |c| {
        if let Some(v) = c.core()?.get_query_object(id, pname) {
            if params.is_null() {
                return Err(GL_INVALID_VALUE);
            }
            // SAFETY: one GLuint (the GL signature).
            unsafe { params.write_unaligned(v.min(u32::MAX as u64) as GLuint) };
        }
        Ok(())
    })
}
pub use self::glCompressedTexImage1D as glCompressedTexImage1DARB;
pub use self::glCompressedTexImage2D as glCompressedTexImage2DARB;
pub use self::glCompressedTexImage3D as glCompressedTexImage3DARB;
pub use self::glCompressedTexSubImage1D as glCompressedTexSubImage1DARB;
pub use self::glCompressedTexSubImage2D as glCompressedTexSubImage2DARB;
pub use self::glCompressedTexSubImage3D as glCompressedTexSubImage3DARB;
pub use self::glFogCoordPointer as glFogCoordPointerEXT;
pub use self::glGetCompressedTexImage as glGetCompressedTexImageARB;
pub use self::glGetQueryObjectiv as glGetQueryObjectivARB;
pub use self::glGetQueryObjectuiv as glGetQueryObjectuivARB;
pub use self::glGetQueryiv as glGetQueryivARB;
pub use self::glTexImage3D as glTexImage3DEXT;
pub use self::glTexSubImage3D as glTexSubImage3DEXT;
