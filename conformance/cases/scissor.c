/* clause: GL 2.1 §4.1.2 scissor test limits drawing and glClear; GL_SCISSOR_BOX query; negative size is GL_INVALID_VALUE */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glClearColor(0.2f, 0.2f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    GLint box[4];
    glGetIntegerv(GL_SCISSOR_BOX, box);
    case_print4i("default GL_SCISSOR_BOX", box);
    glEnable(GL_SCISSOR_TEST);
    glScissor(5, 7, 20, 30);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glScissor(13, 3, 40, 25);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(-1, -1);
    glColor3f(0, 1, 0); glVertex2f(1, -1);
    glColor3f(1, 1, 0); glVertex2f(0, 1);
    glEnd();
    glScissor(40, 40, -1, 5);
    case_errors("glScissor(40,40,-1,5)");
    glGetIntegerv(GL_SCISSOR_BOX, box);
    case_print4i("GL_SCISSOR_BOX", box);
    glScissor(40, 40, 0, 10);   /* empty: nothing drawn */
    glColor3f(1, 1, 1);
    glRectf(-1, -1, 1, 1);
    glDisable(GL_SCISSOR_TEST);
    glPointSize(4);
    glBegin(GL_POINTS);
    glVertex2f(0.8f, 0.8f);
    glEnd();
    return case_finish();
}
