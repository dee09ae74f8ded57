//! Gallium sampler state as st/mesa builds it from GL texture parameters
//! (mesa/state_tracker/st_atom_sampler.c st_convert_sampler, main/samplerobj.c).

use super::format::{BaseFormat, Format, Swizzle};
use super::gl;

/// Wrap mode of one coordinate (PIPE_TEX_WRAP_*).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Wrap {
    Repeat,
    Clamp,
    ClampToEdge,
    ClampToBorder,
    MirrorRepeat,
}

/// Image filter (PIPE_TEX_FILTER_*).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Filter {
    Nearest,
    Linear,
}

/// Mipmap filter (PIPE_TEX_MIPFILTER_*).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MipFilter {
    Nearest,
    Linear,
    None,
}

/// Depth compare function (PIPE_FUNC_*), applied as `reference FUNC texel`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CompareFunc {
    Never,
    Less,
    Equal,
    Lequal,
    Greater,
    NotEqual,
    Gequal,
    Always,
}

/// The GL state a sampler is built from: texture-object parameters (glTexParameter) plus the
/// unit's GL_TEXTURE_LOD_BIAS (glTexEnv GL_TEXTURE_FILTER_CONTROL). Values are the GL enums and
/// floats as stored by the GL API (unclamped MIN_LOD/MAX_LOD/bias, unclamped border colour).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GlSamplerParams {
    pub wrap_s: u32,
    pub wrap_t: u32,
    pub wrap_r: u32,
    pub min_filter: u32,
    pub mag_filter: u32,
    pub min_lod: f32,
    pub max_lod: f32,
    /// The texture object's GL_TEXTURE_LOD_BIAS.
    pub lod_bias: f32,
    /// The texture unit's GL_TEXTURE_LOD_BIAS.
    pub unit_lod_bias: f32,
    pub border_color: [f32; 4],
    /// GL_TEXTURE_COMPARE_MODE (GL_NONE or GL_COMPARE_R_TO_TEXTURE).
    pub compare_mode: u32,
    /// GL_TEXTURE_COMPARE_FUNC (GL_NEVER … GL_ALWAYS).
    pub compare_func: u32,
    /// GL_DEPTH_TEXTURE_MODE (GL_LUMINANCE, GL_INTENSITY, GL_ALPHA or GL_RED).
    pub depth_texture_mode: u32,
}

impl Default for GlSamplerParams {
    /// The GL initial state (GL 2.1 table 6.20).
    fn default() -> Self {
        GlSamplerParams {
            wrap_s: gl::REPEAT,
            wrap_t: gl::REPEAT,
            wrap_r: gl::REPEAT,
            min_filter: gl::NEAREST_MIPMAP_LINEAR,
            mag_filter: gl::LINEAR,
            min_lod: -1000.0,
            max_lod: 1000.0,
            lod_bias: 0.0,
            unit_lod_bias: 0.0,
            border_color: [0.0; 4],
            compare_mode: gl::NONE,
            compare_func: gl::LEQUAL,
            depth_texture_mode: gl::LUMINANCE,
        }
    }
}

/// A gallium sampler plus the sampler-view swizzle (pipe_sampler_state + the view's
/// swizzle_r/g/b/a), as the llvmpipe texture functions see them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sampler {
    /// Wrap of s, t, r.
    pub wrap: [Wrap; 3],
    pub min_img_filter: Filter,
    pub mag_img_filter: Filter,
    pub min_mip_filter: MipFilter,
    /// `max(GL MIN_LOD, 0)`.
    pub min_lod: f32,
    /// GL MAX_LOD.
    pub max_lod: f32,
    /// `q(object bias) + q(unit bias)`, `q(b) = roundf(clamp(b, −16, 16)·256)/256`.
    pub lod_bias: f32,
    /// Border colour after st_translate_color for the texture's base format (not yet clamped:
    /// the samplers clamp it to [0, 1]).
    pub border: [f32; 4],
    /// Some(func) for GL_COMPARE_R_TO_TEXTURE on a depth texture.
    pub compare: Option<CompareFunc>,
    /// Sampler-view swizzle applied to the sampled RGBA: identity, or the depth texture mode
    /// for depth textures (Channel(i) selects sampled channel i).
    pub view_swizzle: [Swizzle; 4],
}

impl Sampler {
    /// The sampler llvmpipe gets for a texture of storage `format` with GL state `p`
    /// (st_convert_sampler, st_translate_color, the depth-mode swizzle of
    /// main/teximage.c / st_sampler_view.c). Unknown enum values are treated as the GL
    /// defaults; the GL API rejects them before they get here.
    pub fn from_gl(p: &GlSamplerParams, format: Format) -> Sampler {
        let (min_img_filter, min_mip_filter) = match p.min_filter {
            gl::NEAREST => (Filter::Nearest, MipFilter::None),
            gl::LINEAR => (Filter::Linear, MipFilter::None),
            gl::NEAREST_MIPMAP_NEAREST => (Filter::Nearest, MipFilter::Nearest),
            gl::LINEAR_MIPMAP_NEAREST => (Filter::Linear, MipFilter::Nearest),
            gl::LINEAR_MIPMAP_LINEAR => (Filter::Linear, MipFilter::Linear),
            _ => (Filter::Nearest, MipFilter::Linear),
        };
        let mag_img_filter = if p.mag_filter == gl::NEAREST {
            Filter::Nearest
        } else {
            Filter::Linear
        };
        let compare = (format.is_depth() && p.compare_mode == gl::COMPARE_R_TO_TEXTURE)
            .then(|| compare_func_from_gl(p.compare_func));
        Sampler {
            wrap: [
                wrap_from_gl(p.wrap_s),
                wrap_from_gl(p.wrap_t),
                wrap_from_gl(p.wrap_r),
            ],
            min_img_filter,
            mag_img_filter,
            min_mip_filter,
            min_lod: if p.min_lod > 0.0 { p.min_lod } else { 0.0 },
            max_lod: p.max_lod,
            lod_bias: quantize_lod_bias(p.lod_bias) + quantize_lod_bias(p.unit_lod_bias),
            border: translate_border(p.border_color, format.base()),
            compare,
            view_swizzle: view_swizzle(format, p.depth_texture_mode),
        }
    }
}

fn wrap_from_gl(e: u32) -> Wrap {
    match e {
        gl::CLAMP => Wrap::Clamp,
        gl::CLAMP_TO_EDGE => Wrap::ClampToEdge,
        gl::CLAMP_TO_BORDER => Wrap::ClampToBorder,
        gl::MIRRORED_REPEAT => Wrap::MirrorRepeat,
        _ => Wrap::Repeat,
    }
}

fn compare_func_from_gl(e: u32) -> CompareFunc {
    use CompareFunc::*;
    match e.wrapping_sub(gl::NEVER) {
        0 => Never,
        1 => Less,
        2 => Equal,
        3 => Lequal,
        4 => Greater,
        5 => NotEqual,
        6 => Gequal,
        7 => Always,
        _ => Lequal,
    }
}

/// util_quantize_lod_bias (util/u_math.h) after the clamp to ±GL_MAX_TEXTURE_LOD_BIAS (16).
pub fn quantize_lod_bias(b: f32) -> f32 {
    // NaN passes through, as in C.
    let b = b.clamp(-16.0, 16.0);
    (b * 256.0).round() / 256.0
}

/// st_translate_color (st_format.c) by base format, applied only to a non-zero colour.
fn translate_border(c: [f32; 4], base: BaseFormat) -> [f32; 4] {
    if c == [0.0; 4] {
        return c;
    }
    let [r, g, b, a] = c;
    match base {
        BaseFormat::Rgb => [r, g, b, 1.0],
        BaseFormat::Alpha => [0.0, 0.0, 0.0, a],
        BaseFormat::Luminance => [r, r, r, 1.0],
        BaseFormat::LuminanceAlpha => [r, r, r, a],
        BaseFormat::Intensity => [r, r, r, r],
        BaseFormat::Rgba | BaseFormat::Depth => c,
    }
}

/// The view swizzle: identity for colour formats; GL_DEPTH_TEXTURE_MODE for depth formats
/// (LUMINANCE XXX1, INTENSITY XXXX, ALPHA 000X, RED X001).
fn view_swizzle(format: Format, mode: u32) -> [Swizzle; 4] {
    use Swizzle::*;
    if !format.is_depth() {
        return [Channel(0), Channel(1), Channel(2), Channel(3)];
    }
    match mode {
        gl::INTENSITY => [Channel(0); 4],
        gl::ALPHA => [Zero, Zero, Zero, Channel(0)],
        gl::RED => [Channel(0), Zero, Zero, One],
        _ => [Channel(0), Channel(0), Channel(0), One],
    }
}
