/* clause: GL 2.1 §3.7 300 random glBitmap calls: sizes up to 40x40, fractional origins and moves, raster positions partly outside, unpack state (LSB_FIRST, SKIP_*, ROW_LENGTH, ALIGNMENT), colours and a little fragment state, the whole window checked as one image plus the final raster position; docs/mesa-findings.md "Pixel path" §2 */
#include "pixel.h"
static GLubyte bits[64 * 64];
int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 72);
    px_ortho(); px_clear();
    for (int it = 0; it < 300; it++) {
        px_fill(bits, sizeof bits);
        int w = px_rand() % 41, h = px_rand() % 41;
        glPixelStorei(GL_UNPACK_LSB_FIRST, px_rand() & 1);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1 << (px_rand() % 4));
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, px_rand() % 3 ? 0 : (int)(px_rand() % 11));
        glPixelStorei(GL_UNPACK_SKIP_ROWS, px_rand() % 3 ? 0 : (int)(px_rand() % 5));
        glPixelStorei(GL_UNPACK_ROW_LENGTH, px_rand() % 3 ? 0 : w + (int)(px_rand() % 9));
        glColor4f(px_frand(0, 1), px_frand(0, 1), px_frand(0, 1), px_frand(0, 1));
        if (px_rand() % 3 == 0) glRasterPos2f(px_frand(-5, 100), px_frand(-5, 75));
        else if (px_rand() % 2) glWindowPos2f(px_frand(-20, 100), px_frand(-20, 80));
        int st = px_rand() % 8;
        if (st == 1) { glEnable(GL_BLEND); glBlendFunc(GL_SRC_ALPHA, GL_ONE); }
        if (st == 2) glColorMask(1, 0, 1, 1);
        glBitmap(w, h, px_frand(-4, 8), px_frand(-4, 8), px_frand(-6, 12), px_frand(-3, 5), bits);
        glDisable(GL_BLEND); glColorMask(1, 1, 1, 1);
        if (it % 50 == 49) { char b[32]; snprintf(b, sizeof b, "after %d bitmaps", it + 1); px_print_raster(b); px_hash("  window", GL_RGBA, 0, 0, 96, 72); }
    }
    px_err("bitmaps");
    return case_finish();
}
