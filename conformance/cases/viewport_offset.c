/* clause: GL 2.1 §2.11.1 viewport transform x_w = x_ndc·w/2 + (x + w/2); glViewport(3,2,9,7) covers x 3..11, y 2..8; mesa-behaviour.md §4.1 viewport */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    glViewport(3, 2, 9, 7);
    glColor3f(1, 1, 1);
    glRectf(-1, -1, 1, 1);
    glViewport(15, 13, 14, 16);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(-1, -1);
    glColor3f(0, 1, 0); glVertex2f(1, -1);
    glColor3f(0, 0, 1); glVertex2f(0, 1);
    glEnd();
    glPointSize(1);
    glViewport(3, 2, 9, 7);
    glBegin(GL_POINTS);
    glColor3f(1, 0, 1); glVertex2f(0, 0);   /* the NDC origin lands on pixel (7,5) */
    glEnd();
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    case_print4i("GL_VIEWPORT", vp);
    case_print_pixel(7, 5);
    return case_finish();
}
