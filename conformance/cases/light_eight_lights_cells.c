/* clause: GL 2.1 §2.14.1 each of GL_LIGHT0..7 contributes on its own: cell k has lights 0..k enabled (cumulative sum); mesa-behaviour.md §1.2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 32);
    lc_grid(4, 2, 16);
    glEnable(GL_LIGHTING);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_DIFFUSE, 1, 1, 1, 1);
    for (int i = 0; i < 8; i++) {
        GLenum L = GL_LIGHT0 + i;
        lc_light4(L, GL_DIFFUSE, 0.03f * (i + 1), 0.11f * (i % 3), 0.02f * (8 - i), 1);
        lc_light4(L, GL_POSITION, 0, 0, 1, 0);
    }
    glNormal3f(0, 0, 1);
    for (int k = 0; k < 8; k++) {
        glEnable(GL_LIGHT0 + k);
        lc_cell(k % 4, k / 4, 0, 0, -3, 1, 0);
    }
    return case_finish();
}
