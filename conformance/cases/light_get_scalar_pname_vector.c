/* clause: Mesa accepts glLightf/glLighti/glLightModelf with a vector pname (GL_AMBIENT etc.): sets (v,0,0,0) without an error; mesa-behaviour.md §2 silent acceptance */
#include "light_common.h"
#include <limits.h>
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    GLfloat v[4];
    GLint iv[4];
    (void)v;
    (void)iv;
    glLightf(GL_LIGHT0, GL_AMBIENT, 0.5f);
    case_errors("glLightf(GL_AMBIENT)");
    glGetLightfv(GL_LIGHT0, GL_AMBIENT, v); lc_print("light ambient", v, 4);
    /* glMaterialf with a vector pname is left out: Mesa reads 4 floats from &param, so the other three are
     * whatever follows on the stack (not reproducible) */
    glLightModelf(GL_LIGHT_MODEL_AMBIENT, 0.3f);
    case_errors("glLightModelf(GL_LIGHT_MODEL_AMBIENT)");
    glGetFloatv(GL_LIGHT_MODEL_AMBIENT, v); lc_print("model ambient", v, 4);
    glLighti(GL_LIGHT0, GL_DIFFUSE, 1);
    case_errors("glLighti(GL_DIFFUSE)");
    glGetLightfv(GL_LIGHT0, GL_DIFFUSE, v); lc_print("light diffuse after glLighti(1)", v, 4);
    glMaterialfv(GL_FRONT, GL_COLOR_INDEXES, v);
    case_errors("glMaterialfv(GL_COLOR_INDEXES)");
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
