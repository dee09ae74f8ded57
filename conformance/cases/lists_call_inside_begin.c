/* clause: GL 2.1 §5.4, §2.6.3; Mesa vbo_save_draw.c: a list's glBegin/glEnd block replayed between glBegin and glEnd is refused ("draw operation inside glBegin/End", GL_INVALID_OPERATION), its non-vertex commands are Mesa's BeginEnd no-ops, its attribute commands apply; docs/mesa-findings.md "Display lists" */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, 32, 0, 32, -1, 1); glMatrixMode(GL_MODELVIEW);
    glNewList(20, GL_COMPILE);
    glColor3f(1, 0, 0);
    glBegin(GL_TRIANGLES); glVertex2f(2, 2); glVertex2f(12, 2); glVertex2f(2, 12); glEnd();
    glTranslatef(1, 0, 0);
    glBegin(GL_QUADS); glVertex2f(2, 20); glVertex2f(10, 20); glVertex2f(10, 28); glVertex2f(2, 28); glEnd();
    glColor3f(0, 0, 1);
    glEndList();
    glColor3f(1, 1, 1);
    glBegin(GL_TRIANGLES);
    glVertex2f(16, 16);
    glCallList(20);
    glVertex2f(30, 16); glVertex2f(16, 30);
    glEnd();
    case_errors("glCallList of a list with complete blocks inside glBegin");
    GLfloat m[16], c[4];
    glGetFloatv(GL_MODELVIEW_MATRIX, m); glGetFloatv(GL_CURRENT_COLOR, c);
    printf("translation x %g, current colour %g %g %g\n", m[12], c[0], c[1], c[2]);
    /* the same list outside glBegin draws */
    glLoadIdentity(); glTranslatef(14, 0, 0); glCallList(20);
    case_errors("glCallList outside glBegin");
    return case_finish();
}
