/* run: gcc -O1 -ffp-contract=off -o p_drawpix_depth p_drawpix_depth.c -lOSMesa -lGLU -lGL -lm && LP_NUM_THREADS=0 ./p_drawpix_depth > p_drawpix_depth.out
 * glDrawPixels(GL_DEPTH_COMPONENT, type): stored Z24 values vs candidate conversion chains;
 * depth test / colour written / depth scale+bias. Raw Z24S8 words via OSMesaGetDepthBuffer. */
#include "pp.h"
#define W 128
#define H 64
static uint32_t *zbuf(void) { GLint w, h, bpv; void *p; glFinish(); OSMesaGetDepthBuffer(g_ctx, &w, &h, &bpv, &p); return p; }
static float clampf(float f) { return f < 0 ? 0 : f > 1 ? 1 : f; }
static uint32_t z24f(float f) { return (uint32_t)lrintf(f * 16777215.0f); }
static float conv(GLenum t, const void *p, int i) {
    switch (t) {
    case GL_UNSIGNED_BYTE: return ((const GLubyte *)p)[i] / 255.0f;
    case GL_BYTE: { int b = ((const GLbyte *)p)[i]; return b == 0 ? 0 : (2.0f * b + 1.0f) * (1.0f / 255.0f); }
    case GL_UNSIGNED_SHORT: return (float)((const GLushort *)p)[i] * (1.0f / 65535.0f);
    case GL_SHORT: { int s = ((const GLshort *)p)[i]; return s == 0 ? 0 : (2.0f * s + 1.0f) * (1.0f / 65535.0f); }
    case GL_UNSIGNED_INT: return (float)(((const GLuint *)p)[i] * (1.0f / 4294967295.0));
    case GL_INT: return (float)((2.0f * ((const GLint *)p)[i] + 1.0f) * (1.0f / 4294967294.0));
    case GL_FLOAT: return ((const float *)p)[i];
    }
    return 0;
}
int main(void) {
    ctx_open(W, H);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    static unsigned char img[W * H * 4];
    GLenum types[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT};
    const char *tn[] = {"UNSIGNED_BYTE", "BYTE", "UNSIGNED_SHORT", "SHORT", "UNSIGNED_INT", "INT", "FLOAT"};
    int tsz[] = {1, 1, 2, 2, 4, 4, 4};
    srand(5);
    glEnable(GL_DEPTH_TEST); glDepthFunc(GL_ALWAYS);
    for (int pass = 0; pass < 2; pass++) {
        if (pass == 1) { glPixelTransferf(GL_DEPTH_SCALE, 0.5f); glPixelTransferf(GL_DEPTH_BIAS, 0.25f); printf("\nwith DEPTH_SCALE 0.5, DEPTH_BIAS 0.25:\n"); }
        for (int ti = 0; ti < 7; ti++) {
            GLenum t = types[ti];
            for (int i = 0; i < W * H * tsz[ti]; i++) img[i] = rand();
            if (t == GL_FLOAT) for (int i = 0; i < W * H; i++) ((float *)img)[i] = -0.1f + 1.2f * rand() / (float)RAND_MAX;
            if (t == GL_UNSIGNED_INT) for (int i = 0; i < 16; i++) ((GLuint *)img)[i] = (GLuint[]){0, 1, 255, 256, 0xff, 0x100, 0xffffff00u, 0xffffffffu, 0x80000000u, 0x7fffffffu, 0x01000000u, 0x00ffffffu, 0xfffffe00u, 0x12345678u, 0x000001ffu, 0x00000200u}[i];
            glClearDepth(0.5); glClear(GL_DEPTH_BUFFER_BIT);
            glWindowPos2i(0, 0);
            glDrawPixels(W, H, GL_DEPTH_COMPONENT, t, img);
            GLenum e = err();
            uint32_t *zb = zbuf();
            int mA = 0, mB = 0, mC = 0, mD = 0, shown = 0;
            for (int p = 0; p < W * H; p++) {
                uint32_t got = zb[p] & 0xffffff;
                float f = conv(t, img, p);
                if (pass) f = f * 0.5f + 0.25f;
                f = clampf(f);
                uint32_t A = z24f(f);
                uint32_t zt = (uint32_t)(f * 16777215.0f); /* truncating texstore into Z24 */
                uint32_t B = z24f((float)zt * (1.0f / 16777215.0f));
                uint32_t z16 = t == GL_UNSIGNED_SHORT && !pass ? ((GLushort *)img)[p] : (uint32_t)(f * 65535.0f); /* memcpy, or truncating unpack */
                uint32_t C = z24f((float)z16 * (1.0f / 65535.0f));
                /* Z32_UNORM sampled: gallivm unorm32->float keeps the top 23 bits: (x>>9) * 2^-23 * (2^23/(2^23-1)) */
                uint32_t x32 = t == GL_UNSIGNED_INT && !pass ? ((GLuint *)img)[p] : (uint32_t)((double)f * 4294967295.0);
                if (t != GL_UNSIGNED_INT || pass) { double zd = (double)f * 4294967295.0; x32 = zd >= 4294967295.0 ? 0xffffffffu : (uint32_t)zd; }
                float fz = ((float)(x32 >> 9) * (1.0f / 8388608.0f)) * (float)(8388608.0 / 8388607.0); /* gallivm unorm32->float */
                uint32_t D = z24f(fz);
                mA += got == A; mB += got == B; mC += got == C; mD += got == D;
                if (shown < 3 && got != A) { shown++; printf("   %s px%d in=%.9g got %06x A %06x B %06x C %06x D %06x\n", tn[ti], p, conv(t, img, p), got, A, B, C, D); }
            }
            printf("DEPTH %-15s err=%s  A(direct rne(z*2^24-1)) %d/%d  B(trunc Z24 tex) %d  C(Z16 tex: memcpy or trunc) %d  D(Z32 unorm tex, gallivm) %d\n", tn[ti], en(e), mA, W * H, mB, mC, mD);
        }
    }
    glPixelTransferf(GL_DEPTH_SCALE, 1); glPixelTransferf(GL_DEPTH_BIAS, 0);
    /* depth test disabled: no depth write? colour written with raster colour? */
    {
        float zv[4] = {0.25f, 0.25f, 0.25f, 0.25f};
        glDisable(GL_DEPTH_TEST); glClearDepth(0.5); glClearColor(0, 0, 0, 0); glClear(GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
        glColor4f(0.2f, 0.4f, 0.6f, 0.8f); glWindowPos2i(3, 3); glDrawPixels(2, 2, GL_DEPTH_COMPONENT, GL_FLOAT, zv);
        printf("depth test OFF: DrawPixels depth .25 over .5: depth %06x, colour %08x (raster colour .2,.4,.6,.8)\n", zbuf()[3 * W + 3] & 0xffffff, rd32(3, 3));
        glEnable(GL_DEPTH_TEST); glDepthFunc(GL_LESS); glClear(GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
        glDepthMask(GL_FALSE); glWindowPos2i(3, 3); glDrawPixels(2, 2, GL_DEPTH_COMPONENT, GL_FLOAT, zv); glDepthMask(GL_TRUE);
        printf("depth LESS, mask FALSE: depth %06x colour %08x\n", zbuf()[3 * W + 3] & 0xffffff, rd32(3, 3));
        glWindowPos2i(3, 3); glDrawPixels(2, 2, GL_DEPTH_COMPONENT, GL_FLOAT, zv);
        zv[0] = 0.75f; glWindowPos2i(3, 3); glColor4f(1, 1, 1, 1); glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, zv);
        printf("depth LESS: .25 written %06x; then .75 white -> fails: colour %08x depth %06x\n", zbuf()[3 * W + 4] & 0xffffff, rd32(3, 3), zbuf()[3 * W + 3] & 0xffffff);
        /* raster pos z is ignored for depth draws (the image supplies z) */
        glDepthFunc(GL_ALWAYS); glWindowPos3f(10, 10, 0.9f); zv[0] = 0.125f; glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, zv);
        printf("raster z .9, image z .125: stored %06x\n", zbuf()[10 * W + 10] & 0xffffff);
        /* colour draw: depth = raster z */
        unsigned char c4[4] = {255, 0, 0, 255}; glWindowPos3f(12, 10, 0.3f); glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, c4);
        printf("colour DrawPixels at raster z .3: stored depth %06x (rne(f32(.3f*16777215))=%06x)\n", zbuf()[10 * W + 12] & 0xffffff, z24f(0.3f));
        glDepthFunc(GL_LESS); glDisable(GL_DEPTH_TEST);
    }
    ctx_close();
    return 0;
}
