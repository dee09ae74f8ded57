/* clause: GL 2.1 §2.14.7/§3.5.1 glShadeModel, glFrontFace and glCullFace with a bad enum give GL_INVALID_ENUM and leave the state; mesa-behaviour.md §2 errors */
#include "light_common.h"
#define TRY(call) do { call; case_errors(#call); } while (0)
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    GLfloat v[4] = {0.5f, 0.5f, 0.5f, 1};
    GLint iv[4] = {0, 0, 0, 0};
    (void)v;
    (void)iv;
    printf("start\n");
    TRY(glShadeModel(GL_FRONT));
    TRY(glShadeModel(0));
    TRY(glFrontFace(GL_FRONT));
    TRY(glCullFace(GL_CCW));
    TRY(glCullFace(GL_LEFT));
    glGetIntegerv(GL_SHADE_MODEL, iv); printf("shade model 0x%04x\n", iv[0]);
    glGetIntegerv(GL_FRONT_FACE, iv); printf("front face 0x%04x\n", iv[0]);
    glGetIntegerv(GL_CULL_FACE_MODE, iv); printf("cull face 0x%04x\n", iv[0]);
    TRY(glShadeModel(GL_FLAT));
    TRY(glFrontFace(GL_CW));
    TRY(glCullFace(GL_FRONT_AND_BACK));
    TRY(glFrontFace(GL_CCW));
    printf("end\n");
    /* a lit cell with whatever state survived */
    lc_grid(1, 1, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_cell(0, 0, 0, 0, -3, 1, 0);
    return case_finish();
}
