/* clause: GL 2.1 §3.5.1 (eq. 3.9) perspective-correct colour interpolation; mesa-behaviour.md §4.1 */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex3f(-0.9f, -0.9f, -1.1f);
    glColor3f(0, 1, 0); glVertex3f(8.0f, -8.0f, -9.5f);
    glColor3f(0, 0, 1); glVertex3f(-0.2f, 0.9f, -1.2f);
    glEnd();
    for (int x = 2; x < 64; x += 6) case_print_pixel(x, 10);
    return case_finish();
}
