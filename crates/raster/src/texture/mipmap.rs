//! GL_GENERATE_MIPMAP (GL 1.4): st/mesa generates level l+1 from level l with a LINEAR blit
//! (util_gen_mipmap), which samples level l at each destination texel centre and writes the
//! result through llvmpipe's render-target conversion to the destination format (FINDINGS §5,
//! probe_mipgen.out; probe_mipgen_dump.out has every generated texel of 22 cases). Formats the
//! AoS sampler takes are filtered with its 8-bit lerps, the others through the SoA float path.
//! [`generation_is_verified`] says for which formats the result is known to be Mesa's.

use super::format::Swizzle;
use super::image::Texels;
use super::{Filter, Format, Image, MipFilter, Sampler, Target, Texture, Unit, Wrap};
use std::sync::Arc;

/// Whether [`generate_level`] is verified bit-exact against Mesa for `format`
/// (probe_mipgen_dump.out: 1D, 2D incl. NPOT, 3D and cube RGBA8; 2D RGB8, L8, LA8, A8, I8,
/// RGBA4, RGB4, L4A4, RGB5_A1, RGB5, RGBA16, L16). R3_G3_B2 and RGB10_A2 are known to differ
/// by 1 in some texels (Mesa's blit coordinates or its write for these formats are not
/// modelled); the remaining formats and depth are untested.
pub fn generation_is_verified(format: Format) -> bool {
    use Format::*;
    matches!(
        format,
        Rgba8 | Rgbx8 | L8 | L8A8 | A8 | I8 | Rgba4 | Rgbx4 | L4A4 | Rgb5a1 | Rgb5x1 | Rgba16 | L16
    )
}

/// The image of the next level generated from `src` (one level of one face of a `target`
/// texture): size `max(1, size/2)` per used dimension, same format.
pub fn generate_level(target: Target, src: &Image) -> Image {
    let [sw, sh, sd] = src.size();
    let half = |v: u32| (v / 2).max(1);
    let dst_size = [
        half(sw),
        if target == Target::D1 { 1 } else { half(sh) },
        if target == Target::D3 { half(sd) } else { 1 },
    ];
    let blit_target = if target == Target::Cube {
        Target::D2
    } else {
        target
    };
    let format = src.format();
    let img = Arc::new(src.clone());
    let tex = Texture::new(blit_target, src.size(), 0, 0, |_, _| Some(img.clone()))
        .expect("a single-level texture");
    // util_blitter's sampler: CLAMP_TO_EDGE, LINEAR, no mipmapping, identity view.
    let sampler = Sampler {
        wrap: [Wrap::ClampToEdge; 3],
        min_img_filter: Filter::Linear,
        mag_img_filter: Filter::Linear,
        min_mip_filter: MipFilter::None,
        min_lod: 0.0,
        max_lod: 0.0,
        lod_bias: 0.0,
        border: [0.0; 4],
        compare: None,
        view_swizzle: [
            Swizzle::Channel(0),
            Swizzle::Channel(1),
            Swizzle::Channel(2),
            Swizzle::Channel(3),
        ],
    };
    let unit = Unit::new(&tex, &sampler);
    let [dw, dh, dd] = dst_size;
    let mut out = Image::zeroed(format, dst_size);
    for z in 0..dd {
        let r = (z as f32 + 0.5) / dd as f32;
        for y in 0..dh {
            let t = (y as f32 + 0.5) / dh as f32;
            for x in 0..dw {
                let s = (x as f32 + 0.5) / dw as f32;
                let tc = [[s, t, r, 1.0]; 4];
                let rgba = unit.sample_quad(&tc, None)[0];
                let raw = render_target_raw(format, rgba);
                out.put_raw_at(x, y, z, raw);
            }
        }
    }
    out
}

/// The stored channels (storage order) a fragment colour `rgba` becomes when written to a
/// render target of `format`: per channel of n bits, `x` clamped to [0, 1], then
/// `bits(x·((2^n−1)/2^n) + 2^(23−n)) & (2^n−1)` (gallivm lp_build_clamped_float_to_unsigned_norm;
/// for 8 bits this is the colour-buffer write of crates/raster's framebuffer). Depth formats
/// take the first channel as `trunc(clamp(d)·(2^n−1))` (unverified).
fn render_target_raw(format: Format, rgba: [f32; 4]) -> [u32; 4] {
    let bits = format.bits();
    let mut raw = [0u32; 4];
    if format.is_depth() {
        let n = u32::from(bits[0]);
        let d = if rgba[0].is_nan() {
            0.0
        } else {
            rgba[0].clamp(0.0, 1.0)
        };
        raw[0] = if n <= 24 {
            (d * ((1u32 << n) - 1) as f32) as u32
        } else {
            (d as f64 * u32::MAX as f64) as u32
        };
        return raw;
    }
    for (c, s) in format.swizzle().iter().enumerate() {
        if let Swizzle::Channel(i) = *s {
            let n = u32::from(bits[i as usize]);
            raw[i as usize] = if matches!(format, Format::Rgb5a1 | Format::Rgb5x1) {
                // The 5-bit formats are written from 8-bit values, truncated
                // (probe_mipgen_dump.out; the direct conversion is off by 1 in 30 of 192).
                unorm_rt(rgba[c], 8) >> (8 - n)
            } else {
                unorm_rt(rgba[c], n)
            };
        }
    }
    raw
}

/// lp_build_clamped_float_to_unsigned_norm for an n-bit channel (n ≤ 16).
pub(crate) fn unorm_rt(x: f32, n: u32) -> u32 {
    let x = if x > 0.0 { x.min(1.0) } else { 0.0 };
    let m = (1u32 << n) - 1;
    let scale = (m as f64 / (1u64 << n) as f64) as f32;
    let bias = (1u32 << (23 - n)) as f32;
    (x * scale + bias).to_bits() & m
}

impl Image {
    fn put_raw_at(&mut self, x: u32, y: u32, z: u32, raw: [u32; 4]) {
        let at = self.index(x, y, z);
        let format = self.format();
        match &mut self.texels {
            Texels::Small(v) => v[at] = super::image::small_word(format, raw),
            _ => self.store([x, y, z], [1, 1, 1], super::image::Source::Raw(&[raw])),
        }
    }
}
