//! [`LightingSetup::light_batch`] with AVX2: eight vertices in the lanes of one register per
//! value, each lane doing exactly what `light_faces` does for its vertex (the same unfused
//! operations in the same order, IEEE division and square root, `maxps` for `f32::max(x, 0)`),
//! so every colour is bit-identical to lighting the vertex alone (tested in `super::tests`).
//! Compiled only when the build enables `avx2` and `fma` (.cargo/config.toml).
//!
//! Hot loop: the `unsafe` here are the conversions between `[f32; 8]` and `__m256` (same
//! size, every bit pattern valid) and the unaligned stores of the `pow` list; the caller
//! calls [`light_batch`] in `unsafe` because it is a `#[target_feature]` function (sound: this
//! module exists only when the build enables both features).

use std::arch::x86_64::*;

use glam::{Vec3, Vec4};

use super::{LightingSetup, BATCH};
use crate::state::{Material, MAX_LIGHTS};

/// Eight lanes of one value.
type V8 = __m256;

/// Three components, eight lanes each.
type V3 = [V8; 3];

#[inline]
#[target_feature(enable = "avx2,fma")]
fn splat(x: f32) -> V8 {
    _mm256_set1_ps(x)
}

#[inline]
#[target_feature(enable = "avx2,fma")]
fn splat3(v: Vec3) -> V3 {
    [splat(v.x), splat(v.y), splat(v.z)]
}

#[inline]
#[target_feature(enable = "avx2,fma")]
fn load(a: [f32; 8]) -> V8 {
    // SAFETY: [f32; 8] and __m256 have the same size; every bit pattern is valid in both.
    unsafe { std::mem::transmute::<[f32; 8], V8>(a) }
}

#[inline]
#[target_feature(enable = "avx2,fma")]
fn lanes(v: V8) -> [f32; 8] {
    // SAFETY: as `load`.
    unsafe { std::mem::transmute::<V8, [f32; 8]>(v) }
}

/// Per-component lanes of eight vectors.
#[inline]
#[target_feature(enable = "avx2,fma")]
fn load3(v: &[Vec3; BATCH]) -> V3 {
    [
        load(std::array::from_fn(|k| v[k].x)),
        load(std::array::from_fn(|k| v[k].y)),
        load(std::array::from_fn(|k| v[k].z)),
    ]
}

/// Vec3::dot per lane: x·x' + y·y' + z·z', left to right, unfused.
#[inline]
#[target_feature(enable = "avx2,fma")]
fn dot(a: &V3, b: &V3) -> V8 {
    let xy = _mm256_add_ps(_mm256_mul_ps(a[0], b[0]), _mm256_mul_ps(a[1], b[1]));
    _mm256_add_ps(xy, _mm256_mul_ps(a[2], b[2]))
}

/// `super::normalize` per lane: v · (1 / sqrt(v·v)), a zero vector kept.
#[inline]
#[target_feature(enable = "avx2,fma")]
fn normalize(v: &mut V3) {
    let len2 = dot(v, v);
    let r = _mm256_div_ps(splat(1.0), _mm256_sqrt_ps(len2));
    let keep = _mm256_cmp_ps::<_CMP_EQ_OQ>(len2, _mm256_setzero_ps());
    for c in v.iter_mut() {
        *c = _mm256_blendv_ps(_mm256_mul_ps(*c, r), *c, keep);
    }
}

/// `f32::max(x, 0.0)`: maxps returns its second operand for NaN and for equal values, as the
/// scalar `maxss` does.
#[inline]
#[target_feature(enable = "avx2,fma")]
fn max0(x: V8) -> V8 {
    _mm256_max_ps(x, _mm256_setzero_ps())
}

/// `sign * x` of `add_light`: `x` for the front face, `−1 · x` for the back (`f = 1`).
#[inline]
#[target_feature(enable = "avx2,fma")]
fn face(f: usize, x: V8) -> V8 {
    if f == 1 {
        _mm256_mul_ps(splat(-1.0), x)
    } else {
        x
    }
}

/// The lanes where `add_light` goes on: `!(nl <= 0)` (NaN goes on).
#[inline]
#[target_feature(enable = "avx2,fma")]
fn lit(nl: V8) -> V8 {
    _mm256_cmp_ps::<_CMP_NLE_UQ>(nl, _mm256_setzero_ps())
}

/// Lane indices of the set bits of each 8-bit mask, in order (`vpermps` indices that pack
/// the lanes of a mask to the front).
const COMPRESS: [[u8; 8]; 256] = lane_tables(false);

/// For each 8-bit mask, the rank of each set lane among the set lanes (`vpermps` indices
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

/// `vpermps` indices from a table row.
#[inline]
#[target_feature(enable = "avx2,fma")]
fn permutation(row: [u8; 8]) -> __m256i {
    _mm256_cvtepu8_epi32(_mm_set1_epi64x(i64::from_le_bytes(row)))
}

/// Arguments listed by [`PowList::push`]: per light a spot factor and two faces' specular
/// factors, eight lanes each, plus room for one unpacked store.
const POW_ROOM: usize = MAX_LIGHTS * 3 * BATCH + 8;

/// The `pow` calls of one batch: the first pass lists the arguments of the lanes that need
/// one, packed, per group (light, term: 0 the spot factor, 1 + f face f's specular factor);
/// [`PowList::run`] computes them all, eight at a time; the third pass unpacks each group's
/// results ([`PowList::results`]; 0 in the lanes not listed). One list per thread, reused
/// (nothing to clear but the group masks).
struct PowList {
    x: [f32; POW_ROOM],
    y: [f32; POW_ROOM],
    n: usize,
    /// Per group: its first list entry and its lane mask.
    groups: [(u8, u8); MAX_LIGHTS * 3],
}

thread_local! {
    static POW_LIST: std::cell::RefCell<PowList> = const {
        std::cell::RefCell::new(PowList {
            x: [0.0; POW_ROOM],
            y: [0.0; POW_ROOM],
            n: 0,
            groups: [(0, 0); MAX_LIGHTS * 3],
        })
    };
}

/// The group of `term` of light `light`.
fn group(light: usize, term: usize) -> usize {
    light * 3 + term
}

impl PowList {
    /// Lists `pow(x, y)` for the lanes of `mask` (all bits set in a lane) as group `g`.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    fn push(&mut self, mask: V8, x: V8, y: V8, g: usize) {
        let bits = _mm256_movemask_ps(mask) as usize;
        let n = self.n;
        self.groups[g] = (n as u8, bits as u8);
        if bits == 0 {
            return;
        }
        let idx = permutation(COMPRESS[bits]);
        let (xs, ys) = (&mut self.x[n..n + 8], &mut self.y[n..n + 8]);
        // SAFETY: each destination is a slice of 8 × 4 bytes; storeu needs no alignment.
        unsafe {
            _mm256_storeu_ps(xs.as_mut_ptr(), _mm256_permutevar8x32_ps(x, idx));
            _mm256_storeu_ps(ys.as_mut_ptr(), _mm256_permutevar8x32_ps(y, idx));
        }
        self.n = n + bits.count_ones() as usize;
    }

    /// Replaces the listed arguments `x` by the results of `super::pow`: 0 for a zero base,
    /// else glibc's powf eight at a time ([`crate::tnl::powf::fast8`]; entries past `n` are
    /// computed and dropped), the lanes off its fast path through `super::pow` itself.
    #[target_feature(enable = "avx2,fma")]
    fn run(&mut self) {
        for g in (0..self.n).step_by(8) {
            let x: [f32; 8] = self.x[g..g + 8].try_into().unwrap();
            let y: [f32; 8] = self.y[g..g + 8].try_into().unwrap();
            let xv = load(x);
            let zero = _mm256_cmp_ps::<_CMP_EQ_OQ>(xv, _mm256_setzero_ps());
            let (v, ok) = crate::tnl::powf::fast8(xv, load(y));
            let mut v = lanes(_mm256_andnot_ps(zero, v));
            let listed = (0xffu32 >> 8usize.saturating_sub(self.n - g)) as u8;
            let rest = listed & !(ok | _mm256_movemask_ps(zero) as u8);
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

    /// Group `g`'s results in its lanes, 0 in the others.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    fn results(&self, g: usize) -> V8 {
        let (first, bits) = self.groups[g];
        if bits == 0 {
            return _mm256_setzero_ps();
        }
        let first = first as usize;
        let packed = load(self.x[first..first + 8].try_into().unwrap());
        let lane_bits = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
        let set = _mm256_and_si256(_mm256_set1_epi32(bits as i32), lane_bits);
        let mask = _mm256_castsi256_ps(_mm256_cmpeq_epi32(set, lane_bits));
        let v = _mm256_permutevar8x32_ps(packed, permutation(EXPAND[bits as usize]));
        _mm256_and_ps(v, mask)
    }
}

/// [`LightingSetup::light_batch`] in AVX2 lanes, in three passes so that no call interrupts
/// the lane code:
/// 1. per light: direction, distance attenuation, N·L and N·H; the `pow`s of the lit lanes
///    (spot factor, specular) listed with their arguments ([`PowList`]);
/// 2. the listed `pow`s;
/// 3. per light and face: the spot factor, then ambient, diffuse and specular summed in
///    `add_light`'s order.
#[target_feature(enable = "avx2,fma")]
pub(super) fn light_batch<const F: usize>(
    s: &LightingSetup,
    mats: &[Material; F],
    eye: &[Vec3; BATCH],
    n: &[Vec3; BATCH],
) -> [[(Vec4, Vec3); BATCH]; F] {
    let e = load3(eye);
    let nn = load3(n);
    let zero = _mm256_setzero_ps();
    let eye_dir = if s.local_viewer {
        let mut d = e;
        normalize(&mut d);
        d
    } else {
        [zero; 3]
    };
    let no_pow_spec =
        |l: &super::LightSetup| s.shininess_zero && !(l.attenuated || l.spot.is_some());
    let mut att = [splat(1.0); MAX_LIGHTS];
    let mut n_vp = [zero; MAX_LIGHTS];
    let (pri, sec) = POW_LIST.with_borrow_mut(|pows| {
        pows.n = 0;
        pows.groups = [(0, 0); MAX_LIGHTS * 3];
        // Pass 1.
        for (i, l) in s.lights.iter().enumerate() {
            // direction_and_attenuation
            let mut vp = splat3(l.pos);
            if l.positional {
                for c in 0..3 {
                    vp[c] = _mm256_sub_ps(vp[c], e[c]);
                }
                let len2 = dot(&vp, &vp);
                let rsq = _mm256_div_ps(splat(1.0), _mm256_sqrt_ps(len2));
                for c in vp.iter_mut() {
                    *c = _mm256_mul_ps(*c, rsq);
                }
                let d = _mm256_div_ps(splat(1.0), rsq);
                if l.attenuated {
                    let lin = _mm256_add_ps(splat(l.kc), _mm256_mul_ps(splat(l.kl), d));
                    let quad = _mm256_mul_ps(splat(l.kq), _mm256_mul_ps(d, d));
                    att[i] = _mm256_div_ps(splat(1.0), _mm256_add_ps(lin, quad));
                }
            }
            if let Some((dir, cos_cutoff, exponent)) = l.spot {
                // s = −VP·dir; the cone test first (strict), then |s|^e for the lanes inside.
                let sd = dot(&vp, &splat3(dir));
                let sv = _mm256_xor_ps(sd, splat(-0.0));
                let inside = _mm256_cmp_ps::<_CMP_GT_OQ>(sv, splat(cos_cutoff));
                let abs = _mm256_andnot_ps(splat(-0.0), sv);
                pows.push(inside, abs, splat(exponent), group(i, 0));
            }
            n_vp[i] = dot(&nn, &vp);
            if no_pow_spec(l) {
                continue; // the specular factor is 1 or 0
            }
            // The half vector's N·H, shared by the faces (unused with shininess 0).
            let n_h = if s.shininess_zero {
                zero
            } else {
                let h = if s.local_viewer {
                    let mut h = vp;
                    for c in 0..3 {
                        h[c] = _mm256_sub_ps(h[c], eye_dir[c]);
                    }
                    normalize(&mut h);
                    h
                } else if l.positional {
                    // vp + (0, 0, 1), component by component (+0 turns −0 into +0).
                    let mut h = [
                        _mm256_add_ps(vp[0], zero),
                        _mm256_add_ps(vp[1], zero),
                        _mm256_add_ps(vp[2], splat(1.0)),
                    ];
                    normalize(&mut h);
                    h
                } else {
                    splat3(l.half)
                };
                dot(&nn, &h)
            };
            for (f, m) in mats.iter().enumerate() {
                let nl = face(f, n_vp[i]);
                if s.shininess_zero {
                    pows.push(lit(nl), nl, nl, group(i, 1 + f));
                } else {
                    let nh = max0(face(f, n_h));
                    pows.push(lit(nl), nh, splat(m.shininess), group(i, 1 + f));
                }
            }
        }
        // Pass 2.
        pows.run();
        // Pass 3.
        let mut pri: [V3; F] = std::array::from_fn(|f| splat3(s.scene_color(&mats[f])));
        let mut sec: [V3; F] = [[zero; 3]; F];
        for (i, l) in s.lights.iter().enumerate() {
            let mut att = att[i];
            if l.spot.is_some() {
                // 0 outside the cone (no pow listed there).
                att = _mm256_mul_ps(att, pows.results(group(i, 0)));
            }
            for f in 0..F {
                let m = &mats[f];
                let nl = face(f, n_vp[i]);
                let spec = if no_pow_spec(l) {
                    _mm256_and_ps(lit(nl), splat(1.0))
                } else {
                    // 0 in the unlit lanes (no pow listed there).
                    pows.results(group(i, 1 + f))
                };
                let la = l.ambient * m.ambient.truncate();
                let ld = l.diffuse * m.diffuse.truncate();
                let lsp = l.specular * m.specular.truncate();
                let diff_att = _mm256_mul_ps(max0(nl), att);
                let spec_att = _mm256_mul_ps(spec, att);
                // Ambient, diffuse, specular, summed in add_light's order.
                for c in 0..3 {
                    let v = _mm256_add_ps(pri[f][c], _mm256_mul_ps(splat(la[c]), att));
                    pri[f][c] = _mm256_add_ps(v, _mm256_mul_ps(splat(ld[c]), diff_att));
                    let term = _mm256_mul_ps(splat(lsp[c]), spec_att);
                    if s.separate_specular {
                        sec[f][c] = _mm256_add_ps(sec[f][c], term);
                    } else {
                        pri[f][c] = _mm256_add_ps(pri[f][c], term);
                    }
                }
            }
        }
        (pri, sec)
    });
    std::array::from_fn(|f| {
        let p = [lanes(pri[f][0]), lanes(pri[f][1]), lanes(pri[f][2])];
        let q = [lanes(sec[f][0]), lanes(sec[f][1]), lanes(sec[f][2])];
        std::array::from_fn(|k| {
            let pv = Vec3::new(p[0][k], p[1][k], p[2][k]);
            let sv = Vec3::new(q[0][k], q[1][k], q[2][k]);
            s.face_colors(pv, sv, &mats[f])
        })
    })
}
