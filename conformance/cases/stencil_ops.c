/* clause: GL 2.1 §4.1.5 stencil test: glStencilFunc/glStencilOp (KEEP, REPLACE, INCR, DECR, INVERT), masks, glClearStencil; values read back as text */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    case_window_ortho();
    glClearStencil(1);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 5, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColor3f(1, 0, 0);
    glRectf(2, 2, 20, 20);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glColor3f(0, 1, 0);
    glRectf(10, 10, 28, 28);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
    glStencilMask(0x0F);
    glRectf(14, 2, 30, 8);
    glStencilMask(0xFF);
    glStencilFunc(GL_EQUAL, 6, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_DECR);
    glColor3f(0, 0, 1);
    glRectf(0, 0, 32, 32);          /* only where stencil == 6 */
    glStencilFunc(GL_LESS, 3, 0x03); /* (3 & 3) < (s & 3) */
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glColor3f(1, 1, 0);
    glRectf(0, 24, 32, 32);
    static const int pts[6][2] = {{1, 1}, {5, 5}, {15, 15}, {25, 25}, {16, 4}, {5, 28}};
    for (int i = 0; i < 6; i++) {
        GLubyte s;
        glReadPixels(pts[i][0], pts[i][1], 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s);
        printf("stencil at %d,%d: %u\n", pts[i][0], pts[i][1], s);
    }
    return case_finish();
}
