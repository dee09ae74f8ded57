/* Reference model (plain C, no GL calls) of which window pixels glBitmap and glDrawPixels
 * (with glPixelZoom) cover on Mesa 22.3.6 llvmpipe / OSMesa, and which image texel each
 * covered pixel of a DrawPixels shows.  Compile the including file with -ffp-contract=off.
 *
 * DrawPixels (st_cb_drawpixels.c draw_textured_quad + st_draw_quad, draw module viewport,
 * llvmpipe triangle setup/raster, gallivm nearest sampling):
 *   x = lroundf(rasterpos.x), y = lroundf(rasterpos.y)                    (drawpix.c)
 *   zoom == (1,1): image clipped to the window/scissor, pixel (x+i, y+j) shows texel (i,j).
 *   otherwise a quad x0=(float)x, x1=(float)x + (float)(width*zoomX), y0, y1 likewise,
 *     clip c = v/(float)fbw*2-1 (f32, unfused), window = fma(c, fbw/2, fbw/2) (y: fma(cy, -fbh/2, fbh/2), y-down),
 *     triangles (v0,v1,v2),(v0,v2,v3) of v0=(x0,y1) v1=(x1,y1) v2=(x1,y0) v3=(x0,y0), texcoords (s,t):
 *     v0 (0,1) v1 (1,1) v2 (1,0) v3 (0,0); llvmpipe snapping + tie rule; f32 planes evaluated
 *     fma(dady, yd, fma(dadx, xd, a0)); texel = clamp((int)floorf(s * (float)width), 0, width-1).
 *   If a vertex is outside the window the two triangles go through draw_pipe_clip.c (planes x<=w,
 *   x>=-w, y<=w, y>=-w in that order; new vertices interpolated out + t*(in-out), unfused viewport
 *   x*(1/w)*scale + trans; clipped polygon emitted as triangles (v[i-1], v[i], v[0])).
 */
#ifndef PIXEL_MODEL_H
#define PIXEL_MODEL_H
#include <math.h>
#include <stdint.h>
#include <string.h>

/* ---------- glBitmap ---------- */
typedef struct { int swap, lsb_first, row_length, skip_rows, skip_pixels, alignment; } Unpack;

/* bit (col,row) of a bitmap image (row 0 = bottom), GL 1.5 unpacking of GL_BITMAP data */
static int pm_bitmap_bit(const unsigned char *data, int width, const Unpack *u, int col, int row) {
    int rl = u->row_length > 0 ? u->row_length : width;
    int bytes_per_row = (rl + 7) / 8;
    int a = u->alignment;
    int stride = (bytes_per_row + a - 1) / a * a;
    int bit = u->skip_pixels + col;
    const unsigned char *p = data + (size_t)(u->skip_rows + row) * stride + bit / 8;
    int b = bit % 8;
    return u->lsb_first ? (*p >> b) & 1 : (*p >> (7 - b)) & 1;
}
/* window position of the bitmap's lower-left pixel (drawpix.c _mesa_bitmap) */
static void pm_bitmap_origin(float rpx, float rpy, float xorig, float yorig, int *x, int *y) {
    *x = (int)floorf(rpx + 0.0001f - xorig);
    *y = (int)floorf(rpy + 0.0001f - yorig);
}
/* the new raster position after glBitmap (valid raster pos only) */
static void pm_bitmap_advance(float *rpx, float *rpy, float xmove, float ymove) { *rpx += xmove; *rpy += ymove; }

/* ---------- glDrawPixels with zoom ---------- */
typedef struct { float x, yd; float s, t; } PmVert;   /* window x, window y (y-down) */
typedef struct { long long fx[3], fy[3]; int ccw_ok; float a0[2], dadx[2], dady[2]; int valid; } PmTri;

static long long pm_snap(float v) { float s = (v - 0.5f) * 256.0f; return (long long)rintf(s); }

static void pm_tri_setup(PmTri *T, const PmVert *a, const PmVert *b, const PmVert *c, int fbh) {
    const PmVert *v[3] = {a, b, c};
    for (int i = 0; i < 3; i++) { T->fx[i] = pm_snap(v[i]->x); T->fy[i] = (long long)(fbh - 1) * 256 - pm_snap(v[i]->yd); }
    long long area = (T->fx[1] - T->fx[0]) * (T->fy[2] - T->fy[0]) - (T->fx[2] - T->fx[0]) * (T->fy[1] - T->fy[0]);
    T->valid = area != 0;
    int ccw = area > 0;
    T->ccw_ok = ccw;
    /* plane set-up in the order llvmpipe receives the vertices: (v0,v1,v2) if ccw (y up), else (v1,v0,v2) */
    const PmVert *o0 = ccw ? v[0] : v[1], *o1 = ccw ? v[1] : v[0], *o2 = v[2];
    float dx01 = o0->x - o1->x, dy01 = o0->yd - o1->yd, dx20 = o2->x - o0->x, dy20 = o2->yd - o0->yd;
    float e = dx01 * dy20, f = dy01 * dx20;
    float ooa = 1.0f / (e - f);
    float x0c = o0->x - 0.5f, y0c = o0->yd - 0.5f;
    float dy20_ooa = dy20 * ooa, dy01_ooa = dy01 * ooa, dx20_ooa = dx20 * ooa, dx01_ooa = dx01 * ooa;
    for (int k = 0; k < 2; k++) {
        float a0v = k ? o0->t : o0->s, a1v = k ? o1->t : o1->s, a2v = k ? o2->t : o2->s;
        float da01 = a0v - a1v, da20 = a2v - a0v;
        float dadx = da01 * dy20_ooa - da20 * dy01_ooa;
        float dady = da20 * dx01_ooa - da01 * dx20_ooa;
        T->dadx[k] = dadx; T->dady[k] = dady; T->a0[k] = a0v - (dadx * x0c + dady * y0c);
    }
}
/* is GL pixel (i,j) (y up) covered by the triangle (llvmpipe rule: left/bottom edges inclusive) */
static int pm_tri_covers(const PmTri *T, int i, int j) {
    if (!T->valid) return 0;
    long long px = (long long)i * 256, py = (long long)j * 256;
    int idx[3] = {0, 1, 2};
    if (!T->ccw_ok) { idx[1] = 2; idx[2] = 1; }
    for (int k = 0; k < 3; k++) {
        int a = idx[k], b = idx[(k + 1) % 3];
        long long dx = T->fx[b] - T->fx[a], dy = T->fy[b] - T->fy[a];
        long long E = dx * (py - T->fy[a]) - dy * (px - T->fx[a]);
        if (E < 0) return 0;
        if (E == 0 && !(dy < 0 || (dy == 0 && dx > 0))) return 0;
    }
    return 1;
}
typedef struct {
    int fbw, fbh, x, y, width, height;
    float zx, zy;
    int ntri;
    PmTri tri[32];
} PmDraw;

/* draw-module clip vertex: clip position (w = 1), window position, texcoord */
typedef struct { float c[4]; PmVert v; } PmCV;

static float pm_dot4(const float *a, const float *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]; }
/* draw_pipe_clip.c interp(): dst = out + t*(in - out); window from unfused viewport */
static void pm_interp(PmCV *dst, float t, const PmCV *out, const PmCV *in, float sx, float tx, float sy, float ty) {
    for (int i = 0; i < 4; i++) dst->c[i] = out->c[i] + t * (in->c[i] - out->c[i]);
    float oow = 1.0f / dst->c[3];
    dst->v.x = dst->c[0] * oow * sx + tx;
    dst->v.yd = dst->c[1] * oow * sy + ty;
    dst->v.s = out->v.s + t * (in->v.s - out->v.s);
    dst->v.t = out->v.t + t * (in->v.t - out->v.t);
}
static unsigned pm_clipmask(const float *c) {
    unsigned m = 0;
    if (c[0] > c[3]) m |= 1; if (0 > c[0] + c[3]) m |= 2; if (c[1] > c[3]) m |= 4; if (0 > c[1] + c[3]) m |= 8;
    return m;
}
/* one triangle of the quad through draw's clip stage (do_clip_tri + emit_poly, flatshade_first = 0) */
static void pm_clip_tri(PmDraw *D, const PmCV *a, const PmCV *b, const PmCV *c, float sx, float tx, float sy, float ty) {
    static const float planes[4][4] = {{-1, 0, 0, 1}, {1, 0, 0, 1}, {0, -1, 0, 1}, {0, 1, 0, 1}};
    unsigned ma = pm_clipmask(a->c), mb = pm_clipmask(b->c), mc = pm_clipmask(c->c);
    unsigned clipmask = ma | mb | mc;
    if (clipmask == 0) { if (D->ntri < 32) pm_tri_setup(&D->tri[D->ntri++], &a->v, &b->v, &c->v, D->fbh); return; }
    if (ma & mb & mc) return; /* trivially rejected */
    PmCV pool[40]; int np = 0;
    const PmCV *la[20], *lb[20]; const PmCV **in = la, **out = lb; int n = 3;
    in[0] = a; in[1] = b; in[2] = c;
    while (clipmask && n >= 3) {
        int p = __builtin_ctz(clipmask); clipmask &= ~(1u << p);
        const PmCV *prev = in[0]; float dp_prev = pm_dot4(prev->c, planes[p]); int oc = 0;
        in[n] = in[0];
        for (int i = 1; i <= n; i++) {
            const PmCV *v = in[i]; float dp = pm_dot4(v->c, planes[p]); int diff;
            if (dp_prev >= 0.0f) { out[oc++] = prev; diff = dp < 0.0f; } else diff = !(dp < 0.0f);
            if (diff) {
                PmCV *nv = &pool[np++]; float denom = dp - dp_prev;
                if (dp < 0.0f) { if (-dp < dp_prev) pm_interp(nv, dp / denom, v, prev, sx, tx, sy, ty); else pm_interp(nv, -dp_prev / denom, prev, v, sx, tx, sy, ty); }
                else { if (-dp_prev < dp) pm_interp(nv, -dp_prev / denom, prev, v, sx, tx, sy, ty); else pm_interp(nv, dp / denom, v, prev, sx, tx, sy, ty); }
                out[oc++] = nv;
            }
            prev = v; dp_prev = dp;
        }
        const PmCV **tmp = in; in = out; out = tmp; n = oc;
    }
    for (int i = 2; i < n; i++) if (D->ntri < 32) pm_tri_setup(&D->tri[D->ntri++], &in[i - 1]->v, &in[i]->v, &in[0]->v, D->fbh);
}

/* invert_t = 1 for glCopyPixels: its source texture is copied top row first (Y_0_TOP), so the quad's
 * t coordinates are swapped (st_CopyPixels invertTex); source row = height-1-texel row. */
static void pm_quad_setup(PmDraw *D, int fbw, int fbh, float rpx, float rpy, int width, int height, float zx, float zy, int invert_t) {
    D->fbw = fbw; D->fbh = fbh; D->width = width; D->height = height; D->zx = zx; D->zy = zy; D->ntri = 0;
    D->x = (int)lroundf(rpx); D->y = (int)lroundf(rpy);
    float x0 = (float)D->x, x1 = (float)D->x + (float)width * zx;
    float y0 = (float)D->y, y1 = (float)D->y + (float)height * zy;
    float cx0 = x0 / (float)fbw * 2.0f - 1.0f, cx1 = x1 / (float)fbw * 2.0f - 1.0f;
    float cy0 = y0 / (float)fbh * 2.0f - 1.0f, cy1 = y1 / (float)fbh * 2.0f - 1.0f;
    float sx = (float)fbw * 0.5f, tx = 0.5f * (float)fbw, sy = (float)fbh * -0.5f, ty = 0.5f * (float)fbh;
    float cc[4][2] = {{cx0, cy1}, {cx1, cy1}, {cx1, cy0}, {cx0, cy0}};
    float st[4][2] = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
    if (invert_t) for (int i = 0; i < 4; i++) st[i][1] = 1.0f - st[i][1];
    PmCV q[4];
    for (int i = 0; i < 4; i++) {
        q[i].c[0] = cc[i][0]; q[i].c[1] = cc[i][1]; q[i].c[2] = 0; q[i].c[3] = 1;
        q[i].v.x = fmaf(cc[i][0], sx, tx); q[i].v.yd = fmaf(cc[i][1], sy, ty); q[i].v.s = st[i][0]; q[i].v.t = st[i][1];
    }
    pm_clip_tri(D, &q[0], &q[1], &q[2], sx, tx, sy, ty);
    pm_clip_tri(D, &q[0], &q[2], &q[3], sx, tx, sy, ty);
}
static void pm_drawpixels_setup(PmDraw *D, int fbw, int fbh, float rpx, float rpy, int width, int height, float zx, float zy) {
    pm_quad_setup(D, fbw, fbh, rpx, rpy, width, height, zx, zy, 0);
}
/* glCopyPixels with zoom != 1 (or per-fragment ops): same quad at the destination; use
 * pm_drawpixels_pixel() and then source row = height-1-row.  (Zoom (1,1) copies are blits or
 * texel-exact quads: destination pixel (x+i, y+j) gets source (srcx+i, srcy+j).) */
static void pm_copypixels_setup(PmDraw *D, int fbw, int fbh, float rpx, float rpy, int width, int height, float zx, float zy) {
    pm_quad_setup(D, fbw, fbh, rpx, rpy, width, height, zx, zy, 1);
}
/* returns 1 if GL window pixel (i,j) is covered, with the texel column/row shown */
static int pm_drawpixels_pixel(const PmDraw *D, int i, int j, int *col, int *row) {
    if (i < 0 || j < 0 || i >= D->fbw || j >= D->fbh) return 0;
    if (D->zx == 1.0f && D->zy == 1.0f) {
        int c = i - D->x, r = j - D->y;
        if (c < 0 || r < 0 || c >= D->width || r >= D->height) return 0;
        *col = c; *row = r; return 1;
    }
    for (int k = 0; k < D->ntri; k++) {
        const PmTri *T = &D->tri[k];
        if (!pm_tri_covers(T, i, j)) continue;
        float xd = (float)i, yd = (float)(D->fbh - 1 - j);
        float s = fmaf(T->dady[0], yd, fmaf(T->dadx[0], xd, T->a0[0]));
        float t = fmaf(T->dady[1], yd, fmaf(T->dadx[1], xd, T->a0[1]));
        int c = (int)floorf(s * (float)D->width), r = (int)floorf(t * (float)D->height);
        if (c < 0) c = 0; if (c > D->width - 1) c = D->width - 1;
        if (r < 0) r = 0; if (r > D->height - 1) r = D->height - 1;
        *col = c; *row = r; return 1;
    }
    return 0;
}
#endif
