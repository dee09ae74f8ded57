/* clause: GL 2.1 §3.6.5 glDrawPixels colour transfer: GL_*_SCALE/BIAS per component (llvmpipe's fragment-shader transfer, clamped at the fragment), with float images beyond [0,1], luminance and alpha formats; docs/mesa-findings.md "Pixel path" §4 */
#include "pixel.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 48);
    px_ortho(); px_clear();
    GLubyte ub[6 * 6 * 4]; px_fill(ub, sizeof ub);
    GLfloat fl[6 * 6 * 4]; for (int i = 0; i < 144; i++) fl[i] = px_frand(-0.5f, 1.5f);
    struct { float s[4], b[4]; } sb[] = {
        {{1, 1, 1, 1}, {0, 0, 0, 0}}, {{0.5f, 2, 1, 1}, {0, 0, 0.25f, 0}}, {{1, 1, 1, 0.5f}, {0, -0.25f, 0, 0.5f}},
        {{-1, 1, 1, 1}, {1, 0, 0, 0}}, {{0.3f, 0.59f, 0.11f, 1}, {0.1f, 0.1f, 0.1f, 0}}, {{3, 3, 3, 3}, {-1, -1, -1, -1}},
    };
    for (int k = 0; k < 6; k++) {
        glPixelTransferf(GL_RED_SCALE, sb[k].s[0]); glPixelTransferf(GL_GREEN_SCALE, sb[k].s[1]);
        glPixelTransferf(GL_BLUE_SCALE, sb[k].s[2]); glPixelTransferf(GL_ALPHA_SCALE, sb[k].s[3]);
        glPixelTransferf(GL_RED_BIAS, sb[k].b[0]); glPixelTransferf(GL_GREEN_BIAS, sb[k].b[1]);
        glPixelTransferf(GL_BLUE_BIAS, sb[k].b[2]); glPixelTransferf(GL_ALPHA_BIAS, sb[k].b[3]);
        int x = 2 + k * 15;
        glWindowPos2i(x, 2); glDrawPixels(6, 6, GL_RGBA, GL_UNSIGNED_BYTE, ub);
        glWindowPos2i(x, 10); glDrawPixels(6, 6, GL_RGBA, GL_FLOAT, fl);
        glWindowPos2i(x, 18); glDrawPixels(6, 6, GL_LUMINANCE, GL_UNSIGNED_BYTE, ub);
        glWindowPos2i(x, 26); glDrawPixels(6, 6, GL_ALPHA, GL_FLOAT, fl);
        glWindowPos2i(x, 34); glDrawPixels(6, 6, GL_LUMINANCE_ALPHA, GL_FLOAT, fl);
        glWindowPos2i(x + 7, 2); glDrawPixels(6, 6, GL_BGR, GL_UNSIGNED_BYTE, ub);
        printf("scale %g %g %g %g bias %g %g %g %g\n", sb[k].s[0], sb[k].s[1], sb[k].s[2], sb[k].s[3], sb[k].b[0], sb[k].b[1], sb[k].b[2], sb[k].b[3]);
        px_print_rgba("  RGBA ubyte", x + 2, 4); px_print_rgba("  RGBA float", x + 3, 13);
        px_print_rgba("  LUMINANCE", x + 1, 19); px_print_rgba("  ALPHA float", x + 4, 30);
        px_print_rgba("  LUMINANCE_ALPHA float", x + 5, 35);
    }
    px_err("draws");
    px_hash("window", GL_RGBA, 0, 0, 96, 48);
    return case_finish();
}
