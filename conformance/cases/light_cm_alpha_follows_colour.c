/* clause: GL 2.1 §2.14.3 with DIFFUSE tracked, all four components are tracked: the lit alpha is the colour's alpha; mesa-behaviour.md §1.5 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_flush_material();
    glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    for (int i = 0; i < 16; i++) {
        float c[4] = {0.2f + 0.05f * i, 0.6f, 0.9f - 0.05f * i, (float)i / 15.0f};
        glNormal3f(0, 0, 1);
        lc_cell_c(i % 4, i / 4, 0, 0, -3, 1, 0, c);
    }
    return case_finish();
}
