/* clause: GL 2.1 §2.14.1 negative kc, kl or kq gives GL_INVALID_VALUE and is not stored; 0 is accepted; mesa-behaviour.md §2 errors */
#include "light_common.h"
#define TRY(call) do { call; case_errors(#call); } while (0)
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    GLfloat v[4] = {0.5f, 0.5f, 0.5f, 1};
    GLint iv[4] = {0, 0, 0, 0};
    (void)v;
    (void)iv;
    printf("start\n");
    static const GLenum p[3] = {GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION};
    static const char *n[3] = {"kc", "kl", "kq"};
    for (int i = 0; i < 3; i++) {
        glLightf(GL_LIGHT0, p[i], 2.0f);
        case_errors("set 2");
        glLightf(GL_LIGHT0, p[i], -0.5f);
        case_errors(n[i]);
        glGetLightfv(GL_LIGHT0, p[i], v);
        lc_print("  stored after -0.5", v, 1);
        glLightf(GL_LIGHT0, p[i], 0.0f);
        case_errors("set 0");
        glGetLightfv(GL_LIGHT0, p[i], v);
        lc_print("  stored after 0", v, 1);
    }
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1.0f);
    printf("end\n");
    /* a lit cell with whatever state survived */
    lc_grid(1, 1, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_cell(0, 0, 0, 0, -3, 1, 0);
    return case_finish();
}
