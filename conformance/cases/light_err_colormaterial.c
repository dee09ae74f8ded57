/* clause: GL 2.1 §2.14.3 glColorMaterial with GL_SHININESS or a bad face gives GL_INVALID_ENUM and leaves the state; mesa-behaviour.md §1.5, §2 */
#include "light_common.h"
#define TRY(call) do { call; case_errors(#call); } while (0)
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    GLfloat v[4] = {0.5f, 0.5f, 0.5f, 1};
    GLint iv[4] = {0, 0, 0, 0};
    (void)v;
    (void)iv;
    printf("start\n");
    TRY(glColorMaterial(GL_FRONT, GL_SHININESS));
    TRY(glColorMaterial(GL_FRONT, GL_POSITION));
    TRY(glColorMaterial(GL_LEFT, GL_DIFFUSE));
    GLint f, m;
    glGetIntegerv(GL_COLOR_MATERIAL_FACE, &f);
    glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, &m);
    printf("face 0x%04x parameter 0x%04x\n", f, m);
    TRY(glColorMaterial(GL_FRONT, GL_EMISSION));
    TRY(glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE));
    printf("end\n");
    /* a lit cell with whatever state survived */
    lc_grid(1, 1, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_cell(0, 0, 0, 0, -3, 1, 0);
    return case_finish();
}
