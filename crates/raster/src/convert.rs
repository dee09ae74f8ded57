//! Numeric rules shared by every stage: llvmpipe's fused multiply-add, round-half-even, and the
//! float → unorm conversions of colours and depths (mesa-behaviour.md §3). Each conversion is
//! written once in scalar form, with its vector form beside it.

use crate::wide::{F32x8, I32x8};

/// `a·b + c` with a single rounding (IEEE fused multiply-add) in f32, as llvmpipe's
/// `lp_build_fmuladd` computes it on an FMA CPU. With the `fma` target feature this is the
/// hardware instruction; otherwise an exact emulation without a libm call: the product is
/// exact in f64 and the f64 sum is rounded once more to f32, which is the correctly rounded
/// result unless the sum lands exactly on an f32 rounding midpoint; then the sum's exact error
/// (TwoSum) decides the direction.
#[inline]
pub fn fma_f32(a: f32, b: f32, c: f32) -> f32 {
    #[cfg(target_feature = "fma")]
    {
        a.mul_add(b, c)
    }
    #[cfg(not(target_feature = "fma"))]
    {
        fma_f32_product(a as f64 * b as f64, c)
    }
}

/// [`fma_f32`] given the exact f64 product `p = a·b` of two f32 values (so that a product
/// shared by many evaluations, e.g. a plane's y term along a row, is computed once).
#[inline]
pub fn fma_f32_product(p: f64, c: f32) -> f32 {
    let cd = c as f64;
    let s = p + cd;
    let bits = s.to_bits();
    if bits & 0x1FFF_FFFF == 0x1000_0000 {
        let bb = s - p;
        let e = (p - (s - bb)) + (cd - bb);
        if e != 0.0 {
            let t = if (e > 0.0) == (s > 0.0) {
                bits + 1
            } else {
                bits - 1
            };
            return f64::from_bits(t) as f32;
        }
    }
    s as f32
}

/// 1.5·2^52: adding it in f64 rounds a value below 2^51 once to an integer (default rounding
/// mode: half to even), which then sits in the low bits of the sum's representation.
const MAGIC: f64 = 6_755_399_441_055_744.0;

/// Round half to even of an f32 whose magnitude is below 2^51, without a libm call.
#[inline]
pub fn rne(x: f32) -> f32 {
    ((x as f64 + MAGIC) - MAGIC) as f32
}

/// `rne(x) as u32` for 0 ≤ x < 2^31 (or −0).
#[inline]
fn rne_u32(x: f32) -> u32 {
    (x as f64 + MAGIC).to_bits() as u32
}

/// `rne(clamp01(v)·scale)` with NaN → 0, for `scale` ≤ 2^24: llvmpipe's conversion of a
/// fragment colour to unorm8 (`scale` 255) and of a window depth to a depth buffer of up to
/// 24 bits (`scale` 2^bits − 1), both in f32 (mesa-behaviour.md §3).
#[inline(always)]
pub fn unorm(v: f32, scale: f32) -> u32 {
    let c = if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) };
    rne_u32(c * scale)
}

/// [`unorm`] per lane.
#[inline(always)]
pub fn unorm_x8(v: F32x8, scale: f32) -> I32x8 {
    // max returns its second operand when either is NaN: NaN → 0.
    let c = v.max(F32x8::zero()).min(F32x8::splat(1.0));
    (c * F32x8::splat(scale)).round_i32()
}

/// Float → unorm8 at the colour-buffer write: [`unorm`] with scale 255.
#[inline]
pub fn float_to_unorm8(c: f32) -> u8 {
    unorm(c, 255.0) as u8
}

/// An unclamped RGBA colour as packed RGBA8 (R in the low byte): [`float_to_unorm8`] per
/// channel.
#[inline]
pub fn pack_rgba8(c: [f32; 4]) -> u32 {
    let u = |v: f32| unorm(v, 255.0);
    u(c[0]) | u(c[1]) << 8 | u(c[2]) << 16 | u(c[3]) << 24
}

/// [`pack_rgba8`] per lane, from channel-major lanes. With the clamp moved after the rounding:
/// rne(c·255) saturated to 0..=255 equals rne(clamp01(c)·255) (the product of a clamped c is
/// the clamped product, and rounding is monotonic), so the packs' saturation clamps. min
/// returns its second operand when either is NaN: NaN stays NaN, converts to i32::MIN and
/// saturates to 0 ([`unorm`]'s NaN → 0); values above 256 (beyond i32 too) become 256 → 255.
#[inline(always)]
pub fn pack_rgba8_x8(r: F32x8, g: F32x8, b: F32x8, a: F32x8) -> I32x8 {
    let q = |c: F32x8| F32x8::splat(256.0).min(c * F32x8::splat(255.0)).round_i32();
    I32x8::pack_rgba8_saturated(q(r), q(g), q(b), q(a))
}

/// A fragment's window depth → the stored integer of a `bits`-bit depth buffer, as llvmpipe
/// converts it: round-half-even(z·(2^bits − 1)) in f32, z clamped to [0, 1]
/// (mesa-behaviour.md §3: 0.25 → 0x400000, 0.5 → 0x800000 for 24 bits).
#[inline]
pub fn depth_to_fixed(z: f32, bits: u32) -> u32 {
    if bits <= 24 {
        unorm(z, depth_scale(bits))
    } else {
        let z = if z.is_nan() { 0.0 } else { z.clamp(0.0, 1.0) };
        let max = ((1u64 << bits) - 1) as f32;
        (rne(z * max) as u64).min((1u64 << bits) - 1) as u32
    }
}

/// The scale of [`unorm`] for a depth buffer of `bits` ≤ 24 bits: 2^bits − 1.
#[inline]
pub fn depth_scale(bits: u32) -> f32 {
    ((1u32 << bits) - 1) as f32
}

/// The glClearDepth value → the stored integer: round-half-even(d·(2^bits − 1)) in double
/// (probe_misc: 0.3 → 5033164, 0.65 → 10905190), d clamped to [0, 1].
pub fn clear_depth_to_fixed(d: f64, bits: u32) -> u32 {
    let d = if d.is_nan() { 0.0 } else { d.clamp(0.0, 1.0) };
    let max = ((1u64 << bits) - 1) as f64;
    (d * max).round_ties_even() as u32
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fma_f32_is_correctly_rounded() {
        // Against the hardware/libm fused multiply-add on a deterministic pseudo-random set,
        // plus products that land on rounding midpoints.
        let mut x = 0x1234_5678u32;
        let mut next = || {
            x ^= x << 13;
            x ^= x >> 17;
            x ^= x << 5;
            f32::from_bits((x & 0x807f_ffff) | ((x % 40 + 107) << 23))
        };
        for _ in 0..200_000 {
            let (a, b, c) = (next(), next(), next());
            assert_eq!(
                fma_f32(a, b, c).to_bits(),
                a.mul_add(b, c).to_bits(),
                "{a} {b} {c}"
            );
        }
        let e = f32::EPSILON;
        for (a, b, c) in [
            (1.0 + e, 1.0 - e, -1.0),
            (1.0 + e, 1.0 + e, 0.5 * e),
            (3.0, 1.0 + e, -3.0),
        ] {
            assert_eq!(fma_f32(a, b, c).to_bits(), a.mul_add(b, c).to_bits());
        }
    }

    #[test]
    fn rne_matches_round_ties_even() {
        let mut x = -70000.0f32;
        while x < 70000.0 {
            assert_eq!(rne(x), x.round_ties_even(), "{x}");
            x += 0.125 + x.abs() * 1e-4;
        }
        for x in [
            0.5f32, 1.5, 2.5, -0.5, -2.5, 8388607.5, 16777215.0, 4194302.5, 1e9, -1e9,
        ] {
            assert_eq!(rne(x), x.round_ties_even(), "{x}");
        }
    }

    #[test]
    fn unorm_conversions_match_rne() {
        let mut x = 0x1357_9bdfu32;
        for i in 0..400_000u32 {
            x ^= x << 13;
            x ^= x >> 17;
            x ^= x << 5;
            // Values around [0, 1], plus exact midpoints k/255 ± half steps.
            let z = if i % 2 == 0 {
                (x as f32 / u32::MAX as f32) * 1.2 - 0.1
            } else {
                ((x % 512) as f32 + 0.5) / 510.0
            };
            let c = if z.is_nan() { 0.0 } else { z.clamp(0.0, 1.0) };
            assert_eq!(float_to_unorm8(z), rne(c * 255.0) as u8, "{z}");
            for bits in [16u32, 24, 32] {
                let max = ((1u64 << bits) - 1) as f32;
                let want = (rne(c * max) as u64).min((1u64 << bits) - 1) as u32;
                assert_eq!(depth_to_fixed(z, bits), want, "{z} {bits}");
            }
        }
        assert_eq!(float_to_unorm8(f32::NAN), 0);
        assert_eq!(float_to_unorm8(-0.0), 0);
        assert_eq!(depth_to_fixed(1.0, 24), 0xff_ffff);
        assert_eq!(depth_to_fixed(0.5, 24), 0x80_0000);
    }

    /// The vector forms against the scalar ones on the values where they could part: NaN,
    /// infinities, beyond i32 after scaling, just outside 0..1, and every rounding tie.
    #[test]
    fn vector_conversions_match_the_scalar_ones() {
        let mut values = vec![
            f32::NAN,
            -f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::MAX,
            -f32::MAX,
            1.0e10,
            -1.0e10,
            3.0e7,
            257.0 / 255.0,
            1.0,
            1.0 + f32::EPSILON,
            1.0 - f32::EPSILON / 2.0,
            0.0,
            -0.0,
            -f32::MIN_POSITIVE,
            f32::MIN_POSITIVE,
            -0.5 / 255.0,
        ];
        for k in 0..=256 {
            let t = (k as f32 + 0.5) / 255.0;
            values.extend([
                t,
                f32::from_bits(t.to_bits() - 1),
                f32::from_bits(t.to_bits() + 1),
            ]);
            values.push(k as f32 / 255.0);
        }
        for chunk in values.chunks(8) {
            let mut lanes = [0.5f32; 8];
            lanes[..chunk.len()].copy_from_slice(chunk);
            let rotate = |s: usize| std::array::from_fn::<f32, 8, _>(|l| lanes[(l + s) % 8]);
            let ch = [rotate(0), rotate(3), rotate(5), rotate(6)];
            let v = |a: &[f32; 8]| F32x8::load(a);
            let packed = pack_rgba8_x8(v(&ch[0]), v(&ch[1]), v(&ch[2]), v(&ch[3])).to_array();
            for bits in [8u32, 16, 24] {
                let scale = depth_scale(bits);
                let got = unorm_x8(v(&ch[0]), scale).to_array();
                for l in 0..8 {
                    assert_eq!(got[l] as u32, unorm(ch[0][l], scale), "unorm {}", ch[0][l]);
                }
            }
            for l in 0..8 {
                let want = pack_rgba8([ch[0][l], ch[1][l], ch[2][l], ch[3][l]]);
                assert_eq!(packed[l] as u32, want, "lane {l}: {:?}", ch.map(|c| c[l]));
            }
        }
    }
}
