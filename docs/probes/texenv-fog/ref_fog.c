/* ref_fog.c - reference model of Mesa 22.3.6 llvmpipe fixed-function fog, from the vertex's fog coordinate to
 * the RGBA8 pixel.  Plain C, no GL calls; included by val_fog.c.  Build with -ffp-contract=off: every operation
 * below is a single IEEE f32 operation unless written fmaf().
 *
 *   vertex stage (ffvertex_prog.c:1388 build_fog, lowered by prog_to_nir + nir_lower_alu_width):
 *     FOG_COORD source      : fogc = |attr.x|                                      (FDM_FROM_ARRAY: ABS)
 *     FRAGMENT_DEPTH source : z_e = eye z, fogc = |z_e|   (EYE_PLANE_ABSOLUTE_NV, the default)
 *                             z_e        (GL_FOG_DISTANCE_MODE_NV = GL_EYE_PLANE)
 *                             sqrt((z*z + y*y) + x*x)  (GL_EYE_RADIAL_NV: RSQ then RCP, which NIR turns into fsqrt)
 *       eye z is DP4(pos, MV row 2) = ((w*m14 + z*m10) + y*m6) + x*m2 unless the program already computed the
 *       full eye position (lighting in eye space, e.g. a positional light; radial mode), in which case it is the
 *       MUL/MAD form ((x*m2 + y*m6) + z*m10) + w*m14.
 *   rasterizer: FOGC is a perspective-correct varying (not affected by glShadeModel(GL_FLAT)), llvmpipe planes in
 *     y-down space evaluated with fma (same as colours: /work/main/crates/raster/src/triangle.rs).
 *   fragment stage (ff_fragment_shader.cpp:895 emit_fog_instructions), after texturing and colour sum:
 *     LINEAR: f = fogc*p0 + p1          p0 = End==Start ? 1 : (float)(-1.0f/(End-Start)), p1 = End*-p0
 *     EXP   : f = exp2(-(fogc*p2))      p2 = (float)(Density*M_LOG2E)   (double multiply)
 *     EXP2  : t = fogc*p3; f = exp2(-(t*t))   p3 = (float)(Density*1.201122408786449815)
 *     f = min(max(f, 0), 1); rgb = fogcolor*(1-f) + rgb*f  (two products, one add); alpha untouched.
 *     exp2 = gallivm lp_build_exp2 (degree-5 polynomial with FMAs).  Fog colour is the clamped glFog colour.
 */
#include <math.h>
#include <string.h>
#include <stdint.h>

typedef struct {
    unsigned mode;                 /* GL_LINEAR 0x2601, GL_EXP 0x0800, GL_EXP2 0x0801 */
    float start, end, density, color[4];
} fog_params;

/* ---------------- vertex stage */
enum { FOGSRC_COORD, FOGSRC_DEPTH_ABS, FOGSRC_DEPTH_SIGNED, FOGSRC_DEPTH_RADIAL };

/* mv: column-major modelview as glGetFloatv(GL_MODELVIEW_MATRIX) returns it; obj: object position (x,y,z,w);
 * eye_pos_computed: the vertex program already built the full eye position (MUL/MAD form) */
static float fog_vertex(int src, const float mv[16], const float obj[4], int eye_pos_computed, float attr) {
    if (src == FOGSRC_COORD) return fabsf(attr);
    float x = obj[0], y = obj[1], z = obj[2], w = obj[3];
    if (src == FOGSRC_DEPTH_RADIAL) {
        float ex = ((x * mv[0] + y * mv[4]) + z * mv[8]) + w * mv[12];
        float ey = ((x * mv[1] + y * mv[5]) + z * mv[9]) + w * mv[13];
        float ez = ((x * mv[2] + y * mv[6]) + z * mv[10]) + w * mv[14];
        float d = (ez * ez + ey * ey) + ex * ex;
        return sqrtf(d);   /* RSQ+RCP = frcp(frsq(fabs d)) -> fsqrt by nir_opt_algebraic.py:1325 */
    }
    float ez = eye_pos_computed ? ((x * mv[2] + y * mv[6]) + z * mv[10]) + w * mv[14]
                                : ((w * mv[14] + z * mv[10]) + y * mv[6]) + x * mv[2];
    return src == FOGSRC_DEPTH_ABS ? fabsf(ez) : ez;
}

/* clip position as the ff vertex program computes it: MVP columns, ((x*c0 + y*c1) + z*c2) + w*c3 */
static void fog_clip(const float mvp[16], const float obj[4], float clip[4]) {
    for (int r = 0; r < 4; r++)
        clip[r] = ((obj[0] * mvp[r] + obj[1] * mvp[4 + r]) + obj[2] * mvp[8 + r]) + obj[3] * mvp[12 + r];
}

/* ---------------- rasterizer: llvmpipe attribute planes (lp_state_setup.c / lp_bld_interp.c), as in
 * /work/main/crates/raster/src/triangle.rs PlaneGeometry + TriangleSetup::varyings_at */
typedef struct { float x, yd, inv_w; } fog_winpos;
typedef struct { float x0c, y0c, dy20_ooa, dy01_ooa, dx20_ooa, dx01_ooa; int swap; } fog_geom;

/* window position from clip coordinates for a W x H viewport at (0,0): fused viewport transform (draw_llvm.c) */
static fog_winpos fog_window(const float clip[4], int W, int H) {
    fog_winpos p;
    p.inv_w = 1.0f / clip[3];
    float hw = W * 0.5f, hh = H * 0.5f;
    p.x = fmaf(clip[0] * p.inv_w, hw, hw);
    p.yd = fmaf(clip[1] * p.inv_w, -hh, (float)H - hh);
    return p;
}
/* ccw: the triangle is counter-clockwise in GL window space (y up); clockwise ones are set up as (v1, v0, v2) */
static fog_geom fog_geometry(const fog_winpos v[3], int ccw) {
    fog_geom g;
    const fog_winpos *o0 = ccw ? &v[0] : &v[1], *o1 = ccw ? &v[1] : &v[0], *o2 = &v[2];
    g.swap = !ccw;
    float dx01 = o0->x - o1->x, dy01 = o0->yd - o1->yd, dx20 = o2->x - o0->x, dy20 = o2->yd - o0->yd;
    float e = dx01 * dy20, f = dy01 * dx20;
    float ooa = 1.0f / (e - f);
    g.x0c = o0->x - 0.5f; g.y0c = o0->yd - 0.5f;
    g.dy20_ooa = dy20 * ooa; g.dy01_ooa = dy01 * ooa; g.dx20_ooa = dx20 * ooa; g.dx01_ooa = dx01 * ooa;
    return g;
}
static void fog_plane(const fog_geom *g, const float a_in[3], float pl[3]) {
    float a[3] = {g->swap ? a_in[1] : a_in[0], g->swap ? a_in[0] : a_in[1], a_in[2]};
    float da01 = a[0] - a[1], da20 = a[2] - a[0];
    float dadx = da01 * g->dy20_ooa - da20 * g->dy01_ooa;
    float dady = da20 * g->dx01_ooa - da01 * g->dx20_ooa;
    pl[0] = a[0] - (dadx * g->x0c + dady * g->y0c);
    pl[1] = dadx; pl[2] = dady;
}
/* perspective-correct value of a per-vertex attribute at pixel (x, y) (GL window coords, y up) */
static float fog_interp(const fog_winpos v[3], int ccw, const float attr[3], int x, int y, int H) {
    fog_geom g = fog_geometry(v, ccw);
    float wa[3] = {v[0].inv_w, v[1].inv_w, v[2].inv_w};
    float aa[3] = {attr[0] * v[0].inv_w, attr[1] * v[1].inv_w, attr[2] * v[2].inv_w};
    float wp[3], ap[3];
    fog_plane(&g, wa, wp); fog_plane(&g, aa, ap);
    float xf = (float)x, yf = (float)(H - 1 - y);
    float oow = 1.0f / fmaf(wp[2], yf, fmaf(wp[1], xf, wp[0]));
    return fmaf(ap[2], yf, fmaf(ap[1], xf, ap[0])) * oow;
}

/* points (lp_setup_point.c:77 point_persp_coeff): a perspective varying is stored premultiplied, a0 = v * (1/w),
 * and the fragment shader multiplies by 1/(1/w) (lp_bld_interp.c:419), so a point's value is (v*iw)*(1/iw),
 * iw = 1/clip_w, not exactly v when clip w != 1 (also for colours/texcoords of smooth-shaded points) */
static float fog_point(float v, float clip_w) {
    float iw = 1.0f / clip_w;
    return (v * iw) * (1.0f / iw);
}

/* ---------------- fragment stage */
static float fog_exp2(float x) {   /* gallivm lp_build_exp2, lp_bld_arit.c:3231 */
    static const float c[6] = {1.0f, 0.693153073200168932794f, 0.240153617044375388211f,
                               0.0558263180532956664775f, 0.00898934009049466391101f, 0.00187757667519147912699f};
    if (x > 128.0f) x = 128.0f;
    if (x < -126.99999f) x = -126.99999f;
    float ip = floorf(x), fp = x - ip;
    int32_t e = ((int32_t)ip + 127) << 23;
    float expip; memcpy(&expip, &e, 4);
    float x2 = fp * fp;
    float odd = fmaf(x2, c[5], c[3]), even = fmaf(x2, c[4], c[2]);
    odd = fmaf(x2, odd, c[1]);
    even = fmaf(x2, even, c[0]);
    return expip * fmaf(odd, fp, even);
}
static float fog_factor(const fog_params *p, float fogc) {
    float f;
    if (p->mode == 0x2601) {                      /* GL_LINEAR */
        float p0 = (p->end == p->start) ? 1.0f : (float)(-1.0f / (p->end - p->start));
        float p1 = p->end * -p0;
        f = fogc * p0 + p1;
    } else if (p->mode == 0x0800) {               /* GL_EXP */
        float p2 = (float)((double)p->density * 1.4426950408889634074);
        f = fog_exp2(-(fogc * p2));
    } else {                                      /* GL_EXP2 */
        float p3 = (float)((double)p->density * 1.201122408786449815);
        float t = fogc * p3;
        f = fog_exp2(-(t * t));
    }
    return fminf(fmaxf(f, 0.0f), 1.0f);
}
/* llvmpipe runs shaders with denormals flushed (FTZ/DAZ, util_fpstate_set_denorms_to_zero in lp_rast/draw):
 * a denormal result becomes 0.  Only visible in float buffers (values < 1.2e-38). */
static float fog_ftz(float x) { return fabsf(x) < 1.17549435e-38f ? 0.0f * x : x; }
static float fog_clamp01(float v) { return v < 0.0f ? 0.0f : (v > 1.0f ? 1.0f : v); }
/* colour: the fragment colour after texturing and colour sum (unclamped float) */
static void fog_apply(const fog_params *p, float fogc, const float color[4], float out[4]) {
    float f = fog_factor(p, fogc), omf = 1.0f - f;
    for (int c = 0; c < 3; c++) out[c] = fog_ftz(fog_ftz(fog_clamp01(p->color[c]) * omf) + fog_ftz(color[c] * f));
    out[3] = color[3];
}
static unsigned char fog_unorm8(float c) {
    if (!(c > 0.0f)) return 0;
    if (c > 1.0f) c = 1.0f;
    return (unsigned char)lrintf(c * 255.0f);
}
