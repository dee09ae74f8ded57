//! The lane types the lighting equation is written over ([`super::LightingSetup`]): one
//! vertex (`f32`) or eight (`raster::wide::F32x8`, AVX2 registers or scalars by build), with
//! the same operations per lane — IEEE division and square root, unfused products, x86's
//! `max` — so that a vertex's colours do not depend on how many are lit together; and the
//! list of `pow` calls of one batch ([`Pows`]), so that no call breaks the lane code.

use raster::wide::{F32x8, I32x8};
use std::ops::{Add, Div, Mul, Sub};

/// A lane type of the lighting equation.
pub(crate) trait Lane:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self>
{
    /// A per-lane condition.
    type Mask: Copy;
    /// The `pow` list of a batch of this width.
    type Pows: Pows<Self>;
    fn splat(v: f32) -> Self;
    fn sqrt(self) -> Self;
    /// `maxss(x, 0)`: x when x > 0, else 0 (NaN → 0), as `f32::max(x, 0.0)`.
    fn max0(self) -> Self;
    /// Lanes where `self == 0` (ordered).
    fn eq0(self) -> Self::Mask;
    /// Lanes where `self > o` (ordered).
    fn gt(self, o: Self) -> Self::Mask;
    /// Lanes where `!(self <= 0)` (true for NaN).
    fn not_le0(self) -> Self::Mask;
    /// `t` where `m`, else `f`.
    fn select(m: Self::Mask, t: Self, f: Self) -> Self;
    /// `−self` (the sign flipped).
    fn neg(self) -> Self;
    /// `|self|` (the sign cleared).
    fn abs(self) -> Self;
}

/// The `pow(x, y)` calls of one batch, listed by group (a light and a term: its spot factor,
/// or a face's specular factor), computed together ([`Pows::run`]), and read back per group
/// with 0 in the lanes not listed.
pub(crate) trait Pows<L: Lane> {
    /// Runs `f` with an empty list.
    fn with<R>(f: impl FnOnce(&mut Self) -> R) -> R;
    /// Lists `pow(x, y)` for the lanes of `mask` as group `g`.
    fn push(&mut self, mask: L::Mask, x: L, y: L, g: usize);
    /// Computes every listed `pow` ([`super::pow`]).
    fn run(&mut self);
    /// Group `g`'s results in its lanes, 0 in the others.
    fn results(&self, g: usize) -> L;
}

impl Lane for f32 {
    type Mask = bool;
    type Pows = ScalarPows;
    #[inline(always)]
    fn splat(v: f32) -> f32 {
        v
    }
    #[inline(always)]
    fn sqrt(self) -> f32 {
        f32::sqrt(self)
    }
    #[inline(always)]
    fn max0(self) -> f32 {
        self.max(0.0)
    }
    #[inline(always)]
    fn eq0(self) -> bool {
        self == 0.0
    }
    #[inline(always)]
    fn gt(self, o: f32) -> bool {
        self > o
    }
    #[inline(always)]
    fn not_le0(self) -> bool {
        self.partial_cmp(&0.0).is_none_or(|o| o.is_gt())
    }
    #[inline(always)]
    fn select(m: bool, t: f32, f: f32) -> f32 {
        if m {
            t
        } else {
            f
        }
    }
    #[inline(always)]
    fn neg(self) -> f32 {
        -self
    }
    #[inline(always)]
    fn abs(self) -> f32 {
        f32::abs(self)
    }
}

/// The groups of a batch at most: per light a spot factor and two faces' specular factors.
const GROUPS: usize = crate::state::MAX_LIGHTS * 3;

/// [`Pows`] of one vertex: per group its result, computed when listed (there is no lane
/// code for a call to break).
pub(crate) struct ScalarPows {
    out: [f32; GROUPS],
}

impl Pows<f32> for ScalarPows {
    #[inline(always)]
    fn with<R>(f: impl FnOnce(&mut Self) -> R) -> R {
        f(&mut ScalarPows { out: [0.0; GROUPS] })
    }
    #[inline(always)]
    fn push(&mut self, mask: bool, x: f32, y: f32, g: usize) {
        self.out[g] = if mask {
            // (black_box: the compiler takes `powf` for a pure function and would call it
            // before the test, for the unlit and out-of-cone lanes too.)
            super::pow(std::hint::black_box(x), y)
        } else {
            0.0
        };
    }
    #[inline(always)]
    fn run(&mut self) {}
    #[inline(always)]
    fn results(&self, g: usize) -> f32 {
        self.out[g]
    }
}

impl Lane for F32x8 {
    type Mask = I32x8;
    type Pows = LanePows;
    #[inline(always)]
    fn splat(v: f32) -> F32x8 {
        F32x8::splat(v)
    }
    #[inline(always)]
    fn sqrt(self) -> F32x8 {
        F32x8::sqrt(self)
    }
    #[inline(always)]
    fn max0(self) -> F32x8 {
        self.max(F32x8::zero())
    }
    #[inline(always)]
    fn eq0(self) -> I32x8 {
        self.eq(F32x8::zero())
    }
    #[inline(always)]
    fn gt(self, o: F32x8) -> I32x8 {
        F32x8::gt(self, o)
    }
    #[inline(always)]
    fn not_le0(self) -> I32x8 {
        self.not_le(F32x8::zero())
    }
    #[inline(always)]
    fn select(m: I32x8, t: F32x8, f: F32x8) -> F32x8 {
        F32x8::select(m, t, f)
    }
    #[inline(always)]
    fn neg(self) -> F32x8 {
        F32x8::from_bits(self.to_bits() ^ I32x8::splat(i32::MIN))
    }
    #[inline(always)]
    fn abs(self) -> F32x8 {
        F32x8::from_bits(I32x8::splat(i32::MIN).andnot(self.to_bits()))
    }
}

/// Lane indices of the set bits of each 8-bit mask, in order (permutation indices that pack
/// the lanes of a mask to the front).
const COMPRESS: [[u8; 8]; 256] = lane_tables(false);

/// For each 8-bit mask, the rank of each set lane among the set lanes (permutation indices
/// that undo [`COMPRESS`]).
const EXPAND: [[u8; 8]; 256] = lane_tables(true);

/// [`COMPRESS`] (`expand` false: row m's entry n is the n-th set lane) or [`EXPAND`] (true:
/// row m's entry l is set lane l's rank).
const fn lane_tables(expand: bool) -> [[u8; 8]; 256] {
    let mut t = [[0u8; 8]; 256];
    let mut m = 0;
    while m < 256 {
        let (mut n, mut l) = (0, 0);
        while l < 8 {
            if m >> l & 1 == 1 {
                if expand {
                    t[m][l] = n as u8;
                } else {
                    t[m][n] = l as u8;
                }
                n += 1;
            }
            l += 1;
        }
        m += 1;
    }
    t
}

/// Permutation indices from a table row.
#[inline(always)]
fn permutation(row: [u8; 8]) -> I32x8 {
    I32x8::new(row.map(|v| v as i32))
}

/// Arguments [`LanePows`] holds at most, plus room for one full store.
const ROOM: usize = GROUPS * 8 + 8;

/// [`Pows`] of eight vertices: the lanes that need a `pow` packed per group into one list
/// (most lanes of a group need none: unlit, or outside a spot's cone), which
/// [`Pows::run`] computes eight at a time.
pub(crate) struct LanePows {
    x: [f32; ROOM],
    y: [f32; ROOM],
    n: usize,
    /// Per group: its first list entry and its lane mask.
    groups: [(u8, u8); GROUPS],
}

thread_local! {
    /// One list per thread, reused (nothing to clear but the count and group masks).
    static LANE_POWS: std::cell::RefCell<LanePows> = const {
        std::cell::RefCell::new(LanePows {
            x: [0.0; ROOM],
            y: [0.0; ROOM],
            n: 0,
            groups: [(0, 0); GROUPS],
        })
    };
}

impl Pows<F32x8> for LanePows {
    #[inline(always)]
    fn with<R>(f: impl FnOnce(&mut Self) -> R) -> R {
        LANE_POWS.with_borrow_mut(|p| {
            p.n = 0;
            p.groups = [(0, 0); GROUPS];
            f(p)
        })
    }
    #[inline(always)]
    fn push(&mut self, mask: I32x8, x: F32x8, y: F32x8, g: usize) {
        let bits = mask.movemask() as usize;
        let n = self.n;
        self.groups[g] = (n as u8, bits as u8);
        if bits == 0 {
            return;
        }
        let idx = permutation(COMPRESS[bits]);
        let (xs, ys) = (&mut self.x[n..n + 8], &mut self.y[n..n + 8]);
        x.permute(idx).store(xs.try_into().expect("8"));
        y.permute(idx).store(ys.try_into().expect("8"));
        self.n = n + bits.count_ones() as usize;
    }

    /// Replaces the listed arguments `x` by the results of `super::pow`: 0 for a zero base,
    /// else glibc's powf eight at a time (`crate::tnl::powf::fast8` where the build has AVX2
    /// and FMA; entries past `n` are computed and dropped), the lanes off its fast path
    /// through `super::pow` itself.
    fn run(&mut self) {
        for g in (0..self.n).step_by(8) {
            let x: [f32; 8] = self.x[g..g + 8].try_into().expect("8");
            let y: [f32; 8] = self.y[g..g + 8].try_into().expect("8");
            let listed = (0xffu32 >> 8usize.saturating_sub(self.n - g)) as u8;
            let (mut v, rest) = fast8(x, y, listed);
            if rest != 0 {
                for l in 0..8 {
                    if rest >> l & 1 == 1 {
                        v[l] = super::pow(x[l], y[l]);
                    }
                }
            }
            self.x[g..g + 8].copy_from_slice(&v);
        }
    }

    #[inline(always)]
    fn results(&self, g: usize) -> F32x8 {
        let (first, bits) = self.groups[g];
        if bits == 0 {
            return F32x8::zero();
        }
        let first = first as usize;
        let packed = F32x8::load(self.x[first..first + 8].try_into().expect("8"));
        let lane_bits = I32x8::new([1, 2, 4, 8, 16, 32, 64, 128]);
        let set = (I32x8::splat(bits as i32) & lane_bits).eq(lane_bits);
        let v = packed.permute(permutation(EXPAND[bits as usize]));
        F32x8::select(set, v, F32x8::zero())
    }
}

/// `pow` of the `listed` lanes of eight arguments where the vector form's fast path takes
/// them (0 for a zero base): the values, and the listed lanes left to `super::pow`.
#[inline(always)]
fn fast8(x: [f32; 8], y: [f32; 8], listed: u8) -> ([f32; 8], u8) {
    #[cfg(simd_kernel)]
    {
        let xv = F32x8::load(&x);
        let zero = xv.eq(F32x8::zero());
        // SAFETY: a `#[target_feature(enable = "avx2,fma")]` function, and this block is
        // compiled only when the build enables both (cfg(simd_kernel)).
        let (v, ok) = unsafe { crate::tnl::powf::fast8(xv.0, F32x8::load(&y).0) };
        let v = F32x8::select(zero, F32x8::zero(), F32x8(v)).to_array();
        (v, listed & !(ok | zero.movemask() as u8))
    }
    #[cfg(not(simd_kernel))]
    {
        let _ = (x, y);
        ([0.0; 8], listed)
    }
}
