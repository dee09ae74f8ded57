/* clause: GL 2.1 §2.14.2/table 2.9 glMaterialiv colours use (2c+1)/(2^32-1); glGetMaterialiv maps back and rounds shininess to nearest; mesa-behaviour.md §2 integer forms */
#include "light_common.h"
#include <limits.h>
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    GLfloat v[4];
    GLint iv[4];
    (void)v;
    (void)iv;
    GLint c[4] = {INT_MAX, 1 << 30, 0, -INT_MAX};
    glMaterialiv(GL_FRONT, GL_AMBIENT, c);
    glGetMaterialfv(GL_FRONT, GL_AMBIENT, v);
    printf("ambient from ints: %.6f %.6f %.5e %.6f\n", v[0], v[1], v[2], v[3]);
    glGetMaterialiv(GL_FRONT, GL_AMBIENT, iv);
    lc_printi("ambient as ints", iv, 4);
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.5f, 0.25f, 0.75f, 1.0f);
    glGetMaterialiv(GL_FRONT, GL_DIFFUSE, iv);
    lc_printi("diffuse (0.5,0.25,0.75,1) as ints", iv, 4);
    static const float sh[5] = {10.4f, 10.5f, 10.6f, 0.49f, 127.7f};
    for (int i = 0; i < 5; i++) {
        glMaterialf(GL_FRONT, GL_SHININESS, sh[i]);
        glGetMaterialiv(GL_FRONT, GL_SHININESS, iv);
        printf("shininess %.2f as int %d\n", sh[i], iv[0]);
    }
    glMateriali(GL_FRONT, GL_SHININESS, 33);
    glGetMaterialfv(GL_FRONT, GL_SHININESS, v);
    lc_print("glMateriali shininess 33", v, 1);
    GLint e[4] = {1 << 29, 0, 0, INT_MAX};
    glMaterialiv(GL_FRONT, GL_EMISSION, e);
    glGetMaterialfv(GL_FRONT, GL_EMISSION, v);
    printf("emission from ints: %.6f %.5e %.5e %.6f\n", v[0], v[1], v[2], v[3]);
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
