/* clause: GL 2.1 §4.3.2 glReadPixels under the pack state: PACK_ROW_LENGTH, SKIP_ROWS, SKIP_PIXELS, ALIGNMENT 1/2/4/8, SWAP_BYTES for 2- and 4-byte types and packed types; bytes outside the addressed pixels stay untouched; docs/mesa-findings.md "Pixel path" §5 */
#include "pixel.h"
static unsigned char fb[32 * 16 * 4], buf[8192];
static void rd(const char *what, int x, int y, int w, int h, GLenum f, GLenum t) {
    memset(buf, 0xab, sizeof buf);
    glReadPixels(x, y, w, h, f, t, buf);
    GLenum e = glGetError();
    size_t last = sizeof buf; while (last > 0 && buf[last - 1] == 0xab) last--;
    printf("%-40s %s fnv %08x last written byte %zu\n", what, px_err_name(e), px_fnv(buf, sizeof buf), last);
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 16);
    px_fill(fb, sizeof fb);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glWindowPos2i(0, 0); glDrawPixels(32, 16, GL_RGBA, GL_UNSIGNED_BYTE, fb);
    for (int a = 1; a <= 8; a *= 2) {
        glPixelStorei(GL_PACK_ALIGNMENT, a);
        char b[64];
        snprintf(b, sizeof b, "RGB ubyte 5x3 alignment %d", a); rd(b, 1, 1, 5, 3, GL_RGB, GL_UNSIGNED_BYTE);
        snprintf(b, sizeof b, "LUMINANCE ushort 3x3 alignment %d", a); rd(b, 1, 1, 3, 3, GL_LUMINANCE, GL_UNSIGNED_SHORT);
        snprintf(b, sizeof b, "RGB 5_6_5 3x3 alignment %d", a); rd(b, 1, 1, 3, 3, GL_RGB, GL_UNSIGNED_SHORT_5_6_5);
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 11); rd("RGBA 6x5 row length 11", 2, 2, 6, 5, GL_RGBA, GL_UNSIGNED_BYTE);
    glPixelStorei(GL_PACK_SKIP_ROWS, 3); rd("+ skip rows 3", 2, 2, 6, 5, GL_RGBA, GL_UNSIGNED_BYTE);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 4); rd("+ skip pixels 4", 2, 2, 6, 5, GL_RGBA, GL_UNSIGNED_BYTE);
    rd("+ BGR float", 2, 2, 6, 5, GL_BGR, GL_FLOAT);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0); rd("row length 0, skips 3/4", 2, 2, 6, 5, GL_RGBA, GL_UNSIGNED_BYTE);
    glPixelStorei(GL_PACK_ROW_LENGTH, 3); rd("row length 3 < width 6", 2, 2, 6, 5, GL_RGBA, GL_UNSIGNED_BYTE);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0); glPixelStorei(GL_PACK_SKIP_ROWS, 0); glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_SWAP_BYTES, 1);
    rd("swap RGBA ushort", 0, 0, 8, 4, GL_RGBA, GL_UNSIGNED_SHORT); rd("swap RGB int", 0, 0, 8, 4, GL_RGB, GL_INT);
    rd("swap LUMINANCE float", 0, 0, 8, 4, GL_LUMINANCE, GL_FLOAT); rd("swap RGBA half", 0, 0, 8, 4, GL_RGBA, 0x140B);
    rd("swap 5_6_5", 0, 0, 8, 4, GL_RGB, GL_UNSIGNED_SHORT_5_6_5); rd("swap 8_8_8_8", 0, 0, 8, 4, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8);
    rd("swap ubyte (no effect)", 0, 0, 8, 4, GL_RGBA, GL_UNSIGNED_BYTE); rd("swap depth uint", 0, 0, 8, 4, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT);
    rd("swap stencil ushort", 0, 0, 8, 4, GL_STENCIL_INDEX, GL_UNSIGNED_SHORT); rd("swap 24_8", 0, 0, 8, 4, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8);
    glPixelStorei(GL_PACK_SWAP_BYTES, 0);
    glPixelStorei(GL_PACK_LSB_FIRST, 1); rd("LSB_FIRST ubyte (no effect)", 0, 0, 8, 4, GL_RGBA, GL_UNSIGNED_BYTE); glPixelStorei(GL_PACK_LSB_FIRST, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 8); glPixelStorei(GL_PACK_ROW_LENGTH, 7); glPixelStorei(GL_PACK_SKIP_PIXELS, 2); glPixelStorei(GL_PACK_SKIP_ROWS, 1);
    rd("all at once: LUMINANCE_ALPHA short", 3, 3, 5, 4, GL_LUMINANCE_ALPHA, GL_SHORT);
    glPixelStorei(GL_PACK_SKIP_IMAGES, 5); glPixelStorei(GL_PACK_IMAGE_HEIGHT, 3);
    rd("SKIP_IMAGES/IMAGE_HEIGHT (2D: ignored)", 3, 3, 5, 4, GL_LUMINANCE_ALPHA, GL_SHORT);
    return case_finish();
}
