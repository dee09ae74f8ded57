/* run: gcc -O1 -o p_colorindex p_colorindex.c -lOSMesa -lGL -lm && LP_NUM_THREADS=0 ./p_colorindex > p_colorindex.out
 * glDrawPixels(GL_COLOR_INDEX) in a fresh context: which transfer steps apply (shift/offset, I_TO_I,
 * I_TO_RGBA, RGBA scale/bias, RGBA maps), and the MAP_COLOR B/A lookup bug for RGBA draws. */
#include "pp.h"
static void show(const char *what, int n) {
    printf("%-58s", what);
    for (int x = 0; x < n; x++) { unsigned char c[4]; rd(x, 0, c); printf(" (%3d,%3d,%3d,%3d)", c[0], c[1], c[2], c[3]); }
    printf("\n");
}
int main(void) {
    ctx_open(64, 16);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    GLfloat r[4] = {0.0f, 0.25f, 0.5f, 1.0f}, g[4] = {1, 0.75f, 0.5f, 0}, b[2] = {0.2f, 0.8f}, a[1] = {0.6f};
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 4, r); glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 4, g); glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 2, b); glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 1, a);
    static GLubyte idx[4] = {0, 1, 2, 3};
    glWindowPos2i(0, 0); glDrawPixels(4, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, idx); show("maps only, indices 0..3:", 4);
    glPixelTransferi(GL_INDEX_SHIFT, 1); glPixelTransferi(GL_INDEX_OFFSET, 1);
    { GLubyte i2[4] = {0, 1, 2, 3}; glWindowPos2i(0, 0); glDrawPixels(4, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, i2); }
    show("INDEX_SHIFT 1 OFFSET 1 (new buffer):", 4);
    glPixelTransferi(GL_INDEX_SHIFT, 0); glPixelTransferi(GL_INDEX_OFFSET, 0);
    glPixelTransferf(GL_RED_SCALE, 0.5f); glPixelTransferf(GL_GREEN_BIAS, -0.25f);
    { GLubyte i2[4] = {0, 1, 2, 3}; glWindowPos2i(0, 0); glDrawPixels(4, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, i2); }
    show("RED_SCALE .5 GREEN_BIAS -.25:", 4);
    glPixelTransferf(GL_RED_SCALE, 1); glPixelTransferf(GL_GREEN_BIAS, 0);
    GLfloat rr[2] = {0.1f, 0.9f}; glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, rr);
    GLfloat ii[4] = {3, 2, 1, 0}; glPixelMapfv(GL_PIXEL_MAP_I_TO_I, 4, ii);
    glPixelTransferi(GL_MAP_COLOR, 1);
    { GLubyte i2[4] = {0, 1, 2, 3}; glWindowPos2i(0, 0); glDrawPixels(4, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, i2); }
    show("MAP_COLOR, I_TO_I {3,2,1,0}, R_TO_R {.1,.9}:", 4);
    glPixelTransferi(GL_MAP_COLOR, 0);
    /* RGBA draw with MAP_COLOR: B and A lookups */
    {
        GLfloat rm[2] = {0.0f, 1.0f}, gm[2] = {1.0f, 0.0f}, bm[4] = {0.1f, 0.2f, 0.3f, 0.4f}, am[2] = {0.5f, 0.75f};
        glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, rm); glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 2, gm); glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 4, bm); glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 2, am);
        glPixelTransferi(GL_MAP_COLOR, 1);
        /* 4x4 image whose texel (c,r) = (10+c*40, 20+r*50, b, a); pixels with distinct b,a */
        GLubyte im[4 * 4 * 4];
        for (int rw = 0; rw < 4; rw++) for (int c = 0; c < 4; c++) { GLubyte *p = im + (rw * 4 + c) * 4; p[0] = 10 + c * 40; p[1] = 20 + rw * 50; p[2] = (GLubyte)(c * 85); p[3] = (GLubyte)(rw * 85); }
        glClear(GL_COLOR_BUFFER_BIT); glWindowPos2i(0, 0); glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, im);
        printf("RGBA 4x4 MAP_COLOR R{0,1} G{1,0} B{.1,.2,.3,.4} A{.5,.75}; texel(c,r)=(10+40c, 20+50r, 85c, 85r):\n");
        for (int y = 0; y < 4; y++) { printf("  row %d:", y); for (int x = 0; x < 4; x++) { unsigned char c[4]; rd(x, y, c); printf(" (%3d,%3d,%3d,%3d)", c[0], c[1], c[2], c[3]); } printf("\n"); }
        printf("  (spec: R=map(R), B = B_TO_B[round(b*3)] = 26,51,77,102 by column, A = A_TO_A[round(a)] = 128/191 by row)\n");
        glPixelTransferi(GL_MAP_COLOR, 0);
    }
    ctx_close();
    return 0;
}
