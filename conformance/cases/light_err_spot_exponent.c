/* clause: GL 2.1 §2.14.1 GL_SPOT_EXPONENT outside [0,128] gives GL_INVALID_VALUE and is not stored; 0 and 128 are accepted; mesa-behaviour.md §2 errors */
#include "light_common.h"
#define TRY(call) do { call; case_errors(#call); } while (0)
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    GLfloat v[4] = {0.5f, 0.5f, 0.5f, 1};
    GLint iv[4] = {0, 0, 0, 0};
    (void)v;
    (void)iv;
    printf("start\n");
    static const float e[6] = {-1, 129, 128.5f, 0, 128, 7};
    for (int i = 0; i < 6; i++) {
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, e[i]);
        char w[64];
        snprintf(w, sizeof w, "exponent %.3f", e[i]);
        case_errors(w);
        glGetLightfv(GL_LIGHT0, GL_SPOT_EXPONENT, v);
        lc_print("  stored", v, 1);
    }
    printf("end\n");
    /* a lit cell with whatever state survived */
    lc_grid(1, 1, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_cell(0, 0, 0, 0, -3, 1, 0);
    return case_finish();
}
