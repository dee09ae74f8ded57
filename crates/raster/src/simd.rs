//! The plain-span fragment kernel (RGBA8, no alpha test / stencil / blending / colour mask,
//! see `triangle::plain_spans`) on eight pixels at once with AVX2 and FMA: the depth plane,
//! the depth test and write, the perspective-correct colour planes and the unorm8
//! conversion, each lane computing exactly what the scalar path computes (same fused
//! multiply-adds, the same IEEE division, the same round-half-even), without a branch per
//! pixel. Compiled only when the build enables `avx2` and `fma` (.cargo/config.toml).
//!
//! Hot loop: the `unsafe` here are the unaligned 32-byte loads and stores of one group's
//! colour and depth values; callers call [`span_row`] in `unsafe` because it is a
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

/// `rne(clamp01(v)·scale)`, NaN → 0, for scale ≤ 2^24 (triangle::unorm_lane per lane).
/// cvtps2dq rounds half to even in the default MXCSR rounding mode, which Rust code never
/// changes; the product is below 2^31, so the conversion is exact.
#[inline]
#[target_feature(enable = "avx2,fma")]
fn unorm(v: __m256, scale: f32) -> __m256i {
    // maxps returns its second operand when either is NaN: NaN → 0.
    let c = _mm256_min_ps(_mm256_max_ps(v, _mm256_setzero_ps()), _mm256_set1_ps(1.0));
    _mm256_cvtps_epi32(_mm256_mul_ps(c, _mm256_set1_ps(scale)))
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

/// Depth state of a group: the test function, the depth scale (2^bits − 1, bits ≤ 24)
/// and whether passing fragments write depth.
pub(crate) type DepthState = (CompareFunc, f32, bool);

/// A triangle's planes as broadcast coefficient vectors (a0, da/dx, da/dy), built once per
/// triangle for [`span_row`].
pub(crate) struct SpanPlanes {
    z: [__m256; 3],
    color: SpanColor,
}

// A temporary on the stack per triangle: boxing the large variant would cost an allocation.
#[allow(clippy::large_enum_variant)]
enum SpanColor {
    Flat(__m256i),
    /// 1/w, RGBA, and optionally a secondary RGB.
    Persp {
        w: [__m256; 3],
        rgba: [[__m256; 3]; 4],
        secondary: Option<[[__m256; 3]; 3]>,
    },
}

impl SpanPlanes {
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn new(zplane: &[f32; 3], colors: &Colors<'_>) -> SpanPlanes {
        let b = |p: &[f32; 3]| p.map(|v| _mm256_set1_ps(v));
        SpanPlanes {
            z: b(zplane),
            color: match colors {
                Colors::Flat(v) => SpanColor::Flat(_mm256_set1_epi32(*v as i32)),
                Colors::Persp { w, planes } => SpanColor::Persp {
                    w: b(w),
                    rgba: [b(&planes[0]), b(&planes[1]), b(&planes[2]), b(&planes[3])],
                    secondary: (planes.len() >= 7)
                        .then(|| [b(&planes[4]), b(&planes[5]), b(&planes[6])]),
                },
            },
        }
    }
}

/// `fma(da/dy, y, fma(da/dx, x, a0))` per lane from broadcast coefficients (crate::eval_plane
/// with the FMA unit).
#[inline]
#[target_feature(enable = "avx2,fma")]
fn plane_v(p: &[__m256; 3], xf: __m256, yf: __m256) -> __m256 {
    _mm256_fmadd_ps(p[2], yf, _mm256_fmadd_ps(p[1], xf, p[0]))
}

/// The depth test and write of one group: `z()` the lanes' window depths, `live` the covered
/// lanes, `stored` the depth values there (None: no depth buffer). None when no lane passes;
/// else the passing lanes and the depth values to store (with depth writes).
#[inline]
#[target_feature(enable = "avx2,fma")]
fn depth_stage(
    mut live: __m256i,
    stored: Option<(__m256i, DepthState)>,
    z: impl FnOnce() -> __m256,
) -> Option<(__m256i, Option<__m256i>)> {
    let mut new_depth = None;
    if let Some((stored, (func, scale, write))) = stored {
        let z = unorm(z(), scale);
        live = _mm256_and_si256(live, depth_pass(func, z, stored));
        if _mm256_testz_si256(live, live) != 0 {
            return None;
        }
        if write {
            new_depth = Some(_mm256_blendv_epi8(stored, z, live));
        }
    } else if _mm256_testz_si256(live, live) != 0 {
        return None;
    }
    Some((live, new_depth))
}

/// [`depth_stage`] for depth mode `MODE` ([`depth_mode`]): the test of GL_LESS and
/// GL_LEQUAL with depth writes written out, any other through `depth_stage`.
#[inline]
#[target_feature(enable = "avx2,fma")]
fn depth_stage_of<const MODE: u8>(
    live: __m256i,
    stored: Option<(__m256i, DepthState)>,
    z: impl FnOnce() -> __m256,
) -> Option<(__m256i, Option<__m256i>)> {
    match (MODE, stored) {
        (BOX_LESS | BOX_LEQUAL, Some((d, (_, scale, _)))) => {
            let z = unorm(z(), scale);
            let pass = if MODE == BOX_LESS {
                _mm256_cmpgt_epi32(d, z)
            } else {
                _mm256_xor_si256(_mm256_cmpgt_epi32(z, d), _mm256_set1_epi32(-1))
            };
            let live = _mm256_and_si256(live, pass);
            if _mm256_testz_si256(live, live) != 0 {
                return None;
            }
            Some((live, Some(_mm256_blendv_epi8(d, z, live))))
        }
        _ => depth_stage(live, stored, z),
    }
}

/// The depth mode of a depth buffer's state (None: no depth buffer), chosen once per box or
/// per triangle: no depth buffer, GL_LESS or GL_LEQUAL with depth writes (the common states,
/// their test folded into the loops), any other.
#[inline]
pub(crate) fn depth_mode(depth: Option<DepthState>) -> u8 {
    match depth {
        None => BOX_NO_DEPTH,
        Some((CompareFunc::Less, _, true)) => BOX_LESS,
        Some((CompareFunc::Lequal, _, true)) => BOX_LEQUAL,
        Some(_) => BOX_ANY_DEPTH,
    }
}

/// Unclamped RGBA per lane → packed RGBA8 (unorm8 per channel).
#[inline]
#[target_feature(enable = "avx2,fma")]
fn pack_rgba8(r: __m256, g: __m256, b: __m256, a: __m256) -> __m256i {
    // unorm(c, 255) per channel with the clamp moved after the rounding: rne(c·255)
    // saturated to 0..=255 equals rne(clamp01(c)·255) (the product of a clamped c is the
    // clamped product, and rounding is monotonic), so the packs' saturation clamps. minps
    // returns its second operand when either is NaN: NaN stays NaN, converts to i32::MIN and
    // saturates to 0 (unorm's NaN → 0); values above 256 (beyond i32 too) become 256 → 255.
    let q = |c: __m256| {
        _mm256_cvtps_epi32(_mm256_min_ps(
            _mm256_set1_ps(256.0),
            _mm256_mul_ps(c, _mm256_set1_ps(255.0)),
        ))
    };
    // Per 128-bit half (pixels 0–3, then 4–7): r0..r3 g0..g3 b0..b3 a0..a3 as u8 after the
    // saturating packs (i32 → u16 clamps below 0; values ≤ 256 fit i16 for the next), then
    // gathered pixel by pixel.
    let rg = _mm256_packus_epi32(q(r), q(g));
    let ba = _mm256_packus_epi32(q(b), q(a));
    let bytes = _mm256_packus_epi16(rg, ba);
    let order = _mm256_setr_epi8(
        0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15, //
        0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15,
    );
    _mm256_shuffle_epi8(bytes, order)
}

/// The fragment work of one group: lanes at pixel columns `xf` of y-down rows `yf`, `live`
/// the covered lanes, `stored` the depth values there (None: no depth buffer). None when no
/// lane passes; else the passing lanes, the depth values to store and the packed colours.
#[inline]
#[target_feature(enable = "avx2,fma")]
fn shade_span_group<const MODE: u8>(
    xf: __m256,
    yf: __m256,
    live: __m256i,
    stored: Option<(__m256i, DepthState)>,
    sp: &SpanPlanes,
) -> Option<(__m256i, Option<__m256i>, __m256i)> {
    let (live, new_depth) = depth_stage_of::<MODE>(live, stored, || plane_v(&sp.z, xf, yf))?;
    let px = match &sp.color {
        SpanColor::Flat(v) => *v,
        SpanColor::Persp { w, rgba, secondary } => {
            let oow = _mm256_div_ps(_mm256_set1_ps(1.0), plane_v(w, xf, yf));
            let ch = |p: &[__m256; 3]| _mm256_mul_ps(plane_v(p, xf, yf), oow);
            let (mut r, mut g, mut b) = (ch(&rgba[0]), ch(&rgba[1]), ch(&rgba[2]));
            let a = ch(&rgba[3]);
            if let Some(s) = secondary {
                r = _mm256_add_ps(r, ch(&s[0]));
                g = _mm256_add_ps(g, ch(&s[1]));
                b = _mm256_add_ps(b, ch(&s[2]));
            }
            pack_rgba8(r, g, b, a)
        }
    };
    Some((live, new_depth, px))
}

/// The covered span `lo..=hi` of one row (`c`/`d`: the row's colours and depths, at least
/// eight pixels) on y-down row `yd`, in groups of eight on the row's grid of eight (the last
/// group moved left to stay inside the row), with the planes' coefficients broadcast once
/// per triangle.
#[allow(clippy::too_many_arguments)]
#[inline]
#[target_feature(enable = "avx2,fma")]
pub(crate) fn span_row<const MODE: u8>(
    c: &mut [[u8; 4]],
    mut d: Option<&mut [u32]>,
    ds: DepthState,
    (lo, hi): (i32, i32),
    yd: f32,
    sp: &SpanPlanes,
) {
    let width = c.len();
    let lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    let yf = _mm256_set1_ps(yd);
    let vhi = _mm256_set1_epi32(hi.min(i32::MAX - 1));
    let mut x = lo;
    while x <= hi {
        let start = (x as usize & !7).min(width - 8);
        let xs = start as i32;
        let xi = _mm256_add_epi32(_mm256_set1_epi32(xs), lane);
        // Lanes left of x were drawn by the previous group (or are left of the span).
        let live = if xs >= x && xs + 7 <= hi {
            _mm256_set1_epi32(-1)
        } else {
            in_range(xi, _mm256_set1_epi32(x), vhi)
        };
        let xf = _mm256_cvtepi32_ps(xi);
        let cg: &mut [[u8; 4]; 8] = (&mut c[start..start + 8]).try_into().expect("group");
        let dg = d.as_deref_mut().map(|d| {
            let d: &mut [u32; 8] = (&mut d[start..start + 8]).try_into().expect("group");
            (d, ds)
        });
        masked_group(cg, dg, |stored| {
            shade_span_group::<MODE>(xf, yf, live, stored, sp)
        });
        x = xs + 8;
    }
}

/// Lanes whose x (`xi`) lies in `lo..=hi` (per lane).
#[inline]
#[target_feature(enable = "avx2,fma")]
fn in_range(xi: __m256i, lo: __m256i, hi: __m256i) -> __m256i {
    let one = _mm256_set1_epi32(1);
    _mm256_and_si256(
        _mm256_cmpgt_epi32(xi, _mm256_sub_epi32(lo, one)),
        _mm256_cmpgt_epi32(_mm256_add_epi32(hi, one), xi),
    )
}

/// Eight pixels (`c`, `depth`) with the fragment work given as `shade(stored depth)`
/// ([`shade_span_group`]'s result): depth and colour stored where it passed.
#[inline]
#[target_feature(enable = "avx2,fma")]
fn masked_group(
    c: &mut [[u8; 4]; 8],
    depth: Option<(&mut [u32; 8], DepthState)>,
    shade: impl FnOnce(Option<(__m256i, DepthState)>) -> Option<(__m256i, Option<__m256i>, __m256i)>,
) {
    let (dp, stored) = match depth {
        Some((d, ds)) => {
            let dp = d.as_mut_ptr() as *mut __m256i;
            // SAFETY: `d` is 8 u32 = 32 bytes; loadu/storeu have no alignment requirement.
            (Some(dp), Some((unsafe { _mm256_loadu_si256(dp) }, ds)))
        }
        None => (None, None),
    };
    let Some((live, nd, px)) = shade(stored) else {
        return;
    };
    if let (Some(dp), Some(nd)) = (dp, nd) {
        // SAFETY: as the load above.
        unsafe { _mm256_storeu_si256(dp, nd) };
    }
    let cp = c.as_mut_ptr() as *mut __m256i;
    // SAFETY: `c` is 8 × 4 bytes = 32 bytes; loadu/storeu have no alignment requirement.
    let old = unsafe { _mm256_loadu_si256(cp) };
    // SAFETY: as the load above.
    unsafe { _mm256_storeu_si256(cp, _mm256_blendv_epi8(old, px, live)) };
}

/// Four pixels starting at pixel `x` of two consecutive rows (lanes 0–3: `c0`/`d0` on y-down
/// row `yd0` with covered pixels `live0`; lanes 4–7: the row below in GL terms, `c1`/`d1`,
/// `yd1`, `live1`), for narrow triangles.
#[allow(clippy::too_many_arguments)]
#[inline]
#[target_feature(enable = "avx2,fma")]
pub(crate) fn plain_pair(
    c: [&mut [[u8; 4]; 4]; 2],
    depth: Option<([&mut [u32; 4]; 2], DepthState)>,
    live: [(i32, i32); 2],
    x: i32,
    yd: [f32; 2],
    sp: &SpanPlanes,
) {
    let lane = _mm256_setr_epi32(0, 1, 2, 3, 0, 1, 2, 3);
    let xi = _mm256_add_epi32(_mm256_set1_epi32(x), lane);
    let two = |a: i32, b: i32| _mm256_setr_epi32(a, a, a, a, b, b, b, b);
    let live = in_range(
        xi,
        two(live[0].0, live[1].0),
        two(live[0].1.min(i32::MAX - 1), live[1].1.min(i32::MAX - 1)),
    );
    let yf = _mm256_setr_ps(yd[0], yd[0], yd[0], yd[0], yd[1], yd[1], yd[1], yd[1]);
    let xf = _mm256_cvtepi32_ps(xi);
    masked_pair(c, depth, |stored| {
        shade_span_group::<BOX_ANY_DEPTH>(xf, yf, live, stored, sp)
    });
}

/// [`plain_pair`] with the fragment work given as `shade(stored depth)`.
#[inline]
#[target_feature(enable = "avx2,fma")]
fn masked_pair(
    c: [&mut [[u8; 4]; 4]; 2],
    depth: Option<([&mut [u32; 4]; 2], DepthState)>,
    shade: impl FnOnce(Option<(__m256i, DepthState)>) -> Option<(__m256i, Option<__m256i>, __m256i)>,
) {
    let (dp, stored) = match depth {
        Some(([d0, d1], ds)) => {
            let (p0, p1) = (
                d0.as_mut_ptr() as *mut __m128i,
                d1.as_mut_ptr() as *mut __m128i,
            );
            // SAFETY: each of `d0`, `d1` is 4 u32 = 16 bytes; unaligned loads.
            let v = unsafe { _mm256_set_m128i(_mm_loadu_si128(p1), _mm_loadu_si128(p0)) };
            (Some((p0, p1)), Some((v, ds)))
        }
        None => (None, None),
    };
    let Some((live, nd, px)) = shade(stored) else {
        return;
    };
    if let (Some((p0, p1)), Some(nd)) = (dp, nd) {
        // SAFETY: as the loads above.
        unsafe {
            _mm_storeu_si128(p0, _mm256_castsi256_si128(nd));
            _mm_storeu_si128(p1, _mm256_extracti128_si256::<1>(nd));
        }
    }
    let [c0, c1] = c;
    let (q0, q1) = (
        c0.as_mut_ptr() as *mut __m128i,
        c1.as_mut_ptr() as *mut __m128i,
    );
    // SAFETY: each of `c0`, `c1` is 4 × 4 bytes = 16 bytes; unaligned loads and stores.
    unsafe {
        let old = _mm256_set_m128i(_mm_loadu_si128(q1), _mm_loadu_si128(q0));
        let v = _mm256_blendv_epi8(old, px, live);
        _mm_storeu_si128(q0, _mm256_castsi256_si128(v));
        _mm_storeu_si128(q1, _mm256_extracti128_si256::<1>(v));
    }
}

/// The covered span of each row `y0..y1` of eight pixel centres from `x0`: lane l of edge k
/// has the value `row[k] + l·step[k]`, growing by `row_step[k]` per row (all known to fit
/// in i32); `f(y, lo, hi)` for each non-empty row, `width_mask` limiting the lanes.
#[inline]
#[target_feature(enable = "avx2,fma")]
pub(crate) fn mask_rows<const N: usize>(
    row: [i32; N],
    step: [i32; N],
    row_step: [i32; N],
    width_mask: u32,
    (x0, y0, y1): (i32, i32, i32),
    f: &mut impl FnMut(i32, i32, i32),
) {
    let lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    let mut e: [__m256i; N] = std::array::from_fn(|k| {
        _mm256_add_epi32(
            _mm256_set1_epi32(row[k]),
            _mm256_mullo_epi32(_mm256_set1_epi32(step[k]), lane),
        )
    });
    let de: [__m256i; N] = std::array::from_fn(|k| _mm256_set1_epi32(row_step[k]));
    let neg = _mm256_set1_epi32(-1);
    for y in y0..y1 {
        let mut all = _mm256_cmpgt_epi32(e[0], neg);
        for ek in &e[1..] {
            all = _mm256_and_si256(all, _mm256_cmpgt_epi32(*ek, neg));
        }
        let m = width_mask & _mm256_movemask_ps(_mm256_castsi256_ps(all)) as u32;
        if m != 0 {
            f(
                y,
                x0 + m.trailing_zeros() as i32,
                x0 + 31 - m.leading_zeros() as i32,
            );
        }
        for (ek, dk) in e.iter_mut().zip(&de) {
            *ek = _mm256_add_epi32(*ek, *dk);
        }
    }
}

/// A triangle's edge functions over a small box of pixels (columns `x0..x0 + w`, w ≤ 8),
/// known to fit in i32 there: `e0[k]` is edge k at pixel (x0, y0), `sx`/`sy` its steps per
/// pixel in x and y (GL rows, y up).
pub(crate) struct BoxEdges {
    pub x0: i32,
    pub y0: i32,
    pub w: i32,
    pub e0: [i32; 3],
    pub sx: [i32; 3],
    pub sy: [i32; 3],
}

/// How [`box_masks`] and [`draw_box`] cover a box: boxes at most four pixels wide and
/// [`BOX_GROUPS`] pairs of rows high as 4×2 blocks (two rows per group), others row by row;
/// `s` is the first column of the window, `x0` clamped so that the window stays inside a row
/// of `width` pixels.
#[derive(Clone, Copy)]
pub(crate) struct BoxLayout {
    pub pairs: bool,
    pub s: i32,
}

impl BoxLayout {
    pub(crate) fn new(b: &BoxEdges, rows: i32, width: usize) -> BoxLayout {
        let pairs = b.w <= 4 && rows <= 2 * BOX_GROUPS as i32;
        let lanes = if pairs { 4 } else { 8 };
        BoxLayout {
            pairs,
            s: b.x0.min(width as i32 - lanes),
        }
    }

    /// Rows per group.
    pub(crate) fn rows(self) -> i32 {
        if self.pairs {
            2
        } else {
            1
        }
    }
}

/// Per lane: the pixel's column and row offsets from (x0, y0) in a group starting at row y0.
#[inline]
#[target_feature(enable = "avx2,fma")]
fn box_lanes(b: &BoxEdges, l: BoxLayout) -> (__m256i, __m256i) {
    let (lx, ly) = if l.pairs {
        (
            _mm256_setr_epi32(0, 1, 2, 3, 0, 1, 2, 3),
            _mm256_setr_epi32(0, 0, 0, 0, 1, 1, 1, 1),
        )
    } else {
        (
            _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7),
            _mm256_setzero_si256(),
        )
    };
    (_mm256_add_epi32(lx, _mm256_set1_epi32(l.s - b.x0)), ly)
}

/// A box's lanes for testing coverage group by group from row `y_lo`: the lanes inside its
/// columns, each edge's values in the first group's lanes, and their steps per group.
#[inline]
#[target_feature(enable = "avx2,fma")]
fn box_edge_groups(b: &BoxEdges, l: BoxLayout, y_lo: i32) -> (__m256i, [__m256i; 3], [__m256i; 3]) {
    let (dx, dy) = box_lanes(b, l);
    let inside = _mm256_and_si256(
        _mm256_cmpgt_epi32(dx, _mm256_set1_epi32(-1)),
        _mm256_cmpgt_epi32(_mm256_set1_epi32(b.w), dx),
    );
    let edge = |k: usize| {
        let mut lane = _mm256_mullo_epi32(dx, _mm256_set1_epi32(b.sx[k]));
        // (Rows one per group: every lane's row offset is 0.)
        if l.pairs {
            lane = _mm256_add_epi32(lane, _mm256_mullo_epi32(dy, _mm256_set1_epi32(b.sy[k])));
        }
        _mm256_add_epi32(lane, _mm256_set1_epi32(b.e0[k] + (y_lo - b.y0) * b.sy[k]))
    };
    let step = |k: usize| _mm256_set1_epi32(l.rows() * b.sy[k]);
    (
        inside,
        [edge(0), edge(1), edge(2)],
        [step(0), step(1), step(2)],
    )
}

/// Groups of rows [`box_masks`] covers in one call (a box drawn through its edges may have more).
pub(crate) const BOX_GROUPS: usize = 16;

/// The covered lanes of each group of rows `y_lo..y_hi` (at most [`BOX_GROUPS`] groups) as
/// bit masks (bit l: lane l), group g in bits 8g..8g + 8 (kept in a register: a byte array
/// read back whole right after its byte stores stalls the load); 0 when no lane is covered.
#[inline]
#[target_feature(enable = "avx2,fma")]
pub(crate) fn box_masks(b: &BoxEdges, l: BoxLayout, (y_lo, y_hi): (i32, i32)) -> u128 {
    let (inside, [mut e0, mut e1, mut e2], [s0, s1, s2]) = box_edge_groups(b, l, y_lo);
    let n = y_hi - y_lo;
    // Rows are 1 or 2 per group: no division.
    let groups = (if l.pairs { (n + 1) >> 1 } else { n }).min(BOX_GROUPS as i32) as usize;
    // The last group of an odd number of rows in pairs has no second row.
    let last_mask = if l.pairs && n & 1 == 1 { 0x0F } else { 0xFF };
    // Group g's mask enters at the top and moves down a byte per group (constant shifts).
    let mut masks = 0u128;
    for g in 0..groups {
        // Covered: every edge value ≥ 0, i.e. the sign bit of their OR clear.
        let or = _mm256_or_si256(_mm256_or_si256(e0, e1), e2);
        let all = _mm256_andnot_si256(or, inside);
        let mut bits = _mm256_movemask_ps(_mm256_castsi256_ps(all)) as u32;
        if g + 1 == groups {
            bits &= last_mask;
        }
        masks = masks >> 8 | (bits as u128) << 120;
        e0 = _mm256_add_epi32(e0, s0);
        e1 = _mm256_add_epi32(e1, s1);
        e2 = _mm256_add_epi32(e2, s2);
    }
    if groups == 0 {
        return 0;
    }
    masks >> (8 * (BOX_GROUPS - groups))
}

/// A box's planes with their x terms for the lanes' columns done once per box:
/// `fma(da/dx, x, a0)` per plane, the inner half of [`plane_v`], so that each group adds only
/// `fma(da/dy, y, ·)` (the same two fused operations per value as [`shade_span_group`]).
struct BoxPlanes {
    z: XTerms,
    /// Packed RGBA8 (flat shading; unused otherwise).
    flat: __m256i,
    /// The 1/w plane, then the RGBA planes (perspective colours; unused for flat shading).
    persp: [XTerms; 5],
}

/// A plane's x terms per lane and its da/dy.
type XTerms = (__m256, __m256);

impl BoxPlanes {
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    fn new(zplane: &[f32; 3], colors: &Colors<'_>, xf: __m256) -> BoxPlanes {
        let x_terms = |p: &[f32; 3]| {
            (
                _mm256_fmadd_ps(_mm256_set1_ps(p[1]), xf, _mm256_set1_ps(p[0])),
                _mm256_set1_ps(p[2]),
            )
        };
        let none = (_mm256_setzero_ps(), _mm256_setzero_ps());
        let (flat, persp) = match colors {
            Colors::Flat(v) => (_mm256_set1_epi32(*v as i32), [none; 5]),
            Colors::Persp { w, planes } => (
                _mm256_setzero_si256(),
                [
                    x_terms(w),
                    x_terms(&planes[0]),
                    x_terms(&planes[1]),
                    x_terms(&planes[2]),
                    x_terms(&planes[3]),
                ],
            ),
        };
        BoxPlanes {
            z: x_terms(zplane),
            flat,
            persp,
        }
    }
}

/// [`shade_span_group`] for a box group (no secondary colour) on y-down rows `yf`, with
/// perspective colours (`PERSP`) or flat shading's.
#[inline]
#[target_feature(enable = "avx2,fma")]
fn shade_box<const MODE: u8, const PERSP: bool>(
    bp: &BoxPlanes,
    yf: __m256,
    live: __m256i,
    stored: Option<(__m256i, DepthState)>,
) -> Option<(__m256i, Option<__m256i>, __m256i)> {
    let at = |(inner, dy): XTerms| _mm256_fmadd_ps(dy, yf, inner);
    let (live, new_depth) = depth_stage_of::<MODE>(live, stored, || at(bp.z))?;
    let px = if PERSP {
        let c = &bp.persp;
        let oow = _mm256_div_ps(_mm256_set1_ps(1.0), at(c[0]));
        let ch = |k: usize| _mm256_mul_ps(at(c[k]), oow);
        pack_rgba8(ch(1), ch(2), ch(3), ch(4))
    } else {
        bp.flat
    };
    Some((live, new_depth, px))
}

/// [`depth_mode`]'s depth modes (of [`draw_box`] and [`span_row`]).
pub(crate) const BOX_NO_DEPTH: u8 = 0;
pub(crate) const BOX_LESS: u8 = 1;
pub(crate) const BOX_LEQUAL: u8 = 2;
pub(crate) const BOX_ANY_DEPTH: u8 = 3;

/// Draws the covered lanes (`cover`: masks from [`box_masks`] with the same rows, or the
/// edges) of rows `y_lo..y_hi` of a band (`color`/`depth`: its rows from GL row `row0`,
/// `stride` pixels apart; the rows lie inside it) on a framebuffer `fb_height` rows high.
#[allow(clippy::too_many_arguments)]
#[inline(never)]
#[target_feature(enable = "avx2,fma")]
pub(crate) fn draw_box(
    color: &mut [[u8; 4]],
    depth: Option<(&mut [u32], DepthState)>,
    geometry: (usize, usize, i32),
    l: BoxLayout,
    rows: (i32, i32),
    cover: Cover<'_>,
    zplane: &[f32; 3],
    colors: &Colors<'_>,
) {
    let persp = matches!(colors, Colors::Persp { .. });
    let mode = depth_mode(depth.as_ref().map(|d| d.1));
    let a = (color, depth, geometry, l, rows, cover, zplane, colors);
    match (mode, persp) {
        (BOX_NO_DEPTH, true) => box_kernel::<BOX_NO_DEPTH, true>(a),
        (BOX_LESS, true) => box_kernel::<BOX_LESS, true>(a),
        (BOX_LEQUAL, true) => box_kernel::<BOX_LEQUAL, true>(a),
        (_, true) => box_kernel::<BOX_ANY_DEPTH, true>(a),
        (BOX_NO_DEPTH, false) => box_kernel::<BOX_NO_DEPTH, false>(a),
        (BOX_LESS, false) => box_kernel::<BOX_LESS, false>(a),
        (BOX_LEQUAL, false) => box_kernel::<BOX_LEQUAL, false>(a),
        (_, false) => box_kernel::<BOX_ANY_DEPTH, false>(a),
    }
}

/// Which lanes of a box [`draw_box`] draws: masks from [`box_masks`] with the same rows,
/// or the edges themselves (tested group by group, as `box_masks` tests them).
#[derive(Clone, Copy)]
pub(crate) enum Cover<'a> {
    Masks(u128),
    Edges(&'a BoxEdges),
}

/// [`draw_box`]'s arguments.
type BoxArgs<'a, 'b> = (
    &'a mut [[u8; 4]],
    Option<(&'a mut [u32], DepthState)>,
    (usize, usize, i32),
    BoxLayout,
    (i32, i32),
    Cover<'b>,
    &'b [f32; 3],
    &'b Colors<'b>,
);

/// [`draw_box`] for depth mode `MODE` and perspective (`PERSP`) or flat colours.
#[inline]
#[target_feature(enable = "avx2,fma")]
fn box_kernel<const MODE: u8, const PERSP: bool>(
    (color, depth, (stride, row0, fb_height), l, (y_lo, y_hi), cover, zplane, colors): BoxArgs<
        '_,
        '_,
    >,
) {
    let bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
    let s = l.s as usize;
    let lanes = if l.pairs {
        _mm256_setr_epi32(0, 1, 2, 3, 0, 1, 2, 3)
    } else {
        _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7)
    };
    let xi = _mm256_add_epi32(_mm256_set1_epi32(l.s), lanes);
    let bp = BoxPlanes::new(zplane, colors, _mm256_cvtepi32_ps(xi));
    // The depth buffer and state, the test folded in for the common modes.
    let (mut dbuf, ds): (&mut [u32], DepthState) = match depth {
        Some((d, ds)) if MODE != BOX_NO_DEPTH => (d, ds),
        _ => (&mut [], (CompareFunc::Always, 0.0, false)),
    };
    // Every 8-lane row group lies inside the band: rows y_lo..y_hi from row0 and columns
    // s..s + 8 of `stride` (checked once here, so that the groups need no bounds checks).
    let groups_inside = !l.pairs
        && y_lo >= row0 as i32
        && y_lo < y_hi
        && s + 8 <= stride
        && (y_hi as usize - row0) * stride <= color.len()
        && (MODE == BOX_NO_DEPTH || (y_hi as usize - row0) * stride <= dbuf.len());
    if groups_inside {
        // Row by row with pointers stepping a row at a time (the common case).
        let base = (y_lo as usize - row0) * stride + s;
        // SAFETY: base + 8 ≤ (y_hi − row0)·stride ≤ the buffers' lengths (checked above);
        // box_rows steps the pointers a row per group and uses them for groups y_lo..y_hi
        // only.
        unsafe {
            let cp = color.as_mut_ptr().add(base) as *mut __m256i;
            let dp = if MODE == BOX_NO_DEPTH {
                std::ptr::null_mut()
            } else {
                dbuf.as_mut_ptr().add(base) as *mut __m256i
            };
            let yd = (fb_height - 1 - y_lo) as f32;
            match cover {
                // With the edges: box_masks' lanes, one row per group (any number of rows).
                Cover::Edges(b) => box_rows::<MODE, PERSP, true>(
                    &bp,
                    ds,
                    (cp, dp, stride),
                    (yd, y_hi - y_lo),
                    box_edge_groups(b, l, y_lo),
                    0,
                ),
                Cover::Masks(m) => box_rows::<MODE, PERSP, false>(
                    &bp,
                    ds,
                    (cp, dp, stride),
                    (yd, y_hi.min(y_lo + BOX_GROUPS as i32) - y_lo),
                    (
                        _mm256_setzero_si256(),
                        [_mm256_setzero_si256(); 3],
                        [_mm256_setzero_si256(); 3],
                    ),
                    m,
                ),
            }
        }
        return;
    }
    // Otherwise through masks, at most BOX_GROUPS groups at a time.
    let chunk = BOX_GROUPS as i32 * l.rows();
    let mut next = y_lo;
    while next < y_hi {
        let (end, mut masks) = match cover {
            Cover::Masks(m) => (y_hi, m),
            Cover::Edges(b) => {
                let end = y_hi.min(next + chunk);
                (end, box_masks(b, l, (next, end)))
            }
        };
        let mut y = next;
        next = end;
        while masks != 0 {
            let m = masks as u8;
            masks >>= 8;
            if y >= end {
                break;
            }
            let row = y;
            y += l.rows();
            if m == 0 {
                continue;
            }
            let live = _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(m as i32), bit), bit);
            let base = (row as usize - row0) * stride + s;
            let yd0 = (fb_height - 1 - row) as f32;
            let depth = (MODE != BOX_NO_DEPTH).then_some(&mut dbuf);
            if !l.pairs {
                let c: &mut [[u8; 4]; 8] = (&mut color[base..base + 8]).try_into().expect("group");
                let d = depth.map(|d| {
                    let d: &mut [u32; 8] = (&mut d[base..base + 8]).try_into().expect("group");
                    (d, ds)
                });
                let yf = _mm256_set1_ps(yd0);
                masked_group(c, d, |stored| {
                    shade_box::<MODE, PERSP>(&bp, yf, live, stored)
                });
                continue;
            }
            let yd1 = yd0 - 1.0;
            let yf = _mm256_setr_ps(yd0, yd0, yd0, yd0, yd1, yd1, yd1, yd1);
            let shade = |stored| shade_box::<MODE, PERSP>(&bp, yf, live, stored);
            // The second row: in the band when any of its lanes is live, else a scratch row.
            let (mut cs, mut ds_) = ([[0u8; 4]; 4], [0u32; 4]);
            if m & 0xF0 != 0 {
                let (r0, r1) = color[base..base + stride + 4].split_at_mut(stride);
                let c0: &mut [[u8; 4]; 4] = (&mut r0[..4]).try_into().expect("window");
                let c1: &mut [[u8; 4]; 4] = (&mut r1[..4]).try_into().expect("window");
                let d = depth.map(|d| {
                    let (d0, d1) = d[base..base + stride + 4].split_at_mut(stride);
                    let d0: &mut [u32; 4] = (&mut d0[..4]).try_into().expect("window");
                    let d1: &mut [u32; 4] = (&mut d1[..4]).try_into().expect("window");
                    ([d0, d1], ds)
                });
                masked_pair([c0, c1], d, shade);
            } else {
                let c0: &mut [[u8; 4]; 4] =
                    (&mut color[base..base + 4]).try_into().expect("window");
                let d = depth.map(|d| {
                    let d0: &mut [u32; 4] = (&mut d[base..base + 4]).try_into().expect("window");
                    ([d0, &mut ds_], ds)
                });
                masked_pair([c0, &mut cs], d, shade);
            }
        }
    }
}

/// The greatest of the eight lanes (signed).
#[inline]
#[target_feature(enable = "avx2,fma")]
fn lanes_max(v: __m256i) -> i32 {
    let m = _mm256_max_epi32(v, _mm256_permute2x128_si256::<1>(v, v));
    let m = _mm256_max_epi32(m, _mm256_shuffle_epi32::<0b01_00_11_10>(m));
    let m = _mm256_max_epi32(m, _mm256_shuffle_epi32::<0b10_11_00_01>(m));
    _mm256_cvtsi256_si32(m)
}

/// [`box_kernel`]'s groups of eight lanes, one row each, when all lie inside the band:
/// `n` rows from the colour and depth pointers `cp`/`dp` (rows `stride` pixels apart; `dp`
/// unused without depth), the first on y-down row `yd`; the covered lanes from the edges
/// (`EDGES`: [`box_edge_groups`]' lanes, values and steps) or from `masks` (a byte a row,
/// [`box_masks`]), specialised apart so that the loop tests neither per row.
///
/// # Safety
/// The build enables AVX2 and FMA; each of the `n` rows' eight colour (and, with depth,
/// depth) values from the pointers lies in its buffer.
#[inline]
#[target_feature(enable = "avx2,fma")]
unsafe fn box_rows<const MODE: u8, const PERSP: bool, const EDGES: bool>(
    bp: &BoxPlanes,
    ds: DepthState,
    (mut cp, mut dp, stride): (*mut __m256i, *mut __m256i, usize),
    (mut yd, mut n): (f32, i32),
    (inside, mut e, step): (__m256i, [__m256i; 3], [__m256i; 3]),
    mut masks: u128,
) {
    let bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
    // Sign bits set in the lanes outside the box's columns.
    let outside = _mm256_xor_si256(inside, _mm256_set1_epi32(-1));
    if EDGES {
        // The rows before an edge negative in every lane can reach 0 in one are skipped:
        // ⌈−greatest / step⌉ of them; none reach it when the edge does not grow.
        let mut skip = 0i64;
        for k in 0..3 {
            let st = _mm256_cvtsi256_si32(step[k]) as i64;
            let greatest = lanes_max(_mm256_or_si256(
                _mm256_and_si256(e[k], inside),
                _mm256_and_si256(outside, _mm256_set1_epi32(i32::MIN)),
            )) as i64;
            if greatest < 0 {
                if st <= 0 {
                    return;
                }
                skip = skip.max((st - 1 - greatest) / st);
            }
        }
        if skip >= n as i64 {
            return;
        }
        let skip = skip as i32;
        // (Below n rows: the edges stay in the box's i32 range, the pointers in the band.)
        for k in 0..3 {
            e[k] = _mm256_add_epi32(e[k], _mm256_mullo_epi32(step[k], _mm256_set1_epi32(skip)));
        }
        cp = cp
            .cast::<[u8; 4]>()
            .wrapping_add(skip as usize * stride)
            .cast();
        if MODE != BOX_NO_DEPTH {
            dp = dp.cast::<u32>().wrapping_add(skip as usize * stride).cast();
        }
        yd -= skip as f32;
        n -= skip;
    }
    for _ in 0..n {
        let live = if EDGES {
            // Covered: every edge value ≥ 0, i.e. the sign bit of their OR clear.
            let or = _mm256_or_si256(_mm256_or_si256(e[0], e[1]), e[2]);
            let live = _mm256_srai_epi32::<31>(_mm256_andnot_si256(or, inside));
            let any = _mm256_testz_si256(live, live) == 0;
            if !any {
                // After the skip above every edge that grows is non-negative in some lane, so
                // one negative in every lane does not grow: it stays so in the rows after
                // (half of a box's rows in a strip are empty).
                let negative = |v: __m256i| {
                    _mm256_movemask_ps(_mm256_castsi256_ps(_mm256_or_si256(v, outside))) == 0xFF
                };
                if (0..3).any(|k| negative(e[k])) {
                    break;
                }
            }
            for k in 0..3 {
                e[k] = _mm256_add_epi32(e[k], step[k]);
            }
            any.then_some(live)
        } else {
            if masks == 0 {
                break;
            }
            let m = masks as u8;
            masks >>= 8;
            (m != 0).then(|| {
                _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(m as i32), bit), bit)
            })
        };
        if let Some(live) = live {
            let yf = _mm256_set1_ps(yd);
            // SAFETY: this row's eight depth values (the caller's contract); unaligned load.
            let stored = (MODE != BOX_NO_DEPTH).then(|| (unsafe { _mm256_loadu_si256(dp) }, ds));
            if let Some((live, nd, px)) = shade_box::<MODE, PERSP>(bp, yf, live, stored) {
                // SAFETY: this row's eight depth and colour values (the caller's contract);
                // unaligned loads and stores.
                unsafe {
                    if let Some(nd) = nd {
                        _mm256_storeu_si256(dp, nd);
                    }
                    let old = _mm256_loadu_si256(cp);
                    _mm256_storeu_si256(cp, _mm256_blendv_epi8(old, px, live));
                }
            }
        }
        // (Integer-valued below 2^24: exact.)
        yd -= 1.0;
        cp = cp.cast::<[u8; 4]>().wrapping_add(stride).cast();
        if MODE != BOX_NO_DEPTH {
            dp = dp.cast::<u32>().wrapping_add(stride).cast();
        }
    }
}

/// The greatest of the depth values `depth` (rows of `width` ≥ 8 values, `stride` apart, from
/// GL row `row0`) in columns x0..=x1 (at most 16, inside the rows) of rows y0..=y1 (y0 ≤ y1,
/// inside).
#[inline]
#[target_feature(enable = "avx2,fma")]
pub(crate) fn box_depth_max(
    depth: &[u32],
    (width, stride, row0): (usize, usize, usize),
    (x0, x1, y0, y1): (i32, i32, i32, i32),
) -> u32 {
    let w = width as i32;
    let lanes = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    // Up to two windows of eight columns, each inside the row, with the lanes of the box.
    let window = |c: i32| {
        let s = c.min(w - 8);
        let col = _mm256_add_epi32(lanes, _mm256_set1_epi32(s));
        let m = _mm256_and_si256(
            _mm256_cmpgt_epi32(col, _mm256_set1_epi32(c - 1)),
            _mm256_cmpgt_epi32(_mm256_set1_epi32(x1.min(c + 7) + 1), col),
        );
        (s as usize, m)
    };
    let (s0, m0) = window(x0);
    let (s1, m1) = window(if x0 + 8 <= x1 { x0 + 8 } else { x0 });
    let mut acc = _mm256_setzero_si256();
    // The rows' windows, checked once: rows y0..=y1 of the buffer, windows inside a row.
    assert!(y0 >= row0 as i32 && y1 >= y0, "box_depth_max: rows inside");
    let first = (y0 as usize - row0) * stride;
    let rows = (y1 - y0 + 1) as usize;
    assert!(
        s0.max(s1) + 8 <= width && width <= stride && first + rows * stride <= depth.len(),
        "box_depth_max: the box lies inside the rows"
    );
    let mut p = depth[first..].as_ptr();
    for _ in 0..rows {
        // SAFETY: both windows of this row lie in `depth` (checked above); unaligned loads.
        let (v0, v1) = unsafe {
            (
                _mm256_loadu_si256(p.add(s0) as *const __m256i),
                _mm256_loadu_si256(p.add(s1) as *const __m256i),
            )
        };
        acc = _mm256_max_epu32(acc, _mm256_and_si256(v0, m0));
        acc = _mm256_max_epu32(acc, _mm256_and_si256(v1, m1));
        p = p.wrapping_add(stride);
    }
    let m = _mm_max_epu32(
        _mm256_castsi256_si128(acc),
        _mm256_extracti128_si256::<1>(acc),
    );
    let m = _mm_max_epu32(m, _mm_shuffle_epi32::<0b01_00_11_10>(m));
    let m = _mm_max_epu32(m, _mm_shuffle_epi32::<0b10_11_00_01>(m));
    _mm_cvtsi128_si32(m) as u32
}

/// What [`reject8`] needs of a batch: the draw region (x0, y0, x1, y1; exclusive upper
/// bounds), the rows the rasterizing thread owns (tested for runs of rows only: interleaved
/// bands reject by box and coverage alone), and the facing rule and culled face as the small
/// path tests them (front facing: counter-clockwise == `front_ccw`).
pub(crate) struct RejectState {
    pub region: (i32, i32, i32, i32),
    pub own: crate::triangle::Own,
    pub front_ccw: bool,
    pub cull: Option<crate::CullFace>,
}

/// Eight consecutive triangles' vertex indices where [`reject8`] gathers them: `stride`
/// words apart, each triangle's three indices from word `first`, every index plus `add`.
pub(crate) struct TriangleWords<'a> {
    ptr: *const i32,
    stride: i32,
    first: i32,
    add: u32,
    _borrow: std::marker::PhantomData<&'a [u32]>,
}

impl<'a> TriangleWords<'a> {
    /// Queued triangles.
    pub(crate) fn indexed(t: &'a [crate::triangle::IndexedTriangle; 8]) -> Self {
        use crate::triangle::IndexedTriangle;
        TriangleWords {
            ptr: t.as_ptr() as *const i32,
            stride: (std::mem::size_of::<IndexedTriangle>() / 4) as i32,
            first: (std::mem::offset_of!(IndexedTriangle, 0) / 4) as i32,
            add: 0,
            _borrow: std::marker::PhantomData,
        }
    }

    /// Independent triangles as index triples, each index plus `add`.
    pub(crate) fn triples(t: &'a [u32; 24], add: u32) -> Self {
        TriangleWords {
            ptr: t.as_ptr() as *const i32,
            stride: 3,
            first: 0,
            add,
            _borrow: std::marker::PhantomData,
        }
    }
}

/// For eight triangles (`tris`: their vertex indices into `prepared`; None when one is not
/// below `prepared.len()`), the bit mask of those that certainly draw nothing on this
/// thread: every vertex snapped and inside the view volume, and either no pixel centre in
/// the box (clipped to the region), rows that miss this thread's bands, or, for triangles
/// spanning under 64 pixels, zero area, culled, or (boxes of at most KNOWN_BOX × KNOWN_BOX
/// centres) no covered centre; and those boxes' covered centres for the others. The same
/// integer arithmetic as `SmallPath::draw` and `small_edges` (the clockwise edges as the
/// reversed counter-clockwise ones: E' = −(E + t) − t'), eight triangles per lane group; the
/// caller draws the others in order.
#[inline]
#[target_feature(enable = "avx2,fma")]
pub(crate) fn reject8(
    tris: TriangleWords<'_>,
    prepared: &[crate::triangle::PreparedVertex],
    rs: &RejectState,
) -> Option<Reject8> {
    use crate::triangle::{PREPARED_FIXED_WORD, PREPARED_WORDS, UNSNAPPED};
    // The triangles' vertex indices, lane by lane, gathered from where they are stored (no
    // array of lanes written and read back whole: a store-forwarding stall).
    let lane = _mm256_mullo_epi32(
        _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7),
        _mm256_set1_epi32(tris.stride),
    );
    let add = _mm256_set1_epi32(tris.add as i32);
    // SAFETY: lane l's offset addresses word `first + v` (v < 3) of triangle l, which
    // TriangleWords' constructors guarantee lies in the eight triangles they borrow.
    let idx: [__m256i; 3] = std::array::from_fn(|v| unsafe {
        _mm256_add_epi32(
            _mm256_i32gather_epi32::<4>(
                tris.ptr,
                _mm256_add_epi32(lane, _mm256_set1_epi32(tris.first + v as i32)),
            ),
            add,
        )
    });
    // Every index below prepared.len() (and i32::MAX / PREPARED_WORDS, the caller's check).
    let m = _mm256_max_epu32(_mm256_max_epu32(idx[0], idx[1]), idx[2]);
    let m = _mm_max_epu32(_mm256_castsi256_si128(m), _mm256_extracti128_si256::<1>(m));
    let m = _mm_max_epu32(m, _mm_shuffle_epi32::<0b01_00_11_10>(m));
    let m = _mm_max_epu32(m, _mm_shuffle_epi32::<0b10_11_00_01>(m));
    if _mm_cvtsi128_si32(m) as u32 as usize >= prepared.len() {
        return None;
    }
    let base = prepared.as_ptr() as *const i32;
    let words = _mm256_set1_epi32(PREPARED_WORDS as i32);
    let mut x = [_mm256_setzero_si256(); 3];
    let mut y = [_mm256_setzero_si256(); 3];
    for v in 0..3 {
        let i = idx[v];
        let w = _mm256_add_epi32(
            _mm256_mullo_epi32(i, words),
            _mm256_set1_epi32(PREPARED_FIXED_WORD as i32),
        );
        // SAFETY: every index is below prepared.len() (the caller checked), so each word
        // offset addresses a snapped coordinate of `prepared` (repr(C), i32-aligned).
        unsafe {
            x[v] = _mm256_i32gather_epi32::<4>(base, w);
            y[v] = _mm256_i32gather_epi32::<4>(base.add(1), w);
        }
    }
    // Every vertex snapped and inside (OUTSIDE and UNSNAPPED are the two least i32).
    let lim = _mm256_set1_epi32(UNSNAPPED);
    let ok = _mm256_and_si256(
        _mm256_and_si256(_mm256_cmpgt_epi32(x[0], lim), _mm256_cmpgt_epi32(x[1], lim)),
        _mm256_cmpgt_epi32(x[2], lim),
    );
    let min3 = |a: &[__m256i; 3]| _mm256_min_epi32(_mm256_min_epi32(a[0], a[1]), a[2]);
    let max3 = |a: &[__m256i; 3]| _mm256_max_epi32(_mm256_max_epi32(a[0], a[1]), a[2]);
    let (minx, maxx, miny, maxy) = (min3(&x), max3(&x), min3(&y), max3(&y));
    // pixel_centres: ⌈lo / 256⌉ to ⌊hi / 256⌋, clipped to the region.
    let c255 = _mm256_set1_epi32(255);
    let r = rs.region;
    let x0 = _mm256_max_epi32(
        _mm256_srai_epi32::<8>(_mm256_add_epi32(minx, c255)),
        _mm256_set1_epi32(r.0),
    );
    let x1 = _mm256_min_epi32(_mm256_srai_epi32::<8>(maxx), _mm256_set1_epi32(r.2 - 1));
    let y0 = _mm256_max_epi32(
        _mm256_srai_epi32::<8>(_mm256_add_epi32(miny, c255)),
        _mm256_set1_epi32(r.1),
    );
    let y1 = _mm256_min_epi32(_mm256_srai_epi32::<8>(maxy), _mm256_set1_epi32(r.3 - 1));
    let empty = _mm256_or_si256(_mm256_cmpgt_epi32(x0, x1), _mm256_cmpgt_epi32(y0, y1));
    let mut nothing = empty;
    if let crate::triangle::Own::Rows(lo, hi) = rs.own {
        // Off this thread's rows.
        nothing = _mm256_or_si256(
            nothing,
            _mm256_or_si256(
                _mm256_cmpgt_epi32(_mm256_set1_epi32(lo), y1),
                _mm256_cmpgt_epi32(y0, _mm256_set1_epi32(hi)),
            ),
        );
        // Every triangle of the batch off this thread's rows or empty (about half the
        // batches of a mesh of small triangles): the rest of the tests are not needed.
        if _mm256_testc_si256(nothing, ok) != 0 {
            return Some(Reject8 {
                skip: _mm256_movemask_ps(_mm256_castsi256_ps(ok)) as u32,
                ..Reject8::default()
            });
        }
    }
    // Spans under 64 pixels (differences wrap past 2^31 to negative values: excluded).
    let span = _mm256_set1_epi32(64 << 8);
    let neg = _mm256_set1_epi32(-1);
    let under = |lo: __m256i, hi: __m256i| {
        let d = _mm256_sub_epi32(hi, lo);
        _mm256_and_si256(_mm256_cmpgt_epi32(span, d), _mm256_cmpgt_epi32(d, neg))
    };
    let small = _mm256_andnot_si256(
        empty,
        _mm256_and_si256(under(minx, maxx), under(miny, maxy)),
    );
    let (ox, oy) = (_mm256_slli_epi32::<8>(x0), _mm256_slli_epi32::<8>(y0));
    let rx = x.map(|v| _mm256_sub_epi32(v, ox));
    let ry = y.map(|v| _mm256_sub_epi32(v, oy));
    let area2 = _mm256_sub_epi32(
        _mm256_mullo_epi32(
            _mm256_sub_epi32(rx[1], rx[0]),
            _mm256_sub_epi32(ry[2], ry[0]),
        ),
        _mm256_mullo_epi32(
            _mm256_sub_epi32(rx[2], rx[0]),
            _mm256_sub_epi32(ry[1], ry[0]),
        ),
    );
    let zero = _mm256_setzero_si256();
    let ccw = _mm256_cmpgt_epi32(area2, zero);
    let flat = _mm256_cmpeq_epi32(area2, zero);
    // Front facing: ccw == front_ccw.
    let front = if rs.front_ccw {
        ccw
    } else {
        _mm256_xor_si256(ccw, neg)
    };
    let culled = match rs.cull {
        None => zero,
        Some(crate::CullFace::Front) => front,
        Some(crate::CullFace::Back) => _mm256_xor_si256(front, neg),
        Some(crate::CullFace::FrontAndBack) => neg,
    };
    let small_nothing = _mm256_or_si256(flat, culled);
    // Boxes of at most KNOWN_BOX × KNOWN_BOX centres: which are covered?
    let one = _mm256_set1_epi32(1);
    let (bw, bh) = (_mm256_sub_epi32(x1, x0), _mm256_sub_epi32(y1, y0));
    let kb = _mm256_set1_epi32(KNOWN_BOX as i32);
    let tiny = _mm256_and_si256(_mm256_cmpgt_epi32(kb, bw), _mm256_cmpgt_epi32(kb, bh));
    // Each edge's value at the box's first centre and its steps per pixel in x and y.
    let mut edges = [(zero, zero, zero); 3];
    // s = ±1 as a sign mask: ccw lanes keep the edge, clockwise ones negate it.
    for (k, (i, j)) in [(0usize, 1usize), (1, 2), (2, 0)].into_iter().enumerate() {
        let dx = _mm256_sub_epi32(rx[j], rx[i]);
        let dy = _mm256_sub_epi32(ry[j], ry[i]);
        let raw = _mm256_sub_epi32(_mm256_mullo_epi32(dy, rx[i]), _mm256_mullo_epi32(dx, ry[i]));
        // Tie rule of the counter-clockwise edge (dy < 0 || dy == 0 && dx > 0) and of the
        // reversed one (dy > 0 || dy == 0 && dx < 0): t = 0 when the edge includes ties.
        let dy0 = _mm256_cmpeq_epi32(dy, zero);
        let tie_ccw = _mm256_or_si256(
            _mm256_cmpgt_epi32(zero, dy),
            _mm256_and_si256(dy0, _mm256_cmpgt_epi32(dx, zero)),
        );
        let tie_cw = _mm256_or_si256(
            _mm256_cmpgt_epi32(dy, zero),
            _mm256_and_si256(dy0, _mm256_cmpgt_epi32(zero, dx)),
        );
        let tie = _mm256_blendv_epi8(tie_cw, tie_ccw, ccw);
        let t = _mm256_andnot_si256(tie, one);
        // E = s·raw − t; steps a = −s·dy·256, b = s·dx·256.
        let sraw = _mm256_blendv_epi8(_mm256_sub_epi32(zero, raw), raw, ccw);
        let e = _mm256_sub_epi32(sraw, t);
        let a = _mm256_slli_epi32::<8>(_mm256_blendv_epi8(dy, _mm256_sub_epi32(zero, dy), ccw));
        let b = _mm256_slli_epi32::<8>(_mm256_blendv_epi8(_mm256_sub_epi32(zero, dx), dx, ccw));
        edges[k] = (e, a, b);
    }
    // Only 2 × 2 centres when no triangle that may be skipped or drawn here has a wider or
    // taller box (meshes of the tiniest triangles).
    let wide = _mm256_or_si256(_mm256_cmpgt_epi32(bw, one), _mm256_cmpgt_epi32(bh, one));
    let words =
        if _mm256_testz_si256(_mm256_and_si256(_mm256_and_si256(ok, small), wide), wide) != 0 {
            box_cover::<2>(&edges, bw, bh)
        } else {
            box_cover::<KNOWN_BOX>(&edges, bw, bh)
        };
    let uncovered = _mm256_and_si256(_mm256_cmpeq_epi32(words, zero), tiny);
    let small_nothing = _mm256_or_si256(small_nothing, uncovered);
    nothing = _mm256_or_si256(nothing, _mm256_and_si256(small, small_nothing));
    let mask = |v: __m256i| _mm256_movemask_ps(_mm256_castsi256_ps(v)) as u32;
    let skip = mask(_mm256_and_si256(nothing, ok));
    // The lanes drawn as a small box: their covered centres, facing and box origin.
    let known = mask(_mm256_and_si256(_mm256_and_si256(ok, small), tiny)) & !skip;
    let mut out = Reject8 {
        skip,
        known,
        ccw: mask(ccw),
        ..Reject8::default()
    };
    // SAFETY: `cover`, `x0`, `y0` are 8 × 4 = 32 bytes each; unaligned stores.
    unsafe {
        _mm256_storeu_si256(out.cover.as_mut_ptr() as *mut __m256i, words);
        _mm256_storeu_si256(out.x0.as_mut_ptr() as *mut __m256i, x0);
        _mm256_storeu_si256(out.y0.as_mut_ptr() as *mut __m256i, y0);
    }
    Some(out)
}

/// Per lane, the covered centres of the box of `bw + 1` × `bh + 1` centres, those of its
/// first `N` × `N` (N ≤ [`KNOWN_BOX`]), as bits dx + KNOWN_BOX·dy of a word; `edges`: each
/// edge's value at the first centre and its steps per pixel in x and y. Covered: the OR of
/// the three values non-negative (sign bit clear).
#[inline]
#[target_feature(enable = "avx2,fma")]
fn box_cover<const N: usize>(
    edges: &[(__m256i, __m256i, __m256i); 3],
    bw: __m256i,
    bh: __m256i,
) -> __m256i {
    let zero = _mm256_setzero_si256();
    // The OR of the three edge values at each centre dx + N·dy.
    let mut or = [[zero; N]; N];
    for &(e, a, b) in edges {
        let mut row = e;
        for or_row in or.iter_mut() {
            let mut v = row;
            for o in or_row.iter_mut() {
                *o = _mm256_or_si256(*o, v);
                v = _mm256_add_epi32(v, a);
            }
            row = _mm256_add_epi32(row, b);
        }
    }
    // Centre (dx, dy) lies in the box when dx ≤ bw and dy ≤ bh.
    let inside = |v: __m256i, d: usize| _mm256_cmpgt_epi32(v, _mm256_set1_epi32(d as i32 - 1));
    let mut words = zero;
    for (dy, or_row) in or.iter().enumerate() {
        let in_row = inside(bh, dy);
        for (dx, &o) in or_row.iter().enumerate() {
            let valid = _mm256_and_si256(inside(bw, dx), in_row);
            let covered = _mm256_srai_epi32::<31>(_mm256_andnot_si256(o, valid));
            let bit = _mm256_set1_epi32(1 << (dx + KNOWN_BOX * dy));
            words = _mm256_or_si256(words, _mm256_and_si256(covered, bit));
        }
    }
    words
}

/// The largest box of pixel centres (in each direction) that [`reject8`] and
/// `SmallPath::draw` hand to `SmallPath::draw_known` as covered centres.
pub(crate) const KNOWN_BOX: usize = 4;

/// [`reject8`]'s result: `skip`, the lanes that draw nothing; `known`, lanes with a box of at
/// most [`KNOWN_BOX`] × [`KNOWN_BOX`] centres (clipped to the region) from (`x0`, `y0`),
/// every vertex inside, whose covered centres are the bits of `cover[l]` for lane l (bit
/// dx + KNOWN_BOX·dy, as `SmallPath::draw_pixels` takes them) and whose winding is `ccw`
/// (bit per lane).
#[derive(Default)]
pub(crate) struct Reject8 {
    pub skip: u32,
    pub known: u32,
    pub ccw: u32,
    pub cover: [u32; 8],
    pub x0: [i32; 8],
    pub y0: [i32; 8],
}

/// The eight planes of [`planes8`] (z, 1/w, RGBA/w, two unused) at one pixel:
/// `fma(da/dy, y, fma(da/dx, x, a0))` per lane, as [`draw_box`] evaluates each plane.
#[inline]
#[target_feature(enable = "avx2,fma")]
pub(crate) fn planes8_at(r: &[[f32; 8]; 3], xf: f32, yd: f32) -> __m256 {
    // SAFETY: each `r[k]` is 8 f32 = 32 bytes; unaligned loads.
    let (a0, dx, dy) = unsafe {
        (
            _mm256_loadu_ps(r[0].as_ptr()),
            _mm256_loadu_ps(r[1].as_ptr()),
            _mm256_loadu_ps(r[2].as_ptr()),
        )
    };
    _mm256_fmadd_ps(
        dy,
        _mm256_set1_ps(yd),
        _mm256_fmadd_ps(dx, _mm256_set1_ps(xf), a0),
    )
}

/// The packed RGBA8 colour of [`planes8_at`]'s values `v`: lanes 2–5 times 1/(lane 1), each
/// `unorm` (clamped, ×255, round half to even), as [`draw_box`] computes a pixel's colour.
#[inline]
#[target_feature(enable = "avx2,fma")]
pub(crate) fn planes8_color(v: __m256) -> u32 {
    let w = _mm_cvtss_f32(_mm_movehdup_ps(_mm256_castps256_ps128(v)));
    let c = _mm256_mul_ps(v, _mm256_set1_ps(1.0 / w));
    let q = unorm(c, 255.0);
    // Lanes 2–5 to 0–3, then 32 → 16 → 8 bits (the values are within 0–255).
    let q = _mm256_permutevar8x32_epi32(q, _mm256_setr_epi32(2, 3, 4, 5, 0, 0, 0, 0));
    let q = _mm256_castsi256_si128(q);
    let q = _mm_packus_epi16(_mm_packus_epi32(q, q), _mm_setzero_si128());
    _mm_cvtsi128_si32(q) as u32
}

/// A vertex's attributes as [`planes8`] takes them: z, `iw` (1/w), `rgba`·iw (each product
/// rounded once, as the scalar product), 0, 0.
#[inline]
#[target_feature(enable = "avx2,fma")]
pub(crate) fn attributes8(z: f32, iw: f32, rgba: &[f32; 4]) -> __m256 {
    // SAFETY: `rgba` is 4 f32 = 16 bytes; unaligned load.
    let c = _mm_mul_ps(unsafe { _mm_loadu_ps(rgba.as_ptr()) }, _mm_set1_ps(iw));
    let zw = _mm_unpacklo_ps(_mm_set_ss(z), _mm_set_ss(iw));
    // [z, iw, c0, c1] and [c2, c3, 0, 0].
    _mm256_set_m128(_mm_movehl_ps(_mm_setzero_ps(), c), _mm_movelh_ps(zw, c))
}

/// Eight attribute planes at once (triangle::PlaneGeometry::plane per lane, the same
/// operations in the same order, unfused): `a[v]` holds the eight attributes of vertex v
/// ([`attributes8`]); returns (a0, da/dx, da/dy) per lane.
#[inline]
#[target_feature(enable = "avx2,fma")]
pub(crate) fn planes8(a: [__m256; 3], g: [f32; 6]) -> [[f32; 8]; 3] {
    let (x0c, y0c) = (_mm256_set1_ps(g[0]), _mm256_set1_ps(g[1]));
    let (dy20_ooa, dy01_ooa) = (_mm256_set1_ps(g[2]), _mm256_set1_ps(g[3]));
    let (dx20_ooa, dx01_ooa) = (_mm256_set1_ps(g[4]), _mm256_set1_ps(g[5]));
    let [a0, a1, a2] = a;
    let da01 = _mm256_sub_ps(a0, a1);
    let da20 = _mm256_sub_ps(a2, a0);
    let dadx = _mm256_sub_ps(_mm256_mul_ps(da01, dy20_ooa), _mm256_mul_ps(da20, dy01_ooa));
    let dady = _mm256_sub_ps(_mm256_mul_ps(da20, dx01_ooa), _mm256_mul_ps(da01, dx20_ooa));
    let c = _mm256_add_ps(_mm256_mul_ps(dadx, x0c), _mm256_mul_ps(dady, y0c));
    let attr0 = _mm256_sub_ps(a0, c);
    let mut out = [[0.0f32; 8]; 3];
    for (o, v) in out.iter_mut().zip([attr0, dadx, dady]) {
        // SAFETY: `o` is 8 f32 = 32 bytes; unaligned store.
        unsafe { _mm256_storeu_ps(o.as_mut_ptr(), v) };
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::triangle::unorm_lane;

    /// pack_rgba8 (the clamp after the rounding, by the packs' saturation) against the scalar
    /// unorm_lane (clamp, multiply, round) on the values where they could part: NaN,
    /// infinities, beyond i32 after scaling, just outside 0..1, and every rounding tie.
    #[test]
    fn pack_rgba8_matches_unorm_lane() {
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
            // Ties k + 0.5 and their neighbours.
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
            // SAFETY: the module exists only when the build enables AVX2 and FMA; unaligned
            // loads and store of eight lanes.
            let packed: [u32; 8] = unsafe {
                let v = |a: &[f32; 8]| _mm256_loadu_ps(a.as_ptr());
                let p = pack_rgba8(v(&ch[0]), v(&ch[1]), v(&ch[2]), v(&ch[3]));
                let mut out = [0u32; 8];
                _mm256_storeu_si256(out.as_mut_ptr() as *mut __m256i, p);
                out
            };
            for l in 0..8 {
                let want = (0..4).fold(0u32, |w, c| w | unorm_lane(ch[c][l], 255.0) << (8 * c));
                assert_eq!(packed[l], want, "lane {l}: {:?}", ch.map(|c| c[l]));
            }
        }
    }
}
