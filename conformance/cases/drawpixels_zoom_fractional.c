/* clause: GL 2.1 §3.6.4 glPixelZoom with fractional factors (0.5, 1.5, 0.3, 2.7, 0.999, 1.001): which texel reaches each pixel under llvmpipe's quad and sampling (nearest, texel centres); docs/mesa-findings.md "Pixel path" §3 */
#include "pixel.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 128, 96);
    px_ortho(); px_clear();
    GLubyte img[9 * 7 * 4];
    px_fill(img, sizeof img);
    for (int i = 0; i < 63; i++) img[4 * i + 3] = 255;
    float zs[][2] = {{0.5f, 0.5f}, {1.5f, 1.5f}, {0.3f, 2.7f}, {2.7f, 0.3f}, {0.999f, 1.001f}, {1.25f, 0.75f}, {0.1f, 0.1f}, {1.0f / 3, 3.0f}};
    for (int z = 0; z < 8; z++)
        for (int o = 0; o < 3; o++) {
            glPixelZoom(zs[z][0], zs[z][1]);
            glRasterPos2f(2 + (z % 4) * 31 + o * 0.37f + (o ? 12 : 0), 2 + (z / 4) * 45 + o * 0.29f + (o == 2 ? 22 : 0));
            glDrawPixels(9, 7, GL_RGBA, GL_UNSIGNED_BYTE, img);
        }
    glPixelZoom(1, 1);
    px_err("draws");
    px_dump("zoom 1.5 at (33, 2)", 33, 2, 15, 12, 0);
    px_hash("window", GL_RGBA, 0, 0, 128, 96);
    return case_finish();
}
