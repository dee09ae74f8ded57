//! Compressed texture formats (ARB_texture_compression, GL 1.3 §3.8.3): the formats and
//! their block decoders as Mesa 22.3.6 has them (main/texcompress_s3tc_tmp.h,
//! util/texcompress_rgtc_tmp.h), the generic GL_COMPRESSED_* formats' choice
//! (st_choose_format on llvmpipe, probe t_compressed), and the sizes glGetTexLevelParameter
//! reports.
//!
//! Implemented: S3TC DXT1 (RGB, RGBA), DXT3, DXT5, and unsigned LATC1/LATC2 (what
//! GL_COMPRESSED_LUMINANCE[_ALPHA] become). Not implemented (GL_INVALID_ENUM, listed in
//! docs/api-coverage.md): FXT1, ETC2/EAC, RGTC, signed LATC.

use raster::texture::Sizes;

use crate::enums::*;
use crate::types::*;

/// A compressed storage format.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CompressedFormat {
    Dxt1Rgb,
    Dxt1Rgba,
    Dxt3,
    Dxt5,
    Latc1,
    Latc2,
}

impl CompressedFormat {
    /// The format of a specific compressed internal format enum.
    pub fn from_enum(e: GLenum) -> Option<CompressedFormat> {
        use CompressedFormat::*;
        Some(match e {
            GL_COMPRESSED_RGB_S3TC_DXT1_EXT => Dxt1Rgb,
            GL_COMPRESSED_RGBA_S3TC_DXT1_EXT => Dxt1Rgba,
            GL_COMPRESSED_RGBA_S3TC_DXT3_EXT => Dxt3,
            GL_COMPRESSED_RGBA_S3TC_DXT5_EXT => Dxt5,
            GL_COMPRESSED_LUMINANCE_LATC1_EXT => Latc1,
            GL_COMPRESSED_LUMINANCE_ALPHA_LATC2_EXT => Latc2,
            _ => return None,
        })
    }

    /// The enum glGetTexLevelParameter(GL_TEXTURE_INTERNAL_FORMAT) returns.
    pub fn gl_enum(self) -> GLenum {
        use CompressedFormat::*;
        match self {
            Dxt1Rgb => GL_COMPRESSED_RGB_S3TC_DXT1_EXT,
            Dxt1Rgba => GL_COMPRESSED_RGBA_S3TC_DXT1_EXT,
            Dxt3 => GL_COMPRESSED_RGBA_S3TC_DXT3_EXT,
            Dxt5 => GL_COMPRESSED_RGBA_S3TC_DXT5_EXT,
            Latc1 => GL_COMPRESSED_LUMINANCE_LATC1_EXT,
            Latc2 => GL_COMPRESSED_LUMINANCE_ALPHA_LATC2_EXT,
        }
    }

    /// Bytes of one 4×4 block.
    pub fn block_bytes(self) -> usize {
        match self {
            CompressedFormat::Dxt1Rgb | CompressedFormat::Dxt1Rgba | CompressedFormat::Latc1 => 8,
            _ => 16,
        }
    }

    /// `_mesa_format_image_size`: whole blocks per image times the depth.
    pub fn image_size(self, w: u32, h: u32, d: u32) -> usize {
        w.div_ceil(4) as usize * h.div_ceil(4) as usize * d as usize * self.block_bytes()
    }

    /// The base internal format.
    pub fn base_format(self) -> GLenum {
        use CompressedFormat::*;
        match self {
            Dxt1Rgb => GL_RGB,
            Dxt1Rgba | Dxt3 | Dxt5 => GL_RGBA,
            Latc1 => GL_LUMINANCE,
            Latc2 => GL_LUMINANCE_ALPHA,
        }
    }

    /// Component sizes glGetTexLevelParameter reports (Mesa's format table; t_compressed.out).
    pub fn sizes(self) -> Sizes {
        use CompressedFormat::*;
        let mut s = Sizes::default();
        match self {
            Dxt1Rgb => (s.red, s.green, s.blue) = (4, 4, 4),
            Dxt1Rgba | Dxt3 | Dxt5 => (s.red, s.green, s.blue, s.alpha) = (4, 4, 4, 4),
            Latc1 => s.luminance = 8,
            Latc2 => (s.luminance, s.alpha) = (8, 8),
        }
        s
    }

    /// The storage format of the decoded texels sampling reads.
    pub fn decoded_format(self) -> raster::texture::Format {
        use raster::texture::Format;
        match self {
            CompressedFormat::Dxt1Rgb => Format::Rgbx8,
            CompressedFormat::Latc1 => Format::L8,
            CompressedFormat::Latc2 => Format::L8A8,
            _ => Format::Rgba8,
        }
    }

    /// Decodes a `w × h` image (`depth` slices of blocks one after the other) into RGBA8
    /// texels, x fastest. Missing bytes read as 0.
    pub fn decode(self, blocks: &[u8], w: u32, h: u32, depth: u32) -> Vec<[u8; 4]> {
        let (bw, bh) = (w.div_ceil(4) as usize, h.div_ceil(4) as usize);
        let slice = bw * bh * self.block_bytes();
        let mut out = Vec::with_capacity((w * h * depth) as usize);
        for z in 0..depth as usize {
            for y in 0..h as usize {
                for x in 0..w as usize {
                    let off = z * slice + ((y / 4) * bw + x / 4) * self.block_bytes();
                    let mut b = [0u8; 16];
                    for (k, v) in b.iter_mut().enumerate().take(self.block_bytes()) {
                        *v = blocks.get(off + k).copied().unwrap_or(0);
                    }
                    out.push(self.texel(&b, x & 3, y & 3));
                }
            }
        }
        out
    }

    /// [`CompressedFormat::decode`] with Mesa's reference interpolation for the channel
    /// blocks (texcompress_rgtc_tmp.h), as glGetTexImage of LATC2 returns it.
    pub fn decode_reference(self, blocks: &[u8], w: u32, h: u32, depth: u32) -> Vec<[u8; 4]> {
        let (bw, bh) = (w.div_ceil(4) as usize, h.div_ceil(4) as usize);
        let slice = bw * bh * self.block_bytes();
        let mut out = Vec::with_capacity((w * h * depth) as usize);
        for z in 0..depth as usize {
            for y in 0..h as usize {
                for x in 0..w as usize {
                    let off = z * slice + ((y / 4) * bw + x / 4) * self.block_bytes();
                    let mut b = [0u8; 16];
                    for (k, v) in b.iter_mut().enumerate().take(self.block_bytes()) {
                        *v = blocks.get(off + k).copied().unwrap_or(0);
                    }
                    let (i, j) = (x & 3, y & 3);
                    out.push(match self {
                        CompressedFormat::Latc1 => {
                            let l = alpha_block_reference(&b[..8], i, j);
                            [l, l, l, 255]
                        }
                        CompressedFormat::Latc2 => {
                            let l = alpha_block_reference(&b[..8], i, j);
                            [l, l, l, alpha_block_reference(&b[8..16], i, j)]
                        }
                        _ => self.texel(&b, i, j),
                    });
                }
            }
        }
        out
    }

    /// Texel (i, j) of one block.
    fn texel(self, b: &[u8; 16], i: usize, j: usize) -> [u8; 4] {
        use CompressedFormat::*;
        match self {
            Dxt1Rgb => dxt135(&b[..8], i, j, 0),
            Dxt1Rgba => dxt135(&b[..8], i, j, 1),
            Dxt3 => {
                let mut t = dxt135(&b[8..16], i, j, 2);
                let nibble = (b[(j * 4 + i) / 2] >> (4 * (i & 1))) & 0xf;
                t[3] = nibble | (nibble << 4);
                t
            }
            Dxt5 => {
                let mut t = dxt135(&b[8..16], i, j, 2);
                t[3] = alpha_block(&b[..8], i, j);
                t
            }
            Latc1 => {
                let l = alpha_block(&b[..8], i, j);
                [l, l, l, 255]
            }
            Latc2 => {
                let l = alpha_block(&b[..8], i, j);
                let a = alpha_block(&b[8..16], i, j);
                [l, l, l, a]
            }
        }
    }
}

/// A DXT1/3/5 colour block's texel as llvmpipe's sampler decodes it (gallivm
/// lp_bld_format_s3tc.c s3tc_dxt1_full_to_rgba_aos, n = 4): colours expanded from 5:6:5 by
/// bit replication; 4-colour blocks interpolate each 8-bit channel as
/// `c0 + floor(85·(c1 − c0) / 256)` and `c0 + floor(170·(c1 − c0) / 256)` (lp_build_lerp23),
/// 3-colour DXT1 blocks average with rounding up (pavgb) and code 3 is black (transparent
/// for DXT1 RGBA). texcompress_s3tc_tmp.h's `(2·c0 + c1) / 3` differs by up to 1 LSB.
fn dxt135(b: &[u8], i: usize, j: usize, dxt_type: u32) -> [u8; 4] {
    let c0 = u16::from_le_bytes([b[0], b[1]]) as u32;
    let c1 = u16::from_le_bytes([b[2], b[3]]) as u32;
    let bits = u32::from_le_bytes([b[4], b[5], b[6], b[7]]);
    let code = (bits >> (2 * (j * 4 + i))) & 3;
    let exp = |c: u32| {
        [
            ((c >> 8) & 0xf8) | ((c >> 13) & 0x7),
            ((c >> 3) & 0xfc) | ((c >> 9) & 0x3),
            ((c << 3) & 0xf8) | ((c >> 2) & 0x7),
        ]
    };
    let (e0, e1) = (exp(c0), exp(c1));
    let four = dxt_type > 1 || c0 > c1;
    let lerp = |w: i32| -> [u32; 3] {
        std::array::from_fn(|k| {
            let d = e1[k] as i32 - e0[k] as i32;
            (e0[k] as i32 + (w * d).div_euclid(256)) as u32
        })
    };
    let mut a = 255u8;
    let rgb: [u32; 3] = match code {
        0 => e0,
        1 => e1,
        2 if four => lerp(85),
        2 => std::array::from_fn(|k| (e0[k] + e1[k] + 1) >> 1),
        _ if four => lerp(170),
        _ => {
            if dxt_type == 1 {
                a = 0;
            }
            [0, 0, 0]
        }
    };
    [rgb[0] as u8, rgb[1] as u8, rgb[2] as u8, a]
}

/// A DXT5 alpha / RGTC channel block's texel (unsigned) as llvmpipe decodes it
/// (lp_bld_format_s3tc.c s3tc_dxt5_alpha_channel, lp_build_lerpdxta): codes 2… interpolate
/// `a0 + ((u16)((a1 − a0)·w) >> 8)` in 8 bits with `w = (W·(code − 1)) >> 6`,
/// W = 255·64/7 when a0 > a1, else 255·64/5 (codes 6 and 7 then 0 and 255).
fn alpha_block(b: &[u8], i: usize, j: usize) -> u8 {
    let (a0, a1) = (b[0] as u32, b[1] as u32);
    let bit_pos = (j * 4 + i) * 3;
    let low = b[2 + bit_pos / 8] as u32;
    let high = if 3 + bit_pos / 8 < 8 {
        b[3 + bit_pos / 8] as u32
    } else {
        0
    };
    let code = ((low >> (bit_pos & 7)) | (high << (8 - (bit_pos & 7)))) & 7;
    let lerp = |big: u32| -> u32 {
        let w = (big * (code - 1)) >> 6;
        let d = (a1 as i32 - a0 as i32) as u32;
        (a0 + ((d.wrapping_mul(w) & 0xffff) >> 8)) & 0xff
    };
    (match code {
        0 => a0,
        1 => a1,
        _ if a0 > a1 => lerp(255 * 64 / 7),
        _ if code < 6 => lerp(255 * 64 / 5),
        6 => 0,
        _ => 255,
    }) as u8
}

/// [`alpha_block`] with texcompress_rgtc_tmp.h's integer interpolation.
fn alpha_block_reference(b: &[u8], i: usize, j: usize) -> u8 {
    let (a0, a1) = (b[0] as u32, b[1] as u32);
    let bit_pos = (j * 4 + i) * 3;
    let low = b[2 + bit_pos / 8] as u32;
    let high = if 3 + bit_pos / 8 < 8 {
        b[3 + bit_pos / 8] as u32
    } else {
        0
    };
    let code = ((low >> (bit_pos & 7)) | (high << (8 - (bit_pos & 7)))) & 7;
    (match code {
        0 => a0,
        1 => a1,
        _ if a0 > a1 => (a0 * (8 - code) + a1 * (code - 1)) / 7,
        _ if code < 6 => (a0 * (6 - code) + a1 * (code - 1)) / 5,
        6 => 0,
        _ => 255,
    }) as u8
}

/// The storage llvmpipe chooses for a generic compressed internal format, or None when
/// `internal` is not one: ALPHA and INTENSITY stay uncompressed (A8, I8), LUMINANCE and
/// LUMINANCE_ALPHA become LATC1/LATC2, RGB DXT1 and RGBA DXT5 (t_compressed.out).
pub enum GenericChoice {
    Plain(GLenum),
    Compressed(CompressedFormat),
}

pub fn generic_choice(internal: GLenum) -> Option<GenericChoice> {
    Some(match internal {
        GL_COMPRESSED_ALPHA => GenericChoice::Plain(GL_ALPHA),
        GL_COMPRESSED_INTENSITY => GenericChoice::Plain(GL_INTENSITY),
        GL_COMPRESSED_LUMINANCE => GenericChoice::Compressed(CompressedFormat::Latc1),
        GL_COMPRESSED_LUMINANCE_ALPHA => GenericChoice::Compressed(CompressedFormat::Latc2),
        GL_COMPRESSED_RGB => GenericChoice::Compressed(CompressedFormat::Dxt1Rgb),
        GL_COMPRESSED_RGBA => GenericChoice::Compressed(CompressedFormat::Dxt5),
        _ => return None,
    })
}

/// `_mesa_gl_compressed_format_base_format`: the base format of a compressed internal
/// format enum (generic or specific), None for other enums.
pub fn generic_base_format(internal: GLenum) -> Option<GLenum> {
    Some(match internal {
        GL_COMPRESSED_ALPHA => GL_ALPHA,
        GL_COMPRESSED_LUMINANCE | GL_COMPRESSED_LUMINANCE_LATC1_EXT => GL_LUMINANCE,
        GL_COMPRESSED_LUMINANCE_ALPHA | GL_COMPRESSED_LUMINANCE_ALPHA_LATC2_EXT => {
            GL_LUMINANCE_ALPHA
        }
        GL_COMPRESSED_INTENSITY => GL_INTENSITY,
        GL_COMPRESSED_RGB | GL_COMPRESSED_RGB_S3TC_DXT1_EXT | GL_COMPRESSED_RGB_FXT1_3DFX => GL_RGB,
        GL_COMPRESSED_RGBA
        | GL_COMPRESSED_RGBA_S3TC_DXT1_EXT
        | GL_COMPRESSED_RGBA_S3TC_DXT3_EXT
        | GL_COMPRESSED_RGBA_S3TC_DXT5_EXT
        | GL_COMPRESSED_RGBA_FXT1_3DFX => GL_RGBA,
        _ => return None,
    })
}

/// Compresses RGBA8 texels (x fastest, `size` texels) into `c`'s blocks, as Mesa's texstore
/// does for uncompressed uploads: only the first slice (Mesa's compressors write slice 0),
/// into zeroed blocks.
pub fn encode(c: CompressedFormat, rgba: &[[u8; 4]], size: [u32; 3]) -> Vec<u8> {
    let mut out = vec![0; c.image_size(size[0], size[1], size[2])];
    let bw = size[0].div_ceil(4) as usize;
    encode_region(
        c,
        rgba,
        size[0] as usize,
        size[1] as usize,
        &mut out,
        bw,
        0,
        0,
    );
    out
}

/// Compresses the `w × h` texels `rgba` into the blocks from block (bx0, by0) of `blocks`
/// (`bw` blocks a row). Bytes an encoder does not write keep their value (the one-value
/// alpha shortcut leaves its second byte alone, as Mesa's does).
#[allow(clippy::too_many_arguments)]
pub fn encode_region(
    c: CompressedFormat,
    rgba: &[[u8; 4]],
    w: usize,
    h: usize,
    blocks: &mut [u8],
    bw: usize,
    bx0: usize,
    by0: usize,
) {
    let bb = c.block_bytes();
    // Mesa keeps one block buffer across a whole image: pixels of a partial block outside
    // the image keep the previous block's values.
    let mut px = [[[0u8; 4]; 4]; 4];
    let mut j = 0;
    while j < h {
        let ny = (h - j).min(4);
        let mut i = 0;
        while i < w {
            let nx = (w - i).min(4);
            for (y, row) in px.iter_mut().enumerate().take(ny) {
                for (x, p) in row.iter_mut().enumerate().take(nx) {
                    *p = rgba[(j + y) * w + i + x];
                }
            }
            let at = ((by0 + j / 4) * bw + bx0 + i / 4) * bb;
            if let Some(b) = blocks.get_mut(at..at + bb) {
                encode_block(c, &px, nx, ny, b);
            }
            i += 4;
        }
        j += 4;
    }
}

fn encode_block(c: CompressedFormat, px: &[[[u8; 4]; 4]; 4], nx: usize, ny: usize, b: &mut [u8]) {
    use CompressedFormat::*;
    match c {
        Dxt1Rgb | Dxt1Rgba => dxt_color_block(&mut b[..8], px, nx, ny, c),
        Dxt3 => {
            for r in 0..4 {
                b[2 * r] = (px[r][0][3] >> 4) | (px[r][1][3] & 0xf0);
                b[2 * r + 1] = (px[r][2][3] >> 4) | (px[r][3][3] & 0xf0);
            }
            dxt_color_block(&mut b[8..16], px, nx, ny, c);
        }
        Dxt5 => {
            let a: [[u8; 4]; 4] = std::array::from_fn(|y| std::array::from_fn(|x| px[y][x][3]));
            alpha_block_encode(&mut b[..8], &a, nx, ny, false);
            dxt_color_block(&mut b[8..16], px, nx, ny, c);
        }
        Latc1 => {
            let l: [[u8; 4]; 4] = std::array::from_fn(|y| std::array::from_fn(|x| px[y][x][0]));
            alpha_block_encode(&mut b[..8], &l, nx, ny, true);
        }
        Latc2 => {
            let l: [[u8; 4]; 4] = std::array::from_fn(|y| std::array::from_fn(|x| px[y][x][0]));
            let a: [[u8; 4]; 4] = std::array::from_fn(|y| std::array::from_fn(|x| px[y][x][3]));
            alpha_block_encode(&mut b[..8], &l, nx, ny, true);
            alpha_block_encode(&mut b[8..16], &a, nx, ny, true);
        }
    }
}

const REDWEIGHT: i32 = 4;
const GREENWEIGHT: i32 = 16;
const BLUEWEIGHT: i32 = 1;
const ALPHACUT: u8 = 127;

fn rgb565_key(c: &[u8; 3]) -> i32 {
    ((c[0] as i32 & 0xf8) << 8) | ((c[1] as i32 & 0xfc) << 3) | (c[2] as i32 >> 3)
}

/// The weighted squared distance of `p` to `cv`, and the signed channel differences.
fn dist(p: &[u8; 4], cv: &[u8; 4]) -> (u32, [i32; 3]) {
    let d = [
        p[0] as i32 - cv[0] as i32,
        p[1] as i32 - cv[1] as i32,
        p[2] as i32 - cv[2] as i32,
    ];
    let e = (d[0] * d[0] * REDWEIGHT) as u32
        + (d[1] * d[1] * GREENWEIGHT) as u32
        + (d[2] * d[2] * BLUEWEIGHT) as u32;
    (e, d)
}

/// encodedxtcolorblockfaster → fancybasecolorsearch → storedxtencodedblock
/// (texcompress_s3tc_tmp.h).
fn dxt_color_block(
    b: &mut [u8],
    px: &[[[u8; 4]; 4]; 4],
    nx: usize,
    ny: usize,
    c: CompressedFormat,
) {
    let rgba_dxt1 = c == CompressedFormat::Dxt1Rgba;
    let lum = |p: &[u8; 4]| {
        p[0] as u32 * p[0] as u32 * REDWEIGHT as u32
            + p[1] as u32 * p[1] as u32 * GREENWEIGHT as u32
            + p[2] as u32 * p[2] as u32 * BLUEWEIGHT as u32
    };
    let (mut low, mut high) = (lum(&px[0][0]), lum(&px[0][0]));
    let (mut best0, mut best1) = (px[0][0], px[0][0]);
    let mut have_alpha = false;
    for row in px.iter().take(ny) {
        for p in row.iter().take(nx) {
            if !rgba_dxt1 || p[3] > ALPHACUT {
                let t = lum(p);
                if t > high {
                    high = t;
                    best1 = *p;
                } else if t < low {
                    low = t;
                    best0 = *p;
                }
            } else {
                have_alpha = true;
            }
        }
    }
    let mut best = [
        [best0[0], best0[1], best0[2]],
        [best1[0], best1[1], best1[2]],
    ];
    fancy_base_color_search(px, &mut best, nx, ny);
    store_dxt_encoded_block(b, px, best, nx, ny, c, have_alpha);
}

fn fancy_base_color_search(px: &[[[u8; 4]; 4]; 4], best: &mut [[u8; 3]; 2], nx: usize, ny: usize) {
    let mut test = if rgb565_key(&best[0]) < rgb565_key(&best[1]) {
        *best
    } else {
        [best[1], best[0]]
    };
    let mut cv = [[0u8; 4]; 4];
    for i in 0..3 {
        cv[0][i] = test[0][i];
        cv[1][i] = test[1][i];
        cv[2][i] = ((test[0][i] as u32 * 2 + test[1][i] as u32) / 3) as u8;
        cv[3][i] = ((test[0][i] as u32 + test[1][i] as u32 * 2) / 3) as u8;
    }
    let mut errlin = [[0i32; 3]; 2];
    let mut nr = [0u8; 2];
    let mut enc = 0usize;
    let mut errbest_c = [0i32; 3];
    for row in px.iter().take(ny) {
        for p in row.iter().take(nx) {
            let mut errbest = u32::MAX;
            for (k, c) in cv.iter().enumerate() {
                let (e, d) = dist(p, c);
                if e < errbest {
                    enc = k;
                    errbest = e;
                    errbest_c = d;
                }
            }
            let add = |errlin: &mut [[i32; 3]; 2], j: usize, m: i32| {
                for z in 0..3 {
                    errlin[j][z] += m * errbest_c[z];
                }
            };
            match enc {
                0 => {
                    add(&mut errlin, 0, 3);
                    nr[0] = nr[0].wrapping_add(3);
                }
                2 => {
                    add(&mut errlin, 0, 2);
                    nr[0] = nr[0].wrapping_add(2);
                    add(&mut errlin, 1, 1);
                    nr[1] = nr[1].wrapping_add(1);
                }
                3 => {
                    add(&mut errlin, 0, 1);
                    nr[0] = nr[0].wrapping_add(1);
                    add(&mut errlin, 1, 2);
                    nr[1] = nr[1].wrapping_add(2);
                }
                _ => {
                    add(&mut errlin, 1, 3);
                    nr[1] = nr[1].wrapping_add(3);
                }
            }
        }
    }
    for n in nr.iter_mut() {
        if *n == 0 {
            *n = 1;
        }
    }
    for j in 0..2 {
        for i in 0..3 {
            let v = test[j][i] as i32 + errlin[j][i] / nr[j] as i32;
            test[j][i] = v.clamp(0, 255) as u8;
        }
    }
    let ad = |a: u8, b: u8| (a as i32 - b as i32).abs();
    if ad(test[0][0], test[1][0]) < 8
        && ad(test[0][1], test[1][1]) < 4
        && ad(test[0][2], test[1][2]) < 8
    {
        let dr = ad(test[0][0], test[1][0]) as u8;
        let dg = (2 * ad(test[0][1], test[1][1])) as u8;
        let db = ad(test[0][2], test[1][2]) as u8;
        let dmax = dr.max(dg).max(db);
        if dmax > 0 {
            let factor: u8 = if dmax > 4 {
                2
            } else if dmax > 2 {
                3
            } else {
                4
            };
            let (i1, i0) = if test[1][1] >= test[0][1] {
                (1, 0)
            } else {
                (0, 1)
            };
            let bump = |v: u8, d: u8| {
                let n = v as i32 + factor as i32 * d as i32;
                if n <= 255 {
                    n as u8
                } else {
                    255
                }
            };
            test[i1][1] = bump(test[i1][1], dg);
            // Mesa compares the red of one colour with the green of the other here.
            if test[i1][0] as i32 - test[i0][1] as i32 > 0 {
                test[i1][0] = bump(test[i1][0], dr);
            } else {
                test[i0][0] = bump(test[i0][0], dr);
            }
            if test[i1][2] as i32 - test[i0][2] as i32 > 0 {
                test[i1][2] = bump(test[i1][2], db);
            } else {
                test[i0][2] = bump(test[i0][2], db);
            }
        }
    }
    // Mesa's second comparison shifts the whole right-hand key by 3.
    let k1 =
        (((test[1][0] as i32 & 0xf8) << 8) | ((test[1][1] as i32 & 0xfc) << 3) | test[1][2] as i32)
            >> 3;
    if rgb565_key(&test[0]) < k1 {
        *best = test;
    } else {
        *best = [test[1], test[0]];
    }
}

fn store_dxt_encoded_block(
    b: &mut [u8],
    px: &[[[u8; 4]; 4]; 4],
    mut best: [[u8; 3]; 2],
    nx: usize,
    ny: usize,
    c: CompressedFormat,
    have_alpha: bool,
) {
    for bc in best.iter_mut() {
        bc[0] &= 0xf8;
        bc[1] &= 0xfc;
        bc[2] &= 0xf8;
    }
    let key = |c: &[u8; 3]| ((c[0] as u16) << 8) | ((c[1] as u16) << 3) | (c[2] as u16 >> 3);
    let (mut c0, mut c1) = (key(&best[0]), key(&best[1]));
    if c0 < c1 {
        std::mem::swap(&mut c0, &mut c1);
        best.swap(0, 1);
    }
    let mut cv = [[0u8; 4]; 4];
    for i in 0..3 {
        cv[0][i] = best[0][i];
        cv[1][i] = best[1][i];
        cv[2][i] = ((best[0][i] as u32 * 2 + best[1][i] as u32) / 3) as u8;
        cv[3][i] = ((best[0][i] as u32 + best[1][i] as u32 * 2) / 3) as u8;
    }
    let mut err = 0u32;
    let mut bits = 0u32;
    for (j, row) in px.iter().enumerate().take(ny) {
        for (i, p) in row.iter().enumerate().take(nx) {
            let mut best_e = u32::MAX;
            let mut enc = 0u32;
            for (k, c) in cv.iter().enumerate() {
                let (e, _) = dist(p, c);
                if e < best_e {
                    best_e = e;
                    enc = k as u32;
                }
            }
            err = err.wrapping_add(best_e);
            bits |= enc << (2 * (j * 4 + i));
        }
    }
    let dxt1 = matches!(c, CompressedFormat::Dxt1Rgb | CompressedFormat::Dxt1Rgba);
    let mut err2 = u32::MAX;
    let mut bits2 = 0u32;
    if dxt1 {
        for i in 0..3 {
            cv[2][i] = ((best[0][i] as u32 + best[1][i] as u32) / 2) as u8;
            cv[3][i] = 0;
        }
        err2 = 0;
        for (j, row) in px.iter().enumerate().take(ny) {
            for (i, p) in row.iter().enumerate().take(nx) {
                let mut best_e = u32::MAX;
                let mut enc = 0u32;
                if c == CompressedFormat::Dxt1Rgba && p[3] <= ALPHACUT {
                    enc = 3;
                    best_e = 0;
                } else {
                    for (k, cvk) in cv.iter().enumerate().take(3) {
                        let (e, _) = dist(p, cvk);
                        if e < best_e {
                            best_e = e;
                            enc = if k > 1 { k as u32 } else { k as u32 ^ 1 };
                        }
                    }
                }
                err2 = err2.wrapping_add(best_e);
                bits2 |= enc << (2 * (j * 4 + i));
            }
        }
    }
    let (a, bb, bits) = if err > err2 || have_alpha {
        (c1, c0, bits2)
    } else {
        (c0, c1, bits)
    };
    b[0..2].copy_from_slice(&a.to_le_bytes());
    b[2..4].copy_from_slice(&bb.to_le_bytes());
    b[4..8].copy_from_slice(&bits.to_le_bytes());
}

/// encodedxt5alpha / encode_rgtc_ubyte: one 8-byte block of one channel. `rgtc` adds the
/// RGTC encoder's extra one-value shortcut.
fn alpha_block_encode(b: &mut [u8], v: &[[u8; 4]; 4], nx: usize, ny: usize, rgtc: bool) {
    let mut base = [255u8, 0u8];
    let (mut absmin, mut absmax) = (false, false);
    for row in v.iter().take(ny) {
        for &a in row.iter().take(nx) {
            if a == 0 {
                absmin = true;
            } else if a == 255 {
                absmax = true;
            } else {
                if a > base[1] {
                    base[1] = a;
                }
                if a < base[0] {
                    base[0] = a;
                }
            }
        }
    }
    let one_value = (base[0] > base[1] && !(absmin && absmax))
        || (rgtc && base[0] == base[1] && !absmin && !absmax);
    if one_value {
        b[0] = v[0][0];
        // b[1] is left as it was.
        for x in b[2..8].iter_mut() {
            *x = 0;
        }
        return;
    }
    let mut err1 = 0u32;
    let mut err2 = u32::MAX;
    let mut err3 = u32::MAX;
    let use_ = [
        if absmin { 0 } else { base[0] },
        if absmax { 255 } else { base[1] },
    ];
    let (u0, u1) = (use_[0] as i32, use_[1] as i32);
    let mut cut = [0u8; 7];
    for (k, c) in cut.iter_mut().enumerate() {
        let k = k as i32;
        *c = ((u0 * (2 * k + 1) + u1 * (14 - (2 * k + 1))) / 14) as u8;
    }
    let mut enc1 = [0u8; 16];
    for (j, row) in v.iter().enumerate().take(ny) {
        for (i, &a) in row.iter().enumerate().take(nx) {
            let (e, target) = if a > cut[0] {
                (0, u1)
            } else if a > cut[1] {
                (2, (u1 * 6 + u0) / 7)
            } else if a > cut[2] {
                (3, (u1 * 5 + u0 * 2) / 7)
            } else if a > cut[3] {
                (4, (u1 * 4 + u0 * 3) / 7)
            } else if a > cut[4] {
                (5, (u1 * 3 + u0 * 4) / 7)
            } else if a > cut[5] {
                (6, (u1 * 2 + u0 * 5) / 7)
            } else if a > cut[6] {
                (7, (u1 + u0 * 6) / 7)
            } else {
                (1, u0)
            };
            enc1[4 * j + i] = e;
            let d = (a as i32 - target) as i16 as i32;
            err1 = err1.wrapping_add((d * d) as u32);
        }
    }
    let mut enc2 = [0u8; 16];
    let mut enc3 = [0u8; 16];
    let mut test = [0i16; 2];
    if err1 >= 32 {
        err2 = 0;
        let (b0, b1) = (base[0] as i32, base[1] as i32);
        let mut cut5 = [0u8; 5];
        for (k, c) in cut5.iter_mut().enumerate() {
            let k = k as i32;
            *c = ((b0 * (10 - (2 * k + 1)) + b1 * (2 * k + 1)) / 10) as u8;
        }
        for (j, row) in v.iter().enumerate().take(ny) {
            for (i, &a) in row.iter().enumerate().take(nx) {
                let ai = a as i32;
                let (e, d) = if a == 0 {
                    (6, 0)
                } else if a == 255 {
                    (7, 0)
                } else if a <= cut5[0] {
                    (0, ai - b0)
                } else if a <= cut5[1] {
                    (2, ai - (b0 * 4 + b1) / 5)
                } else if a <= cut5[2] {
                    (3, ai - (b0 * 3 + b1 * 2) / 5)
                } else if a <= cut5[3] {
                    (4, ai - (b0 * 2 + b1 * 3) / 5)
                } else if a <= cut5[4] {
                    (5, ai - (b0 + b1 * 4) / 5)
                } else {
                    (1, ai - b1)
                };
                enc2[4 * j + i] = e;
                let d = d as i16 as i32;
                err2 = err2.wrapping_add((d * d) as u32);
            }
        }
        if err2 > 96 && err1 > 96 {
            let mut lin1: i16 = 0;
            let mut lin2: i16 = 0;
            let mut nlow: u8 = 0;
            let mut nhigh: u8 = 0;
            test = [255, 0];
            let range = (b1 - b0) / 28;
            for row in v.iter().take(ny) {
                for &a in row.iter().take(nx) {
                    let ai = a as i32;
                    if ai > test[1] as i32 && ai < 255 - range {
                        test[1] = a as i16;
                    }
                    if ai < test[0] as i32 && ai > range {
                        test[0] = a as i16;
                    }
                }
            }
            if test[1] <= test[0] {
                test = [1, 254];
            }
            let (t0, t1) = (test[0] as i32, test[1] as i32);
            let mut cut5 = [0u8; 5];
            for (k, c) in cut5.iter_mut().enumerate() {
                let k = k as i32;
                *c = ((t0 * (10 - (2 * k + 1)) + t1 * (2 * k + 1)) / 10) as u8;
            }
            for row in v.iter().take(ny) {
                for &a in row.iter().take(nx) {
                    let ai = a as i32;
                    if ai <= t0 / 2 || ai > (255 + t1) / 2 {
                    } else if a <= cut5[0] {
                        lin1 = lin1.wrapping_add((ai - t0) as i16);
                        nlow = nlow.wrapping_add(1);
                    } else if a <= cut5[4] {
                        let m = if a <= cut5[1] {
                            (t0 * 4 + t1) / 5
                        } else if a <= cut5[2] {
                            (t0 * 3 + t1 * 2) / 5
                        } else if a <= cut5[3] {
                            (t0 * 2 + t1 * 3) / 5
                        } else {
                            (t0 + t1 * 4) / 5
                        };
                        lin1 = lin1.wrapping_add((ai - m) as i16);
                        lin2 = lin2.wrapping_add((ai - m) as i16);
                        nlow = nlow.wrapping_add(1);
                        nhigh = nhigh.wrapping_add(1);
                    } else {
                        lin2 = lin2.wrapping_add((ai - t1) as i16);
                        nhigh = nhigh.wrapping_add(1);
                    }
                }
            }
            if nlow == 0 {
                nlow = 1;
            }
            if nhigh == 0 {
                nhigh = 1;
            }
            test[0] = (test[0] as i32 + lin1 as i32 / nlow as i32) as i16;
            if test[0] < 0 {
                test[0] = 0;
            }
            test[1] = (test[1] as i32 + lin2 as i32 / nhigh as i32) as i16;
            if test[1] > 255 {
                test[1] = 255;
            }
            err3 = 0;
            let (t0, t1) = (test[0] as i32, test[1] as i32);
            for (k, c) in cut5.iter_mut().enumerate() {
                let k = k as i32;
                *c = ((t0 * (10 - (2 * k + 1)) + t1 * (2 * k + 1)) / 10) as u8;
            }
            for (j, row) in v.iter().enumerate().take(ny) {
                for (i, &a) in row.iter().enumerate().take(nx) {
                    let ai = a as i32;
                    let (e, d) = if ai <= t0 / 2 {
                        (6, ai)
                    } else if ai > (255 + t1) / 2 {
                        (7, 255 - ai)
                    } else if a <= cut5[0] {
                        (0, ai - t0)
                    } else if a <= cut5[1] {
                        (2, ai - (t0 * 4 + t1) / 5)
                    } else if a <= cut5[2] {
                        (3, ai - (t0 * 3 + t1 * 2) / 5)
                    } else if a <= cut5[3] {
                        (4, ai - (t0 * 2 + t1 * 3) / 5)
                    } else if a <= cut5[4] {
                        (5, ai - (t0 + t1 * 4) / 5)
                    } else {
                        (1, ai - t1)
                    };
                    enc3[4 * j + i] = e;
                    let d = d as i16 as i32;
                    err3 = err3.wrapping_add((d * d) as u32);
                }
            }
        }
    }
    let (a0, a1, enc) = if err1 <= err2 && err1 <= err3 {
        (use_[1], use_[0], enc1)
    } else if err2 <= err3 {
        (base[0], base[1], enc2)
    } else {
        (test[0] as u8, test[1] as u8, enc3)
    };
    b[0] = a0;
    b[1] = a1;
    b[2] = enc[0] | (enc[1] << 3) | ((enc[2] & 3) << 6);
    b[3] = (enc[2] >> 2) | (enc[3] << 1) | (enc[4] << 4) | ((enc[5] & 1) << 7);
    b[4] = (enc[5] >> 1) | (enc[6] << 2) | (enc[7] << 5);
    b[5] = enc[8] | (enc[9] << 3) | ((enc[10] & 3) << 6);
    b[6] = (enc[10] >> 2) | (enc[11] << 1) | (enc[12] << 4) | ((enc[13] & 1) << 7);
    b[7] = (enc[13] >> 1) | (enc[14] << 2) | (enc[15] << 5);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dxt1_block_decodes_its_four_colours() {
        // c0 = white (0xffff), c1 = black, codes 0,1,2,3 in the first row.
        let b = [0xff, 0xff, 0x00, 0x00, 0b1110_0100, 0, 0, 0];
        let px = CompressedFormat::Dxt1Rgb.decode(&b, 4, 1, 1);
        assert_eq!(px[0], [255, 255, 255, 255]);
        assert_eq!(px[1], [0, 0, 0, 255]);
        assert_eq!(px[2], [170, 170, 170, 255]);
        assert_eq!(px[3], [85, 85, 85, 255]);
    }

    #[test]
    fn dxt1_rgba_three_colour_block_is_transparent_black_on_code_3() {
        let b = [0x00, 0x00, 0xff, 0xff, 0b1100_0000, 0, 0, 0];
        let px = CompressedFormat::Dxt1Rgba.decode(&b, 4, 1, 1);
        assert_eq!(px[3], [0, 0, 0, 0]);
        assert_eq!(px[0], [0, 0, 0, 255]);
    }

    #[test]
    fn image_sizes_count_whole_blocks() {
        assert_eq!(CompressedFormat::Dxt1Rgb.image_size(16, 16, 1), 128);
        assert_eq!(CompressedFormat::Dxt5.image_size(5, 1, 1), 32);
        assert_eq!(CompressedFormat::Latc2.image_size(16, 16, 1), 256);
    }
}
