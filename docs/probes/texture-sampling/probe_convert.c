/* probe_convert.c - upload and read-back conversions of every GL 1.5 sized internal format on llvmpipe.
 * For each format and source type (GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_FLOAT) a 64x1 RGBA image is
 * uploaded; the stored channel values are recovered exactly by sampling the texture 1:1 with NEAREST and
 * MIRRORED_REPEAT (SoA path: value = stored * (1/(2^n-1))) into a GL_FLOAT colour buffer.
 * Then glGetTexImage(GL_RGBA, GL_UNSIGNED_BYTE / GL_FLOAT) of the same image.
 * Depth formats: GL_FLOAT and GL_UNSIGNED_INT uploads, read back as GL_UNSIGNED_INT and GL_FLOAT.
 * Output lines (inputs as decimal integers or float bit patterns in hex):
 *   up <ifmt> <type> <texel> <in r g b a> | <stored r g b a as sampled>        (-1 = channel not stored)
 *   rb <ifmt> <texel> <stored r g b a> | ub <r g b a> | f <r g b a hex>        (after the UNSIGNED_BYTE upload)
 *   dz <ifmt> <type> <in> | uint <readback hex> | f <readback float hex>
 * build: cc -O1 -o probe_convert probe_convert.c -lOSMesa -lGL -lm
 * run:   LP_NUM_THREADS=0 ./probe_convert > probe_convert.out */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>

#define W 64
static const GLenum fmts[] = {
    GL_ALPHA4, GL_ALPHA8, GL_ALPHA12, GL_ALPHA16, GL_LUMINANCE4, GL_LUMINANCE8, GL_LUMINANCE12, GL_LUMINANCE16,
    GL_LUMINANCE4_ALPHA4, GL_LUMINANCE6_ALPHA2, GL_LUMINANCE8_ALPHA8, GL_LUMINANCE12_ALPHA4, GL_LUMINANCE12_ALPHA12,
    GL_LUMINANCE16_ALPHA16, GL_INTENSITY4, GL_INTENSITY8, GL_INTENSITY12, GL_INTENSITY16, GL_R3_G3_B2, GL_RGB4,
    GL_RGB5, GL_RGB8, GL_RGB10, GL_RGB12, GL_RGB16, GL_RGBA2, GL_RGBA4, GL_RGB5_A1, GL_RGBA8, GL_RGB10_A2,
    GL_RGBA12, GL_RGBA16,
};
static unsigned rs = 12345;
static unsigned rnd(void) { rs = rs * 1103515245u + 12345u; return (rs >> 8) & 0xffffff; }
static unsigned fbits(float f) { unsigned u; memcpy(&u, &f, 4); return u; }

static void draw_row(void)
{
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0.5f); glVertex2f(-1, -1);
    glTexCoord2f(1, 0.5f); glVertex2f(1, -1);
    glTexCoord2f(1, 0.5f); glVertex2f(1, 1);
    glTexCoord2f(0, 0.5f); glVertex2f(-1, 1);
    glEnd();
}

int main(void)
{
    OSMesaContext cf = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    float *bf = calloc(W * 2 * 4, 4);
    OSMesaMakeCurrent(cf, bf, GL_FLOAT, W, 2);
    glViewport(0, 0, W, 2);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_MIRRORED_REPEAT);
    glEnable(GL_TEXTURE_2D);
    printf("# see the header of probe_convert.c\n");
    for (size_t f = 0; f < sizeof fmts / sizeof fmts[0]; f++) {
        static const GLenum types[3] = { GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_FLOAT };
        for (int ty = 0; ty < 3; ty++) {
            unsigned char ub[W * 4];
            unsigned short us[W * 4];
            float fl[W * 4];
            for (int i = 0; i < W * 4; i++) {
                ub[i] = (unsigned char)(rnd() & 255);
                if (i < 16 * 4) ub[i] = (unsigned char)((i / 4) * 17 + (i & 3));
                us[i] = (unsigned short)(rnd() & 0xffff);
                /* n-bit ties: v = (k + 0.5) * 65535 / (2^n - 1) rounded down/up */
                if (i >= 16 * 4 && i < 40 * 4) {
                    int n = 1 + (i / 4) % 10, k = (int)(rnd() % ((1u << n) - 1));
                    double t = (k + 0.5) * 65535.0 / ((1u << n) - 1);
                    us[i] = (unsigned short)((i & 1) ? ceil(t) : floor(t));
                }
                fl[i] = (float)(rnd() % 100000) / 99999.0f;
                if (i >= 16 * 4 && i < 40 * 4) { /* float ties (k + 0.5) / (2^n - 1) */
                    int n = 1 + (i / 4) % 16, k = (int)(rnd() % ((1u << n) - 1));
                    fl[i] = (float)((k + 0.5) / ((1u << n) - 1));
                }
                if (i >= 40 * 4 && i < 44 * 4) fl[i] = (i & 1) ? -0.25f : 1.5f;
            }
            const void *src = ty == 0 ? (const void *)ub : ty == 1 ? (const void *)us : (const void *)fl;
            glTexImage2D(GL_TEXTURE_2D, 0, fmts[f], W, 1, 0, GL_RGBA, types[ty], src);
            GLint sz[6];
            GLenum q[6] = { GL_TEXTURE_RED_SIZE, GL_TEXTURE_GREEN_SIZE, GL_TEXTURE_BLUE_SIZE, GL_TEXTURE_ALPHA_SIZE,
                            GL_TEXTURE_LUMINANCE_SIZE, GL_TEXTURE_INTENSITY_SIZE };
            for (int k = 0; k < 6; k++) glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, q[k], &sz[k]);
            int bits[4];
            for (int c = 0; c < 3; c++) bits[c] = sz[c] ? sz[c] : (sz[4] ? sz[4] : sz[5]);
            bits[3] = sz[3] ? sz[3] : sz[5];
            glClear(GL_COLOR_BUFFER_BIT);
            draw_row();
            float got[W * 4];
            glReadPixels(0, 0, W, 1, GL_RGBA, GL_FLOAT, got);
            long stored[W][4];
            for (int i = 0; i < W; i++)
                for (int c = 0; c < 4; c++)
                    stored[i][c] = bits[c] ? lrint((double)got[i * 4 + c] * (double)((1u << bits[c]) - 1)) : -1;
            for (int i = 0; i < W; i++) {
                printf("up 0x%04x 0x%04x %d", fmts[f], types[ty], i);
                for (int c = 0; c < 4; c++) {
                    if (ty == 0) printf(" %u", ub[i * 4 + c]);
                    else if (ty == 1) printf(" %u", us[i * 4 + c]);
                    else printf(" 0x%08x", fbits(fl[i * 4 + c]));
                }
                printf(" |");
                for (int c = 0; c < 4; c++) printf(" %ld", stored[i][c]);
                printf("\n");
            }
            if (ty == 0) {
                unsigned char gub[W * 4];
                float gf[W * 4];
                glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, gub);
                glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, gf);
                for (int i = 0; i < W; i++) {
                    printf("rb 0x%04x %d", fmts[f], i);
                    for (int c = 0; c < 4; c++) printf(" %ld", stored[i][c]);
                    printf(" | ub");
                    for (int c = 0; c < 4; c++) printf(" %u", gub[i * 4 + c]);
                    printf(" | f");
                    for (int c = 0; c < 4; c++) printf(" 0x%08x", fbits(gf[i * 4 + c]));
                    printf("\n");
                }
            }
        }
    }
    /* depth */
    static const GLenum dfmts[3] = { GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT32 };
    for (int f = 0; f < 3; f++)
        for (int ty = 0; ty < 2; ty++) {
            float d[W];
            GLuint u[W];
            for (int i = 0; i < W; i++) {
                d[i] = (float)(rnd() % 1000001) / 1000000.0f;
                u[i] = (GLuint)(rnd() << 8 | (rnd() & 255));
                if (i < 8) { static const GLuint sp[8] = { 0, 0xffffffffu, 0x80000000u, 0x7fffffffu, 0x0000ffffu, 0xffff0000u, 0x00ffffffu, 0x000000ffu };
                             u[i] = sp[i]; }
            }
            glTexImage2D(GL_TEXTURE_2D, 0, dfmts[f], W, 1, 0, GL_DEPTH_COMPONENT, ty ? GL_UNSIGNED_INT : GL_FLOAT,
                         ty ? (const void *)u : (const void *)d);
            GLuint gu[W];
            float gf[W];
            glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, gu);
            glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, gf);
            for (int i = 0; i < W; i++)
                printf("dz 0x%04x 0x%04x 0x%08x | uint 0x%08x | f 0x%08x\n", dfmts[f], ty ? GL_UNSIGNED_INT : GL_FLOAT,
                       ty ? u[i] : fbits(d[i]), gu[i], fbits(gf[i]));
        }
    return 0;
}
