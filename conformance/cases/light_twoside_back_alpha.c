/* clause: GL 2.1 §2.14.1 two-sided: the back colour's alpha is the back diffuse alpha (0.25) and the front's the front diffuse alpha (0.75); mesa-behaviour.md §1.3 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.8f, 0.8f, 0.2f, 0.75f);
    lc_mat4(GL_BACK, GL_DIFFUSE, 0.2f, 0.8f, 0.8f, 0.25f);
    lc_light4(GL_LIGHT0, GL_POSITION, 0, 0, 1, 0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    for (int i = 0; i < 16; i++) {
        int back = (i + i / 4) & 1;
        glNormal3f(0, 0, back ? -1.0f : 1.0f);
        lc_cell(i % 4, i / 4, 0, 0, -3, 1, back);
    }
    return case_finish();
}
