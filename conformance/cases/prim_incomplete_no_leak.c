/* clause: GL 2.1 §2.6.1: vertices that do not complete a primitive are ignored; Mesa's vbo_merge_draws does not merge a block with vertices left over into the next; docs/mesa-findings.md "Between glBegin and glEnd" */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, 32, 0, 32, -1, 1); glMatrixMode(GL_MODELVIEW);
    glColor3f(1, 1, 1);
    glBegin(GL_TRIANGLES); glVertex2f(1, 1); glVertex2f(31, 1); glEnd();
    glBegin(GL_TRIANGLES); glVertex2f(2, 2); glVertex2f(8, 2); glVertex2f(2, 8); glEnd();
    glColor3f(1, 0, 0);
    glBegin(GL_QUADS); glVertex2f(10, 2); glVertex2f(31, 2); glVertex2f(31, 31); glEnd();
    glBegin(GL_QUADS); glVertex2f(10, 2); glVertex2f(16, 2); glVertex2f(16, 8); glVertex2f(10, 8); glEnd();
    glColor3f(0, 1, 0);
    glBegin(GL_LINES); glVertex2f(1, 12.5f); glEnd();
    glBegin(GL_LINES); glVertex2f(2, 14.5f); glVertex2f(14, 14.5f); glEnd();
    glColor3f(0, 0, 1);
    glBegin(GL_TRIANGLES); glVertex2f(2, 18); glVertex2f(8, 18); glVertex2f(2, 24); glVertex2f(30, 18); glEnd();
    glBegin(GL_TRIANGLES); glVertex2f(10, 18); glVertex2f(16, 18); glVertex2f(10, 24); glEnd();
    glColor3f(1, 1, 0);
    glNewList(1, GL_COMPILE);
    glBegin(GL_TRIANGLES); glVertex2f(20, 20); glVertex2f(31, 31); glEnd();
    glBegin(GL_TRIANGLES); glVertex2f(20, 26); glVertex2f(26, 26); glVertex2f(20, 31); glEnd();
    glEndList();
    glCallList(1);
    glColor3f(0, 1, 1);
    glBegin(GL_TRIANGLE_STRIP); glVertex2f(18, 2); glVertex2f(31, 2); glEnd();
    glBegin(GL_TRIANGLE_STRIP); glVertex2f(18, 10); glVertex2f(24, 10); glVertex2f(18, 14); glEnd();
    return case_finish();
}
