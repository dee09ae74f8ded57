//! The per-fragment operations after shading (GL 2.1 §4.1.4–4.2.2): the comparisons of the
//! alpha, stencil and depth tests, the stencil operations, blending in the buffer's
//! precision, the colour mask and the store. The depth comparison has its vector form beside
//! the scalar one (the fast kernels test eight fragments at once).

use crate::convert::float_to_unorm8;
use crate::framebuffer::{ColorRows, Target};
use crate::state::{
    Blend, BlendEquation, BlendFactor, CompareFunc, LogicOp, StencilOp, StencilState,
};
use crate::wide::I32x8;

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

    /// [`CompareFunc::test`] per lane on stored depth values (below 2^31: signed compares):
    /// the lanes where `z FUNC d` holds.
    #[inline(always)]
    pub fn test_x8(self, z: I32x8, d: I32x8) -> I32x8 {
        let ones = I32x8::splat(-1);
        match self {
            CompareFunc::Never => I32x8::zero(),
            CompareFunc::Less => d.gt(z),
            CompareFunc::Lequal => z.gt(d) ^ ones,
            CompareFunc::Greater => z.gt(d),
            CompareFunc::Gequal => d.gt(z) ^ ones,
            CompareFunc::Equal => z.eq(d),
            CompareFunc::Notequal => z.eq(d) ^ ones,
            CompareFunc::Always => ones,
        }
    }
}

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

/// The stencil test (GL 2.1 §4.1.5) and the depth test (§4.1.6) of one fragment at pixel
/// index `idx` with stored depth `z`, with the stencil operation of their outcome and the
/// depth write; true when the fragment passes both.
#[inline]
pub fn stencil_depth(
    t: &mut Target,
    idx: usize,
    z: u32,
    stencil: Option<StencilState>,
    depth: Option<(CompareFunc, bool)>,
) -> bool {
    let depth_pass = |t: &mut Target| match (depth, t.depth.as_deref_mut()) {
        (Some((func, write)), Some(db)) => {
            let pass = func.test(z, db[idx]);
            if pass && write {
                db[idx] = z;
            }
            pass
        }
        _ => true,
    };
    let Some(s) = stencil else {
        return depth_pass(t);
    };
    let Some(old) = t.stencil.as_deref().map(|sb| sb[idx]) else {
        return depth_pass(t);
    };
    let write = |t: &mut Target, op: StencilOp| {
        let new = op.apply(old, s.reference);
        if let Some(sb) = t.stencil.as_deref_mut() {
            sb[idx] = (old & !s.write_mask) | (new & s.write_mask);
        }
    };
    if !s.func.test(s.reference & s.value_mask, old & s.value_mask) {
        write(t, s.fail);
        return false;
    }
    if !depth_pass(t) {
        write(t, s.depth_fail);
        return false;
    }
    write(t, s.depth_pass);
    true
}

/// Blending (GL 2.1 §4.1.8) or the logic operation (§4.1.10) in the buffer's precision, the
/// colour mask (§4.2.2) and the write of colour `c` (clamped already for RGBA8) at pixel
/// index `idx`. A logic operation replaces blending on an RGBA8 buffer and does nothing on a
/// float one (llvmpipe's lp_bld_blend_aos.c).
#[inline]
pub fn write_color(
    t: &mut Target,
    idx: usize,
    c: [f32; 4],
    blend: Option<&Blend>,
    logic: Option<LogicOp>,
    m: [bool; 4],
) {
    match &mut t.color {
        ColorRows::Rgba8(v) if blend.is_none() && logic.is_none() && m == [true; 4] => {
            v[idx] = c.map(float_to_unorm8);
        }
        ColorRows::Rgba8(v) => {
            let src = c.map(float_to_unorm8);
            let out = match (logic, blend) {
                (Some(op), _) => src_logic(op, src, v[idx]),
                (None, Some(b)) => blend_unorm8(src, v[idx], b),
                (None, None) => src,
            };
            let p = &mut v[idx];
            for k in 0..4 {
                if m[k] {
                    p[k] = out[k];
                }
            }
        }
        ColorRows::RgbaF32(v) => {
            let out = match (logic, blend) {
                (None, Some(b)) => blend_f32(c, v[idx], b),
                _ => c,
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

/// The logic operation `op` on each byte of source `s` and destination `d` (table 4.3).
#[inline]
fn src_logic(op: LogicOp, s: [u8; 4], d: [u8; 4]) -> [u8; 4] {
    std::array::from_fn(|k| op.apply(s[k], d[k]))
}

impl LogicOp {
    /// `s op d` bitwise (GL 2.1 table 4.3).
    #[inline]
    pub fn apply(self, s: u8, d: u8) -> u8 {
        match self {
            LogicOp::Clear => 0,
            LogicOp::And => s & d,
            LogicOp::AndReverse => s & !d,
            LogicOp::Copy => s,
            LogicOp::AndInverted => !s & d,
            LogicOp::Noop => d,
            LogicOp::Xor => s ^ d,
            LogicOp::Or => s | d,
            LogicOp::Nor => !(s | d),
            LogicOp::Equiv => !(s ^ d),
            LogicOp::Invert => !d,
            LogicOp::OrReverse => s | !d,
            LogicOp::CopyInverted => !s,
            LogicOp::OrInverted => !s | d,
            LogicOp::Nand => !(s & d),
            LogicOp::Set => 0xFF,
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
/// precision: the source is first converted with lrintf(c·255), factors are 8-bit (the
/// constant colour converted the same way, clamped), products use [`mul_unorm8`], the
/// additive equations saturate and MIN / MAX take the unweighted colours.
#[inline]
fn blend_unorm8(s: [u8; 4], d: [u8; 4], b: &Blend) -> [u8; 4] {
    let cc = b.color.map(float_to_unorm8);
    let f = unorm8_factor(b.src_rgb, s, d, cc);
    let g = unorm8_factor(b.dst_rgb, s, d, cc);
    let fa = unorm8_factor(b.src_alpha, s, d, cc)[3];
    let ga = unorm8_factor(b.dst_alpha, s, d, cc)[3];
    let mut out = [0u8; 4];
    for k in 0..4 {
        let (sf, df, eq) = if k == 3 {
            (fa, ga, b.eq_alpha)
        } else {
            (f[k], g[k], b.eq_rgb)
        };
        let (st, dt) = (mul_unorm8(s[k], sf), mul_unorm8(d[k], df));
        out[k] = match eq {
            BlendEquation::Add => (st + dt).min(255) as u8,
            BlendEquation::Subtract => st.saturating_sub(dt) as u8,
            BlendEquation::ReverseSubtract => dt.saturating_sub(st) as u8,
            BlendEquation::Min => s[k].min(d[k]),
            BlendEquation::Max => s[k].max(d[k]),
        };
    }
    out
}

/// The four 8-bit factors of `fac` (GL 2.1 table 4.2) for source `s`, destination `d` and
/// constant colour `c`.
#[inline]
fn unorm8_factor(fac: BlendFactor, s: [u8; 4], d: [u8; 4], c: [u8; 4]) -> [u8; 4] {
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
        BlendFactor::ConstantColor => c,
        BlendFactor::OneMinusConstantColor => c.map(|v| 255 - v),
        BlendFactor::ConstantAlpha => [c[3]; 4],
        BlendFactor::OneMinusConstantAlpha => [255 - c[3]; 4],
    }
}

/// Blending into a float buffer, in f32.
fn blend_f32(s: [f32; 4], d: [f32; 4], b: &Blend) -> [f32; 4] {
    let c = b.color;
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
            BlendFactor::ConstantColor => c[k],
            BlendFactor::OneMinusConstantColor => 1.0 - c[k],
            BlendFactor::ConstantAlpha => c[3],
            BlendFactor::OneMinusConstantAlpha => 1.0 - c[3],
        }
    };
    let mut out = [0.0f32; 4];
    for k in 0..4 {
        let (sf, df, eq) = if k == 3 {
            (b.src_alpha, b.dst_alpha, b.eq_alpha)
        } else {
            (b.src_rgb, b.dst_rgb, b.eq_rgb)
        };
        out[k] = match eq {
            BlendEquation::Add => s[k] * f(sf, k) + d[k] * f(df, k),
            BlendEquation::Subtract => s[k] * f(sf, k) - d[k] * f(df, k),
            BlendEquation::ReverseSubtract => d[k] * f(df, k) - s[k] * f(sf, k),
            BlendEquation::Min => s[k].min(d[k]),
            BlendEquation::Max => s[k].max(d[k]),
        };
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
            ConstantColor,
            OneMinusConstantColor,
            ConstantAlpha,
            OneMinusConstantAlpha,
        ];
        // Table 4.2, channel by channel.
        let c = [51u8, 128, 0, 254];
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
                ConstantColor => c[k],
                OneMinusConstantColor => 255 - c[k],
                ConstantAlpha => c[3],
                OneMinusConstantAlpha => 255 - c[3],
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
                    let b = Blend {
                        color: [0.2, 128.0 / 255.0, -0.5, 0.998],
                        ..Blend::func(sf, df)
                    };
                    let got = blend_unorm8(s, d, &b);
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
    fn lane_depth_tests_match_the_scalar_ones() {
        use CompareFunc::*;
        let vals = [0i32, 1, 2, 0x7f_ffff, 0xff_ffff, 0x80_0000, 5, 5];
        let z = I32x8::new(vals);
        let d = I32x8::new([1, 1, 1, 0xff_ffff, 0xff_ffff, 0, 4, 5]);
        for f in [
            Never, Less, Equal, Lequal, Greater, Notequal, Gequal, Always,
        ] {
            let (zs, ds, got) = (z.to_array(), d.to_array(), f.test_x8(z, d).to_array());
            for l in 0..8 {
                assert_eq!(got[l] != 0, f.test(zs[l], ds[l]), "{f:?} lane {l}");
            }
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
