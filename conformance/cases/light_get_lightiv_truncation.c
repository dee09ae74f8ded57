/* clause: GL 2.1 §6.1.2 glGetLightiv of positions, directions and scalars converts float to int by truncation; glLighti/glLightiv scalars and positions convert plainly; mesa-behaviour.md §2 integer forms */
#include "light_common.h"
#include <limits.h>
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    GLfloat v[4];
    GLint iv[4];
    (void)v;
    (void)iv;
    lc_light4(GL_LIGHT0, GL_POSITION, 1.7f, -2.7f, 3.5f, 1.0f);
    glGetLightiv(GL_LIGHT0, GL_POSITION, iv); lc_printi("position (1.7,-2.7,3.5,1)", iv, 4);
    lc_light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0.9f, -0.9f, -1.99f, 0);
    glGetLightiv(GL_LIGHT0, GL_SPOT_DIRECTION, iv); lc_printi("spot direction (0.9,-0.9,-1.99)", iv, 3);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45.9f);
    glGetLightiv(GL_LIGHT0, GL_SPOT_CUTOFF, iv); lc_printi("cutoff 45.9", iv, 1);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 3.99f);
    glGetLightiv(GL_LIGHT0, GL_SPOT_EXPONENT, iv); lc_printi("exponent 3.99", iv, 1);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.75f);
    glGetLightiv(GL_LIGHT0, GL_CONSTANT_ATTENUATION, iv); lc_printi("kc 0.75", iv, 1);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 2.5f);
    glGetLightiv(GL_LIGHT0, GL_LINEAR_ATTENUATION, iv); lc_printi("kl 2.5", iv, 1);
    GLint p[4] = {3, -4, 5, 1};
    glLightiv(GL_LIGHT0, GL_POSITION, p);
    glGetLightfv(GL_LIGHT0, GL_POSITION, v); lc_print("glLightiv position (3,-4,5,1)", v, 4);
    glLighti(GL_LIGHT0, GL_SPOT_CUTOFF, 30);
    glGetLightfv(GL_LIGHT0, GL_SPOT_CUTOFF, v); lc_print("glLighti cutoff 30", v, 1);
    glLighti(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 2);
    glGetLightfv(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, v); lc_print("glLighti kq 2", v, 1);
    /* restore a visible light for the cell */
    lc_light4(GL_LIGHT0, GL_POSITION, 0, 0, 1, 0);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0);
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
