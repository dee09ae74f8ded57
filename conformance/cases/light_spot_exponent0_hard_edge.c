/* clause: GL 2.1 §2.14.1 spot exponent 0: factor 1 everywhere inside the 30° cone, 0 outside (angles 0..45°); mesa-behaviour.md §1.2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.8f, 0.6f, 1);
    lc_light4(GL_LIGHT0, GL_POSITION, 0, 0, 0, 1);
    lc_light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0, 0, -1, 0);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30.0f);
    lc_prepare();
    for (int i = 0; i < 16; i++) {
        float a = (float)((1.0 + 3.0 * i) * M_PI / 180.0);
        glNormal3f(0, 0, 1);
        lc_cell(i % 4, i / 4, 2 * sinf(a), 0, -2 * cosf(a), 1, 0);
    }
    return case_finish();
}
