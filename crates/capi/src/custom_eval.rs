//! Hand-written bodies of the evaluator entry points whose pointer arguments depend on other
//! arguments (GL 2.1 §5.1): glMap's control points span `(order − 1) · stride + k` values,
//! glGetMap writes as many values as the target and query name.

use gl::*;

use crate::entry::call;

/// Components per control point of an evaluator target (table 5.1; 0 for any other enum).
fn components(target: GLenum) -> usize {
    match target & !0x20 {
        GL_MAP1_COLOR_4 | GL_MAP1_TEXTURE_COORD_4 | GL_MAP1_VERTEX_4 => 4,
        GL_MAP1_INDEX | GL_MAP1_TEXTURE_COORD_1 => 1,
        GL_MAP1_NORMAL | GL_MAP1_TEXTURE_COORD_3 | GL_MAP1_VERTEX_3 => 3,
        GL_MAP1_TEXTURE_COORD_2 => 2,
        _ => 0,
    }
}

/// The values a glMap call reads: every control point for arguments the core accepts, none
/// otherwise (the core then fails before reading any).
fn span(target: GLenum, strides_orders: &[(GLint, GLint)]) -> usize {
    let k = components(target);
    let ok = k > 0
        && strides_orders
            .iter()
            .all(|&(s, o)| s >= k as GLint && (1..=30).contains(&o));
    if !ok {
        return 0;
    }
    k + strides_orders
        .iter()
        .map(|&(s, o)| (o as usize - 1) * s as usize)
        .sum::<usize>()
}

/// The caller's control points as a slice (None for NULL).
///
/// # Safety
/// `p` is null or addresses `n` values.
unsafe fn points<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if p.is_null() {
        None
    } else {
        // SAFETY: the caller's contract.
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

pub unsafe fn glMap1f(
    target: GLenum,
    u1: GLfloat,
    u2: GLfloat,
    stride: GLint,
    order: GLint,
    pts: *const GLfloat,
) {
    call("glMap1f", |c| {
        // SAFETY: GL's contract: `order` points `stride` values apart.
        let p = unsafe { points(pts, span(target, &[(stride, order)])) };
        c.core()?.map_1f(target, u1, u2, stride, order, p);
        Ok(())
    })
}

pub unsafe fn glMap1d(
    target: GLenum,
    u1: GLdouble,
    u2: GLdouble,
    stride: GLint,
    order: GLint,
    pts: *const GLdouble,
) {
    call("glMap1d", |c| {
        // SAFETY: as glMap1f.
        let p = unsafe { points(pts, span(target, &[(stride, order)])) };
        c.core()?.map_1d(target, u1, u2, stride, order, p);
        Ok(())
    })
}

#[allow(clippy::too_many_arguments)]
pub unsafe fn glMap2f(
    target: GLenum,
    u1: GLfloat,
    u2: GLfloat,
    ustride: GLint,
    uorder: GLint,
    v1: GLfloat,
    v2: GLfloat,
    vstride: GLint,
    vorder: GLint,
    pts: *const GLfloat,
) {
    call("glMap2f", |c| {
        let n = span(target, &[(ustride, uorder), (vstride, vorder)]);
        // SAFETY: GL's contract: uorder × vorder points at i·ustride + j·vstride.
        let p = unsafe { points(pts, n) };
        c.core()?
            .map_2f(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, p);
        Ok(())
    })
}

#[allow(clippy::too_many_arguments)]
pub unsafe fn glMap2d(
    target: GLenum,
    u1: GLdouble,
    u2: GLdouble,
    ustride: GLint,
    uorder: GLint,
    v1: GLdouble,
    v2: GLdouble,
    vstride: GLint,
    vorder: GLint,
    pts: *const GLdouble,
) {
    call("glMap2d", |c| {
        let n = span(target, &[(ustride, uorder), (vstride, vorder)]);
        // SAFETY: as glMap2f.
        let p = unsafe { points(pts, n) };
        c.core()?
            .map_2d(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, p);
        Ok(())
    })
}

/// Writes `vals` to the caller's array (nothing for NULL, where Mesa would crash).
///
/// # Safety
/// `out` is null or has room for `vals.len()` values.
unsafe fn write<T: Copy>(out: *mut T, vals: Option<Vec<T>>) {
    if let (false, Some(v)) = (out.is_null(), vals) {
        // SAFETY: room for the values the target and query name (GL's contract).
        unsafe { crate::entry::write_out(out, &v) };
    }
}

pub unsafe fn glGetMapfv(target: GLenum, query: GLenum, v: *mut GLfloat) {
    call("glGetMapfv", |c| {
        let vals = c.core()?.get_map_fv(target, query);
        // SAFETY: see `write`.
        unsafe { write(v, vals) };
        Ok(())
    })
}

pub unsafe fn glGetMapdv(target: GLenum, query: GLenum, v: *mut GLdouble) {
    call("glGetMapdv", |c| {
        let vals = c.core()?.get_map_dv(target, query);
        // SAFETY: see `write`.
        unsafe { write(v, vals) };
        Ok(())
    })
}

pub unsafe fn glGetMapiv(target: GLenum, query: GLenum, v: *mut GLint) {
    call("glGetMapiv", |c| {
        let vals = c.core()?.get_map_iv(target, query);
        // SAFETY: see `write`.
        unsafe { write(v, vals) };
        Ok(())
    })
}
