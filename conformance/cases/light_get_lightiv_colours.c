/* clause: GL 2.1 §2.14.1/table 2.9 glLightiv colours use (2c+1)/(2^32-1): INT_MAX→1, 2^30→0.5, 0→2.33e-10, -INT_MAX→-1; glGetLightiv maps back; mesa-behaviour.md §2 integer forms */
#include "light_common.h"
#include <limits.h>
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    GLfloat v[4];
    GLint iv[4];
    (void)v;
    (void)iv;
    GLint c[4] = {INT_MAX, 1 << 30, 0, -INT_MAX};
    glLightiv(GL_LIGHT0, GL_DIFFUSE, c);
    glGetLightfv(GL_LIGHT0, GL_DIFFUSE, v);
    printf("diffuse from ints: %.6f %.6f %.5e %.6f\n", v[0], v[1], v[2], v[3]);
    glGetLightiv(GL_LIGHT0, GL_DIFFUSE, iv);
    lc_printi("diffuse as ints", iv, 4);
    lc_light4(GL_LIGHT0, GL_AMBIENT, 0.5f, 0.25f, 0.0f, 1.0f);
    glGetLightiv(GL_LIGHT0, GL_AMBIENT, iv);
    lc_printi("ambient (0.5,0.25,0,1) as ints", iv, 4);
    lc_light4(GL_LIGHT0, GL_SPECULAR, -0.5f, -1.0f, 0.75f, 0.1f);
    glGetLightiv(GL_LIGHT0, GL_SPECULAR, iv);
    lc_printi("specular (-0.5,-1,0.75,0.1) as ints", iv, 4);
    GLint half[4] = {1 << 30, 1 << 30, 1 << 30, INT_MAX};
    glLightiv(GL_LIGHT0, GL_DIFFUSE, half); /* leave a visible 0.5 diffuse for the cell */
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
