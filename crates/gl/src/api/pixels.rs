//! glReadPixels (GL 2.1 §4.3.2) and image export of the colour buffer.

use raster::framebuffer::ColorBuffer;

use crate::context::Context;
use crate::convert::{float_to_ubyte, float_to_ushort, unorm8_to_float};
use crate::enums::*;
use crate::types::*;

fn components(format: GLenum) -> Option<usize> {
    Some(match format {
        GL_RGBA | GL_BGRA => 4,
        GL_RGB | GL_BGR => 3,
        GL_RED | GL_GREEN | GL_BLUE | GL_ALPHA | GL_LUMINANCE | GL_DEPTH_COMPONENT
        | GL_STENCIL_INDEX => 1,
        GL_LUMINANCE_ALPHA => 2,
        _ => return None,
    })
}

fn type_bytes(ty: GLenum) -> Option<usize> {
    Some(match ty {
        GL_UNSIGNED_BYTE | GL_BYTE => 1,
        GL_UNSIGNED_SHORT | GL_SHORT => 2,
        GL_UNSIGNED_INT | GL_INT | GL_FLOAT => 4,
        _ => return None,
    })
}

/// Bytes glReadPixels writes for a w×h image with the given pack alignment; None for an
/// unsupported format/type.
pub fn image_size(
    w: GLsizei,
    h: GLsizei,
    format: GLenum,
    ty: GLenum,
    alignment: GLint,
) -> Option<usize> {
    let px = components(format)? * type_bytes(ty)?;
    let (w, h, a) = (
        w.max(0) as usize,
        h.max(0) as usize,
        alignment.max(1) as usize,
    );
    let row = (w * px).div_ceil(a) * a;
    Some(if h == 0 { 0 } else { row * (h - 1) + w * px })
}

impl Context {
    /// The pack alignment in force (GL_PACK_ALIGNMENT).
    pub fn pack_alignment(&self) -> GLint {
        self.pack_alignment
    }

    /// glReadPixels into `out` (rows bottom first, GL_PACK_ALIGNMENT honoured). Formats
    /// RGBA, RGB, BGRA, BGR, RED, GREEN, BLUE, ALPHA, LUMINANCE(_ALPHA) and DEPTH_COMPONENT;
    /// types UNSIGNED_BYTE, UNSIGNED_SHORT, UNSIGNED_INT and FLOAT. Pixels outside the
    /// framebuffer are left untouched.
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
        let (Some(nc), Some(tb)) = (components(format), type_bytes(ty)) else {
            return self.set_error(GL_INVALID_ENUM);
        };
        if !matches!(
            ty,
            GL_UNSIGNED_BYTE | GL_UNSIGNED_SHORT | GL_UNSIGNED_INT | GL_FLOAT
        ) {
            return self.set_error(GL_INVALID_ENUM);
        }
        if format == GL_DEPTH_COMPONENT && self.fb.info().depth_bits == 0
            || format == GL_STENCIL_INDEX && !self.fb.info().stencil
        {
            return self.set_error(GL_INVALID_OPERATION);
        }
        let Some(size) = image_size(w, h, format, ty, self.pack_alignment) else {
            return self.set_error(GL_INVALID_ENUM);
        };
        if out.len() < size {
            return self.set_error(GL_INVALID_VALUE);
        }
        self.flush_current();
        let a = self.pack_alignment as usize;
        let row = (w as usize * nc * tb).div_ceil(a) * a;
        self.join_raster();
        let fb = self.fb.get();
        let (fw, fh) = (fb.width as i64, fb.height as i64);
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
                let idx = fb.index(fx as usize, fy as usize);
                let vals: [f32; 4];
                let mut raw_depth = None;
                let comps: Vec<f32> = match format {
                    GL_DEPTH_COMPONENT => {
                        let d = fb.depth.as_ref().expect("checked above");
                        let max = ((1u64 << d.bits) - 1) as f64;
                        raw_depth = Some((d.values[idx], d.bits));
                        vec![(d.values[idx] as f64 / max) as f32]
                    }
                    GL_STENCIL_INDEX => {
                        vec![fb.stencil.as_ref().expect("checked")[idx] as f32]
                    }
                    _ => {
                        vals = match &fb.color {
                            ColorBuffer::Rgba8(v) => v[idx].map(unorm8_to_float),
                            ColorBuffer::RgbaF32(v) => v[idx],
                        };
                        let [r, g, b, al] = vals;
                        match format {
                            GL_RGBA => vec![r, g, b, al],
                            GL_RGB => vec![r, g, b],
                            GL_BGRA => vec![b, g, r, al],
                            GL_BGR => vec![b, g, r],
                            GL_RED => vec![r],
                            GL_GREEN => vec![g],
                            GL_BLUE => vec![b],
                            GL_ALPHA => vec![al],
                            GL_LUMINANCE => vec![(r + g + b).min(1.0)],
                            _ => vec![(r + g + b).min(1.0), al],
                        }
                    }
                };
                let base = j as usize * row + i as usize * nc * tb;
                for (k, &c) in comps.iter().enumerate() {
                    let o = base + k * tb;
                    match ty {
                        GL_UNSIGNED_BYTE => {
                            out[o] = if format == GL_STENCIL_INDEX {
                                c as u8
                            } else {
                                float_to_ubyte(c)
                            }
                        }
                        GL_UNSIGNED_SHORT => {
                            let v = match raw_depth {
                                Some((z, bits)) if bits >= 16 => (z >> (bits - 16)) as u16,
                                _ => float_to_ushort(c),
                            };
                            out[o..o + 2].copy_from_slice(&v.to_ne_bytes());
                        }
                        GL_UNSIGNED_INT => {
                            let v = match raw_depth {
                                // Replicate the top bits into the low ones (z24 → z32).
                                Some((z, 24)) => (z << 8) | (z >> 16),
                                Some((z, 16)) => (z << 16) | z,
                                _ => (c.clamp(0.0, 1.0) as f64 * 4294967295.0).round() as u32,
                            };
                            out[o..o + 4].copy_from_slice(&v.to_ne_bytes());
                        }
                        _ => out[o..o + 4].copy_from_slice(&c.to_ne_bytes()),
                    }
                }
            }
        }
    }

    /// The colour buffer as an RGBA8 image, top row first (float buffers clamped and rounded
    /// as an RGBA8 write would).
    pub fn to_image(&mut self) -> image::RgbaImage {
        self.flush_vertices();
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
