/* clause: GL 2.1 §4.1.2 scissor applies to points and lines, including wide points past the viewport; mesa-behaviour.md §4.1 clipping (bounded by framebuffer and scissor) */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    glViewport(4, 4, 24, 24);
    glEnable(GL_SCISSOR_TEST);
    glScissor(2, 2, 20, 26);
    glPointSize(5);
    glBegin(GL_POINTS);
    glColor3f(1, 0, 0); glVertex2f(-0.95f, -0.95f);
    glColor3f(0, 1, 0); glVertex2f(0.95f, 0.1f);
    glEnd();
    glLineWidth(3);
    glBegin(GL_LINES);
    glColor3f(0, 0, 1); glVertex2f(-1.2f, 0.6f); glVertex2f(1.2f, 0.4f);
    glEnd();
    return case_finish();
}
