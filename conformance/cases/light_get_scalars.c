/* clause: GL 2.1 §2.14.1 scalar light parameters round-trip through glLightf/glGetLightfv (exponent 128, cutoff 0 and 90, attenuation), and glMaterialf shininess 128; mesa-behaviour.md §2 */
#include "light_common.h"
#include <limits.h>
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    GLfloat v[4];
    GLint iv[4];
    (void)v;
    (void)iv;
    glLightf(GL_LIGHT3, GL_SPOT_EXPONENT, 128.0f); glGetLightfv(GL_LIGHT3, GL_SPOT_EXPONENT, v); lc_print("exponent 128", v, 1);
    glLightf(GL_LIGHT3, GL_SPOT_CUTOFF, 0.0f); glGetLightfv(GL_LIGHT3, GL_SPOT_CUTOFF, v); lc_print("cutoff 0", v, 1);
    glLightf(GL_LIGHT3, GL_SPOT_CUTOFF, 90.0f); glGetLightfv(GL_LIGHT3, GL_SPOT_CUTOFF, v); lc_print("cutoff 90", v, 1);
    glLightf(GL_LIGHT3, GL_SPOT_CUTOFF, 12.345f); glGetLightfv(GL_LIGHT3, GL_SPOT_CUTOFF, v); lc_print("cutoff 12.345", v, 1);
    glLightf(GL_LIGHT3, GL_CONSTANT_ATTENUATION, 0.0f); glGetLightfv(GL_LIGHT3, GL_CONSTANT_ATTENUATION, v); lc_print("kc 0", v, 1);
    glLightf(GL_LIGHT3, GL_LINEAR_ATTENUATION, 1000.0f); glGetLightfv(GL_LIGHT3, GL_LINEAR_ATTENUATION, v); lc_print("kl 1000", v, 1);
    glLightf(GL_LIGHT3, GL_QUADRATIC_ATTENUATION, 0.001f); glGetLightfv(GL_LIGHT3, GL_QUADRATIC_ATTENUATION, v); lc_print("kq 0.001", v, 1);
    glMaterialf(GL_BACK, GL_SHININESS, 128.0f); glGetMaterialfv(GL_BACK, GL_SHININESS, v); lc_print("back shininess 128", v, 1);
    glGetMaterialfv(GL_FRONT, GL_SHININESS, v); lc_print("front shininess untouched", v, 1);
    GLfloat sv[2] = {64.0f, 0};
    glMaterialfv(GL_FRONT_AND_BACK, GL_SHININESS, sv); glGetMaterialfv(GL_FRONT, GL_SHININESS, v); lc_print("front shininess 64 (fv)", v, 1);
    case_errors("queries");
    /* a lit cell with whatever state the queries left */
    lc_grid(1, 1, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_prepare_identity();
    glLoadIdentity();
    lc_cell(0, 0, 0, 0, -3, 1, 0);
    return case_finish();
}
