/* clause: GL 2.1 §2.14.3/§6.1.8 glGetMaterial returns the tracked values, and they stay in the material after glDisable(GL_COLOR_MATERIAL); mesa-behaviour.md §1.5 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    lc_grid(2, 2, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_flush_material();
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    static const float c[4] = {0.25f, 0.5f, 0.75f, 0.5f};
    glNormal3f(0, 0, 1);
    lc_cell_c(0, 0, 0, 0, -3, 1, 0, c);
    GLfloat m[4];
    glGetMaterialfv(GL_FRONT, GL_AMBIENT, m);
    lc_print("front ambient (enabled)", m, 4);
    glGetMaterialfv(GL_BACK, GL_DIFFUSE, m);
    lc_print("back diffuse (enabled)", m, 4);
    glDisable(GL_COLOR_MATERIAL);
    glColor4f(1, 0, 0, 1);
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, m);
    lc_print("front diffuse (disabled)", m, 4);
    GLint face, mode;
    glGetIntegerv(GL_COLOR_MATERIAL_FACE, &face);
    glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, &mode);
    printf("face 0x%04x parameter 0x%04x enabled %d\n", face, mode, glIsEnabled(GL_COLOR_MATERIAL));
    lc_cell(1, 0, 0, 0, -3, 1, 0); /* still the tracked colour, not red */
    lc_cell_c(0, 1, 0, 0, -3, 1, 0, c);
    return case_finish();
}
