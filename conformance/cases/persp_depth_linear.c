/* clause: GL 2.1 §3.5.1 depth interpolated linearly in window space, colour perspective-correct; mesa-behaviour.md §3 depth, §4.1 */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60, 1, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_TRIANGLE_STRIP);
    glColor3f(1, 1, 1); glVertex3f(-1.3f, -1, -1.5f);
    glColor3f(1, 1, 1); glVertex3f(1.3f, -1, -1.5f);
    glColor3f(0, 0, 0); glVertex3f(-1.3f, -1, -15);
    glColor3f(0, 0, 0); glVertex3f(1.3f, -1, -15);
    glEnd();
    for (int y = 1; y < 32; y += 3) {
        GLuint z;
        GLubyte p[4];
        glReadPixels(32, y, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z);
        glReadPixels(32, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
        printf("y %2d: depth 0x%08x colour %u\n", y, z, p[0]);
    }
    return case_finish();
}
