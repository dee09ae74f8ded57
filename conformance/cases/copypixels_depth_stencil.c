/* clause: GL 2.1 §4.3.3 glCopyPixels(GL_DEPTH) and (GL_STENCIL): depth copies follow the depth test, function and mask and write the current colour, DEPTH_SCALE/BIAS not applied; stencil copies use the write mask, ignore the stencil test and INDEX_SHIFT/OFFSET; zoom; GL_DEPTH_STENCIL is INVALID_ENUM in GL 1.5 terms as Mesa answers; docs/mesa-findings.md "Pixel path" §5 */
#include "pixel.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 48, 32);
    px_ortho(); px_clear();
    GLfloat zr[64]; for (int i = 0; i < 64; i++) zr[i] = (i % 8) / 7.0f * 0.9f + (i / 8) * 0.01f;
    GLubyte sr[64]; for (int i = 0; i < 64; i++) sr[i] = (GLubyte)(i * 13 + 1);
    glEnable(GL_DEPTH_TEST); glDepthFunc(GL_ALWAYS);
    glWindowPos2i(0, 0); glDrawPixels(8, 8, GL_DEPTH_COMPONENT, GL_FLOAT, zr);
    glWindowPos2i(0, 0); glDrawPixels(8, 8, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, sr);
    glColor4f(0.2f, 0.4f, 0.6f, 1); glRasterPos2i(0, 0); glColor4f(1, 0.5f, 0, 1);
    glWindowPos2i(10, 0); glCopyPixels(0, 0, 8, 8, GL_DEPTH);
    printf("depth copy: %06x %06x colour %08x\n", px_depth(10, 0), px_depth(17, 7), px_u32(12, 2));
    glPixelTransferf(GL_DEPTH_SCALE, 0.5f); glPixelTransferf(GL_DEPTH_BIAS, 0.1f);
    glWindowPos2i(20, 0); glCopyPixels(0, 0, 8, 8, GL_DEPTH);
    glPixelTransferf(GL_DEPTH_SCALE, 1); glPixelTransferf(GL_DEPTH_BIAS, 0);
    printf("with DEPTH_SCALE .5 BIAS .1: %06x %06x\n", px_depth(20, 0), px_depth(27, 7));
    glDepthFunc(GL_LESS); glClearDepth(0.5); glEnable(GL_SCISSOR_TEST); glScissor(30, 0, 8, 8); glClear(GL_DEPTH_BUFFER_BIT); glDisable(GL_SCISSOR_TEST);
    glWindowPos2i(30, 0); glCopyPixels(0, 0, 8, 8, GL_DEPTH);
    px_dump("depth LESS against 0.5", 30, 0, 8, 8, 0);
    glDepthMask(0); glWindowPos2i(40, 0); glCopyPixels(0, 0, 8, 8, GL_DEPTH); glDepthMask(1);
    printf("depth mask off: %06x colour %08x\n", px_depth(41, 1), px_u32(41, 1));
    glDisable(GL_DEPTH_TEST); glWindowPos2i(0, 10); glCopyPixels(0, 0, 8, 8, GL_DEPTH);
    printf("depth test off: %06x colour %08x\n", px_depth(1, 11), px_u32(1, 11));
    glEnable(GL_STENCIL_TEST); glStencilFunc(GL_NEVER, 0, 0);
    glPixelTransferi(GL_INDEX_SHIFT, 1); glPixelTransferi(GL_INDEX_OFFSET, 5);
    glWindowPos2i(10, 10); glCopyPixels(0, 0, 8, 8, GL_STENCIL);
    glPixelTransferi(GL_INDEX_SHIFT, 0); glPixelTransferi(GL_INDEX_OFFSET, 0);
    glStencilMask(0x3c); glWindowPos2i(20, 10); glCopyPixels(0, 0, 8, 8, GL_STENCIL); glStencilMask(0xff);
    glDisable(GL_STENCIL_TEST);
    printf("stencil copies:"); for (int i = 0; i < 8; i++) printf(" %u/%u/%u", px_stencil(i, i), px_stencil(10 + i, 10 + i), px_stencil(20 + i, 10 + i)); printf("\n");
    glPixelZoom(2, -1.5f); glWindowPos2i(30, 30); glCopyPixels(0, 0, 8, 8, GL_STENCIL);
    glEnable(GL_DEPTH_TEST); glDepthFunc(GL_ALWAYS); glWindowPos2f(0.5f, 31); glCopyPixels(0, 0, 8, 8, GL_DEPTH); glDisable(GL_DEPTH_TEST);
    glPixelZoom(1, 1);
    px_hash("depth", GL_DEPTH_COMPONENT, 0, 0, 48, 32);
    px_hash("stencil", GL_STENCIL_INDEX, 0, 0, 48, 32);
    glCopyPixels(0, 0, 4, 4, GL_DEPTH_STENCIL); px_err("GL_DEPTH_STENCIL");
    glCopyPixels(0, 0, 4, 4, 0x1234); px_err("bad type");
    glCopyPixels(0, 0, -1, 4, GL_COLOR); px_err("w -1");
    glCopyPixels(0, 0, -1, 4, 0x1234); px_err("w -1, bad type");
    glBegin(GL_POINTS); glCopyPixels(0, 0, 4, 4, GL_COLOR); glEnd(); px_err("inside Begin/End");
    return case_finish();
}
