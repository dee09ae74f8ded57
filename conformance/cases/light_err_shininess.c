/* clause: GL 2.1 §2.14.2 GL_SHININESS outside [0,128] gives GL_INVALID_VALUE and the value is not stored; mesa-behaviour.md §2 errors */
#include "light_common.h"
#define TRY(call) do { call; case_errors(#call); } while (0)
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    GLfloat v[4] = {0.5f, 0.5f, 0.5f, 1};
    GLint iv[4] = {0, 0, 0, 0};
    (void)v;
    (void)iv;
    printf("start\n");
    static const float s[6] = {50, -1, 129, 128.01f, 128, 0};
    for (int i = 0; i < 6; i++) {
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, s[i]);
        char w[64];
        snprintf(w, sizeof w, "shininess %.3f", s[i]);
        case_errors(w);
        glGetMaterialfv(GL_FRONT, GL_SHININESS, v);
        lc_print("  front stored", v, 1);
        glGetMaterialfv(GL_BACK, GL_SHININESS, v);
        lc_print("  back stored", v, 1);
    }
    printf("end\n");
    /* a lit cell with whatever state survived */
    lc_grid(1, 1, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_cell(0, 0, 0, 0, -3, 1, 0);
    return case_finish();
}
