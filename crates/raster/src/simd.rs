//! The plain-span fragment kernel (RGBA8, no alpha test / stencil / blending / colour mask,
//! see `triangle::plain_spans`) on eight pixels at once with AVX2 and FMA: the depth plane,
//! the depth test and write, the perspective-correct colour planes and the unorm8
//! conversion, each lane computing exactly what the scalar path computes (same fused
//! multiply-adds, the same IEEE division, the same round-half-even), without a branch per
//! pixel. Compiled only when the build enables `avx2` and `fma` (.cargo/config.toml).
//!
//! Hot loop: the `unsafe` here are the unaligned 32-byte loads and stores of one group's
//! colour and depth values; callers call [`plain_group`] in `unsafe` because it is a
//! `#[target_feature]` function (sound: this module exists only when the build enables
//! both features).

use std::arch::x86_64::*;

use crate::CompareFunc;

/// Colour source of a group.
pub(crate) enum Colors<'a> {
    /// One packed RGBA8 value (flat shading).
    Flat(u32),
    /// Perspective planes: 1/w, then RGBA (`planes[0..4]`), optionally plus a secondary RGB
    /// added to the primary (`planes[4..7]`).
    Persp {
        w: &'a [f32; 3],
        planes: &'a [[f32; 3]],
    },
}

/// `fma(p[2], y, fma(p[1], x, p[0]))` per lane (crate::eval_plane with the FMA unit).
#[inline]
#[target_feature(enable = "avx2,fma")]
fn plane(p: &[f32; 3], xf: __m256, yf: __m256) -> __m256 {
    let inner = _mm256_fmadd_ps(_mm256_set1_ps(p[1]), xf, _mm256_set1_ps(p[0]));
    _mm256_fmadd_ps(_mm256_set1_ps(p[2]), yf, inner)
}

/// `rne(clamp01(v)·scale)`, NaN → 0, for scale ≤ 2^24 (triangle::unorm_lane per lane).
#[inline]
#[target_feature(enable = "avx2,fma")]
fn unorm(v: __m256, scale: f32) -> __m256i {
    const TWO_23: f32 = 8_388_608.0;
    // maxps returns its second operand when either is NaN: NaN → 0.
    let c = _mm256_min_ps(_mm256_max_ps(v, _mm256_setzero_ps()), _mm256_set1_ps(1.0));
    let x = _mm256_mul_ps(c, _mm256_set1_ps(scale));
    let big = _mm256_cmp_ps::<_CMP_GE_OQ>(x, _mm256_set1_ps(TWO_23));
    let t = _mm256_blendv_ps(_mm256_add_ps(x, _mm256_set1_ps(TWO_23)), x, big);
    let i = _mm256_sub_epi32(_mm256_castps_si256(t), _mm256_set1_epi32(0x4B00_0000));
    _mm256_add_epi32(
        i,
        _mm256_and_si256(_mm256_castps_si256(big), _mm256_set1_epi32(0x80_0000)),
    )
}

/// The lanes where `pass(z, stored)` holds (values below 2^31: signed compares).
#[inline]
#[target_feature(enable = "avx2,fma")]
fn depth_pass(func: CompareFunc, z: __m256i, d: __m256i) -> __m256i {
    let ones = _mm256_set1_epi32(-1);
    match func {
        CompareFunc::Never => _mm256_setzero_si256(),
        CompareFunc::Less => _mm256_cmpgt_epi32(d, z),
        CompareFunc::Lequal => _mm256_xor_si256(_mm256_cmpgt_epi32(z, d), ones),
        CompareFunc::Greater => _mm256_cmpgt_epi32(z, d),
        CompareFunc::Gequal => _mm256_xor_si256(_mm256_cmpgt_epi32(d, z), ones),
        CompareFunc::Equal => _mm256_cmpeq_epi32(z, d),
        CompareFunc::Notequal => _mm256_xor_si256(_mm256_cmpeq_epi32(z, d), ones),
        CompareFunc::Always => ones,
    }
}

/// One group of eight pixels starting at pixel `x` of y-down row `yd`; the pixels in
/// `live_x` (inclusive) are covered. `depth`: the stored values with the test function,
/// the depth scale (2^bits − 1, bits ≤ 24) and whether passing fragments write depth.
#[allow(clippy::too_many_arguments)]
#[inline]
#[target_feature(enable = "avx2,fma")]
pub(crate) fn plain_group(
    c: &mut [[u8; 4]; 8],
    depth: Option<(&mut [u32; 8], CompareFunc, f32, bool)>,
    live_x: (i32, i32),
    x: i32,
    yd: f32,
    zplane: &[f32; 3],
    colors: &Colors<'_>,
) {
    let lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    let xi = _mm256_add_epi32(_mm256_set1_epi32(x), lane);
    let xf = _mm256_cvtepi32_ps(xi);
    let yf = _mm256_set1_ps(yd);
    let mut live = _mm256_and_si256(
        _mm256_cmpgt_epi32(xi, _mm256_set1_epi32(live_x.0 - 1)),
        _mm256_cmpgt_epi32(_mm256_set1_epi32(live_x.1.saturating_add(1)), xi),
    );
    if let Some((d, func, scale, write)) = depth {
        let z = unorm(plane(zplane, xf, yf), scale);
        let dp = d.as_mut_ptr() as *mut __m256i;
        // SAFETY: `d` is 8 u32 = 32 bytes; loadu/storeu have no alignment requirement.
        let stored = unsafe { _mm256_loadu_si256(dp) };
        live = _mm256_and_si256(live, depth_pass(func, z, stored));
        if _mm256_testz_si256(live, live) != 0 {
            return;
        }
        if write {
            let nd = _mm256_blendv_epi8(stored, z, live);
            // SAFETY: as the load above.
            unsafe { _mm256_storeu_si256(dp, nd) };
        }
    } else if _mm256_testz_si256(live, live) != 0 {
        return;
    }
    let px = match colors {
        Colors::Flat(v) => _mm256_set1_epi32(*v as i32),
        Colors::Persp { w, planes } => {
            let oow = _mm256_div_ps(_mm256_set1_ps(1.0), plane(w, xf, yf));
            let ch = |k: usize| _mm256_mul_ps(plane(&planes[k], xf, yf), oow);
            let (mut r, mut g, mut b) = (ch(0), ch(1), ch(2));
            let a = ch(3);
            if planes.len() >= 7 {
                r = _mm256_add_ps(r, ch(4));
                g = _mm256_add_ps(g, ch(5));
                b = _mm256_add_ps(b, ch(6));
            }
            let (r, g, b, a) = (
                unorm(r, 255.0),
                unorm(g, 255.0),
                unorm(b, 255.0),
                unorm(a, 255.0),
            );
            _mm256_or_si256(
                _mm256_or_si256(r, _mm256_slli_epi32::<8>(g)),
                _mm256_or_si256(_mm256_slli_epi32::<16>(b), _mm256_slli_epi32::<24>(a)),
            )
        }
    };
    let cp = c.as_mut_ptr() as *mut __m256i;
    // SAFETY: `c` is 8 × 4 bytes = 32 bytes; loadu/storeu have no alignment requirement.
    let old = unsafe { _mm256_loadu_si256(cp) };
    // SAFETY: as the load above.
    unsafe { _mm256_storeu_si256(cp, _mm256_blendv_epi8(old, px, live)) };
}
