//! Hand-written bodies of the texture entry points whose pointers the table cannot marshal:
//! client images (their extent follows from the unpack or pack state), compressed data
//! (`imageSize` bytes), glGen/DeleteTextures and glAreTexturesResident (a null array is
//! ignored, as Mesa does) and glTexCoordPointer.

// The argument lists are the GL entry points'.
#![allow(clippy::too_many_arguments)]

use std::ffi::c_void;

use gl::texture::upload::Client;
use gl::*;

use crate::entry::call;

/// The caller's client image of a texture upload under the unpack state, None for a null
/// pointer (an image of undefined contents).
///
/// # Safety
/// `ptr` is null or addresses the whole image the unpack state describes.
unsafe fn client_image<'a>(
    g: &gl::Context,
    ptr: *const c_void,
    w: GLsizei,
    h: GLsizei,
    d: GLsizei,
    format: GLenum,
    ty: GLenum,
    three_d: bool,
) -> Option<&'a [u8]> {
    if ptr.is_null() {
        return None;
    }
    let mut store = *g.unpack_state();
    if !three_d {
        store.skip_images = 0;
        store.image_height = 0;
    }
    let c = Client {
        data: &[],
        width: w,
        height: h,
        depth: d,
        format,
        ty,
        store,
    };
    let len = c.bytes();
    // SAFETY: the caller's image spans `len` bytes from `ptr` under the unpack state.
    Some(unsafe { std::slice::from_raw_parts(ptr as *const u8, len) })
}

/// `imageSize` bytes of compressed data at `ptr` (None for null or a negative size).
///
/// # Safety
/// `ptr` is null or addresses `size` readable bytes.
unsafe fn compressed<'a>(ptr: *const c_void, size: GLsizei) -> Option<&'a [u8]> {
    if ptr.is_null() || size < 0 {
        return None;
    }
    // SAFETY: by the GL signature, `size` bytes from `ptr`.
    Some(unsafe { std::slice::from_raw_parts(ptr as *const u8, size as usize) })
}

pub unsafe fn glGenTextures(n: GLsizei, textures: *mut GLuint) {
    call("glGenTextures", |c| {
        let g = c.core()?;
        if n < 0 || textures.is_null() {
            // Mesa: GL_INVALID_VALUE for n < 0, nothing for a null array.
            g.gen_textures(n.min(0), &mut []);
            return Ok(());
        }
        let mut out = vec![0; n as usize];
        g.gen_textures(n, &mut out);
        // SAFETY: the caller's array holds `n` names.
        unsafe { crate::entry::write_out(textures, &out) };
        Ok(())
    })
}

pub unsafe fn glDeleteTextures(n: GLsizei, textures: *const GLuint) {
    call("glDeleteTextures", |c| {
        let g = c.core()?;
        if n < 0 || textures.is_null() {
            g.delete_textures(n.min(0), &[]);
            return Ok(());
        }
        // SAFETY: the caller's array holds `n` names.
        let names = unsafe { crate::entry::slice_in(textures, n as usize) }?;
        g.delete_textures(n, &names);
        Ok(())
    })
}

pub unsafe fn glAreTexturesResident(
    n: GLsizei,
    textures: *const GLuint,
    residences: *mut GLboolean,
) -> GLboolean {
    call("glAreTexturesResident", |c| {
        let g = c.core()?;
        if n < 0 {
            return Ok(g.are_textures_resident(n, &[], &mut []));
        }
        if textures.is_null() || residences.is_null() {
            // Mesa returns GL_FALSE without looking at the names.
            if g.in_primitive() {
                return Ok(g.are_textures_resident(0, &[], &mut []));
            }
            return Ok(GL_FALSE);
        }
        // SAFETY: the caller's arrays hold `n` values each.
        let names = unsafe { crate::entry::slice_in(textures, n as usize) }?;
        Ok(g.are_textures_resident(n, &names, &mut []))
    })
}

pub unsafe fn glTexCoordPointer(
    size: GLint,
    type_: GLenum,
    stride: GLsizei,
    pointer: *const c_void,
) {
    call("glTexCoordPointer", |c| {
        c.core()?
            .tex_coord_pointer(size, type_, stride, ArraySource::Client(pointer as usize));
        Ok(())
    })
}

pub unsafe fn glTexImage1D(
    target: GLenum,
    level: GLint,
    internalformat: GLint,
    width: GLsizei,
    border: GLint,
    format: GLenum,
    type_: GLenum,
    pixels: *const c_void,
) {
    call("glTexImage1D", |c| {
        let g = c.core()?;
        // SAFETY: the caller's image under the unpack state.
        let img = unsafe { client_image(g, pixels, width, 1, 1, format, type_, false) };
        g.tex_image_1d(
            target,
            level,
            internalformat,
            width,
            border,
            format,
            type_,
            img,
        );
        Ok(())
    })
}

pub unsafe fn glTexImage2D(
    target: GLenum,
    level: GLint,
    internalformat: GLint,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
    format: GLenum,
    type_: GLenum,
    pixels: *const c_void,
) {
    call("glTexImage2D", |c| {
        let g = c.core()?;
        // SAFETY: the caller's image under the unpack state.
        let img = unsafe { client_image(g, pixels, width, height, 1, format, type_, false) };
        g.tex_image_2d(
            target,
            level,
            internalformat,
            width,
            height,
            border,
            format,
            type_,
            img,
        );
        Ok(())
    })
}

pub unsafe fn glTexImage3D(
    target: GLenum,
    level: GLint,
    internalformat: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    border: GLint,
    format: GLenum,
    type_: GLenum,
    pixels: *const c_void,
) {
    call("glTexImage3D", |c| {
        let g = c.core()?;
        // SAFETY: the caller's image under the unpack state.
        let img = unsafe { client_image(g, pixels, width, height, depth, format, type_, true) };
        g.tex_image_3d(
            target,
            level,
            internalformat,
            width,
            height,
            depth,
            border,
            format,
            type_,
            img,
        );
        Ok(())
    })
}

pub unsafe fn glTexSubImage1D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    width: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *const c_void,
) {
    call("glTexSubImage1D", |c| {
        let g = c.core()?;
        // SAFETY: the caller's image under the unpack state.
        let img = unsafe { client_image(g, pixels, width, 1, 1, format, type_, false) };
        g.tex_sub_image_1d(target, level, xoffset, width, format, type_, img);
        Ok(())
    })
}

pub unsafe fn glTexSubImage2D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *const c_void,
) {
    call("glTexSubImage2D", |c| {
        let g = c.core()?;
        // SAFETY: the caller's image under the unpack state.
        let img = unsafe { client_image(g, pixels, width, height, 1, format, type_, false) };
        g.tex_sub_image_2d(
            target, level, xoffset, yoffset, width, height, format, type_, img,
        );
        Ok(())
    })
}

pub unsafe fn glTexSubImage3D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    zoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *const c_void,
) {
    call("glTexSubImage3D", |c| {
        let g = c.core()?;
        // SAFETY: the caller's image under the unpack state.
        let img = unsafe { client_image(g, pixels, width, height, depth, format, type_, true) };
        g.tex_sub_image_3d(
            target, level, xoffset, yoffset, zoffset, width, height, depth, format, type_, img,
        );
        Ok(())
    })
}

pub unsafe fn glGetTexImage(
    target: GLenum,
    level: GLint,
    format: GLenum,
    type_: GLenum,
    pixels: *mut c_void,
) {
    call("glGetTexImage", |c| {
        let g = c.core()?;
        let len = g.tex_image_bytes(target, level, format, type_);
        if len == 0 || pixels.is_null() {
            g.get_tex_image(target, level, format, type_, &mut []);
            return Ok(());
        }
        // SAFETY: the caller's buffer holds the image glGetTexImage writes under the pack
        // state, `len` bytes from `pixels`.
        let dst = unsafe { std::slice::from_raw_parts_mut(pixels as *mut u8, len) };
        g.get_tex_image(target, level, format, type_, dst);
        Ok(())
    })
}

pub unsafe fn glCompressedTexImage1D(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    width: GLsizei,
    border: GLint,
    image_size: GLsizei,
    data: *const c_void,
) {
    call("glCompressedTexImage1D", |c| {
        // SAFETY: `imageSize` bytes of the caller's data.
        let d = unsafe { compressed(data, image_size) };
        c.core()?.compressed_tex_image_1d(
            target,
            level,
            internalformat,
            width,
            border,
            image_size,
            d,
        );
        Ok(())
    })
}

pub unsafe fn glCompressedTexImage2D(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
    image_size: GLsizei,
    data: *const c_void,
) {
    call("glCompressedTexImage2D", |c| {
        // SAFETY: `imageSize` bytes of the caller's data.
        let d = unsafe { compressed(data, image_size) };
        c.core()?.compressed_tex_image_2d(
            target,
            level,
            internalformat,
            width,
            height,
            border,
            image_size,
            d,
        );
        Ok(())
    })
}

pub unsafe fn glCompressedTexImage3D(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    border: GLint,
    image_size: GLsizei,
    data: *const c_void,
) {
    call("glCompressedTexImage3D", |c| {
        // SAFETY: `imageSize` bytes of the caller's data.
        let d = unsafe { compressed(data, image_size) };
        c.core()?.compressed_tex_image_3d(
            target,
            level,
            internalformat,
            width,
            height,
            depth,
            border,
            image_size,
            d,
        );
        Ok(())
    })
}

pub unsafe fn glCompressedTexSubImage1D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    width: GLsizei,
    format: GLenum,
    image_size: GLsizei,
    data: *const c_void,
) {
    call("glCompressedTexSubImage1D", |c| {
        // SAFETY: `imageSize` bytes of the caller's data.
        let d = unsafe { compressed(data, image_size) };
        c.core()?
            .compressed_tex_sub_image_1d(target, level, xoffset, width, format, image_size, d);
        Ok(())
    })
}

pub unsafe fn glCompressedTexSubImage2D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    image_size: GLsizei,
    data: *const c_void,
) {
    call("glCompressedTexSubImage2D", |c| {
        // SAFETY: `imageSize` bytes of the caller's data.
        let d = unsafe { compressed(data, image_size) };
        c.core()?.compressed_tex_sub_image_2d(
            target, level, xoffset, yoffset, width, height, format, image_size, d,
        );
        Ok(())
    })
}

pub unsafe fn glCompressedTexSubImage3D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    zoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    format: GLenum,
    image_size: GLsizei,
    data: *const c_void,
) {
    call("glCompressedTexSubImage3D", |c| {
        // SAFETY: `imageSize` bytes of the caller's data.
        let d = unsafe { compressed(data, image_size) };
        c.core()?.compressed_tex_sub_image_3d(
            target, level, xoffset, yoffset, zoffset, width, height, depth, format, image_size, d,
        );
        Ok(())
    })
}

pub unsafe fn glGetCompressedTexImage(target: GLenum, level: GLint, img: *mut c_void) {
    call("glGetCompressedTexImage", |c| {
        let g = c.core()?;
        let len = g.compressed_image_size(target, level);
        if len == 0 || img.is_null() {
            g.get_compressed_tex_image(target, level, &mut []);
            return Ok(());
        }
        // SAFETY: the caller's buffer holds GL_TEXTURE_COMPRESSED_IMAGE_SIZE bytes.
        let dst = unsafe { std::slice::from_raw_parts_mut(img as *mut u8, len) };
        g.get_compressed_tex_image(target, level, dst);
        Ok(())
    })
}
