/* clause: GL 2.1 §3.7 glBitmap placement: lower-left pixel floor(rp + 1e-4 - origin) in f32, bits bottom row first, clipped to the window; docs/mesa-findings.md "Pixel path" §2 */
#include "pixel.h"
static const GLubyte pat[] = {0xF0, 0x81, 0x80, 0x01, 0xAA, 0x55, 0xFF, 0x00, 0xC3, 0x3C, 0x12, 0x34};
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 48);
    px_ortho(); px_clear();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1); glColor3f(1, 1, 1);
    glRasterPos2f(10.3f, 5.7f); glBitmap(8, 3, 0, 0, 0, 0, pat);
    px_dump("8x3 at RasterPos(10.3,5.7)", 8, 4, 12, 6, 0);
    struct { float rx, ry, xo, yo; } cs[] = {{9.99995f, 5, 0, 0}, {9.9998f, 5, 0, 0}, {10, 5, 0.5f, 0}, {10, 5, -0.5f, 0},
        {10.5f, 5.5f, 0, 0}, {10, 5, 0.0001f, 0}, {10, 5, 0.00011f, 0}, {10, 5, 1.25f, -2.75f}, {3.2f, 7.9999f, 0, 0}};
    for (unsigned i = 0; i < sizeof cs / sizeof cs[0]; i++) {
        px_clear(); glRasterPos2f(cs[i].rx, cs[i].ry);
        glBitmap(1, 1, cs[i].xo, cs[i].yo, 0, 0, (const GLubyte *)"\x80");
        int fx = -1, fy = -1;
        for (int y = 0; y < 16; y++) for (int x = 0; x < 20; x++) if (px_u32(x, y)) { fx = x; fy = y; }
        printf("rp (%.7g,%.7g) orig (%.7g,%.7g) -> pixel (%d,%d)\n", cs[i].rx, cs[i].ry, cs[i].xo, cs[i].yo, fx, fy);
    }
    px_clear();
    glColor3f(1, 0.5f, 0);
    glWindowPos2i(-3, -2); glBitmap(8, 3, 0, 0, 0, 0, pat);
    glWindowPos2i(60, 46); glBitmap(8, 3, 0, 0, 0, 0, pat);
    glWindowPos2i(30, 20); glBitmap(16, 4, 8, 2, 0, 0, pat + 4);
    return case_finish();
}
