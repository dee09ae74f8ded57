//! glReadPixels (GL 2.1 §4.3.2) with the full pack state and every GL 1.5 format and type,
//! as Mesa's CPU path (readpix.c; docs/mesa-findings.md "Pixel path" §5), and image export
//! of the colour buffer.

use raster::framebuffer::ColorBuffer;

use crate::context::Context;
use crate::convert::{c_to_i32, c_to_u32, float_to_ubyte};
use crate::enums::*;
use crate::pixel::format::{self, components, type_of, Component, Layout, Scalar, Type};
use crate::pixel::pack::{self, Value};
use crate::pixel::transfer;
use crate::types::*;

/// Bytes glReadPixels writes for a w×h image with the given pack alignment (other pack
/// parameters at their defaults); None for an invalid format/type.
pub fn image_size(
    w: GLsizei,
    h: GLsizei,
    format: GLenum,
    ty: GLenum,
    alignment: GLint,
) -> Option<usize> {
    let st = format::PixelStore {
        alignment,
        ..Default::default()
    };
    format::image_bytes(w, h, format, ty, &st)
}

/// Mesa's `_mesa_is_color_format` for the formats glReadPixels can be given.
fn is_color_format(f: GLenum) -> bool {
    matches!(
        f,
        GL_RED
            | GL_GREEN
            | GL_BLUE
            | GL_ALPHA
            | GL_LUMINANCE
            | GL_LUMINANCE_ALPHA
            | GL_INTENSITY
            | GL_RG
            | GL_RGB
            | GL_BGR
            | GL_RGBA
            | GL_BGRA
            | GL_ABGR_EXT
    ) || format::is_integer_format(f)
}

impl Context {
    /// Whether the buffer a pixel operation on `format` reads exists (Mesa's
    /// renderbuffer_exists for reading): colour formats need a read buffer other than
    /// GL_NONE, depth and stencil formats their buffers; colour indices never exist.
    pub(crate) fn source_exists(&self, format: GLenum) -> bool {
        let info = self.fb.info();
        match format {
            GL_DEPTH_COMPONENT | GL_DEPTH => info.depth_bits > 0,
            GL_STENCIL_INDEX | GL_STENCIL => info.stencil,
            GL_DEPTH_STENCIL => info.depth_bits > 0 && info.stencil,
            GL_COLOR => self.buffers.read != GL_NONE,
            f if is_color_format(f) => self.buffers.read != GL_NONE,
            _ => false,
        }
    }

    /// glReadPixels into `out`, which starts at the pointer the call was given and holds
    /// the image under the pack state (ROW_LENGTH, SKIP_PIXELS, SKIP_ROWS, ALIGNMENT,
    /// SWAP_BYTES). Pixels outside the framebuffer are left untouched. Executed at once while
    /// a list is compiled (§5.4).
    #[allow(clippy::too_many_arguments)]
    pub fn read_pixels(
        &mut self,
        x: GLint,
        y: GLint,
        w: GLsizei,
        h: GLsizei,
        format: GLenum,
        ty: GLenum,
        out: &mut [u8],
    ) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        if w < 0 || h < 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        // The renderbuffer Mesa picks by format must exist (checked before the types).
        let info = *self.fb.info();
        let rb = if is_color_format(format) {
            self.buffers.read != GL_NONE
        } else if matches!(format, GL_DEPTH_COMPONENT | GL_DEPTH_STENCIL) {
            info.depth_bits > 0
        } else {
            info.stencil
        };
        if !rb {
            return self.set_error(GL_INVALID_OPERATION);
        }
        let e = format::check_format_and_type(format, ty);
        if e != GL_NO_ERROR {
            return self.set_error(e);
        }
        if !self.source_exists(format) || format::is_integer_format(format) {
            return self.set_error(GL_INVALID_OPERATION);
        }
        let Some(layout) = Layout::new(w, h, format, ty, &self.pixel.pack) else {
            return self.set_error(GL_INVALID_ENUM);
        };
        if w == 0 || h == 0 {
            return;
        }
        if out.len() < layout.span() {
            return self.set_error(GL_INVALID_VALUE);
        }
        self.flush_current();
        self.flush_bitmaps();
        self.join_raster();
        let t = self.pixel.transfer;
        let maps = self.pixel.maps.clone();
        // A buffer without alpha (OSMESA_RGB) reads alpha 1.
        let no_alpha = self.color_bits.is_some_and(|b| b[3] == 0);
        let fb = self.fb.get();
        let (fw, fh) = (fb.width as i64, fb.height as i64);
        let swap = layout.swap > 1;
        let Some(tyk) = type_of(ty) else { return };
        for j in 0..h as i64 {
            let fy = y as i64 + j;
            if fy < 0 || fy >= fh {
                continue;
            }
            for i in 0..w as i64 {
                let fx = x as i64 + i;
                if fx < 0 || fx >= fw {
                    continue;
                }
                let (px, py) = (fx as usize, fy as usize);
                let off = layout.offset(j as usize, i as usize);
                match format {
                    GL_DEPTH_COMPONENT => read_depth(fb, px, py, &t, tyk, ty, out, off, swap),
                    GL_STENCIL_INDEX => {
                        let s = fb.stencil.as_ref().map_or(0, |s| s[fb.index(px, py)]);
                        let s = transfer::cpu_stencil(&t, &maps, s);
                        if let Type::Scalar(sc) = tyk {
                            pack::store_scalar(out, off, 0, sc, Value::Index(s as u32), swap);
                        }
                    }
                    GL_DEPTH_STENCIL => {
                        read_depth_stencil(fb, px, py, &t, &maps, tyk, out, off, swap)
                    }
                    _ => read_color(
                        fb, px, py, no_alpha, &t, &maps, format, ty, tyk, out, off, swap,
                    ),
                }
            }
        }
    }

    /// The colour buffer as an RGBA8 image, top row first (float buffers clamped and rounded
    /// as an RGBA8 write would).
    pub fn to_image(&mut self) -> image::RgbaImage {
        self.flush_vertices();
        self.flush_bitmaps();
        self.join_raster();
        let fb = self.fb.get();
        let (w, h) = (fb.width, fb.height);
        let mut img = image::RgbaImage::new(w as u32, h as u32);
        for y in 0..h {
            for x in 0..w {
                let i = fb.index(x, y);
                let px = match &fb.color {
                    ColorBuffer::Rgba8(v) => v[i],
                    ColorBuffer::RgbaF32(v) => v[i].map(float_to_ubyte),
                };
                img.put_pixel(x as u32, (h - 1 - y) as u32, image::Rgba(px));
            }
        }
        img
    }

    /// Saves the colour buffer as a PNG.
    pub fn save_png(&mut self, path: impl AsRef<std::path::Path>) -> Result<(), image::ImageError> {
        self.to_image()
            .save_with_format(path, image::ImageFormat::Png)
    }
}

/// The stored depth at (x, y) as Mesa's float unpack gives it (Z24: z·(1/16777215) in
/// double; Z16: z·f32(1/65535)).
fn depth_float(fb: &raster::Framebuffer, x: usize, y: usize) -> (u32, u32, f32) {
    let Some(d) = fb.depth.as_ref() else {
        return (0, 24, 0.0);
    };
    let z = d.values[fb.index(x, y)];
    let f = if d.bits == 16 {
        z as f32 * (1.0f64 / 65535.0) as f32
    } else {
        (z as f64 * (1.0 / ((1u64 << d.bits) - 1) as f64)) as f32
    };
    (z, d.bits, f)
}

#[allow(clippy::too_many_arguments)]
fn read_depth(
    fb: &raster::Framebuffer,
    x: usize,
    y: usize,
    t: &transfer::PixelTransfer,
    tyk: Type,
    ty: GLenum,
    out: &mut [u8],
    off: usize,
    swap: bool,
) {
    let (z, bits, f) = depth_float(fb, x, y);
    let sb = t.depth_ops();
    if ty == GL_UNSIGNED_INT && !sb && !swap {
        // The integer fast path: the stored value widened by bit replication.
        let v = match bits {
            16 => (z << 16) | z,
            24 => (z << 8) | (z >> 16),
            _ => z,
        };
        return pack_put(out, off, &v.to_ne_bytes(), false);
    }
    let f = if sb {
        (f * t.depth_scale + t.depth_bias).clamp(0.0, 1.0)
    } else {
        f
    };
    let Type::Scalar(s) = tyk else { return };
    match s {
        Scalar::U8 => pack_put(
            out,
            off,
            &[c_to_i32(f as f64 * 255.0f32 as f64) as u8],
            false,
        ),
        Scalar::I8 => {
            let v = (c_to_i32((255.0f32 * f) as f64) - 1) / 2;
            pack_put(out, off, &[v as i8 as u8], false)
        }
        Scalar::U16 => {
            let v = (f.clamp(0.0, 1.0) * 65535.0).round_ties_even() as u16;
            pack_put(out, off, &v.to_ne_bytes(), swap)
        }
        Scalar::I16 => {
            let v = (c_to_i32((65535.0f32 * f) as f64) - 1) / 2;
            pack_put(out, off, &(v as i16).to_ne_bytes(), swap)
        }
        Scalar::U32 => pack_put(
            out,
            off,
            &c_to_u32(f as f64 * 4294967295.0).to_ne_bytes(),
            swap,
        ),
        Scalar::I32 => pack_put(
            out,
            off,
            &c_to_i32(2147483647.0 * f as f64).to_ne_bytes(),
            swap,
        ),
        Scalar::F32 => pack_put(out, off, &f.to_ne_bytes(), swap),
        Scalar::F16 => pack_put(out, off, &pack::float_to_half(f).to_ne_bytes(), swap),
    }
}

#[allow(clippy::too_many_arguments)]
fn read_depth_stencil(
    fb: &raster::Framebuffer,
    x: usize,
    y: usize,
    t: &transfer::PixelTransfer,
    maps: &transfer::PixelMaps,
    tyk: Type,
    out: &mut [u8],
    off: usize,
    swap: bool,
) {
    let (z, bits, f) = depth_float(fb, x, y);
    let s = fb.stencil.as_ref().map_or(0, |s| s[fb.index(x, y)]);
    let s = transfer::cpu_stencil(t, maps, s) as u32;
    match tyk {
        Type::Depth24Stencil8 => {
            let z24 = if !t.depth_ops() && bits == 24 {
                z
            } else {
                let f = if t.depth_ops() {
                    (f * t.depth_scale + t.depth_bias).clamp(0.0, 1.0)
                } else {
                    f
                };
                (f as f64 * 16777215.0) as u32
            };
            pack_put(out, off, &((z24 << 8) | s).to_ne_bytes(), swap);
        }
        Type::Float32Stencil8 => {
            let f = if t.depth_ops() {
                (f * t.depth_scale + t.depth_bias).clamp(0.0, 1.0)
            } else {
                f
            };
            pack_put(out, off, &f.to_ne_bytes(), swap);
            pack_put(out, off + 4, &s.to_ne_bytes(), swap);
        }
        _ => {}
    }
}

fn pack_put(out: &mut [u8], off: usize, v: &[u8], swap: bool) {
    if let Some(d) = out.get_mut(off..off + v.len()) {
        d.copy_from_slice(v);
        if swap {
            d.reverse();
        }
    }
}

/// One pixel of a colour read: Mesa converts RGBA8 with integer arithmetic unless pixel
/// transfer or luminance needs the float path.
#[allow(clippy::too_many_arguments)]
fn read_color(
    fb: &raster::Framebuffer,
    x: usize,
    y: usize,
    no_alpha: bool,
    t: &transfer::PixelTransfer,
    maps: &transfer::PixelMaps,
    format: GLenum,
    ty: GLenum,
    tyk: Type,
    out: &mut [u8],
    off: usize,
    swap: bool,
) {
    let idx = fb.index(x, y);
    let (mut raw8, mut rawf): (Option<[u8; 4]>, [f32; 4]) = match &fb.color {
        ColorBuffer::Rgba8(v) => (Some(v[idx]), v[idx].map(|c| c as f32 * (1.0 / 255.0))),
        ColorBuffer::RgbaF32(v) => (None, v[idx]),
    };
    if no_alpha {
        if let Some(p) = raw8.as_mut() {
            p[3] = 255;
        }
        rawf[3] = 1.0;
    }
    let Some(comps) = components(format) else {
        return;
    };
    let lum = comps.contains(&Component::Luminance);
    let ops = t.color_ops();
    let vals: [Value; 4] = if !lum && !ops && raw8.is_some() {
        let p = raw8.unwrap_or_default();
        std::array::from_fn(|k| match comps.get(k) {
            Some(Component::Rgba(c)) => Value::Unorm8(p[*c]),
            _ => Value::Unorm8(0),
        })
    } else {
        let mut v = if ops {
            transfer::cpu_color(t, maps, rawf)
        } else {
            rawf
        };
        if lum {
            // The luminance path clamps (IMAGE_CLAMP_BIT) before summing.
            v = v.map(|c| c.clamp(0.0, 1.0));
        }
        let l = (v[0] + v[1] + v[2]).clamp(0.0, 1.0);
        std::array::from_fn(|k| match comps.get(k) {
            Some(Component::Rgba(c)) => Value::Float(v[*c]),
            Some(Component::Luminance) => Value::Float(l),
            _ => Value::Float(0.0),
        })
    };
    match tyk {
        Type::Scalar(s) => {
            for (k, &v) in vals.iter().enumerate().take(comps.len()) {
                pack::store_scalar(out, off, k, s, v, swap);
            }
        }
        Type::Packed(_) => pack::store_packed(out, off, ty, &vals[..comps.len()], swap),
        Type::R11G11B10F | Type::Rgb9E5 => {
            let f = |k: usize| match vals[k] {
                Value::Unorm8(x) => x as f32 * (1.0 / 255.0),
                Value::Float(f) => f,
                Value::Index(i) => i as f32,
            };
            let v = if tyk == Type::Rgb9E5 {
                pack::float3_to_rgb9e5([f(0), f(1), f(2)])
            } else {
                pack::float_to_ufloat(f(0), 6)
                    | pack::float_to_ufloat(f(1), 6) << 11
                    | pack::float_to_ufloat(f(2), 5) << 22
            };
            pack_put(out, off, &v.to_ne_bytes(), swap)
        }
        _ => {}
    }
}
