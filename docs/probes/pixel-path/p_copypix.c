/* run: gcc -O1 -ffp-contract=off -o p_copypix p_copypix.c -lOSMesa -lGL -lm && LP_NUM_THREADS=0 ./p_copypix 1000 > p_copypix.out 2>&1
 * glCopyPixels: blit path vs textured-quad path, overlap, scissor/colormask/depth/stencil state,
 * colour of DEPTH copies, and zoomed copies validated against pixel_model.h (pm_copypixels_setup). */
#include "pp.h"
#include "pixel_model.h"
#define FW 160
#define FH 120
static unsigned char fb0[FW * FH * 4], fb1[FW * FH * 4];
static uint32_t *zbuf(void) { GLint w, h, bpv; void *p; glFinish(); OSMesaGetDepthBuffer(g_ctx, &w, &h, &bpv, &p); return p; }
static float frand(float a, float b) { return a + (b - a) * (float)rand() / (float)RAND_MAX; }
static void fill_pattern(void) { /* unique pattern: (x+1, y+1, 0x80, 255) */
    static unsigned char im[FW * FH * 4];
    for (int y = 0; y < FH; y++) for (int x = 0; x < FW; x++) { unsigned char *p = im + (y * FW + x) * 4; p[0] = x + 1; p[1] = y + 1; p[2] = 0x80; p[3] = 255; }
    GLboolean dt = glIsEnabled(GL_DEPTH_TEST); glDisable(GL_DEPTH_TEST);
    glPixelZoom(1, 1); glWindowPos2i(0, 0); glDrawPixels(FW, FH, GL_RGBA, GL_UNSIGNED_BYTE, im);
    if (dt) glEnable(GL_DEPTH_TEST);
}
int main(int argc, char **argv) {
    int N = argc > 1 ? atoi(argv[1]) : 300;
    ctx_open(FW, FH);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1); glPixelStorei(GL_PACK_ALIGNMENT, 1);
    /* 1. overlap */
    for (int k = 0; k < 4; k++) {
        int dx[4] = {1, -1, 3, 0}, dy[4] = {0, 2, -3, 1};
        fill_pattern(); glReadPixels(0, 0, FW, FH, GL_RGBA, GL_UNSIGNED_BYTE, fb0);
        glWindowPos2i(20 + dx[k], 20 + dy[k]); glCopyPixels(20, 20, 40, 30, GL_COLOR);
        glReadPixels(0, 0, FW, FH, GL_RGBA, GL_UNSIGNED_BYTE, fb1);
        int bad = 0;
        for (int y = 0; y < FH; y++) for (int x = 0; x < FW; x++) {
            int sx = x - dx[k], sy = y - dy[k], in = x >= 20 + dx[k] && x < 60 + dx[k] && y >= 20 + dy[k] && y < 50 + dy[k];
            const unsigned char *want = in ? fb0 + (sy * FW + sx) * 4 : fb0 + (y * FW + x) * 4;
            if (memcmp(want, fb1 + (y * FW + x) * 4, 4)) bad++;
        }
        printf("1. overlapping copy 40x30 from (20,20) shifted by (%d,%d): %d pixels differ from copy-of-source semantics\n", dx[k], dy[k], bad);
    }
    /* 2. state on the blit path (zoom 1, non-overlapping) vs quad path (zoom 2) */
    {
        fill_pattern();
        glEnable(GL_SCISSOR_TEST); glScissor(100, 0, 5, FH);
        glWindowPos2i(98, 60); glCopyPixels(0, 0, 10, 4, GL_COLOR); glDisable(GL_SCISSOR_TEST);
        printf("2a. scissor x 100..104, copy 10 px to x 98..107 (blit path): written x =");
        for (int x = 96; x < 110; x++) { unsigned char c[4]; rd(x, 60, c); if (c[1] == 1) printf(" %d", x); } printf("\n");
        fill_pattern(); glColorMask(1, 0, 1, 1);
        glWindowPos2i(100, 60); glCopyPixels(0, 0, 4, 4, GL_COLOR); glColorMask(1, 1, 1, 1);
        { unsigned char c[4]; rd(101, 61, c); printf("2b. colormask (1,0,1,1), blit path: pixel (101,61) = (%d,%d,%d,%d) (src (2,2,128,255), dst before (102,62,128,255))\n", c[0], c[1], c[2], c[3]); }
        fill_pattern(); glColorMask(1, 0, 1, 1); glPixelZoom(2, 2);
        glWindowPos2i(100, 60); glCopyPixels(0, 0, 4, 4, GL_COLOR); glColorMask(1, 1, 1, 1); glPixelZoom(1, 1);
        { unsigned char c[4]; rd(101, 61, c); printf("    colormask, quad path (zoom 2): pixel (101,61) = (%d,%d,%d,%d)\n", c[0], c[1], c[2], c[3]); }
        /* depth copies */
        float z[4] = {0.25f, 0.25f, 0.25f, 0.25f};
        glClearDepth(0.5); glClear(GL_DEPTH_BUFFER_BIT); glEnable(GL_DEPTH_TEST); glDepthFunc(GL_ALWAYS);
        glWindowPos2i(0, 0); glDrawPixels(2, 2, GL_DEPTH_COMPONENT, GL_FLOAT, z);
        fill_pattern();
        glDepthFunc(GL_NEVER); glDepthMask(GL_FALSE); glColor4f(0.2f, 0.4f, 0.6f, 0.8f); glWindowPos2i(50, 50); glColor4f(1, 0, 0, 1);
        glCopyPixels(0, 0, 2, 2, GL_DEPTH);
        printf("2c. CopyPixels(DEPTH) z .25 -> (50,50) with depth func NEVER + mask FALSE (zoom 1): dst depth %06x, colour %08x\n", zbuf()[50 * FW + 50] & 0xffffff, rd32(50, 50));
        glPixelZoom(2, 2); glWindowPos2i(60, 50); glColor4f(0, 1, 0, 1); glCopyPixels(0, 0, 2, 2, GL_DEPTH);
        printf("    same with zoom 2 (quad path): dst depth %06x colour %08x\n", zbuf()[50 * FW + 60] & 0xffffff, rd32(60, 50));
        glDepthFunc(GL_ALWAYS); glDepthMask(GL_TRUE); glColor4f(0.2f, 0.4f, 0.6f, 0.8f); glWindowPos2i(70, 50); glColor4f(0, 0, 1, 1);
        glCopyPixels(0, 0, 2, 2, GL_DEPTH);
        printf("    zoom 2, func ALWAYS: dst depth %06x, colour %08x (raster colour was .2,.4,.6,.8; current colour blue)\n", zbuf()[50 * FW + 70] & 0xffffff, rd32(70, 50));
        glPixelZoom(1, 1); glDepthFunc(GL_LESS); glDisable(GL_DEPTH_TEST);
        glWindowPos2i(80, 50); glCopyPixels(0, 0, 2, 2, GL_DEPTH); printf("    depth test disabled, zoom 1: dst depth %06x\n", zbuf()[50 * FW + 80] & 0xffffff);
        glPixelZoom(2, 2); glWindowPos2i(90, 50); glCopyPixels(0, 0, 2, 2, GL_DEPTH); glPixelZoom(1, 1);
        printf("    depth test disabled, zoom 2: dst depth %06x\n", zbuf()[50 * FW + 90] & 0xffffff);
        /* stencil copies */
        GLubyte s[4] = {0x5a, 0x5a, 0x5a, 0x5a}; glClearStencil(0); glClear(GL_STENCIL_BUFFER_BIT);
        glWindowPos2i(0, 0); glDrawPixels(2, 2, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
        glStencilMask(0x0f); glEnable(GL_STENCIL_TEST); glStencilFunc(GL_NEVER, 0, 0xff);
        glWindowPos2i(50, 50); glCopyPixels(0, 0, 2, 2, GL_STENCIL);
        glPixelZoom(2, 2); glWindowPos2i(60, 50); glCopyPixels(0, 0, 2, 2, GL_STENCIL); glPixelZoom(1, 1);
        glStencilMask(0xff); glDisable(GL_STENCIL_TEST);
        printf("2d. CopyPixels(STENCIL) 0x5a with writemask 0x0f, stencil func NEVER: zoom 1 (blit) -> %02x, zoom 2 (quad) -> %02x\n", rds(50, 50), rds(60, 50));
        glPixelTransferi(GL_INDEX_OFFSET, 1); glWindowPos2i(52, 50); glCopyPixels(0, 0, 1, 1, GL_STENCIL); glPixelTransferi(GL_INDEX_OFFSET, 0);
        printf("    INDEX_OFFSET 1 on stencil copy (zoom 1): %02x\n", rds(52, 50));
        glPixelTransferf(GL_DEPTH_BIAS, 0.25f); glEnable(GL_DEPTH_TEST); glDepthFunc(GL_ALWAYS); glWindowPos2i(54, 50); glCopyPixels(0, 0, 1, 1, GL_DEPTH);
        glPixelTransferf(GL_DEPTH_BIAS, 0); glDisable(GL_DEPTH_TEST);
        printf("    DEPTH_BIAS .25 on depth copy (zoom 1, ALWAYS): %06x\n", zbuf()[50 * FW + 54] & 0xffffff);
        /* colour copy: depth written = raster z? */
        glEnable(GL_DEPTH_TEST); glDepthFunc(GL_ALWAYS); glWindowPos3f(40, 40, 0.75f); glCopyPixels(0, 0, 1, 1, GL_COLOR); glDisable(GL_DEPTH_TEST);
        printf("2e. colour copy with depth test ALWAYS at raster z .75: depth %06x (rne(.75*16777215)=%06x)\n", zbuf()[40 * FW + 40] & 0xffffff, (unsigned)lrintf(0.75f * 16777215.0f));
        glRasterPos2f(-100, -100); fill_pattern(); glReadPixels(0, 0, FW, FH, GL_RGBA, GL_UNSIGNED_BYTE, fb0);
        glRasterPos2f(-100, -100); glCopyPixels(0, 0, 10, 10, GL_COLOR); glReadPixels(0, 0, FW, FH, GL_RGBA, GL_UNSIGNED_BYTE, fb1);
        printf("2f. invalid raster pos: framebuffer %s, err %s\n", memcmp(fb0, fb1, sizeof fb0) ? "CHANGED" : "unchanged", en(err()));
        fill_pattern(); glWindowPos2i(100, 100); glCopyPixels(150, 110, 20, 20, GL_COLOR);
        printf("2g. source partly outside window (150..169 x 110..129) to (100,100), zoom 1: (100,100)=%08x (109,109)=%08x (110,100)=%08x (100,110)=%08x\n", rd32(100, 100), rd32(109, 109), rd32(110, 100), rd32(100, 110));
    }
    /* 3. zoomed copies vs model */
    {
        srand(17);
        int exact = 0, badpx = 0;
        for (int k = 0; k < N; k++) {
            int w = 1 + rand() % 20, h = 1 + rand() % 20;
            int sx = rand() % (FW - w), sy = rand() % (FH - h);
            float zx = (rand() % 2 ? 1 : -1) * (rand() % 3 ? (float)(1 + rand() % 16) / 4 : frand(0.2f, 3)), zy = (rand() % 2 ? 1 : -1) * (rand() % 3 ? (float)(1 + rand() % 16) / 4 : frand(0.2f, 3));
            float rx = rand() % 2 ? (float)(rand() % FW) + 0.5f : frand(0, FW), ry = rand() % 2 ? (float)(rand() % FH) : frand(0, FH);
            fill_pattern(); glReadPixels(0, 0, FW, FH, GL_RGBA, GL_UNSIGNED_BYTE, fb0);
            glPixelZoom(zx, zy); glWindowPos2f(rx, ry); glCopyPixels(sx, sy, w, h, GL_COLOR); glPixelZoom(1, 1);
            glReadPixels(0, 0, FW, FH, GL_RGBA, GL_UNSIGNED_BYTE, fb1);
            PmDraw D; pm_copypixels_setup(&D, FW, FH, rx, ry, w, h, zx, zy);
            int ok = 1;
            for (int y = 0; y < FH; y++) for (int x = 0; x < FW; x++) {
                int col, row; const unsigned char *want;
                if (pm_drawpixels_pixel(&D, x, y, &col, &row)) want = fb0 + ((sy + ((zx == 1 && zy == 1) ? row : h - 1 - row)) * FW + sx + col) * 4;
                else want = fb0 + (y * FW + x) * 4;
                if (memcmp(want, fb1 + (y * FW + x) * 4, 4)) { if (ok) printf("   mismatch case %d: src (%d,%d) %dx%d rp (%.9g,%.9g) zoom (%.9g,%.9g) first px (%d,%d)\n", k, sx, sy, w, h, rx, ry, zx, zy, x, y); ok = 0; badpx++; }
            }
            exact += ok;
        }
        printf("3. zoomed glCopyPixels (random size/zoom/raster pos, dst may be clipped): %d cases, %d bit-exact vs model, %d pixels differ\n", N, exact, badpx);
    }
    ctx_close();
    return 0;
}
