/* clause: GL 2.1 §3.6.4 glPixelZoom with integer factors: each texel covers the pixels whose centres fall in [xr + zx·c, xr + zx·(c+1)) (llvmpipe's textured quad), from fractional raster positions; docs/mesa-findings.md "Pixel path" §3 */
#include "pixel.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 96);
    px_ortho(); px_clear();
    GLubyte img[4 * 3 * 4];
    px_fill(img, sizeof img);
    for (int i = 0; i < 12; i++) img[4 * i + 3] = 255;
    float zs[][2] = {{1, 1}, {2, 2}, {3, 1}, {1, 3}, {4, 2}, {2, 5}};
    float off[][2] = {{0, 0}, {0.5f, 0.5f}, {0.25f, 0.75f}, {0.49f, 0.51f}, {0.999f, 0.001f}, {0.5001f, 0.4999f}};
    for (int z = 0; z < 6; z++)
        for (int o = 0; o < 6; o++) {
            glPixelZoom(zs[z][0], zs[z][1]);
            glRasterPos2f(2 + o * 15 + off[o][0], 2 + z * 15 + off[o][1]);
            glDrawPixels(4, 3, GL_RGBA, GL_UNSIGNED_BYTE, img);
        }
    glPixelZoom(1, 1);
    px_err("draws");
    px_dump("zoom 2x2 from (17.5, 17.5)", 15, 15, 14, 10, 0);
    px_dump("zoom 3x1 from (32.25, 32.75)", 30, 30, 15, 6, 0);
    px_hash("window", GL_RGBA, 0, 0, 96, 96);
    return case_finish();
}
