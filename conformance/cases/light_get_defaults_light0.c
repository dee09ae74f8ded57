/* clause: GL 2.1 table 6.10 GL_LIGHT0 defaults via glGetLightfv: ambient (0,0,0,1), diffuse/specular (1,1,1,1), position (0,0,1,0), spot (0,0,-1), 0/180, 1/0/0; mesa-behaviour.md §2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    GLfloat v[4];
    GLint iv[4];
    (void)v;
    (void)iv;
    static const struct { GLenum p; const char *n; int k; } q[] = {
        {GL_AMBIENT, "ambient", 4}, {GL_DIFFUSE, "diffuse", 4}, {GL_SPECULAR, "specular", 4},
        {GL_POSITION, "position", 4}, {GL_SPOT_DIRECTION, "spot direction", 3}, {GL_SPOT_EXPONENT, "spot exponent", 1},
        {GL_SPOT_CUTOFF, "spot cutoff", 1}, {GL_CONSTANT_ATTENUATION, "kc", 1}, {GL_LINEAR_ATTENUATION, "kl", 1},
        {GL_QUADRATIC_ATTENUATION, "kq", 1}};
    for (unsigned i = 0; i < sizeof q / sizeof q[0]; i++) {
        glGetLightfv(GL_LIGHT0, q[i].p, v);
        lc_print(q[i].n, v, q[i].k);
        glGetLightiv(GL_LIGHT0, q[i].p, iv);
        if (q[i].p == GL_POSITION || q[i].k == 1 || q[i].p == GL_SPOT_DIRECTION) lc_printi(q[i].n, iv, q[i].k);
    }
    printf("light0 enabled %d\n", glIsEnabled(GL_LIGHT0));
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
