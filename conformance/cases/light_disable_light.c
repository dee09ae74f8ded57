/* clause: GL 2.1 §2.14.1 only enabled lights contribute: glDisable(GL_LIGHTi) removes its term; glIsEnabled reports it; mesa-behaviour.md §1.2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 32);
    lc_grid(4, 2, 16);
    glEnable(GL_LIGHTING);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_DIFFUSE, 1, 1, 1, 1);
    lc_light4(GL_LIGHT0, GL_DIFFUSE, 0.6f, 0, 0, 1);
    lc_light4(GL_LIGHT1, GL_DIFFUSE, 0, 0.6f, 0, 1);
    lc_light4(GL_LIGHT2, GL_DIFFUSE, 0, 0, 0.6f, 1);
    lc_light4(GL_LIGHT1, GL_POSITION, 0, 0, 1, 0);
    lc_light4(GL_LIGHT2, GL_POSITION, 0, 0, 1, 0);
    glNormal3f(0, 0, 1);
    for (int k = 0; k < 8; k++) {
        for (int l = 0; l < 3; l++) {
            if (k & (1 << l)) glEnable(GL_LIGHT0 + l); else glDisable(GL_LIGHT0 + l);
        }
        printf("cell %d: light0 %d light1 %d light2 %d\n", k, glIsEnabled(GL_LIGHT0), glIsEnabled(GL_LIGHT1), glIsEnabled(GL_LIGHT2));
        lc_cell(k % 4, k / 4, 0, 0, -3, 1, 0);
    }
    return case_finish();
}
