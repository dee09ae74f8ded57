/* clause: GL 2.1 §2.14.1 glLightModel with a bad pname, or COLOR_CONTROL not SINGLE_COLOR/SEPARATE_SPECULAR_COLOR, gives GL_INVALID_ENUM; mesa-behaviour.md §2 errors */
#include "light_common.h"
#define TRY(call) do { call; case_errors(#call); } while (0)
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    GLfloat v[4] = {0.5f, 0.5f, 0.5f, 1};
    GLint iv[4] = {0, 0, 0, 0};
    (void)v;
    (void)iv;
    printf("start\n");
    TRY(glLightModelf(GL_SHININESS, 1.0f));
    TRY(glLightModelfv(GL_DIFFUSE, v));
    TRY(glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_FRONT));
    TRY(glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, 0));
    glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, iv);
    printf("color control still 0x%04x\n", iv[0]);
    TRY(glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR));
    TRY(glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR));
    TRY(glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v));
    printf("end\n");
    /* a lit cell with whatever state survived */
    lc_grid(1, 1, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_cell(0, 0, 0, 0, -3, 1, 0);
    return case_finish();
}
