/* clause: GL 2.1 §2.14.1 local viewer off (rows 0-1) vs on (rows 2-3) for the same vertices spread off-axis in x; mesa-behaviour.md §1.2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_SPECULAR, 1, 1, 1, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 10.0f);
    lc_light4(GL_LIGHT0, GL_POSITION, 0, 0, 1, 0);
    lc_prepare();
    for (int i = 0; i < 16; i++) {
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, i >= 8);
        float x = -3.0f + 0.85f * (i % 8);
        glNormal3f(0, 0, 1);
        lc_cell(i % 4, i / 4, x, 0.5f, -2, 1, 0);
    }
    return case_finish();
}
