/* clause: GL 2.1 table 6.10 GL_LIGHT1..7 defaults: diffuse and specular (0,0,0,1), otherwise as GL_LIGHT0; mesa-behaviour.md §2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    GLfloat v[4];
    GLint iv[4];
    (void)v;
    (void)iv;
    for (int l = 1; l < 8; l++) {
        GLenum L = GL_LIGHT0 + l;
        printf("light%d enabled %d\n", l, glIsEnabled(L));
        glGetLightfv(L, GL_AMBIENT, v); lc_print("  ambient", v, 4);
        glGetLightfv(L, GL_DIFFUSE, v); lc_print("  diffuse", v, 4);
        glGetLightfv(L, GL_SPECULAR, v); lc_print("  specular", v, 4);
        glGetLightfv(L, GL_POSITION, v); lc_print("  position", v, 4);
        glGetLightfv(L, GL_SPOT_DIRECTION, v); lc_print("  spot direction", v, 3);
        glGetLightfv(L, GL_SPOT_EXPONENT, v); lc_print("  spot exponent", v, 1);
        glGetLightfv(L, GL_SPOT_CUTOFF, v); lc_print("  spot cutoff", v, 1);
        glGetLightfv(L, GL_CONSTANT_ATTENUATION, v); lc_print("  kc", v, 1);
        glGetLightfv(L, GL_LINEAR_ATTENUATION, v); lc_print("  kl", v, 1);
        glGetLightfv(L, GL_QUADRATIC_ATTENUATION, v); lc_print("  kq", v, 1);
    }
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
