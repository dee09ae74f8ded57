/* clause: GL 2.1 §2.14.1 GL_SPOT_CUTOFF outside [0,90] and != 180 gives GL_INVALID_VALUE and is not stored; 0, 90 and 180 are accepted; mesa-behaviour.md §2 errors */
#include "light_common.h"
#define TRY(call) do { call; case_errors(#call); } while (0)
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    GLfloat v[4] = {0.5f, 0.5f, 0.5f, 1};
    GLint iv[4] = {0, 0, 0, 0};
    (void)v;
    (void)iv;
    printf("start\n");
    static const float c[9] = {-1, 91, 179, 180.5f, -0.001f, 0, 90, 180, 45};
    for (int i = 0; i < 9; i++) {
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, c[i]);
        char w[64];
        snprintf(w, sizeof w, "cutoff %.3f", c[i]);
        case_errors(w);
        glGetLightfv(GL_LIGHT0, GL_SPOT_CUTOFF, v);
        lc_print("  stored", v, 1);
    }
    TRY(glLighti(GL_LIGHT0, GL_SPOT_CUTOFF, 100));
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180);
    printf("end\n");
    /* a lit cell with whatever state survived */
    lc_grid(1, 1, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_cell(0, 0, 0, 0, -3, 1, 0);
    return case_finish();
}
