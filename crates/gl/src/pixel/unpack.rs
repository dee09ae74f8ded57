//! Reading client images (GL 2.1 §3.6.4): the values of a glDrawPixels / glBitmap image
//! as llvmpipe samples them from the texture it uploads (docs/mesa-findings.md "Pixel path"
//! §3). Colours come out as the sampled float texel, depths as the sampled float of the
//! depth texture Mesa picks for the type, stencil and colour indices as integers.

use super::format::{components, type_of, Component, Layout, PixelStore, Scalar, Type};
use crate::enums::*;
use crate::types::*;

/// A client image: its bytes, starting at the address the GL call was given, and its layout.
#[derive(Clone, Copy, Debug)]
pub struct ClientImage<'a> {
    pub data: &'a [u8],
    pub layout: Layout,
    pub format: GLenum,
    pub ty: GLenum,
    pub lsb_first: bool,
}

/// The unpack state st_DrawPixels reads a colour-index image with, after its clipping
/// ([`ClientImage::mesa_color_index`]): the drawn size, the skips, a non-zero row length
/// and the alignment.
#[derive(Clone, Copy, Debug)]
pub struct IndexUnpack {
    pub width: usize,
    pub height: usize,
    pub skip_pixels: usize,
    pub skip_rows: usize,
    pub row_length: usize,
    pub alignment: usize,
}

/// One raw component value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Raw {
    /// An unsigned field of `bits` bits.
    U(u32, u32),
    /// A signed value of `bits` bits.
    S(i32, u32),
    F(f32),
}

/// Bytes `n` long at `off`, reversed when byte swapping applies to this element size.
fn bytes<const N: usize>(data: &[u8], off: usize, swap: bool) -> [u8; N] {
    let mut b = [0u8; N];
    if let Some(s) = data.get(off..off + N) {
        b.copy_from_slice(s);
    }
    if swap {
        b.reverse();
    }
    b
}

/// IEEE half → single.
pub fn half_to_float(h: u16) -> f32 {
    let s = (h >> 15) as u32;
    let e = ((h >> 10) & 0x1f) as u32;
    let m = (h & 0x3ff) as u32;
    let bits = if e == 0 {
        if m == 0 {
            s << 31
        } else {
            // Subnormal: normalise.
            let mut e2 = 127 - 15 + 1;
            let mut m2 = m;
            while m2 & 0x400 == 0 {
                m2 <<= 1;
                e2 -= 1;
            }
            (s << 31) | ((e2 as u32) << 23) | ((m2 & 0x3ff) << 13)
        }
    } else if e == 31 {
        (s << 31) | 0x7f80_0000 | (m << 13)
    } else {
        (s << 31) | ((e + 127 - 15) << 23) | (m << 13)
    };
    f32::from_bits(bits)
}

/// An unsigned float of `mbits` mantissa and 5 exponent bits (R11G11B10F) → single.
fn ufloat_to_float(v: u32, mbits: u32) -> f32 {
    let e = v >> mbits;
    let m = v & ((1 << mbits) - 1);
    if e == 0 {
        m as f32 / (1 << mbits) as f32 * 2f32.powi(-14)
    } else if e == 31 {
        if m == 0 {
            f32::INFINITY
        } else {
            f32::NAN
        }
    } else {
        (1.0 + m as f32 / (1 << mbits) as f32) * 2f32.powi(e as i32 - 15)
    }
}

impl<'a> ClientImage<'a> {
    /// The image of a GL call: `data` starts at the call's pointer.
    pub fn new(
        data: &'a [u8],
        width: GLsizei,
        height: GLsizei,
        format: GLenum,
        ty: GLenum,
        st: &PixelStore,
    ) -> Option<ClientImage<'a>> {
        Some(ClientImage {
            data,
            layout: Layout::new(width, height, format, ty, st)?,
            format,
            ty,
            lsb_first: st.lsb_first,
        })
    }

    /// Bit `c` of row `r` of a GL_BITMAP image.
    pub fn bit(&self, r: usize, c: usize) -> bool {
        let (byte, b) = self.layout.bit(r, c);
        let v = self.data.get(byte).copied().unwrap_or(0);
        if self.lsb_first {
            (v >> b) & 1 != 0
        } else {
            (v >> (7 - b)) & 1 != 0
        }
    }

    /// The raw components of pixel `c` of row `r`, in client order.
    pub fn raw(&self, r: usize, c: usize) -> [Raw; 4] {
        if self.layout.bitmap {
            let mut out = [Raw::U(0, 8); 4];
            out[0] = Raw::U(self.bit(r, c) as u32, 1);
            return out;
        }
        self.raw_at(self.layout.offset(r, c))
    }

    /// Bit `pos` of the image's bytes, counted from the first byte in the unpack bit order.
    fn bit_at(&self, pos: usize) -> bool {
        let v = self.data.get(pos / 8).copied().unwrap_or(0);
        let b = pos % 8;
        if self.lsb_first {
            (v >> b) & 1 != 0
        } else {
            (v >> (7 - b)) & 1 != 0
        }
    }

    /// The colour index glDrawPixels(GL_COLOR_INDEX) draws at (c, r) of the image `u`
    /// describes (after st_DrawPixels' clipping) on Mesa 22.3.6, None where Mesa reads memory
    /// it never wrote. texstore_rgba unpacks the image twice:
    /// _mesa_unpack_color_index_to_rgba_float extracts width·height indices as one
    /// contiguous run from the image's first pixel (the skips applied, rows neither padded
    /// nor ROW_LENGTH apart) into a tight RGBA image, which _mesa_format_convert then reads
    /// under the same unpack state again: row stride ROW_LENGTH RGBA8 texels padded to the
    /// alignment, the skips applied a second time. Texel (c, r) is run element
    /// `(SKIP_ROWS + r)·stride + SKIP_PIXELS + c`, undefined from width·height on.
    /// docs/mesa-findings.md "Pixel path" §3.
    pub fn mesa_color_index(&self, r: usize, c: usize, u: &IndexUnpack) -> Option<u32> {
        let l = &self.layout;
        let stride = (u.row_length * 4).div_ceil(u.alignment) * u.alignment / 4;
        let k = (u.skip_rows + r) * stride + u.skip_pixels + c;
        if k >= u.width * u.height {
            return None;
        }
        if l.bitmap {
            return Some(self.bit_at(u.skip_rows * l.stride * 8 + u.skip_pixels + k) as u32);
        }
        let off = u.skip_rows * l.stride + (u.skip_pixels + k) * l.pixel;
        Some(match self.raw_at(off)[0] {
            Raw::U(v, _) => v,
            Raw::S(v, _) => v as u32,
            Raw::F(f) => f as i64 as u32,
        })
    }

    /// A copy of the image as Mesa's display lists keep it (_mesa_unpack_image): rows
    /// unpadded and unskipped, bytes swapped to native order, bitmaps most significant bit
    /// first in rows of whole bytes; it is drawn with the default unpack state
    /// ([`PixelStore::list_default`]).
    pub fn tight_copy(&self) -> Vec<u8> {
        let l = &self.layout;
        let (w, h) = (l.width, l.height);
        if l.bitmap {
            let row = w.div_ceil(8);
            let mut out = vec![0u8; row * h];
            for r in 0..h {
                for c in 0..w {
                    if self.bit(r, c) {
                        out[r * row + c / 8] |= 0x80 >> (c % 8);
                    }
                }
            }
            return out;
        }
        let row = w * l.pixel;
        let mut out = vec![0u8; row * h];
        for r in 0..h {
            let off = l.offset(r, 0);
            if let Some(src) = self.data.get(off..off + row) {
                out[r * row..(r + 1) * row].copy_from_slice(src);
            }
            if l.swap > 1 {
                out[r * row..(r + 1) * row]
                    .chunks_exact_mut(l.swap)
                    .for_each(|e| e.reverse());
            }
        }
        out
    }

    /// The raw components of the (non-bitmap) pixel at byte `off`, in client order.
    fn raw_at(&self, off: usize) -> [Raw; 4] {
        let mut out = [Raw::U(0, 8); 4];
        let sw = self.layout.swap > 1;
        let d = self.data;
        let Some(t) = type_of(self.ty) else {
            return out;
        };
        match t {
            Type::Scalar(s) => {
                let n = components(self.format).map_or(1, |c| c.len());
                let sz = s.bytes();
                for (k, o) in out.iter_mut().enumerate().take(n) {
                    let at = off + k * sz;
                    *o = match s {
                        Scalar::U8 => Raw::U(bytes::<1>(d, at, false)[0] as u32, 8),
                        Scalar::I8 => Raw::S(bytes::<1>(d, at, false)[0] as i8 as i32, 8),
                        Scalar::U16 => Raw::U(u16::from_ne_bytes(bytes(d, at, sw)) as u32, 16),
                        Scalar::I16 => Raw::S(i16::from_ne_bytes(bytes(d, at, sw)) as i32, 16),
                        Scalar::U32 => Raw::U(u32::from_ne_bytes(bytes(d, at, sw)), 32),
                        Scalar::I32 => Raw::S(i32::from_ne_bytes(bytes(d, at, sw)), 32),
                        Scalar::F32 => Raw::F(f32::from_ne_bytes(bytes(d, at, sw))),
                        Scalar::F16 => Raw::F(half_to_float(u16::from_ne_bytes(bytes(d, at, sw)))),
                    };
                }
            }
            Type::Packed(p) => {
                let v = match p.bytes {
                    1 => bytes::<1>(d, off, false)[0] as u32,
                    2 => u16::from_ne_bytes(bytes(d, off, sw)) as u32,
                    _ => u32::from_ne_bytes(bytes(d, off, sw)),
                };
                let f = p.fields(v);
                for (k, &b) in p.bits.iter().enumerate() {
                    out[k] = Raw::U(f[k], b);
                }
            }
            Type::R11G11B10F => {
                let v = u32::from_ne_bytes(bytes(d, off, sw));
                out[0] = Raw::F(ufloat_to_float(v & 0x7ff, 6));
                out[1] = Raw::F(ufloat_to_float((v >> 11) & 0x7ff, 6));
                out[2] = Raw::F(ufloat_to_float(v >> 22, 5));
            }
            Type::Rgb9E5 => {
                let v = u32::from_ne_bytes(bytes(d, off, sw));
                let e = (v >> 27) as i32;
                let scale = 2f32.powi(e - 15 - 9);
                for (k, o) in out.iter_mut().enumerate().take(3) {
                    *o = Raw::F(((v >> (9 * k)) & 0x1ff) as f32 * scale);
                }
            }
            Type::Depth24Stencil8 => {
                let v = u32::from_ne_bytes(bytes(d, off, sw));
                out[0] = Raw::U(v >> 8, 24);
                out[1] = Raw::U(v & 0xff, 8);
            }
            Type::Float32Stencil8 => {
                out[0] = Raw::F(f32::from_ne_bytes(bytes(d, off, sw)));
                out[1] = Raw::U(u32::from_ne_bytes(bytes(d, off + 4, sw)) & 0xff, 8);
            }
            Type::Bitmap => {}
        }
        out
    }

    /// The colour glDrawPixels samples at pixel (c, r): the texel of the texture llvmpipe
    /// uploads the image to, as a float RGBA (missing components R, G, B = 0, A = 1).
    pub fn texel(&self, r: usize, c: usize) -> [f32; 4] {
        let raw = self.raw(r, c);
        let comps = components(self.format).unwrap_or(&[]);
        let mut rgba = [0.0, 0.0, 0.0, 1.0];
        for (k, comp) in comps.iter().enumerate() {
            let v = sampled(raw[k], self.ty);
            match *comp {
                Component::Rgba(i) => rgba[i] = v,
                Component::Luminance => {
                    rgba[0] = v;
                    rgba[1] = v;
                    rgba[2] = v;
                }
                _ => {}
            }
        }
        rgba
    }

    /// The integer of a colour or stencil index at (c, r): floats truncate, negative values
    /// wrap as unsigned.
    pub fn index(&self, r: usize, c: usize) -> u32 {
        match self.raw(r, c)[0] {
            Raw::U(v, _) => v,
            Raw::S(v, _) => v as u32,
            Raw::F(f) => f as i64 as u32,
        }
    }

    /// The float depth glDrawPixels(GL_DEPTH_COMPONENT) writes at (c, r): the value sampled
    /// from the depth texture Mesa uploads for the type, with GL_DEPTH_SCALE/BIAS applied
    /// before the upload (p_drawpix_depth).
    pub fn depth(&self, r: usize, c: usize, scale: f32, bias: f32) -> f32 {
        let raw = self.raw(r, c)[0];
        let sb = scale != 1.0 || bias != 0.0;
        let apply = |f: f32| (f * scale + bias).clamp(0.0, 1.0);
        match self.ty {
            GL_FLOAT => {
                let Raw::F(f) = raw else { return 0.0 };
                let f = if sb { f * scale + bias } else { f };
                if f.is_nan() {
                    0.0
                } else {
                    f.clamp(0.0, 1.0)
                }
            }
            GL_UNSIGNED_SHORT => {
                let Raw::U(x, _) = raw else { return 0.0 };
                let z16 = if sb {
                    (apply(x as f32 * (1.0 / 65535.0)) * 65535.0) as u32
                } else {
                    x
                };
                z16 as f32 * (1.0 / 65535.0)
            }
            GL_UNSIGNED_INT => {
                let Raw::U(x, _) = raw else { return 0.0 };
                let x32 = if sb {
                    let f = apply(((x as f64) * (1.0 / 4294967295.0)) as f32);
                    let z = f as f64 * 4294967295.0;
                    if z >= 4294967295.0 {
                        u32::MAX
                    } else {
                        z as u32
                    }
                } else {
                    x
                };
                // gallivm's unorm32 → float keeps the top 23 bits.
                ((x32 >> 9) as f32 * (1.0 / 8388608.0)) * (8388608.0f64 / 8388607.0) as f32
            }
            _ => {
                // UNSIGNED_BYTE, BYTE, SHORT, INT, HALF_FLOAT: Mesa's conversion macros (or
                // the half's value), then a truncating store into a Z24 texture.
                let f = match raw {
                    Raw::U(x, _) => x as f32 / 255.0,
                    Raw::S(x, 8) => {
                        if x == 0 {
                            0.0
                        } else {
                            (2.0 * x as f32 + 1.0) * (1.0 / 255.0)
                        }
                    }
                    Raw::S(x, 16) => {
                        if x == 0 {
                            0.0
                        } else {
                            (2.0 * x as f32 + 1.0) * (1.0 / 65535.0)
                        }
                    }
                    Raw::S(x, _) => ((2.0 * x as f32 + 1.0) as f64 * (1.0 / 4294967294.0)) as f32,
                    Raw::F(f) => f,
                };
                let f = if sb { apply(f) } else { f.clamp(0.0, 1.0) };
                let zt = (f * 16777215.0) as u32;
                zt as f32 * (1.0 / 16777215.0)
            }
        }
    }
}

/// 8-bit bit replication of an `n`-bit unorm field.
fn replicate8(x: u32, n: u32) -> u32 {
    let mut r = 0u32;
    let mut have = 0;
    while have < 8 {
        r = (r << n) | x;
        have += n;
    }
    r >> (have - 8)
}

/// The float llvmpipe samples for one client component (docs/mesa-findings.md "Pixel path"
/// §3, p_drawpix_conv: exact for every GL 1.5 format × type).
pub fn sampled(raw: Raw, ty: GLenum) -> f32 {
    let unorm = |x: u32, n: u32| x as f32 * (1.0 / ((1u64 << n) - 1) as f32);
    let snorm = |x: i32, n: u32| {
        let m = ((1i64 << (n - 1)) - 1) as f32;
        (x as f32 * (1.0 / m)).max(-1.0)
    };
    match raw {
        Raw::F(f) => f,
        Raw::U(x, 32) => {
            // A 32-bit unorm image is uploaded as 16-bit unorm.
            let u16 = (x as u64 * 65535 + 0x7fff_ffff) / 0xffff_ffff;
            unorm(u16 as u32, 16)
        }
        Raw::S(x, 32) => snorm(x >> 16, 16),
        Raw::S(x, n) => snorm(x, n),
        Raw::U(x, n) => match ty {
            GL_UNSIGNED_SHORT_5_6_5
            | GL_UNSIGNED_SHORT_5_6_5_REV
            | GL_UNSIGNED_SHORT_5_5_5_1
            | GL_UNSIGNED_SHORT_1_5_5_5_REV => replicate8(x, n) as f32 * (1.0 / 255.0),
            _ => unorm(x, n),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn halves_convert_exactly() {
        assert_eq!(half_to_float(0x3c00), 1.0);
        assert_eq!(half_to_float(0xc000), -2.0);
        assert_eq!(half_to_float(0x0001), 2f32.powi(-24));
        assert_eq!(half_to_float(0x7bff), 65504.0);
    }

    #[test]
    fn replication_of_short_fields() {
        assert_eq!(replicate8(31, 5), 255);
        assert_eq!(replicate8(1, 5), 8);
        assert_eq!(replicate8(63, 6), 255);
        assert_eq!(replicate8(1, 1), 255);
    }
}
