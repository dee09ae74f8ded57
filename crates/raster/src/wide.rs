//! Eight-lane vectors for the kernels that are written once over lanes (tiny-skia's `wide`):
//! AVX2 registers when the build enables AVX2 and FMA (`cfg(simd_kernel)`, set by build.rs),
//! arrays of eight scalars otherwise. Every operation gives the same bits in both forms
//! (tested here on edge values: NaN, infinities, ties, out-of-range conversions), so a kernel
//! computes the same pixels in every build.
//!
//! The operations keep x86's semantics where they differ from Rust's: `max`/`min` return the
//! second operand when either is NaN or both are equal (`maxps`), `round_i32` gives
//! `i32::MIN` for NaN and out-of-range values (`cvtps2dq`), masks are lanes of all ones or
//! all zeros and `select` reads their sign bits (`blendv`).

pub use imp::{F32x8, I32x8};

#[cfg(simd_kernel)]
use avx2 as imp;
#[cfg(not(simd_kernel))]
use scalar as imp;

/// `[f(a[0]), f(a[1]), f(a[2])]`, always inlined: `array::map` goes through `try_map`, which
/// the compiler does not always inline, and then passes vectors through memory.
#[inline(always)]
pub fn map3<T, U>(a: [T; 3], mut f: impl FnMut(T) -> U) -> [U; 3] {
    let [x, y, z] = a;
    [f(x), f(y), f(z)]
}

/// [`map3`] for four elements.
#[inline(always)]
pub fn map4<T, U>(a: [T; 4], mut f: impl FnMut(T) -> U) -> [U; 4] {
    let [x, y, z, w] = a;
    [f(x), f(y), f(z), f(w)]
}

/// Asks for the cache line holding `p` (no effect on anything but the cache, whatever the
/// address; nothing on targets without the instruction).
#[inline(always)]
pub fn prefetch<T>(p: *const T) {
    #[cfg(target_arch = "x86_64")]
    // SAFETY: prefetching has no architectural effect, whatever the address.
    unsafe {
        std::arch::x86_64::_mm_prefetch::<{ std::arch::x86_64::_MM_HINT_T0 }>(p.cast())
    };
    #[cfg(not(target_arch = "x86_64"))]
    let _ = p;
}

/// The portable form (also compiled in AVX2 builds, for the equivalence test).
#[cfg_attr(simd_kernel, allow(dead_code))]
pub mod scalar {
    use std::ops::{Add, BitAnd, BitOr, BitXor, Div, Mul, Sub};

    /// Eight f32 lanes.
    #[derive(Clone, Copy, Debug)]
    pub struct F32x8(pub [f32; 8]);

    /// Eight i32 lanes (also masks: all ones or all zeros per lane).
    #[derive(Clone, Copy, Debug, PartialEq, Eq)]
    pub struct I32x8(pub [i32; 8]);

    macro_rules! map2 {
        ($a:expr, $b:expr, |$x:ident, $y:ident| $e:expr) => {{
            let (a, b) = ($a, $b);
            std::array::from_fn(|l| {
                let ($x, $y) = (a[l], b[l]);
                $e
            })
        }};
    }

    #[inline(always)]
    fn mask(b: bool) -> i32 {
        -(b as i32)
    }

    impl F32x8 {
        #[inline(always)]
        pub fn splat(v: f32) -> Self {
            F32x8([v; 8])
        }
        #[inline(always)]
        pub fn new(v: [f32; 8]) -> Self {
            F32x8(v)
        }
        #[inline(always)]
        pub fn zero() -> Self {
            Self::splat(0.0)
        }
        #[inline(always)]
        pub fn to_array(self) -> [f32; 8] {
            self.0
        }
        #[inline(always)]
        pub fn load(a: &[f32; 8]) -> Self {
            F32x8(*a)
        }
        #[inline(always)]
        pub fn store(self, a: &mut [f32; 8]) {
            *a = self.0
        }
        #[inline(always)]
        pub fn lane0(self) -> f32 {
            self.0[0]
        }
        #[inline(always)]
        pub fn lane1(self) -> f32 {
            self.0[1]
        }
        /// `self · b + c` with one rounding.
        #[inline(always)]
        pub fn mul_add(self, b: Self, c: Self) -> Self {
            F32x8(std::array::from_fn(|l| {
                crate::convert::fma_f32(self.0[l], b.0[l], c.0[l])
            }))
        }
        #[inline(always)]
        pub fn sqrt(self) -> Self {
            F32x8(self.0.map(f32::sqrt))
        }
        /// `maxps`: `self` where `self > o`, else `o` (NaN in either gives `o`).
        #[inline(always)]
        pub fn max(self, o: Self) -> Self {
            F32x8(map2!(self.0, o.0, |a, b| if a > b { a } else { b }))
        }
        /// `minps`: `self` where `self < o`, else `o`.
        #[inline(always)]
        pub fn min(self, o: Self) -> Self {
            F32x8(map2!(self.0, o.0, |a, b| if a < b { a } else { b }))
        }
        /// Lanes where `self > o` (false for NaN).
        #[inline(always)]
        pub fn gt(self, o: Self) -> I32x8 {
            I32x8(map2!(self.0, o.0, |a, b| mask(a > b)))
        }
        /// Lanes where `self == o` (false for NaN).
        #[inline(always)]
        pub fn eq(self, o: Self) -> I32x8 {
            I32x8(map2!(self.0, o.0, |a, b| mask(a == b)))
        }
        /// Lanes where `!(self <= o)` (true for NaN).
        #[inline(always)]
        pub fn not_le(self, o: Self) -> I32x8 {
            I32x8(map2!(self.0, o.0, |a, b| mask(
                a.partial_cmp(&b).is_none_or(|o| o.is_gt())
            )))
        }
        #[inline(always)]
        pub fn to_bits(self) -> I32x8 {
            I32x8(self.0.map(|v| v.to_bits() as i32))
        }
        #[inline(always)]
        pub fn from_bits(v: I32x8) -> Self {
            F32x8(v.0.map(|b| f32::from_bits(b as u32)))
        }
        /// `cvtps2dq`: round half to even; NaN and values outside i32 give `i32::MIN`.
        #[inline(always)]
        pub fn round_i32(self) -> I32x8 {
            I32x8(self.0.map(|v| {
                let r = v.round_ties_even();
                if (-2_147_483_648.0..2_147_483_648.0).contains(&r) {
                    r as i32
                } else {
                    i32::MIN
                }
            }))
        }
        #[inline(always)]
        pub fn from_i32(v: I32x8) -> Self {
            F32x8(v.0.map(|i| i as f32))
        }
        /// `t` in the lanes whose `mask` sign bit is set, else `f`.
        #[inline(always)]
        pub fn select(mask: I32x8, t: Self, f: Self) -> Self {
            F32x8(std::array::from_fn(|l| {
                if mask.0[l] < 0 {
                    t.0[l]
                } else {
                    f.0[l]
                }
            }))
        }
        /// Lane `idx[l] & 7` of `self` in lane l.
        #[inline(always)]
        pub fn permute(self, idx: I32x8) -> Self {
            F32x8(idx.0.map(|i| self.0[(i & 7) as usize]))
        }
    }

    macro_rules! float_op {
        ($t:ident, $f:ident, $op:tt) => {
            impl $t for F32x8 {
                type Output = F32x8;
                #[inline(always)]
                fn $f(self, o: F32x8) -> F32x8 {
                    F32x8(map2!(self.0, o.0, |a, b| a $op b))
                }
            }
        };
    }
    float_op!(Add, add, +);
    float_op!(Sub, sub, -);
    float_op!(Mul, mul, *);
    float_op!(Div, div, /);

    impl I32x8 {
        #[inline(always)]
        pub fn splat(v: i32) -> Self {
            I32x8([v; 8])
        }
        #[inline(always)]
        pub fn new(v: [i32; 8]) -> Self {
            I32x8(v)
        }
        #[inline(always)]
        pub fn zero() -> Self {
            Self::splat(0)
        }
        /// Lane l holds l.
        #[inline(always)]
        pub fn lanes() -> Self {
            I32x8([0, 1, 2, 3, 4, 5, 6, 7])
        }
        #[inline(always)]
        pub fn to_array(self) -> [i32; 8] {
            self.0
        }
        #[inline(always)]
        pub fn lane0(self) -> i32 {
            self.0[0]
        }
        #[inline(always)]
        pub fn load_u32(a: &[u32; 8]) -> Self {
            I32x8(a.map(|v| v as i32))
        }
        #[inline(always)]
        pub fn store_u32(self, a: &mut [u32; 8]) {
            *a = self.0.map(|v| v as u32)
        }
        /// Eight RGBA8 pixels, one per lane (little-endian: R in the low byte).
        #[inline(always)]
        pub fn load_pixels(a: &[[u8; 4]; 8]) -> Self {
            I32x8(a.map(i32::from_le_bytes))
        }
        #[inline(always)]
        pub fn store_pixels(self, a: &mut [[u8; 4]; 8]) {
            *a = self.0.map(i32::to_le_bytes)
        }
        /// Lanes 0–3 from `lo`, 4–7 from `hi`.
        #[inline(always)]
        pub fn load_halves_u32(lo: &[u32; 4], hi: &[u32; 4]) -> Self {
            I32x8(std::array::from_fn(|l| {
                if l < 4 {
                    lo[l] as i32
                } else {
                    hi[l - 4] as i32
                }
            }))
        }
        #[inline(always)]
        pub fn store_halves_u32(self, lo: &mut [u32; 4], hi: &mut [u32; 4]) {
            for l in 0..4 {
                lo[l] = self.0[l] as u32;
                hi[l] = self.0[l + 4] as u32;
            }
        }
        #[inline(always)]
        pub fn load_halves_pixels(lo: &[[u8; 4]; 4], hi: &[[u8; 4]; 4]) -> Self {
            I32x8(std::array::from_fn(|l| {
                i32::from_le_bytes(if l < 4 { lo[l] } else { hi[l - 4] })
            }))
        }
        #[inline(always)]
        pub fn store_halves_pixels(self, lo: &mut [[u8; 4]; 4], hi: &mut [[u8; 4]; 4]) {
            for l in 0..4 {
                lo[l] = self.0[l].to_le_bytes();
                hi[l] = self.0[l + 4].to_le_bytes();
            }
        }
        /// Eight i32 at `base[idx[l]]`.
        ///
        /// # Safety
        /// Every `base.add(idx[l])` is valid for reading an i32.
        #[inline(always)]
        pub unsafe fn gather(base: *const i32, idx: Self) -> Self {
            // SAFETY: the caller's contract.
            I32x8(idx.0.map(|i| unsafe { *base.offset(i as isize) }))
        }
        /// Eight 32-bit values from `p` (no alignment needed).
        ///
        /// # Safety
        /// `p` is valid for reading 32 bytes.
        #[inline(always)]
        pub unsafe fn load_raw<T>(p: *const T) -> Self {
            // SAFETY: the caller's contract.
            I32x8(unsafe { std::ptr::read_unaligned(p as *const [i32; 8]) })
        }
        /// Eight 32-bit values to `p` (no alignment needed).
        ///
        /// # Safety
        /// `p` is valid for writing 32 bytes.
        #[inline(always)]
        pub unsafe fn store_raw<T>(self, p: *mut T) {
            // SAFETY: the caller's contract.
            unsafe { std::ptr::write_unaligned(p as *mut [i32; 8], self.0) }
        }
        /// Wrapping 32-bit products.
        #[inline(always)]
        pub fn mullo(self, o: Self) -> Self {
            I32x8(map2!(self.0, o.0, |a, b| a.wrapping_mul(b)))
        }
        /// `!self & o`.
        #[inline(always)]
        pub fn andnot(self, o: Self) -> Self {
            I32x8(map2!(self.0, o.0, |a, b| !a & b))
        }
        #[inline(always)]
        pub fn shr<const N: i32>(self) -> Self {
            I32x8(self.0.map(|v| v >> N))
        }
        #[inline(always)]
        pub fn shl<const N: i32>(self) -> Self {
            I32x8(self.0.map(|v| v << N))
        }
        #[inline(always)]
        pub fn gt(self, o: Self) -> Self {
            I32x8(map2!(self.0, o.0, |a, b| mask(a > b)))
        }
        #[inline(always)]
        pub fn eq(self, o: Self) -> Self {
            I32x8(map2!(self.0, o.0, |a, b| mask(a == b)))
        }
        #[inline(always)]
        pub fn min(self, o: Self) -> Self {
            I32x8(map2!(self.0, o.0, |a, b| a.min(b)))
        }
        #[inline(always)]
        pub fn max(self, o: Self) -> Self {
            I32x8(map2!(self.0, o.0, |a, b| a.max(b)))
        }
        /// Lanes compared as unsigned.
        #[inline(always)]
        pub fn max_u32(self, o: Self) -> Self {
            I32x8(map2!(self.0, o.0, |a, b| (a as u32).max(b as u32) as i32))
        }
        /// `t` in the lanes whose `mask` sign bit is set, else `f` (masks are whole lanes).
        #[inline(always)]
        pub fn select(mask: Self, t: Self, f: Self) -> Self {
            I32x8(std::array::from_fn(|l| {
                if mask.0[l] < 0 {
                    t.0[l]
                } else {
                    f.0[l]
                }
            }))
        }
        /// Bit l: the sign bit of lane l.
        #[inline(always)]
        pub fn movemask(self) -> u32 {
            (0..8).fold(0, |m, l| m | ((self.0[l] < 0) as u32) << l)
        }
        /// No bit set.
        #[inline(always)]
        pub fn is_zero(self) -> bool {
            self.0 == [0; 8]
        }
        /// Every bit of `o` is set in `self` (`!self & o` is zero).
        #[inline(always)]
        pub fn has_bits_of(self, o: Self) -> bool {
            self.andnot(o).is_zero()
        }
        /// The greatest lane, signed.
        #[inline(always)]
        pub fn hmax(self) -> i32 {
            self.0.into_iter().max().unwrap_or(i32::MIN)
        }
        /// The greatest lane, unsigned.
        #[inline(always)]
        pub fn hmax_u32(self) -> u32 {
            self.0.into_iter().map(|v| v as u32).max().unwrap_or(0)
        }
        /// Lane `idx[l] & 7` of `self` in lane l.
        #[inline(always)]
        pub fn permute(self, idx: Self) -> Self {
            I32x8(idx.0.map(|i| self.0[(i & 7) as usize]))
        }
        /// Lanes of channel values (i32, each at most 32767) → packed RGBA8 per lane: lane l
        /// of the result holds r[l], g[l], b[l], a[l], each saturated to 0..=255.
        #[inline(always)]
        pub fn pack_rgba8_saturated(r: Self, g: Self, b: Self, a: Self) -> Self {
            let s = |v: i32| v.clamp(0, 255);
            I32x8(std::array::from_fn(|l| {
                s(r.0[l]) | s(g.0[l]) << 8 | s(b.0[l]) << 16 | s(a.0[l]) << 24
            }))
        }
        /// Lanes 0–3 (each at most 32767, saturated to 0..=255) as the bytes of one u32,
        /// lane 0 lowest.
        #[inline(always)]
        pub fn pack_low4_u8(self) -> u32 {
            let s = |v: i32| v.clamp(0, 255) as u32;
            s(self.0[0]) | s(self.0[1]) << 8 | s(self.0[2]) << 16 | s(self.0[3]) << 24
        }
    }

    macro_rules! int_op {
        ($t:ident, $f:ident, $e:expr) => {
            impl $t for I32x8 {
                type Output = I32x8;
                #[inline(always)]
                fn $f(self, o: I32x8) -> I32x8 {
                    let f: fn(i32, i32) -> i32 = $e;
                    I32x8(map2!(self.0, o.0, |a, b| f(a, b)))
                }
            }
        };
    }
    int_op!(Add, add, |a, b| a.wrapping_add(b));
    int_op!(Sub, sub, |a, b| a.wrapping_sub(b));
    int_op!(Mul, mul, |a, b| a.wrapping_mul(b));
    int_op!(BitAnd, bitand, |a, b| a & b);
    int_op!(BitOr, bitor, |a, b| a | b);
    int_op!(BitXor, bitxor, |a, b| a ^ b);
}

/// The AVX2 form: one register per vector. Memory accesses are the only `unsafe` here (the
/// intrinsics are safe to call: this module exists only when the whole build enables AVX2
/// and FMA).
#[cfg(simd_kernel)]
pub mod avx2 {
    use std::arch::x86_64::*;
    use std::ops::{Add, BitAnd, BitOr, BitXor, Div, Mul, Sub};

    /// Runs intrinsics.
    // SAFETY (every use): an intrinsic's only requirement is the CPU features it names, and
    // this module is compiled only when the build enables AVX2 and FMA (cfg(simd_kernel),
    // build.rs), which include every feature used here (SSE–SSE4.2, AVX, AVX2, FMA). Memory
    // accesses are not done through this macro (each has its own `unsafe` and SAFETY line).
    macro_rules! avx {
        ($e:expr) => {{
            #[allow(unused_unsafe)]
            let v = unsafe { $e };
            v
        }};
    }

    /// Eight f32 lanes.
    #[derive(Clone, Copy, Debug)]
    pub struct F32x8(pub __m256);

    /// Eight i32 lanes (also masks: all ones or all zeros per lane).
    #[derive(Clone, Copy, Debug)]
    pub struct I32x8(pub __m256i);

    impl F32x8 {
        #[inline(always)]
        pub fn splat(v: f32) -> Self {
            avx!(F32x8(_mm256_set1_ps(v)))
        }
        #[inline(always)]
        pub fn new(v: [f32; 8]) -> Self {
            avx!({
                F32x8(_mm256_setr_ps(
                    v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7],
                ))
            })
        }
        #[inline(always)]
        pub fn zero() -> Self {
            avx!(F32x8(_mm256_setzero_ps()))
        }
        #[inline(always)]
        pub fn to_array(self) -> [f32; 8] {
            let mut a = [0.0; 8];
            self.store(&mut a);
            a
        }
        #[inline(always)]
        pub fn load(a: &[f32; 8]) -> Self {
            // SAFETY: 8 f32 = 32 bytes; unaligned load.
            F32x8(unsafe { _mm256_loadu_ps(a.as_ptr()) })
        }
        #[inline(always)]
        pub fn store(self, a: &mut [f32; 8]) {
            // SAFETY: 8 f32 = 32 bytes; unaligned store.
            unsafe { _mm256_storeu_ps(a.as_mut_ptr(), self.0) }
        }
        #[inline(always)]
        pub fn lane0(self) -> f32 {
            avx!(_mm256_cvtss_f32(self.0))
        }
        #[inline(always)]
        pub fn lane1(self) -> f32 {
            avx!(_mm_cvtss_f32(_mm_movehdup_ps(_mm256_castps256_ps128(
                self.0
            ))))
        }
        /// `self · b + c` with one rounding.
        #[inline(always)]
        pub fn mul_add(self, b: Self, c: Self) -> Self {
            avx!(F32x8(_mm256_fmadd_ps(self.0, b.0, c.0)))
        }
        #[inline(always)]
        pub fn sqrt(self) -> Self {
            avx!(F32x8(_mm256_sqrt_ps(self.0)))
        }
        /// `maxps`: `self` where `self > o`, else `o` (NaN in either gives `o`).
        #[inline(always)]
        pub fn max(self, o: Self) -> Self {
            avx!(F32x8(_mm256_max_ps(self.0, o.0)))
        }
        /// `minps`: `self` where `self < o`, else `o`.
        #[inline(always)]
        pub fn min(self, o: Self) -> Self {
            avx!(F32x8(_mm256_min_ps(self.0, o.0)))
        }
        /// Lanes where `self > o` (false for NaN).
        #[inline(always)]
        pub fn gt(self, o: Self) -> I32x8 {
            avx!({
                I32x8(_mm256_castps_si256(_mm256_cmp_ps::<_CMP_GT_OQ>(
                    self.0, o.0,
                )))
            })
        }
        /// Lanes where `self == o` (false for NaN).
        #[inline(always)]
        pub fn eq(self, o: Self) -> I32x8 {
            avx!({
                I32x8(_mm256_castps_si256(_mm256_cmp_ps::<_CMP_EQ_OQ>(
                    self.0, o.0,
                )))
            })
        }
        /// Lanes where `!(self <= o)` (true for NaN).
        #[inline(always)]
        pub fn not_le(self, o: Self) -> I32x8 {
            avx!({
                I32x8(_mm256_castps_si256(_mm256_cmp_ps::<_CMP_NLE_UQ>(
                    self.0, o.0,
                )))
            })
        }
        #[inline(always)]
        pub fn to_bits(self) -> I32x8 {
            avx!(I32x8(_mm256_castps_si256(self.0)))
        }
        #[inline(always)]
        pub fn from_bits(v: I32x8) -> Self {
            avx!(F32x8(_mm256_castsi256_ps(v.0)))
        }
        /// `cvtps2dq`: round half to even (the default MXCSR mode, which Rust code never
        /// changes); NaN and values outside i32 give `i32::MIN`.
        #[inline(always)]
        pub fn round_i32(self) -> I32x8 {
            avx!(I32x8(_mm256_cvtps_epi32(self.0)))
        }
        #[inline(always)]
        pub fn from_i32(v: I32x8) -> Self {
            avx!(F32x8(_mm256_cvtepi32_ps(v.0)))
        }
        /// `t` in the lanes whose `mask` sign bit is set, else `f`.
        #[inline(always)]
        pub fn select(mask: I32x8, t: Self, f: Self) -> Self {
            avx!(F32x8(_mm256_blendv_ps(
                f.0,
                t.0,
                _mm256_castsi256_ps(mask.0)
            )))
        }
        /// Lane `idx[l] & 7` of `self` in lane l.
        #[inline(always)]
        pub fn permute(self, idx: I32x8) -> Self {
            avx!(F32x8(_mm256_permutevar8x32_ps(self.0, idx.0)))
        }
    }

    macro_rules! float_op {
        ($t:ident, $f:ident, $i:ident) => {
            impl $t for F32x8 {
                type Output = F32x8;
                #[inline(always)]
                fn $f(self, o: F32x8) -> F32x8 {
                    F32x8(avx!($i(self.0, o.0)))
                }
            }
        };
    }
    float_op!(Add, add, _mm256_add_ps);
    float_op!(Sub, sub, _mm256_sub_ps);
    float_op!(Mul, mul, _mm256_mul_ps);
    float_op!(Div, div, _mm256_div_ps);

    impl I32x8 {
        #[inline(always)]
        pub fn splat(v: i32) -> Self {
            avx!(I32x8(_mm256_set1_epi32(v)))
        }
        #[inline(always)]
        pub fn new(v: [i32; 8]) -> Self {
            avx!({
                I32x8(_mm256_setr_epi32(
                    v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7],
                ))
            })
        }
        #[inline(always)]
        pub fn zero() -> Self {
            avx!(I32x8(_mm256_setzero_si256()))
        }
        /// Lane l holds l.
        #[inline(always)]
        pub fn lanes() -> Self {
            avx!(I32x8(_mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7)))
        }
        #[inline(always)]
        pub fn to_array(self) -> [i32; 8] {
            let mut a = [0u32; 8];
            self.store_u32(&mut a);
            a.map(|v| v as i32)
        }
        #[inline(always)]
        pub fn lane0(self) -> i32 {
            avx!(_mm256_cvtsi256_si32(self.0))
        }
        #[inline(always)]
        pub fn load_u32(a: &[u32; 8]) -> Self {
            // SAFETY: 8 u32 = 32 bytes; unaligned load.
            I32x8(unsafe { _mm256_loadu_si256(a.as_ptr() as *const __m256i) })
        }
        #[inline(always)]
        pub fn store_u32(self, a: &mut [u32; 8]) {
            // SAFETY: 8 u32 = 32 bytes; unaligned store.
            unsafe { _mm256_storeu_si256(a.as_mut_ptr() as *mut __m256i, self.0) }
        }
        /// Eight RGBA8 pixels, one per lane (little-endian: R in the low byte).
        #[inline(always)]
        pub fn load_pixels(a: &[[u8; 4]; 8]) -> Self {
            // SAFETY: 8 × 4 bytes = 32 bytes; unaligned load.
            I32x8(unsafe { _mm256_loadu_si256(a.as_ptr() as *const __m256i) })
        }
        #[inline(always)]
        pub fn store_pixels(self, a: &mut [[u8; 4]; 8]) {
            // SAFETY: 8 × 4 bytes = 32 bytes; unaligned store.
            unsafe { _mm256_storeu_si256(a.as_mut_ptr() as *mut __m256i, self.0) }
        }
        /// Lanes 0–3 from `lo`, 4–7 from `hi`.
        #[inline(always)]
        pub fn load_halves_u32(lo: &[u32; 4], hi: &[u32; 4]) -> Self {
            // SAFETY: each is 4 u32 = 16 bytes; unaligned loads.
            I32x8(unsafe {
                _mm256_set_m128i(
                    _mm_loadu_si128(hi.as_ptr() as *const __m128i),
                    _mm_loadu_si128(lo.as_ptr() as *const __m128i),
                )
            })
        }
        #[inline(always)]
        pub fn store_halves_u32(self, lo: &mut [u32; 4], hi: &mut [u32; 4]) {
            // SAFETY: each is 4 u32 = 16 bytes; unaligned stores.
            unsafe {
                _mm_storeu_si128(
                    lo.as_mut_ptr() as *mut __m128i,
                    _mm256_castsi256_si128(self.0),
                );
                _mm_storeu_si128(
                    hi.as_mut_ptr() as *mut __m128i,
                    _mm256_extracti128_si256::<1>(self.0),
                );
            }
        }
        #[inline(always)]
        pub fn load_halves_pixels(lo: &[[u8; 4]; 4], hi: &[[u8; 4]; 4]) -> Self {
            // SAFETY: each is 4 × 4 bytes = 16 bytes; unaligned loads.
            I32x8(unsafe {
                _mm256_set_m128i(
                    _mm_loadu_si128(hi.as_ptr() as *const __m128i),
                    _mm_loadu_si128(lo.as_ptr() as *const __m128i),
                )
            })
        }
        #[inline(always)]
        pub fn store_halves_pixels(self, lo: &mut [[u8; 4]; 4], hi: &mut [[u8; 4]; 4]) {
            // SAFETY: each is 4 × 4 bytes = 16 bytes; unaligned stores.
            unsafe {
                _mm_storeu_si128(
                    lo.as_mut_ptr() as *mut __m128i,
                    _mm256_castsi256_si128(self.0),
                );
                _mm_storeu_si128(
                    hi.as_mut_ptr() as *mut __m128i,
                    _mm256_extracti128_si256::<1>(self.0),
                );
            }
        }
        /// Eight i32 at `base[idx[l]]`.
        ///
        /// # Safety
        /// Every `base.add(idx[l])` is valid for reading an i32.
        #[inline(always)]
        pub unsafe fn gather(base: *const i32, idx: Self) -> Self {
            // SAFETY: the caller's contract.
            I32x8(unsafe { _mm256_i32gather_epi32::<4>(base, idx.0) })
        }
        /// Eight 32-bit values from `p` (no alignment needed).
        ///
        /// # Safety
        /// `p` is valid for reading 32 bytes.
        #[inline(always)]
        pub unsafe fn load_raw<T>(p: *const T) -> Self {
            // SAFETY: the caller's contract.
            I32x8(unsafe { _mm256_loadu_si256(p as *const __m256i) })
        }
        /// Eight 32-bit values to `p` (no alignment needed).
        ///
        /// # Safety
        /// `p` is valid for writing 32 bytes.
        #[inline(always)]
        pub unsafe fn store_raw<T>(self, p: *mut T) {
            // SAFETY: the caller's contract.
            unsafe { _mm256_storeu_si256(p as *mut __m256i, self.0) }
        }
        /// Wrapping 32-bit products.
        #[inline(always)]
        pub fn mullo(self, o: Self) -> Self {
            avx!(I32x8(_mm256_mullo_epi32(self.0, o.0)))
        }
        /// `!self & o`.
        #[inline(always)]
        pub fn andnot(self, o: Self) -> Self {
            avx!(I32x8(_mm256_andnot_si256(self.0, o.0)))
        }
        #[inline(always)]
        pub fn shr<const N: i32>(self) -> Self {
            avx!(I32x8(_mm256_srai_epi32::<N>(self.0)))
        }
        #[inline(always)]
        pub fn shl<const N: i32>(self) -> Self {
            avx!(I32x8(_mm256_slli_epi32::<N>(self.0)))
        }
        #[inline(always)]
        pub fn gt(self, o: Self) -> Self {
            avx!(I32x8(_mm256_cmpgt_epi32(self.0, o.0)))
        }
        #[inline(always)]
        pub fn eq(self, o: Self) -> Self {
            avx!(I32x8(_mm256_cmpeq_epi32(self.0, o.0)))
        }
        #[inline(always)]
        pub fn min(self, o: Self) -> Self {
            avx!(I32x8(_mm256_min_epi32(self.0, o.0)))
        }
        #[inline(always)]
        pub fn max(self, o: Self) -> Self {
            avx!(I32x8(_mm256_max_epi32(self.0, o.0)))
        }
        /// Lanes compared as unsigned.
        #[inline(always)]
        pub fn max_u32(self, o: Self) -> Self {
            avx!(I32x8(_mm256_max_epu32(self.0, o.0)))
        }
        /// `t` in the lanes whose `mask` sign bit is set, else `f` (masks are whole lanes).
        #[inline(always)]
        pub fn select(mask: Self, t: Self, f: Self) -> Self {
            avx!(I32x8(_mm256_blendv_epi8(f.0, t.0, mask.0)))
        }
        /// Bit l: the sign bit of lane l.
        #[inline(always)]
        pub fn movemask(self) -> u32 {
            avx!(_mm256_movemask_ps(_mm256_castsi256_ps(self.0)) as u32)
        }
        /// No bit set.
        #[inline(always)]
        pub fn is_zero(self) -> bool {
            avx!(_mm256_testz_si256(self.0, self.0) != 0)
        }
        /// Every bit of `o` is set in `self` (`!self & o` is zero).
        #[inline(always)]
        pub fn has_bits_of(self, o: Self) -> bool {
            avx!(_mm256_testc_si256(self.0, o.0) != 0)
        }
        /// The greatest lane, signed.
        #[inline(always)]
        pub fn hmax(self) -> i32 {
            avx!({
                let v = self.0;
                let m = _mm256_max_epi32(v, _mm256_permute2x128_si256::<1>(v, v));
                let m = _mm256_max_epi32(m, _mm256_shuffle_epi32::<0b01_00_11_10>(m));
                let m = _mm256_max_epi32(m, _mm256_shuffle_epi32::<0b10_11_00_01>(m));
                _mm256_cvtsi256_si32(m)
            })
        }
        /// The greatest lane, unsigned.
        #[inline(always)]
        pub fn hmax_u32(self) -> u32 {
            avx!({
                let v = self.0;
                let m = _mm_max_epu32(_mm256_castsi256_si128(v), _mm256_extracti128_si256::<1>(v));
                let m = _mm_max_epu32(m, _mm_shuffle_epi32::<0b01_00_11_10>(m));
                let m = _mm_max_epu32(m, _mm_shuffle_epi32::<0b10_11_00_01>(m));
                _mm_cvtsi128_si32(m) as u32
            })
        }
        /// Lane `idx[l] & 7` of `self` in lane l.
        #[inline(always)]
        pub fn permute(self, idx: Self) -> Self {
            avx!(I32x8(_mm256_permutevar8x32_epi32(self.0, idx.0)))
        }
        /// Lanes of channel values (i32, each at most 32767) → packed RGBA8 per lane: lane l
        /// of the result holds r[l], g[l], b[l], a[l], each saturated to 0..=255.
        #[inline(always)]
        pub fn pack_rgba8_saturated(r: Self, g: Self, b: Self, a: Self) -> Self {
            avx!({
                // Per 128-bit half (pixels 0–3, then 4–7): r0..r3 g0..g3 b0..b3 a0..a3 as u8
                // after the saturating packs (i32 → u16 clamps below 0 and above 65535; u16 →
                // u8 above 255), then gathered pixel by pixel.
                let rg = _mm256_packus_epi32(r.0, g.0);
                let ba = _mm256_packus_epi32(b.0, a.0);
                let bytes = _mm256_packus_epi16(rg, ba);
                let order = _mm256_setr_epi8(
                    0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15, //
                    0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15,
                );
                I32x8(_mm256_shuffle_epi8(bytes, order))
            })
        }
        /// Lanes 0–3 (each at most 32767, saturated to 0..=255) as the bytes of one u32,
        /// lane 0 lowest.
        #[inline(always)]
        pub fn pack_low4_u8(self) -> u32 {
            avx!({
                let q = _mm256_castsi256_si128(self.0);
                let q = _mm_packus_epi16(_mm_packus_epi32(q, q), _mm_setzero_si128());
                _mm_cvtsi128_si32(q) as u32
            })
        }
    }

    macro_rules! int_op {
        ($t:ident, $f:ident, $i:ident) => {
            impl $t for I32x8 {
                type Output = I32x8;
                #[inline(always)]
                fn $f(self, o: I32x8) -> I32x8 {
                    I32x8(avx!($i(self.0, o.0)))
                }
            }
        };
    }
    int_op!(Add, add, _mm256_add_epi32);
    int_op!(Sub, sub, _mm256_sub_epi32);
    int_op!(Mul, mul, _mm256_mullo_epi32);
    int_op!(BitAnd, bitand, _mm256_and_si256);
    int_op!(BitOr, bitor, _mm256_or_si256);
    int_op!(BitXor, bitxor, _mm256_xor_si256);
}

#[cfg(all(test, simd_kernel))]
mod tests {
    //! Every operation of the AVX2 form against the portable form on the same lanes.
    use super::{avx2, scalar};

    fn edge_floats() -> Vec<f32> {
        let mut v = vec![
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.5,
            1.5,
            2.5,
            -2.5,
            f32::NAN,
            -f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::MAX,
            f32::MIN,
            f32::MIN_POSITIVE,
            1e-40,
            2_147_483_520.0,
            2_147_483_648.0,
            -2_147_483_648.0,
            -2_147_483_904.0,
            255.5,
            256.0,
            8_388_607.5,
            16_777_215.0,
        ];
        let mut x = 0x9e37_79b9u32;
        for _ in 0..200 {
            x ^= x << 13;
            x ^= x >> 17;
            x ^= x << 5;
            v.push(f32::from_bits(x));
            v.push((x % 100_000) as f32 / 777.0 - 60.0);
        }
        v
    }

    fn octets<T: Copy>(v: &[T], shift: usize) -> Vec<[T; 8]> {
        (0..v.len())
            .map(|i| std::array::from_fn(|l| v[(i + l * (shift + 1)) % v.len()]))
            .collect()
    }

    fn fbits(a: [f32; 8]) -> [u32; 8] {
        a.map(f32::to_bits)
    }

    #[test]
    fn float_operations_match_the_portable_form() {
        let f = edge_floats();
        for (a, b) in octets(&f, 0).into_iter().zip(octets(&f, 3)) {
            let c = b.map(|v| v * 0.25);
            let (va, vb, vc) = (
                avx2::F32x8::new(a),
                avx2::F32x8::new(b),
                avx2::F32x8::new(c),
            );
            let (sa, sb, sc) = (scalar::F32x8(a), scalar::F32x8(b), scalar::F32x8(c));
            let same = |x: avx2::F32x8, y: scalar::F32x8, what: &str| {
                let (x, y) = (x.to_array(), y.to_array());
                // NaN results: any NaN (the operand order an x86 NaN keeps is not modelled).
                for l in 0..8 {
                    assert!(
                        x[l].to_bits() == y[l].to_bits() || (x[l].is_nan() && y[l].is_nan()),
                        "{what}: {a:?} {b:?} lane {l}: {} vs {}",
                        x[l],
                        y[l]
                    );
                }
            };
            same(va + vb, sa + sb, "add");
            same(va - vb, sa - sb, "sub");
            same(va * vb, sa * sb, "mul");
            same(va / vb, sa / sb, "div");
            same(va.mul_add(vb, vc), sa.mul_add(sb, sc), "mul_add");
            same(va.sqrt(), sa.sqrt(), "sqrt");
            assert_eq!(fbits(va.max(vb).to_array()), fbits(sa.max(sb).0), "max");
            assert_eq!(fbits(va.min(vb).to_array()), fbits(sa.min(sb).0), "min");
            assert_eq!(va.gt(vb).to_array(), sa.gt(sb).0, "gt");
            assert_eq!(va.eq(vb).to_array(), sa.eq(sb).0, "eq");
            assert_eq!(va.not_le(vb).to_array(), sa.not_le(sb).0, "not_le");
            assert_eq!(va.round_i32().to_array(), sa.round_i32().0, "round {a:?}");
            let m = va.gt(vb);
            let sm = sa.gt(sb);
            assert_eq!(
                fbits(avx2::F32x8::select(m, va, vb).to_array()),
                fbits(scalar::F32x8::select(sm, sa, sb).0),
                "select"
            );
            assert_eq!(va.lane0().to_bits(), a[0].to_bits());
            assert_eq!(va.lane1().to_bits(), a[1].to_bits());
            let idx = [3, 1, 7, 0, 2, 2, 6, 5];
            assert_eq!(
                fbits(va.permute(avx2::I32x8::new(idx)).to_array()),
                fbits(sa.permute(scalar::I32x8(idx)).0)
            );
            let i = va.to_bits();
            assert_eq!(
                avx2::F32x8::from_i32(i).to_array(),
                scalar::F32x8::from_i32(sa.to_bits()).0
            );
        }
    }

    #[test]
    fn integer_operations_match_the_portable_form() {
        let mut v: Vec<i32> = vec![
            0,
            1,
            -1,
            255,
            256,
            -256,
            65535,
            65536,
            i32::MAX,
            i32::MIN,
            7,
            8,
        ];
        let mut x = 0x1234_5679u32;
        for _ in 0..200 {
            x ^= x << 13;
            x ^= x >> 17;
            x ^= x << 5;
            v.push(x as i32);
            v.push((x % 600) as i32 - 100);
        }
        for (a, b) in octets(&v, 0).into_iter().zip(octets(&v, 5)) {
            let (va, vb) = (avx2::I32x8::new(a), avx2::I32x8::new(b));
            let (sa, sb) = (scalar::I32x8(a), scalar::I32x8(b));
            let same = |x: avx2::I32x8, y: scalar::I32x8, what: &str| {
                assert_eq!(x.to_array(), y.0, "{what}: {a:?} {b:?}")
            };
            same(va + vb, sa + sb, "add");
            same(va - vb, sa - sb, "sub");
            same(va & vb, sa & sb, "and");
            same(va | vb, sa | sb, "or");
            same(va ^ vb, sa ^ sb, "xor");
            same(va.andnot(vb), sa.andnot(sb), "andnot");
            same(va.mullo(vb), sa.mullo(sb), "mullo");
            same(va.shr::<8>(), sa.shr::<8>(), "shr");
            same(va.shr::<31>(), sa.shr::<31>(), "shr31");
            same(va.shl::<8>(), sa.shl::<8>(), "shl");
            same(va.gt(vb), sa.gt(sb), "gt");
            same(va.eq(vb), sa.eq(sb), "eq");
            same(va.min(vb), sa.min(sb), "min");
            same(va.max(vb), sa.max(sb), "max");
            same(va.max_u32(vb), sa.max_u32(sb), "max_u32");
            let m = va.gt(vb);
            same(
                avx2::I32x8::select(m, va, vb),
                scalar::I32x8::select(sa.gt(sb), sa, sb),
                "select",
            );
            assert_eq!(va.movemask(), sa.movemask());
            assert_eq!(va.is_zero(), sa.is_zero());
            assert_eq!(va.has_bits_of(vb), sa.has_bits_of(sb));
            assert_eq!(
                (va & vb).has_bits_of(vb & va),
                (sa & sb).has_bits_of(sb & sa)
            );
            assert_eq!(va.hmax(), sa.hmax());
            assert_eq!(va.hmax_u32(), sa.hmax_u32());
            assert_eq!(va.lane0(), a[0]);
            let idx = [7, 6, 5, 4, 0, 1, 2, 3];
            same(
                va.permute(avx2::I32x8::new(idx)),
                sa.permute(scalar::I32x8(idx)),
                "permute",
            );
            // (Packs take lanes up to 32767.)
            let (pa, pb) = (a.map(|v| v.min(32767)), b.map(|v| v.min(32767)));
            let c = avx2::I32x8::new(b.map(|v| v % 300));
            let sc = scalar::I32x8(b.map(|v| v % 300));
            same(
                avx2::I32x8::pack_rgba8_saturated(
                    avx2::I32x8::new(pa),
                    avx2::I32x8::new(pb),
                    c,
                    va.min(c),
                ),
                scalar::I32x8::pack_rgba8_saturated(
                    scalar::I32x8(pa),
                    scalar::I32x8(pb),
                    sc,
                    sa.min(sc),
                ),
                "pack_rgba8_saturated",
            );
            assert_eq!(c.pack_low4_u8(), sc.pack_low4_u8());
        }
    }

    #[test]
    fn memory_operations_match_the_portable_form() {
        let words: [u32; 8] = [1, 0xFFFF_FFFF, 3, 0x8000_0000, 5, 6, 7, 8];
        let (lo, hi): ([u32; 4], [u32; 4]) = (
            words[..4].try_into().unwrap(),
            words[4..].try_into().unwrap(),
        );
        let v = avx2::I32x8::load_halves_u32(&lo, &hi);
        assert_eq!(v.to_array(), scalar::I32x8::load_halves_u32(&lo, &hi).0);
        let px = words.map(u32::to_le_bytes);
        assert_eq!(
            avx2::I32x8::load_pixels(&px).to_array(),
            scalar::I32x8::load_pixels(&px).0
        );
        let (mut a, mut b) = ([0u32; 4], [0u32; 4]);
        v.store_halves_u32(&mut a, &mut b);
        assert_eq!((a, b), (lo, hi));
        let table: Vec<i32> = (0..64).map(|i| i * 3 - 7).collect();
        let idx = [0, 63, 5, 9, 9, 1, 40, 2];
        // SAFETY: every index is below the table's length.
        let (g, s) = unsafe {
            (
                avx2::I32x8::gather(table.as_ptr(), avx2::I32x8::new(idx)),
                scalar::I32x8::gather(table.as_ptr(), scalar::I32x8(idx)),
            )
        };
        assert_eq!(g.to_array(), s.0);
    }
}
