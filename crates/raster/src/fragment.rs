//! Per-fragment operations (GL 2.1 §4.1): scissor, alpha test, depth test, blending,
//! colour mask and the conversion to the colour buffer's format.
//!
//! The scissor test is applied by the rasterizers restricting themselves to
//! [`RasterState::draw_region`]; everything after it lives in [`FragmentOps`].

use crate::framebuffer::{depth_to_fixed, float_to_unorm8, ColorRows, Target};
use crate::{BlendFactor, CompareFunc, Framebuffer, RasterState, StencilOp, StencilState};

impl StencilOp {
    /// The new stencil value for `s` (clamping or wrapping as named; GL 2.1 §4.1.5).
    #[inline]
    pub fn apply(self, s: u8, reference: u8) -> u8 {
        match self {
            StencilOp::Keep => s,
            StencilOp::Zero => 0,
            StencilOp::Replace => reference,
            StencilOp::Incr => s.saturating_add(1),
            StencilOp::Decr => s.saturating_sub(1),
            StencilOp::Invert => !s,
            StencilOp::IncrWrap => s.wrapping_add(1),
            StencilOp::DecrWrap => s.wrapping_sub(1),
        }
    }
}

impl CompareFunc {
    /// `a FUNC b` (GL 2.1 §4.1.4–4.1.5: the incoming value is on the left).
    #[inline]
    pub fn test<T: PartialOrd>(self, a: T, b: T) -> bool {
        match self {
            CompareFunc::Never => false,
            CompareFunc::Less => a < b,
            CompareFunc::Equal => a == b,
            CompareFunc::Lequal => a <= b,
            CompareFunc::Greater => a > b,
            CompareFunc::Notequal => a != b,
            CompareFunc::Gequal => a >= b,
            CompareFunc::Always => true,
        }
    }
}

/// The fragment operations of one draw call, derived once from [`RasterState`] and the
/// framebuffer's formats.
#[derive(Clone, Copy, Debug)]
pub struct FragmentOps {
    /// Depth function when the depth test is enabled and a depth buffer exists.
    pub depth_func: Option<CompareFunc>,
    /// Depth writes happen only when the depth test is enabled (GL 2.1 §4.1.5).
    pub depth_write: bool,
    /// Depth buffer bits (0: none).
    pub depth_bits: u32,
    pub alpha_test: Option<(CompareFunc, f32)>,
    /// The stencil test when enabled and a stencil buffer exists.
    pub stencil: Option<StencilState>,
    pub blend: Option<(BlendFactor, BlendFactor)>,
    pub color_mask: [bool; 4],
    pub clamp: bool,
}

impl FragmentOps {
    pub fn new(st: &RasterState, fb: &Framebuffer) -> Self {
        let depth_bits = fb.depth_bits();
        let depth_func = (st.depth_test && depth_bits > 0).then_some(st.depth_func);
        FragmentOps {
            depth_func,
            depth_write: depth_func.is_some() && st.depth_mask,
            depth_bits,
            alpha_test: st.alpha_test,
            stencil: st.stencil.filter(|_| fb.stencil.is_some()),
            blend: st.blend,
            color_mask: st.color_mask,
            // Fixed-point colour buffers always clamp (GL 2.1 §4.1.8 / §3.13).
            clamp: st.clamp_fragment || fb.format() == crate::ColorFormat::Rgba8,
        }
    }

    /// The stored depth value of a fragment at window depth `z` (0 without a depth buffer).
    #[inline]
    pub fn depth_fixed(&self, z: f32) -> u32 {
        if self.depth_bits == 0 {
            0
        } else {
            depth_to_fixed(z, self.depth_bits)
        }
    }

    /// The depth test (and the depth write when it passes) for pixel index `idx`.
    #[inline]
    pub fn depth_test(&self, fb: &mut Target, idx: usize, z: u32) -> bool {
        let Some(func) = self.depth_func else {
            return true;
        };
        let Some(db) = fb.depth.as_deref_mut() else {
            return true;
        };
        let pass = func.test(z, db[idx]);
        if pass && self.depth_write {
            db[idx] = z;
        }
        pass
    }

    /// Runs the whole fragment pipeline for one fragment at pixel index `idx` with stored
    /// depth `z`. `shade` is called at most once, and only when its colour can matter: when
    /// there is no alpha test the depth test runs first (equivalent, since nothing else
    /// depends on the colour).
    #[inline]
    pub fn process(&self, fb: &mut Target, idx: usize, z: u32, shade: impl FnOnce() -> [f32; 4]) {
        if let Some(s) = self.stencil {
            return self.process_stencil(fb, idx, z, s, shade);
        }
        if self.alpha_test.is_none() {
            if !self.depth_test(fb, idx, z) {
                return;
            }
            let c = self.clamp_color(shade());
            self.write_color(fb, idx, c);
        } else {
            let c = self.clamp_color(shade());
            if let Some((func, reference)) = self.alpha_test {
                if !func.test(c[3], reference) {
                    return;
                }
            }
            if !self.depth_test(fb, idx, z) {
                return;
            }
            self.write_color(fb, idx, c);
        }
    }

    /// The fragment pipeline with the stencil test (GL 2.1 §4.1.4–4.1.6): alpha test, stencil
    /// test (its fail operation), depth test (zfail / zpass operations), then the colour.
    fn process_stencil(
        &self,
        fb: &mut Target,
        idx: usize,
        z: u32,
        s: StencilState,
        shade: impl FnOnce() -> [f32; 4],
    ) {
        let c = self.clamp_color(shade());
        if let Some((func, reference)) = self.alpha_test {
            if !func.test(c[3], reference) {
                return;
            }
        }
        let Some(sb) = fb.stencil.as_deref_mut() else {
            return;
        };
        let old = sb[idx];
        let write = |sb: &mut [u8], op: StencilOp| {
            let new = op.apply(old, s.reference);
            sb[idx] = (old & !s.write_mask) | (new & s.write_mask);
        };
        if !s.func.test(s.reference & s.value_mask, old & s.value_mask) {
            return write(sb, s.fail);
        }
        let depth_pass = match (self.depth_func, fb.depth.as_deref_mut()) {
            (Some(func), Some(db)) => {
                let pass = func.test(z, db[idx]);
                if pass && self.depth_write {
                    db[idx] = z;
                }
                pass
            }
            _ => true,
        };
        let sb = fb.stencil.as_deref_mut().expect("checked above");
        if !depth_pass {
            return write(sb, s.depth_fail);
        }
        write(sb, s.depth_pass);
        self.write_color(fb, idx, c);
    }

    #[inline]
    fn clamp_color(&self, c: [f32; 4]) -> [f32; 4] {
        if self.clamp {
            c.map(|v| if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) })
        } else {
            c
        }
    }

    /// Blending (GL 2.1 §4.1.8, FUNC_ADD), the colour mask (§4.2.2) and the write.
    #[inline]
    pub fn write_color(&self, fb: &mut Target, idx: usize, c: [f32; 4]) {
        let m = self.color_mask;
        match &mut fb.color {
            ColorRows::Rgba8(v) if self.blend.is_none() && m == [true; 4] => {
                v[idx] = [
                    float_to_unorm8(c[0]),
                    float_to_unorm8(c[1]),
                    float_to_unorm8(c[2]),
                    float_to_unorm8(c[3]),
                ];
            }
            ColorRows::Rgba8(v) => {
                let src = [
                    float_to_unorm8(c[0]),
                    float_to_unorm8(c[1]),
                    float_to_unorm8(c[2]),
                    float_to_unorm8(c[3]),
                ];
                let out = match self.blend {
                    None => src,
                    Some((sf, df)) => blend_unorm8(src, v[idx], sf, df),
                };
                let p = &mut v[idx];
                for k in 0..4 {
                    if m[k] {
                        p[k] = out[k];
                    }
                }
            }
            ColorRows::RgbaF32(v) => {
                let out = match self.blend {
                    None => c,
                    Some((sf, df)) => blend_f32(c, v[idx], sf, df),
                };
                let p = &mut v[idx];
                for k in 0..4 {
                    if m[k] {
                        p[k] = out[k];
                    }
                }
            }
        }
    }
}

/// a·b/255 as llvmpipe's `lp_build_mul_norm` computes it for 8-bit unorm:
/// (ab + (ab >> 8) + 128) >> 8.
#[inline]
fn mul_unorm8(a: u8, b: u8) -> u32 {
    let ab = a as u32 * b as u32;
    (ab + (ab >> 8) + 128) >> 8
}

/// Blending into an RGBA8 buffer. llvmpipe blends in the render target's 8-bit unorm
/// precision: the source is first converted with lrintf(c·255), factors are 8-bit,
/// products use [`mul_unorm8`] and the sum saturates.
#[inline]
fn blend_unorm8(s: [u8; 4], d: [u8; 4], sf: BlendFactor, df: BlendFactor) -> [u8; 4] {
    let f = unorm8_factor(sf, s, d);
    let g = unorm8_factor(df, s, d);
    let mut out = [0u8; 4];
    for k in 0..4 {
        let v = mul_unorm8(s[k], f[k]) + mul_unorm8(d[k], g[k]);
        out[k] = v.min(255) as u8;
    }
    out
}

/// The four 8-bit factors of `fac` (GL 2.1 table 4.2) for source `s` and destination `d`.
#[inline]
fn unorm8_factor(fac: BlendFactor, s: [u8; 4], d: [u8; 4]) -> [u8; 4] {
    match fac {
        BlendFactor::Zero => [0; 4],
        BlendFactor::One => [255; 4],
        BlendFactor::SrcColor => s,
        BlendFactor::OneMinusSrcColor => s.map(|c| 255 - c),
        BlendFactor::DstColor => d,
        BlendFactor::OneMinusDstColor => d.map(|c| 255 - c),
        BlendFactor::SrcAlpha => [s[3]; 4],
        BlendFactor::OneMinusSrcAlpha => [255 - s[3]; 4],
        BlendFactor::DstAlpha => [d[3]; 4],
        BlendFactor::OneMinusDstAlpha => [255 - d[3]; 4],
        BlendFactor::SrcAlphaSaturate => {
            let sat = s[3].min(255 - d[3]);
            [sat, sat, sat, 255]
        }
    }
}

/// Blending into a float buffer, in f32.
fn blend_f32(s: [f32; 4], d: [f32; 4], sf: BlendFactor, df: BlendFactor) -> [f32; 4] {
    let f = |fac: BlendFactor, k: usize| -> f32 {
        match fac {
            BlendFactor::Zero => 0.0,
            BlendFactor::One => 1.0,
            BlendFactor::SrcColor => s[k],
            BlendFactor::OneMinusSrcColor => 1.0 - s[k],
            BlendFactor::DstColor => d[k],
            BlendFactor::OneMinusDstColor => 1.0 - d[k],
            BlendFactor::SrcAlpha => s[3],
            BlendFactor::OneMinusSrcAlpha => 1.0 - s[3],
            BlendFactor::DstAlpha => d[3],
            BlendFactor::OneMinusDstAlpha => 1.0 - d[3],
            BlendFactor::SrcAlphaSaturate => {
                if k == 3 {
                    1.0
                } else {
                    s[3].min(1.0 - d[3])
                }
            }
        }
    };
    let mut out = [0.0f32; 4];
    for k in 0..4 {
        out[k] = s[k] * f(sf, k) + d[k] * f(df, k);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unorm8_mul_is_within_one_of_exact() {
        for a in 0..=255u32 {
            for b in 0..=255u32 {
                let exact = (a * b) as f64 / 255.0;
                let got = mul_unorm8(a as u8, b as u8) as f64;
                assert!((got - exact).abs() < 1.0, "{a}*{b}: {got} vs {exact}");
            }
        }
    }

    #[test]
    fn unorm8_blend_factors_per_channel() {
        use BlendFactor::*;
        let all = [
            Zero,
            One,
            SrcColor,
            OneMinusSrcColor,
            DstColor,
            OneMinusDstColor,
            SrcAlpha,
            OneMinusSrcAlpha,
            DstAlpha,
            OneMinusDstAlpha,
            SrcAlphaSaturate,
        ];
        // Table 4.2, channel by channel.
        let factor = |fac: BlendFactor, s: [u8; 4], d: [u8; 4], k: usize| -> u8 {
            match fac {
                Zero => 0,
                One => 255,
                SrcColor => s[k],
                OneMinusSrcColor => 255 - s[k],
                DstColor => d[k],
                OneMinusDstColor => 255 - d[k],
                SrcAlpha => s[3],
                OneMinusSrcAlpha => 255 - s[3],
                DstAlpha => d[3],
                OneMinusDstAlpha => 255 - d[3],
                SrcAlphaSaturate if k == 3 => 255,
                SrcAlphaSaturate => s[3].min(255 - d[3]),
            }
        };
        let mut x = 0xdead_beefu32;
        for _ in 0..2000 {
            x ^= x << 13;
            x ^= x >> 17;
            x ^= x << 5;
            let s = x.to_le_bytes();
            let d = x.rotate_left(11).to_le_bytes();
            for sf in all {
                for df in all {
                    let got = blend_unorm8(s, d, sf, df);
                    for k in 0..4 {
                        let v = mul_unorm8(s[k], factor(sf, s, d, k))
                            + mul_unorm8(d[k], factor(df, s, d, k));
                        assert_eq!(got[k] as u32, v.min(255), "{sf:?} {df:?}");
                    }
                }
            }
        }
    }

    #[test]
    fn unorm8_mul_endpoints() {
        assert_eq!(mul_unorm8(255, 255), 255);
        assert_eq!(mul_unorm8(0, 255), 0);
        assert_eq!(mul_unorm8(128, 255), 128);
    }

    #[test]
    fn rne_matches_round_ties_even() {
        let mut x = -70000.0f32;
        while x < 70000.0 {
            assert_eq!(crate::framebuffer::rne(x), x.round_ties_even(), "{x}");
            x += 0.125 + x.abs() * 1e-4;
        }
        for x in [
            0.5f32, 1.5, 2.5, -0.5, -2.5, 8388607.5, 16777215.0, 4194302.5, 1e9, -1e9,
        ] {
            assert_eq!(crate::framebuffer::rne(x), x.round_ties_even(), "{x}");
        }
    }

    #[test]
    fn compare_funcs() {
        assert!(CompareFunc::Less.test(1, 2));
        assert!(!CompareFunc::Less.test(2, 2));
        assert!(CompareFunc::Lequal.test(2, 2));
        assert!(CompareFunc::Notequal.test(1, 2));
        assert!(!CompareFunc::Never.test(1, 2));
        assert!(CompareFunc::Gequal.test(3, 2));
    }
}
