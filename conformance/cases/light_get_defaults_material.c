/* clause: GL 2.1 table 6.10 material defaults for GL_FRONT and GL_BACK: ambient 0.2, diffuse 0.8, specular/emission (0,0,0,1), shininess 0, colour indexes; mesa-behaviour.md §2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    GLfloat v[4];
    GLint iv[4];
    (void)v;
    (void)iv;
    static const GLenum faces[2] = {GL_FRONT, GL_BACK};
    for (int f = 0; f < 2; f++) {
        printf("%s\n", f ? "back" : "front");
        glGetMaterialfv(faces[f], GL_AMBIENT, v); lc_print("  ambient", v, 4);
        glGetMaterialfv(faces[f], GL_DIFFUSE, v); lc_print("  diffuse", v, 4);
        glGetMaterialfv(faces[f], GL_SPECULAR, v); lc_print("  specular", v, 4);
        glGetMaterialfv(faces[f], GL_EMISSION, v); lc_print("  emission", v, 4);
        glGetMaterialfv(faces[f], GL_SHININESS, v); lc_print("  shininess", v, 1);
        glGetMaterialiv(faces[f], GL_SHININESS, iv); lc_printi("  shininess (int)", iv, 1);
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
