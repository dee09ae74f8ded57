/* clause: GL 2.1 §3.6.4, §4.1.5 glDrawPixels(GL_STENCIL_INDEX) with every type: the index & 0xff written under the stencil write mask, no stencil/depth test, no shift/offset/map (Mesa), colour untouched; zoom and scissor; docs/mesa-findings.md "Pixel path" §3 */
#include "pixel.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 40);
    px_ortho(); px_clear();
    static const GLenum types[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT};
    static const char *names[] = {"UNSIGNED_BYTE", "BYTE", "UNSIGNED_SHORT", "SHORT", "UNSIGNED_INT", "INT", "FLOAT"};
    glPixelTransferi(GL_INDEX_SHIFT, 1); glPixelTransferi(GL_INDEX_OFFSET, 3);
    glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 2, (GLfloat[]){7, 9}); glPixelTransferi(GL_MAP_STENCIL, 1);
    glEnable(GL_STENCIL_TEST); glStencilFunc(GL_NEVER, 0, 0); glEnable(GL_DEPTH_TEST); glDepthFunc(GL_NEVER);
    for (int t = 0; t < 7; t++) {
        unsigned char buf[8 * 4 * 4];
        px_fill(buf, sizeof buf);
        if (types[t] == GL_FLOAT) { float *f = (float *)buf; for (int i = 0; i < 32; i++) f[i] = px_frand(-300, 300); }
        glWindowPos2i(2 + t * 9, 2);
        glDrawPixels(8, 4, GL_STENCIL_INDEX, types[t], buf);
        printf("%s", names[t]); px_err("");
        int sz = types[t] == GL_UNSIGNED_BYTE || types[t] == GL_BYTE ? 1 : types[t] == GL_UNSIGNED_SHORT || types[t] == GL_SHORT ? 2 : 4;
        for (int k = 0; k < 4; k++) {
            int c = 2 * k + 1, r = k;
            printf("  bytes");
            for (int b = 0; b < sz; b++) printf(" %02x", buf[(r * 8 + c) * sz + b]);
            printf(" -> %u\n", px_stencil(2 + t * 9 + c, 2 + r));
        }
    }
    glDisable(GL_STENCIL_TEST); glDisable(GL_DEPTH_TEST);
    px_print_rgba("colour untouched", 3, 3);
    GLubyte s8[16]; for (int i = 0; i < 16; i++) s8[i] = (GLubyte)(0x5a + i * 17);
    glStencilMask(0x0f); glWindowPos2i(2, 10); glDrawPixels(16, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s8); glStencilMask(0xff);
    printf("write mask 0x0f over 0:");
    for (int i = 0; i < 16; i += 3) printf(" %u", px_stencil(2 + i, 10));
    printf("\n");
    glPixelZoom(1.5f, -2); glEnable(GL_SCISSOR_TEST); glScissor(4, 0, 20, 40);
    glWindowPos2f(2.5f, 30); glDrawPixels(16, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s8);
    glDisable(GL_SCISSOR_TEST); glPixelZoom(1, 1);
    printf("zoom 1.5,-2 scissored:");
    for (int x = 0; x < 28; x += 2) printf(" %u", px_stencil(x, 29));
    printf(" / row 28: %u %u\n", px_stencil(6, 28), px_stencil(6, 27));
    px_hash("stencil", GL_STENCIL_INDEX, 0, 0, 64, 40);
    return case_finish();
}
