/* clause: GL 2.1 §4.3.3 glCopyPixels(GL_COLOR) through llvmpipe's textured quad (zoom, pixel transfer, blending, alpha/depth/stencil tests): zoomed and flipped copies, scale/bias and MAP_COLOR, fragments at the raster z; docs/mesa-findings.md "Pixel path" §5 */
#include "pixel.h"
#define W 96
#define H 64
static unsigned char img[W * H * 4];
int main(int argc, char **argv) {
    case_begin(argc, argv, W, H);
    px_ortho(); px_clear();
    px_fill(img, sizeof img);
    glWindowPos2i(0, 0); glDrawPixels(24, 16, GL_RGBA, GL_UNSIGNED_BYTE, img);
    float z[][2] = {{2, 2}, {-1, 1}, {1, -1}, {0.5f, 1.5f}, {1.5f, 0.75f}, {-2, -0.5f}};
    for (int k = 0; k < 6; k++) {
        glPixelZoom(z[k][0], z[k][1]);
        glWindowPos2f(30 + (k % 3) * 22 + (z[k][0] < 0 ? 20 : 0) + 0.3f, 2 + (k / 3) * 30 + (z[k][1] < 0 ? 24 : 0) + 0.6f);
        glCopyPixels(2, 2, 10, 8, GL_COLOR);
    }
    glPixelZoom(1, 1);
    px_hash("zoomed copies", GL_RGBA, 0, 0, W, H);
    glPixelTransferf(GL_RED_SCALE, 0.5f); glPixelTransferf(GL_BLUE_BIAS, 0.25f);
    glWindowPos2i(2, 20); glCopyPixels(0, 0, 8, 8, GL_COLOR);
    glPixelTransferf(GL_RED_SCALE, 1); glPixelTransferf(GL_BLUE_BIAS, 0);
    px_print_rgba("scale/bias copy", 4, 22); px_print_rgba("  its source", 2, 2);
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, (GLfloat[]){1, 0}); glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 3, (GLfloat[]){0.2f, 0.9f, 0.4f});
    glPixelTransferi(GL_MAP_COLOR, 1); glWindowPos2i(12, 20); glCopyPixels(0, 0, 8, 8, GL_COLOR); glPixelTransferi(GL_MAP_COLOR, 0);
    for (int i = 0; i < 4; i++) { char b[32]; snprintf(b, sizeof b, "MAP_COLOR copy %d", i); px_print_rgba(b, 12 + 2 * i, 20 + i); }
    glEnable(GL_BLEND); glBlendFunc(GL_ONE, GL_ONE); glWindowPos2i(2, 30); glCopyPixels(0, 0, 8, 8, GL_COLOR); glDisable(GL_BLEND);
    px_print_rgba("additive copy", 3, 31);
    glEnable(GL_DEPTH_TEST); glDepthFunc(GL_LESS); glColor3f(1, 1, 1); glRecti(12, 30, 20, 38);
    glWindowPos3f(12, 30, 0.25f); glCopyPixels(0, 0, 4, 8, GL_COLOR); glWindowPos3f(16, 30, 0.75f); glCopyPixels(0, 0, 4, 8, GL_COLOR);
    glDepthFunc(GL_ALWAYS); glWindowPos3f(12, 40, 0.3f); glCopyPixels(0, 0, 4, 4, GL_COLOR); glDisable(GL_DEPTH_TEST);
    printf("depth test against 0.5: %08x %08x; depth written %06x\n", px_u32(13, 31), px_u32(17, 31), px_depth(13, 41));
    glEnable(GL_ALPHA_TEST); glAlphaFunc(GL_LESS, 0.5f); glWindowPos2i(2, 45); glCopyPixels(0, 0, 8, 8, GL_COLOR); glDisable(GL_ALPHA_TEST);
    glEnable(GL_STENCIL_TEST); glStencilFunc(GL_ALWAYS, 3, 0xff); glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glWindowPos2i(12, 45); glCopyPixels(0, 0, 8, 8, GL_COLOR); glDisable(GL_STENCIL_TEST);
    printf("stencil after a copy with REPLACE 3: %u\n", px_stencil(13, 46));
    px_err("copies");
    px_hash("window", GL_RGBA, 0, 0, W, H);
    return case_finish();
}
