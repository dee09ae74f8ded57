/* clause: GL 2.1 §2.11.1 a viewport partly outside the window (negative origin, larger than the buffer); mesa-behaviour.md §4.1 viewport */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    glViewport(-16, -8, 48, 40);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(-0.9f, -0.9f);
    glColor3f(0, 1, 0); glVertex2f(0.9f, -0.7f);
    glColor3f(0, 0, 1); glVertex2f(0.1f, 0.9f);
    glEnd();
    glViewport(20, 20, 64, 64);
    glColor3f(1, 1, 0);
    glRectf(-0.9f, -0.9f, -0.7f, -0.6f);
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    case_print4i("GL_VIEWPORT", vp);
    return case_finish();
}
