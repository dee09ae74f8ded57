/* clause: GL 2.1 §2.10 glRect, §5.4; Mesa vbo_save_api.c save_Rectf starts its GL_QUADS primitive over an open compiled block (whose vertices are then not drawn); the stray glEnd is GL_INVALID_OPERATION at execution; docs/mesa-findings.md "Display lists" */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, 32, 0, 32, -1, 1); glMatrixMode(GL_MODELVIEW);
    glColor3f(1, 1, 1);
    glNewList(21, GL_COMPILE);
    glBegin(GL_TRIANGLES); glVertex2f(18, 2); glVertex2f(30, 2); glRectf(2, 2, 10, 10); glVertex2f(18, 14); glEnd();
    glEndList();
    case_errors("compile glRect inside a block");
    glCallList(21);
    case_errors("call");
    glBegin(GL_POINTS); glVertex2f(30.5f, 30.5f); glEnd();
    case_errors("a point after");
    glColor3f(0, 1, 0);
    glNewList(22, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_TRIANGLES); glVertex2f(18, 18); glVertex2f(30, 18); glRectf(2, 18, 10, 26); glVertex2f(18, 30); glEnd();
    glEndList();
    case_errors("compile-and-execute glRect inside a block");
    glTranslatef(1, 1, 0); glColor3f(0, 0, 1); glCallList(22);
    case_errors("call list 22");
    glBegin(GL_TRIANGLES); glVertex2f(12, 12); glRectf(1, 29, 3, 31); glVertex2f(16, 12); glVertex2f(12, 16); glEnd();
    case_errors("glRect inside glBegin/glEnd (immediate)");
    return case_finish();
}
