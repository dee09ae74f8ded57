/* clause: GL 2.1 §2.11.1 zero-size viewport draws nothing; negative width/height is GL_INVALID_VALUE; GL_MAX_VIEWPORT_DIMS; mesa-behaviour.md §4.1 viewport */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    glViewport(4, 4, 0, 0);
    glColor3f(1, 1, 1);
    glRectf(-1, -1, 1, 1);
    GLint vp[4], dims[2];
    glGetIntegerv(GL_VIEWPORT, vp);
    case_print4i("after glViewport(4,4,0,0)", vp);
    glViewport(1, 2, -3, 4);
    case_errors("glViewport(1,2,-3,4)");
    glGetIntegerv(GL_VIEWPORT, vp);
    case_print4i("viewport kept", vp);
    glViewport(0, 0, 16, 0);
    glRectf(-1, -1, 1, 1);
    glViewport(8, 8, 16, 16);
    glColor3f(0, 1, 0);
    glRectf(-1, -1, 1, 1);
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, dims);
    printf("GL_MAX_VIEWPORT_DIMS %d %d\n", dims[0], dims[1]);
    return case_finish();
}
