//! Client images into texel sources (Mesa main/texstore.c `texstore_rgba`, the depth
//! texstores, format_utils.c `_mesa_format_convert`): which intermediate each upload goes
//! through decides its rounding, and `raster::texture::Image::store` does the last step.
//!
//! * Pixel transfer (scale/bias, colour maps) in effect: float RGBA, transfer applied.
//! * The client layout is the storage layout: the values as they are (memcpy).
//! * Otherwise `_mesa_format_convert`'s choice: storage of 16-bit array formats from
//!   non-packed client types converts straight to 16 bits; storage of at most 8 bits goes
//!   through 8-bit RGBA (straight from GL_RGBA/GL_FLOAT into a packed format); the 10-bit
//!   packed formats through float (8-bit RGBA for GL_RGBA/GL_UNSIGNED_BYTE).
//!
//! Client images are read through the pixel path's decoder (`crate::pixel::unpack`), which
//! applies the unpack state (row length, skips, alignment, byte swapping).

use raster::texture::{Format, Source};

use crate::enums::*;
use crate::pixel::format::{components, type_of, Component, Layout, PixelStore, Type};
use crate::pixel::transfer::{cpu_color, PixelMaps, PixelTransfer};
use crate::pixel::unpack::{ClientImage, Raw};
use crate::types::*;

/// Owned texel values for [`raster::texture::Image::store`].
#[derive(Clone, Debug)]
pub enum Texels {
    Rgba8(Vec<[u8; 4]>),
    Rgba16(Vec<[u16; 4]>),
    RgbaF32(Vec<[f32; 4]>),
    DepthF32(Vec<f32>),
    Raw(Vec<[u32; 4]>),
}

impl Texels {
    /// The borrowed source.
    pub fn source(&self) -> Source<'_> {
        match self {
            Texels::Rgba8(v) => Source::Rgba8(v),
            Texels::Rgba16(v) => Source::Rgba16(v),
            Texels::RgbaF32(v) => Source::RgbaF32(v),
            Texels::DepthF32(v) => Source::DepthF32(v),
            Texels::Raw(v) => Source::Raw(v),
        }
    }

    /// The number of texels.
    pub fn len(&self) -> usize {
        match self {
            Texels::Rgba8(v) => v.len(),
            Texels::Rgba16(v) => v.len(),
            Texels::RgbaF32(v) => v.len(),
            Texels::DepthF32(v) => v.len(),
            Texels::Raw(v) => v.len(),
        }
    }

    /// True when empty.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// u_uintN_max.
fn umax(n: u32) -> u64 {
    (1u64 << n) - 1
}

/// `_mesa_unorm_to_unorm` (EXTEND_NORMALIZED_INT when widening).
pub fn unorm_to_unorm(x: u32, src: u32, dst: u32) -> u32 {
    use std::cmp::Ordering::*;
    match src.cmp(&dst) {
        Less => {
            let x = x as u64;
            let mul = umax(dst) / umax(src);
            let extra = if !dst.is_multiple_of(src) {
                x >> (src - dst % src)
            } else {
                0
            };
            (x * mul + extra) as u32
        }
        Greater => {
            let half = (1u64 << (src - 1)) - 1;
            ((x as u64 * umax(dst) + half) / umax(src)) as u32
        }
        Equal => x,
    }
}

/// `_mesa_snorm_to_unorm`.
fn snorm_to_unorm(x: i32, src: u32, dst: u32) -> u32 {
    if x < 0 {
        0
    } else {
        unorm_to_unorm(x as u32, src - 1, dst)
    }
}

/// `_mesa_float_to_unorm`.
fn float_to_unorm(x: f32, dst: u32) -> u32 {
    if x < 0.0 {
        0
    } else if x > 1.0 {
        umax(dst) as u32
    } else {
        // _mesa_i64roundevenf; NaN falls through to 0.
        let v = (x * umax(dst) as f32).round_ties_even();
        if v.is_nan() {
            0
        } else {
            v as u64 as u32
        }
    }
}

/// `_mesa_unorm_to_float` / `_mesa_snorm_to_float`.
fn to_float(r: Raw) -> f32 {
    match r {
        Raw::U(x, n) => x as f32 * (1.0f32 / umax(n) as f32),
        Raw::S(x, n) => {
            let m = (1i64 << (n - 1)) - 1;
            if (x as i64) <= -m {
                -1.0
            } else {
                x as f32 * (1.0f32 / m as f32)
            }
        }
        Raw::F(f) => f,
    }
}

/// A client value to `bits`-bit unorm (`_mesa_swizzle_and_convert`'s normalized rules).
fn to_unorm(r: Raw, bits: u32) -> u32 {
    match r {
        Raw::U(x, n) => unorm_to_unorm(x, n, bits),
        Raw::S(x, n) => snorm_to_unorm(x, n, bits),
        Raw::F(f) => float_to_unorm(f, bits),
    }
}

/// The RGBA slot each client component fills (None for components that are not colour).
fn rgba_slots(format: GLenum) -> Option<Vec<Option<usize>>> {
    let comps = components(format)?;
    Some(
        comps
            .iter()
            .map(|c| match *c {
                Component::Rgba(i) => Some(i),
                Component::Luminance => Some(4),
                _ => None,
            })
            .collect(),
    )
}

/// A client image of `w × h × d` texels (3D images slice by slice: IMAGE_HEIGHT and
/// SKIP_IMAGES).
pub struct Client<'a> {
    pub data: &'a [u8],
    pub width: GLsizei,
    pub height: GLsizei,
    pub depth: GLsizei,
    pub format: GLenum,
    pub ty: GLenum,
    pub store: PixelStore,
}

impl<'a> Client<'a> {
    /// Bytes between images (`_mesa_image_image_stride`).
    fn image_stride(&self) -> usize {
        let Some(l) = Layout::new(self.width, self.height, self.format, self.ty, &self.store)
        else {
            return 0;
        };
        let rows = if self.store.image_height > 0 {
            self.store.image_height as usize
        } else {
            self.height.max(0) as usize
        };
        l.stride * rows
    }

    /// Bytes of client memory the image reaches (0 for an empty image or an invalid pair).
    pub fn bytes(&self) -> usize {
        if self.width <= 0 || self.height <= 0 || self.depth <= 0 {
            return 0;
        }
        let Some(l) = Layout::new(self.width, self.height, self.format, self.ty, &self.store)
        else {
            return 0;
        };
        let skip = self.store.skip_images.max(0) as usize;
        (skip + self.depth as usize - 1) * self.image_stride() + l.span()
    }

    /// Calls `f(texel index, raw components)` for every texel, x fastest.
    fn for_each(&self, mut f: impl FnMut(usize, [Raw; 4])) {
        let stride = self.image_stride();
        let skip = self.store.skip_images.max(0) as usize;
        let mut k = 0;
        for z in 0..self.depth.max(0) as usize {
            let start = (skip + z) * stride;
            let data = self.data.get(start..).unwrap_or(&[]);
            let Some(img) = ClientImage::new(
                data,
                self.width,
                self.height,
                self.format,
                self.ty,
                &self.store,
            ) else {
                return;
            };
            for r in 0..self.height.max(0) as usize {
                for c in 0..self.width.max(0) as usize {
                    f(k, img.raw(r, c));
                    k += 1;
                }
            }
        }
    }

    /// Calls `f(texel index, colour index)` for every texel (GL_COLOR_INDEX images).
    fn for_each_index(&self, mut f: impl FnMut(usize, u32)) {
        let stride = self.image_stride();
        let skip = self.store.skip_images.max(0) as usize;
        let mut k = 0;
        for z in 0..self.depth.max(0) as usize {
            let data = self.data.get((skip + z) * stride..).unwrap_or(&[]);
            let Some(img) = ClientImage::new(
                data,
                self.width,
                self.height,
                self.format,
                self.ty,
                &self.store,
            ) else {
                return;
            };
            for r in 0..self.height.max(0) as usize {
                for c in 0..self.width.max(0) as usize {
                    f(k, img.index(r, c));
                    k += 1;
                }
            }
        }
    }

    fn count(&self) -> usize {
        (self.width.max(0) * self.height.max(0) * self.depth.max(0)) as usize
    }

    /// The texels in RGBA of `one`-valued missing alpha, each component through `conv`.
    fn rgba<T: Copy>(&self, zero: T, one: T, conv: impl Fn(Raw) -> T) -> Vec<[T; 4]> {
        let slots = rgba_slots(self.format).unwrap_or_default();
        let mut out = vec![[zero, zero, zero, one]; self.count()];
        self.for_each(|k, raw| {
            let t = &mut out[k];
            for (i, s) in slots.iter().enumerate() {
                match *s {
                    Some(4) => {
                        let v = conv(raw[i]);
                        t[0] = v;
                        t[1] = v;
                        t[2] = v;
                    }
                    Some(c) => t[c] = conv(raw[i]),
                    None => {}
                }
            }
        });
        out
    }
}

/// Whether the client (format, type) is the storage layout of `f` (st_choose_matching_format
/// / `_mesa_format_matches_format_and_type` for llvmpipe's formats), so Mesa copies it.
fn matches_storage(f: Format, format: GLenum, ty: GLenum) -> bool {
    use Format::*;
    matches!(
        (f, format, ty),
        (Rgba8, GL_RGBA | GL_BGRA, GL_UNSIGNED_BYTE)
            | (Rgba16, GL_RGBA, GL_UNSIGNED_SHORT)
            | (Rgba4, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4)
            | (Rgb5a1, GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1)
            | (Rgb10a2, GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV)
            | (Rgb565, GL_RGB, GL_UNSIGNED_SHORT_5_6_5)
            | (R3G3B2, GL_RGB, GL_UNSIGNED_BYTE_3_3_2)
            | (L8, GL_LUMINANCE, GL_UNSIGNED_BYTE)
            | (L16, GL_LUMINANCE, GL_UNSIGNED_SHORT)
            | (A8, GL_ALPHA, GL_UNSIGNED_BYTE)
            | (A16, GL_ALPHA, GL_UNSIGNED_SHORT)
            | (L8A8, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE)
            | (L16A16, GL_LUMINANCE_ALPHA, GL_UNSIGNED_SHORT)
            | (Z16, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT)
            | (Z32, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT)
    )
}

/// Storage formats Mesa keeps as arrays of 8- or 16-bit channels (the others are packed).
fn is_array_format(f: Format) -> bool {
    use Format::*;
    matches!(
        f,
        A8 | A16 | L8 | L16 | L8A8 | L16A16 | I8 | I16 | Rgbx8 | Rgb16 | Rgba8 | Rgba16
    )
}

/// The pixel transfer state an upload applies.
pub struct Transfer<'a> {
    pub transfer: &'a PixelTransfer,
    pub maps: &'a PixelMaps,
}

/// The texel values of `client` for a `dst` image (texstore's dispatch).
pub fn texels(client: &Client<'_>, dst: Format, t: &Transfer<'_>) -> Texels {
    if dst.is_depth() {
        return depth_texels(client, dst, t.transfer);
    }
    let packed_type = matches!(type_of(client.ty), Some(Type::Packed(_)));
    if client.format == GL_COLOR_INDEX {
        // _mesa_unpack_color_index_to_rgba_ubyte: shift/offset, the I_TO_* maps, clamped to
        // 8 bits; then stored as GL_RGBA / GL_UNSIGNED_BYTE.
        let mut out = vec![[0u8; 4]; client.count()];
        let tr = t.transfer;
        client.for_each_index(|k, i| {
            let mut i = i;
            let sh = tr.index_shift;
            if sh > 0 {
                i = i.wrapping_shl(sh as u32);
            } else if sh < 0 {
                i = i.wrapping_shr((-sh) as u32);
            }
            i = i.wrapping_add(tr.index_offset as u32);
            let c = t.maps.index_to_rgba(i);
            out[k] = c.map(crate::convert::float_to_ubyte);
        });
        return if is_array_format(dst) || dst.bits().iter().all(|&b| b <= 8) {
            Texels::Rgba8(out)
        } else {
            Texels::RgbaF32(
                out.iter()
                    .map(|p| p.map(|v| to_float(Raw::U(v as u32, 8))))
                    .collect(),
            )
        };
    }
    if t.transfer.color_ops() {
        let mut v = client.rgba(0.0, 1.0, to_float);
        for p in v.iter_mut() {
            *p = cpu_color(t.transfer, t.maps, *p);
        }
        return Texels::RgbaF32(v);
    }
    if matches_storage(dst, client.format, client.ty) && !client.store.swap_bytes {
        let bits = dst.bits();
        let mut out = vec![[0u32; 4]; client.count()];
        let n = components(client.format).map_or(1, |c| c.len());
        // The client components are the storage channels in order (BGRA reordered to RGBA).
        let bgra = client.format == GL_BGRA;
        client.for_each(|k, raw| {
            for (i, r) in raw.iter().enumerate().take(n) {
                let slot = if bgra && i < 3 { 2 - i } else { i };
                if bits[slot] == 0 {
                    continue;
                }
                out[k][slot] = match *r {
                    Raw::U(x, _) => x,
                    Raw::S(x, _) => x as u32,
                    Raw::F(f) => f.to_bits(),
                };
            }
        });
        return Texels::Raw(out);
    }
    let max_bits = dst.bits().iter().copied().max().unwrap_or(8);
    let rgba_float = client.format == GL_RGBA && client.ty == GL_FLOAT;
    let rgba_ubyte = client.format == GL_RGBA && client.ty == GL_UNSIGNED_BYTE;
    if is_array_format(dst) {
        if max_bits == 16 && !packed_type {
            return Texels::Rgba16(client.rgba(0, 0xffff, |r| to_unorm(r, 16) as u16));
        }
        if max_bits == 16 {
            return Texels::RgbaF32(client.rgba(0.0, 1.0, to_float));
        }
        return Texels::Rgba8(client.rgba(0, 255, |r| to_unorm(r, 8) as u8));
    }
    // Packed storage.
    if rgba_float {
        return Texels::RgbaF32(client.rgba(0.0, 1.0, to_float));
    }
    if rgba_ubyte || max_bits <= 8 {
        return Texels::Rgba8(client.rgba(0, 255, |r| to_unorm(r, 8) as u8));
    }
    Texels::RgbaF32(client.rgba(0.0, 1.0, to_float))
}

/// Depth images (texstore z16 / x8_z24 / z32 and `_mesa_unpack_depth_span`).
fn depth_texels(client: &Client<'_>, dst: Format, tr: &PixelTransfer) -> Texels {
    let n = client.count();
    let ops = tr.depth_ops();
    if !ops && matches_storage(dst, client.format, client.ty) && !client.store.swap_bytes {
        let mut out = vec![[0u32; 4]; n];
        client.for_each(|k, raw| {
            if let Raw::U(x, _) = raw[0] {
                out[k][0] = x;
            }
        });
        return Texels::Raw(out);
    }
    if !ops && client.ty == GL_UNSIGNED_INT && dst == Format::Z16 {
        let mut out = vec![[0u32; 4]; n];
        client.for_each(|k, raw| {
            if let Raw::U(x, _) = raw[0] {
                out[k][0] = x >> 16;
            }
        });
        return Texels::Raw(out);
    }
    if !ops && client.ty == GL_UNSIGNED_SHORT && dst == Format::Z32 {
        let mut out = vec![[0u32; 4]; n];
        client.for_each(|k, raw| {
            if let Raw::U(x, _) = raw[0] {
                out[k][0] = x | (x << 16);
            }
        });
        return Texels::Raw(out);
    }
    let mut out = vec![0.0f32; n];
    client.for_each(|k, raw| {
        let v = match (client.ty, raw[0]) {
            (GL_BYTE, Raw::S(x, _)) => {
                if x == 0 {
                    0.0
                } else {
                    (2.0 * x as f32 + 1.0) * (1.0 / 255.0)
                }
            }
            (GL_SHORT, Raw::S(x, _)) => {
                if x == 0 {
                    0.0
                } else {
                    (2.0 * x as f32 + 1.0) * (1.0 / 65535.0)
                }
            }
            (GL_INT, Raw::S(x, _)) => {
                ((2.0f32 * x as f32 + 1.0f32) as f64 * (1.0 / 4294967294.0)) as f32
            }
            (GL_UNSIGNED_BYTE, Raw::U(x, _)) => x as f32 / 255.0,
            (GL_UNSIGNED_SHORT, Raw::U(x, _)) => x as f32 * (1.0 / 65535.0),
            (GL_UNSIGNED_INT, Raw::U(x, _)) => (x as f64 * (1.0f32 as f64 / 4294967295.0)) as f32,
            (_, Raw::F(f)) => f,
            (_, Raw::U(x, _)) => x as f32,
            (_, Raw::S(x, _)) => x as f32,
        };
        out[k] = if ops {
            v * tr.depth_scale + tr.depth_bias
        } else {
            v
        };
    });
    Texels::DepthF32(out)
}
