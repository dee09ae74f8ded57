/* clause: GL 2.1 §2.14.1 spot exponent 0..128 at a fixed 20° off-axis angle (cutoff 60): factor cos(20°)^e; mesa-behaviour.md §1.2 */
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
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 60.0f);
    lc_prepare();
    static const float e[16] = {0, 0.5f, 1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128};
    float a = (float)(20 * M_PI / 180.0);
    for (int i = 0; i < 16; i++) {
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, e[i]);
        glNormal3f(-sinf(a), 0, cosf(a));
        lc_cell(i % 4, i / 4, 2 * sinf(a), 0, -2 * cosf(a), 1, 0);
    }
    return case_finish();
}
