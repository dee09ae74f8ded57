/* clause: GL 2.1 §2.14.1 two-sided: back emission and back ambient × scene ambient on back faces, front ones on front faces; mesa-behaviour.md §1.3 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_EMISSION, 0.6f, 0.2f, 0.0f, 1);
    lc_mat4(GL_BACK, GL_EMISSION, 0.0f, 0.3f, 0.5f, 1);
    lc_mat4(GL_FRONT, GL_AMBIENT, 0.2f, 0.2f, 0.2f, 1);
    lc_mat4(GL_BACK, GL_AMBIENT, 0.4f, 0.8f, 0.2f, 1);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glDisable(GL_LIGHT0);
    for (int i = 0; i < 16; i++) {
        float g = 0.25f * (i % 4);
        lc_model4(GL_LIGHT_MODEL_AMBIENT, g, g, g, 1);
        glNormal3f(0, 0, 1);
        lc_cell(i % 4, i / 4, 0, 0, -3, 1, (i / 4) & 1);
    }
    return case_finish();
}
