/* clause: GL 2.1 §2.14.1 specular (n·h)^s for s = 1..128 at fixed n·h (cells); mesa-behaviour.md §1.2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_light4(GL_LIGHT0, GL_POSITION, 0, 0, 1, 0);
    lc_mat4(GL_FRONT, GL_SPECULAR, 1, 1, 1, 1);
    static const float s[16] = {1, 2, 3, 5, 8, 12, 16, 24, 32, 40, 50, 64, 80, 96, 112, 128};
    for (int i = 0; i < 16; i++) {
        glMaterialf(GL_FRONT, GL_SHININESS, s[i]);
        lc_cell_n(i % 4, i / 4, 0.42262f, 0, 0.90631f); /* unit n at 25° from h = (0,0,1): n·h = 0.906 */
    }
    return case_finish();
}
