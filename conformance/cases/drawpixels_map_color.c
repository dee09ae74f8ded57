/* clause: GL 2.1 §3.6.5 glDrawPixels with GL_MAP_COLOR: R_TO_R and G_TO_G looked up at floor(c*256) of llvmpipe's 256-entry 8-bit map texture, B and A as the texel the (b, a) pair addresses in the image (Mesa's two-channel lookup); maps of sizes 1..256, after scale/bias; docs/mesa-findings.md "Pixel path" §4 */
#include "pixel.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 48);
    px_ortho(); px_clear();
    GLubyte ub[8 * 8 * 4]; px_fill(ub, sizeof ub);
    int sizes[] = {1, 2, 3, 16, 100, 256};
    glPixelTransferi(GL_MAP_COLOR, 1);
    for (int k = 0; k < 6; k++) {
        GLfloat m[256];
        int n = sizes[k];
        for (int i = 0; i < n; i++) m[i] = n == 1 ? 0.6f : 1.0f - (float)i / (n - 1) * 0.9f;
        glPixelMapfv(GL_PIXEL_MAP_R_TO_R, n, m);
        for (int i = 0; i < n; i++) m[i] = n == 1 ? 0.3f : (float)((i * 37) % n) / n;
        glPixelMapfv(GL_PIXEL_MAP_G_TO_G, n, m);
        glPixelMapfv(GL_PIXEL_MAP_B_TO_B, n, m);
        glPixelMapfv(GL_PIXEL_MAP_A_TO_A, n, m);
        int x = 2 + k * 15;
        glWindowPos2i(x, 2); glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, ub);
        glPixelTransferf(GL_RED_SCALE, 0.5f); glPixelTransferf(GL_GREEN_BIAS, 0.3f);
        glWindowPos2i(x, 14); glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, ub);
        glPixelTransferf(GL_RED_SCALE, 1); glPixelTransferf(GL_GREEN_BIAS, 0);
        glWindowPos2i(x, 26); glDrawPixels(8, 8, GL_LUMINANCE, GL_UNSIGNED_BYTE, ub);
        printf("maps of size %d\n", n);
        for (int j = 0; j < 3; j++) { char b[32]; snprintf(b, sizeof b, "  RGBA texel %d,%d", j * 3, j * 2); px_print_rgba(b, x + j * 3, 2 + j * 2); }
        px_print_rgba("  after RED_SCALE .5 GREEN_BIAS .3", x + 4, 17);
        px_print_rgba("  LUMINANCE", x + 5, 27);
    }
    glPixelTransferi(GL_MAP_COLOR, 0);
    px_err("draws");
    px_hash("window", GL_RGBA, 0, 0, 96, 48);
    return case_finish();
}
