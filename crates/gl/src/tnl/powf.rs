//! `powf` for the lighting equation's specular and spot terms (§2.14.1), eight at a time
//! ([`fast8`]) instead of a call into the C library per lit vertex and light: the algorithm of
//! glibc's `powf` (ARM optimized-routines, MIT: `log2` from a 16-entry table and a degree-5
//! polynomial in double, `exp2` from a 32-entry table and a degree-3 polynomial), with the
//! fused multiply-adds of glibc's FMA build (`__powf_fma`, the one x86-64 CPUs with FMA run).
//! Inputs outside its fast path (x not a positive normal number, y not finite, y·log2 x ≥ 126
//! or between −150 and −149) go to the C library's `powf`. Test: `matches_the_c_library` (bit
//! for bit over millions of inputs).

use std::arch::x86_64::*;

/// `log2` table, the 1/c of the 16 sub-intervals of the mantissa (glibc 2.36
/// `__powf_log2_data.tab`'s first column, read from libm.so; gathered by [`fast8`]).
const LOG2_INVC: [f64; 16] = [
    f64::from_bits(0x3ff661ec79f8f3be),
    f64::from_bits(0x3ff571ed4aaf883d),
    f64::from_bits(0x3ff49539f0f010b0),
    f64::from_bits(0x3ff3c995b0b80385),
    f64::from_bits(0x3ff30d190c8864a5),
    f64::from_bits(0x3ff25e227b0b8ea0),
    f64::from_bits(0x3ff1bb4a4a1a343f),
    f64::from_bits(0x3ff12358f08ae5ba),
    f64::from_bits(0x3ff0953f419900a7),
    f64::from_bits(0x3ff0000000000000),
    f64::from_bits(0x3fee608cfd9a47ac),
    f64::from_bits(0x3feca4b31f026aa0),
    f64::from_bits(0x3feb2036576afce6),
    f64::from_bits(0x3fe9c2d163a1aa2d),
    f64::from_bits(0x3fe886e6037841ed),
    f64::from_bits(0x3fe767dcf5534862),
];

/// `log2` table, the log2 c of the same sub-intervals (its second column).
const LOG2_LOGC: [f64; 16] = [
    f64::from_bits(0xbfdefec65b963019),
    f64::from_bits(0xbfdb0b6832d4fca4),
    f64::from_bits(0xbfd7418b0a1fb77b),
    f64::from_bits(0xbfd39de91a6dcf7b),
    f64::from_bits(0xbfd01d9bf3f2b631),
    f64::from_bits(0xbfc97c1d1b3b7af0),
    f64::from_bits(0xbfc2f9e393af3c9f),
    f64::from_bits(0xbfb960cbbf788d5c),
    f64::from_bits(0xbfaa6f9db6475fce),
    f64::from_bits(0x0000000000000000),
    f64::from_bits(0x3fb338ca9f24f53d),
    f64::from_bits(0x3fc476a9543891ba),
    f64::from_bits(0x3fce840b4ac4e4d2),
    f64::from_bits(0x3fd40645f0c6651c),
    f64::from_bits(0x3fd88e9c2c1b9ff8),
    f64::from_bits(0x3fdce0a44eb17bcc),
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

/// Four lanes of glibc's `powf` core in double: `y·log2 x` and `2^(y·log2 x)`, from the
/// 32-bit lanes' `z` (mantissa in [0.7, 1.4)), `k` (exponent), table index `i` and `y`.
#[inline]
#[target_feature(enable = "avx2,fma")]
fn core4(z: __m128, k: __m128i, i: __m128i, y: __m128) -> (__m256d, __m256d) {
    let set = _mm256_set1_pd;
    let a = &LOG2_POLY;
    // SAFETY: every index is in 0..16 (masked by the caller), the length of both tables.
    let (invc, logc) = unsafe {
        (
            _mm256_i32gather_pd::<8>(LOG2_INVC.as_ptr(), i),
            _mm256_i32gather_pd::<8>(LOG2_LOGC.as_ptr(), i),
        )
    };
    // log2(x): x = 2^k z, log2 x = k + log2 c + log2(z/c).
    let r = _mm256_fmadd_pd(_mm256_cvtps_pd(z), invc, set(-1.0));
    let y0 = _mm256_add_pd(logc, _mm256_cvtepi32_pd(k));
    let r2 = _mm256_mul_pd(r, r);
    let p0 = _mm256_fmadd_pd(set(a[0]), r, set(a[1]));
    let p1 = _mm256_fmadd_pd(set(a[2]), r, set(a[3]));
    let r4 = _mm256_mul_pd(r2, r2);
    let q = _mm256_fmadd_pd(set(a[4]), r, y0);
    let q = _mm256_fmadd_pd(p1, r2, q);
    let logx = _mm256_fmadd_pd(p0, r4, q);
    let ylogx = _mm256_mul_pd(_mm256_cvtps_pd(y), logx);
    // exp2(ylogx) = 2^(k/32) · 2^r.
    let kd = _mm256_add_pd(ylogx, set(EXP2_SHIFT));
    let ki = _mm256_castpd_si256(kd);
    let r = _mm256_sub_pd(ylogx, _mm256_sub_pd(kd, set(EXP2_SHIFT)));
    let j = _mm256_and_si256(ki, _mm256_set1_epi64x(31));
    // SAFETY: every index is in 0..32 (masked above), the table's length.
    let t = unsafe { _mm256_i64gather_epi64::<8>(EXP2_TAB.as_ptr().cast(), j) };
    let s = _mm256_castsi256_pd(_mm256_add_epi64(t, _mm256_slli_epi64::<47>(ki)));
    let c = &EXP2_POLY;
    let z = _mm256_fmadd_pd(set(c[0]), r, set(c[1]));
    let r2 = _mm256_mul_pd(r, r);
    let e = _mm256_fmadd_pd(set(c[2]), r, set(1.0));
    let e = _mm256_fmadd_pd(z, r2, e);
    (ylogx, _mm256_mul_pd(e, s))
}

/// The mask of the lanes of four doubles where glibc's result is the computed one: |y·log2
/// x| < 126 (glibc's test on the top bits) or −149 ≤ y·log2 x < 0 (subnormal results,
/// computed the same way); and where it is 0 (y·log2 x ≤ −150, __math_uflowf).
#[inline]
#[target_feature(enable = "avx2,fma")]
fn range4(ylogx: __m256d) -> (u8, u8) {
    let top = _mm256_and_si256(
        _mm256_srli_epi64::<47>(_mm256_castpd_si256(ylogx)),
        _mm256_set1_epi64x(0xffff),
    );
    let big = _mm256_cmpgt_epi64(top, _mm256_set1_epi64x(0x80be));
    let sub = _mm256_and_pd(
        _mm256_cmp_pd::<_CMP_LT_OQ>(ylogx, _mm256_setzero_pd()),
        _mm256_cmp_pd::<_CMP_GE_OQ>(ylogx, _mm256_set1_pd(-149.0)),
    );
    let under = _mm256_cmp_pd::<_CMP_LE_OQ>(ylogx, _mm256_set1_pd(-150.0));
    let computed =
        !_mm256_movemask_pd(_mm256_castsi256_pd(big)) as u8 & 0xf | _mm256_movemask_pd(sub) as u8;
    (computed, _mm256_movemask_pd(under) as u8)
}

/// `x^y` for eight inputs at once on glibc's fast path, and a mask of the lanes it answers
/// (bit k: lane k); the caller sends the others to `powf`. Besides glibc's fast path, y = ±0
/// with x a positive normal number gives 1 here (glibc's answer for any x).
#[target_feature(enable = "avx2,fma")]
pub(crate) fn fast8(x: __m256, y: __m256) -> (__m256, u8) {
    let ix = _mm256_castps_si256(x);
    let iy = _mm256_castps_si256(y);
    let tmp = _mm256_sub_epi32(ix, _mm256_set1_epi32(0x3f33_0000));
    let i = _mm256_and_si256(_mm256_srli_epi32::<19>(tmp), _mm256_set1_epi32(15));
    let top = _mm256_and_si256(tmp, _mm256_set1_epi32(0xff80_0000u32 as i32));
    let z = _mm256_castsi256_ps(_mm256_sub_epi32(ix, top));
    let k = _mm256_srai_epi32::<23>(top);
    let lo = core4(
        _mm256_castps256_ps128(z),
        _mm256_castsi256_si128(k),
        _mm256_castsi256_si128(i),
        _mm256_castps256_ps128(y),
    );
    let hi = core4(
        _mm256_extractf128_ps::<1>(z),
        _mm256_extracti128_si256::<1>(k),
        _mm256_extracti128_si256::<1>(i),
        _mm256_extractf128_ps::<1>(y),
    );
    let (computed_lo, under_lo) = range4(lo.0);
    let (computed_hi, under_hi) = range4(hi.0);
    let computed = computed_lo | computed_hi << 4;
    let under = under_lo | under_hi << 4;
    let v = _mm256_set_m128(_mm256_cvtpd_ps(hi.1), _mm256_cvtpd_ps(lo.1));
    // Unsigned compares as signed ones with the sign bits flipped.
    let flip = |v: __m256i| _mm256_xor_si256(v, _mm256_set1_epi32(i32::MIN));
    let below = |a: __m256i, b: u32| _mm256_cmpgt_epi32(flip(_mm256_set1_epi32(b as i32)), flip(a));
    // x a positive normal number; y zero, or neither infinite nor NaN.
    let x_normal = below(
        _mm256_sub_epi32(ix, _mm256_set1_epi32(0x0080_0000)),
        0x7f80_0000 - 0x0080_0000,
    );
    let y2 = _mm256_add_epi32(iy, iy);
    let y_zero = _mm256_cmpeq_epi32(y2, _mm256_setzero_si256());
    let y_finite = below(_mm256_sub_epi32(y2, _mm256_set1_epi32(1)), 0xff00_0000 - 1);
    let bits = |m: __m256i| _mm256_movemask_ps(_mm256_castsi256_ps(m)) as u8;
    let ok = bits(x_normal) & (bits(y_zero) | (bits(y_finite) & (computed | under)));
    // 1 for y = ±0, 0 below −150, else the computed value.
    let lane_bits = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
    let lanes_of = |b: u8| {
        let set = _mm256_and_si256(_mm256_set1_epi32(b as i32), lane_bits);
        _mm256_castsi256_ps(_mm256_cmpeq_epi32(set, lane_bits))
    };
    let v = _mm256_andnot_ps(lanes_of(under), v);
    let v = _mm256_blendv_ps(v, _mm256_set1_ps(1.0), _mm256_castsi256_ps(y_zero));
    (v, ok)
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
        // Each input in lane `lane`, the other lanes holding other inputs.
        let mut check = |x: f32, y: f32, lane: usize| {
            let mut xs = [x, 0.5, 1e-3, x, f32::NAN, 0.25, x, 2.0];
            let mut ys = [y, 3.0, y, 128.0, 1.0, y, 0.5, y];
            xs.swap(0, lane);
            ys.swap(0, lane);
            // SAFETY: this module is compiled only when the build enables avx2 and fma.
            let (v, ok) = unsafe {
                fast8(
                    std::mem::transmute::<[f32; 8], __m256>(xs),
                    std::mem::transmute::<[f32; 8], __m256>(ys),
                )
            };
            // SAFETY: same size, every bit pattern valid.
            let v = unsafe { std::mem::transmute::<__m256, [f32; 8]>(v) };
            for l in 0..8 {
                if ok >> l & 1 == 1 {
                    let want = xs[l].powf(ys[l]);
                    assert_eq!(
                        v[l].to_bits(),
                        want.to_bits(),
                        "powf({:e}, {:e})",
                        xs[l],
                        ys[l]
                    );
                    fast_hits += 1;
                }
                checked += 1;
            }
        };
        for &x in &edges {
            for (l, &y) in edges.iter().enumerate() {
                check(x, y, l % 8);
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
            check(x, y, (r >> 60) as usize % 8);
        }
        assert!(
            fast_hits > checked / 3,
            "{fast_hits} of {checked} on the fast path"
        );
    }
}
