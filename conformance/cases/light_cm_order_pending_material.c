/* clause: Mesa lazy glMaterial: a pending glMaterial (from the reset) overrides the colour that glEnable(GL_COLOR_MATERIAL) copied (Color, Enable without a flush); mesa-behaviour.md §1.4.6 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    lc_grid(1, 1, 32);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_light4(GL_LIGHT0, GL_POSITION, 0, 0, 1, 0);
    /* reset, as exp_colormat2 does: material diffuse 0.8, colour white, mode AMBIENT_AND_DIFFUSE */
    glDisable(GL_COLOR_MATERIAL);
    lc_mat4(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.8f, 0.8f, 0.8f, 1);
    glColor4f(1, 1, 1, 1);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glColor3f(1, 0, 0);
    glEnable(GL_COLOR_MATERIAL);
    GLfloat m[4];
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, m);
    lc_print("material diffuse before draw", m, 4);
    glNormal3f(0, 0, 1);
    lc_cell(0, 0, 0, 0, -3, 1, 0);
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, m);
    lc_print("material diffuse after draw", m, 4);
    return case_finish();
}
