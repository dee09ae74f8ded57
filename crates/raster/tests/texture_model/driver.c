/* driver.c - runs the reference model ref_sample.c (verified bit-exact against llvmpipe, see
 * docs/mesa-findings.md "Texture sampling") on cases streamed by crates/raster/tests/texture_diff.rs.
 * It converts the uploads itself (8-bit RGBA -> storage bits, float depth -> storage bits) and builds
 * the sampler with rs_sampler_from_gl, as val_tex.c does, so that the Rust port's conversions and
 * Sampler::from_gl are checked too.
 * Protocol (little endian, u32 unless f32), per case on stdin:
 *   magic 0x54455843, target (RS_TEX_*), internal format (GL enum), upload kind (0 rgba8, 1 raw, 2 float depth),
 *   width0 height0 depth0 first_level last_level nlevels nfaces,
 *   per level (0..nlevels) per face: w h d, then data (kind 0: w*h*d*4 bytes; 1: w*h*d*4 u32; 2: w*h*d f32),
 *   wrap_s wrap_t wrap_r min_filter mag_filter, f32 min_lod max_lod obj_bias unit_bias, f32 border[4],
 *   compare_mode compare_func depth_mode, nquads, per quad: f32 tc[16], has_partner, f32 partner[16].
 * Reply on stdout: uses_aos, then per quad f32 out[16].  magic 0 ends the stream.
 * build: cc -O1 -ffp-contract=off -fwrapv driver.c ref_sample.c -lm */
#include "ref_sample.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { K_RGBA, K_RGB, K_L, K_A, K_LA, K_I, K_DEPTH };
struct ifmt { unsigned e; int kind; int bits[4]; };
/* as val_tex.c (GL internal format -> storage bits, probe_formats.out), plus the depth formats and
 * RGB 5_6_5 (0x10000 | GL_RGB: unsized GL_RGB uploaded as UNSIGNED_SHORT_5_6_5, probe_unsized.out) */
static const struct ifmt ifmts[] = {
    { 0x8058, K_RGBA, { 8, 8, 8, 8 } }, { 0x1908, K_RGBA, { 8, 8, 8, 8 } }, { 0x8051, K_RGB, { 8, 8, 8, 0 } },
    { 0x1907, K_RGB, { 8, 8, 8, 0 } }, { 0x1906, K_A, { 8 } }, { 0x803B, K_A, { 8 } }, { 0x803D, K_A, { 16 } },
    { 0x803E, K_A, { 16 } }, { 0x1909, K_L, { 8 } }, { 0x803F, K_L, { 8 } },
    { 0x8041, K_L, { 16 } }, { 0x8042, K_L, { 16 } }, { 0x190A, K_LA, { 8, 8 } },
    { 0x8043, K_LA, { 4, 4 } }, { 0x8044, K_LA, { 8, 8 } },
    { 0x8046, K_LA, { 16, 16 } }, { 0x8048, K_LA, { 16, 16 } },
    { 0x8049, K_I, { 8 } }, { 0x804A, K_I, { 8 } }, { 0x804D, K_I, { 16 } },
    { 0x2A10, K_RGB, { 3, 3, 2, 0 } }, { 0x804F, K_RGB, { 4, 4, 4, 0 } }, { 0x8050, K_RGB, { 5, 5, 5, 0 } },
    { 0x8052, K_RGB, { 10, 10, 10, 0 } }, { 0x8053, K_RGB, { 16, 16, 16, 0 } }, { 0x8054, K_RGB, { 16, 16, 16, 0 } },
    { 0x8055, K_RGBA, { 4, 4, 4, 4 } }, { 0x8056, K_RGBA, { 4, 4, 4, 4 } }, { 0x8057, K_RGBA, { 5, 5, 5, 1 } },
    { 0x8059, K_RGBA, { 10, 10, 10, 2 } }, { 0x805A, K_RGBA, { 16, 16, 16, 16 } },
    { 0x805B, K_RGBA, { 16, 16, 16, 16 } },
    { 0x11907, K_RGB, { 5, 6, 5, 0 } },
    { 0x81A5, K_DEPTH, { 16 } }, { 0x81A6, K_DEPTH, { 24 } }, { 0x81A7, K_DEPTH, { 32 } }, { 0x1902, K_DEPTH, { 24 } },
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

/* float depth -> n-bit storage (probe_misc.out: trunc(clamp(d) * (2^n - 1))) */
static uint32_t convd(float d, int n)
{
    if (!(d > 0.0f)) d = 0.0f;
    if (d > 1.0f) d = 1.0f;
    if (n <= 24) return (uint32_t)(d * (float)((1u << n) - 1));
    double z = (double)d * 4294967295.0;
    return z >= 4294967295.0 ? 0xffffffffu : (uint32_t)z;
}

static uint32_t rd(void)
{
    uint32_t v;
    if (fread(&v, 4, 1, stdin) != 1) { fprintf(stderr, "driver: short read\n"); exit(2); }
    return v;
}
static float rdf(void) { uint32_t u = rd(); float f; memcpy(&f, &u, 4); return f; }
static void rdn(void *p, size_t n) { if (fread(p, 1, n, stdin) != n) { fprintf(stderr, "driver: short read\n"); exit(2); } }
static void wr(const void *p, size_t n) { if (fwrite(p, 1, n, stdout) != n) exit(3); }

static uint32_t *store[RS_MAX_LEVELS][6];

int main(void)
{
    static unsigned char up[4 * 64 * 64 * 64];
    for (;;) {
        uint32_t magic = rd();
        if (magic == 0) break;
        if (magic != 0x54455843u) { fprintf(stderr, "driver: bad magic\n"); return 2; }
        rs_texture T;
        memset(&T, 0, sizeof T);
        T.target = (int)rd();
        unsigned ife = rd(), kind_up = rd();
        const struct ifmt *IF = NULL;
        for (int i = 0; i < NIFMTS; i++) if (ifmts[i].e == ife) IF = &ifmts[i];
        if (!IF) { fprintf(stderr, "driver: unknown format 0x%x\n", ife); return 2; }
        static const uint8_t sw[7][4] = { { 0, 1, 2, 3 }, { 0, 1, 2, RS_SW_1 }, { 0, 0, 0, RS_SW_1 },
                                          { RS_SW_0, RS_SW_0, RS_SW_0, 0 }, { 0, 0, 0, 1 }, { 0, 0, 0, 0 },
                                          { 0, 0, 0, RS_SW_1 } };
        for (int c = 0; c < 4; c++) { T.fmt.bits[c] = IF->bits[c]; T.fmt.swz[c] = sw[IF->kind][c]; T.view_swz[c] = (uint8_t)c; }
        T.fmt.depth = IF->kind == K_DEPTH;
        T.width0 = (int)rd(); T.height0 = (int)rd(); T.depth0 = (int)rd();
        T.first_level = (int)rd(); T.last_level = (int)rd();
        int nlev = (int)rd(), nfaces = (int)rd();
        for (int l = 0; l < nlev; l++)
            for (int f = 0; f < nfaces; f++) {
                int w = (int)rd(), h = (int)rd(), d = (int)rd();
                size_t n = (size_t)w * h * d;
                store[l][f] = realloc(store[l][f], n * 16 + 16);
                uint32_t *st = store[l][f];
                if (kind_up == 0) {
                    rdn(up, n * 4);
                    for (size_t i = 0; i < n; i++) {
                        const unsigned char *u = &up[i * 4];
                        unsigned src[4];
                        switch (IF->kind) {
                        case K_L: case K_I: src[0] = u[0]; src[1] = src[2] = src[3] = 0; break;
                        case K_A: src[0] = u[3]; src[1] = src[2] = src[3] = 0; break;
                        case K_LA: src[0] = u[0]; src[1] = u[3]; src[2] = src[3] = 0; break;
                        default: src[0] = u[0]; src[1] = u[1]; src[2] = u[2]; src[3] = u[3]; break;
                        }
                        for (int c = 0; c < 4; c++) st[i * 4 + c] = IF->bits[c] ? conv8(src[c], IF->bits[c]) : 0;
                    }
                } else if (kind_up == 1) {
                    rdn(st, n * 16);
                } else {
                    for (size_t i = 0; i < n; i++) {
                        st[i * 4] = convd(rdf(), IF->bits[0]);
                        st[i * 4 + 1] = st[i * 4 + 2] = st[i * 4 + 3] = 0;
                    }
                }
                T.level[l][f].w = w; T.level[l][f].h = h; T.level[l][f].d = d;
                T.level[l][f].data = st;
            }
        unsigned ws = rd(), wt = rd(), wr_ = rd(), minf = rd(), magf = rd();
        float minlod = rdf(), maxlod = rdf(), objbias = rdf(), unitbias = rdf();
        float border[4];
        for (int c = 0; c < 4; c++) border[c] = rdf();
        unsigned cmp_mode = rd(), cmp_func = rd(), dmode = rd();
        /* st_atom_sampler.c -> st_format.c st_translate_color (val_tex.c) */
        float bt[4] = { border[0], border[1], border[2], border[3] };
        if (bt[0] || bt[1] || bt[2] || bt[3]) {
            switch (IF->kind) {
            case K_RGB: bt[3] = 1; break;
            case K_A: bt[0] = bt[1] = bt[2] = 0; break;
            case K_L: bt[1] = bt[2] = bt[0]; bt[3] = 1; break;
            case K_LA: bt[1] = bt[2] = bt[0]; break;
            case K_I: bt[1] = bt[2] = bt[3] = bt[0]; break;
            }
        }
        rs_sampler S;
        rs_sampler_from_gl(&S, ws, wt, wr_, minf, magf, minlod, maxlod, objbias, unitbias, bt);
        if (T.fmt.depth) {
            S.compare = cmp_mode == 0x884E;
            S.compare_func = (int)(cmp_func - 0x0200);
            static const uint8_t vs[3][4] = { { 0, 0, 0, RS_SW_1 }, { 0, 0, 0, 0 }, { RS_SW_0, RS_SW_0, RS_SW_0, 0 } };
            memcpy(T.view_swz, vs[dmode == 0x1909 ? 0 : dmode == 0x8049 ? 1 : 2], 4);
        }
        uint32_t aos = (uint32_t)rs_uses_aos(&T, &S);
        wr(&aos, 4);
        uint32_t nq = rd();
        for (uint32_t q = 0; q < nq; q++) {
            float tc[4][4], ptc[4][4], out[4][4];
            rdn(tc, 64);
            uint32_t hp = rd();
            rdn(ptc, 64);
            rs_sample_quad_f(&T, &S, tc, hp ? ptc : NULL, out);
            wr(out, 64);
        }
        fflush(stdout);
    }
    return 0;
}
