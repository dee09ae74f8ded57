/* clause: GL 2.1 §2.14.2/§6.1.8 glMaterial with a bad face, and glGetMaterial with GL_FRONT_AND_BACK, give GL_INVALID_ENUM; mesa-behaviour.md §2 errors */
#include "light_common.h"
#define TRY(call) do { call; case_errors(#call); } while (0)
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    GLfloat v[4] = {0.5f, 0.5f, 0.5f, 1};
    GLint iv[4] = {0, 0, 0, 0};
    (void)v;
    (void)iv;
    printf("start\n");
    TRY(glMaterialfv(GL_LEFT, GL_DIFFUSE, v));
    TRY(glMaterialf(GL_FRONT_LEFT, GL_SHININESS, 3.0f));
    TRY(glMaterialfv(GL_LIGHT0, GL_AMBIENT, v));
    TRY(glGetMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, v));
    TRY(glGetMaterialiv(GL_FRONT_AND_BACK, GL_SHININESS, iv));
    TRY(glGetMaterialfv(GL_LEFT, GL_DIFFUSE, v));
    lc_print("v after the failing glGetMaterialfv calls (unchanged)", v, 4);
    lc_printi("iv after the failing glGetMaterialiv call (unchanged)", iv, 4);
    TRY(glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, v));
    TRY(glMaterialfv(GL_BACK, GL_DIFFUSE, v));
    printf("end\n");
    /* a lit cell with whatever state survived */
    lc_grid(1, 1, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_cell(0, 0, 0, 0, -3, 1, 0);
    return case_finish();
}
