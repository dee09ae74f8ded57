/* run: gcc -O1 -ffp-contract=off -o p_drawpix_conv p_drawpix_conv.c -lOSMesa -lGLU -lGL -lm && LP_NUM_THREADS=0 ./p_drawpix_conv > p_drawpix_conv.out
 * glDrawPixels colour conversion into RGBA8 for every GL 1.5 format x type, random data,
 * compared with three candidate conversion models. */
#include "pp.h"
#include "fmt.h"
#define W 128
#define H 64
static unsigned u_max(int n) { return n >= 32 ? 0xffffffffu : (1u << n) - 1; }
static int rne8(float v) { if (!(v > 0)) v = 0; if (v > 1) v = 1; return (int)lrintf(v * 255.0f); }
static unsigned unorm_to_unorm(uint64_t x, int sb, int db) {
    if (sb < db) { /* EXTEND_NORMALIZED_INT: bit replication */
        uint64_t r = 0; int have = 0; while (have < db) { r = (r << sb) | x; have += sb; } return (unsigned)(r >> (have - db));
    } else if (sb > db) { uint64_t half = u_max(sb) / 2; return (unsigned)((x * u_max(db) + half) / u_max(sb)); }
    return (unsigned)x;
}
static float unorm_f(double raw, int n) { return (float)raw * (float)(1.0 / (double)u_max(n)); }
static float snorm_f(double raw, int n) { double mx = (double)((1ull << (n - 1)) - 1); if (raw < -mx) return -1; return (float)raw * (float)(1.0 / mx); }
static int conv(int model, const Comp *c) {
    switch (c->kind) {
    case K_FLOAT: return rne8((float)c->raw);
    case K_UNORM:
        if (model == 0) return rne8(unorm_f(c->raw, c->bits));
        if (model == 1) return unorm_to_unorm((uint64_t)c->raw, c->bits, 8);
        return rne8(unorm_f(c->bits > 16 ? unorm_to_unorm((uint64_t)c->raw, c->bits, 16) : c->raw, c->bits > 16 ? 16 : c->bits));
    case K_SNORM:
        if (model == 0) return rne8(snorm_f(c->raw, c->bits));
        if (model == 1) return c->raw <= 0 ? 0 : unorm_to_unorm((uint64_t)c->raw, c->bits - 1, 8);
        if (c->bits > 16) return rne8(snorm_f(floor(c->raw / 65536.0), 16));
        return rne8(snorm_f(c->raw, c->bits));
    }
    return -1;
}
int main(void) {
    ctx_open(W, H);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    srand(3);
    static unsigned char img[W * H * 16];
    static unsigned char out[W * H * 4];
    printf("%-16s %-28s  model0(float tex)  model1(int unorm_to_unorm)  model2(via 16-bit)   first mismatch (model0)\n", "format", "type");
    for (int fi = 0; fi < NFORMATS; fi++)
        for (int ti = 0; ti < NTYPES; ti++) {
            GLenum f = FORMATS[fi].e, t = TYPES[ti].e;
            if (!valid_combo(f, t)) continue;
            int pb = pixel_bytes(f, t);
            for (int i = 0; i < W * H * pb; i++) img[i] = rand();
            if (t == GL_FLOAT) for (int i = 0; i < W * H * ncomp(f); i++) {
                float v; int r = rand() % 4;
                if (r == 0) v = (rand() % 256) / 255.0f; else if (r == 1) v = ((rand() % 255) + 0.5f) / 255.0f; else v = -0.25f + 1.5f * rand() / (float)RAND_MAX;
                ((float *)img)[i] = v;
            }
            glClearColor(0, 0, 0, 0); glClear(GL_COLOR_BUFFER_BIT);
            glWindowPos2i(0, 0);
            glDrawPixels(W, H, f, t, img);
            GLenum e = err();
            glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, out);
            int match[3] = {0, 0, 0}, shown = 0; char first[200] = "";
            for (int p = 0; p < W * H; p++) {
                Comp c[4]; int n = decode(f, t, img + p * pb, c);
                for (int m = 0; m < 3; m++) {
                    int rgba[4] = {0, 0, 0, 255};
                    for (int i = 0; i < n; i++) { int d = comp_dest(f, i), v = conv(m, &c[i]); if (d == 4) rgba[0] = rgba[1] = rgba[2] = v; else rgba[d] = v; }
                    int ok = 1; for (int k = 0; k < 4; k++) if (rgba[k] != out[p * 4 + k]) ok = 0;
                    match[m] += ok;
                    if (!ok && m == 0 && !shown) { shown = 1; snprintf(first, sizeof first, "px%d raw(%.9g,%.9g..) got %d,%d,%d,%d model %d,%d,%d,%d", p, c[0].raw, n > 1 ? c[1].raw : 0,
                        out[p * 4], out[p * 4 + 1], out[p * 4 + 2], out[p * 4 + 3], rgba[0], rgba[1], rgba[2], rgba[3]); }
                }
            }
            printf("%-16s %-28s  %5d/%d         %5d/%d              %5d/%d    %s %s\n", FORMATS[fi].n, TYPES[ti].n, match[0], W * H, match[1], W * H, match[2], W * H, e ? en(e) : "", first);
        }
    ctx_close();
    return 0;
}
