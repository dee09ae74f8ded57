/* clause: GL 2.1 §4.2.3 glClear of colour/depth/stencil with glClearColor/glClearDepth/glClearStencil (clear colour clamped), bad mask bits give GL_INVALID_VALUE */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    glClearColor(1.5f, -0.5f, 0.3f, 0.7f);
    glClearDepth(0.3);
    glClearStencil(0x1FF);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    GLubyte p[4], s;
    GLuint z;
    glReadPixels(3, 3, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    glReadPixels(3, 3, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z);
    glReadPixels(3, 3, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s);
    printf("colour %u %u %u %u depth 0x%08x stencil %u\n", p[0], p[1], p[2], p[3], z, s);
    glClear(0x00000001);
    case_errors("glClear(1)");
    glClearColor(0, 0.25f, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    GLint sv;
    glGetIntegerv(GL_STENCIL_CLEAR_VALUE, &sv);
    printf("GL_STENCIL_CLEAR_VALUE %d\n", sv);
    return case_finish();
}
