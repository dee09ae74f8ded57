//! Client pixel formats and types (GL 2.1 §3.6.4 tables 3.5–3.8, §4.3.2): which pairs are
//! valid with Mesa's error codes (glformats.c `_mesa_error_check_format_and_type` on a
//! compatibility context with llvmpipe's extensions), how many components a format has,
//! where each lands in RGBA, and the layout of a packed type.

use crate::enums::*;
use crate::types::*;

/// What one component of a client format means.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Component {
    /// R, G, B or A (0–3).
    Rgba(usize),
    /// Luminance: R = G = B.
    Luminance,
    /// A colour index.
    Index,
    /// A stencil index.
    Stencil,
    /// A depth value.
    Depth,
}

/// The components of `format` in client order; None for a format that is not a pixel
/// format (depth-stencil has its own layout and is not listed).
pub fn components(format: GLenum) -> Option<&'static [Component]> {
    use Component::*;
    Some(match format {
        GL_RED => &[Rgba(0)],
        GL_GREEN => &[Rgba(1)],
        GL_BLUE => &[Rgba(2)],
        GL_ALPHA => &[Rgba(3)],
        GL_RG => &[Rgba(0), Rgba(1)],
        GL_RGB => &[Rgba(0), Rgba(1), Rgba(2)],
        GL_BGR => &[Rgba(2), Rgba(1), Rgba(0)],
        GL_RGBA => &[Rgba(0), Rgba(1), Rgba(2), Rgba(3)],
        GL_BGRA => &[Rgba(2), Rgba(1), Rgba(0), Rgba(3)],
        GL_ABGR_EXT => &[Rgba(3), Rgba(2), Rgba(1), Rgba(0)],
        GL_LUMINANCE => &[Luminance],
        GL_LUMINANCE_ALPHA => &[Luminance, Rgba(3)],
        GL_COLOR_INDEX => &[Index],
        GL_STENCIL_INDEX => &[Stencil],
        GL_DEPTH_COMPONENT => &[Depth],
        _ => return None,
    })
}

/// How the values of a non-packed type are stored.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scalar {
    U8,
    I8,
    U16,
    I16,
    U32,
    I32,
    F32,
    F16,
}

impl Scalar {
    pub fn bytes(self) -> usize {
        match self {
            Scalar::U8 | Scalar::I8 => 1,
            Scalar::U16 | Scalar::I16 | Scalar::F16 => 2,
            _ => 4,
        }
    }
}

/// A packed type: `bits` per component in client component order, the first in the most
/// significant bits unless `rev` (then the first is in the least significant bits).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Packed {
    pub bytes: usize,
    pub bits: &'static [u32],
    pub rev: bool,
}

impl Packed {
    /// The component fields of a packed value `v`, in client component order.
    pub fn fields(&self, v: u32) -> [u32; 4] {
        let mut out = [0; 4];
        let total = self.bytes as u32 * 8;
        let mut pos = if self.rev { 0 } else { total };
        for (i, &b) in self.bits.iter().enumerate() {
            let sh = if self.rev {
                let s = pos;
                pos += b;
                s
            } else {
                pos -= b;
                pos
            };
            out[i] = (v >> sh) & ((1u64 << b) - 1) as u32;
        }
        out
    }

    /// The packed value of component fields `f` (client order).
    pub fn pack(&self, f: &[u32]) -> u32 {
        let total = self.bytes as u32 * 8;
        let mut pos = if self.rev { 0 } else { total };
        let mut v = 0u32;
        for (i, &b) in self.bits.iter().enumerate() {
            let sh = if self.rev {
                let s = pos;
                pos += b;
                s
            } else {
                pos -= b;
                pos
            };
            v |= (f[i] & ((1u64 << b) - 1) as u32) << sh;
        }
        v
    }
}

/// The storage of a client type.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Type {
    Scalar(Scalar),
    Packed(Packed),
    /// GL_BITMAP: one bit per value.
    Bitmap,
    /// GL_UNSIGNED_INT_24_8: depth in the high 24 bits, stencil in the low 8.
    Depth24Stencil8,
    /// GL_FLOAT_32_UNSIGNED_INT_24_8_REV: a float depth, then a word with stencil in its low 8.
    Float32Stencil8,
    /// GL_UNSIGNED_INT_10F_11F_11F_REV.
    R11G11B10F,
    /// GL_UNSIGNED_INT_5_9_9_9_REV.
    Rgb9E5,
}

/// The storage of type `ty`; None for an unknown type.
pub fn type_of(ty: GLenum) -> Option<Type> {
    let p = |bytes, bits, rev| Type::Packed(Packed { bytes, bits, rev });
    Some(match ty {
        GL_UNSIGNED_BYTE => Type::Scalar(Scalar::U8),
        GL_BYTE => Type::Scalar(Scalar::I8),
        GL_UNSIGNED_SHORT => Type::Scalar(Scalar::U16),
        GL_SHORT => Type::Scalar(Scalar::I16),
        GL_UNSIGNED_INT => Type::Scalar(Scalar::U32),
        GL_INT => Type::Scalar(Scalar::I32),
        GL_FLOAT => Type::Scalar(Scalar::F32),
        GL_HALF_FLOAT | GL_HALF_FLOAT_OES => Type::Scalar(Scalar::F16),
        GL_BITMAP => Type::Bitmap,
        GL_UNSIGNED_BYTE_3_3_2 => p(1, &[3, 3, 2], false),
        GL_UNSIGNED_BYTE_2_3_3_REV => p(1, &[3, 3, 2], true),
        GL_UNSIGNED_SHORT_5_6_5 => p(2, &[5, 6, 5], false),
        GL_UNSIGNED_SHORT_5_6_5_REV => p(2, &[5, 6, 5], true),
        GL_UNSIGNED_SHORT_4_4_4_4 => p(2, &[4, 4, 4, 4], false),
        GL_UNSIGNED_SHORT_4_4_4_4_REV => p(2, &[4, 4, 4, 4], true),
        GL_UNSIGNED_SHORT_5_5_5_1 => p(2, &[5, 5, 5, 1], false),
        GL_UNSIGNED_SHORT_1_5_5_5_REV => p(2, &[5, 5, 5, 1], true),
        GL_UNSIGNED_INT_8_8_8_8 => p(4, &[8, 8, 8, 8], false),
        GL_UNSIGNED_INT_8_8_8_8_REV => p(4, &[8, 8, 8, 8], true),
        GL_UNSIGNED_INT_10_10_10_2 => p(4, &[10, 10, 10, 2], false),
        GL_UNSIGNED_INT_2_10_10_10_REV => p(4, &[10, 10, 10, 2], true),
        GL_UNSIGNED_INT_24_8 => Type::Depth24Stencil8,
        GL_FLOAT_32_UNSIGNED_INT_24_8_REV => Type::Float32Stencil8,
        GL_UNSIGNED_INT_10F_11F_11F_REV => Type::R11G11B10F,
        GL_UNSIGNED_INT_5_9_9_9_REV => Type::Rgb9E5,
        _ => return None,
    })
}

/// Whether `format` holds integer values (GL 3.0 / EXT_texture_integer; glDrawPixels refuses
/// them with GL_INVALID_OPERATION).
pub fn is_integer_format(format: GLenum) -> bool {
    matches!(
        format,
        GL_RED_INTEGER
            | GL_GREEN_INTEGER
            | GL_BLUE_INTEGER
            | GL_ALPHA_INTEGER
            | GL_RG_INTEGER
            | GL_RGB_INTEGER
            | GL_RGBA_INTEGER
            | GL_BGR_INTEGER
            | GL_BGRA_INTEGER
            | GL_LUMINANCE_INTEGER_EXT
            | GL_LUMINANCE_ALPHA_INTEGER_EXT
    )
}

const INT_TYPES: [GLenum; 6] = [
    GL_BYTE,
    GL_UNSIGNED_BYTE,
    GL_SHORT,
    GL_UNSIGNED_SHORT,
    GL_INT,
    GL_UNSIGNED_INT,
];

/// Mesa's `_mesa_error_check_format_and_type`: GL_NO_ERROR for a valid pair, else the
/// error (the type-based checks come first, so a packed type with the wrong format is
/// GL_INVALID_OPERATION even for a bogus format).
pub fn check_format_and_type(format: GLenum, ty: GLenum) -> GLenum {
    if format == GL_DEPTH_STENCIL
        && ty != GL_UNSIGNED_INT_24_8
        && ty != GL_FLOAT_32_UNSIGNED_INT_24_8_REV
    {
        return GL_INVALID_ENUM;
    }
    let base = [
        GL_BYTE,
        GL_UNSIGNED_BYTE,
        GL_SHORT,
        GL_UNSIGNED_SHORT,
        GL_INT,
        GL_UNSIGNED_INT,
        GL_FLOAT,
        GL_HALF_FLOAT,
    ];
    match ty {
        GL_BITMAP if format != GL_COLOR_INDEX && format != GL_STENCIL_INDEX => {
            return GL_INVALID_ENUM;
        }
        GL_UNSIGNED_BYTE_3_3_2
        | GL_UNSIGNED_BYTE_2_3_3_REV
        | GL_UNSIGNED_SHORT_5_6_5
        | GL_UNSIGNED_SHORT_5_6_5_REV
            if format != GL_RGB && format != GL_RGB_INTEGER =>
        {
            return GL_INVALID_OPERATION;
        }
        GL_UNSIGNED_SHORT_4_4_4_4
        | GL_UNSIGNED_SHORT_4_4_4_4_REV
        | GL_UNSIGNED_INT_8_8_8_8
        | GL_UNSIGNED_INT_8_8_8_8_REV
            if !matches!(
                format,
                GL_RGBA | GL_BGRA | GL_ABGR_EXT | GL_RGBA_INTEGER | GL_BGRA_INTEGER
            ) =>
        {
            return GL_INVALID_OPERATION;
        }
        GL_UNSIGNED_SHORT_5_5_5_1
        | GL_UNSIGNED_SHORT_1_5_5_5_REV
        | GL_UNSIGNED_INT_10_10_10_2
        | GL_UNSIGNED_INT_2_10_10_10_REV
            if !matches!(
                format,
                GL_RGBA | GL_BGRA | GL_RGBA_INTEGER | GL_BGRA_INTEGER
            ) =>
        {
            return GL_INVALID_OPERATION;
        }
        GL_UNSIGNED_INT_24_8 | GL_FLOAT_32_UNSIGNED_INT_24_8_REV => {
            return if format == GL_DEPTH_STENCIL {
                GL_NO_ERROR
            } else {
                GL_INVALID_OPERATION
            };
        }
        GL_UNSIGNED_INT_10F_11F_11F_REV => {
            return if format == GL_RGB {
                GL_NO_ERROR
            } else {
                GL_INVALID_OPERATION
            };
        }
        // OES_texture_half_float's enum: colour formats only (GL_HALF_FLOAT itself goes
        // through the per-format lists below).
        GL_HALF_FLOAT_OES => {
            return match format {
                GL_RGBA | GL_RGB | GL_LUMINANCE_ALPHA | GL_LUMINANCE | GL_ALPHA | GL_RG
                | GL_RED => GL_NO_ERROR,
                _ => GL_INVALID_OPERATION,
            };
        }
        _ => {}
    }
    let ok = |set: &[GLenum]| {
        if set.contains(&ty) {
            GL_NO_ERROR
        } else {
            GL_INVALID_ENUM
        }
    };
    match format {
        GL_COLOR_INDEX | GL_STENCIL_INDEX => {
            if ty == GL_BITMAP {
                GL_NO_ERROR
            } else {
                ok(&base)
            }
        }
        GL_RED | GL_GREEN | GL_BLUE | GL_ALPHA | GL_LUMINANCE | GL_LUMINANCE_ALPHA
        | GL_DEPTH_COMPONENT | GL_RG | GL_BGR => ok(&base),
        GL_RGB => match ty {
            GL_UNSIGNED_BYTE_3_3_2
            | GL_UNSIGNED_BYTE_2_3_3_REV
            | GL_UNSIGNED_SHORT_5_6_5
            | GL_UNSIGNED_SHORT_5_6_5_REV
            | GL_UNSIGNED_INT_5_9_9_9_REV
            | GL_UNSIGNED_INT_10F_11F_11F_REV => GL_NO_ERROR,
            _ => ok(&base),
        },
        GL_RGBA | GL_BGRA => match ty {
            GL_UNSIGNED_SHORT_4_4_4_4
            | GL_UNSIGNED_SHORT_4_4_4_4_REV
            | GL_UNSIGNED_SHORT_5_5_5_1
            | GL_UNSIGNED_SHORT_1_5_5_5_REV
            | GL_UNSIGNED_INT_8_8_8_8
            | GL_UNSIGNED_INT_8_8_8_8_REV
            | GL_UNSIGNED_INT_10_10_10_2
            | GL_UNSIGNED_INT_2_10_10_10_REV => GL_NO_ERROR,
            _ => ok(&base),
        },
        GL_ABGR_EXT => match ty {
            GL_UNSIGNED_SHORT_4_4_4_4
            | GL_UNSIGNED_SHORT_4_4_4_4_REV
            | GL_UNSIGNED_INT_8_8_8_8
            | GL_UNSIGNED_INT_8_8_8_8_REV => GL_NO_ERROR,
            _ => ok(&base),
        },
        GL_DEPTH_STENCIL => GL_NO_ERROR,
        GL_RED_INTEGER
        | GL_GREEN_INTEGER
        | GL_BLUE_INTEGER
        | GL_ALPHA_INTEGER
        | GL_RG_INTEGER
        | GL_LUMINANCE_INTEGER_EXT
        | GL_LUMINANCE_ALPHA_INTEGER_EXT => ok(&INT_TYPES),
        GL_RGB_INTEGER => match ty {
            GL_UNSIGNED_BYTE_3_3_2
            | GL_UNSIGNED_BYTE_2_3_3_REV
            | GL_UNSIGNED_SHORT_5_6_5
            | GL_UNSIGNED_SHORT_5_6_5_REV => GL_NO_ERROR,
            _ => ok(&INT_TYPES),
        },
        GL_BGR_INTEGER => ok(&INT_TYPES),
        GL_RGBA_INTEGER | GL_BGRA_INTEGER => match ty {
            GL_UNSIGNED_SHORT_4_4_4_4
            | GL_UNSIGNED_SHORT_4_4_4_4_REV
            | GL_UNSIGNED_SHORT_5_5_5_1
            | GL_UNSIGNED_SHORT_1_5_5_5_REV
            | GL_UNSIGNED_INT_8_8_8_8
            | GL_UNSIGNED_INT_8_8_8_8_REV
            | GL_UNSIGNED_INT_10_10_10_2
            | GL_UNSIGNED_INT_2_10_10_10_REV => GL_NO_ERROR,
            _ => ok(&INT_TYPES),
        },
        _ => GL_INVALID_ENUM,
    }
}

/// Bytes per pixel of a valid non-bitmap (format, type) pair (Mesa's
/// `_mesa_bytes_per_pixel`); None for GL_BITMAP and pairs without a layout.
pub fn bytes_per_pixel(format: GLenum, ty: GLenum) -> Option<usize> {
    let t = type_of(ty)?;
    let n = if format == GL_DEPTH_STENCIL {
        1
    } else if is_integer_format(format) {
        match format {
            GL_RG_INTEGER | GL_LUMINANCE_ALPHA_INTEGER_EXT => 2,
            GL_RGB_INTEGER | GL_BGR_INTEGER => 3,
            GL_RGBA_INTEGER | GL_BGRA_INTEGER => 4,
            _ => 1,
        }
    } else {
        components(format)?.len()
    };
    Some(match t {
        Type::Scalar(s) => s.bytes() * n,
        Type::Packed(p) => p.bytes,
        Type::Bitmap => return None,
        Type::Depth24Stencil8 | Type::R11G11B10F | Type::Rgb9E5 => 4,
        Type::Float32Stencil8 => 8,
    })
}

/// The client pixel-store state of one direction (GL 2.1 table 3.1 / 4.5).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PixelStore {
    pub swap_bytes: bool,
    pub lsb_first: bool,
    pub row_length: GLint,
    pub image_height: GLint,
    pub skip_rows: GLint,
    pub skip_pixels: GLint,
    pub skip_images: GLint,
    pub alignment: GLint,
}

impl PixelStore {
    /// Mesa's ctx->DefaultPacking, the unpack state display lists draw their images with:
    /// the defaults, alignment 1.
    pub fn list_default() -> PixelStore {
        PixelStore {
            alignment: 1,
            ..PixelStore::default()
        }
    }
}

impl Default for PixelStore {
    fn default() -> Self {
        PixelStore {
            swap_bytes: false,
            lsb_first: false,
            row_length: 0,
            image_height: 0,
            skip_rows: 0,
            skip_pixels: 0,
            skip_images: 0,
            alignment: 4,
        }
    }
}

/// Where a w×h image of (format, type) lies in client memory under a pixel-store state:
/// row `r`, pixel `c` (both counted from the first pixel the call reads) starts at byte
/// `offset(r, c)` (for GL_BITMAP: bit `bit(r, c)`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Layout {
    /// Bytes per pixel (0 for GL_BITMAP).
    pub pixel: usize,
    /// Bytes from one row to the next (Mesa's `_mesa_image_row_stride`).
    pub stride: usize,
    pub skip_rows: usize,
    pub skip_pixels: usize,
    pub width: usize,
    pub height: usize,
    pub bitmap: bool,
    /// SWAP_BYTES applies to elements of this many bytes (1: no swap).
    pub swap: usize,
}

impl Layout {
    /// The layout of a w×h image, or None for an invalid (format, type) pair.
    pub fn new(
        width: GLsizei,
        height: GLsizei,
        format: GLenum,
        ty: GLenum,
        st: &PixelStore,
    ) -> Option<Layout> {
        let (w, h) = (width.max(0) as usize, height.max(0) as usize);
        let rl = if st.row_length > 0 {
            st.row_length as usize
        } else {
            w
        };
        let a = st.alignment.max(1) as usize;
        let bitmap = ty == GL_BITMAP;
        let (pixel, row_bytes) = if bitmap {
            (0, rl.div_ceil(8))
        } else {
            let p = bytes_per_pixel(format, ty)?;
            (p, p * rl)
        };
        let stride = row_bytes.div_ceil(a) * a;
        let swap = match type_of(ty)? {
            _ if !st.swap_bytes => 1,
            Type::Scalar(s) => s.bytes(),
            Type::Packed(p) => p.bytes,
            Type::Bitmap => 1,
            _ => 4,
        };
        Some(Layout {
            pixel,
            stride,
            skip_rows: st.skip_rows.max(0) as usize,
            skip_pixels: st.skip_pixels.max(0) as usize,
            width: w,
            height: h,
            bitmap,
            swap,
        })
    }

    /// Byte offset of pixel `c` of row `r` (non-bitmap).
    #[inline]
    pub fn offset(&self, r: usize, c: usize) -> usize {
        (self.skip_rows + r) * self.stride + (self.skip_pixels + c) * self.pixel
    }

    /// (byte, bit index counted from the first bit of the byte) of bitmap value `c` of row `r`.
    #[inline]
    pub fn bit(&self, r: usize, c: usize) -> (usize, usize) {
        let b = self.skip_pixels + c;
        ((self.skip_rows + r) * self.stride + b / 8, b % 8)
    }

    /// Bytes from the start of client memory to the end of the last byte the image uses
    /// (0 for an empty image).
    pub fn span(&self) -> usize {
        if self.width == 0 || self.height == 0 {
            return 0;
        }
        if self.bitmap {
            let (byte, _) = self.bit(self.height - 1, self.width - 1);
            byte + 1
        } else {
            self.offset(self.height - 1, self.width - 1) + self.pixel
        }
    }
}

/// Bytes of client memory a w×h (format, type) image under `st` reaches, or None for an
/// invalid pair (what the C ABI hands the core for glDrawPixels, glReadPixels, glBitmap).
pub fn image_bytes(
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    ty: GLenum,
    st: &PixelStore,
) -> Option<usize> {
    Layout::new(width, height, format, ty, st).map(|l| l.span())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn packed_fields_round_trip() {
        let Some(Type::Packed(p)) = type_of(GL_UNSIGNED_SHORT_5_6_5) else {
            panic!()
        };
        assert_eq!(p.fields(0xF800), [31, 0, 0, 0]);
        assert_eq!(p.pack(&[31, 0, 0]), 0xF800);
        let Some(Type::Packed(r)) = type_of(GL_UNSIGNED_SHORT_5_6_5_REV) else {
            panic!()
        };
        assert_eq!(r.fields(0x001F), [31, 0, 0, 0]);
        let Some(Type::Packed(q)) = type_of(GL_UNSIGNED_INT_2_10_10_10_REV) else {
            panic!()
        };
        assert_eq!(q.fields(0xC000_03FF), [1023, 0, 0, 3]);
    }

    #[test]
    fn errors_follow_mesa_order() {
        // p_readpix E: packed type with the wrong (even bogus) format is INVALID_OPERATION.
        assert_eq!(
            check_format_and_type(0x1234, GL_UNSIGNED_SHORT_5_6_5),
            GL_INVALID_OPERATION
        );
        assert_eq!(check_format_and_type(GL_RGBA, GL_BITMAP), GL_INVALID_ENUM);
        assert_eq!(
            check_format_and_type(GL_INTENSITY, GL_UNSIGNED_BYTE),
            GL_INVALID_ENUM
        );
        assert_eq!(check_format_and_type(GL_LUMINANCE, GL_FLOAT), GL_NO_ERROR);
        assert_eq!(
            check_format_and_type(GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8),
            GL_NO_ERROR
        );
        assert_eq!(
            check_format_and_type(GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT_5_6_5),
            GL_INVALID_OPERATION
        );
    }

    #[test]
    fn row_strides_follow_the_alignment() {
        let st = PixelStore {
            alignment: 4,
            ..Default::default()
        };
        let l = Layout::new(3, 2, GL_RGB, GL_UNSIGNED_BYTE, &st).unwrap();
        assert_eq!((l.stride, l.span()), (12, 21));
        let st = PixelStore {
            alignment: 1,
            row_length: 12,
            skip_pixels: 2,
            skip_rows: 1,
            ..Default::default()
        };
        let l = Layout::new(9, 3, GL_COLOR_INDEX, GL_BITMAP, &st).unwrap();
        assert_eq!(l.stride, 2);
        assert_eq!(l.bit(0, 0), (2, 2));
        assert_eq!(l.bit(0, 6), (3, 0));
    }
}
