/* clause: GL 2.1 §2.5 + §2.14.1 an unknown pname to glLight/glGetLight/glMaterial/glGetMaterial gives GL_INVALID_ENUM; mesa-behaviour.md §2 errors */
#include "light_common.h"
#define TRY(call) do { call; case_errors(#call); } while (0)
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    GLfloat v[4] = {0.5f, 0.5f, 0.5f, 1};
    GLint iv[4] = {0, 0, 0, 0};
    (void)v;
    (void)iv;
    printf("start\n");
    TRY(glLightf(GL_LIGHT0, GL_SHININESS, 1.0f));
    TRY(glLightfv(GL_LIGHT0, GL_EMISSION, v));
    TRY(glLightfv(GL_LIGHT0, GL_TEXTURE_2D, v));
    TRY(glGetLightfv(GL_LIGHT0, GL_EMISSION, v));
    TRY(glGetLightiv(GL_LIGHT0, GL_SHININESS, iv));
    TRY(glMaterialf(GL_FRONT, GL_SPOT_CUTOFF, 1.0f));
    TRY(glMaterialfv(GL_FRONT, GL_POSITION, v));
    TRY(glGetMaterialfv(GL_FRONT, GL_POSITION, v));
    TRY(glGetMaterialiv(GL_FRONT, GL_SPOT_EXPONENT, iv));
    printf("end\n");
    /* a lit cell with whatever state survived */
    lc_grid(1, 1, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_cell(0, 0, 0, 0, -3, 1, 0);
    return case_finish();
}
