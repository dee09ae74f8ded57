/* clause: GL 2.1 §4.2.2 glColorMask per channel applies to drawing and to glClear; GL_COLOR_WRITEMASK query */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    case_window_ortho();
    glClearColor(0.5f, 0.5f, 0.5f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    glColor4f(1, 1, 0, 1);
    glRectf(2, 2, 16, 16);
    glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
    glClearColor(0, 0, 0, 1);
    glEnable(GL_SCISSOR_TEST);
    glScissor(10, 10, 20, 20);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    GLboolean m[4];
    glGetBooleanv(GL_COLOR_WRITEMASK, m);
    printf("GL_COLOR_WRITEMASK %d %d %d %d\n", m[0], m[1], m[2], m[3]);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    case_print_pixel(5, 5);
    case_print_pixel(12, 12);
    case_print_pixel(25, 25);
    return case_finish();
}
