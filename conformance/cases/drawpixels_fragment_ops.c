/* clause: GL 2.1 §3.6.4-3.6.5, §4.1 glDrawPixels colour fragments take the raster position's depth and every per-fragment operation: scissor, alpha test, stencil test and op, depth test (the raster z) and mask, blending, colour mask, colour sum does not apply (the image is the primary colour); docs/mesa-findings.md "Pixel path" §3 */
#include "pixel.h"
static GLubyte img[8 * 8 * 4];
static void draw(int x, int y) { glWindowPos2i(x, y); glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, img); }
int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 48);
    px_ortho(); px_clear();
    px_fill(img, sizeof img);
    draw(2, 2);
    glEnable(GL_SCISSOR_TEST); glScissor(14, 4, 5, 3); draw(12, 2); glDisable(GL_SCISSOR_TEST);
    glEnable(GL_ALPHA_TEST); glAlphaFunc(GL_GEQUAL, 0.5f); draw(22, 2); glDisable(GL_ALPHA_TEST);
    glEnable(GL_BLEND); glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor3f(0, 0, 1); glRecti(32, 2, 40, 10); draw(32, 2); glDisable(GL_BLEND);
    glColorMask(0, 1, 1, 0); draw(42, 2); glColorMask(1, 1, 1, 1);
    glEnable(GL_COLOR_SUM); glSecondaryColor3f(0.5f, 0.5f, 0.5f); draw(52, 2); glDisable(GL_COLOR_SUM);
    /* depth: raster z against a quad at z = 0 (window 0.5) */
    glEnable(GL_DEPTH_TEST); glColor3f(1, 1, 1); glRecti(2, 20, 40, 28);
    glDepthFunc(GL_LESS);
    glWindowPos3f(2, 20, 0.25f); glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glWindowPos3f(12, 20, 0.75f); glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glDepthMask(0); glWindowPos3f(22, 20, 0.1f); glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, img); glDepthMask(1);
    printf("depth after a masked draw at .1: %06x; after a draw at .25: %06x\n", px_depth(23, 21), px_depth(3, 21));
    glDepthFunc(GL_ALWAYS); glRasterPos3f(32, 20, 0.5f); glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, img);
    printf("depth of a draw at object z .5 (window .25): %06x\n", px_depth(33, 21));
    glDisable(GL_DEPTH_TEST);
    /* stencil */
    glEnable(GL_STENCIL_TEST); glStencilFunc(GL_ALWAYS, 7, 0xff); glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    draw(52, 20);
    glStencilFunc(GL_EQUAL, 7, 0xff); glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glColor3f(1, 0, 1); glRecti(50, 18, 64, 32);
    glStencilFunc(GL_NOTEQUAL, 8, 0xff); draw(62, 20);
    glDisable(GL_STENCIL_TEST);
    printf("stencil: %u %u %u\n", px_stencil(53, 21), px_stencil(51, 19), px_stencil(63, 21));
    /* fragments also go to the depth buffer when the depth test is off? (no: GL 2.1 §4.1.6) */
    glClearDepth(1); glClear(GL_DEPTH_BUFFER_BIT);
    glWindowPos3f(72, 20, 0.3f); glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, img);
    printf("depth with the test off: %06x\n", px_depth(73, 21));
    px_err("draws");
    px_hash("window", GL_RGBA, 0, 0, 96, 48);
    return case_finish();
}
