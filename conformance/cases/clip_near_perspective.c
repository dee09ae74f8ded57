/* clause: GL 2.1 §2.12 clipping a triangle with a vertex behind the eye against the near plane (perspective); mesa-behaviour.md §4.1 clipping */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 30);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex3f(-3, -1.5f, -6);
    glColor3f(0, 1, 0); glVertex3f(3, -1.2f, -5);
    glColor3f(0, 0, 1); glVertex3f(0.2f, -0.6f, 2);   /* behind the eye */
    glEnd();
    for (int y = 1; y < 64; y += 9) case_print_pixel(32, y);
    return case_finish();
}
