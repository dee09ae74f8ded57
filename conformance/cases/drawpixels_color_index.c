/* clause: GL 2.1 §3.6.4-3.6.5 glDrawPixels(GL_COLOR_INDEX) on an RGBA context: every index type through I_TO_R/G/B/A at index & (size-1), no shift/offset, no scale/bias; Mesa's contiguous unpack of index images (rows unpadded) and its interplay with clipping; docs/mesa-findings.md "Pixel path" §3 */
#include "pixel.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 48);
    px_ortho(); px_clear();
    GLfloat m[16];
    for (int i = 0; i < 16; i++) m[i] = i / 15.0f;
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 16, m);
    for (int i = 0; i < 8; i++) m[i] = 1 - i / 7.0f;
    glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 8, m);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 2, (GLfloat[]){0.2f, 0.8f});
    glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 4, (GLfloat[]){1, 0.5f, 0.75f, 0.25f});
    glPixelTransferi(GL_INDEX_SHIFT, 2); glPixelTransferi(GL_INDEX_OFFSET, 5);
    glPixelTransferf(GL_RED_SCALE, 0.5f); glPixelTransferf(GL_GREEN_BIAS, 0.25f);
    static const GLenum types[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT};
    static const char *names[] = {"UNSIGNED_BYTE", "BYTE", "UNSIGNED_SHORT", "SHORT", "UNSIGNED_INT", "INT", "FLOAT"};
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int t = 0; t < 7; t++) {
        unsigned char buf[16 * 4];
        for (int i = 0; i < 16; i++) {
            int v = i * 7 - 20 + t;
            switch (types[t]) {
            case GL_UNSIGNED_BYTE: case GL_BYTE: buf[i] = (unsigned char)v; break;
            case GL_UNSIGNED_SHORT: case GL_SHORT: { short s = (short)(v * 300); memcpy(buf + 2 * i, &s, 2); break; }
            case GL_UNSIGNED_INT: case GL_INT: { int s = v * 100003; memcpy(buf + 4 * i, &s, 4); break; }
            default: { float f = v + 0.7f; memcpy(buf + 4 * i, &f, 4); }
            }
        }
        glWindowPos2i(2 + t * 12, 2); glDrawPixels(4, 4, GL_COLOR_INDEX, types[t], buf);
        printf("%s", names[t]); px_err("");
        for (int k = 0; k < 4; k++) { char b[32]; snprintf(b, sizeof b, "  texel %d,%d", k, k); px_print_rgba(b, 2 + t * 12 + k, 2 + k); }
    }
    glPixelTransferi(GL_INDEX_SHIFT, 0); glPixelTransferi(GL_INDEX_OFFSET, 0);
    glPixelTransferf(GL_RED_SCALE, 1); glPixelTransferf(GL_GREEN_BIAS, 0);
    /* Row padding is ignored: 3 wide, alignment 4. */
    GLubyte seq[64]; for (int i = 0; i < 64; i++) seq[i] = (GLubyte)i;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glWindowPos2i(2, 12); glDrawPixels(3, 3, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, seq);
    px_dump("3x3 indices 0..8 at alignment 4", 2, 12, 3, 3, 0);
    /* Clipping by the scissor (zoom 1) moves the image start twice: only texels Mesa wrote are compared. */
    glEnable(GL_SCISSOR_TEST); glScissor(21, 0, 96, 48);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glWindowPos2i(20, 12); glDrawPixels(6, 6, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, seq);
    glDisable(GL_SCISSOR_TEST);
    printf("scissor-clipped at the left by 1:");
    for (int r = 0; r < 2; r++) for (int c = 1; c < 6; c++) { GLubyte p[4]; px_rgba(20 + c, 12 + r, p); printf(" %u", p[0]); }
    printf("\n");
    /* The rest of that image is memory Mesa never wrote: cleared before the image is compared. */
    glEnable(GL_SCISSOR_TEST); glScissor(20, 12, 6, 6); glClear(GL_COLOR_BUFFER_BIT); glDisable(GL_SCISSOR_TEST);
    /* A zoomed image is not clipped: plain contiguous unpack. */
    glPixelZoom(2, 2); glWindowPos2i(40, 12); glDrawPixels(4, 3, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, seq + 3); glPixelZoom(1, 1);
    px_dump("4x3 zoom 2", 40, 12, 8, 6, 0);
    px_err("draws");
    px_hash("window", GL_RGBA, 0, 0, 96, 48);
    return case_finish();
}
