/* val_tex.c - validates ref_sample.c against llvmpipe: random textured triangles drawn with
 * GL_REPLACE on an RGBA8 OSMesa buffer; every covered pixel is predicted from the model.
 * build: gcc -O1 -ffp-contract=off -o val_tex val_tex.c ref_sample.c -lOSMesa -lGL -lm
 * run:   LP_NUM_THREADS=0 ./val_tex [ncases] [seed] [mode] [W] [H]
 *   mode: 0 = 2D RGBA8 everything, 1 = AoS wraps only, 2 = SoA wraps only, 3 = no mipmaps,
 *         4 = mipmaps only, 5 = 2D other formats (FMT), 6 = 1D, 7 = 3D, 8 = cube */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include "ref_sample.h"
#include "lp_interp.h"

static int W = 64, H = 61;
static unsigned rng_state = 1;
static unsigned rnd(void) { rng_state = rng_state * 1103515245u + 12345u; return (rng_state >> 8) & 0xffffff; }
static float frand(float a, float b) { return a + (b - a) * (float)(rnd() / 16777216.0); }
static int irand(int n) { return (int)(rnd() % (unsigned)n); }

static const int sizes[] = { 1, 2, 3, 4, 5, 7, 8, 12, 13, 16, 17, 31, 32, 64 };
static const GLenum wraps_gl[] = { GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT };
static const GLenum minf_gl[] = { GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
                                  GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR };

/* internal formats (8-bit RGBA upload): storage bits per channel x,y,z,w and the base format kind */
enum { K_RGBA, K_RGB, K_L, K_A, K_LA, K_I };
struct ifmt { GLenum e; int kind; int bits[4]; };
static const struct ifmt ifmts[] = {
    { GL_RGBA8, K_RGBA, { 8, 8, 8, 8 } }, { GL_RGBA, K_RGBA, { 8, 8, 8, 8 } }, { GL_RGB8, K_RGB, { 8, 8, 8, 0 } },
    { GL_RGB, K_RGB, { 8, 8, 8, 0 } }, { GL_ALPHA, K_A, { 8 } }, { GL_ALPHA4, K_A, { 8 } }, { GL_ALPHA12, K_A, { 16 } },
    { GL_ALPHA16, K_A, { 16 } }, { GL_LUMINANCE, K_L, { 8 } }, { GL_LUMINANCE4, K_L, { 8 } },
    { GL_LUMINANCE12, K_L, { 16 } }, { GL_LUMINANCE16, K_L, { 16 } }, { GL_LUMINANCE_ALPHA, K_LA, { 8, 8 } },
    { GL_LUMINANCE4_ALPHA4, K_LA, { 4, 4 } }, { GL_LUMINANCE6_ALPHA2, K_LA, { 8, 8 } },
    { GL_LUMINANCE12_ALPHA4, K_LA, { 16, 16 } }, { GL_LUMINANCE16_ALPHA16, K_LA, { 16, 16 } },
    { GL_INTENSITY, K_I, { 8 } }, { GL_INTENSITY4, K_I, { 8 } }, { GL_INTENSITY16, K_I, { 16 } },
    { GL_R3_G3_B2, K_RGB, { 3, 3, 2, 0 } }, { GL_RGB4, K_RGB, { 4, 4, 4, 0 } }, { GL_RGB5, K_RGB, { 5, 5, 5, 0 } },
    { GL_RGB10, K_RGB, { 10, 10, 10, 0 } }, { GL_RGB12, K_RGB, { 16, 16, 16, 0 } }, { GL_RGB16, K_RGB, { 16, 16, 16, 0 } },
    { GL_RGBA2, K_RGBA, { 4, 4, 4, 4 } }, { GL_RGBA4, K_RGBA, { 4, 4, 4, 4 } }, { GL_RGB5_A1, K_RGBA, { 5, 5, 5, 1 } },
    { GL_RGB10_A2, K_RGBA, { 10, 10, 10, 2 } }, { GL_RGBA12, K_RGBA, { 16, 16, 16, 16 } },
    { GL_RGBA16, K_RGBA, { 16, 16, 16, 16 } },
};
#define NIFMTS ((int)(sizeof ifmts / sizeof ifmts[0]))
/* 8-bit upload -> n-bit storage (util/format/format_utils.h _mesa_unorm_to_unorm) */
static uint32_t conv8(unsigned v, int n)
{
    if (n == 8) return v;
    if (n < 8) return (v * ((1u << n) - 1) + 127) / 255;
    if (n == 10) return (v << 2) | (v >> 6);
    return v * 257; /* 16 */
}

static int verbose = 0;
static long n_px = 0, n_ok = 0, n_cases = 0, n_bad_cases = 0;
static int worst = 0;

static int ilog2i(int v) { int r = 0; while (v > 1) { v >>= 1; r++; } return r; }

int main(int argc, char **argv)
{
    int ncases = argc > 1 ? atoi(argv[1]) : 200;
    rng_state = argc > 2 ? (unsigned)atoi(argv[2]) : 1;
    int mode = argc > 3 ? atoi(argv[3]) : 0;
    if (argc > 4) W = atoi(argv[4]);
    if (argc > 5) H = atoi(argv[5]);
    verbose = getenv("V") ? atoi(getenv("V")) : 0;
    int pmode = getenv("PMODE") ? atoi(getenv("PMODE")) : 0;
    int fbuf = getenv("FLOATBUF") ? atoi(getenv("FLOATBUF")) : 0;
    int bgra = getenv("BGRA") ? atoi(getenv("BGRA")) : 0;
    int zbits = getenv("ZBITS") ? atoi(getenv("ZBITS")) : 24;
    OSMesaContext ctx = OSMesaCreateContextExt(bgra ? OSMESA_BGRA : OSMESA_RGBA, zbits, zbits ? 8 : 0, 0, NULL);
    void *buf = calloc((size_t)W * H * 4, 4);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, fbuf ? GL_FLOAT : GL_UNSIGNED_BYTE, W, H)) { printf("ctx fail\n"); return 1; }
    float *imgf = malloc((size_t)W * H * 16);
    glViewport(0, 0, W, H);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    GLuint texname[4];
    glGenTextures(4, texname);
    unsigned char *img = malloc((size_t)W * H * 4), *cov = malloc((size_t)W * H * 4);

    for (int cs = 0; cs < ncases; cs++) {
        /* ---------------- texture */
        int depthmode = mode == 9 || mode == 10;
        GLenum tgt = mode == 6 || mode == 10 ? GL_TEXTURE_1D : mode == 7 ? GL_TEXTURE_3D : mode == 8 ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D;
        int tw = sizes[irand(14)], th = sizes[irand(14)], td = 1, nfaces = 1;
        if (tgt == GL_TEXTURE_1D) th = 1;
        if (mode == 11) { static const int nps[4] = { 17, 9, 5, 33 }; tw = nps[irand(4)]; th = nps[irand(4)]; }
        if (tgt == GL_TEXTURE_3D) { tw = sizes[irand(10)]; th = sizes[irand(10)]; td = sizes[irand(10)]; }
        if (tgt == GL_TEXTURE_CUBE_MAP) { th = tw = sizes[irand(13)]; nfaces = 6; }
        int mip = mode == 3 ? 0 : (mode == 4 || mode == 11 ? 1 : irand(2));
        int mx = tw > th ? tw : th;
        if (td > mx) mx = td;
        int nlev = mip ? ilog2i(mx) + 1 : 1;
        static uint32_t store[RS_MAX_LEVELS][6][64 * 64 * 4];
        static unsigned char up[64 * 64 * 4];
        glDisable(GL_TEXTURE_1D); glDisable(GL_TEXTURE_2D); glDisable(GL_TEXTURE_3D); glDisable(GL_TEXTURE_CUBE_MAP);
        /* a fresh texture object per case (default state when level 0 is uploaded) */
        glDeleteTextures(1, &texname[0]);
        glGenTextures(1, &texname[0]);
        glBindTexture(tgt, texname[0]);
        int prebase = getenv("PREBASE") ? atoi(getenv("PREBASE")) : 0;   /* experiment: BASE_LEVEL set before upload */
        if (prebase) glTexParameteri(tgt, GL_TEXTURE_BASE_LEVEL, prebase);
        int pattern = irand(3);
        const struct ifmt *IF = mode == 5 ? &ifmts[irand(NIFMTS)] : &ifmts[0];
        static const struct ifmt dfmts[4] = { { GL_DEPTH_COMPONENT16, K_L, { 16 } }, { GL_DEPTH_COMPONENT24, K_L, { 24 } },
                                              { GL_DEPTH_COMPONENT32, K_L, { 32 } }, { GL_DEPTH_COMPONENT, K_L, { 24 } } };
        if (depthmode) IF = &dfmts[irand(4)];
        static const GLenum dmodes[3] = { GL_LUMINANCE, GL_INTENSITY, GL_ALPHA };
        GLenum dmode = dmodes[irand(3)];
        int cmp_on = irand(4) != 0, cmp_func = irand(8);
        for (int l = 0; l < nlev; l++) {
            int lw = tw >> l ? tw >> l : 1, lh = th >> l ? th >> l : 1, ld = td >> l ? td >> l : 1;
            for (int f = 0; f < nfaces; f++) {
                for (int i = 0; i < lw * lh * ld * 4; i++) {
                    unsigned v = rnd() & 255;
                    if (pattern == 1) v = (v & 1) ? 255 : 0;
                    if (pattern == 2 && (i & 3) == 3) v = 255;
                    up[i] = (unsigned char)v;
                }
                for (int i = 0; i < lw * lh * ld; i++) {
                    const unsigned char *u = &up[i * 4];
                    unsigned src[4];
                    switch (IF->kind) {
                    case K_L: case K_I: src[0] = u[0]; src[1] = src[2] = src[3] = 0; break;
                    case K_A: src[0] = u[3]; src[1] = src[2] = src[3] = 0; break;
                    case K_LA: src[0] = u[0]; src[1] = u[3]; src[2] = src[3] = 0; break;
                    default: src[0] = u[0]; src[1] = u[1]; src[2] = u[2]; src[3] = u[3]; break;
                    }
                    for (int c = 0; c < 4; c++) store[l][f][i * 4 + c] = IF->bits[c] ? conv8(src[c], IF->bits[c]) : 0;
                }
                if (depthmode) {
                    static float df[64 * 64];
                    static GLuint du[64 * 64];
                    for (int i = 0; i < lw * lh; i++) {
                        df[i] = frand(0, 1);
                        if (irand(8) == 0) df[i] = (float)irand(5) * 0.25f;
                    }
                    if (tgt == GL_TEXTURE_1D) glTexImage1D(tgt, l, IF->e, lw, 0, GL_DEPTH_COMPONENT, GL_FLOAT, df);
                    else glTexImage2D(tgt, l, IF->e, lw, lh, 0, GL_DEPTH_COMPONENT, GL_FLOAT, df);
                    glGetTexImage(tgt, l, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, du);
                    for (int i = 0; i < lw * lh; i++) {
                        store[l][f][i * 4] = IF->bits[0] == 32 ? du[i] : du[i] >> (32 - IF->bits[0]);
                        store[l][f][i * 4 + 1] = store[l][f][i * 4 + 2] = store[l][f][i * 4 + 3] = 0;
                    }
                    continue;
                }
                if (tgt == GL_TEXTURE_1D) glTexImage1D(tgt, l, IF->e, lw, 0, GL_RGBA, GL_UNSIGNED_BYTE, up);
                else if (tgt == GL_TEXTURE_3D) glTexImage3D(tgt, l, IF->e, lw, lh, ld, 0, GL_RGBA, GL_UNSIGNED_BYTE, up);
                else if (tgt == GL_TEXTURE_CUBE_MAP)
                    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, l, IF->e, lw, lh, 0, GL_RGBA, GL_UNSIGNED_BYTE, up);
                else glTexImage2D(tgt, l, IF->e, lw, lh, 0, GL_RGBA, GL_UNSIGNED_BYTE, up);
            }
        }
        /* ---------------- sampler */
        GLenum ws, wt, wr = wraps_gl[irand(5)];
        if (mode == 1) { ws = irand(2) ? GL_REPEAT : GL_CLAMP_TO_EDGE; wt = irand(2) ? GL_REPEAT : GL_CLAMP_TO_EDGE; }
        else if (mode == 2) { ws = wraps_gl[irand(5)]; wt = wraps_gl[1 + irand(4)]; if (wt == GL_CLAMP_TO_EDGE) wt = GL_MIRRORED_REPEAT; }
        else { ws = wraps_gl[irand(5)]; wt = wraps_gl[irand(5)]; }
        GLenum minf = mip ? minf_gl[irand(6)] : minf_gl[irand(2)];
        GLenum magf = irand(2) ? GL_LINEAR : GL_NEAREST;
        float border[4];
        for (int c = 0; c < 4; c++) border[c] = irand(4) == 0 ? frand(-0.5f, 1.5f) : frand(0, 1);
        int base = 0, maxl = 1000;
        float minlod = -1000, maxlod = 1000, objbias = 0, unitbias = 0;
        if (mode == 11) { ws = GL_REPEAT; wt = irand(2) ? GL_REPEAT : GL_MIRRORED_REPEAT; }
        if (mip && (irand(2) || mode == 11)) {
            base = irand(nlev);
            if (mode == 11) base = 1 + irand(2);
            if (prebase) base = prebase;
            maxl = base + irand(nlev - base);
            if (irand(3) == 0) maxl = 1000;
        }
        if (irand(3) == 0) { minlod = frand(-2, 3); maxlod = minlod + frand(0, 4); if (irand(4) == 0) maxlod = minlod; }
        if (irand(3) == 0) objbias = irand(2) ? frand(-3, 3) : (float)(irand(7) - 3) * 0.5f;
        if (irand(3) == 0) unitbias = irand(2) ? frand(-3, 3) : (float)(irand(7) - 3) * 0.5f;
        if (mode == 1) wr = irand(2) ? GL_REPEAT : GL_CLAMP_TO_EDGE;
        glTexParameteri(tgt, GL_TEXTURE_WRAP_S, ws);
        glTexParameteri(tgt, GL_TEXTURE_WRAP_T, wt);
        glTexParameteri(tgt, GL_TEXTURE_WRAP_R, wr);
        glTexParameteri(tgt, GL_TEXTURE_MIN_FILTER, minf);
        glTexParameteri(tgt, GL_TEXTURE_MAG_FILTER, magf);
        glTexParameterfv(tgt, GL_TEXTURE_BORDER_COLOR, border);
        glTexParameteri(tgt, GL_TEXTURE_BASE_LEVEL, base);
        glTexParameteri(tgt, GL_TEXTURE_MAX_LEVEL, maxl);
        glTexParameterf(tgt, GL_TEXTURE_MIN_LOD, minlod);
        glTexParameterf(tgt, GL_TEXTURE_MAX_LOD, maxlod);
        glTexParameterf(tgt, GL_TEXTURE_LOD_BIAS, objbias);
        if (depthmode) {
            static const GLenum funcs[8] = { GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS };
            glTexParameteri(tgt, GL_TEXTURE_COMPARE_MODE, cmp_on ? GL_COMPARE_R_TO_TEXTURE : GL_NONE);
            glTexParameteri(tgt, GL_TEXTURE_COMPARE_FUNC, funcs[cmp_func]);
            glTexParameteri(tgt, GL_DEPTH_TEXTURE_MODE, dmode);
        }
        glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, unitbias);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);

        rs_texture T;
        memset(&T, 0, sizeof T);
        T.target = tgt == GL_TEXTURE_1D ? RS_TEX_1D : tgt == GL_TEXTURE_3D ? RS_TEX_3D : tgt == GL_TEXTURE_CUBE_MAP ? RS_TEX_CUBE : RS_TEX_2D;
        for (int c = 0; c < 4; c++) { T.fmt.bits[c] = IF->bits[c]; T.fmt.swz[c] = (uint8_t)c; T.view_swz[c] = (uint8_t)c; }
        {
            static const uint8_t sw[6][4] = { { 0, 1, 2, 3 }, { 0, 1, 2, RS_SW_1 }, { 0, 0, 0, RS_SW_1 },
                                              { RS_SW_0, RS_SW_0, RS_SW_0, 0 }, { 0, 0, 0, 1 }, { 0, 0, 0, 0 } };
            memcpy(T.fmt.swz, sw[IF->kind], 4);
        }
        T.width0 = tw; T.height0 = th; T.depth0 = td;
        if (depthmode) {
            T.fmt.depth = 1;
            T.fmt.bits[0] = IF->bits[0];
            static const uint8_t vs[3][4] = { { 0, 0, 0, RS_SW_1 }, { 0, 0, 0, 0 }, { RS_SW_0, RS_SW_0, RS_SW_0, 0 } };
            memcpy(T.view_swz, vs[dmode == GL_LUMINANCE ? 0 : dmode == GL_INTENSITY ? 1 : 2], 4);
        }
        T.first_level = base;
        if (nlev > 1 && base > 0 && getenv("GUESS")) {
            /* (experiment only) resource width0 guessed from level 1 (st_cb_texture.c guess_base_level_size) -
             * happens when BASE_LEVEL > 0 is already set when the images are uploaded; with a fresh object
             * (as here) width0 is the level-0 width. */
            int w1 = tw >> 1 ? tw >> 1 : 1, h1 = th >> 1 ? th >> 1 : 1, d1 = td >> 1 ? td >> 1 : 1;
            if (tgt == GL_TEXTURE_1D) T.width0 = w1 << 1;
            else if (tgt == GL_TEXTURE_CUBE_MAP) { T.width0 = w1 << 1; T.height0 = h1 << 1; }
            else if (tgt == GL_TEXTURE_3D) { if (w1 > 1 && h1 > 1 && d1 > 1) { T.width0 = w1 << 1; T.height0 = h1 << 1; T.depth0 = d1 << 1; } }
            else if (w1 > 1 && h1 > 1) { T.width0 = w1 << 1; T.height0 = h1 << 1; }
        }
        {
            int bw = tw >> base ? tw >> base : 1, bh = th >> base ? th >> base : 1, bd = td >> base ? td >> base : 1;
            int bm = bw > bh ? bw : bh;
            if (bd > bm) bm = bd;
            int ml = base + ilog2i(bm);
            T.last_level = mip ? (maxl < ml ? maxl : ml) : base;
        }
        for (int l = 0; l < nlev; l++)
            for (int f = 0; f < nfaces; f++) {
                T.level[l][f].w = tw >> l ? tw >> l : 1;
                T.level[l][f].h = th >> l ? th >> l : 1;
                T.level[l][f].d = td >> l ? td >> l : 1;
                T.level[l][f].data = store[l][f];
            }
        float bt[4] = { border[0], border[1], border[2], border[3] };
        if (bt[0] || bt[1] || bt[2] || bt[3]) {  /* st_atom_sampler.c -> st_format.c st_translate_color */
            switch (IF->kind) {
            case K_RGB: bt[3] = 1; break;
            case K_A: bt[0] = bt[1] = bt[2] = 0; break;
            case K_L: bt[1] = bt[2] = bt[0]; bt[3] = 1; break;
            case K_LA: bt[1] = bt[2] = bt[0]; break;
            case K_I: bt[1] = bt[2] = bt[3] = bt[0]; break;
            }
        }
        rs_sampler S;
        rs_sampler_from_gl(&S, ws, wt, wr, minf, magf, minlod, maxlod, objbias, unitbias, bt);
        if (depthmode) { S.compare = cmp_on; S.compare_func = cmp_func; }

        /* ---------------- triangle */
        float clip[3][4], tcv[3][8];
        int gen = irand(4);
        int persp = gen == 1 || gen == 3 ? irand(4) == 0 : irand(2), proj = irand(3) == 0;
        float k = irand(3) == 0 ? frand(0.02f, 0.5f) : frand(0.3f, 6.0f);
        float s0 = frand(-2, 2), t0 = frand(-2, 2), r0 = frand(-2, 2);
        float dir[3] = { frand(-1, 1), frand(-1, 1), frand(-1, 1) }, kc = irand(2) ? frand(0.01f, 0.3f) : frand(0.3f, 1.5f);
        if (irand(4) == 0) dir[1] = dir[0];
        int cubetie = irand(2) ? 0 : 1 + irand(3);
        if (gen == 2) { s0 = frand(-300, 300); t0 = frand(-300, 300); }
        /* gen 1: window-aligned texcoords with power-of-two texel/pixel ratios (exact ties) */
        float ss = ldexpf(1.0f, irand(7) - 3) / (float)tw, st = ldexpf(1.0f, irand(7) - 3) / (float)th;
        if (irand(2)) st = ss * (float)tw / (float)th;
        float ox = (float)(irand(9) - 4) * 0.25f, oy = (float)(irand(9) - 4) * 0.25f;
        lpi_winpos wp[3];
        for (int i = 0; i < 3; i++) {
            float xn = frand(-1.0f, 1.0f), yn = frand(-1.0f, 1.0f);
            float w = persp ? frand(0.3f, 3.0f) : 1.0f;
            float q = proj ? frand(0.4f, 2.5f) : 1.0f;
            float s = s0 + k * frand(-1, 1), t = t0 + k * frand(-1, 1);
            if (gen == 3) {  /* 45-degree rotated window-aligned mapping: rho^2 = 2 * 4^k */
                float xw = (float)irand(2 * W + 1) * 0.5f, yw = (float)irand(2 * H + 1) * 0.5f;
                xn = xw / ((float)W * 0.5f) - 1.0f; yn = yw / ((float)H * 0.5f) - 1.0f;
                s = (xw + yw + ox) * ss; t = (yw - xw + oy) * st;
                q = 1.0f; if (proj) q = 2.0f;
            }
            if (gen == 1) {
                float xw = (float)irand(2 * W + 1) * 0.5f, yw = (float)irand(2 * H + 1) * 0.5f;
                xn = xw / ((float)W * 0.5f) - 1.0f; yn = yw / ((float)H * 0.5f) - 1.0f;
                s = (xw + ox) * ss; t = ((float)H - yw + oy) * st;
                if (irand(2)) { float tmp = s * (float)tw; s = t * (float)tw / (float)th; t = tmp / (float)th; }
                q = 1.0f; if (proj) q = 2.0f;
            }
            float r = r0 + k * frand(-1, 1);
            if (depthmode) { r = frand(-0.2f, 1.2f); if (tgt == GL_TEXTURE_1D) { t = r; r = frand(-0.2f, 1.2f); } }
            if (tgt == GL_TEXTURE_CUBE_MAP) {
                s = dir[0] + kc * frand(-1, 1); t = dir[1] + kc * frand(-1, 1); r = dir[2] + kc * frand(-1, 1);
                if (cubetie == 1) t = s;                     /* exact |s| == |t| ties at every pixel */
                if (cubetie == 2) { t = -s; r = 0.5f * r; }
                if (cubetie == 3) r = s;
            }
            clip[i][0] = xn * w; clip[i][1] = yn * w; clip[i][2] = 0; clip[i][3] = w;
            tcv[i][0] = s * q; tcv[i][1] = t * q; tcv[i][2] = r * q; tcv[i][3] = q;
            wp[i] = lpi_window(clip[i], W, H);
        }
        lpi_tri tri;
        if (!lpi_setup(&tri, wp, H)) { cs--; continue; }
        float planes[8][3];
        lpi_persp_planes(&tri, wp, 4, tcv, planes);

        if (getenv("CFG")) printf("cfg %d: tex %dx%d mip %d min 0x%x mag 0x%x wrap 0x%x/0x%x bias %g+%g lod [%g,%g] persp %d proj %d gen %d\n", cs, tw, th, mip, minf, magf, ws, wt, objbias, unitbias, minlod, maxlod, persp, proj, gen);
        if (getenv("ONLY") && atoi(getenv("ONLY")) != cs && !(getenv("ALSO") && atoi(getenv("ALSO")) == cs)) continue;
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT);
        glEnable(tgt);
        glBegin(GL_TRIANGLES);
        for (int i = 0; i < 3; i++) {
            glTexCoord4f(tcv[i][0], tcv[i][1], tcv[i][2], tcv[i][3]);
            glVertex4f(clip[i][0], clip[i][1], clip[i][2], clip[i][3]);
        }
        glEnd();
        glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, img);
        if (fbuf) glReadPixels(0, 0, W, H, GL_RGBA, GL_FLOAT, imgf);
        glDisable(tgt);
        glClear(GL_COLOR_BUFFER_BIT);
        glColor4f(1, 1, 1, 1);
        glBegin(GL_TRIANGLES);
        for (int i = 0; i < 3; i++) glVertex4f(clip[i][0], clip[i][1], clip[i][2], clip[i][3]);
        glEnd();
        glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, cov);

        if (getenv("DBGCASE") && atoi(getenv("DBGCASE")) == cs) {
            int dqx = atoi(getenv("DQX")), dqy = atoi(getenv("DQY"));
            for (int qq = 0; qq < 2; qq++) {
                int bx = qq ? dqx ^ 2 : dqx;
                float tq[4][4];
                for (int p = 0; p < 4; p++) lpi_eval_persp(&tri, 4, planes, bx + (p & 1), dqy + (p >> 1), tq[p]);
                printf("quad (%d,%d):", bx, dqy);
                for (int p = 0; p < 4; p++) {
                    int xx = bx + (p & 1), yy = H - 1 - (dqy + (p >> 1));
                    const unsigned char *g = &img[(yy * W + xx) * 4];
                    printf(" [%.9g %.9g %.9g | cov %d | %d %d %d %d]", tq[p][0], tq[p][1], tq[p][3], cov[(yy * W + xx) * 4] != 0, g[0], g[1], g[2], g[3]);
                }
                printf("\n");
            }
            printf("border %g %g %g %g\n", S.border[0], S.border[1], S.border[2], S.border[3]);
        }
        /* ---------------- compare */
        long bad = 0, tot = 0;
        int cworst = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                if (!cov[(y * W + x) * 4]) continue;
                int yd = H - 1 - y;
                int qx = x & ~1, qy = yd & ~1;
                float tc[4][4];
                for (int p = 0; p < 4; p++)
                    lpi_eval_persp(&tri, 4, planes, qx + (p & 1), qy + (p >> 1), tc[p]);
                float ptc[4][4];
                for (int p = 0; p < 4; p++)
                    lpi_eval_persp(&tri, 4, planes, (pmode == 1 ? qx : qx ^ 2) + (p & 1), (pmode == 1 ? qy ^ 2 : qy) + (p >> 1), ptc[p]);
                uint8_t out[4][4];
                rs_sample_quad(&T, &S, tc, getenv("NOPAIR") ? NULL : ptc, out);
                for (int pp = 0; pp < 4; pp++) {
                    if (depthmode) {
                        if (dmode == GL_LUMINANCE) out[pp][3] = 255;
                        if (dmode == GL_ALPHA) out[pp][0] = out[pp][1] = out[pp][2] = 255;
                        continue;
                    }
                    if (IF->kind == K_L || IF->kind == K_RGB) out[pp][3] = 255;
                    if (IF->kind == K_A) out[pp][0] = out[pp][1] = out[pp][2] = 255;
                }
                int p = ((yd - qy) << 1) | (x - qx);
                const unsigned char *g = &img[(y * W + x) * 4];
                if (verbose == 4) {
                    uint8_t o1[4][4], o2[4][4];
                    rs_sample_quad(&T, &S, tc, ptc, o1);
                    rs_sample_quad(&T, &S, tc, NULL, o2);
                    int p0 = ((yd - qy) << 1) | (x - qx);
                    int mp = !memcmp(o1[p0], g, 4), mn = !memcmp(o2[p0], g, 4);
                    if (mp != mn) {
                        int pc = 0;
                        for (int pp = 0; pp < 4; pp++) {
                            int xx = (qx ^ 2) + (pp & 1), yy = H - 1 - (qy + (pp >> 1));
                            if (xx < W && yy >= 0 && cov[(yy * W + xx) * 4]) pc++;
                        }
                        printf("  case %d px (%d,%d) quad (%d,%d) blockpos (%d,%d) matches %s; partner covered %d\n", cs, x, yd, qx, qy,
                               qx & 3, qy & 3, mp ? "PAIR" : "NOPAIR", pc);
                        if (verbose == 4 && getenv("DBG")) { extern int rs_debug; rs_debug = 1; rs_sample_quad(&T, &S, tc, ptc, o1); rs_debug = 0; }
                    }
                }
                int d = 0;
                for (int c = 0; c < 4; c++) { int e = abs((int)g[c] - (int)out[p][c]); if (e > d) d = e; }
                if (fbuf) {
                    float of[4][4];
                    rs_sample_quad_f(&T, &S, tc, ptc, of);
                    if (depthmode) {
                        if (dmode == GL_LUMINANCE) of[p][3] = 1.0f;
                        if (dmode == GL_ALPHA) of[p][0] = of[p][1] = of[p][2] = 1.0f;
                    } else {
                        if (IF->kind == K_L || IF->kind == K_RGB) of[p][3] = 1.0f;
                        if (IF->kind == K_A) of[p][0] = of[p][1] = of[p][2] = 1.0f;
                    }
                    const float *gf = &imgf[(y * W + x) * 4];
                    for (int c = 0; c < 4; c++)
                        if (memcmp(&gf[c], &of[p][c], 4)) {
                            if (!d) d = 1;
                            if (verbose >= 2) printf("   float px (%d,%d) c%d llvmpipe %.9g model %.9g\n", x, y, c, gf[c], of[p][c]);
                            if (verbose >= 3 && c == 0) { extern int rs_debug; rs_debug = 1; rs_sample_quad_f(&T, &S, tc, ptc, of); rs_debug = 0; }
                        }
                }
                tot++;
                if (d) {
                    bad++;
                    if (d > cworst) cworst = d;
                    if (verbose >= 3 && bad <= 1) { extern int rs_debug; rs_debug = 1; uint8_t o2[4][4]; rs_sample_quad(&T, &S, tc, ptc, o2); rs_debug = 0; }
                    if (verbose >= 2 && bad <= 4) {
                        int pc = 0;
                        for (int pp = 0; pp < 4; pp++) {
                            int xx = (qx ^ 2) + (pp & 1), yy = H - 1 - (qy + (pp >> 1));
                            if (xx < W && yy >= 0 && cov[(yy * W + xx) * 4]) pc++;
                        }
                        printf("   partner covered px %d; partner tc0 (%.6g,%.6g,%.6g) own tc0 (%.6g,%.6g,%.6g)\n", pc,
                               ptc[0][0], ptc[0][1], ptc[0][3], tc[0][0], tc[0][1], tc[0][3]);
                    }
                    if (verbose >= 2 && bad <= 4)
                        printf("   px (%d,%d) yd %d llvmpipe %3d %3d %3d %3d model %3d %3d %3d %3d  st=(%.9g,%.9g,%.9g)\n",
                               x, y, yd, g[0], g[1], g[2], g[3], out[p][0], out[p][1], out[p][2], out[p][3],
                               tc[p][0], tc[p][1], tc[p][3]);
                }
            }
        n_px += tot; n_ok += tot - bad; n_cases++;
        if (cworst > worst) worst = cworst;
        if (bad) n_bad_cases++;
        if (verbose >= 1 && bad)
            printf("case %d: cmp %d/%d dmode 0x%x fmt 0x%x tex %dx%d mip %d nlev %d base %d max %d min 0x%x mag 0x%x wrap 0x%x/0x%x lod [%g,%g] bias %g+%g gen %d persp %d proj %d k %.3f aos %d: %ld/%ld bad, worst %d\n",
                   cs, depthmode ? cmp_on : -1, cmp_func, dmode, IF->e, tw, th, mip, nlev, base, maxl, minf, magf, ws, wt, minlod, maxlod, objbias, unitbias,
                   gen, persp, proj, k, rs_uses_aos(&T, &S), bad, tot, cworst);
    }
    printf("mode %d W %d H %d: %ld cases (%ld with mismatches), %ld/%ld pixels exact (%.4f%%), worst %d\n",
           mode, W, H, n_cases, n_bad_cases, n_ok, n_px, n_px ? 100.0 * n_ok / n_px : 0.0, worst);
    OSMesaDestroyContext(ctx);
    return 0;
}
