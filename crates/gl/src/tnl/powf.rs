//! `powf` for the lighting equation's specular and spot terms (§2.14.1), computed inline (no
//! call into the C library per lit vertex and light): the algorithm of glibc's `powf` (ARM
//! optimized-routines, MIT: `log2` from a 16-entry table and a degree-5 polynomial in double, `exp2` from a
//! 32-entry table and a degree-3 polynomial), with the fused multiply-adds of glibc's FMA
//! build (`__powf_fma`, the one x86-64 CPUs with FMA run). Inputs outside its fast path
//! (x not a positive normal number, y zero or not finite, y·log2 x ≥ 126 or between −150
//! and −149) go to the C library's `powf`. Test: `matches_the_c_library` (bit for bit over
//! millions of inputs).

/// `log2` table: (1/c, log2 c) for the 16 sub-intervals of the mantissa (glibc 2.36
/// `__powf_log2_data.tab`, read from libm.so).
const LOG2_TAB: [(f64, f64); 16] = [
    (
        f64::from_bits(0x3ff661ec79f8f3be),
        f64::from_bits(0xbfdefec65b963019),
    ),
    (
        f64::from_bits(0x3ff571ed4aaf883d),
        f64::from_bits(0xbfdb0b6832d4fca4),
    ),
    (
        f64::from_bits(0x3ff49539f0f010b0),
        f64::from_bits(0xbfd7418b0a1fb77b),
    ),
    (
        f64::from_bits(0x3ff3c995b0b80385),
        f64::from_bits(0xbfd39de91a6dcf7b),
    ),
    (
        f64::from_bits(0x3ff30d190c8864a5),
        f64::from_bits(0xbfd01d9bf3f2b631),
    ),
    (
        f64::from_bits(0x3ff25e227b0b8ea0),
        f64::from_bits(0xbfc97c1d1b3b7af0),
    ),
    (
        f64::from_bits(0x3ff1bb4a4a1a343f),
        f64::from_bits(0xbfc2f9e393af3c9f),
    ),
    (
        f64::from_bits(0x3ff12358f08ae5ba),
        f64::from_bits(0xbfb960cbbf788d5c),
    ),
    (
        f64::from_bits(0x3ff0953f419900a7),
        f64::from_bits(0xbfaa6f9db6475fce),
    ),
    (
        f64::from_bits(0x3ff0000000000000),
        f64::from_bits(0x0000000000000000),
    ),
    (
        f64::from_bits(0x3fee608cfd9a47ac),
        f64::from_bits(0x3fb338ca9f24f53d),
    ),
    (
        f64::from_bits(0x3feca4b31f026aa0),
        f64::from_bits(0x3fc476a9543891ba),
    ),
    (
        f64::from_bits(0x3feb2036576afce6),
        f64::from_bits(0x3fce840b4ac4e4d2),
    ),
    (
        f64::from_bits(0x3fe9c2d163a1aa2d),
        f64::from_bits(0x3fd40645f0c6651c),
    ),
    (
        f64::from_bits(0x3fe886e6037841ed),
        f64::from_bits(0x3fd88e9c2c1b9ff8),
    ),
    (
        f64::from_bits(0x3fe767dcf5534862),
        f64::from_bits(0x3fdce0a44eb17bcc),
    ),
];

/// `log2` polynomial (`__powf_log2_data.poly`).
const LOG2_POLY: [f64; 5] = [
    f64::from_bits(0x3fd27616c9496e0b),
    f64::from_bits(0xbfd71969a075c67a),
    f64::from_bits(0x3fdec70a6ca7badd),
    f64::from_bits(0xbfe7154748bef6c8),
    f64::from_bits(0x3ff71547652ab82b),
];

/// `exp2` table: 2^(i/32) with the exponent bits adjusted (`__exp2f_data.tab`).
const EXP2_TAB: [u64; 32] = [
    0x3ff0000000000000,
    0x3fefd9b0d3158574,
    0x3fefb5586cf9890f,
    0x3fef9301d0125b51,
    0x3fef72b83c7d517b,
    0x3fef54873168b9aa,
    0x3fef387a6e756238,
    0x3fef1e9df51fdee1,
    0x3fef06fe0a31b715,
    0x3feef1a7373aa9cb,
    0x3feedea64c123422,
    0x3feece086061892d,
    0x3feebfdad5362a27,
    0x3feeb42b569d4f82,
    0x3feeab07dd485429,
    0x3feea47eb03a5585,
    0x3feea09e667f3bcd,
    0x3fee9f75e8ec5f74,
    0x3feea11473eb0187,
    0x3feea589994cce13,
    0x3feeace5422aa0db,
    0x3feeb737b0cdc5e5,
    0x3feec49182a3f090,
    0x3feed503b23e255d,
    0x3feee89f995ad3ad,
    0x3feeff76f2fb5e47,
    0x3fef199bdd85529c,
    0x3fef3720dcef9069,
    0x3fef5818dcfba487,
    0x3fef7c97337b9b5f,
    0x3fefa4afa2a490da,
    0x3fefd0765b6e4540,
];

/// 0x1.8p52 / 32: adding it rounds to a multiple of 1/32 (`__exp2f_data.shift_scaled`).
const EXP2_SHIFT: f64 = f64::from_bits(0x42e8000000000000);

/// `exp2` polynomial (`__exp2f_data.poly`).
const EXP2_POLY: [f64; 3] = [
    f64::from_bits(0x3fac6af84b912394),
    f64::from_bits(0x3fcebfce50fac4f3),
    f64::from_bits(0x3fe62e42ff0c52d6),
];

/// `x^y` on the fast path, or None when the inputs leave it (then `powf` decides).
#[inline(always)]
pub(crate) fn fast(x: f32, y: f32) -> Option<f32> {
    let (ix, iy) = (x.to_bits(), y.to_bits());
    // x a positive normal number; y neither zero nor infinite nor NaN.
    let inputs = ix.wrapping_sub(0x0080_0000) < 0x7f80_0000 - 0x0080_0000
        && iy.wrapping_mul(2).wrapping_sub(1) < 0xff00_0000 - 1;
    // log2(x): x = 2^k z, log2 x = k + log2 c + log2(z/c).
    let tmp = ix.wrapping_sub(0x3f33_0000);
    let (invc, logc) = LOG2_TAB[((tmp >> 19) & 15) as usize];
    let top = tmp & 0xff80_0000;
    let z = f32::from_bits(ix.wrapping_sub(top)) as f64;
    let k = (top as i32 >> 23) as f64;
    let a = &LOG2_POLY;
    let r = z.mul_add(invc, -1.0);
    let y0 = logc + k;
    let r2 = r * r;
    let p0 = a[0].mul_add(r, a[1]);
    let p1 = a[2].mul_add(r, a[3]);
    let r4 = r2 * r2;
    let q = a[4].mul_add(r, y0);
    let q = p1.mul_add(r2, q);
    let logx = p0.mul_add(r4, q);
    let ylogx = y as f64 * logx;
    // |y·log2 x| < 126 (glibc's test on the top bits), or −149 ≤ y·log2 x < 0 (subnormal
    // results, computed the same way); at most −150 the result is 0 (__math_uflowf).
    let range = (ylogx.to_bits() >> 47) & 0xffff <= 0x80be || (-149.0..0.0).contains(&ylogx);
    if ylogx <= -150.0 {
        return inputs.then_some(0.0);
    }
    // exp2(ylogx) = 2^(k/32) · 2^r.
    let kd = ylogx + EXP2_SHIFT;
    let ki = kd.to_bits();
    let r = ylogx - (kd - EXP2_SHIFT);
    let t = EXP2_TAB[(ki & 31) as usize].wrapping_add(ki << 47);
    let s = f64::from_bits(t);
    let c = &EXP2_POLY;
    let z = c[0].mul_add(r, c[1]);
    let r2 = r * r;
    let e = c[2].mul_add(r, 1.0);
    let e = z.mul_add(r2, e);
    (inputs && range).then_some((e * s) as f32)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Bit-identical to the C library's powf (glibc's FMA build on x86-64) wherever the fast
    /// path answers: random bases over every binade and exponents up to 128 (the lighting
    /// range), plus edge values.
    #[test]
    fn matches_the_c_library() {
        let mut s = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            s
        };
        let edges = [
            0.0f32,
            -0.0,
            1.0,
            -1.0,
            0.5,
            2.0,
            f32::MIN_POSITIVE,
            1e-40,
            f32::MAX,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
            128.0,
            0.999_999_94,
            1.000_000_1,
        ];
        let mut checked = 0;
        let mut fast_hits = 0;
        let mut check = |x: f32, y: f32| {
            let want = x.powf(y);
            if let Some(v) = fast(x, y) {
                assert_eq!(v.to_bits(), want.to_bits(), "powf({x:e}, {y:e})");
                fast_hits += 1;
            }
            checked += 1;
        };
        for &x in &edges {
            for &y in &edges {
                check(x, y);
            }
        }
        for _ in 0..2_000_000 {
            let r = next();
            // Bases: a random float from (0, 1] (the lighting dot products), or any bits.
            let x = if r & 1 == 0 {
                ((r >> 8) as u32 >> 8) as f32 / (1u32 << 24) as f32
            } else {
                f32::from_bits((r >> 16) as u32)
            };
            let y = match (r >> 1) & 3 {
                0 => ((r >> 40) & 0xffff) as f32 / 512.0,
                1 => ((r >> 40) & 127) as f32,
                2 => f32::from_bits((r >> 48) as u32 | 0x3c00_0000),
                _ => f32::from_bits((r >> 8) as u32),
            };
            check(x, y);
        }
        assert!(
            fast_hits > checked / 3,
            "{fast_hits} of {checked} on the fast path"
        );
    }
}
