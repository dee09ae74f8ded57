/* clause: GL 2.1 §3.6.4 negative glPixelZoom factors: the image is flipped and extends left of / below the raster position (-1 and -2 the classic image flip, also fractional and mixed signs); docs/mesa-findings.md "Pixel path" §3 */
#include "pixel.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 96);
    px_ortho(); px_clear();
    GLubyte img[5 * 4 * 4];
    px_fill(img, sizeof img);
    for (int i = 0; i < 20; i++) img[4 * i + 3] = 255;
    float zs[][2] = {{-1, 1}, {1, -1}, {-1, -1}, {-2, -2}, {-0.5f, 1.5f}, {2.5f, -0.75f}, {-1.5f, -3}, {-1, 2}, {3, -1}};
    for (int z = 0; z < 9; z++) {
        glPixelZoom(zs[z][0], zs[z][1]);
        glRasterPos2f(20 + (z % 3) * 30 + 0.3f * (z & 1), 20 + (z / 3) * 30 + 0.6f * (z & 1));
        glDrawPixels(5, 4, GL_RGBA, GL_UNSIGNED_BYTE, img);
    }
    glPixelZoom(1, 1);
    glRasterPos2i(2, 2); glDrawPixels(5, 4, GL_RGBA, GL_UNSIGNED_BYTE, img);
    px_err("draws");
    px_dump("unzoomed", 2, 2, 5, 4, 0);
    px_dump("zoom -1,1 at (20,20)", 14, 18, 8, 6, 0);
    px_dump("zoom -1,-1 at (80,20)", 74, 14, 8, 8, 0);
    px_hash("window", GL_RGBA, 0, 0, 96, 96);
    return case_finish();
}
