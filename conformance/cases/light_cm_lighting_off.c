/* clause: GL 2.1 §2.14.3 colour material tracking while GL_LIGHTING is disabled: glColor still updates the tracked material (queried, then lit); mesa-behaviour.md §1.5 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 32);
    lc_grid(2, 1, 32);
    glEnable(GL_LIGHT0);
    lc_flush_material();
    glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);
    static const float c[4] = {0.9f, 0.3f, 0.1f, 1};
    lc_cell_c(0, 0, 0, 0, -3, 1, 0, c); /* unlit: the colour itself */
    GLfloat m[4];
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, m);
    lc_print("front diffuse after an unlit draw", m, 4);
    glDisable(GL_COLOR_MATERIAL);
    glColor4f(0, 0, 1, 1);
    glEnable(GL_LIGHTING);
    lc_cell(1, 0, 0, 0, -3, 1, 0); /* lit with whatever material the unlit draw left */
    return case_finish();
}
