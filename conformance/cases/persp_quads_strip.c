/* clause: GL 2.1 §3.5.1 perspective-correct colour on GL_QUADS and GL_QUAD_STRIP under glFrustum (split per mesa-behaviour.md §4.1), depth-tested */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.6, 0.6, 1, 40);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_QUADS); /* a floor receding to z=-30 */
    glColor3f(1, 0, 0); glVertex3f(-2, -1, -1.5f);
    glColor3f(0, 1, 0); glVertex3f(2, -1, -1.5f);
    glColor3f(0, 0, 1); glVertex3f(2, -1, -30);
    glColor3f(1, 1, 1); glVertex3f(-2, -1, -30);
    glEnd();
    glBegin(GL_QUAD_STRIP); /* a wall bent in depth */
    for (int i = 0; i < 5; i++) {
        float x = -1.8f + 0.9f * i, z = -3 - 2.5f * (i & 1) - 0.5f * i;
        glColor3f(i / 4.0f, 0.2f, 1 - i / 4.0f); glVertex3f(x, -0.2f, z);
        glColor3f(0.2f, 1 - i / 4.0f, i / 4.0f); glVertex3f(x, 1.2f, z);
    }
    glEnd();
    for (int y = 3; y < 64; y += 10) case_print_pixel(40, y);
    return case_finish();
}
