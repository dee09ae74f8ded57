//! Storage formats llvmpipe uses for GL 1.x textures, how st/mesa chooses them
//! (`mesa/state_tracker/st_format.c` st_choose_format) and what glGetTexLevelParameter reports
//! for each (docs/mesa-findings.md "Texture sampling", probes probe_formats / probe_unsized).

use super::gl;

/// A texture storage format: unsigned-normalized channels of the stated widths, or a depth
/// format. Formats that differ only in memory layout (R5G6B5 / B5G6R5, RGBA8 / BGRA8, …) sample
/// and convert identically and are one variant here.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Format {
    A8,
    A16,
    L8,
    L16,
    L8A8,
    L4A4,
    L16A16,
    I8,
    I16,
    /// R8G8B8X8 (base format RGB).
    Rgbx8,
    R3G3B2,
    /// R4G4B4X4.
    Rgbx4,
    /// R5G5B5X1.
    Rgb5x1,
    /// R10G10B10X2.
    Rgb10x2,
    Rgb16,
    Rgba8,
    Rgba4,
    Rgb5a1,
    Rgb10a2,
    Rgba16,
    Rgb565,
    Z16,
    /// Z24X8: 24-bit unorm depth.
    Z24x8,
    /// Z32_UNORM.
    Z32,
}

/// The GL base internal format (GL 2.1 table 3.15) a storage format represents.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BaseFormat {
    Alpha,
    Luminance,
    LuminanceAlpha,
    Intensity,
    Rgb,
    Rgba,
    Depth,
}

/// Where an RGBA output channel comes from: a storage channel (index into [`Format::bits`]) or a
/// constant.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Swizzle {
    Channel(u8),
    Zero,
    One,
}

/// Component sizes as glGetTexLevelParameter(GL_TEXTURE_*_SIZE) reports them.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Sizes {
    pub red: u32,
    pub green: u32,
    pub blue: u32,
    pub alpha: u32,
    pub luminance: u32,
    pub intensity: u32,
    pub depth: u32,
}

impl Format {
    /// Every format, for tests and tables.
    pub const ALL: [Format; 24] = [
        Format::A8,
        Format::A16,
        Format::L8,
        Format::L16,
        Format::L8A8,
        Format::L4A4,
        Format::L16A16,
        Format::I8,
        Format::I16,
        Format::Rgbx8,
        Format::R3G3B2,
        Format::Rgbx4,
        Format::Rgb5x1,
        Format::Rgb10x2,
        Format::Rgb16,
        Format::Rgba8,
        Format::Rgba4,
        Format::Rgb5a1,
        Format::Rgb10a2,
        Format::Rgba16,
        Format::Rgb565,
        Format::Z16,
        Format::Z24x8,
        Format::Z32,
    ];

    /// Widths of the storage channels, in storage channel order (R,G,B,A / L,A / I / A / Z);
    /// unused entries are 0. Padding (X) channels are not listed.
    pub const fn bits(self) -> [u8; 4] {
        use Format::*;
        match self {
            A8 | L8 | I8 => [8, 0, 0, 0],
            A16 | L16 | I16 | Z16 => [16, 0, 0, 0],
            L8A8 => [8, 8, 0, 0],
            L4A4 => [4, 4, 0, 0],
            L16A16 => [16, 16, 0, 0],
            Rgbx8 => [8, 8, 8, 0],
            R3G3B2 => [3, 3, 2, 0],
            Rgbx4 => [4, 4, 4, 0],
            Rgb5x1 => [5, 5, 5, 0],
            Rgb10x2 => [10, 10, 10, 0],
            Rgb16 => [16, 16, 16, 0],
            Rgba8 => [8, 8, 8, 8],
            Rgba4 => [4, 4, 4, 4],
            Rgb5a1 => [5, 5, 5, 1],
            Rgb10a2 => [10, 10, 10, 2],
            Rgba16 => [16, 16, 16, 16],
            Rgb565 => [5, 6, 5, 0],
            Z24x8 => [24, 0, 0, 0],
            Z32 => [32, 0, 0, 0],
        }
    }

    /// Number of storage channels.
    pub fn channel_count(self) -> usize {
        self.bits().iter().filter(|&&b| b != 0).count()
    }

    /// The base format.
    pub const fn base(self) -> BaseFormat {
        use Format::*;
        match self {
            A8 | A16 => BaseFormat::Alpha,
            L8 | L16 => BaseFormat::Luminance,
            L8A8 | L4A4 | L16A16 => BaseFormat::LuminanceAlpha,
            I8 | I16 => BaseFormat::Intensity,
            Rgbx8 | R3G3B2 | Rgbx4 | Rgb5x1 | Rgb10x2 | Rgb16 | Rgb565 => BaseFormat::Rgb,
            Rgba8 | Rgba4 | Rgb5a1 | Rgb10a2 | Rgba16 => BaseFormat::Rgba,
            Z16 | Z24x8 | Z32 => BaseFormat::Depth,
        }
    }

    /// True for the depth formats.
    pub const fn is_depth(self) -> bool {
        matches!(self, Format::Z16 | Format::Z24x8 | Format::Z32)
    }

    /// True when every channel is unorm with at most 8 bits: the formats llvmpipe's AoS 8-bit
    /// sampler can take (FINDINGS §1) and that are stored pre-widened to RGBA8.
    pub const fn is_small(self) -> bool {
        let b = self.bits();
        !self.is_depth() && b[0] <= 8 && b[1] <= 8 && b[2] <= 8 && b[3] <= 8
    }

    /// The format swizzle (util_format_description): how sampling builds RGBA from the
    /// storage channels. Depth formats sample as (Z, Z, Z, 1) before the depth-texture-mode
    /// view swizzle.
    pub const fn swizzle(self) -> [Swizzle; 4] {
        use Swizzle::*;
        match self.base() {
            BaseFormat::Alpha => [Zero, Zero, Zero, Channel(0)],
            BaseFormat::Luminance | BaseFormat::Depth => [Channel(0), Channel(0), Channel(0), One],
            BaseFormat::LuminanceAlpha => [Channel(0), Channel(0), Channel(0), Channel(1)],
            BaseFormat::Intensity => [Channel(0), Channel(0), Channel(0), Channel(0)],
            BaseFormat::Rgb => [Channel(0), Channel(1), Channel(2), One],
            BaseFormat::Rgba => [Channel(0), Channel(1), Channel(2), Channel(3)],
        }
    }

    /// glGetTexLevelParameter's component sizes (probe_formats.out, probe_unsized.out).
    pub fn sizes(self) -> Sizes {
        let b = self.bits().map(u32::from);
        let mut s = Sizes::default();
        match self.base() {
            BaseFormat::Alpha => s.alpha = b[0],
            BaseFormat::Luminance => s.luminance = b[0],
            BaseFormat::LuminanceAlpha => {
                s.luminance = b[0];
                s.alpha = b[1];
            }
            BaseFormat::Intensity => s.intensity = b[0],
            BaseFormat::Rgb | BaseFormat::Rgba => {
                s.red = b[0];
                s.green = b[1];
                s.blue = b[2];
                s.alpha = b[3];
            }
            BaseFormat::Depth => s.depth = b[0],
        }
        s
    }
}

/// The storage format st_choose_format picks for a glTexImage/glCopyTexImage call: GL internal
/// format `internal` (sized, unsized or 1–4) with upload `format`/`type_` (0, 0 for
/// glCopyTexImage). Unsized internal formats follow the upload type when llvmpipe has a format
/// matching it exactly (GL_RGB + UNSIGNED_SHORT_5_6_5 → [`Format::Rgb565`], GL_RGBA +
/// UNSIGNED_SHORT → [`Format::Rgba16`], …). None for an internal format this module does not
/// store (compressed formats, integer/float/sRGB formats beyond GL 1.5); the caller raises the
/// GL error Mesa raises for it.
pub fn choose_format(internal: u32, format: u32, type_: u32) -> Option<Format> {
    use Format::*;
    if is_unsized(internal) && format != 0 && type_is_unsigned(type_) {
        if let Some(f) = matching_format(format, type_) {
            if f.base() == base_of_unsized(internal)? {
                return Some(f);
            }
        }
    }
    // st_choose_format: 2_10_10_10_REV and 5_5_5_1 uploads steer unsized RGB/RGBA.
    let internal = match (internal, type_) {
        (gl::RGB, gl::UNSIGNED_INT_2_10_10_10_REV) => gl::RGB10,
        (gl::RGBA, gl::UNSIGNED_INT_2_10_10_10_REV) => gl::RGB10_A2,
        (gl::RGB, gl::UNSIGNED_SHORT_5_5_5_1) => gl::RGB5,
        (gl::RGBA, gl::UNSIGNED_SHORT_5_5_5_1) => gl::RGB5_A1,
        _ => internal,
    };
    Some(match internal {
        gl::ALPHA | gl::ALPHA4 | gl::ALPHA8 => A8,
        gl::ALPHA12 | gl::ALPHA16 => A16,
        1 | gl::LUMINANCE | gl::LUMINANCE4 | gl::LUMINANCE8 => L8,
        gl::LUMINANCE12 | gl::LUMINANCE16 => L16,
        2 | gl::LUMINANCE_ALPHA | gl::LUMINANCE6_ALPHA2 | gl::LUMINANCE8_ALPHA8 => L8A8,
        gl::LUMINANCE4_ALPHA4 => L4A4,
        gl::LUMINANCE12_ALPHA4 | gl::LUMINANCE12_ALPHA12 | gl::LUMINANCE16_ALPHA16 => L16A16,
        gl::INTENSITY | gl::INTENSITY4 | gl::INTENSITY8 => I8,
        gl::INTENSITY12 | gl::INTENSITY16 => I16,
        3 | gl::RGB | gl::RGB8 => Rgbx8,
        gl::R3_G3_B2 => R3G3B2,
        gl::RGB4 => Rgbx4,
        gl::RGB5 => Rgb5x1,
        gl::RGB10 => Rgb10x2,
        gl::RGB12 | gl::RGB16 => Rgb16,
        4 | gl::RGBA | gl::RGBA8 => Rgba8,
        gl::RGBA2 | gl::RGBA4 => Rgba4,
        gl::RGB5_A1 => Rgb5a1,
        gl::RGB10_A2 => Rgb10a2,
        gl::RGBA12 | gl::RGBA16 => Rgba16,
        gl::DEPTH_COMPONENT16 => Z16,
        gl::DEPTH_COMPONENT | gl::DEPTH_COMPONENT24 => Z24x8,
        gl::DEPTH_COMPONENT32 => Z32,
        _ => return None,
    })
}

/// _mesa_is_enum_format_unsized, restricted to GL 1.5 internal formats.
fn is_unsized(internal: u32) -> bool {
    matches!(
        internal,
        gl::ALPHA
            | gl::LUMINANCE
            | gl::LUMINANCE_ALPHA
            | gl::INTENSITY
            | gl::RGB
            | gl::RGBA
            | gl::DEPTH_COMPONENT
    )
}

fn base_of_unsized(internal: u32) -> Option<BaseFormat> {
    Some(match internal {
        gl::ALPHA => BaseFormat::Alpha,
        gl::LUMINANCE => BaseFormat::Luminance,
        gl::LUMINANCE_ALPHA => BaseFormat::LuminanceAlpha,
        gl::INTENSITY => BaseFormat::Intensity,
        gl::RGB => BaseFormat::Rgb,
        gl::RGBA => BaseFormat::Rgba,
        gl::DEPTH_COMPONENT => BaseFormat::Depth,
        _ => return None,
    })
}

/// _mesa_is_type_unsigned.
fn type_is_unsigned(t: u32) -> bool {
    matches!(
        t,
        gl::UNSIGNED_BYTE
            | gl::UNSIGNED_SHORT
            | gl::UNSIGNED_INT
            | gl::UNSIGNED_BYTE_3_3_2
            | gl::UNSIGNED_BYTE_2_3_3_REV
            | gl::UNSIGNED_SHORT_5_6_5
            | gl::UNSIGNED_SHORT_5_6_5_REV
            | gl::UNSIGNED_SHORT_4_4_4_4
            | gl::UNSIGNED_SHORT_4_4_4_4_REV
            | gl::UNSIGNED_SHORT_5_5_5_1
            | gl::UNSIGNED_SHORT_1_5_5_5_REV
            | gl::UNSIGNED_INT_8_8_8_8
            | gl::UNSIGNED_INT_8_8_8_8_REV
            | gl::UNSIGNED_INT_10_10_10_2
            | gl::UNSIGNED_INT_2_10_10_10_REV
    )
}

/// st_choose_matching_format: the llvmpipe sampler/render-target format whose memory layout is
/// exactly `format`/`type_`, if any (probe_choose.out: which unsized choices follow the type).
fn matching_format(format: u32, type_: u32) -> Option<Format> {
    use Format::*;
    Some(match (format, type_) {
        (
            gl::RGBA | gl::BGRA,
            gl::UNSIGNED_BYTE | gl::UNSIGNED_INT_8_8_8_8 | gl::UNSIGNED_INT_8_8_8_8_REV,
        ) => Rgba8,
        (gl::RGBA, gl::UNSIGNED_SHORT) => Rgba16,
        (gl::RGBA | gl::BGRA, gl::UNSIGNED_SHORT_4_4_4_4 | gl::UNSIGNED_SHORT_4_4_4_4_REV) => Rgba4,
        (gl::RGBA | gl::BGRA, gl::UNSIGNED_SHORT_5_5_5_1 | gl::UNSIGNED_SHORT_1_5_5_5_REV) => {
            Rgb5a1
        }
        (gl::RGBA | gl::BGRA, gl::UNSIGNED_INT_10_10_10_2 | gl::UNSIGNED_INT_2_10_10_10_REV) => {
            Rgb10a2
        }
        (gl::RGB, gl::UNSIGNED_SHORT_5_6_5 | gl::UNSIGNED_SHORT_5_6_5_REV) => Rgb565,
        (gl::RGB, gl::UNSIGNED_BYTE_3_3_2 | gl::UNSIGNED_BYTE_2_3_3_REV) => R3G3B2,
        (gl::LUMINANCE, gl::UNSIGNED_SHORT) => L16,
        (gl::ALPHA, gl::UNSIGNED_SHORT) => A16,
        (gl::LUMINANCE_ALPHA, gl::UNSIGNED_SHORT) => L16A16,
        (gl::DEPTH_COMPONENT, gl::UNSIGNED_SHORT) => Z16,
        (gl::DEPTH_COMPONENT, gl::UNSIGNED_INT) => Z32,
        _ => return None,
    })
}
