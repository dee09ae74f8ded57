/* clause: GL 2.1 with EXT_packed_depth_stencil (GL 3.0 §3.7.4): glDrawPixels(GL_DEPTH_STENCIL) with GL_UNSIGNED_INT_24_8 and GL_FLOAT_32_UNSIGNED_INT_24_8_REV writes depth (scale/bias, depth mask) and stencil (write mask) without tests; wrong types are errors; docs/mesa-findings.md "Pixel path" §3 */
#include "pixel.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 48, 16);
    px_ortho(); px_clear();
    GLuint ds[16]; for (int i = 0; i < 16; i++) ds[i] = px_rand();
    struct { float z; GLuint s; } fs[16];
    for (int i = 0; i < 16; i++) { fs[i].z = px_frand(-0.2f, 1.2f); fs[i].s = px_rand(); }
    glEnable(GL_DEPTH_TEST); glDepthFunc(GL_NEVER);
    glWindowPos2i(0, 0); glDrawPixels(16, 1, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, ds); px_err("24_8");
    glWindowPos2i(0, 2); glDrawPixels(16, 1, GL_DEPTH_STENCIL, GL_FLOAT_32_UNSIGNED_INT_24_8_REV, fs); px_err("FLOAT_32_24_8_REV");
    for (int i = 0; i < 16; i += 3)
        printf("  %08x -> z %06x s %u   %.6f/%08x -> z %06x s %u\n", ds[i], px_depth(i, 0), px_stencil(i, 0), fs[i].z, fs[i].s, px_depth(i, 2), px_stencil(i, 2));
    glPixelTransferf(GL_DEPTH_SCALE, 0.5f); glPixelTransferf(GL_DEPTH_BIAS, 0.25f);
    glStencilMask(0xf0);
    glWindowPos2i(0, 4); glDrawPixels(16, 1, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, ds);
    glDepthMask(0); glWindowPos2i(0, 6); glDrawPixels(16, 1, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, ds); glDepthMask(1);
    glStencilMask(0xff); glPixelTransferf(GL_DEPTH_SCALE, 1); glPixelTransferf(GL_DEPTH_BIAS, 0);
    for (int i = 0; i < 16; i += 5)
        printf("  scale .5 bias .25, stencil mask f0: z %06x s %u; depth mask off: z %06x s %u\n", px_depth(i, 4), px_stencil(i, 4), px_depth(i, 6), px_stencil(i, 6));
    glDrawPixels(1, 1, GL_DEPTH_STENCIL, GL_UNSIGNED_INT, ds); px_err("DEPTH_STENCIL/UNSIGNED_INT");
    glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT_24_8, ds); px_err("DEPTH_COMPONENT/24_8");
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_INT_24_8, ds); px_err("RGBA/24_8");
    px_print_rgba("colour untouched", 3, 0);
    px_hash("depth", GL_DEPTH_COMPONENT, 0, 0, 48, 16);
    px_hash("stencil", GL_STENCIL_INDEX, 0, 0, 48, 16);
    return case_finish();
}
