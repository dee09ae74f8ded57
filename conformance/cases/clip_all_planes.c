/* clause: GL 2.1 §2.12 a triangle larger than the view volume clipped by all six planes, flat colour of the provoking vertex kept; mesa-behaviour.md §4.1 clipping */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glEnable(GL_DEPTH_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex3f(-6, -5, -3);
    glColor3f(0, 1, 0); glVertex3f(7, -4, 1);
    glColor3f(0, 0, 1); glVertex3f(0.5f, 6, 3);
    glEnd();
    glShadeModel(GL_FLAT);
    glTranslatef(0, 0, -0.5f);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 0); glVertex3f(-4, 0.2f, 0);
    glColor3f(0, 1, 1); glVertex3f(4, -0.3f, 0);
    glColor3f(1, 0, 1); glVertex3f(0.5f, 0.5f, 0);
    glEnd();
    for (int y = 2; y < 64; y += 10) case_print_pixel(y, y);
    return case_finish();
}
