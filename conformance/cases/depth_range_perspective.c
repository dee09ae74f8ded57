/* clause: GL 2.1 §2.11.1 glDepthRange with a perspective projection; two interpenetrating triangles depth-tested under a reversed range (glDepthRange(1,0) with GL_GREATER); mesa-behaviour.md §3 depth */
#include "case.h"
static void scene(void) {
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex3f(-1.5f, -1, -2); glVertex3f(1.5f, -1, -6); glVertex3f(0, 1.5f, -4);
    glColor3f(0, 1, 0); glVertex3f(-1.5f, 0.8f, -6); glVertex3f(1.5f, 0.8f, -2); glVertex3f(0, -1.5f, -4);
    glEnd();
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 32);
    glMatrixMode(GL_PROJECTION);
    gluPerspective(60, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_DEPTH_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glViewport(0, 0, 32, 32);
    glDepthRange(0.2, 0.6);
    scene();
    GLuint z;
    glReadPixels(16, 16, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z);
    printf("range 0.2..0.6 depth at 16,16: 0x%08x\n", z);
    glViewport(32, 0, 32, 32);
    glDepthRange(1, 0);
    glClearDepth(0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDepthFunc(GL_GREATER);
    scene();
    glReadPixels(48, 16, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z);
    printf("range 1..0 depth at 48,16: 0x%08x\n", z);
    return case_finish();
}
