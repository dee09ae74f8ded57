/* clause: GL 2.1 §2.14.1 glLightModeliv(GL_LIGHT_MODEL_AMBIENT) uses (2c+1)/(2^32-1); glLightModeli booleans and COLOR_CONTROL; mesa-behaviour.md §2 */
#include "light_common.h"
#include <limits.h>
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    GLfloat v[4];
    GLint iv[4];
    (void)v;
    (void)iv;
    GLint c[4] = {1 << 30, INT_MAX, -INT_MAX, INT_MAX};
    glLightModeliv(GL_LIGHT_MODEL_AMBIENT, c);
    glGetFloatv(GL_LIGHT_MODEL_AMBIENT, v); lc_print("model ambient from ints", v, 4);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, iv); printf("color control 0x%04x\n", iv[0]);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, iv); printf("color control 0x%04x\n", iv[0]);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 7);
    glGetIntegerv(GL_LIGHT_MODEL_TWO_SIDE, iv); printf("two side after 7: %d\n", iv[0]);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0);
    glGetIntegerv(GL_LIGHT_MODEL_TWO_SIDE, iv); printf("two side after 0: %d\n", iv[0]);
    GLint q[4] = {1 << 29, 1 << 29, 1 << 29, INT_MAX};
    glLightModeliv(GL_LIGHT_MODEL_AMBIENT, q); /* 0.25 ambient for the cell */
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
