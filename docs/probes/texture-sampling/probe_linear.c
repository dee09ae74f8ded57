/* probe_linear.c - does llvmpipe's "linear" rasterizer/sampler (lp_rast_linear.c, lp_linear_sampler.c)
 * ever change fixed-function texturing results?  Renders the same axis-aligned textured rectangles
 * (GL_QUADS, texcoords inside [0,1], B8G8R8A8 texture, CLAMP_TO_EDGE, NEAREST/LINEAR, GL_REPLACE) into
 * (a) an OSMESA_BGRA context without depth/stencil (the only configuration where permit_linear is set,
 * lp_state_derived.c check_linear_rasterizer) and (b) an OSMESA_RGBA context with depth, and compares.
 * build: gcc -O1 -o probe_linear probe_linear.c -lOSMesa -lGL -lm
 * run:   LP_NUM_THREADS=0 ./probe_linear */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 96
#define H 80
static unsigned rs = 7;
static unsigned rnd(void) { rs = rs * 1103515245u + 12345u; return (rs >> 8) & 0xffffff; }
static float frand(float a, float b) { return a + (b - a) * (float)(rnd() / 16777216.0); }

static void render(int bgra, int ncase, unsigned char *out)
{
    OSMesaContext ctx = OSMesaCreateContextExt(bgra ? OSMESA_BGRA : OSMESA_RGBA, bgra ? 0 : 24, bgra ? 0 : 8, 0, NULL);
    void *buf = calloc(W * H, 4);
    OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H);
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    rs = 1234;
    static unsigned char tex[64 * 64 * 4];
    for (int c = 0; c < ncase; c++) {
        int tw = 4 << (rnd() % 4), th = 4 << (rnd() % 4);
        for (int i = 0; i < tw * th * 4; i++) tex[i] = rnd() & 255;
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, tw, th, 0, GL_BGRA, GL_UNSIGNED_BYTE, tex);
        GLenum f = (rnd() & 1) ? GL_LINEAR : GL_NEAREST;
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, f);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, f);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
        glEnable(GL_TEXTURE_2D);
        glClear(GL_COLOR_BUFFER_BIT);
        int x0 = rnd() % 40, y0 = rnd() % 40, x1 = x0 + 8 + rnd() % 48, y1 = y0 + 8 + rnd() % 36;
        float s0 = frand(0.05f, 0.4f), s1 = frand(0.6f, 0.95f), t0 = frand(0.05f, 0.4f), t1 = frand(0.6f, 0.95f);
        if (rnd() % 3 == 0) { s0 = 0; s1 = (float)(x1 - x0) / tw; t0 = 0; t1 = (float)(y1 - y0) / th; if (s1 > 1) s1 = 1; if (t1 > 1) t1 = 1; }
        glBegin(GL_QUADS);
        glTexCoord2f(s0, t0); glVertex2i(x0, y0);
        glTexCoord2f(s1, t0); glVertex2i(x1, y0);
        glTexCoord2f(s1, t1); glVertex2i(x1, y1);
        glTexCoord2f(s0, t1); glVertex2i(x0, y1);
        glEnd();
        glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, out + (size_t)c * W * H * 4);
    }
    OSMesaDestroyContext(ctx);
    free(buf);
}

int main(void)
{
    int n = 200;
    unsigned char *a = malloc((size_t)n * W * H * 4), *b = malloc((size_t)n * W * H * 4);
    render(1, n, a);
    render(0, n, b);
    long diff = 0, px = 0;
    int cases = 0;
    for (int c = 0; c < n; c++) {
        long d = 0;
        for (int i = 0; i < W * H * 4; i++) d += a[(size_t)c * W * H * 4 + i] != b[(size_t)c * W * H * 4 + i];
        diff += d;
        cases += d != 0;
        px += W * H;
    }
    printf("BGRA/no-depth vs RGBA/depth: %d of %d rect cases differ, %ld differing channel values\n", cases, n, diff);
    return 0;
}
