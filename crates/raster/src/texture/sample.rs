//! Texture lookups of a 2×2 quad as llvmpipe's generated fragment shader does them
//! (gallivm lp_bld_sample_soa.c / lp_bld_sample_aos.c / lp_bld_sample.c), ported from the
//! verified reference model ref_sample.c (FINDINGS §1–§6; docs/mesa-findings.md). Function
//! names follow the model's. Every operation is one f32 operation as in the model, which is
//! compiled without contraction: only `fma_f32` is fused.

// Index loops over lanes and texel corners mirror the reference model line by line.
#![allow(clippy::needless_range_loop)]

use super::format::Swizzle;
use super::image::Texels;
use super::{minify, CompareFunc, Filter, MipFilter, Sampler, Target, Texture, Wrap};
use crate::convert::fma_f32;
use crate::wide::{F32x8, I32x8};

// ------------------------------------------------------------------ x86 primitives

/// cvttps2dq: truncation; out of range and NaN give i32::MIN.
#[inline(always)]
pub(crate) fn cvtt(x: f32) -> i32 {
    if !(x > -2147483904.0 && x < 2147483648.0) {
        return i32::MIN;
    }
    x as i32
}

/// cvtps2dq with round-to-nearest-even; out of range and NaN give i32::MIN.
#[inline(always)]
pub(crate) fn cvtr(x: f32) -> i32 {
    if !(-2147483648.0..2147483648.0).contains(&x) {
        return i32::MIN;
    }
    x.round_ties_even() as i32
}

/// minps/maxps operand order: lp_build_min(a, b) = a < b ? a : b (NaN a → b).
#[inline(always)]
fn fmin_(a: f32, b: f32) -> f32 {
    if a < b {
        a
    } else {
        b
    }
}

#[inline(always)]
fn fmax_(a: f32, b: f32) -> f32 {
    if a > b {
        a
    } else {
        b
    }
}

#[inline(always)]
fn iclamp(a: i32, lo: i32, hi: i32) -> i32 {
    a.max(lo).min(hi)
}

/// roundps floor then cvttps2dq.
#[inline(always)]
fn ifloor_(x: f32) -> i32 {
    cvtt(x.floor())
}

/// lp_build_fract.
#[inline(always)]
fn fract_(x: f32) -> f32 {
    x - x.floor()
}

/// lp_build_fract_safe: fract clamped below 1.
#[inline(always)]
fn fract_safe(x: f32) -> f32 {
    fmin_(fract_(x), 0.99999994)
}

#[inline(always)]
fn is_pot(v: u32) -> bool {
    v & v.wrapping_sub(1) == 0
}

/// The SoA texel lerp: llvm.fmuladd, fused on an FMA CPU.
#[inline(always)]
fn lerpf(w: f32, a: f32, b: f32) -> f32 {
    fma_f32(w, b - a, a)
}

/// lp_build_lerp on unorm8 with pre-scaled 8-bit weights (pmulhrsw):
/// `a + ((w·(b−a)·128 + 0x4000) >> 15)`, mod 256: the model's rule, which the samplers apply
/// as [`lerp8x4`] (tested against it).
#[cfg_attr(not(test), allow(dead_code))]
#[inline(always)]
pub(crate) fn lerp8(w: i32, a: u32, b: u32) -> u32 {
    let d = b as i32 - a as i32;
    let r = (w * d * 128 + 0x4000) >> 15;
    (a.wrapping_add(r as u32)) & 0xff
}

/// [`lerp8`] on the four bytes of two RGBA8 words at once. With `0 ≤ w ≤ 255`,
/// `a + floor((w·(b−a) + 128)/256) = (a·(256−w) + b·w + 128) >> 8`, a non-negative sum below
/// 2^16, so two channels fit in the 16-bit halves of a u32 without carries.
#[inline(always)]
pub(crate) fn lerp8x4(w: u32, a: u32, b: u32) -> u32 {
    const M: u32 = 0x00FF_00FF;
    let iw = 256 - w;
    let lo = (((a & M) * iw + (b & M) * w + 0x0080_0080) >> 8) & M;
    let hi = (((a >> 8) & M) * iw + ((b >> 8) & M) * w + 0x0080_0080) & !M;
    lo | hi
}

/// fast_log2 (lp_build_fast_log2): (exponent − 1) + mantissa in [1, 2).
#[inline(always)]
fn fast_log2(x: f32) -> f32 {
    let b = x.to_bits();
    let ip = (((b >> 23) & 255) as i32 - 128) as f32;
    let fp = f32::from_bits((b & 0x7f_ffff) | 0x3f80_0000);
    ip + fp
}

/// The texel float of an n-bit unorm value (lp_build_unsigned_norm_to_float).
#[inline(always)]
fn unorm_to_float(v: u32, bits: u32) -> f32 {
    if bits <= 24 {
        let scale = (1.0 / ((1u64 << bits) - 1) as f64) as f32;
        return v as f32 * scale;
    }
    // 32 bits: the top 23 bits or'ed into 1.0's mantissa.
    let r = v >> (bits - 23);
    let ub = (1u64 << 23) as f64;
    let scale = (ub / (ub - 1.0)) as f32;
    let f = f32::from_bits(r | 1.0f32.to_bits()) - 1.0;
    f * scale
}

/// (float)(1/255): the AoS result's conversion to float (lp_build_rgba8_to_fi32_soa).
const INV_255: f32 = (1.0f64 / 255.0) as f32;

// ------------------------------------------------------------------ LOD state

#[derive(Clone, Copy, Debug, Default)]
struct Lod {
    /// Minification.
    positive: bool,
    /// Integer LOD (MIPMAP_NEAREST: rounded, MIPMAP_LINEAR: floor).
    ipart: i32,
    /// MIPMAP_LINEAR weight before the level clamp.
    fpart: f32,
}

/// lp_build_sample's static LOD decisions.
#[derive(Clone, Copy, Debug, Default)]
struct LodState {
    min_max_lod_equal: bool,
    apply_min_lod: bool,
    apply_max_lod: bool,
    lod_bias_non_zero: bool,
}

fn lod_state(s: &Sampler, mip: MipFilter) -> LodState {
    let mut st = LodState {
        lod_bias_non_zero: s.lod_bias != 0.0,
        ..LodState::default()
    };
    if mip != MipFilter::None || s.min_img_filter != s.mag_img_filter {
        if s.min_lod == s.max_lod {
            st.min_max_lod_equal = true;
        } else {
            st.apply_min_lod = s.min_lod > 0.0;
            st.apply_max_lod = s.max_lod < 15.0;
        }
    }
    st
}

/// Per-pixel state after LOD selection.
#[derive(Clone, Copy, Debug, Default)]
struct Px {
    c: [f32; 3],
    /// Shadow reference (projected).
    refv: f32,
    face: usize,
    lod: Lod,
    lvl0: u32,
    lvl1: u32,
    fpart: f32,
}

/// Result of the cube-face lookup of one pixel.
#[derive(Clone, Copy, Debug, Default)]
struct CubePx {
    s: f32,
    t: f32,
    face: usize,
    rho: f32,
}

/// Sign flips of the face coordinates by the major axis' sign bit.
#[inline(always)]
fn cube_map_dir(axis: usize, neg: bool, s: f32, t: f32, r: f32) -> (f32, f32) {
    match axis {
        0 => (if neg { r } else { -r }, -t),
        1 => (s, if neg { -r } else { r }),
        _ => (if neg { -s } else { s }, -t),
    }
}

/// lp_build_cube_lookup for the four pixels.
fn cube_lookup(c: &[[f32; 3]; 4], need_derivs: bool, size: [f32; 2]) -> [CubePx; 4] {
    let mut out = [CubePx::default(); 4];
    for p in 0..4 {
        let [s, t, r] = c[p];
        let (as_, at, ar) = (s.abs(), t.abs(), r.abs());
        let sel0 = as_ > at;
        let sel1 = ar >= fmax_(as_, at);
        let axis = if sel1 {
            2
        } else if sel0 {
            0
        } else {
            1
        };
        let ma = [s, t, r][axis];
        let neg = ma.to_bits() >> 31 != 0;
        let (fs, ft) = cube_map_dir(axis, neg, s, t, r);
        out[p].face = axis * 2 + neg as usize;
        if !need_derivs {
            let am = ma.abs();
            let imapos = if am > 0.0 { 0.5 / am } else { 0.0 };
            out[p].s = fs * imapos + 0.5;
            out[p].t = ft * imapos + 0.5;
            continue;
        }
        let ima = 1.0 / ma;
        let imahalf = 0.5 * ima;
        let imahalfpos = imahalf.abs();
        let (row, col) = (p >> 1, p & 1);
        let mut ddx = [0f32; 3];
        let mut ddy = [0f32; 3];
        for i in 0..3 {
            ddx[i] = c[row * 2 + 1][i] - c[row * 2][i];
            ddy[i] = c[2 + col][i] - c[col][i];
        }
        let (madx, mady) = (ddx[axis], ddy[axis]);
        let (fsdx, ftdx) = cube_map_dir(axis, neg, ddx[0], ddx[1], ddx[2]);
        let (fsdy, ftdy) = cube_map_dir(axis, neg, ddy[0], ddy[1], ddy[2]);
        let mxd = madx * ima;
        let myd = mady * ima;
        let dsdx = (fsdx - mxd * fs) * imahalf;
        let dtdx = (ftdx - mxd * ft) * imahalf;
        let dsdy = (fsdy - myd * fs) * imahalf;
        let dtdy = (ftdy - myd * ft) * imahalf;
        out[p].s = fs * imahalfpos + 0.5;
        out[p].t = ft * imahalfpos + 0.5;
        let a = size[0] * dsdx;
        let b = size[1] * dtdx;
        let cc = size[0] * dsdy;
        let d = size[1] * dtdy;
        let rx = a * a + b * b;
        let ry = cc * cc + d * d;
        let mut rho = fmax_(rx, ry);
        if rho.to_bits() & 0x7f80_0000 == 0x7f80_0000 {
            rho = 0.0;
        }
        out[p].rho = rho;
    }
    out
}

// ------------------------------------------------------------------ the bound unit

/// How SoA fetches turn a stored texel into floats: per RGBA channel a right shift of the
/// stored value, a scale, or a constant.
#[derive(Clone, Copy, Debug)]
struct SoaFetch {
    shift: [u32; 4],
    scale: [f32; 4],
    konst: [Option<f32>; 4],
    /// Depth: bits of the value.
    depth_bits: u32,
}

/// One image of the bound texture as the samplers read it.
#[derive(Clone, Copy, Debug)]
struct Level<'a> {
    texels: &'a Texels,
    /// Level size (from the resource's size0).
    dims: [i32; 3],
}

/// A texture bound with a sampler, with the per-draw decisions made once: which path samples
/// (AoS 8-bit or SoA float), the LOD shortcuts, POT flags, level sizes. Build one per draw and
/// call [`Unit::sample_quad`] per quad.
#[derive(Clone, Debug)]
pub struct Unit<'a> {
    texture: &'a Texture,
    sampler: Sampler,
    target: Target,
    dims: usize,
    aos: bool,
    /// The effective mip filter (a single-level view with MAX_LOD > 0 has none).
    mip: MipFilter,
    lod_st: LodState,
    need_lod: bool,
    /// Wraps of s, t, r (cube faces forced to CLAMP_TO_EDGE).
    wraps: [Wrap; 3],
    pots: [bool; 3],
    /// LOD size: `minify(size0, first_level)` as f32.
    size_base: [f32; 3],
    first: u32,
    last: u32,
    /// Border colour clamped to [0, 1].
    border: [f32; 4],
    /// Which RGBA channels the format has (border replaces only those).
    has_chan: [bool; 4],
    soa: SoaFetch,
    /// Sampled RGBA channel index per output channel, 4 = zero, 5 = one.
    view: [u8; 4],
    /// `levels[(level − first)·faces + face]`.
    levels: Vec<Level<'a>>,
    faces: usize,
    /// The eight-lane form of AoS LINEAR quads applies ([`Unit::aos_linear_lanes`]).
    lanes: bool,
}

/// lp_build_sample_wrap... for AoS NEAREST.
#[inline(always)]
fn aos_wrap_nearest(coord: f32, len: i32, pot: bool, wrap: Wrap) -> i32 {
    let u = coord * len as f32;
    let i = ifloor_(u);
    if wrap == Wrap::Repeat {
        if pot {
            return i & (len - 1);
        }
        let f = fract_safe(coord) * len as f32;
        return cvtt(f);
    }
    iclamp(i, 0, len - 1)
}

/// AoS LINEAR: (i0, i1, 8-bit weight).
#[inline(always)]
fn aos_wrap_linear(coord: f32, len: i32, pot: bool, wrap: Wrap) -> (i32, i32, i32) {
    if wrap == Wrap::Repeat && !pot {
        // lp_build_coord_repeat_npot_linear_int
        let f = fract_(coord) * len as f32;
        let f = f * 256.0;
        let u = cvtr(f).wrapping_sub(128);
        let w = u & 255;
        let mut c0 = u >> 8;
        if c0 < 0 {
            c0 = len - 1;
        }
        c0 = c0.min(len - 1);
        let i1 = if c0 != len - 1 { c0 + 1 } else { 0 };
        return (c0, i1, w);
    }
    let u = coord * (len.wrapping_mul(256)) as f32;
    let uu = cvtr(u).wrapping_sub(128);
    let c0 = uu >> 8;
    let w = uu & 255;
    if wrap == Wrap::Repeat {
        let c0 = c0 & (len - 1);
        let i1 = if c0 != len - 1 { c0 + 1 } else { 0 };
        (c0, i1, w)
    } else {
        let lm = c0 >= 0;
        let um = c0 < len - 1;
        let mut c = if lm { c0 } else { 0 };
        c = if um { c } else { len - 1 };
        (c, if lm && um { c + 1 } else { c }, w)
    }
}

/// [`aos_wrap_linear`] in lanes for REPEAT (POT sizes) and CLAMP_TO_EDGE.
#[inline(always)]
fn wrap_linear_lanes(coord: F32x8, len: I32x8, wrap: Wrap) -> (I32x8, I32x8, I32x8) {
    let one = I32x8::splat(1);
    let u = (coord * F32x8::from_i32(len * I32x8::splat(256))).round_i32() - I32x8::splat(128);
    let c0 = u.shr::<8>();
    let w = u & I32x8::splat(255);
    let last = len - one;
    if wrap == Wrap::Repeat {
        let c0 = c0 & last;
        (c0, I32x8::select(c0.eq(last), I32x8::zero(), c0 + one), w)
    } else {
        let lm = c0.gt(I32x8::splat(-1));
        let um = last.gt(c0);
        let c = I32x8::select(um, I32x8::select(lm, c0, I32x8::zero()), last);
        (c, I32x8::select(lm & um, c + one, c), w)
    }
}

/// [`lerp8x4`] in lanes.
#[inline(always)]
fn lerp8_lanes(w: I32x8, a: I32x8, b: I32x8) -> I32x8 {
    let m = I32x8::splat(0x00FF_00FF);
    let half = I32x8::splat(0x0080_0080);
    let iw = I32x8::splat(256) - w;
    let lo = ((a & m) * iw + (b & m) * w + half).shr::<8>() & m;
    let hi = m.andnot((a.shr::<8>() & m) * iw + (b.shr::<8>() & m) * w + half);
    lo | hi
}

/// lp_build_coord_mirror (posOnly).
#[inline(always)]
fn coord_mirror(coord: f32) -> f32 {
    let c = coord * 0.5;
    let f = c.round_ties_even();
    let f = c - f;
    let c = f + f;
    fmax_(c.abs(), 0.0)
}

#[inline(always)]
fn soa_wrap_nearest(coord: f32, len: i32, pot: bool, wrap: Wrap) -> i32 {
    let lf = len as f32;
    match wrap {
        Wrap::Repeat => {
            if pot {
                ifloor_(coord * lf) & (len - 1)
            } else {
                cvtt(fract_safe(coord) * lf)
            }
        }
        Wrap::Clamp | Wrap::ClampToEdge => iclamp(cvtt(coord * lf), 0, len - 1),
        Wrap::ClampToBorder => ifloor_(coord * lf),
        Wrap::MirrorRepeat => cvtt(coord_mirror(coord) * lf).min(len - 1),
    }
}

/// SoA LINEAR: (x0, x1, weight).
#[inline(always)]
fn soa_wrap_linear(coord: f32, len: i32, pot: bool, wrap: Wrap) -> (i32, i32, f32) {
    let lf = len as f32;
    match wrap {
        Wrap::Repeat => {
            if pot {
                let u = coord * lf - 0.5;
                let fl = u.floor();
                let c0 = cvtt(fl);
                (c0 & (len - 1), c0.wrapping_add(1) & (len - 1), u - fl)
            } else {
                let u = fract_(coord) * lf - 0.5;
                let neg = u < 0.0;
                let fl = u.floor();
                let mut c0 = cvtt(fl);
                if neg {
                    c0 = len - 1;
                }
                (
                    c0,
                    if c0 != len - 1 { c0.wrapping_add(1) } else { 0 },
                    u - fl,
                )
            }
        }
        Wrap::Clamp => {
            let u = fmin_(fmax_(coord * lf, 0.0), lf) - 0.5;
            let fl = u.floor();
            let c0 = cvtt(fl);
            (c0, c0.wrapping_add(1), u - fl)
        }
        Wrap::ClampToEdge => {
            let u = fmax_(fmin_(coord * lf, lf) - 0.5, 0.0);
            let fl = u.floor();
            let c0 = cvtt(fl);
            (c0, c0.wrapping_add(1).min(len - 1), u - fl)
        }
        Wrap::ClampToBorder => {
            let u = coord * lf - 0.5;
            let fl = u.floor();
            let c0 = cvtt(fl);
            (c0, c0.wrapping_add(1), u - fl)
        }
        Wrap::MirrorRepeat => {
            let u = coord_mirror(coord) * lf - 0.5;
            let fl = u.floor();
            let c0 = cvtt(fl);
            (c0.max(0), c0.wrapping_add(1).min(len - 1), u - fl)
        }
    }
}

/// lp_build_sample_comparefunc: `p FUNC t`, ordered except NOTEQUAL.
#[inline(always)]
fn cmpf(func: CompareFunc, p: f32, t: f32) -> bool {
    match func {
        CompareFunc::Never => false,
        CompareFunc::Less => p < t,
        CompareFunc::Equal => p == t,
        CompareFunc::Lequal => p <= t,
        CompareFunc::Greater => p > t,
        CompareFunc::NotEqual => p != t,
        CompareFunc::Gequal => p >= t,
        CompareFunc::Always => true,
    }
}

/// lp_build_masklerp: `(m1 ? w : 0) + (m0 ? 1−w : 0)`.
#[inline(always)]
fn masklerp(w: f32, m0: bool, m1: bool) -> f32 {
    let w2 = 1.0 - w;
    (if m1 { w } else { 0.0 }) + (if m0 { w2 } else { 0.0 })
}

impl<'a> Unit<'a> {
    /// Binds `sampler` to `texture`.
    pub fn new(texture: &'a Texture, sampler: &Sampler) -> Unit<'a> {
        let s = *sampler;
        let target = texture.target();
        let dims = target.dims();
        let format = texture.format();
        // lp_build_sample_soa_code: level_zero_only (view last_level == 0) && max_lod > 0 → NONE.
        let mip = if texture.last_level() == 0 && s.max_lod > 0.0 {
            MipFilter::None
        } else {
            s.min_mip_filter
        };
        let mut wraps = s.wrap;
        if target == Target::Cube {
            wraps[0] = Wrap::ClampToEdge;
            wraps[1] = Wrap::ClampToEdge;
        }
        let simple = |w: Wrap| w == Wrap::Repeat || w == Wrap::ClampToEdge;
        let aos = format.is_small()
            && s.compare.is_none()
            && simple(wraps[0])
            && (dims < 2 || simple(wraps[1]))
            && (dims < 3 || simple(wraps[2]))
            && !(target == Target::Cube
                && mip != MipFilter::None
                && s.min_img_filter != s.mag_img_filter);
        let size0 = texture.size0();
        let first = texture.first_level();
        let fsw = format.swizzle();
        let bits = format.bits();
        let mut soa = SoaFetch {
            shift: [0; 4],
            scale: [0.0; 4],
            konst: [None; 4],
            depth_bits: u32::from(bits[0]),
        };
        let mut has_chan = [false; 4];
        for c in 0..4 {
            match fsw[c] {
                Swizzle::Zero => soa.konst[c] = Some(0.0),
                Swizzle::One => soa.konst[c] = Some(1.0),
                Swizzle::Channel(i) => {
                    has_chan[c] = true;
                    let n = u32::from(bits[i as usize]);
                    soa.scale[c] = (1.0 / ((1u64 << n) - 1) as f64) as f32;
                    soa.shift[c] = if format.is_small() { 8 - n } else { 0 };
                }
            }
        }
        let view = s.view_swizzle.map(|v| match v {
            Swizzle::Channel(i) => i,
            Swizzle::Zero => 4,
            Swizzle::One => 5,
        });
        let border = s.border.map(|b| fmin_(fmax_(b, 0.0), 1.0));
        let faces = target.faces();
        let mut levels = Vec::with_capacity((texture.last_level() - first + 1) as usize * faces);
        for l in first..=texture.last_level() {
            let ls = super::level_size(target, size0, l);
            for f in 0..faces {
                levels.push(Level {
                    texels: &texture.image(l, f).texels,
                    dims: [ls[0] as i32, ls[1] as i32, ls[2] as i32],
                });
            }
        }
        let lane_wrap = |i: usize| match wraps[i] {
            Wrap::ClampToEdge => true,
            Wrap::Repeat => is_pot(size0[i]),
            _ => false,
        };
        let lanes = aos && target == Target::D2 && lane_wrap(0) && lane_wrap(1);
        Unit {
            lanes,
            texture,
            sampler: s,
            target,
            dims,
            aos,
            mip,
            lod_st: lod_state(&s, mip),
            need_lod: s.min_img_filter != s.mag_img_filter || mip != MipFilter::None,
            wraps,
            pots: [is_pot(size0[0]), is_pot(size0[1]), is_pot(size0[2])],
            size_base: [
                minify(size0[0], first) as f32,
                minify(size0[1], first) as f32,
                minify(size0[2], first) as f32,
            ],
            first,
            last: texture.last_level(),
            border,
            has_chan,
            soa,
            view,
            levels,
            faces,
        }
    }

    /// [`Unit::new`] without the eight-lane form of the common AoS case: every quad goes
    /// through the per-pixel code that mirrors the reference model (for equivalence tests and
    /// the reference path).
    pub fn reference(texture: &'a Texture, sampler: &Sampler) -> Unit<'a> {
        let mut u = Unit::new(texture, sampler);
        u.lanes = false;
        u
    }

    /// Whether llvmpipe takes its AoS 8-bit fixed-point path for this pair (FINDINGS §1);
    /// otherwise the SoA float path.
    pub fn uses_aos(&self) -> bool {
        self.aos
    }

    /// Whether [`Unit::sample_quad`] reads its `partner` quad: only on the SoA path with
    /// MIN_FILTER ≠ MAG_FILTER (8-wide min/mag pairing, FINDINGS §3.6). When false the caller
    /// may pass None and skip interpolating the partner.
    pub fn needs_partner(&self) -> bool {
        !self.aos && self.sampler.min_img_filter != self.sampler.mag_img_filter
    }

    // -------------------------------------------------------------- LOD

    fn lod_from_rho(&self, rho: f32, squared: bool) -> Lod {
        let st = &self.lod_st;
        let s = &self.sampler;
        let mut l = Lod::default();
        let mut lod;
        if st.min_max_lod_equal {
            lod = s.min_lod;
        } else {
            if !st.lod_bias_non_zero
                && !st.apply_max_lod
                && !st.apply_min_lod
                && matches!(self.mip, MipFilter::None | MipFilter::Nearest)
            {
                if squared {
                    // lp_build_ilog2_sqrt: (exponent(rho²) + 1) >> 1
                    let e = ((rho.to_bits() >> 23) & 255) as i32 - 126;
                    l.ipart = e >> 1;
                } else {
                    // lp_build_ilog2: exponent(rho·√2)
                    let x = rho * std::f32::consts::SQRT_2;
                    l.ipart = ((x.to_bits() >> 23) & 255) as i32 - 127;
                }
                l.positive = rho > 1.0;
                return l;
            }
            let rho = if squared { rho } else { rho * rho };
            lod = fast_log2(rho) * 0.5;
            if st.lod_bias_non_zero {
                lod += s.lod_bias;
            }
            if st.apply_max_lod {
                lod = fmin_(lod, s.max_lod);
            }
            if st.apply_min_lod {
                lod = fmax_(lod, s.min_lod);
            }
        }
        l.positive = lod > 0.0;
        if self.mip == MipFilter::Linear {
            let fl = lod.floor();
            l.fpart = lod - fl;
            l.ipart = cvtt(fl);
        } else {
            l.ipart = cvtr(lod);
        }
        l
    }

    /// rho of a quad (not cube): 1D `max(|ds/dx|, |ds/dy|)·w`, else the squared form.
    fn quad_rho(&self, c: &[[f32; 3]; 4]) -> (f32, bool) {
        if self.dims == 1 {
            let dx = c[1][0] - c[0][0];
            let dy = c[2][0] - c[0][0];
            return (fmax_(dx.abs(), dy.abs()) * self.size_base[0], false);
        }
        let mut rx = 0.0f32;
        let mut ry = 0.0f32;
        for i in 0..self.dims {
            let dx = (c[1][i] - c[0][i]) * self.size_base[i];
            let dy = (c[2][i] - c[0][i]) * self.size_base[i];
            let (dx2, dy2) = (dx * dx, dy * dy);
            if i == 0 {
                rx = dx2;
                ry = dy2;
            } else {
                rx += dx2;
                ry += dy2;
            }
        }
        (fmax_(rx, ry), true)
    }

    fn levels_from_lod(&self, px: &mut Px) {
        let first = self.first as i32;
        let last = self.last as i32;
        px.lvl0 = self.first;
        px.lvl1 = self.first;
        px.fpart = 0.0;
        match self.mip {
            MipFilter::Nearest => {
                px.lvl0 = iclamp(px.lod.ipart.wrapping_add(first), first, last) as u32;
            }
            MipFilter::Linear => {
                let l0 = px.lod.ipart.wrapping_add(first);
                if l0 < first {
                    // l0 = l1 = first, f = 0
                } else if l0 >= last {
                    px.lvl0 = self.last;
                    px.lvl1 = self.last;
                } else {
                    px.lvl0 = l0 as u32;
                    px.lvl1 = l0 as u32 + 1;
                    px.fpart = px.lod.fpart;
                }
            }
            MipFilter::None => {}
        }
    }

    /// Coordinates, faces and LOD of a quad's pixels.
    fn quad_setup(&self, tc: &[[f32; 4]; 4]) -> [Px; 4] {
        let mut c = [[0f32; 3]; 4];
        for p in 0..4 {
            // nir_lower_tex project_src: frcp then fmul
            let rq = 1.0 / tc[p][3];
            for i in 0..3 {
                c[p][i] = tc[p][i] * rq;
            }
        }
        let mut ps = [Px::default(); 4];
        if self.target == Target::Cube {
            let need_derivs = self.need_lod && !self.lod_st.min_max_lod_equal;
            let cp = cube_lookup(&c, need_derivs, [self.size_base[0], self.size_base[1]]);
            let mut lod = Lod::default();
            for p in 0..4 {
                ps[p].c = [cp[p].s, cp[p].t, 0.0];
                ps[p].face = cp[p].face;
                if self.need_lod {
                    // per-pixel LOD with mipmapping, else per quad (pixel 0)
                    let src = if self.mip != MipFilter::None { p } else { 0 };
                    lod = self.lod_from_rho(cp[src].rho, true);
                }
                ps[p].lod = lod;
            }
        } else {
            let lod = if self.need_lod {
                let (rho, squared) = self.quad_rho(&c);
                self.lod_from_rho(rho, squared)
            } else {
                Lod::default()
            };
            for p in 0..4 {
                ps[p].c = c[p];
                // ff_fragment_shader.cpp: comparator = texcoord[coords]: 1D t, 2D r
                ps[p].refv = if self.target == Target::D1 {
                    c[p][1]
                } else {
                    c[p][2]
                };
                ps[p].lod = lod;
            }
        }
        for px in ps.iter_mut() {
            self.levels_from_lod(px);
        }
        ps
    }

    // -------------------------------------------------------------- level sampling

    #[inline(always)]
    fn level(&self, lvl: u32, face: usize) -> &Level<'a> {
        &self.levels[(lvl - self.first) as usize * self.faces + face]
    }

    /// AoS sampling of one level: the filtered, widened RGBA8 word (r in the low byte).
    #[inline(always)]
    fn aos_sample_level(&self, filter: Filter, lvl: u32, face: usize, c: &[f32; 3]) -> u32 {
        let l = self.level(lvl, face);
        let Texels::Small(words) = l.texels else {
            unreachable!("AoS path on a format wider than 8 bits")
        };
        let [w, h, d] = l.dims;
        let dims = self.dims;
        let at = |x: i32, y: i32, z: i32| words[((z * h + y) * w + x) as usize];
        if filter == Filter::Nearest {
            let x = aos_wrap_nearest(c[0], w, self.pots[0], self.wraps[0]);
            let y = if dims >= 2 {
                aos_wrap_nearest(c[1], h, self.pots[1], self.wraps[1])
            } else {
                0
            };
            let z = if dims >= 3 {
                aos_wrap_nearest(c[2], d, self.pots[2], self.wraps[2])
            } else {
                0
            };
            return at(x, y, z);
        }
        let (x0, x1, wx) = aos_wrap_linear(c[0], w, self.pots[0], self.wraps[0]);
        let wx = wx as u32;
        if dims == 1 {
            return lerp8x4(wx, at(x0, 0, 0), at(x1, 0, 0));
        }
        let (y0, y1, wy) = aos_wrap_linear(c[1], h, self.pots[1], self.wraps[1]);
        let wy = wy as u32;
        let plane = |z: i32| {
            let a = lerp8x4(wx, at(x0, y0, z), at(x1, y0, z));
            let b = lerp8x4(wx, at(x0, y1, z), at(x1, y1, z));
            lerp8x4(wy, a, b)
        };
        if dims == 2 {
            return plane(0);
        }
        let (z0, z1, wz) = aos_wrap_linear(c[2], d, self.pots[2], self.wraps[2]);
        lerp8x4(wz as u32, plane(z0), plane(z1))
    }

    /// The AoS LINEAR filter of a whole 2D quad in eight lanes: pixels 0–3 on the quad's
    /// level 0 and, when MIPMAP_LINEAR blends, pixels 0–3 on level 1 (the LOD is per quad, so
    /// the levels and the mip weight are the quad's). The same rules as
    /// [`Unit::aos_sample_level`] (REPEAT on POT sizes and CLAMP_TO_EDGE only), as lane
    /// operations; tests/texture_diff.rs checks both forms against the model.
    fn aos_linear_lanes(&self, ps: &[Px; 4], mip_linear: bool) -> [u32; 4] {
        let q = &ps[0];
        let w8 = if mip_linear { cvtt(q.fpart * 256.0) } else { 0 };
        let l0 = self.level(q.lvl0, 0);
        let l1 = if w8 > 0 { self.level(q.lvl1, 0) } else { l0 };
        let (Texels::Small(t0), Texels::Small(t1)) = (l0.texels, l1.texels) else {
            unreachable!("AoS path on a format wider than 8 bits")
        };
        let lane = |f: &dyn Fn(usize) -> f32| F32x8::new(std::array::from_fn(|k| f(k & 3)));
        let s = lane(&|p| ps[p].c[0]);
        let t = lane(&|p| ps[p].c[1]);
        let two = |a: i32, b: i32| I32x8::new([a, a, a, a, b, b, b, b]);
        let lw = two(l0.dims[0], l1.dims[0]);
        let lh = two(l0.dims[1], l1.dims[1]);
        let (x0, x1, wx) = wrap_linear_lanes(s, lw, self.wraps[0]);
        let (y0, y1, wy) = wrap_linear_lanes(t, lh, self.wraps[1]);
        let (r0, r1) = (y0 * lw, y1 * lw);
        let fetch = |i: I32x8| {
            let i = i.to_array();
            I32x8::new(std::array::from_fn(|k| {
                (if k < 4 {
                    t0[i[k] as usize]
                } else {
                    t1[i[k] as usize]
                }) as i32
            }))
        };
        let top = lerp8_lanes(wx, fetch(r0 + x0), fetch(r0 + x1));
        let bot = lerp8_lanes(wx, fetch(r1 + x0), fetch(r1 + x1));
        let r = lerp8_lanes(wy, top, bot).to_array();
        std::array::from_fn(|p| {
            if w8 > 0 {
                lerp8x4(w8 as u32, r[p] as u32, r[p + 4] as u32)
            } else {
                r[p] as u32
            }
        })
    }

    /// SoA texel as floats (the format swizzle applied; depth as (d, d, d, 1)).
    #[inline(always)]
    fn fetch_f(&self, l: &Level<'_>, x: i32, y: i32, z: i32) -> [f32; 4] {
        let at = ((z * l.dims[1] + y) * l.dims[0] + x) as usize;
        let f = &self.soa;
        match l.texels {
            Texels::Depth(v) => {
                let d = unorm_to_float(v[at], f.depth_bits);
                [d, d, d, 1.0]
            }
            Texels::Small(v) => {
                let w = v[at].to_le_bytes();
                let mut out = [0f32; 4];
                for c in 0..4 {
                    out[c] = match f.konst[c] {
                        Some(k) => k,
                        None => (u32::from(w[c]) >> f.shift[c]) as f32 * f.scale[c],
                    };
                }
                out
            }
            Texels::Wide(v) => {
                let t = v[at];
                let mut out = [0f32; 4];
                for c in 0..4 {
                    out[c] = match f.konst[c] {
                        Some(k) => k,
                        None => u32::from(t[c]) as f32 * f.scale[c],
                    };
                }
                out
            }
        }
    }

    fn wrap_uses_border(&self, wrap: Wrap) -> bool {
        match wrap {
            Wrap::ClampToBorder => true,
            Wrap::Clamp => {
                !(self.sampler.min_img_filter == Filter::Nearest
                    && self.sampler.mag_img_filter == Filter::Nearest)
            }
            _ => false,
        }
    }

    /// lp_build_sample_texel_soa: fetch, with the border colour replacing the channels the
    /// format has when a border-wrapped coordinate is outside the image.
    fn soa_texel(&self, l: &Level<'_>, xyz: [i32; 3]) -> [f32; 4] {
        let lens = &l.dims;
        let mut ub = false;
        let mut q = xyz;
        for i in 0..self.dims {
            if xyz[i] < 0 || xyz[i] >= lens[i] {
                if self.wrap_uses_border(self.wraps[i]) {
                    ub = true;
                } else {
                    // Only NaN/infinite coordinates get here (REPEAT NPOT LINEAR); llvmpipe
                    // would read outside the image. Read the nearest edge texel instead.
                    q[i] = xyz[i].clamp(0, lens[i] - 1);
                }
            }
        }
        if ub {
            q = [0, 0, 0];
        }
        let mut out = self.fetch_f(l, q[0], q[1], q[2]);
        if ub {
            if self.texture.format().is_depth() {
                out[0] = self.border[0];
            } else {
                for c in 0..4 {
                    if self.has_chan[c] {
                        out[c] = self.border[c];
                    }
                }
            }
        }
        out
    }

    fn soa_sample_level(
        &self,
        filter: Filter,
        lvl: u32,
        face: usize,
        c: &[f32; 3],
        refv: f32,
        emulate_nearest: bool,
    ) -> [f32; 4] {
        let dims = self.dims;
        let l = self.level(lvl, face);
        let lens = l.dims;
        let compare = self.sampler.compare;
        let refv = if compare.is_some() {
            fmin_(fmax_(refv, 0.0), 1.0)
        } else {
            refv
        };
        if filter == Filter::Nearest {
            let mut xyz = [0i32; 3];
            for i in 0..dims {
                xyz[i] = soa_wrap_nearest(c[i], lens[i], self.pots[i], self.wraps[i]);
            }
            let out = self.soa_texel(l, xyz);
            if let Some(func) = compare {
                let r = if cmpf(func, refv, out[0]) { 1.0 } else { 0.0 };
                return [r; 4];
            }
            return out;
        }
        let mut x0 = [0i32; 3];
        let mut x1 = [0i32; 3];
        let mut wt = [0f32; 3];
        for i in 0..dims {
            (x0[i], x1[i], wt[i]) = soa_wrap_linear(c[i], lens[i], self.pots[i], self.wraps[i]);
        }
        if emulate_nearest {
            for w in wt.iter_mut().take(dims) {
                *w = if *w > 0.5 { 1.0 } else { 0.0 };
            }
        }
        let nz = if dims >= 3 { 2 } else { 1 };
        let ny = if dims >= 2 { 2 } else { 1 };
        let mut v = [[[[0f32; 4]; 2]; 2]; 2];
        for zz in 0..nz {
            for yy in 0..ny {
                for xx in 0..2 {
                    let p = [
                        if xx == 1 { x1[0] } else { x0[0] },
                        if yy == 1 { x1[1] } else { x0[1] },
                        if zz == 1 { x1[2] } else { x0[2] },
                    ];
                    v[zz][yy][xx] = self.soa_texel(l, p);
                }
            }
        }
        if let Some(func) = compare {
            // percentage closer (lp_build_masklerp / masklerp2d)
            let m00 = cmpf(func, refv, v[0][0][0][0]);
            let m01 = cmpf(func, refv, v[0][0][1][0]);
            let r = if dims == 1 {
                masklerp(wt[0], m00, m01)
            } else {
                let m10 = cmpf(func, refv, v[0][1][0][0]);
                let m11 = cmpf(func, refv, v[0][1][1][0]);
                let a = masklerp(wt[0], m00, m01);
                let b = masklerp(wt[0], m10, m11);
                lerpf(wt[1], a, b)
            };
            return [r; 4];
        }
        let mut out = [0f32; 4];
        for ch in 0..4 {
            let mut r = [0f32; 2];
            for zz in 0..nz {
                let mut a = lerpf(wt[0], v[zz][0][0][ch], v[zz][0][1][ch]);
                if dims >= 2 {
                    let b = lerpf(wt[0], v[zz][1][0][ch], v[zz][1][1][ch]);
                    a = lerpf(wt[1], a, b);
                }
                r[zz] = a;
            }
            out[ch] = if dims >= 3 {
                lerpf(wt[2], r[0], r[1])
            } else {
                r[0]
            };
        }
        out
    }

    // -------------------------------------------------------------- the quad

    /// Samples one 2×2 quad. `tc[p]` is the interpolated (s, t, r, q) of quad pixel p in
    /// gallium's y-down order: 0 top-left, 1 top-right, 2 bottom-left, 3 bottom-right, the quad
    /// aligned to even x and even y-down row (row 0 = the GL top row); pixels outside the
    /// primitive are evaluated on the same planes (helper pixels). `partner` is the quad at
    /// x ^ 2 on the same rows (read only when [`Unit::needs_partner`]; None = no partner quad).
    /// Returns per pixel the RGBA the fragment shader sees: `c·(1/255)` (f32) on the AoS path,
    /// the float result on the SoA path, after the view swizzle.
    pub fn sample_quad(
        &self,
        tc: &[[f32; 4]; 4],
        partner: Option<&[[f32; 4]; 4]>,
    ) -> [[f32; 4]; 4] {
        let s = &self.sampler;
        let ps = self.quad_setup(tc);
        let mut filter = [Filter::Nearest; 4];
        let mut mipf = [MipFilter::None; 4];
        let mut emulate = [false; 4];
        for p in 0..4 {
            let minify = s.min_img_filter == s.mag_img_filter || ps[p].lod.positive;
            filter[p] = if minify {
                s.min_img_filter
            } else {
                s.mag_img_filter
            };
            mipf[p] = if minify { self.mip } else { MipFilter::None };
        }
        if !self.aos && s.min_img_filter != s.mag_img_filter {
            // lp_build_sample_general over 8 lanes = this quad and its partner: if any lane
            // needs LINEAR, all go through lp_build_sample_mipmap_both, the NEAREST lanes with
            // linear wrapping and weights forced to (frac > 0.5 ? 1 : 0).
            let lin_min = s.min_img_filter == Filter::Linear;
            let mine = ps.map(|px| {
                if lin_min {
                    px.lod.positive
                } else {
                    !px.lod.positive
                }
            });
            let mut any = mine.iter().any(|&m| m);
            if let Some(ptc) = partner {
                let pp = self.quad_setup(ptc);
                any |= pp.iter().any(|px| {
                    if lin_min {
                        px.lod.positive
                    } else {
                        !px.lod.positive
                    }
                });
            }
            for p in 0..4 {
                if any {
                    filter[p] = Filter::Linear;
                    emulate[p] = !mine[p];
                    mipf[p] = self.mip;
                } else {
                    filter[p] = Filter::Nearest;
                    mipf[p] = if lin_min { MipFilter::None } else { self.mip };
                }
            }
        }
        let mut out = [[0f32; 4]; 4];
        if self.lanes && filter == [Filter::Linear; 4] {
            let words = self.aos_linear_lanes(&ps, mipf[0] == MipFilter::Linear);
            for p in 0..4 {
                let a = words[p].to_le_bytes();
                for ch in 0..4 {
                    out[p][ch] = a[ch] as f32 * INV_255;
                }
            }
            return out;
        }
        for p in 0..4 {
            let q = &ps[p];
            if self.aos {
                let mut a = self.aos_sample_level(filter[p], q.lvl0, q.face, &q.c);
                if mipf[p] == MipFilter::Linear {
                    let w = cvtt(q.fpart * 256.0);
                    if w > 0 {
                        let b = self.aos_sample_level(filter[p], q.lvl1, q.face, &q.c);
                        a = lerp8x4(w as u32, a, b);
                    }
                }
                let a = a.to_le_bytes();
                if self.view == [0, 1, 2, 3] {
                    for ch in 0..4 {
                        out[p][ch] = a[ch] as f32 * INV_255;
                    }
                } else {
                    for ch in 0..4 {
                        let r = match self.view[ch] {
                            i @ 0..=3 => a[i as usize],
                            5 => 255,
                            _ => 0,
                        };
                        out[p][ch] = r as f32 * INV_255;
                    }
                }
            } else {
                let mut a =
                    self.soa_sample_level(filter[p], q.lvl0, q.face, &q.c, q.refv, emulate[p]);
                if mipf[p] == MipFilter::Linear && q.fpart > 0.0 {
                    let b =
                        self.soa_sample_level(filter[p], q.lvl1, q.face, &q.c, q.refv, emulate[p]);
                    for ch in 0..4 {
                        a[ch] = lerpf(q.fpart, a[ch], b[ch]);
                    }
                }
                for ch in 0..4 {
                    out[p][ch] = match self.view[ch] {
                        i @ 0..=3 => a[i as usize],
                        5 => 1.0,
                        _ => 0.0,
                    };
                }
            }
        }
        out
    }
}

/// [`Unit::sample_quad`] for a single call.
pub fn sample_quad(
    texture: &Texture,
    sampler: &Sampler,
    tc: &[[f32; 4]; 4],
    partner: Option<&[[f32; 4]; 4]>,
) -> [[f32; 4]; 4] {
    Unit::new(texture, sampler).sample_quad(tc, partner)
}

/// [`Unit::uses_aos`] for a single call.
pub fn uses_aos(texture: &Texture, sampler: &Sampler) -> bool {
    Unit::new(texture, sampler).uses_aos()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The packed form of the AoS lerp equals the model's per-channel rule for every weight
    /// and pair of bytes, in every byte lane.
    #[test]
    fn lerp8x4_is_lerp8_per_channel() {
        for w in 0..256u32 {
            for a in 0..256u32 {
                for b in 0..256u32 {
                    let want = lerp8(w as i32, a, b);
                    // lanes: (a,b) in lane k, other lanes filled with their own pairs
                    let (k, o) = ((a ^ b) & 3, (a.wrapping_mul(7) ^ b) & 255);
                    let mut wa = [o as u8; 4];
                    let mut wb = [(255 - o) as u8; 4];
                    wa[k as usize] = a as u8;
                    wb[k as usize] = b as u8;
                    let got =
                        lerp8x4(w, u32::from_le_bytes(wa), u32::from_le_bytes(wb)).to_le_bytes();
                    assert_eq!(u32::from(got[k as usize]), want, "w {w} a {a} b {b}");
                    let other = lerp8(w as i32, o, 255 - o);
                    for (j, g) in got.iter().enumerate() {
                        if j != k as usize {
                            assert_eq!(u32::from(*g), other, "w {w} a {a} b {b} lane {j}");
                        }
                    }
                }
            }
        }
    }

    /// The AoS result's float is exact at the ends: 255·(1/255) is 1.0.
    #[test]
    fn inv_255_ends() {
        assert_eq!(255.0 * INV_255, 1.0);
        assert_eq!(INV_255.to_bits(), 0x3B80_8081);
    }
}
