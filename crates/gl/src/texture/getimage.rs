//! glGetTexImage and glGetCompressedTexImage (GL 2.1 §6.1.4; Mesa main/texgetimage.c): the
//! stored texels converted into the client's format and type under the pack state, as
//! `get_tex_rgba_uncompressed` / `get_tex_depth` do it through `_mesa_format_convert`.
//!
//! Luminance, intensity and luminance-alpha images read back as (L, 0, 0, 1) / (L, 0, 0, A);
//! GL_LUMINANCE[_ALPHA] destinations of unsigned types go through float with clamping (Mesa's
//! IMAGE_CLAMP_BIT); array-to-array conversions are direct, the others through 8-bit or float
//! RGBA as `_mesa_format_convert` chooses.

use raster::texture::{BaseFormat, Format, Image, Swizzle};

use super::object::{lock, ImageData, TexFormat};
use super::upload::unorm_to_unorm;
use super::{image_target, max_levels, Target};
use crate::context::Context;
use crate::enums::*;
use crate::pixel::format::{
    check_format_and_type, components, is_integer_format, type_of, Component, Layout, Scalar, Type,
};
use crate::pixel::pack::{float_to_half, float_to_snorm, float_to_unorm};
use crate::types::*;

/// One RGBA channel of a stored texel as `_mesa_format_convert` sees it.
#[derive(Clone, Copy, Debug)]
enum Ch {
    /// An n-bit unorm value.
    Unorm(u32, u32),
    /// The constant 0 or 1.
    Const(bool),
    /// A float (after a float intermediate).
    F(f32),
}

impl Ch {
    fn to_float(self) -> f32 {
        match self {
            Ch::Unorm(x, n) => x as f32 * (1.0f32 / ((1u64 << n) - 1) as f32),
            Ch::Const(one) => one as u32 as f32,
            Ch::F(f) => f,
        }
    }

    fn to_u8(self) -> Ch {
        match self {
            Ch::Unorm(x, n) => Ch::Unorm(unorm_to_unorm(x, n, 8), 8),
            Ch::F(f) => Ch::Unorm(float_to_unorm(f, 8), 8),
            c => c,
        }
    }
}

/// The RGBA channels of texel (x, y, z) of `img`, rebased for luminance and intensity
/// (`teximage_needs_rebase`).
fn texel_channels(img: &Image, x: u32, y: u32, z: u32) -> [Ch; 4] {
    let f = img.format();
    let raw = img.raw(x, y, z);
    let bits = f.bits();
    let ch = |i: u8| Ch::Unorm(raw[i as usize], bits[i as usize] as u32);
    match f.base() {
        BaseFormat::Luminance | BaseFormat::Intensity => {
            [ch(0), Ch::Const(false), Ch::Const(false), Ch::Const(true)]
        }
        BaseFormat::LuminanceAlpha => [ch(0), Ch::Const(false), Ch::Const(false), ch(1)],
        _ => f.swizzle().map(|s| match s {
            Swizzle::Channel(i) => ch(i),
            Swizzle::Zero => Ch::Const(false),
            Swizzle::One => Ch::Const(true),
        }),
    }
}

/// Storage Mesa keeps as arrays of whole bytes (the others are packed).
fn array_storage(f: Format) -> bool {
    use Format::*;
    matches!(
        f,
        A8 | A16 | L8 | L16 | L8A8 | L16A16 | I8 | I16 | Rgbx8 | Rgb16 | Rgba8 | Rgba16
    )
}

/// The client (format, type) that is `f`'s own layout (get_tex_memcpy).
fn own_layout(f: Format, format: GLenum, ty: GLenum) -> bool {
    use Format::*;
    matches!(
        (f, format, ty),
        (Rgba8, GL_RGBA, GL_UNSIGNED_BYTE)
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
    )
}

/// `type_needs_clamping`: the client type holds no negative values.
fn unsigned_type(ty: GLenum) -> bool {
    !matches!(ty, GL_BYTE | GL_SHORT | GL_INT | GL_FLOAT | GL_HALF_FLOAT)
}

/// Writes channel `v` as a value of scalar `s` at `at`.
fn put_scalar(out: &mut [u8], at: usize, s: Scalar, v: Ch, swap: bool) {
    let b: Vec<u8> = match (s, v) {
        (Scalar::U8, Ch::Unorm(x, n)) => vec![unorm_to_unorm(x, n, 8) as u8],
        (Scalar::I8, Ch::Unorm(x, n)) => vec![unorm_to_unorm(x, n, 7) as u8],
        (Scalar::U16, Ch::Unorm(x, n)) => (unorm_to_unorm(x, n, 16) as u16).to_ne_bytes().to_vec(),
        (Scalar::I16, Ch::Unorm(x, n)) => (unorm_to_unorm(x, n, 15) as u16).to_ne_bytes().to_vec(),
        (Scalar::U32, Ch::Unorm(x, n)) => unorm_to_unorm(x, n, 32).to_ne_bytes().to_vec(),
        (Scalar::I32, Ch::Unorm(x, n)) => unorm_to_unorm(x, n, 31).to_ne_bytes().to_vec(),
        (Scalar::F32, c) => c.to_float().to_ne_bytes().to_vec(),
        (Scalar::F16, c) => float_to_half(c.to_float()).to_ne_bytes().to_vec(),
        (s, Ch::Const(one)) => {
            let max = match s {
                Scalar::U8 => 0xff,
                Scalar::I8 => 0x7f,
                Scalar::U16 => 0xffff,
                Scalar::I16 => 0x7fff,
                Scalar::U32 => u32::MAX,
                _ => i32::MAX as u32,
            };
            let v = if one { max } else { 0 };
            match s.bytes() {
                1 => vec![v as u8],
                2 => (v as u16).to_ne_bytes().to_vec(),
                _ => v.to_ne_bytes().to_vec(),
            }
        }
        (Scalar::U8, Ch::F(f)) => vec![float_to_unorm(f, 8) as u8],
        (Scalar::I8, Ch::F(f)) => vec![float_to_snorm(f, 8) as u8],
        (Scalar::U16, Ch::F(f)) => (float_to_unorm(f, 16) as u16).to_ne_bytes().to_vec(),
        (Scalar::I16, Ch::F(f)) => (float_to_snorm(f, 16) as i16).to_ne_bytes().to_vec(),
        (Scalar::U32, Ch::F(f)) => float_to_unorm(f, 32).to_ne_bytes().to_vec(),
        (Scalar::I32, Ch::F(f)) => float_to_snorm(f, 32).to_ne_bytes().to_vec(),
    };
    if let Some(dst) = out.get_mut(at..at + b.len()) {
        dst.copy_from_slice(&b);
        if swap {
            dst.reverse();
        }
    }
}

impl Context {
    /// glGetTexImage: level `level` of the image target (1D, 2D, 3D or a cube face) into
    /// `pixels`, which starts at the call's pointer and holds the image under the pack
    /// state.
    pub fn get_tex_image(
        &mut self,
        target: GLenum,
        level: GLint,
        format: GLenum,
        ty: GLenum,
        pixels: &mut [u8],
    ) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        let it = match target {
            GL_TEXTURE_1D => image_target(target, 1),
            GL_TEXTURE_3D => image_target(target, 3),
            GL_TEXTURE_2D | GL_TEXTURE_CUBE_MAP_POSITIVE_X..=GL_TEXTURE_CUBE_MAP_NEGATIVE_Z => {
                image_target(target, 2)
            }
            _ => None,
        };
        let Some(it) = it else {
            return self.set_error(GL_INVALID_ENUM);
        };
        if level < 0 || level as usize >= max_levels(it.target) {
            return self.set_error(GL_INVALID_VALUE);
        }
        let e = check_format_and_type(format, ty);
        if e != GL_NO_ERROR {
            return self.set_error(e);
        }
        let obj = self.bound_texture(self.texture.active_unit, it.target);
        let Some(img) = lock(&obj).image(level as usize, it.face).cloned() else {
            return;
        };
        if img.width == 0 || img.height == 0 || img.depth == 0 {
            return;
        }
        // teximage_error_check.
        let base = img.base_format;
        let is_depth = base == GL_DEPTH_COMPONENT;
        let color_format = !matches!(
            format,
            GL_DEPTH_COMPONENT | GL_STENCIL_INDEX | GL_DEPTH_STENCIL | GL_COLOR_INDEX
        );
        if color_format && is_depth {
            return self.set_error(GL_INVALID_OPERATION);
        }
        if format == GL_DEPTH_COMPONENT && !is_depth {
            return self.set_error(GL_INVALID_OPERATION);
        }
        if format == GL_DEPTH_STENCIL || format == GL_STENCIL_INDEX {
            return self.set_error(GL_INVALID_OPERATION);
        }
        if is_integer_format(format) {
            return self.set_error(GL_INVALID_OPERATION);
        }
        if format == GL_COLOR_INDEX {
            // Mesa's format conversion has no colour-index destination.
            return self.set_error(GL_INVALID_OPERATION);
        }
        let texels = match &img.data {
            Some(ImageData::Plain(i)) => i.clone(),
            Some(ImageData::Compressed { blocks, decoded }) => match img.format {
                // LATC2 reads back with texcompress_rgtc_tmp.h's interpolation, not the
                // sampler's (tex_compressed_decode).
                TexFormat::Compressed(c @ super::compressed::CompressedFormat::Latc2) => {
                    let [w, h, d] = img.size();
                    let rgba = c.decode_reference(blocks, w, h, d);
                    std::sync::Arc::new(Image::new(
                        c.decoded_format(),
                        [w, h, d],
                        raster::texture::Source::Rgba8(&rgba),
                    ))
                }
                _ => decoded.clone(),
            },
            None => return,
        };
        let compressed = matches!(img.format, TexFormat::Compressed(_));
        let st = self.pixel.pack;
        let [w, h, d] = img.size();
        let Some(layout) = Layout::new(w as GLsizei, h as GLsizei, format, ty, &st) else {
            return;
        };
        let rows = if st.image_height > 0 {
            st.image_height as usize
        } else {
            h as usize
        };
        let image_stride = layout.stride * rows;
        let skip_images = if it.target == Target::D3 {
            st.skip_images.max(0) as usize
        } else {
            0
        };
        let swap = layout.swap > 1;
        if is_depth {
            let f = texels.to_depth_f32();
            let u = texels.to_depth_u32();
            let tr = self.pixel.transfer;
            for z in 0..d as usize {
                for y in 0..h as usize {
                    for x in 0..w as usize {
                        let k = (z * h as usize + y) * w as usize + x;
                        let off = (skip_images + z) * image_stride + layout.offset(y, x);
                        put_depth(pixels, off, ty, f[k], u[k], &tr, swap);
                    }
                }
            }
            return;
        }
        let f = texels.format();
        let memcpy = it.target != Target::D3 && own_layout(f, format, ty) && !compressed;
        let clamp = unsigned_type(ty) && matches!(format, GL_LUMINANCE | GL_LUMINANCE_ALPHA);
        let rebase = matches!(
            f.base(),
            BaseFormat::Luminance | BaseFormat::Intensity | BaseFormat::LuminanceAlpha
        );
        let tyk = type_of(ty);
        let packed_dst = matches!(tyk, Some(Type::Packed(_)));
        // The compressed path decompresses to float RGBA first (get_tex_rgba_compressed).
        let src_array = array_storage(f) && !compressed;
        let dst_bits = match tyk {
            Some(Type::Packed(p)) => p.bits.iter().copied().max().unwrap_or(8),
            Some(Type::Scalar(s)) => 8 * s.bytes() as u32,
            _ => 8,
        };
        let dst_signed = matches!(
            tyk,
            Some(Type::Scalar(
                Scalar::I8 | Scalar::I16 | Scalar::I32 | Scalar::F32 | Scalar::F16
            ))
        );
        let comps = components(format).unwrap_or(&[]);
        for z in 0..d {
            for y in 0..h {
                for x in 0..w {
                    let mut c = texel_channels(&texels, x, y, z);
                    if compressed || clamp {
                        c = c.map(|v| Ch::F(v.to_float()));
                        if clamp {
                            c = c.map(|v| Ch::F(v.to_float().clamp(0.0, 1.0)));
                        }
                    } else if !memcpy && (!src_array || packed_dst) {
                        // Not array to array: the fast paths for GL_RGBA / GL_UNSIGNED_BYTE
                        // (unpack or pack through 8 bits), else an 8-bit or float
                        // intermediate.
                        let rgba8_dst = format == GL_RGBA && ty == GL_UNSIGNED_BYTE;
                        let rgba8_src = f == Format::Rgba8;
                        if !rebase && (rgba8_dst || rgba8_src) {
                        } else if dst_signed || dst_bits > 8 {
                            c = c.map(|v| Ch::F(v.to_float()));
                        } else {
                            c = c.map(Ch::to_u8);
                        }
                    }
                    let off = (skip_images + z as usize) * image_stride
                        + layout.offset(y as usize, x as usize);
                    let value_of = |comp: &Component| match *comp {
                        Component::Rgba(i) => c[i],
                        Component::Luminance => c[0],
                        _ => Ch::Const(false),
                    };
                    match tyk {
                        Some(Type::Scalar(s)) => {
                            for (k, comp) in comps.iter().enumerate() {
                                put_scalar(pixels, off + k * s.bytes(), s, value_of(comp), swap);
                            }
                        }
                        Some(Type::Packed(p)) => {
                            let mut fields = [0u32; 4];
                            for (k, comp) in comps.iter().enumerate().take(p.bits.len()) {
                                let b = p.bits[k];
                                fields[k] = match value_of(comp) {
                                    Ch::Unorm(x, n) => unorm_to_unorm(x, n, b),
                                    Ch::Const(one) => {
                                        if one {
                                            ((1u64 << b) - 1) as u32
                                        } else {
                                            0
                                        }
                                    }
                                    Ch::F(v) => float_to_unorm(v, b),
                                };
                            }
                            let v = p.pack(&fields[..p.bits.len()]);
                            let bytes = v.to_ne_bytes();
                            let n = p.bytes;
                            if let Some(dst) = pixels.get_mut(off..off + n) {
                                dst.copy_from_slice(&bytes[..n]);
                                if swap {
                                    dst.reverse();
                                }
                            }
                        }
                        _ => {}
                    }
                }
            }
        }
    }

    /// glGetCompressedTexImage: the stored blocks of a compressed image into `pixels`.
    pub fn get_compressed_tex_image(&mut self, target: GLenum, level: GLint, pixels: &mut [u8]) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        let it = match target {
            GL_TEXTURE_1D => image_target(target, 1),
            GL_TEXTURE_3D => image_target(target, 3),
            GL_TEXTURE_2D | GL_TEXTURE_CUBE_MAP_POSITIVE_X..=GL_TEXTURE_CUBE_MAP_NEGATIVE_Z => {
                image_target(target, 2)
            }
            _ => None,
        };
        let Some(it) = it else {
            return self.set_error(GL_INVALID_ENUM);
        };
        if level < 0 || level as usize >= max_levels(it.target) {
            return self.set_error(GL_INVALID_VALUE);
        }
        let obj = self.bound_texture(self.texture.active_unit, it.target);
        let img = lock(&obj).image(level as usize, it.face).cloned();
        let Some(img) = img else {
            return self.set_error(GL_INVALID_OPERATION);
        };
        let Some(ImageData::Compressed { blocks, .. }) = &img.data else {
            return self.set_error(GL_INVALID_OPERATION);
        };
        let n = blocks.len().min(pixels.len());
        pixels[..n].copy_from_slice(&blocks[..n]);
    }

    /// The bytes glGetCompressedTexImage writes for `level` of `target` (0 when none).
    pub fn compressed_image_size(&self, target: GLenum, level: GLint) -> usize {
        let dims = if target == GL_TEXTURE_3D {
            3
        } else if target == GL_TEXTURE_1D {
            1
        } else {
            2
        };
        let Some(it) = image_target(target, dims) else {
            return 0;
        };
        if level < 0 || level as usize >= max_levels(it.target) || it.proxy {
            return 0;
        }
        let obj = self.bound_texture(self.texture.active_unit, it.target);
        let o = lock(&obj);
        match o.image(level as usize, it.face).map(|i| &i.data) {
            Some(Some(ImageData::Compressed { blocks, .. })) => blocks.len(),
            _ => 0,
        }
    }

    /// The bytes glGetTexImage writes for `level` of `target` under the pack state (0 for an
    /// empty or missing image, an invalid pair or an invalid target).
    pub fn tex_image_bytes(
        &self,
        target: GLenum,
        level: GLint,
        format: GLenum,
        ty: GLenum,
    ) -> usize {
        let dims = if target == GL_TEXTURE_3D {
            3
        } else if target == GL_TEXTURE_1D {
            1
        } else {
            2
        };
        let Some(it) = image_target(target, dims) else {
            return 0;
        };
        if level < 0 || level as usize >= max_levels(it.target) || it.proxy {
            return 0;
        }
        let obj = self.bound_texture(self.texture.active_unit, it.target);
        let Some(img) = lock(&obj).image(level as usize, it.face).cloned() else {
            return 0;
        };
        let c = super::upload::Client {
            data: &[],
            width: img.width as GLsizei,
            height: img.height as GLsizei,
            depth: img.depth as GLsizei,
            format,
            ty,
            store: PixelStoreFor3d::store(&self.pixel.pack, it.target),
        };
        c.bytes()
    }
}

/// The pack state as the image-size computation needs it (SKIP_IMAGES and IMAGE_HEIGHT
/// count only for 3D images).
struct PixelStoreFor3d;

impl PixelStoreFor3d {
    fn store(st: &crate::pixel::PixelStore, t: Target) -> crate::pixel::PixelStore {
        let mut s = *st;
        if t != Target::D3 {
            s.skip_images = 0;
            s.image_height = 0;
        }
        s
    }
}

/// `_mesa_pack_depth_span` of one value (the stored depth as float `f`; `u` its 32-bit
/// widening for GL_UNSIGNED_INT without depth scale or bias).
fn put_depth(
    out: &mut [u8],
    off: usize,
    ty: GLenum,
    f: f32,
    u: u32,
    t: &crate::pixel::PixelTransfer,
    swap: bool,
) {
    use crate::convert::{c_to_i32, c_to_u32};
    let sb = t.depth_ops();
    let f = if sb {
        (f * t.depth_scale + t.depth_bias).clamp(0.0, 1.0)
    } else {
        f
    };
    let b: Vec<u8> = match ty {
        GL_UNSIGNED_BYTE => vec![c_to_i32(f as f64 * 255.0f32 as f64) as u8],
        GL_BYTE => vec![((c_to_i32((255.0f32 * f) as f64) - 1) / 2) as i8 as u8],
        GL_UNSIGNED_SHORT => {
            let v = (f.clamp(0.0, 1.0) * 65535.0).round_ties_even() as u16;
            v.to_ne_bytes().to_vec()
        }
        GL_SHORT => (((c_to_i32((65535.0f32 * f) as f64) - 1) / 2) as i16)
            .to_ne_bytes()
            .to_vec(),
        GL_UNSIGNED_INT if !sb => u.to_ne_bytes().to_vec(),
        GL_UNSIGNED_INT => c_to_u32(f as f64 * 4294967295.0).to_ne_bytes().to_vec(),
        GL_INT => c_to_i32(2147483647.0 * f as f64).to_ne_bytes().to_vec(),
        GL_FLOAT => f.to_ne_bytes().to_vec(),
        GL_HALF_FLOAT => float_to_half(f).to_ne_bytes().to_vec(),
        _ => return,
    };
    if let Some(dst) = out.get_mut(off..off + b.len()) {
        dst.copy_from_slice(&b);
        if swap {
            dst.reverse();
        }
    }
}
