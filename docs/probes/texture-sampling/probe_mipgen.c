/* probe_mipgen.c - what GL_GENERATE_MIPMAP (GL 1.4) and gluBuild2DMipmaps store in the lower levels,
 * checked against candidate downsampling rules with glGetTexImage.
 * build: gcc -O1 -o probe_mipgen probe_mipgen.c -lOSMesa -lGLU -lGL -lm
 * run:   LP_NUM_THREADS=0 ./probe_mipgen > probe_mipgen.out */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glu.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>

static unsigned rs = 99;
static unsigned rnd(void) { rs = rs * 1103515245u + 12345u; return (rs >> 8) & 0xffffff; }

/* gallivm AoS lerp with weight w/256 (pmulhrsw) */
static unsigned lerp8(int w, unsigned a, unsigned b) { int d = (int)b - (int)a; return (a + (((w * d * 128 + 0x4000) >> 15) & 255)) & 255; }

/* candidate: bilinear sample of src (sw x sh) at the centre of dst texel (i,j) of a (dw x dh) level,
 * AoS fixed point (what a LINEAR blit from level l to l+1 computes), CLAMP_TO_EDGE */
static unsigned bilerp_aos(const unsigned char *src, int sw, int sh, int dw, int dh, int i, int j, int c)
{
    float s = (i + 0.5f) / dw, t = (j + 0.5f) / dh;
    int U = (int)nearbyintf(s * (float)(sw * 256)) - 128, V = (int)nearbyintf(t * (float)(sh * 256)) - 128;
    int x0 = U >> 8, y0 = V >> 8, wx = U & 255, wy = V & 255;
    int x1 = x0 + 1, y1 = y0 + 1;
    if (x0 < 0) x0 = 0; if (x1 > sw - 1) x1 = sw - 1; if (x0 > sw - 1) x0 = sw - 1;
    if (y0 < 0) y0 = 0; if (y1 > sh - 1) y1 = sh - 1; if (y0 > sh - 1) y0 = sh - 1;
    unsigned a = lerp8(wx, src[(y0 * sw + x0) * 4 + c], src[(y0 * sw + x1) * 4 + c]);
    unsigned b = lerp8(wx, src[(y1 * sw + x0) * 4 + c], src[(y1 * sw + x1) * 4 + c]);
    return lerp8(wy, a, b);
}

static void run(const char *name, int w, int h, GLenum ifmt, int use_glu)
{
    static unsigned char img[64 * 64 * 4], lv[16][64 * 64 * 4];
    for (int i = 0; i < w * h * 4; i++) img[i] = rnd() & 255;
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    if (use_glu) {
        gluBuild2DMipmaps(GL_TEXTURE_2D, ifmt, w, h, GL_RGBA, GL_UNSIGNED_BYTE, img);
    } else {
        glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
        glTexImage2D(GL_TEXTURE_2D, 0, ifmt, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    }
    int nl = 0;
    for (int l = 0; l < 16; l++) {
        GLint lw = 0, lh = 0;
        glGetTexLevelParameteriv(GL_TEXTURE_2D, l, GL_TEXTURE_WIDTH, &lw);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, l, GL_TEXTURE_HEIGHT, &lh);
        if (!lw) break;
        glGetTexImage(GL_TEXTURE_2D, l, GL_RGBA, GL_UNSIGNED_BYTE, lv[l]);
        nl++;
    }
    printf("%-28s %2dx%-2d levels %d:", name, w, h, nl);
    GLint w0; glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w0);
    int pw = w0, ph; glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &ph);
    if (pw != w) printf(" (level0 %dx%d)", pw, ph);
    for (int l = 1; l < nl; l++) {
        int sw = pw >> (l - 1) ? pw >> (l - 1) : 1, sh = ph >> (l - 1) ? ph >> (l - 1) : 1;
        int dw = pw >> l ? pw >> l : 1, dh = ph >> l ? ph >> l : 1;
        long n = 0, ok_box = 0, ok_trunc = 0, ok_bil = 0, ok_bil4 = 0, ok_h1 = 0;
        for (int j = 0; j < dh; j++)
            for (int i = 0; i < dw; i++)
                for (int c = 0; c < 4; c++) {
                    const unsigned char *s = lv[l - 1];
                    int x0 = 2 * i, y0 = 2 * j, x1 = sw > 1 ? 2 * i + 1 : 2 * i, y1 = sh > 1 ? 2 * j + 1 : 2 * j;
                    unsigned a = s[(y0 * sw + x0) * 4 + c], b = s[(y0 * sw + x1) * 4 + c];
                    unsigned cc = s[(y1 * sw + x0) * 4 + c], d = s[(y1 * sw + x1) * 4 + c];
                    unsigned box = (a + b + cc + d + 2) / 4, tr = (a + b + cc + d) / 4;
                    unsigned bil = bilerp_aos(s, sw, sh, dw, dh, i, j, c);
                    unsigned g = lv[l][(j * dw + i) * 4 + c];
                    /* bilinear result written to a 4-bit render target: float -> unorm4 (x*15/16 + 2^19 trick) */
                    float f = (float)bil * (float)(1.0 / 255.0), q = f * (15.0f / 16.0f) + 524288.0f;
                    unsigned qb; memcpy(&qb, &q, 4);
                    unsigned bil4 = (qb & 15) * 17;
                    /* GLU 1-D halving when one dimension is 1: (a+b)/2 */
                    unsigned h1 = (sw == 1 || sh == 1) ? (a + d) / 2 : box;
                    ok_bil4 += g == bil4;
                    ok_h1 += g == h1;
                    n++;
                    ok_box += g == box;
                    ok_trunc += g == tr;
                    ok_bil += g == bil;
                }
        printf("  L%d %ld/%ld box(+2)/4, %ld trunc/4, %ld aos-bilinear, %ld aos-bil->unorm4, %ld box|1D(a+b)/2", l, ok_box, n, ok_trunc, ok_bil, ok_bil4, ok_h1);
    }
    printf("\n");
    glDeleteTextures(1, &t);
}

int main(void)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    void *b = calloc(64 * 64, 4);
    OSMesaMakeCurrent(c, b, GL_UNSIGNED_BYTE, 64, 64);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    run("GENERATE_MIPMAP RGBA8", 16, 16, GL_RGBA8, 0);
    run("GENERATE_MIPMAP RGBA8", 32, 8, GL_RGBA8, 0);
    run("GENERATE_MIPMAP RGBA8 npot", 13, 7, GL_RGBA8, 0);
    run("GENERATE_MIPMAP RGB8", 16, 16, GL_RGB8, 0);
    run("GENERATE_MIPMAP LUMINANCE8", 16, 16, GL_LUMINANCE8, 0);
    run("GENERATE_MIPMAP RGBA4", 16, 16, GL_RGBA4, 0);
    run("gluBuild2DMipmaps RGBA8", 16, 16, GL_RGBA8, 1);
    run("gluBuild2DMipmaps RGBA8", 32, 8, GL_RGBA8, 1);
    run("gluBuild2DMipmaps RGBA8 npot", 13, 7, GL_RGBA8, 1);
    return 0;
}
