/* clause: GL 2.1 §4.3.3 glCopyPixels(GL_COLOR) to lroundf(raster position): overlapping copies read the source first, the blit path (zoom 1, no overlap, nothing that changes pixels) ignores the colour mask and raster z, partly outside sources and destinations, scissor; docs/mesa-findings.md "Pixel path" §5 */
#include "pixel.h"
#define W 64
#define H 48
static unsigned char img[W * H * 4];
static void pattern(void) { glWindowPos2i(0, 0); glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, img); }
int main(int argc, char **argv) {
    case_begin(argc, argv, W, H);
    px_ortho(); px_clear();
    for (int y = 0; y < H; y++) for (int x = 0; x < W; x++) { unsigned char *p = img + 4 * (y * W + x); p[0] = (unsigned char)(x * 4); p[1] = (unsigned char)(y * 5); p[2] = (unsigned char)(x ^ y); p[3] = 255; }
    int d[][2] = {{1, 0}, {-1, 2}, {3, -3}, {0, 1}, {0, 0}};
    for (int k = 0; k < 5; k++) {
        pattern();
        glWindowPos2i(10 + d[k][0], 10 + d[k][1]); glCopyPixels(10, 10, 20, 15, GL_COLOR);
        char b[64]; snprintf(b, sizeof b, "overlapping copy shifted by (%d,%d)", d[k][0], d[k][1]);
        px_hash(b, GL_RGBA, 0, 0, W, H);
    }
    pattern();
    glWindowPos2f(40.5f, 30.49f); glCopyPixels(2, 2, 8, 8, GL_COLOR); px_print_rgba("to lroundf(40.5, 30.49)", 41, 30);
    glColorMask(1, 0, 1, 1); glWindowPos2i(40, 2); glCopyPixels(2, 30, 8, 8, GL_COLOR); glColorMask(1, 1, 1, 1);
    px_print_rgba("blit path ignores the colour mask", 42, 3);
    glColorMask(1, 0, 1, 1); glPixelZoom(1, 1.0001f); glWindowPos2i(50, 2); glCopyPixels(2, 30, 8, 8, GL_COLOR); glColorMask(1, 1, 1, 1); glPixelZoom(1, 1);
    px_print_rgba("quad path applies it", 52, 3);
    glEnable(GL_SCISSOR_TEST); glScissor(0, 12, W, 4); glWindowPos2i(30, 10); glCopyPixels(0, 40, 30, 8, GL_COLOR); glDisable(GL_SCISSOR_TEST);
    px_dump("scissored copy rows 12..15", 28, 9, 6, 8, 0);
    glWindowPos2i(20, 20); glCopyPixels(-5, -5, 10, 10, GL_COLOR); px_print_rgba("source outside (from -5,-5) at (20,20)", 20, 20);
    px_print_rgba("  (25,25)", 25, 25);
    glWindowPos2i(60, 44); glCopyPixels(0, 0, 10, 10, GL_COLOR);
    glWindowPos2i(-4, -4); glCopyPixels(30, 30, 10, 10, GL_COLOR);
    px_err("copies");
    px_hash("window", GL_RGBA, 0, 0, W, H);
    return case_finish();
}
