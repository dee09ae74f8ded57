/* clause: GL 2.1 §4.2.4 glAccum(GL_LOAD/GL_RETURN) on Mesa's 16-bit signed buffer: LOAD (short)(c*(v*32767)), RETURN rne(clamp(a*(v/32767))*255) over the scissored region under the colour mask, no blending or other fragment operations; values beyond [0,1] and negative; glClear of the accumulation buffer with FLOAT_TO_SHORT; docs/mesa-findings.md "Pixel path" §8 */
#include "pixel.h"
#define W 32
#define H 16
static unsigned char img[W * H * 4];
int main(int argc, char **argv) {
    px_begin_accum(argc, argv, W, H, 16);
    px_ortho(); px_clear();
    px_fill(img, sizeof img);
    glWindowPos2i(0, 0); glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, img);
    float v[] = {1, 0.5f, 2, -1, 0.123f, 1.0f / 3};
    for (int k = 0; k < 6; k++) {
        glAccum(GL_LOAD, v[k]);
        glClearColor(0, 0, 0, 0); glClear(GL_COLOR_BUFFER_BIT);
        glAccum(GL_RETURN, 1);
        char b[48]; snprintf(b, sizeof b, "LOAD %g, RETURN 1", v[k]); px_hash(b, GL_RGBA, 0, 0, W, H);
        px_print_rgba("  pixel", 5, 3);
    }
    glAccum(GL_LOAD, 1);
    float r[] = {0.5f, 2, -1, 1.0f / 255};
    for (int k = 0; k < 4; k++) {
        glAccum(GL_RETURN, r[k]);
        char b[48]; snprintf(b, sizeof b, "LOAD 1, RETURN %g", r[k]); px_hash(b, GL_RGBA, 0, 0, W, H);
        px_print_rgba("  pixel", 7, 9);
    }
    glClearColor(0.2f, 0.2f, 0.2f, 0.2f); glClear(GL_COLOR_BUFFER_BIT);
    glColorMask(1, 0, 1, 0); glEnable(GL_SCISSOR_TEST); glScissor(4, 4, 10, 6);
    glEnable(GL_BLEND); glBlendFunc(GL_ONE, GL_ONE); glEnable(GL_ALPHA_TEST); glAlphaFunc(GL_NEVER, 0);
    glAccum(GL_RETURN, 1);
    glDisable(GL_BLEND); glDisable(GL_ALPHA_TEST); glDisable(GL_SCISSOR_TEST); glColorMask(1, 1, 1, 1);
    px_print_rgba("RETURN under colour mask 1010 and scissor, inside", 5, 5); px_print_rgba("  outside", 2, 2);
    glClearAccum(0.5f, -0.25f, 1, 0.75f);
    glEnable(GL_SCISSOR_TEST); glScissor(0, 0, 8, 8); glClear(GL_ACCUM_BUFFER_BIT); glDisable(GL_SCISSOR_TEST);
    glAccum(GL_RETURN, 1);
    px_print_rgba("scissored accum clear, RETURN 1, inside", 3, 3); px_print_rgba("  outside", 20, 10);
    glAccum(GL_RETURN, 2); px_print_rgba("RETURN 2 of the clear value", 3, 3);
    return case_finish();
}
