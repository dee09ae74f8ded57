//! Accessor data → numbers (glTF 2.0 §3.6.2): any component type, byte strides, the column
//! padding of small matrices, normalized integers (§3.11, "Animations" table of conversions)
//! and sparse substitution (§3.6.2.3). Every read is bounds-checked and returns an error
//! naming the accessor instead of panicking.

use crate::{err, Result};
use gltf::accessor::{DataType, Dimensions};

/// Largest number of components one accessor may hold (2^26: 256 MiB of f32).
pub const MAX_COMPONENTS: usize = 1 << 26;

/// The byte layout of one element.
struct Layout {
    /// Bytes per component.
    comp: usize,
    /// Components per element.
    comps: usize,
    /// Components per column and bytes from one column's start to the next (matrices of
    /// 1- and 2-byte components start every column on a 4-byte boundary).
    rows: usize,
    col_stride: usize,
    /// Bytes of one element, padding included.
    size: usize,
}

fn layout(ty: DataType, dims: Dimensions) -> Layout {
    let comp = ty.size();
    let (cols, rows) = match dims {
        Dimensions::Scalar => (1, 1),
        Dimensions::Vec2 => (1, 2),
        Dimensions::Vec3 => (1, 3),
        Dimensions::Vec4 => (1, 4),
        Dimensions::Mat2 => (2, 2),
        Dimensions::Mat3 => (3, 3),
        Dimensions::Mat4 => (4, 4),
    };
    let col_stride = if cols > 1 {
        (rows * comp).next_multiple_of(4)
    } else {
        rows * comp
    };
    Layout {
        comp,
        comps: cols * rows,
        rows,
        col_stride,
        size: col_stride * cols,
    }
}

/// One component's value as f64 (exact for every integer type), normalized if asked.
fn component(ty: DataType, normalized: bool, b: &[u8]) -> f64 {
    match ty {
        DataType::F32 => f32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
        DataType::U32 => u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
        DataType::I8 => {
            let v = b[0] as i8 as f64;
            if normalized {
                (v / 127.0).max(-1.0)
            } else {
                v
            }
        }
        DataType::U8 => {
            let v = b[0] as f64;
            if normalized {
                v / 255.0
            } else {
                v
            }
        }
        DataType::I16 => {
            let v = i16::from_le_bytes([b[0], b[1]]) as f64;
            if normalized {
                (v / 32767.0).max(-1.0)
            } else {
                v
            }
        }
        DataType::U16 => {
            let v = u16::from_le_bytes([b[0], b[1]]) as f64;
            if normalized {
                v / 65535.0
            } else {
                v
            }
        }
    }
}

/// The bytes `[offset, offset + len)` of buffer view `view`, checked against its buffer.
fn view_bytes<'b>(
    view: &gltf::buffer::View,
    buffers: &'b [Vec<u8>],
    what: &str,
) -> Result<&'b [u8]> {
    let buf = buffers
        .get(view.buffer().index())
        .ok_or_else(|| err!("{what}: buffer {} is missing", view.buffer().index()))?;
    let end = view.offset().checked_add(view.length());
    match end {
        Some(end) if end <= buf.len() => Ok(&buf[view.offset()..end]),
        _ => Err(err!(
            "{what}: buffer view {} (bytes {}..+{}) runs past the end of buffer {} ({} bytes)",
            view.index(),
            view.offset(),
            view.length(),
            view.buffer().index(),
            buf.len()
        )),
    }
}

/// Reads `count` elements of layout `l` from `bytes` starting at `offset`, `stride` apart,
/// into `out` (components as f64 through `conv`).
#[allow(clippy::too_many_arguments)]
fn read_elements<T>(
    bytes: &[u8],
    offset: usize,
    stride: usize,
    count: usize,
    l: &Layout,
    ty: DataType,
    normalized: bool,
    out: &mut Vec<T>,
    conv: &dyn Fn(f64) -> T,
) -> Option<()> {
    if count == 0 {
        return Some(());
    }
    let last = offset.checked_add(stride.checked_mul(count - 1)?)?;
    if last.checked_add(l.size)? > bytes.len() {
        return None;
    }
    for i in 0..count {
        let e = offset + i * stride;
        for c in 0..l.comps {
            let at = e + (c / l.rows) * l.col_stride + (c % l.rows) * l.comp;
            out.push(conv(component(ty, normalized, &bytes[at..at + l.comp])));
        }
    }
    Some(())
}

fn label(a: &gltf::Accessor, what: &str) -> String {
    match a.name() {
        Some(n) => format!("{what} (accessor {} '{n}')", a.index()),
        None => format!("{what} (accessor {})", a.index()),
    }
}

/// Reads an accessor's components, element after element, converted by `conv`.
fn read_with<T: Copy>(
    a: &gltf::Accessor,
    buffers: &[Vec<u8>],
    what: &str,
    zero: T,
    conv: &dyn Fn(f64) -> T,
) -> Result<Vec<T>> {
    let what = label(a, what);
    let ty = a.data_type();
    let l = layout(ty, a.dimensions());
    let count = a.count();
    let total = count
        .checked_mul(l.comps)
        .filter(|&n| n <= MAX_COMPONENTS)
        .ok_or_else(|| err!("{what}: count {count} is too large"))?;
    let normalized = a.normalized();
    let mut out = Vec::new();
    match a.view() {
        Some(view) => {
            let bytes = view_bytes(&view, buffers, &what)?;
            let stride = match view.stride() {
                Some(s) if s < l.size => {
                    return Err(err!(
                        "{what}: byteStride {s} of buffer view {} is smaller than an element ({} bytes)",
                        view.index(),
                        l.size
                    ))
                }
                Some(s) => s,
                None => l.size,
            };
            out.reserve(total);
            read_elements(
                bytes,
                a.offset(),
                stride,
                count,
                &l,
                ty,
                normalized,
                &mut out,
                conv,
            )
            .ok_or_else(|| {
                err!(
                    "{what}: {count} elements from byte {} runs past the end of buffer view {} ({} bytes)",
                    a.offset(),
                    view.index(),
                    bytes.len()
                )
            })?;
        }
        // No buffer view: zeros, then the sparse values (§3.6.2.3).
        None => out = vec![zero; total],
    }
    if let Some(s) = a.sparse() {
        let n = s.count();
        if n > count {
            return Err(err!(
                "{what}: sparse count {n} exceeds the accessor's count {count}"
            ));
        }
        let iv = s.indices();
        let ity = match iv.index_type() {
            gltf::accessor::sparse::IndexType::U8 => DataType::U8,
            gltf::accessor::sparse::IndexType::U16 => DataType::U16,
            gltf::accessor::sparse::IndexType::U32 => DataType::U32,
        };
        let ibytes = view_bytes(&iv.view(), buffers, &format!("{what} sparse indices"))?;
        let il = layout(ity, Dimensions::Scalar);
        let mut idx: Vec<usize> = Vec::new();
        read_elements(
            ibytes,
            iv.offset(),
            il.size,
            n,
            &il,
            ity,
            false,
            &mut idx,
            &|v| v as usize,
        )
        .ok_or_else(|| err!("{what}: sparse indices run past the end of their buffer view"))?;
        let vv = s.values();
        let vbytes = view_bytes(&vv.view(), buffers, &format!("{what} sparse values"))?;
        let mut vals: Vec<T> = Vec::new();
        read_elements(
            vbytes,
            vv.offset(),
            l.size,
            n,
            &l,
            ty,
            normalized,
            &mut vals,
            conv,
        )
        .ok_or_else(|| err!("{what}: sparse values run past the end of their buffer view"))?;
        for (k, &i) in idx.iter().enumerate() {
            if i >= count {
                return Err(err!(
                    "{what}: sparse index {i} is out of range (count {count})"
                ));
            }
            out[i * l.comps..(i + 1) * l.comps]
                .copy_from_slice(&vals[k * l.comps..(k + 1) * l.comps]);
        }
    }
    Ok(out)
}

/// The accessor's components as f32 (normalized integers mapped to [0, 1] or [−1, 1]).
pub fn read_f32(a: &gltf::Accessor, buffers: &[Vec<u8>], what: &str) -> Result<Vec<f32>> {
    read_with(a, buffers, what, 0.0f32, &|v| v as f32)
}

/// The accessor's components as integers; the accessor must have an unsigned integer type
/// and not be normalized (indices, JOINTS_n).
pub fn read_u32(a: &gltf::Accessor, buffers: &[Vec<u8>], what: &str) -> Result<Vec<u32>> {
    if !matches!(a.data_type(), DataType::U8 | DataType::U16 | DataType::U32) || a.normalized() {
        return Err(err!(
            "{}: component type {:?}{} where unsigned integers are required",
            label(a, what),
            a.data_type(),
            if a.normalized() { " (normalized)" } else { "" }
        ));
    }
    read_with(a, buffers, what, 0u32, &|v| v as u32)
}

/// [`read_f32`] grouped into `N`-component elements; the accessor must have `N` components.
pub fn read_vec<const N: usize>(
    a: &gltf::Accessor,
    buffers: &[Vec<u8>],
    what: &str,
) -> Result<Vec<[f32; N]>> {
    let comps = a.dimensions().multiplicity();
    if comps != N {
        return Err(err!(
            "{}: type {:?} where {N} components are required",
            label(a, what),
            a.dimensions()
        ));
    }
    let v = read_f32(a, buffers, what)?;
    Ok(v.chunks_exact(N)
        .map(|c| {
            let mut e = [0.0; N];
            e.copy_from_slice(c);
            e
        })
        .collect())
}
