/* clause: GLU 1.3 §3.1 gluScaleImage through fixedgl's pixel store state: GLU reads GL_UNPACK_* and GL_PACK_* with glGetIntegerv and resamples ubyte, ushort, float and packed images up and down; the results, and drawn with glDrawPixels; docs/mesa-findings.md "Pixel path" §6 */
#include "pixel.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 64);
    px_ortho(); px_clear();
    static GLubyte src[13 * 9 * 4], dst[40 * 30 * 4 * 4];
    px_fill(src, sizeof src);
    struct { GLenum f, t; int inw, inh, outw, outh; int bpp; const char *n; } c[] = {
        {GL_RGBA, GL_UNSIGNED_BYTE, 13, 9, 32, 24, 4, "RGBA ubyte 13x9 -> 32x24"},
        {GL_RGBA, GL_UNSIGNED_BYTE, 13, 9, 5, 4, 4, "RGBA ubyte 13x9 -> 5x4"},
        {GL_RGB, GL_UNSIGNED_BYTE, 13, 9, 16, 16, 3, "RGB ubyte 13x9 -> 16x16"},
        {GL_LUMINANCE, GL_UNSIGNED_SHORT, 13, 9, 7, 20, 2, "LUMINANCE ushort -> 7x20"},
        {GL_LUMINANCE_ALPHA, GL_FLOAT, 6, 9, 12, 3, 8, "LUMINANCE_ALPHA float -> 12x3"},
        {GL_RGB, GL_UNSIGNED_SHORT_5_6_5, 13, 9, 26, 18, 2, "5_6_5 -> 26x18"},
        {GL_RGBA, GL_UNSIGNED_INT_8_8_8_8_REV, 13, 9, 8, 8, 4, "8_8_8_8_REV -> 8x8"},
        {GL_RGBA, GL_BYTE, 13, 9, 20, 11, 4, "RGBA byte -> 20x11"},
    };
    for (int k = 0; k < 8; k++) {
        memset(dst, 0xab, sizeof dst);
        GLint r = gluScaleImage(c[k].f, c[k].inw, c[k].inh, c[k].t, src, c[k].outw, c[k].outh, c[k].t, dst);
        printf("%-32s returns %d fnv %08x\n", c[k].n, r, px_fnv(dst, (size_t)c[k].outw * c[k].outh * c[k].bpp + 16));
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1); glPixelStorei(GL_PACK_ALIGNMENT, 8); glPixelStorei(GL_UNPACK_ROW_LENGTH, 14);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1); glPixelStorei(GL_PACK_SKIP_ROWS, 2); glPixelStorei(GL_PACK_ROW_LENGTH, 40);
    memset(dst, 0xab, sizeof dst);
    GLint r = gluScaleImage(GL_RGB, 13, 8, GL_UNSIGNED_BYTE, src, 25, 17, GL_UNSIGNED_BYTE, dst);
    printf("under a pack/unpack state: returns %d fnv %08x\n", r, px_fnv(dst, 40 * 20 * 3 + 64));
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0); glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0); glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0); glPixelStorei(GL_PACK_ALIGNMENT, 4); glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    printf("bad format: %d, bad type: %d, negative size: %d\n", gluScaleImage(0x1234, 2, 2, GL_UNSIGNED_BYTE, src, 2, 2, GL_UNSIGNED_BYTE, dst),
           gluScaleImage(GL_RGBA, 2, 2, 0x1234, src, 2, 2, GL_UNSIGNED_BYTE, dst), gluScaleImage(GL_RGBA, -2, 2, GL_UNSIGNED_BYTE, src, 2, 2, GL_UNSIGNED_BYTE, dst));
    gluScaleImage(GL_RGBA, 13, 9, GL_UNSIGNED_BYTE, src, 60, 40, GL_UNSIGNED_BYTE, dst);
    glWindowPos2i(2, 2); glDrawPixels(60, 40, GL_RGBA, GL_UNSIGNED_BYTE, dst);
    glPixelZoom(2, 2); glWindowPos2i(64, 40); glDrawPixels(13, 9, GL_RGBA, GL_UNSIGNED_BYTE, src); glPixelZoom(1, 1);
    px_err("gl errors");
    return case_finish();
}
