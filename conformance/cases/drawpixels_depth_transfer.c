/* clause: GL 2.1 §3.6.5 glDrawPixels(GL_DEPTH_COMPONENT) with GL_DEPTH_SCALE/BIAS (applied before the texture, clamped to [0,1]), with zoom, scissor and depth mask; docs/mesa-findings.md "Pixel path" §3 */
#include "pixel.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 48);
    px_ortho(); px_clear();
    GLfloat zf[16]; GLushort zs[16]; GLuint zi[16];
    for (int i = 0; i < 16; i++) { zf[i] = i / 15.0f; zs[i] = (GLushort)(i * 4369); zi[i] = i * 286331153u; }
    glEnable(GL_DEPTH_TEST); glDepthFunc(GL_ALWAYS);
    float sb[][2] = {{1, 0}, {0.5f, 0}, {0.5f, 0.25f}, {2, -0.5f}, {-1, 1}, {1, 0.1f}, {0.25f, 0.125f}};
    for (int k = 0; k < 7; k++) {
        glPixelTransferf(GL_DEPTH_SCALE, sb[k][0]); glPixelTransferf(GL_DEPTH_BIAS, sb[k][1]);
        glWindowPos2i(2, 2 + k * 6); glDrawPixels(16, 1, GL_DEPTH_COMPONENT, GL_FLOAT, zf);
        glWindowPos2i(20, 2 + k * 6); glDrawPixels(16, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, zs);
        glWindowPos2i(38, 2 + k * 6); glDrawPixels(16, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, zi);
        printf("scale %g bias %g:", sb[k][0], sb[k][1]);
        for (int i = 0; i < 16; i += 3) printf(" f%06x s%06x i%06x", px_depth(2 + i, 2 + k * 6), px_depth(20 + i, 2 + k * 6), px_depth(38 + i, 2 + k * 6));
        printf("\n");
    }
    glPixelTransferf(GL_DEPTH_SCALE, 1); glPixelTransferf(GL_DEPTH_BIAS, 0);
    glPixelZoom(2, 3); glEnable(GL_SCISSOR_TEST); glScissor(0, 0, 30, 48);
    glWindowPos2i(1, 4); glDrawPixels(16, 1, GL_DEPTH_COMPONENT, GL_FLOAT, zf);
    glDisable(GL_SCISSOR_TEST); glPixelZoom(1, 1);
    printf("zoom 2x3, scissor to x < 30:");
    for (int x = 0; x < 34; x += 3) printf(" %06x", px_depth(x, 5));
    printf("\n");
    glDepthMask(0); glWindowPos2i(2, 2); glDrawPixels(16, 1, GL_DEPTH_COMPONENT, GL_FLOAT, zs); glDepthMask(1);
    printf("depth mask off: %06x\n", px_depth(5, 2));
    px_err("draws");
    px_hash("depth", GL_DEPTH_COMPONENT, 0, 0, 64, 48);
    return case_finish();
}
