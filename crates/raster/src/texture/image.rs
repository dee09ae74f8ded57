//! One texture image (one level of one face) in its storage format, with the upload
//! conversions of glTexImage/glTexSubImage/glCopyTexImage (mesa/main/texstore.c,
//! util/format/format_utils.h) and the read-backs of glGetTexImage.
//!
//! Texels are kept in the form the samplers read: formats whose channels are all ≤ 8 bits as
//! RGBA8 already widened by bit replication and swizzled to RGBA (what llvmpipe's AoS path
//! fetches; the raw n-bit value is the top n bits), 10/16-bit formats as raw RGBA u16, depth
//! formats as raw u32.

use super::format::{Format, Swizzle};

/// Texel values handed to [`Image::new`] / [`Image::store`], one entry per texel in x, then y,
/// then z order. RGBA sources are what the pixel unpacking produced: the image takes R for
/// luminance and intensity, R and A for luminance-alpha, A for alpha (mesa/main/texstore.c).
#[derive(Clone, Copy, Debug)]
pub enum Source<'a> {
    /// 8-bit unorm RGBA (GL_UNSIGNED_BYTE uploads, glCopyTexImage from an RGBA8 buffer): to n
    /// bits by `(v·(2^n−1) + 127) / 255` for n < 8, `(v << 2) | (v >> 6)` for 10, `v·257` for 16.
    Rgba8(&'a [[u8; 4]]),
    /// 16-bit unorm RGBA (GL_UNSIGNED_SHORT uploads into a format that is not 16-bit):
    /// `(v·(2^n−1) + 32767) / 65535` (_mesa_unorm_to_unorm) for n ≥ 8; channels of fewer bits
    /// go through 8 bits first, `v → (v·255 + 32767)/65535 →` the [`Source::Rgba8`] rule
    /// (probe_convert.out).
    Rgba16(&'a [[u16; 4]]),
    /// Float RGBA (GL_FLOAT and the general pixel-transfer path): `x < 0 → 0`, `x > 1 → 2^n−1`,
    /// else in f32 `rne(x·255)` for 8-bit channels (_mesa_float_to_unorm) and
    /// `trunc(x·(2^n−1) + 0.5)` for every other width (probe_convert.out); NaN → 0.
    RgbaF32(&'a [[f32; 4]]),
    /// Float depth (already scaled, biased and clamped by the pixel path, or raw GL_FLOAT):
    /// `trunc(clamp(d)·(2^n−1))`, in f32 for n ≤ 24 and f64 for 32 (_mesa_unpack_depth_span).
    DepthF32(&'a [f32]),
    /// GL_UNSIGNED_INT depth: Z32 stores it as is, Z16 takes the top 16 bits, Z24 goes through
    /// float (_mesa_unpack_depth_span; probe_convert.out).
    DepthU32(&'a [u32]),
    /// Channel values already in the storage widths, in storage channel order (R,G,B,A / L,A
    /// / I / A / Z; see [`Format::bits`]): the uploads Mesa memcpy's (RGB + 5_6_5 into
    /// [`Format::Rgb565`], RGBA + UNSIGNED_SHORT into [`Format::Rgba16`], …). Values are masked
    /// to the channel width.
    Raw(&'a [[u32; 4]]),
}

impl Source<'_> {
    fn len(&self) -> usize {
        match self {
            Source::Rgba8(v) => v.len(),
            Source::Rgba16(v) => v.len(),
            Source::RgbaF32(v) => v.len(),
            Source::DepthF32(v) => v.len(),
            Source::DepthU32(v) => v.len(),
            Source::Raw(v) => v.len(),
        }
    }
}

/// The texel store.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Texels {
    /// RGBA8 little-endian words (r | g<<8 | b<<16 | a<<24), widened and swizzled.
    Small(Vec<u32>),
    /// Raw channel values swizzled to RGBA; constant channels hold 0 or 0xFFFF.
    Wide(Vec<[u16; 4]>),
    /// Raw depth values.
    Depth(Vec<u32>),
}

/// One texture image: `width × height × depth` texels of `format`.
#[derive(Clone, Debug, PartialEq)]
pub struct Image {
    format: Format,
    size: [u32; 3],
    pub(crate) texels: Texels,
}

impl Image {
    /// An image of `size` (width, height, depth; each ≥ 1) filled from `src`.
    ///
    /// Panics if `src` does not hold exactly width·height·depth texels, or is a depth source
    /// for a colour format or the other way round.
    pub fn new(format: Format, size: [u32; 3], src: Source<'_>) -> Image {
        let mut img = Image::zeroed(format, size);
        img.store([0, 0, 0], size, src);
        img
    }

    /// An image of `size` with every stored channel 0 (as Mesa allocates a glTexImage with a
    /// null pointer).
    pub fn zeroed(format: Format, size: [u32; 3]) -> Image {
        assert!(
            size.iter().all(|&d| d >= 1),
            "texture image size must be at least 1"
        );
        let n = size[0] as usize * size[1] as usize * size[2] as usize;
        let texels = if format.is_depth() {
            Texels::Depth(vec![0; n])
        } else if format.is_small() {
            Texels::Small(vec![small_word(format, [0; 4]); n])
        } else {
            Texels::Wide(vec![wide_texel(format, [0; 4]); n])
        };
        Image {
            format,
            size,
            texels,
        }
    }

    /// The storage format.
    pub fn format(&self) -> Format {
        self.format
    }

    /// (width, height, depth).
    pub fn size(&self) -> [u32; 3] {
        self.size
    }

    /// Writes the box at `offset` of `size` from `src` (glTexSubImage, glCopyTexSubImage).
    ///
    /// Panics if the box is not inside the image or `src` has the wrong length or kind.
    pub fn store(&mut self, offset: [u32; 3], size: [u32; 3], src: Source<'_>) {
        for i in 0..3 {
            assert!(
                offset[i] as u64 + size[i] as u64 <= self.size[i] as u64,
                "texture sub-image outside the image"
            );
        }
        let n = size[0] as usize * size[1] as usize * size[2] as usize;
        assert_eq!(src.len(), n, "texture source length");
        let depth_src = matches!(src, Source::DepthF32(_) | Source::DepthU32(_));
        let raw_src = matches!(src, Source::Raw(_));
        assert!(
            raw_src || depth_src == self.format.is_depth(),
            "depth source for a colour format or colour source for a depth format"
        );
        let format = self.format;
        let mut k = 0;
        for z in 0..size[2] {
            for y in 0..size[1] {
                for x in 0..size[0] {
                    let raw = convert_texel(format, &src, k);
                    let at = self.index(offset[0] + x, offset[1] + y, offset[2] + z);
                    self.put_raw(at, raw);
                    k += 1;
                }
            }
        }
    }

    #[inline]
    pub(crate) fn index(&self, x: u32, y: u32, z: u32) -> usize {
        (z as usize * self.size[1] as usize + y as usize) * self.size[0] as usize + x as usize
    }

    fn put_raw(&mut self, at: usize, raw: [u32; 4]) {
        let format = self.format;
        match &mut self.texels {
            Texels::Small(v) => v[at] = small_word(format, raw),
            Texels::Wide(v) => v[at] = wide_texel(format, raw),
            Texels::Depth(v) => v[at] = raw[0],
        }
    }

    /// The stored channel values of texel (x, y, z) in storage channel order (as
    /// [`Source::Raw`] takes them).
    pub fn raw(&self, x: u32, y: u32, z: u32) -> [u32; 4] {
        let at = self.index(x, y, z);
        let bits = self.format.bits();
        let sw = self.format.swizzle();
        let mut out = [0u32; 4];
        match &self.texels {
            Texels::Depth(v) => out[0] = v[at],
            Texels::Small(v) => {
                let w = v[at].to_le_bytes();
                for (c, s) in sw.iter().enumerate() {
                    if let Swizzle::Channel(i) = *s {
                        let n = bits[i as usize];
                        out[i as usize] = u32::from(w[c]) >> (8 - n);
                    }
                }
            }
            Texels::Wide(v) => {
                for (c, s) in sw.iter().enumerate() {
                    if let Swizzle::Channel(i) = *s {
                        out[i as usize] = u32::from(v[at][c]);
                    }
                }
            }
        }
        out
    }

    /// glGetTexImage(GL_RGBA, GL_UNSIGNED_BYTE): channels narrower than 8 bits widen by bit
    /// replication (EXTEND_NORMALIZED_INT), wider ones narrow by rounding
    /// (`(v·255 + 2^(n−1) − 1) / (2^n − 1)`); the base format maps to RGBA as GL's read-back
    /// does: L → (L,0,0,1), LA → (L,0,0,A), I → (I,0,0,1), A → (0,0,0,A), RGB → (R,G,B,1)
    /// (probe_formats.out). Depth images read back (D,0,0,1) with D narrowed the same way.
    pub fn to_rgba8(&self) -> Vec<[u8; 4]> {
        let bits = self.format.bits();
        self.texel_indices()
            .map(|(x, y, z)| {
                let raw = self.raw(x, y, z);
                readback_layout(
                    self.format,
                    |i| {
                        let n = bits[i];
                        unorm_to_unorm(raw[i], n.into(), 8) as u8
                    },
                    255u8,
                    0u8,
                )
            })
            .collect()
    }

    /// glGetTexImage(GL_RGBA, GL_FLOAT): each channel `v · (1/(2^n−1))` in f32
    /// (_mesa_unorm_to_float), laid out as [`Image::to_rgba8`].
    pub fn to_rgba_f32(&self) -> Vec<[f32; 4]> {
        let bits = self.format.bits();
        self.texel_indices()
            .map(|(x, y, z)| {
                let raw = self.raw(x, y, z);
                readback_layout(
                    self.format,
                    |i| unorm_to_float_f32(raw[i], bits[i].into()),
                    1.0,
                    0.0,
                )
            })
            .collect()
    }

    /// glGetTexImage(GL_DEPTH_COMPONENT, GL_UNSIGNED_INT) of a depth image: Z32 as stored; Z16
    /// and Z24 through the float of [`Image::to_depth_f32`], `trunc(f·(2^32−1))` in f64
    /// (probe_convert.out; 16-bit 0xd7c2 → 0xd7c2d7ff).
    ///
    /// Panics for a colour image.
    pub fn to_depth_u32(&self) -> Vec<u32> {
        if self.format == Format::Z32 {
            let Texels::Depth(v) = &self.texels else {
                unreachable!()
            };
            return v.clone();
        }
        self.to_depth_f32()
            .iter()
            .map(|&f| {
                let z = f as f64 * u32::MAX as f64;
                if z >= u32::MAX as f64 {
                    u32::MAX
                } else {
                    z as u32
                }
            })
            .collect()
    }

    /// glGetTexImage(GL_DEPTH_COMPONENT, GL_FLOAT) of a depth image (util/format unpack:
    /// Z16 `v·(1/65535)` in f32, Z24 and Z32 `v·(1/(2^n−1))` in f64, rounded to f32).
    ///
    /// Panics for a colour image.
    pub fn to_depth_f32(&self) -> Vec<f32> {
        let format = self.format;
        match &self.texels {
            Texels::Depth(v) => v
                .iter()
                .map(|&d| match format {
                    Format::Z16 => d as f32 * (1.0f32 / 65535.0),
                    Format::Z24x8 => (d as f64 * (1.0 / 16_777_215.0)) as f32,
                    _ => (d as f64 * (1.0 / 4_294_967_295.0)) as f32,
                })
                .collect(),
            _ => panic!("to_depth_f32 of a colour image"),
        }
    }

    fn texel_indices(&self) -> impl Iterator<Item = (u32, u32, u32)> {
        let [w, h, d] = self.size;
        (0..d).flat_map(move |z| (0..h).flat_map(move |y| (0..w).map(move |x| (x, y, z))))
    }
}

/// GL read-back layout of the storage channels `ch(i)` (i = storage channel index).
fn readback_layout<T: Copy>(format: Format, ch: impl Fn(usize) -> T, one: T, zero: T) -> [T; 4] {
    use super::format::BaseFormat::*;
    match format.base() {
        Alpha => [zero, zero, zero, ch(0)],
        Luminance | Intensity | Depth => [ch(0), zero, zero, one],
        LuminanceAlpha => [ch(0), zero, zero, ch(1)],
        Rgb => [ch(0), ch(1), ch(2), one],
        Rgba => [ch(0), ch(1), ch(2), ch(3)],
    }
}

/// 2^n − 1 for n ≤ 32.
#[inline]
pub(crate) fn max_of(n: u32) -> u32 {
    if n >= 32 {
        u32::MAX
    } else {
        (1u32 << n) - 1
    }
}

/// _mesa_unorm_to_unorm: widening by bit replication (EXTEND_NORMALIZED_INT), narrowing by
/// `(x·(2^d−1) + 2^(s−1) − 1) / (2^s−1)`.
pub(crate) fn unorm_to_unorm(x: u32, src_bits: u32, dst_bits: u32) -> u32 {
    use std::cmp::Ordering::*;
    match src_bits.cmp(&dst_bits) {
        Equal => x,
        Less => {
            // EXTEND_NORMALIZED_INT: replicate the source bits downwards.
            let mut r: u64 = 0;
            let mut shift = dst_bits as i32 - src_bits as i32;
            while shift > -(src_bits as i32) {
                r |= if shift >= 0 {
                    (x as u64) << shift
                } else {
                    (x as u64) >> (-shift)
                };
                shift -= src_bits as i32;
            }
            (r & max_of(dst_bits) as u64) as u32
        }
        Greater => {
            let half = (1u64 << (src_bits - 1)) - 1;
            ((x as u64 * max_of(dst_bits) as u64 + half) / max_of(src_bits) as u64) as u32
        }
    }
}

/// _mesa_unorm_to_float: `x · (1/(2^n−1))` in f32.
fn unorm_to_float_f32(x: u32, n: u32) -> f32 {
    x as f32 * (1.0f32 / max_of(n) as f32)
}

/// Float to n-bit unorm as texture uploads store it: round half to even for 8-bit channels
/// (_mesa_float_to_unorm), `+ 0.5` then truncation for the others (probe_convert.out).
fn float_to_unorm(x: f32, n: u32) -> u32 {
    let m = max_of(n);
    if x < 0.0 {
        0
    } else if x > 1.0 {
        m
    } else if x.is_nan() {
        0
    } else if n == 8 {
        (x * m as f32).round_ties_even() as u32
    } else {
        (x * m as f32 + 0.5) as u32
    }
}

/// The stored channel values (storage channel order) of texel `k` of `src` for `format`.
fn convert_texel(format: Format, src: &Source<'_>, k: usize) -> [u32; 4] {
    use super::format::BaseFormat::*;
    let bits = format.bits();
    // Which source RGBA channel feeds each storage channel.
    let pick: [usize; 4] = match format.base() {
        Alpha => [3, 0, 0, 0],
        Luminance | Intensity | Depth => [0, 0, 0, 0],
        LuminanceAlpha => [0, 3, 0, 0],
        Rgb | Rgba => [0, 1, 2, 3],
    };
    let mut out = [0u32; 4];
    for i in 0..4 {
        let n = u32::from(bits[i]);
        if n == 0 {
            continue;
        }
        out[i] = match src {
            Source::Rgba8(v) => unorm8_to(u32::from(v[k][pick[i]]), n),
            Source::Rgba16(v) => {
                let v = u32::from(v[k][pick[i]]);
                if n < 8 {
                    unorm8_to(unorm_to_unorm(v, 16, 8), n)
                } else {
                    unorm_to_unorm(v, 16, n)
                }
            }
            Source::RgbaF32(v) => float_to_unorm(v[k][pick[i]], n),
            Source::DepthF32(v) => depth_f32_to(v[k], n),
            Source::DepthU32(v) => depth_u32_to(v[k], n),
            Source::Raw(v) => v[k][i] & max_of(n),
        };
    }
    out
}

/// 8-bit unorm to n bits (util/format/format_utils.h; probe_formats.out).
pub(crate) fn unorm8_to(v: u32, n: u32) -> u32 {
    if n < 8 {
        (v * max_of(n) + 127) / 255
    } else {
        unorm_to_unorm(v, 8, n)
    }
}

/// Float depth to n bits: `trunc(clamp(d)·(2^n−1))` (probe_misc.out, 64/64 values each).
fn depth_f32_to(d: f32, n: u32) -> u32 {
    let d = if d.is_nan() { 0.0 } else { d.clamp(0.0, 1.0) };
    if n <= 24 {
        (d * max_of(n) as f32) as u32
    } else {
        let z = d as f64 * u32::MAX as f64;
        if z >= u32::MAX as f64 {
            u32::MAX
        } else {
            z as u32
        }
    }
}

/// GL_UNSIGNED_INT depth to n bits (_mesa_unpack_depth_span's special cases and general path).
fn depth_u32_to(v: u32, n: u32) -> u32 {
    match n {
        32 => v,
        16 => v >> 16,
        _ => depth_f32_to((v as f64 * (1.0 / 4_294_967_295.0)) as f32, n),
    }
}

/// The RGBA8 word of a small format's texel: each RGBA channel widened by bit replication
/// (gallivm lp_bld_format_aos.c; 1-bit channels to 0/255) after the format swizzle.
pub(crate) fn small_word(format: Format, raw: [u32; 4]) -> u32 {
    let bits = format.bits();
    let mut b = [0u8; 4];
    for (c, s) in format.swizzle().iter().enumerate() {
        b[c] = match *s {
            Swizzle::Zero => 0,
            Swizzle::One => 255,
            Swizzle::Channel(i) => widen8(raw[i as usize], bits[i as usize].into()) as u8,
        };
    }
    u32::from_le_bytes(b)
}

/// An n-bit value (n ≤ 8) widened to 8 bits by bit replication.
pub(crate) fn widen8(v: u32, n: u32) -> u32 {
    unorm_to_unorm(v, n, 8)
}

/// The RGBA u16 texel of a wide format after the format swizzle.
fn wide_texel(format: Format, raw: [u32; 4]) -> [u16; 4] {
    let mut t = [0u16; 4];
    for (c, s) in format.swizzle().iter().enumerate() {
        t[c] = match *s {
            Swizzle::Zero => 0,
            Swizzle::One => 0xFFFF,
            Swizzle::Channel(i) => raw[i as usize] as u16,
        };
    }
    t
}
