/* clause: GL 2.1 §2.5 + §2.14.1 GL_LIGHTn with n >= GL_MAX_LIGHTS (8) gives GL_INVALID_ENUM for glLight, glGetLight and glEnable; mesa-behaviour.md §2 errors */
#include "light_common.h"
#define TRY(call) do { call; case_errors(#call); } while (0)
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    GLfloat v[4] = {0.5f, 0.5f, 0.5f, 1};
    GLint iv[4] = {0, 0, 0, 0};
    (void)v;
    (void)iv;
    printf("start\n");
    TRY(glLightf(GL_LIGHT0 + 8, GL_SPOT_EXPONENT, 1.0f));
    TRY(glLightfv(GL_LIGHT0 + 8, GL_DIFFUSE, v));
    TRY(glLighti(GL_LIGHT0 + 9, GL_SPOT_CUTOFF, 10));
    TRY(glGetLightfv(GL_LIGHT0 + 8, GL_DIFFUSE, v));
    TRY(glGetLightiv(GL_LIGHT0 + 8, GL_DIFFUSE, iv));
    TRY(glEnable(GL_LIGHT0 + 8));
    TRY(glDisable(GL_LIGHT0 + 8));
    TRY(glIsEnabled(GL_LIGHT0 + 8));
    TRY(glLightf(GL_LIGHT7, GL_SPOT_EXPONENT, 1.0f));
    TRY(glEnable(GL_LIGHT7));
    TRY(glLightf(GL_TEXTURE_2D, GL_SPOT_EXPONENT, 1.0f));
    printf("end\n");
    /* a lit cell with whatever state survived */
    lc_grid(1, 1, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_cell(0, 0, 0, 0, -3, 1, 0);
    return case_finish();
}
