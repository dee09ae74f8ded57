/* clause: GL 2.1 §2.14.2 glMaterial face GL_FRONT, GL_BACK and GL_FRONT_AND_BACK set the matching material(s), seen with two-sided lighting; mesa-behaviour.md §1.3, §2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 32);
    lc_grid(4, 2, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    static const GLenum faces[4] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK, GL_FRONT};
    for (int k = 0; k < 4; k++) {
        lc_mat4(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.3f, 0.3f, 0.3f, 1);
        lc_mat4(faces[k], GL_DIFFUSE, 0.9f, 0.4f * k, 0.2f, 1);
        glNormal3f(0, 0, 1);
        lc_cell(k, 0, 0, 0, -3, 1, 0);
        glNormal3f(0, 0, -1);
        lc_cell(k, 1, 0, 0, -3, 1, 1);
        GLfloat f[4], b[4];
        glGetMaterialfv(GL_FRONT, GL_DIFFUSE, f);
        glGetMaterialfv(GL_BACK, GL_DIFFUSE, b);
        lc_print("front", f, 4);
        lc_print("back", b, 4);
    }
    return case_finish();
}
