/* clause: GL 2.1 §4.2.2 glDepthMask(GL_FALSE) keeps the depth buffer, the colour is still written; mesa-behaviour.md §3 depth */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glEnable(GL_DEPTH_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDepthMask(GL_FALSE);
    glColor3f(1, 0, 0);
    glRectf(-0.8f, -0.8f, 0.2f, 0.2f);        /* z = 0, depth not written */
    glDepthMask(GL_TRUE);
    glColor3f(0, 1, 0);
    glBegin(GL_QUADS);
    glVertex3f(-0.2f, -0.2f, 0.5f); glVertex3f(0.8f, -0.2f, 0.5f); glVertex3f(0.8f, 0.8f, 0.5f); glVertex3f(-0.2f, 0.8f, 0.5f);
    glEnd();
    GLboolean m;
    glGetBooleanv(GL_DEPTH_WRITEMASK, &m);
    printf("GL_DEPTH_WRITEMASK: %d\n", m);
    GLuint z[2];
    glReadPixels(16, 16, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z[0]);
    glReadPixels(40, 40, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z[1]);
    printf("depth at 16,16: 0x%08x, at 40,40: 0x%08x\n", z[0], z[1]);
    /* a clear with the mask off leaves depth alone */
    glDepthMask(GL_FALSE);
    glClearDepth(0.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glReadPixels(40, 40, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z[1]);
    printf("after masked clear, depth at 40,40: 0x%08x\n", z[1]);
    return case_finish();
}
