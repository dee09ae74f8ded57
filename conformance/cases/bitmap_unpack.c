/* clause: GL 2.1 §3.6.4, §3.7 GL_BITMAP unpacking: UNPACK_ALIGNMENT, LSB_FIRST, ROW_LENGTH, SKIP_PIXELS, SKIP_ROWS; SWAP_BYTES has no effect; docs/mesa-findings.md "Pixel path" §2 */
#include "pixel.h"
static const GLubyte pat[] = {0xF0, 0x81, 0x80, 0x01, 0xAA, 0x55, 0xFF, 0x00, 0xC3, 0x3C, 0x12, 0x34, 0x56, 0x78, 0x9A, 0xBC, 0xDE, 0xF1};
static void reset(void) {
    glPixelStorei(GL_UNPACK_SWAP_BYTES, 0); glPixelStorei(GL_UNPACK_LSB_FIRST, 0); glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0); glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0); glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
}
static int col = 0;
static void draw(const char *what, int w, int h) {
    glWindowPos2i(2 + 11 * (col % 5), 2 + 10 * (col / 5)); col++;
    glBitmap(w, h, 0, 0, 0, 0, pat);
    printf("%s\n", what);
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 48);
    px_clear(); glColor3f(1, 1, 1);
    draw("ALIGNMENT 4, 5x4", 5, 4);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2); draw("ALIGNMENT 2, 5x4", 5, 4);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1); draw("ALIGNMENT 1, 8x3", 8, 3);
    glPixelStorei(GL_UNPACK_LSB_FIRST, 1); draw("LSB_FIRST, 8x3", 8, 3); reset();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1); glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3); draw("SKIP_PIXELS 3", 8, 3);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0); glPixelStorei(GL_UNPACK_SKIP_ROWS, 2); draw("SKIP_ROWS 2", 8, 3);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0); glPixelStorei(GL_UNPACK_ROW_LENGTH, 16); draw("ROW_LENGTH 16", 8, 3);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 12); glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2); glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    glPixelStorei(GL_UNPACK_LSB_FIRST, 1); draw("ROW_LENGTH 12 SKIP 2,1 LSB_FIRST 9x3", 9, 3);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8); draw("same with ALIGNMENT 8, 9x2", 9, 2);
    reset(); glPixelStorei(GL_UNPACK_SWAP_BYTES, 1); glPixelStorei(GL_UNPACK_ALIGNMENT, 1); draw("SWAP_BYTES 16x2", 16, 2);
    reset(); draw("defaults 10x5", 10, 5);
    glPixelStoref(GL_UNPACK_SKIP_PIXELS, 4.5f); draw("SKIP_PIXELS 4.5 -> 5", 7, 4);
    return case_finish();
}
