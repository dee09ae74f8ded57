/* ref_sample.c - reference model of Mesa 22.3.6 llvmpipe fixed-function texture sampling.
 * Compile with -ffp-contract=off (only the explicit fmaf() calls are fused, like llvm.fmuladd on an
 * FMA-capable x86 CPU).  Source references are to /work/mesa-src/mesa-22.3.6/src/gallium/auxiliary/
 * gallivm unless stated otherwise. */
#include "ref_sample.h"
#include <math.h>
#include <string.h>
#include <stdio.h>
int rs_debug = 0;

/* ---------------------------------------------------------------- x86 primitives */
static inline uint32_t fbits(float f) { uint32_t u; memcpy(&u, &f, 4); return u; }
static inline float bitsf(uint32_t u) { float f; memcpy(&f, &u, 4); return f; }
/* cvttps2dq: truncation, out of range / NaN -> INT_MIN */
static inline int32_t cvtt(float x) {
    if (!(x > -2147483904.0f && x < 2147483648.0f)) return INT32_MIN;
    return (int32_t)x;
}
/* cvtps2dq with MXCSR round-to-nearest-even */
static inline int32_t cvtr(float x) {
    if (!(x >= -2147483648.0f && x < 2147483648.0f)) return INT32_MIN;
    return (int32_t)nearbyintf(x);
}
/* minps/maxps operand order: lp_build_min(a,b) = a < b ? a : b */
static inline float fmin_(float a, float b) { return a < b ? a : b; }
static inline float fmax_(float a, float b) { return a > b ? a : b; }
static inline int imin_(int a, int b) { return a < b ? a : b; }
static inline int imax_(int a, int b) { return a > b ? a : b; }
static inline int iclamp(int a, int lo, int hi) { return imin_(imax_(a, lo), hi); }
static inline int ifloor_(float x) { return cvtt(floorf(x)); }       /* roundps floor + cvtt */
static inline float fract_(float x) { return x - floorf(x); }          /* lp_build_fract */
static inline float fract_safe(float x) { return fmin_(fract_(x), 0.99999994f); } /* clamp_fract */
static inline float round_even(float x) { return nearbyintf(x); }      /* roundps mode 0 */
static inline int is_pot(int v) { return (v & (v - 1)) == 0; }
static inline int minify(int sz, int lvl) { int v = sz >> lvl; return v < 1 ? 1 : v; }

uint8_t rs_float_to_unorm8(float x)
{
    /* lp_bld_conv.c lp_build_clamped_float_to_unsigned_norm: the fs output is clamped to [0,1]
     * first, then x*(255/256) + 2^15 and the low 8 mantissa bits are taken. */
    if (!(x > 0.0f)) x = 0.0f;      /* NaN -> 0 */
    if (x > 1.0f) x = 1.0f;
    float t = x * (float)(255.0 / 256.0);
    t = t + 32768.0f;
    return (uint8_t)(fbits(t) & 0xff);
}

/* ---------------------------------------------------------------- texel fetch */
static int fmt_fits_8unorm(const rs_format *f)
{
    if (f->depth) return 0;
    for (int c = 0; c < 4; c++)
        if (f->bits[c] > 8) return 0;
    return 1;
}

static const rs_image *img_of(const rs_texture *t, int lvl, int face) { return &t->level[lvl][face]; }

static const uint32_t *texel_ptr(const rs_image *im, int x, int y, int z)
{
    return im->data + (((size_t)z * im->h + y) * im->w + x) * 4;
}

/* AoS: lp_build_fetch_rgba_aos to unorm8; channels < 8 bits are widened by bit replication
 * (lp_bld_format_aos.c scale_bits_up), 1-bit channels to 0/255. */
static unsigned widen8(uint32_t v, int bits)
{
    if (bits == 8) return v;
    if (bits == 1) return v ? 255 : 0;
    unsigned r = v << (8 - bits);
    for (int n = bits; n < 8; n *= 2) r |= r >> n;
    return r & 0xff;
}

static void fetch_u8(const rs_texture *t, const rs_image *im, int x, int y, int z, unsigned out[4])
{
    const uint32_t *p = texel_ptr(im, x, y, z);
    unsigned ch[4];
    for (int c = 0; c < 4; c++) ch[c] = t->fmt.bits[c] ? widen8(p[c], t->fmt.bits[c]) : 0;
    for (int c = 0; c < 4; c++) {
        int s = t->fmt.swz[c];
        out[c] = s <= RS_SW_W ? ch[s] : (s == RS_SW_1 ? 255 : 0);
    }
}

/* SoA: lp_bld_format_soa.c lp_build_extract_soa_chan -> lp_bld_conv.c
 * lp_build_unsigned_norm_to_float: (float)v * (float)(1/(2^n-1)) for n <= 24. */
static float unorm_to_float(uint32_t v, int bits)
{
    if (bits <= 24) {
        float scale = (float)(1.0 / (double)((1ull << bits) - 1));
        return (float)v * scale;
    }
    /* n = 23 (mantissa), v >> (bits-23), or'ed into 1.0's bits... (lp_bld_conv.c) */
    int n = 23;
    uint32_t r = v >> (bits - n);
    double ub = (double)(1ull << n), mask = ub - 1;
    float scale = (float)(ub / mask);
    float bias = (float)(1ull << (23 - n));  /* = 1.0 */
    float f = bitsf(r | fbits(bias));
    f = f - bias;
    return f * scale;
}

static void fetch_f(const rs_texture *t, const rs_image *im, int x, int y, int z, float out[4])
{
    const uint32_t *p = texel_ptr(im, x, y, z);
    if (t->fmt.depth) {  /* lp_build_format_swizzle_soa, ZS colorspace: (d, d, d, 1) */
        out[0] = out[1] = out[2] = unorm_to_float(p[0], t->fmt.bits[0]);
        out[3] = 1.0f;
        return;
    }
    float ch[4];
    for (int c = 0; c < 4; c++) ch[c] = t->fmt.bits[c] ? unorm_to_float(p[c], t->fmt.bits[c]) : 0.0f;
    for (int c = 0; c < 4; c++) {
        int s = t->fmt.swz[c];
        out[c] = s <= RS_SW_W ? ch[s] : (s == RS_SW_1 ? 1.0f : 0.0f);
    }
}

/* ---------------------------------------------------------------- sampler from GL */
static int wrap_from_gl(unsigned e)
{
    switch (e) {
    case 0x2901: return RS_WRAP_REPEAT;
    case 0x2900: return RS_WRAP_CLAMP;
    case 0x812F: return RS_WRAP_CLAMP_TO_EDGE;
    case 0x812D: return RS_WRAP_CLAMP_TO_BORDER;
    case 0x8370: return RS_WRAP_MIRROR_REPEAT;
    }
    return RS_WRAP_REPEAT;
}

static float quantize_bias(float b)
{
    /* util/u_math.h util_quantize_lod_bias */
    if (b < -16) b = -16;
    if (b > 16) b = 16;
    return roundf(b * 256) / 256;
}

void rs_sampler_from_gl(rs_sampler *s, unsigned gws, unsigned gwt, unsigned gwr, unsigned gmin, unsigned gmag,
                        float gl_min_lod, float gl_max_lod, float obj_bias, float unit_bias, const float border[4])
{
    memset(s, 0, sizeof *s);
    s->wrap_s = wrap_from_gl(gws);
    s->wrap_t = wrap_from_gl(gwt);
    s->wrap_r = wrap_from_gl(gwr);
    switch (gmin) { /* main/samplerobj.c filter_to_gallium / mipfilter_to_gallium */
    case 0x2600: s->min_img_filter = RS_FILTER_NEAREST; s->min_mip_filter = RS_MIP_NONE; break;
    case 0x2601: s->min_img_filter = RS_FILTER_LINEAR; s->min_mip_filter = RS_MIP_NONE; break;
    case 0x2700: s->min_img_filter = RS_FILTER_NEAREST; s->min_mip_filter = RS_MIP_NEAREST; break;
    case 0x2701: s->min_img_filter = RS_FILTER_LINEAR; s->min_mip_filter = RS_MIP_NEAREST; break;
    case 0x2702: s->min_img_filter = RS_FILTER_NEAREST; s->min_mip_filter = RS_MIP_LINEAR; break;
    case 0x2703: s->min_img_filter = RS_FILTER_LINEAR; s->min_mip_filter = RS_MIP_LINEAR; break;
    }
    s->mag_img_filter = gmag == 0x2601 ? RS_FILTER_LINEAR : RS_FILTER_NEAREST;
    s->min_lod = gl_min_lod > 0.0f ? gl_min_lod : 0.0f;   /* samplerobj.c / texparam.c MAX2(param, 0) */
    s->max_lod = gl_max_lod;
    s->lod_bias = quantize_bias(obj_bias) + quantize_bias(unit_bias); /* st_atom_sampler.c:83 */
    for (int c = 0; c < 4; c++) s->border[c] = border ? border[c] : 0.0f;
}

/* ---------------------------------------------------------------- LOD (lp_bld_sample.c) */
typedef struct {
    int lod_positive;   /* minification */
    int ipart;          /* integer lod (NEAREST: rounded, LINEAR: floor) */
    float fpart;        /* LINEAR mip weight before level clamping */
} rs_lod;

/* fast_log2 (lp_bld_arit.c lp_build_fast_log2): (exponent - 1) + mantissa in [1,2) */
static float fast_log2(float x)
{
    uint32_t b = fbits(x);
    float ip = (float)((int)((b >> 23) & 255) - 128);
    float fp = bitsf((b & 0x7fffff) | 0x3f800000);
    return ip + fp;
}

typedef struct {
    int min_max_lod_equal, apply_min_lod, apply_max_lod, lod_bias_non_zero;
} static_lod_state;

static static_lod_state lod_state(const rs_sampler *s)
{
    static_lod_state st = {0, 0, 0, 0};
    if (s->lod_bias != 0.0f) st.lod_bias_non_zero = 1;
    if (s->min_mip_filter != RS_MIP_NONE || s->min_img_filter != s->mag_img_filter) {
        if (s->min_lod == s->max_lod) st.min_max_lod_equal = 1;
        else {
            if (s->min_lod > 0.0f) st.apply_min_lod = 1;
            if (s->max_lod < 15.0f) st.apply_max_lod = 1;
        }
    }
    return st;
}

/* rho for a quad: dims 1: max(|ds/dx|,|ds/dy|)*w (not squared); dims>=2: squared (no_rho_approx):
 * max(sum_i (dc_i/dx * size_i)^2, sum_i (dc_i/dy * size_i)^2) */
static float quad_rho(int dims, const float c[4][3], const float size[3], int *squared)
{
    if (dims == 1) {
        float dx = c[1][0] - c[0][0], dy = c[2][0] - c[0][0];
        float r = fmax_(fabsf(dx), fabsf(dy));
        *squared = 0;
        return r * size[0];
    }
    float rx = 0, ry = 0;
    for (int i = 0; i < dims; i++) {
        float dx = (c[1][i] - c[0][i]) * size[i];
        float dy = (c[2][i] - c[0][i]) * size[i];
        float dx2 = dx * dx, dy2 = dy * dy;
        if (i == 0) { rx = dx2; ry = dy2; }
        else { rx = rx + dx2; ry = ry + dy2; }
    }
    *squared = 1;
    return fmax_(rx, ry);
}

static rs_lod compute_lod_from_rho(const rs_sampler *s, float rho, int squared)
{
    static_lod_state st = lod_state(s);
    rs_lod L = {0, 0, 0.0f};
    float lod;
    if (st.min_max_lod_equal) {
        lod = s->min_lod;
    } else {
        if (!st.lod_bias_non_zero && !st.apply_max_lod && !st.apply_min_lod &&
            (s->min_mip_filter == RS_MIP_NONE || s->min_mip_filter == RS_MIP_NEAREST)) {
            if (squared) {  /* lp_build_ilog2_sqrt: (exponent(rho^2) + 1) >> 1 */
                int e = (int)((fbits(rho) >> 23) & 255) - 126;
                L.ipart = e >> 1;
            } else {        /* lp_build_ilog2: exponent(rho * sqrt2) */
                float x = rho * (float)M_SQRT2;
                L.ipart = (int)((fbits(x) >> 23) & 255) - 127;
            }
            L.lod_positive = rho > 1.0f;
            if (rs_debug) printf("      special rho2 %.9g ipart %d pos %d\n", rho, L.ipart, L.lod_positive);
            return L;
        }
        if (!squared) rho = rho * rho;
        if (rs_debug) printf("      rho2 %.9g (0x%08x) bias %.9g\n", rho, fbits(rho), s->lod_bias);
        lod = fast_log2(rho);
        lod = lod * 0.5f;
        if (st.lod_bias_non_zero) lod = lod + s->lod_bias;
        if (st.apply_max_lod) lod = fmin_(lod, s->max_lod);
        if (st.apply_min_lod) lod = fmax_(lod, s->min_lod);
    }
    L.lod_positive = lod > 0.0f;
    if (rs_debug) printf("      lod %.9g\n", lod);
    if (s->min_mip_filter == RS_MIP_LINEAR) {
        float fl = floorf(lod);
        L.fpart = lod - fl;
        L.ipart = cvtt(fl);
    } else {
        L.ipart = cvtr(lod);
    }
    return L;
}

/* ---------------------------------------------------------------- AoS path (lp_bld_sample_aos.c) */
static int aos_wrap_nearest(float coord, int len, int pot, int wrap)
{
    float u = coord * (float)len;          /* lp_build_unnormalized_coords */
    int i = ifloor_(u);
    if (wrap == RS_WRAP_REPEAT) {
        if (pot) return i & (len - 1);
        float f = fract_safe(coord);
        f = f * (float)len;
        return cvtt(f);
    }
    return iclamp(i, 0, len - 1);          /* CLAMP_TO_EDGE */
}

static void aos_wrap_linear(float coord, int len, int pot, int wrap, int *i0, int *i1, int *w)
{
    if (wrap == RS_WRAP_REPEAT && !pot) {  /* lp_build_coord_repeat_npot_linear_int */
        float f = fract_(coord);
        f = f * (float)len;
        f = f * 256.0f;
        int U = cvtr(f) - 128;
        *w = U & 255;
        int c0 = U >> 8;
        if (c0 < 0) c0 = len - 1;
        c0 = imin_(c0, len - 1);
        *i0 = c0;
        *i1 = c0 != len - 1 ? c0 + 1 : 0;
        return;
    }
    float u = coord * (float)(len * 256);  /* size << 8 as float */
    int U = cvtr(u) - 128;
    int c0 = U >> 8;
    *w = U & 255;
    if (wrap == RS_WRAP_REPEAT) {
        c0 &= len - 1;
        *i0 = c0;
        *i1 = c0 != len - 1 ? c0 + 1 : 0;
    } else {                               /* CLAMP_TO_EDGE */
        int lm = c0 >= 0, um = c0 < len - 1;
        int c = lm ? c0 : 0;
        c = um ? c : len - 1;
        *i0 = c;
        *i1 = (lm && um) ? c + 1 : c;
    }
}

/* lp_build_lerp with LP_BLD_LERP_PRESCALED_WEIGHTS on unorm8: pmulhrsw(w, (b-a)<<7) & 0xff + a */
static inline unsigned lerp8(int w, unsigned a, unsigned b)
{
    int d = (int)b - (int)a;
    int r = (w * d * 128 + 0x4000) >> 15;
    return (a + (unsigned)(r & 0xff)) & 0xff;
}

typedef struct { const rs_texture *t; int dims; int face; } smp_ctx;

static void level_dims(const rs_texture *t, int lvl, int *w, int *h, int *d)
{
    *w = minify(t->width0, lvl);
    *h = t->target == RS_TEX_1D ? 1 : minify(t->height0, lvl);
    *d = t->target == RS_TEX_3D ? minify(t->depth0, lvl) : 1;
}

static void aos_sample_level(const rs_texture *t, const rs_sampler *s, int filter, int lvl, int face,
                             const float c[3], unsigned out[4])
{
    int dims = t->target == RS_TEX_1D ? 1 : (t->target == RS_TEX_3D ? 3 : 2);
    int w, h, d;
    level_dims(t, lvl, &w, &h, &d);
    const rs_image *im = img_of(t, lvl, face);
    int wraps[3] = { s->wrap_s, s->wrap_t, s->wrap_r };
    int lens[3] = { w, h, d };
    int pots[3] = { is_pot(t->width0), is_pot(t->height0), is_pot(t->depth0) };
    if (t->target == RS_TEX_CUBE) wraps[0] = wraps[1] = RS_WRAP_CLAMP_TO_EDGE;
    if (filter == RS_FILTER_NEAREST) {
        int xyz[3] = { 0, 0, 0 };
        for (int i = 0; i < dims; i++) xyz[i] = aos_wrap_nearest(c[i], lens[i], pots[i], wraps[i]);
        fetch_u8(t, im, xyz[0], xyz[1], xyz[2], out);
        return;
    }
    int i0[3] = { 0, 0, 0 }, i1[3] = { 0, 0, 0 }, wt[3] = { 0, 0, 0 };
    for (int i = 0; i < dims; i++) aos_wrap_linear(c[i], lens[i], pots[i], wraps[i], &i0[i], &i1[i], &wt[i]);
    unsigned v[2][2][2][4];
    int nz = dims >= 3 ? 2 : 1, ny = dims >= 2 ? 2 : 1;
    for (int z = 0; z < nz; z++)
        for (int y = 0; y < ny; y++)
            for (int x = 0; x < 2; x++)
                fetch_u8(t, im, x ? i1[0] : i0[0], y ? i1[1] : i0[1], z ? i1[2] : i0[2], v[z][y][x]);
    for (int ch = 0; ch < 4; ch++) {
        unsigned r[2];
        for (int z = 0; z < nz; z++) {
            unsigned a = lerp8(wt[0], v[z][0][0][ch], v[z][0][1][ch]);
            if (dims >= 2) {
                unsigned b = lerp8(wt[0], v[z][1][0][ch], v[z][1][1][ch]);
                a = lerp8(wt[1], a, b);
            }
            r[z] = a;
        }
        out[ch] = dims >= 3 ? lerp8(wt[2], r[0], r[1]) : r[0];
    }
}

/* ---------------------------------------------------------------- SoA path (lp_bld_sample_soa.c) */
static float coord_mirror(float coord)   /* lp_build_coord_mirror(posOnly = TRUE) */
{
    float c = coord * 0.5f;
    float f = round_even(c);
    f = c - f;
    c = f + f;
    c = fabsf(c);
    return fmax_(c, 0.0f);
}

static int soa_wrap_nearest(float coord, int len, int pot, int wrap)
{
    float lf = (float)len;
    int i;
    switch (wrap) {
    case RS_WRAP_REPEAT:
        if (pot) { i = ifloor_(coord * lf); return i & (len - 1); }
        return cvtt(fract_safe(coord) * lf);
    case RS_WRAP_CLAMP:
    case RS_WRAP_CLAMP_TO_EDGE:
        i = cvtt(coord * lf);
        return iclamp(i, 0, len - 1);
    case RS_WRAP_CLAMP_TO_BORDER:
        return ifloor_(coord * lf);
    case RS_WRAP_MIRROR_REPEAT:
        i = cvtt(coord_mirror(coord) * lf);
        return imin_(i, len - 1);
    }
    return 0;
}

static void soa_wrap_linear(float coord, int len, int pot, int wrap, int *x0, int *x1, float *wt)
{
    float lf = (float)len, u, fl;
    int c0;
    switch (wrap) {
    case RS_WRAP_REPEAT:
        if (pot) {
            u = coord * lf;
            u = u - 0.5f;
            fl = floorf(u); *wt = u - fl; c0 = cvtt(fl);
            *x0 = c0 & (len - 1);
            *x1 = (c0 + 1) & (len - 1);
        } else {
            u = fract_(coord);
            u = u * lf;
            u = u - 0.5f;
            int neg = u < 0.0f;
            fl = floorf(u); *wt = u - fl; c0 = cvtt(fl);
            if (neg) c0 = len - 1;
            *x0 = c0;
            *x1 = c0 != len - 1 ? c0 + 1 : 0;
        }
        return;
    case RS_WRAP_CLAMP:
        u = coord * lf;
        u = fmin_(fmax_(u, 0.0f), lf);  /* lp_build_clamp */
        u = u - 0.5f;
        fl = floorf(u); *wt = u - fl; c0 = cvtt(fl);
        *x0 = c0; *x1 = c0 + 1;
        return;
    case RS_WRAP_CLAMP_TO_EDGE:
        u = coord * lf;
        u = fmin_(u, lf);
        u = u - 0.5f;
        u = fmax_(u, 0.0f);
        fl = floorf(u); *wt = u - fl; c0 = cvtt(fl);
        *x0 = c0; *x1 = imin_(c0 + 1, len - 1);
        return;
    case RS_WRAP_CLAMP_TO_BORDER:
        u = coord * lf;
        u = u - 0.5f;
        fl = floorf(u); *wt = u - fl; c0 = cvtt(fl);
        *x0 = c0; *x1 = c0 + 1;
        return;
    case RS_WRAP_MIRROR_REPEAT:
        u = coord_mirror(coord);
        u = u * lf;
        u = u - 0.5f;
        fl = floorf(u); *wt = u - fl; c0 = cvtt(fl);
        *x0 = imax_(c0, 0);
        *x1 = imin_(c0 + 1, len - 1);
        return;
    }
}

static int wrap_uses_border(int wrap, const rs_sampler *s)
{
    if (wrap == RS_WRAP_CLAMP_TO_BORDER) return 1;
    if (wrap == RS_WRAP_CLAMP)
        return !(s->min_img_filter == RS_FILTER_NEAREST && s->mag_img_filter == RS_FILTER_NEAREST);
    return 0;
}

static void border_clamped(const rs_texture *t, const rs_sampler *s, float b[4])
{
    for (int c = 0; c < 4; c++) b[c] = fmin_(fmax_(s->border[c], 0.0f), 1.0f); /* unorm formats */
    (void)t;
}

/* lp_build_sample_texel_soa: fetch with border replacement of the channels the format has */
static void soa_texel(const rs_texture *t, const rs_sampler *s, const rs_image *im, int dims,
                      const int wraps[3], int x, int y, int z, const int lens[3], float out[4])
{
    int ub = 0;
    int xyz[3] = { x, y, z };
    for (int i = 0; i < dims; i++)
        if (wrap_uses_border(wraps[i], s) && (xyz[i] < 0 || xyz[i] >= lens[i])) ub = 1;
    if (ub) { x = y = z = 0; }
    fetch_f(t, im, x, y, z, out);
    if (ub) {
        float b[4];
        border_clamped(t, s, b);
        if (t->fmt.depth) out[0] = b[0];   /* Z formats: swizzle X___ -> only channel 0 replaced */
        else
            for (int c = 0; c < 4; c++)
                if (t->fmt.swz[c] <= RS_SW_W) out[c] = b[c];
    }
}

static inline float lerpf(float w, float a, float b) { return fmaf(w, b - a, a); } /* lp_build_mad */

/* lp_build_sample_comparefunc: (ref FUNC texel), ordered except NOTEQUAL */
static int cmpf(int func, float p, float t)
{
    switch (func) {
    case RS_FUNC_NEVER: return 0;
    case RS_FUNC_LESS: return p < t;
    case RS_FUNC_EQUAL: return p == t;
    case RS_FUNC_LEQUAL: return p <= t;
    case RS_FUNC_GREATER: return p > t;
    case RS_FUNC_NOTEQUAL: return !(p == t);
    case RS_FUNC_GEQUAL: return p >= t;
    default: return 1;
    }
}

/* lp_build_masklerp: (m1 ? w : 0) + (m0 ? 1-w : 0) */
static inline float masklerp(float w, int m0, int m1)
{
    float w2 = 1.0f - w;
    return (m1 ? w : 0.0f) + (m0 ? w2 : 0.0f);
}

/* linear_mask: 1 = linear, 0 = "nearest via linear weights" (lp_build_sample_mipmap_both) */
static void soa_sample_level(const rs_texture *t, const rs_sampler *s, int filter, int lvl, int face,
                             const float c[3], float ref, int emulate_nearest, float out[4])
{
    int dims = t->target == RS_TEX_1D ? 1 : (t->target == RS_TEX_3D ? 3 : 2);
    int w, h, d;
    level_dims(t, lvl, &w, &h, &d);
    const rs_image *im = img_of(t, lvl, face);
    int wraps[3] = { s->wrap_s, s->wrap_t, s->wrap_r };
    int lens[3] = { w, h, d };
    int pots[3] = { is_pot(t->width0), is_pot(t->height0), is_pot(t->depth0) };
    if (t->target == RS_TEX_CUBE) wraps[0] = wraps[1] = RS_WRAP_CLAMP_TO_EDGE;
    if (s->compare) ref = fmin_(fmax_(ref, 0.0f), 1.0f);   /* lp_build_sample_common: clamp for unorm depth */
    if (filter == RS_FILTER_NEAREST) {
        int xyz[3] = { 0, 0, 0 };
        for (int i = 0; i < dims; i++) xyz[i] = soa_wrap_nearest(c[i], lens[i], pots[i], wraps[i]);
        soa_texel(t, s, im, dims, wraps, xyz[0], xyz[1], xyz[2], lens, out);
        if (s->compare) out[0] = out[1] = out[2] = out[3] = cmpf(s->compare_func, ref, out[0]) ? 1.0f : 0.0f;
        return;
    }
    int x0[3] = { 0, 0, 0 }, x1[3] = { 0, 0, 0 };
    float wt[3] = { 0, 0, 0 };
    for (int i = 0; i < dims; i++) soa_wrap_linear(c[i], lens[i], pots[i], wraps[i], &x0[i], &x1[i], &wt[i]);
    if (emulate_nearest)
        for (int i = 0; i < dims; i++) wt[i] = wt[i] > 0.5f ? 1.0f : 0.0f;
    float v[2][2][2][4];
    int nz = dims >= 3 ? 2 : 1, ny = dims >= 2 ? 2 : 1;
    for (int zz = 0; zz < nz; zz++)
        for (int yy = 0; yy < ny; yy++)
            for (int xx = 0; xx < 2; xx++)
                soa_texel(t, s, im, dims, wraps, xx ? x1[0] : x0[0], yy ? x1[1] : x0[1], zz ? x1[2] : x0[2],
                          lens, v[zz][yy][xx]);
    if (rs_debug)
        printf("      lvl %d c=(%.9g,%.9g) x %d,%d y %d,%d w %.9g %.9g v00 %.9g v01 %.9g v10 %.9g v11 %.9g\n", lvl, c[0], c[1],
               x0[0], x1[0], x0[1], x1[1], wt[0], wt[1], v[0][0][0][0], v[0][0][1][0], v[0][1][0][0], v[0][1][1][0]);
    if (s->compare) {  /* percentage-closer: lp_build_masklerp / masklerp2d (3D shadow not in GL 1.x) */
        int m00 = cmpf(s->compare_func, ref, v[0][0][0][0]), m01 = cmpf(s->compare_func, ref, v[0][0][1][0]);
        float r;
        if (dims == 1) r = masklerp(wt[0], m00, m01);
        else {
            int m10 = cmpf(s->compare_func, ref, v[0][1][0][0]), m11 = cmpf(s->compare_func, ref, v[0][1][1][0]);
            float a = masklerp(wt[0], m00, m01), b = masklerp(wt[0], m10, m11);
            r = lerpf(wt[1], a, b);
        }
        out[0] = out[1] = out[2] = out[3] = r;
        return;
    }
    for (int ch = 0; ch < 4; ch++) {
        float r[2];
        for (int zz = 0; zz < nz; zz++) {
            float a = lerpf(wt[0], v[zz][0][0][ch], v[zz][0][1][ch]);
            if (dims >= 2) {
                float b = lerpf(wt[0], v[zz][1][0][ch], v[zz][1][1][ch]);
                a = lerpf(wt[1], a, b);
            }
            r[zz] = a;
        }
        out[ch] = dims >= 3 ? lerpf(wt[2], r[0], r[1]) : r[0];
    }
}

/* ---------------------------------------------------------------- top level */
static int effective_mip_filter(const rs_texture *t, const rs_sampler *s)
{
    /* lp_build_sample_soa_code: level_zero_only (view last_level == 0) && max_lod > 0 -> NONE */
    if (t->last_level == 0 && s->max_lod > 0.0f) return RS_MIP_NONE;
    return s->min_mip_filter;
}

int rs_uses_aos(const rs_texture *t, const rs_sampler *s)
{
    int dims = t->target == RS_TEX_1D ? 1 : (t->target == RS_TEX_3D ? 3 : 2);
    if (!fmt_fits_8unorm(&t->fmt) || s->compare) return 0;
    int ws = s->wrap_s, wt = s->wrap_t, wr = s->wrap_r;
    if (t->target == RS_TEX_CUBE) ws = wt = RS_WRAP_CLAMP_TO_EDGE;
    int simple_s = ws == RS_WRAP_REPEAT || ws == RS_WRAP_CLAMP_TO_EDGE;
    int simple_t = wt == RS_WRAP_REPEAT || wt == RS_WRAP_CLAMP_TO_EDGE;
    int simple_r = wr == RS_WRAP_REPEAT || wr == RS_WRAP_CLAMP_TO_EDGE;
    if (!simple_s) return 0;
    if (dims > 1 && !simple_t) return 0;
    if (dims > 2 && !simple_r) return 0;
    if (t->target == RS_TEX_CUBE && s->seamless &&
        (s->min_img_filter == RS_FILTER_LINEAR || s->mag_img_filter == RS_FILTER_LINEAR)) return 0;
    /* per-pixel lod (cube + mipmapping) needs min == mag for AoS */
    if (t->target == RS_TEX_CUBE && effective_mip_filter(t, s) != RS_MIP_NONE &&
        s->min_img_filter != s->mag_img_filter) return 0;
    return 1;
}


static void project(const float tc[4][4], float c[4][3])
{
    for (int p = 0; p < 4; p++) {
        float rq = 1.0f / tc[p][3];         /* nir_lower_tex project_src: frcp + fmul */
        for (int i = 0; i < 3; i++) c[p][i] = tc[p][i] * rq;
    }
}

/* ---------------------------------------------------------------- cube maps (lp_build_cube_lookup) */
typedef struct {
    float s, t;        /* face coords in [0,1] */
    int face;          /* PIPE_TEX_FACE_*: +X,-X,+Y,-Y,+Z,-Z */
    float rho;         /* squared rho from the transformed derivatives (if computed) */
} cube_px;

static void cube_map_dir(int axis, int neg, float s, float t, float r, float *fs, float *ft)
{
    /* sign flips via xor with the sign bit of the major axis value */
    switch (axis) {
    case 0: *fs = neg ? r : -r; *ft = -t; break;
    case 1: *fs = s; *ft = neg ? -r : r; break;
    default: *fs = neg ? -s : s; *ft = -t; break;
    }
}

static void cube_lookup(const float c[4][3], int need_derivs, const float size[2], cube_px out[4])
{
    for (int p = 0; p < 4; p++) {
        float s = c[p][0], t = c[p][1], r = c[p][2];
        float as = fabsf(s), at = fabsf(t), ar = fabsf(r);
        int sel0 = as > at;                       /* strict */
        int sel1 = ar >= fmax_(as, at);
        int axis = sel1 ? 2 : (sel0 ? 0 : 1);
        float ma = axis == 0 ? s : (axis == 1 ? t : r);
        int neg = (fbits(ma) >> 31) & 1;
        float fs, ft;
        cube_map_dir(axis, neg, s, t, r, &fs, &ft);
        out[p].face = axis * 2 + neg;
        out[p].rho = 0.0f;
        if (!need_derivs) {
            float am = fabsf(ma);
            float imapos = am > 0.0f ? 0.5f / am : 0.0f;   /* lp_build_cube_imapos */
            out[p].s = fs * imapos + 0.5f;
            out[p].t = ft * imapos + 0.5f;
            continue;
        }
        float ima = 1.0f / ma;
        float imahalf = 0.5f * ima;
        float imahalfpos = fabsf(imahalf);
        /* lp_build_ddx / lp_build_ddy: per row / per column differences */
        int row = p >> 1, col = p & 1;
        float ddx[3], ddy[3];
        for (int i = 0; i < 3; i++) {
            ddx[i] = c[row * 2 + 1][i] - c[row * 2][i];
            ddy[i] = c[2 + col][i] - c[col][i];
        }
        float madx = ddx[axis], mady = ddy[axis];
        float fsdx, ftdx, fsdy, ftdy;
        cube_map_dir(axis, neg, ddx[0], ddx[1], ddx[2], &fsdx, &ftdx);
        cube_map_dir(axis, neg, ddy[0], ddy[1], ddy[2], &fsdy, &ftdy);
        float mxd = madx * ima, myd = mady * ima;
        float dsdx = (fsdx - mxd * fs) * imahalf;
        float dtdx = (ftdx - mxd * ft) * imahalf;
        float dsdy = (fsdy - myd * fs) * imahalf;
        float dtdy = (ftdy - myd * ft) * imahalf;
        out[p].s = fs * imahalfpos + 0.5f;
        out[p].t = ft * imahalfpos + 0.5f;
        /* lp_build_rho with derivs, no_rho_opt: squared */
        float a = size[0] * dsdx, b = size[1] * dtdx, cc = size[0] * dsdy, d = size[1] * dtdy;
        float rx = a * a + b * b, ry = cc * cc + d * d;
        float rho = fmax_(rx, ry);
        if ((fbits(rho) & 0x7f800000) == 0x7f800000) rho = 0.0f;
        out[p].rho = rho;
    }
}

/* per-pixel sampling parameters after LOD selection */
typedef struct {
    float c[3];
    float ref;         /* shadow comparator (projected) */
    int face;
    rs_lod L;
    int lvl0, lvl1;
    float fpart;
} px_state;

static void levels_from_lod(const rs_texture *t, int mipf, px_state *ps)
{
    ps->lvl0 = ps->lvl1 = t->first_level;
    ps->fpart = 0.0f;
    if (mipf == RS_MIP_NEAREST) {
        ps->lvl0 = iclamp(ps->L.ipart + t->first_level, t->first_level, t->last_level);
    } else if (mipf == RS_MIP_LINEAR) {
        ps->lvl0 = ps->L.ipart + t->first_level;
        ps->lvl1 = ps->lvl0 + 1;
        ps->fpart = ps->L.fpart;
        if (ps->lvl0 < t->first_level) { ps->lvl0 = ps->lvl1 = t->first_level; ps->fpart = 0.0f; }
        if (ps->lvl0 >= t->last_level) { ps->lvl0 = ps->lvl1 = t->last_level; ps->fpart = 0.0f; }
    }
}

static rs_lod quad_lod(const rs_texture *t, const rs_sampler *s, const float c[4][3])
{
    int dims = t->target == RS_TEX_1D ? 1 : (t->target == RS_TEX_3D ? 3 : 2);
    int fl = t->first_level;
    float size[3] = { (float)minify(t->width0, fl), (float)minify(t->height0, fl),
                      (float)minify(t->depth0, fl) };
    int squared;
    float rho = quad_rho(dims, c, size, &squared);
    return compute_lod_from_rho(s, rho, squared);
}

/* coordinates, faces and LOD of the 4 pixels of a quad */
static void quad_setup(const rs_texture *t, const rs_sampler *s, const float tc[4][4], px_state ps[4])
{
    float c[4][3];
    project(tc, c);
    int need_lod = s->min_img_filter != s->mag_img_filter || s->min_mip_filter != RS_MIP_NONE;
    if (t->target == RS_TEX_CUBE) {
        static_lod_state st = lod_state(s);
        int need_derivs = need_lod && !st.min_max_lod_equal;
        int fl = t->first_level;
        float size[2] = { (float)minify(t->width0, fl), (float)minify(t->height0, fl) };
        cube_px cp[4];
        cube_lookup(c, need_derivs, size, cp);
        for (int p = 0; p < 4; p++) {
            ps[p].c[0] = cp[p].s; ps[p].c[1] = cp[p].t; ps[p].c[2] = 0.0f; ps[p].ref = 0.0f;
            ps[p].face = cp[p].face;
        }
        rs_lod L = { 0, 0, 0.0f };
        for (int p = 0; p < 4; p++) {
            if (need_lod) {
                /* per-pixel lod with mipmapping (bld.num_lods = vector length), else per quad (pixel 0) */
                int src = s->min_mip_filter != RS_MIP_NONE ? p : 0;
                L = compute_lod_from_rho(s, cp[src].rho, 1);
            }
            ps[p].L = L;
        }
    } else {
        rs_lod L = { 0, 0, 0.0f };
        if (need_lod) L = quad_lod(t, s, c);
        for (int p = 0; p < 4; p++) {
            for (int i = 0; i < 3; i++) ps[p].c[i] = c[p][i];
            /* ff_fragment_shader.cpp: comparator = texcoord[coords] -> 1D: t, 2D: r */
            ps[p].ref = t->target == RS_TEX_1D ? c[p][1] : c[p][2];
            ps[p].face = 0;
            ps[p].L = L;
        }
    }
    for (int p = 0; p < 4; p++) levels_from_lod(t, s->min_mip_filter, &ps[p]);
}

static void sample_quad_impl(const rs_texture *t, const rs_sampler *s0, const float tc[4][4],
                             const float partner_tc[4][4], float outf[4][4], uint8_t out8[4][4])
{
    rs_sampler s = *s0;
    s.min_mip_filter = effective_mip_filter(t, s0);
    px_state ps[4];
    quad_setup(t, &s, tc, ps);
    int aos = rs_uses_aos(t, s0);   /* uses the effective mip filter */
    int filter[4], mipf[4], emulate[4];
    for (int p = 0; p < 4; p++) {
        int minify_ = s.min_img_filter == s.mag_img_filter ? 1 : ps[p].L.lod_positive;
        filter[p] = minify_ ? s.min_img_filter : s.mag_img_filter;
        mipf[p] = minify_ ? s.min_mip_filter : RS_MIP_NONE;
        emulate[p] = 0;
    }
    if (!aos && s.min_img_filter != s.mag_img_filter) {
        /* lp_build_sample_general with num_lods > 1 (8-wide AVX vectors = 2 quads, lod per quad or per
         * pixel): if any pixel of the 8 needs the LINEAR filter, all 8 go through
         * lp_build_sample_mipmap_both, where NEAREST pixels are sampled with linear wrapping and the
         * weights forced to (frac > 0.5 ? 1 : 0), with the min mip filter. */
        px_state pp[4];
        int any = 0, lin_min = s.min_img_filter == RS_FILTER_LINEAR;
        int mine[4];
        for (int p = 0; p < 4; p++) {
            mine[p] = lin_min ? ps[p].L.lod_positive : !ps[p].L.lod_positive;
            any |= mine[p];
        }
        if (partner_tc) {
            quad_setup(t, &s, partner_tc, pp);
            for (int p = 0; p < 4; p++) any |= lin_min ? pp[p].L.lod_positive : !pp[p].L.lod_positive;
        }
        for (int p = 0; p < 4; p++) {
            if (any) {
                filter[p] = RS_FILTER_LINEAR;
                emulate[p] = !mine[p];
                mipf[p] = s.min_mip_filter;
            } else {
                filter[p] = RS_FILTER_NEAREST;
                mipf[p] = lin_min ? RS_MIP_NONE : s.min_mip_filter;
            }
        }
    }
    for (int p = 0; p < 4; p++) {
        const px_state *q = &ps[p];
        if (aos) {
            unsigned a[4], b[4];
            aos_sample_level(t, &s, filter[p], q->lvl0, q->face, q->c, a);
            if (mipf[p] == RS_MIP_LINEAR) {
                int w = cvtt(q->fpart * 256.0f);   /* FPToSI(lod_fpart * 256) */
                if (w > 0) {
                    aos_sample_level(t, &s, filter[p], q->lvl1, q->face, q->c, b);
                    for (int ch = 0; ch < 4; ch++) a[ch] = lerp8(w, a[ch], b[ch]);
                }
            }
            for (int ch = 0; ch < 4; ch++) {
                int sw = t->view_swz[ch];
                unsigned r = sw <= RS_SW_W ? a[sw] : (sw == RS_SW_1 ? 255 : 0);
                /* lp_build_rgba8_to_fi32_soa: c * (float)(1/255), then the colour-buffer conversion */
                float f = (float)r * (float)(1.0 / 255.0);
                if (outf) outf[p][ch] = f;
                if (out8) out8[p][ch] = rs_float_to_unorm8(f);
            }
        } else {
            float a[4], b[4];
            soa_sample_level(t, &s, filter[p], q->lvl0, q->face, q->c, q->ref, emulate[p], a);
            if (rs_debug) printf("      px %d lvl %d %d fpart %.9g filter %d emu %d\n", p, q->lvl0, q->lvl1, q->fpart, filter[p], emulate[p]);
            if (mipf[p] == RS_MIP_LINEAR && q->fpart > 0.0f) {
                soa_sample_level(t, &s, filter[p], q->lvl1, q->face, q->c, q->ref, emulate[p], b);
                for (int ch = 0; ch < 4; ch++) a[ch] = lerpf(q->fpart, a[ch], b[ch]);
            }
            for (int ch = 0; ch < 4; ch++) {
                int sw = t->view_swz[ch];
                float r = sw <= RS_SW_W ? a[sw] : (sw == RS_SW_1 ? 1.0f : 0.0f);
                if (outf) outf[p][ch] = r;
                if (out8) out8[p][ch] = rs_float_to_unorm8(r);
            }
        }
    }
}

void rs_sample_quad(const rs_texture *t, const rs_sampler *s, const float tc[4][4], const float partner_tc[4][4],
                    uint8_t out[4][4])
{
    sample_quad_impl(t, s, tc, partner_tc, NULL, out);
}

void rs_sample_quad_f(const rs_texture *t, const rs_sampler *s, const float tc[4][4], const float partner_tc[4][4],
                      float out[4][4])
{
    sample_quad_impl(t, s, tc, partner_tc, out, NULL);
}
