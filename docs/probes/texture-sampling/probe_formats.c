/* probe_formats.c - GL 1.x internal formats on llvmpipe: reported component sizes, the value stored
 * for every 8-bit input (recovered exactly by sampling into a GL_FLOAT buffer through the SoA path),
 * glGetTexImage results, and the AoS (8-bit) sampled value.
 * build: gcc -O1 -o probe_formats probe_formats.c -lOSMesa -lGL -lm
 * run:   LP_NUM_THREADS=0 ./probe_formats > probe_formats.out   (V=1 for per-value dumps) */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>

#define W 256
#define H 2
struct fmt { GLenum e; const char *name; };
static const struct fmt fmts[] = {
    { GL_ALPHA, "ALPHA" }, { GL_ALPHA4, "ALPHA4" }, { GL_ALPHA8, "ALPHA8" }, { GL_ALPHA12, "ALPHA12" }, { GL_ALPHA16, "ALPHA16" },
    { GL_LUMINANCE, "LUMINANCE" }, { GL_LUMINANCE4, "LUMINANCE4" }, { GL_LUMINANCE8, "LUMINANCE8" },
    { GL_LUMINANCE12, "LUMINANCE12" }, { GL_LUMINANCE16, "LUMINANCE16" },
    { GL_LUMINANCE_ALPHA, "LUMINANCE_ALPHA" }, { GL_LUMINANCE4_ALPHA4, "LUMINANCE4_ALPHA4" },
    { GL_LUMINANCE6_ALPHA2, "LUMINANCE6_ALPHA2" }, { GL_LUMINANCE8_ALPHA8, "LUMINANCE8_ALPHA8" },
    { GL_LUMINANCE12_ALPHA4, "LUMINANCE12_ALPHA4" }, { GL_LUMINANCE12_ALPHA12, "LUMINANCE12_ALPHA12" },
    { GL_LUMINANCE16_ALPHA16, "LUMINANCE16_ALPHA16" },
    { GL_INTENSITY, "INTENSITY" }, { GL_INTENSITY4, "INTENSITY4" }, { GL_INTENSITY8, "INTENSITY8" },
    { GL_INTENSITY12, "INTENSITY12" }, { GL_INTENSITY16, "INTENSITY16" },
    { 1, "1" }, { 2, "2" }, { 3, "3" }, { 4, "4" },
    { GL_RGB, "RGB" }, { GL_R3_G3_B2, "R3_G3_B2" }, { GL_RGB4, "RGB4" }, { GL_RGB5, "RGB5" }, { GL_RGB8, "RGB8" },
    { GL_RGB10, "RGB10" }, { GL_RGB12, "RGB12" }, { GL_RGB16, "RGB16" },
    { GL_RGBA, "RGBA" }, { GL_RGBA2, "RGBA2" }, { GL_RGBA4, "RGBA4" }, { GL_RGB5_A1, "RGB5_A1" }, { GL_RGBA8, "RGBA8" },
    { GL_RGB10_A2, "RGB10_A2" }, { GL_RGBA12, "RGBA12" }, { GL_RGBA16, "RGBA16" },
};

static unsigned char src[W * 4];
static void src_init(void)
{
    for (int i = 0; i < W; i++) {
        src[i * 4 + 0] = (unsigned char)i;
        src[i * 4 + 1] = (unsigned char)(255 - i);
        src[i * 4 + 2] = (unsigned char)((i * 7 + 3) & 255);
        src[i * 4 + 3] = (unsigned char)((i * 13 + 5) & 255);
    }
}

static void draw_row(void)
{
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0.5f); glVertex2f(-1, -1);
    glTexCoord2f(1, 0.5f); glVertex2f(1, -1);
    glTexCoord2f(1, 0.5f); glVertex2f(1, 1);
    glTexCoord2f(0, 0.5f); glVertex2f(-1, 1);
    glEnd();
}

int main(int argc, char **argv)
{
    int verbose = getenv("V") ? atoi(getenv("V")) : 0;
    src_init();
    OSMesaContext c8 = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    OSMesaContext cf = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, c8);
    unsigned char *b8 = calloc(W * H, 4);
    float *bf = calloc(W * H * 4, 4);
    printf("%-20s %-6s | R G B A L I D sizes | stored value for 8-bit v (per channel): rule | glGetTexImage | AoS==SoA?\n",
           "format", "ifmt");
    for (size_t f = 0; f < sizeof fmts / sizeof fmts[0]; f++) {
        float got[W][4];
        unsigned char aos[W][4], gti[W * 4];
        GLint sz[7], ifmt;
        for (int pass = 0; pass < 3; pass++) {
            OSMesaMakeCurrent(pass == 2 ? cf : c8, pass == 2 ? (void *)bf : (void *)b8,
                              pass == 2 ? GL_FLOAT : GL_UNSIGNED_BYTE, W, H);
            glViewport(0, 0, W, H);
            glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
            glPixelStorei(GL_PACK_ALIGNMENT, 1);
            glTexImage2D(GL_TEXTURE_2D, 0, fmts[f].e, W, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, src);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, pass == 0 ? GL_REPEAT : GL_MIRRORED_REPEAT);
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
            glEnable(GL_TEXTURE_2D);
            glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT);
            draw_row();
            if (pass == 0) {
                glReadPixels(0, 0, W, 1, GL_RGBA, GL_UNSIGNED_BYTE, aos);
                GLenum q[7] = { GL_TEXTURE_RED_SIZE, GL_TEXTURE_GREEN_SIZE, GL_TEXTURE_BLUE_SIZE, GL_TEXTURE_ALPHA_SIZE,
                                GL_TEXTURE_LUMINANCE_SIZE, GL_TEXTURE_INTENSITY_SIZE, GL_TEXTURE_DEPTH_SIZE };
                for (int i = 0; i < 7; i++) glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, q[i], &sz[i]);
                glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &ifmt);
                glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, gti);
            }
            if (pass == 2) glReadPixels(0, 0, W, 1, GL_RGBA, GL_FLOAT, got);
        }
        /* channel bit depth for each output channel: from the sizes */
        int bits[4];
        for (int c = 0; c < 3; c++) bits[c] = sz[c] ? sz[c] : (sz[4] ? sz[4] : sz[5]);
        bits[3] = sz[3] ? sz[3] : sz[5];
        /* rules: stored = round(v*(2^n-1)/255) ("round") or v >> (8-n) ("trunc") */
        char rule[4][16];
        int srcch[4] = { 0, 1, 2, 3 };
        if (sz[4] || sz[5]) srcch[1] = srcch[2] = 0;   /* L and I take R */
        if (sz[5]) srcch[3] = 0;
        int aos_eq_soa = 1;
        for (int c = 0; c < 4; c++) {
            strcpy(rule[c], "-");
            if (!bits[c]) continue;
            int n = bits[c], rok = 1, tok = 1, exact = 1;
            double mx = (double)((1u << n) - 1);
            for (int i = 0; i < W; i++) {
                int v = src[i * 4 + srcch[c]];
                double st = got[i][c] * mx;
                long stored = lrint(st);
                if (fabs(st - stored) > 1e-3) exact = 0;
                long r = lrint(v * mx / 255.0);           /* round to nearest */
                long t = n >= 8 ? (long)v << (n - 8) | (n > 8 ? v >> (16 - n) : 0) : v >> (8 - n);
                if (stored != r) rok = 0;
                if (stored != t) tok = 0;
                /* AoS value = bit replication of stored (n<8) / stored (n=8) */
                if (n <= 8) {
                    unsigned rep = (unsigned)stored << (8 - n);
                    for (int k = n; k < 8; k *= 2) rep |= rep >> k;
                    if (n == 1) rep = stored ? 255 : 0;
                    if (aos[i][c] != (rep & 255)) aos_eq_soa = 0;
                }
                if (verbose && i < 40) printf("   %s c%d v=%3d float=%.9g stored=%ld aos=%d gti=%d\n", fmts[f].name, c, v,
                                              got[i][c], stored, aos[i][c], gti[i * 4 + c]);
            }
            snprintf(rule[c], 16, "%d:%s%s", n, rok ? "round" : (tok ? "trunc" : "?"), exact ? "" : "~");
        }
        /* glGetTexImage: expected = stored widened to 8 bits by rounding  stored*255/(2^n-1) */
        int gti_ok = 1;
        for (int i = 0; i < W; i++)
            for (int c = 0; c < 4; c++) {
                if (!bits[c]) continue;
                double mx = (double)((1u << bits[c]) - 1);
                long stored = lrint(got[i][c] * mx);
                long e = lrint(stored * 255.0 / mx);
                if (gti[i * 4 + c] != e) {
                    if (gti_ok && verbose) printf("   gti mismatch %s i=%d c=%d stored=%ld gti=%d expect=%ld\n", fmts[f].name, i, c, stored, gti[i * 4 + c], e);
                    gti_ok = 0;
                }
            }
        printf("%-20s 0x%04x | %d %d %d %d %d %d %d | %-10s %-10s %-10s %-10s | %s | %s\n", fmts[f].name, ifmt,
               sz[0], sz[1], sz[2], sz[3], sz[4], sz[5], sz[6], rule[0], rule[1], rule[2], rule[3],
               gti_ok ? "round(stored*255/max)" : "other", aos_eq_soa ? "AoS=bitrep" : "AoS differs");
    }
    return 0;
}
