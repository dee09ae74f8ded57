/* lp_interp.h - llvmpipe triangle attribute interpolation as fixedgl already matches it
 * (/work/main/crates/raster/src/triangle.rs TriangleSetup / PlaneGeometry, lib.rs window_position):
 * viewport transform with fma, f32 planes about the pixel centre in gallium's y-down space,
 * perspective-correct values a = fma(dady,y,fma(dadx,x,a0)) * (1 / fma(dwdy,y,fma(dwdx,x,w0))).
 * Compile with -ffp-contract=off. */
#ifndef LP_INTERP_H
#define LP_INTERP_H
#include <math.h>
#include <stdint.h>

typedef struct { float x, yd, inv_w; } lpi_winpos;

/* clip (x,y,z,w) -> window position for a viewport (0,0,W,H) on a framebuffer H rows high */
static lpi_winpos lpi_window(const float clip[4], int W, int H)
{
    float hw = (float)W * 0.5f, hh = (float)H * 0.5f;
    lpi_winpos p;
    p.inv_w = 1.0f / clip[3];
    float px = clip[0] * p.inv_w, py = clip[1] * p.inv_w;
    p.x = fmaf(px, hw, 0.0f + hw);
    p.yd = fmaf(py, -hh, (float)H - hh);
    return p;
}

static int64_t lpi_snap(float v)
{
    float s = (v - 0.5f) * 256.0f;
    return (int64_t)nearbyintf(s);
}

typedef struct {
    float x0c, y0c, dy20_ooa, dy01_ooa, dx20_ooa, dx01_ooa;
    int order[3];   /* vertex order used by the set-up code */
    float wplane[3];
} lpi_tri;

/* returns 0 when the snapped area is zero */
static int lpi_setup(lpi_tri *t, const lpi_winpos v[3], int H)
{
    int64_t xs[3], ys[3];
    for (int i = 0; i < 3; i++) {
        xs[i] = lpi_snap(v[i].x);
        ys[i] = (int64_t)(H - 1) * 256 - lpi_snap(v[i].yd);
    }
    int64_t area2 = (xs[1] - xs[0]) * (ys[2] - ys[0]) - (xs[2] - xs[0]) * (ys[1] - ys[0]);
    if (area2 == 0) return 0;
    if (area2 > 0) { t->order[0] = 0; t->order[1] = 1; t->order[2] = 2; }
    else { t->order[0] = 1; t->order[1] = 0; t->order[2] = 2; }
    const lpi_winpos *a = &v[t->order[0]], *b = &v[t->order[1]], *c = &v[t->order[2]];
    float dx01 = a->x - b->x, dy01 = a->yd - b->yd;
    float dx20 = c->x - a->x, dy20 = c->yd - a->yd;
    float e = dx01 * dy20, f = dy01 * dx20;
    float ooa = 1.0f / (e - f);
    t->x0c = a->x - 0.5f;
    t->y0c = a->yd - 0.5f;
    t->dy20_ooa = dy20 * ooa;
    t->dy01_ooa = dy01 * ooa;
    t->dx20_ooa = dx20 * ooa;
    t->dx01_ooa = dx01 * ooa;
    return 1;
}

static void lpi_plane(const lpi_tri *t, const float a_in[3], float out[3])
{
    float a0 = a_in[t->order[0]], a1 = a_in[t->order[1]], a2 = a_in[t->order[2]];
    float da01 = a0 - a1, da20 = a2 - a0;
    float dadx = da01 * t->dy20_ooa - da20 * t->dy01_ooa;
    float dady = da20 * t->dx01_ooa - da01 * t->dx20_ooa;
    float attr0 = a0 - (dadx * t->x0c + dady * t->y0c);
    out[0] = attr0; out[1] = dadx; out[2] = dady;
}

static inline float lpi_eval(const float p[3], float x, float yd)
{
    return fmaf(p[2], yd, fmaf(p[1], x, p[0]));
}

/* perspective planes for nattr attributes given per vertex (vals[v][k]) */
static void lpi_persp_planes(lpi_tri *t, const lpi_winpos v[3], int nattr, const float vals[3][8],
                             float planes[8][3])
{
    float w[3] = { v[0].inv_w, v[1].inv_w, v[2].inv_w };
    lpi_plane(t, w, t->wplane);
    for (int k = 0; k < nattr; k++) {
        float a[3];
        for (int i = 0; i < 3; i++) a[i] = vals[i][k] * v[i].inv_w;
        lpi_plane(t, a, planes[k]);
    }
}

static void lpi_eval_persp(const lpi_tri *t, int nattr, const float planes[8][3], int x, int yd, float *out)
{
    float xf = (float)x, yf = (float)yd;
    float oow = 1.0f / lpi_eval(t->wplane, xf, yf);
    for (int k = 0; k < nattr; k++) out[k] = lpi_eval(planes[k], xf, yf) * oow;
}
#endif
