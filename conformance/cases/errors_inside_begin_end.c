/* clause: GL 2.1 §2.6.3 only vertex commands between Begin and End; others give GL_INVALID_OPERATION; nested glBegin, glEnd without glBegin; mesa-behaviour.md §2 errors */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    glEnd(); case_errors("glEnd without glBegin");
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(-0.8f, -0.8f);
    glEnable(GL_DEPTH_TEST);
    glViewport(0, 0, 4, 4);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_FLAT);
    glBegin(GL_POINTS);
    glVertex2f(0.8f, -0.8f);
    glColor3f(0, 1, 0);
    glVertex2f(0, 0.8f);
    glEnd();
    case_errors("calls inside Begin/End (first error is kept)");
    GLint mode, vp[4];
    glGetIntegerv(GL_MATRIX_MODE, &mode);
    glGetIntegerv(GL_VIEWPORT, vp);
    printf("after: matrix mode 0x%04x, depth test %d, shade model flat? ", mode, glIsEnabled(GL_DEPTH_TEST));
    glGetIntegerv(GL_SHADE_MODEL, &mode);
    printf("%d\n", mode == GL_FLAT);
    case_print4i("viewport", vp);
    glBegin(GL_TRIANGLES);
    glGetIntegerv(GL_VIEWPORT, vp);
    glEnd();
    case_errors("glGetIntegerv inside Begin/End");
    GLenum e;
    glBegin(GL_LINES);
    e = glGetError();
    glEnd();
    printf("glGetError inside Begin/End returns 0x%04x\n", e);
    case_errors("after glGetError inside Begin/End");
    return case_finish();
}
