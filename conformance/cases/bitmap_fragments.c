/* clause: GL 2.1 §3.7, §4.1 bitmap fragments: the raster colour (not the current one), the raster depth through the depth test, alpha test, blending, stencil, scissor and colour mask; docs/mesa-findings.md "Pixel path" §2 */
#include "pixel.h"
static const GLubyte full[8] = {0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff};
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 48);
    px_ortho(); px_clear();
    glColor4f(0.2f, 0.4f, 0.6f, 0.8f); glRasterPos3f(2, 2, 0.3f); glColor4f(1, 0, 0, 1);
    glBitmap(8, 8, 0, 0, 0, 0, full);
    px_print_rgba("raster colour, not the later glColor", 3, 3);
    glEnable(GL_DEPTH_TEST); glDepthFunc(GL_ALWAYS);
    float zs[] = {0.3f, 0.5f, 0.25f, 1.0f / 3, 0.7f, 0.999999f, 0.0f, 1.0f, 0.123456f, 0.75f};
    for (unsigned i = 0; i < 10; i++) {
        glWindowPos3f(12 + (float)i, 2, zs[i]); glBitmap(1, 1, 0, 0, 0, 0, (const GLubyte *)"\x80");
        glFinish();
        printf("raster z %.9g -> depth 0x%06x\n", zs[i], px_depth(12 + i, 2));
    }
    glDepthFunc(GL_LESS); glColor3f(0, 1, 0);
    glWindowPos3f(12, 2, 0.35f); glBitmap(2, 1, 0, 0, 0, 0, (const GLubyte *)"\xC0");
    glFinish();
    px_print_rgba("depth LESS passes", 12, 2); px_print_rgba("depth LESS fails", 13, 2);
    glDisable(GL_DEPTH_TEST);
    glColor4f(1, 1, 1, 0.25f); glWindowPos2i(30, 2); glEnable(GL_ALPHA_TEST); glAlphaFunc(GL_GREATER, 0.5f);
    glBitmap(8, 8, 0, 0, 0, 0, full); glDisable(GL_ALPHA_TEST); glFinish();
    px_print_rgba("alpha test GREATER .5, alpha .25", 31, 3);
    glColor4f(0, 0, 1, 1); glWindowPos2i(40, 2); glBitmap(8, 8, 0, 0, 0, 0, full); glFinish();
    glEnable(GL_BLEND); glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA); glColor4f(1, 0, 0, 0.25f); glWindowPos2i(42, 2);
    glBitmap(8, 8, 0, 0, 0, 0, full); glFinish(); glDisable(GL_BLEND);
    px_print_rgba("blended over blue", 44, 4);
    glEnable(GL_STENCIL_TEST); glStencilFunc(GL_ALWAYS, 5, 0xff); glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColor3f(1, 1, 1); glWindowPos2i(2, 20); glBitmap(2, 1, 0, 0, 0, 0, (const GLubyte *)"\x80"); glFinish();
    printf("stencil REPLACE 5: %u %u\n", px_stencil(2, 20), px_stencil(3, 20));
    glStencilFunc(GL_EQUAL, 5, 0xff); glStencilOp(GL_KEEP, GL_KEEP, GL_INCR); glColor3f(1, 1, 0);
    glWindowPos2i(2, 20); glBitmap(2, 1, 0, 0, 0, 0, (const GLubyte *)"\xC0"); glFinish();
    printf("stencil EQUAL 5 then INCR: %u %u\n", px_stencil(2, 20), px_stencil(3, 20)); glDisable(GL_STENCIL_TEST);
    glEnable(GL_SCISSOR_TEST); glScissor(31, 0, 64, 64); glColor3f(1, 0, 1); glWindowPos2i(28, 20); glBitmap(8, 8, 0, 0, 0, 0, full);
    glDisable(GL_SCISSOR_TEST);
    glColorMask(1, 0, 1, 1); glColor3f(1, 1, 1); glWindowPos2i(40, 20); glBitmap(8, 8, 0, 0, 0, 0, full); glColorMask(1, 1, 1, 1);
    glEnable(GL_COLOR_SUM); glColor3f(0.5f, 0, 0); glSecondaryColor3f(0, 0.5f, 0); glWindowPos2i(50, 20); glSecondaryColor3f(0, 0, 0.25f);
    glBitmap(8, 8, 0, 0, 0, 0, full); glDisable(GL_COLOR_SUM); glFinish();
    px_print_rgba("colour sum adds the current secondary colour", 51, 21);
    return case_finish();
}
