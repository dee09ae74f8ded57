/* clause: GL 2.1 §2.14.1 fractional shininess (0.25 .. 3.75): (n·h)^s with non-integer s; mesa-behaviour.md §1.2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_SPECULAR, 1, 1, 1, 1);
    lc_light4(GL_LIGHT0, GL_POSITION, 0, 0, 1, 0);
    for (int i = 0; i < 16; i++) {
        glMaterialf(GL_FRONT, GL_SHININESS, 0.25f * (i + 1));
        glNormal3f(0.8f, 0, 0.6f); /* n·h = 0.6 */
        lc_cell(i % 4, i / 4, 0, 0, -3, 1, 0);
    }
    return case_finish();
}
