/* clause: GL 2.1 §3.6.1, §3.6.4 glDrawPixels under the unpack state: GL_UNPACK_ROW_LENGTH, SKIP_ROWS, SKIP_PIXELS, ALIGNMENT 1/2/4/8 (row padding), SWAP_BYTES for 2- and 4-byte types, LSB_FIRST for GL_BITMAP, and Mesa's contiguous unpack of GL_COLOR_INDEX images; docs/mesa-findings.md "Pixel path" §3 */
#include "pixel.h"
static unsigned char src[4096];
static void draw(int x, int y, int w, int h, GLenum f, GLenum t, const char *what) {
    glRasterPos2i(x, y); glDrawPixels(w, h, f, t, src); px_err(what);
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 64);
    px_ortho(); px_clear();
    px_fill(src, sizeof src);
    for (int a = 1; a <= 8; a *= 2) {
        glPixelStorei(GL_UNPACK_ALIGNMENT, a);
        char b[64]; snprintf(b, sizeof b, "RGB ubyte 5x4 alignment %d", a);
        draw(2 + (a == 1 ? 0 : a == 2 ? 1 : a == 4 ? 2 : 3) * 8, 2, 5, 4, GL_RGB, GL_UNSIGNED_BYTE, b);
        snprintf(b, sizeof b, "LUMINANCE ushort 3x4 alignment %d", a);
        draw(36 + (a == 1 ? 0 : a == 2 ? 1 : a == 4 ? 2 : 3) * 6, 2, 3, 4, GL_LUMINANCE, GL_UNSIGNED_SHORT, b);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 11); draw(2, 10, 6, 5, GL_RGBA, GL_UNSIGNED_BYTE, "row length 11");
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 3); draw(10, 10, 6, 5, GL_RGBA, GL_UNSIGNED_BYTE, "row length 11 skip rows 3");
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 4); draw(18, 10, 6, 5, GL_RGBA, GL_UNSIGNED_BYTE, "+ skip pixels 4");
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0); draw(26, 10, 6, 5, GL_RGBA, GL_UNSIGNED_BYTE, "row length 0 skips 3,4");
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0); glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8); glPixelStorei(GL_UNPACK_ROW_LENGTH, 3);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1); draw(34, 10, 2, 5, GL_BGR, GL_UNSIGNED_BYTE, "BGR row 3 skip 1 align 8");
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0); glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0); glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int s = 0; s < 2; s++) {
        glPixelStorei(GL_UNPACK_SWAP_BYTES, s);
        int y = 20 + s * 8;
        draw(2, y, 5, 5, GL_RGBA, GL_UNSIGNED_SHORT, s ? "swap ushort" : "ushort");
        draw(10, y, 5, 5, GL_RGBA, GL_SHORT, s ? "swap short" : "short");
        draw(18, y, 5, 5, GL_RGB, GL_UNSIGNED_INT, s ? "swap uint" : "uint");
        draw(26, y, 5, 5, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, s ? "swap 5_6_5" : "5_6_5");
        draw(34, y, 5, 5, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, s ? "swap 8_8_8_8" : "8_8_8_8");
        draw(42, y, 5, 5, GL_RGBA, GL_UNSIGNED_BYTE, s ? "swap ubyte (no effect)" : "ubyte");
        draw(50, y, 5, 5, 0x8000, GL_UNSIGNED_SHORT_4_4_4_4, s ? "swap ABGR 4444" : "ABGR 4444");
    }
    glPixelStorei(GL_UNPACK_SWAP_BYTES, 0);
    float fl[4 * 16];
    for (int i = 0; i < 64; i++) fl[i] = px_frand(0, 1);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, 1);
    unsigned char sw[256];
    for (int i = 0; i < 64; i++) { unsigned char *q = (unsigned char *)&fl[i]; sw[4 * i] = q[3]; sw[4 * i + 1] = q[2]; sw[4 * i + 2] = q[1]; sw[4 * i + 3] = q[0]; }
    glRasterPos2i(58, 20); glDrawPixels(4, 4, GL_RGBA, GL_FLOAT, sw); px_err("swap float (pre-swapped data)");
    glPixelStorei(GL_UNPACK_SWAP_BYTES, 0);
    glRasterPos2i(64, 20); glDrawPixels(4, 4, GL_RGBA, GL_FLOAT, fl); px_err("float");
    printf("swapped float equals plain: %d\n", px_u32(59, 21) == px_u32(65, 21) && px_u32(61, 23) == px_u32(67, 23));
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 1, (GLfloat[]){1}); glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 2, (GLfloat[]){0, 1});
    glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 1, (GLfloat[]){1}); glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 1, (GLfloat[]){1});
    /* Mesa unpacks GL_COLOR_INDEX images as one run of width*height indices, then reads that
     * run under the unpack state again (docs/mesa-findings.md "Pixel path" §3): only
     * unskipped images with no ROW_LENGTH are defined; rows are then not padded. */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    for (int l = 0; l < 2; l++) {
        glPixelStorei(GL_UNPACK_LSB_FIRST, l);
        draw(2 + l * 20, 40, 13, 6, GL_COLOR_INDEX, GL_BITMAP, l ? "COLOR_INDEX/BITMAP 13 wide lsb first" : "COLOR_INDEX/BITMAP 13 wide");
    }
    glPixelStorei(GL_UNPACK_LSB_FIRST, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    draw(42, 40, 3, 6, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, "COLOR_INDEX/UNSIGNED_BYTE 3 wide alignment 4");
    px_dump("index images (0 -> magenta, 1 -> white)", 0, 38, 48, 10, 0);
    px_hash("window", GL_RGBA, 0, 0, 96, 64);
    return case_finish();
}
