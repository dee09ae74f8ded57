/* clause: GL 2.1 §4.1.5 stencil operations GL_INCR_WRAP and GL_DECR_WRAP (GL 1.4) beside the saturating GL_INCR/GL_DECR, with a write mask; values read back as text */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    case_window_ortho();
    static const GLint clear[4] = {0, 255, 254, 1};
    static const GLenum ops[4] = {GL_INCR_WRAP, GL_DECR_WRAP, GL_INCR, GL_DECR};
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    for (int c = 0; c < 4; c++) {
        glClearStencil(clear[c]);
        glClear(GL_STENCIL_BUFFER_BIT);
        for (int o = 0; o < 4; o++) {
            glStencilOp(GL_KEEP, GL_KEEP, ops[o]);
            glStencilMask(o == 3 && c == 1 ? 0x0F : 0xFF);
            glRectf(4.0f * o, 0, 4.0f * o + 4, 16);
            glRectf(4.0f * o, 8, 4.0f * o + 4, 16);   /* twice in the top half */
        }
        glStencilMask(0xFF);
        for (int o = 0; o < 4; o++) {
            GLubyte s[2];
            glReadPixels(4 * o + 1, 2, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s[0]);
            glReadPixels(4 * o + 1, 12, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s[1]);
            printf("clear %d op 0x%04x: once %u twice %u\n", clear[c], ops[o], s[0], s[1]);
        }
    }
    GLint fail, zf, zp;
    glStencilOp(GL_INCR_WRAP, GL_DECR_WRAP, GL_INCR_WRAP);
    glGetIntegerv(GL_STENCIL_FAIL, &fail);
    glGetIntegerv(GL_STENCIL_PASS_DEPTH_FAIL, &zf);
    glGetIntegerv(GL_STENCIL_PASS_DEPTH_PASS, &zp);
    printf("ops 0x%04x 0x%04x 0x%04x\n", fail, zf, zp);
    /* Stencil-tested colour: draw where stencil wrapped to 0. */
    glClearStencil(255);
    glClear(GL_STENCIL_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR_WRAP);
    glRectf(0, 0, 8, 16);
    glStencilFunc(GL_EQUAL, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glColor3f(0, 1, 0);
    glRectf(0, 0, 16, 16);
    return case_finish();
}
