/* clause: GL 2.1 §2.11.2 glPopMatrix at depth 1 gives GL_STACK_UNDERFLOW; the 32nd glPushMatrix on the modelview stack gives GL_STACK_OVERFLOW; a light set at the deepest level keeps its eye position; mesa-behaviour.md §2 errors */
#include "light_common.h"
#define TRY(call) do { call; case_errors(#call); } while (0)
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    GLfloat v[4] = {0.5f, 0.5f, 0.5f, 1};
    GLint iv[4] = {0, 0, 0, 0};
    (void)v;
    (void)iv;
    printf("start\n");
    GLint depth, maxd;
    glGetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH, &maxd);
    printf("max modelview depth %d\n", maxd);
    TRY(glPopMatrix());
    for (int i = 1; i < 40; i++) {
        glTranslatef(0.0f, 0.0f, 0.1f);
        glPushMatrix();
        GLenum e = glGetError();
        glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth);
        if (e != GL_NO_ERROR) { printf("push %d: error 0x%04x depth %d\n", i, e, depth); break; }
    }
    lc_light4(GL_LIGHT0, GL_POSITION, 0, 0, 0, 1);
    glGetLightfv(GL_LIGHT0, GL_POSITION, v); lc_print("light at the deepest level", v, 4);
    while (1) {
        glPopMatrix();
        GLenum e = glGetError();
        if (e != GL_NO_ERROR) { printf("pop: error 0x%04x\n", e); break; }
    }
    glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth); printf("depth %d\n", depth);
    glLoadIdentity();
    lc_light4(GL_LIGHT0, GL_POSITION, 0, 0, 1, 0);
    printf("end\n");
    /* a lit cell with whatever state survived */
    lc_grid(1, 1, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_cell(0, 0, 0, 0, -3, 1, 0);
    return case_finish();
}
