/* Depth-test cases (depth_func_*.c): a red ramp from z=-1 (left) to z=+1 (right) drawn with GL_LESS, then
 * with the function under test a green band at constant z=0 and, in the top band, the same ramp again in
 * blue (so GL_EQUAL must pass everywhere there). GL 2.1 §4.1.6 depth buffer test; mesa-behaviour.md §3 depth. */
#ifndef FIXEDGL_DEPTH_H
#define FIXEDGL_DEPTH_H
#include "case.h"
static void depth_ramp(float y0, float y1) {
    glBegin(GL_TRIANGLE_STRIP);
    glVertex3f(-1, y0, -1); glVertex3f(1, y0, 1); glVertex3f(-1, y1, -1); glVertex3f(1, y1, 1);
    glEnd();
}
static int depth_case(int argc, char **argv, GLenum func) {
    case_begin(argc, argv, 64, 64);
    glEnable(GL_DEPTH_TEST);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(1, 0, 0);
    depth_ramp(-1, 1);
    glDepthFunc(func);
    glColor3f(0, 1, 0);
    glBegin(GL_TRIANGLE_STRIP);
    glVertex3f(-1, -0.5f, 0); glVertex3f(1, -0.5f, 0); glVertex3f(-1, 0.5f, 0); glVertex3f(1, 0.5f, 0);
    glEnd();
    glColor3f(0, 0, 1);
    depth_ramp(0.5f, 1);
    glColor3f(1, 1, 1);
    glBegin(GL_TRIANGLE_STRIP); /* bottom band: against the cleared depth 1.0, at z = 1 exactly and below */
    glVertex3f(-1, -1, 1); glVertex3f(0, -1, 1); glVertex3f(-1, -0.75f, 1); glVertex3f(0, -0.75f, 1);
    glEnd();
    GLint f;
    glGetIntegerv(GL_DEPTH_FUNC, &f);
    printf("GL_DEPTH_FUNC: 0x%04x\n", f);
    for (int x = 1; x < 64; x += 9) {
        GLuint z;
        glReadPixels(x, 32, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z);
        printf("depth at %d,32: 0x%08x\n", x, z);
    }
    return case_finish();
}
#endif
