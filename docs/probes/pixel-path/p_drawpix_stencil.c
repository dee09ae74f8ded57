/* run: gcc -O1 -o p_drawpix_stencil p_drawpix_stencil.c -lOSMesa -lGLU -lGL -lm && LP_NUM_THREADS=0 timeout 20 ./p_drawpix_stencil > p_drawpix_stencil.out 2>&1
 * glDrawPixels(GL_STENCIL_INDEX, type): stored values, index shift/offset, S_TO_S map, masks, tests, zoom. */
#include "pp.h"
#define W 128
#define H 64
static uint32_t *zbuf(void) { GLint w, h, bpv; void *p; glFinish(); OSMesaGetDepthBuffer(g_ctx, &w, &h, &bpv, &p); return p; }
int main(void) {
    setvbuf(stdout, NULL, _IONBF, 0);
    ctx_open(W, H);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    /* stencil draws */
    {
        glClearStencil(0); glClear(GL_STENCIL_BUFFER_BIT);
        GLubyte s8[4] = {1, 0x7f, 0x80, 0xff}; GLushort s16[4] = {0x1234, 0x00ff, 0x0100, 0xffff};
        GLuint s32[4] = {0x12345678, 0xff, 0x100, 0xffffffff}; GLfloat sf[4] = {3.7f, -1.0f, 256.4f, 254.5f};
        GLbyte sb[4] = {-1, -128, 5, 127}; GLshort ss[4] = {-1, 300, 0x7fff, -300}; GLint si[4] = {-1, 1000, 0x7fffffff, -5};
        const void *data[] = {s8, s16, s32, sf, sb, ss, si}; GLenum ty[] = {GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT, GL_FLOAT, GL_BYTE, GL_SHORT, GL_INT};
        const char *tyn[] = {"UBYTE 1,7f,80,ff", "USHORT 1234,ff,100,ffff", "UINT 12345678,ff,100,ffffffff", "FLOAT 3.7,-1,256.4,254.5", "BYTE -1,-128,5,127", "SHORT -1,300,7fff,-300", "INT -1,1000,7fffffff,-5"};
        for (int i = 0; i < 7; i++) {
            glClear(GL_STENCIL_BUFFER_BIT); glWindowPos2i(0, 0); glDrawPixels(4, 1, GL_STENCIL_INDEX, ty[i], data[i]);
            GLenum e = err(); printf("STENCIL %-32s -> %02x %02x %02x %02x %s\n", tyn[i], rds(0, 0), rds(1, 0), rds(2, 0), rds(3, 0), en(e));
        }
        glClearStencil(0x30); glClear(GL_STENCIL_BUFFER_BIT); glStencilMask(0x0f); glWindowPos2i(0, 0);
        glDrawPixels(4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s8); glStencilMask(0xff);
        printf("STENCIL with mask 0x0f over 0x30: %02x %02x %02x %02x\n", rds(0, 0), rds(1, 0), rds(2, 0), rds(3, 0));
        glPixelTransferi(GL_INDEX_SHIFT, 1); glPixelTransferi(GL_INDEX_OFFSET, 3); glClearStencil(0); glClear(GL_STENCIL_BUFFER_BIT);
        glWindowPos2i(0, 0); glDrawPixels(4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s8);
        printf("STENCIL INDEX_SHIFT 1 OFFSET 3: %02x %02x %02x %02x\n", rds(0, 0), rds(1, 0), rds(2, 0), rds(3, 0));
        glPixelTransferi(GL_INDEX_SHIFT, -2); glPixelTransferi(GL_INDEX_OFFSET, 0); glClear(GL_STENCIL_BUFFER_BIT);
        glWindowPos2i(0, 0); glDrawPixels(4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s8);
        printf("STENCIL INDEX_SHIFT -2: %02x %02x %02x %02x\n", rds(0, 0), rds(1, 0), rds(2, 0), rds(3, 0));
        glPixelTransferi(GL_INDEX_SHIFT, 0);
        GLuint map[4] = {9, 8, 7, 6}; glPixelMapuiv(GL_PIXEL_MAP_S_TO_S, 4, map); glPixelTransferi(GL_MAP_STENCIL, 1);
        GLubyte idx[6] = {0, 1, 2, 3, 4, 7}; glClear(GL_STENCIL_BUFFER_BIT); glWindowPos2i(0, 0); glDrawPixels(6, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, idx);
        printf("STENCIL MAP_STENCIL S_TO_S {9,8,7,6}, indices 0,1,2,3,4,7: "); for (int x = 0; x < 6; x++) printf("%d ", rds(x, 0)); printf("\n");
        glPixelTransferi(GL_MAP_STENCIL, 0);
        /* stencil draw ignores stencil test/func? and colour/depth untouched? */
        glClearColor(0, 0, 1, 1); glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT); glClearDepth(0.5); glClear(GL_DEPTH_BUFFER_BIT);
        glEnable(GL_STENCIL_TEST); glStencilFunc(GL_NEVER, 0, 0xff); glStencilOp(GL_ZERO, GL_ZERO, GL_ZERO);
        glEnable(GL_DEPTH_TEST); glDepthFunc(GL_NEVER);
        glWindowPos3f(0, 0, 0.9f); glDrawPixels(4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s8);
        printf("STENCIL draw with stencil func NEVER + depth NEVER: stencil %02x %02x, colour %08x, depth %06x\n", rds(0, 0), rds(1, 0), rd32(0, 0), zbuf()[0] & 0xffffff);
        glDisable(GL_STENCIL_TEST); glDisable(GL_DEPTH_TEST); glDepthFunc(GL_LESS);
        glEnable(GL_SCISSOR_TEST); glScissor(1, 0, 2, 1); glClear(GL_STENCIL_BUFFER_BIT); glDisable(GL_SCISSOR_TEST); glClear(GL_STENCIL_BUFFER_BIT);
        glEnable(GL_SCISSOR_TEST); glWindowPos2i(0, 0); glDrawPixels(4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s8); glDisable(GL_SCISSOR_TEST);
        printf("STENCIL draw with scissor x 1..2: %02x %02x %02x %02x\n", rds(0, 0), rds(1, 0), rds(2, 0), rds(3, 0));
        glPixelZoom(2, 1); glClear(GL_STENCIL_BUFFER_BIT); glWindowPos2i(0, 0); glDrawPixels(4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s8); glPixelZoom(1, 1);
        printf("STENCIL draw zoom x2: "); for (int x = 0; x < 9; x++) printf("%02x ", rds(x, 0)); printf("\n");
    }
    ctx_close();
    return 0;
}
