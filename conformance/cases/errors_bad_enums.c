/* clause: GL 2.1 §2.5 GL errors: GL_INVALID_ENUM for bad enums (glBegin, glEnable, glShadeModel, glDepthFunc, glCullFace, glFrontFace, glGet, glMatrixMode); mesa-behaviour.md §2 errors */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    glBegin(0x1234); case_errors("glBegin(0x1234)");
    glEnd(); case_errors("glEnd after failed glBegin");
    glEnable(0x1234); case_errors("glEnable(0x1234)");
    glDisable(GL_LIGHT0 + 8); case_errors("glDisable(GL_LIGHT8)");
    glShadeModel(GL_LINE); case_errors("glShadeModel(GL_LINE)");
    glDepthFunc(GL_FRONT); case_errors("glDepthFunc(GL_FRONT)");
    glCullFace(GL_LEFT); case_errors("glCullFace(GL_LEFT)");
    glFrontFace(GL_FRONT); case_errors("glFrontFace(GL_FRONT)");
    GLint v = -3;
    glGetIntegerv(0x1234, &v); case_errors("glGetIntegerv(0x1234)");
    printf("value untouched: %d\n", v);
    glMatrixMode(GL_FRONT); case_errors("glMatrixMode(GL_FRONT)");
    glDrawArrays(0x99, 0, 3); case_errors("glDrawArrays(0x99)");
    glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, NULL); case_errors("glDrawElements type GL_FLOAT");
    glEnableClientState(GL_LIGHT0); case_errors("glEnableClientState(GL_LIGHT0)");
    printf("glIsEnabled(0x1234): %d\n", glIsEnabled(0x1234)); case_errors("glIsEnabled(0x1234)");
    printf("glGetString(0x1234) is NULL: %d\n", glGetString(0x1234) == NULL); case_errors("glGetString(0x1234)");
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_LESS); case_errors("glHint bad mode");
    glPolygonMode(GL_FRONT, GL_TRIANGLES); case_errors("glPolygonMode bad mode");
    return case_finish();
}
