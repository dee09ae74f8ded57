/* clause: GL 2.1 §2.12 points clipped by their centre, lines clipped to the volume; mesa-behaviour.md §4.1 clipping (points by centre, wide points past the viewport) */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glViewport(8, 8, 48, 48);
    glPointSize(5);
    glBegin(GL_POINTS);
    glColor3f(1, 0, 0); glVertex2f(-1.05f, 0.2f);   /* centre just outside: nothing */
    glColor3f(0, 1, 0); glVertex2f(-0.97f, -0.3f);  /* centre inside: drawn whole, past the viewport */
    glColor3f(0, 0, 1); glVertex2f(0.98f, 0.98f);
    glEnd();
    glBegin(GL_LINES);
    glColor3f(1, 1, 0); glVertex2f(-1.5f, -0.8f); glColor3f(0, 1, 1); glVertex2f(1.7f, -0.6f);
    glColor3f(1, 0, 1); glVertex3f(0.1f, -1.2f, 0); glColor3f(1, 1, 1); glVertex3f(0.3f, 1.4f, 1.8f);
    glEnd();
    return case_finish();
}
