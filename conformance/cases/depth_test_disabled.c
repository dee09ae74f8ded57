/* clause: GL 2.1 §4.1.6 with GL_DEPTH_TEST disabled the depth buffer is neither tested nor written; mesa-behaviour.md §3 depth */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    glClearDepth(0.5);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(0, 0, 1);
    glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex3f(-1, -1, 0.9f); glVertex3f(1, -1, 0.9f); glVertex3f(0, 1, 0.9f);
    glEnd();
    GLuint z;
    glReadPixels(16, 16, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z);
    printf("depth at 16,16: 0x%08x; enabled %d\n", z, glIsEnabled(GL_DEPTH_TEST));
    return case_finish();
}
