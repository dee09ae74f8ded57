/* clause: GL 2.1 §2.5 glGetError returns one recorded error and resets it; a failed call has no effect on state */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    glEnable(0x1234);             /* INVALID_ENUM */
    glViewport(0, 0, -1, -1);     /* INVALID_VALUE */
    glPopMatrix();                /* STACK_UNDERFLOW */
    GLenum e1 = glGetError();
    GLenum e2 = glGetError();
    GLenum e3 = glGetError();
    printf("first 0x%04x, then 0x%04x, then 0x%04x\n", e1, e2, e3);
    glDepthFunc(0x1234);
    GLint f;
    glGetIntegerv(GL_DEPTH_FUNC, &f);
    printf("GL_DEPTH_FUNC after bad call: 0x%04x\n", f);
    case_errors("end");
    return case_finish();
}
