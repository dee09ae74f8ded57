/* clause: GL 2.1 §3.6.4 glDrawPixels rectangles partly or wholly outside the window (valid raster positions from glWindowPos outside the window, zoomed images crossing edges): only pixels inside are written, texel alignment kept; docs/mesa-findings.md "Pixel path" §3 */
#include "pixel.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 48, 40);
    px_ortho(); px_clear();
    GLubyte img[10 * 10 * 4];
    px_fill(img, sizeof img);
    for (int i = 0; i < 100; i++) img[4 * i + 3] = 255;
    int pos[][2] = {{-4, -3}, {42, 35}, {-9, 20}, {44, 2}, {20, -9}, {20, 36}, {-100, -100}, {100, 100}, {-10, 5}};
    for (int i = 0; i < 9; i++) {
        glWindowPos2i(pos[i][0], pos[i][1]);
        glDrawPixels(10, 10, GL_RGBA, GL_UNSIGNED_BYTE, img);
    }
    px_err("unzoomed");
    GLboolean v; glWindowPos2i(-100, -100); glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &v); printf("WindowPos(-100,-100) valid: %d\n", v);
    glPixelZoom(2.5f, 1.5f); glWindowPos2f(36.5f, 12.25f); glDrawPixels(10, 10, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glPixelZoom(-2, -2); glWindowPos2f(6.5f, 6.5f); glDrawPixels(10, 10, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glPixelZoom(1, 1);
    px_err("zoomed");
    px_hash("window", GL_RGBA, 0, 0, 48, 40);
    return case_finish();
}
