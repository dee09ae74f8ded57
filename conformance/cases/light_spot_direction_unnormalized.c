/* clause: GL 2.1 §2.14.1 spot direction is normalized for use: (0,0,-7) (columns 0-1) equals (0,0,-1) (columns 2-3); mesa-behaviour.md §1.2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.8f, 0.6f, 1);
    lc_light4(GL_LIGHT0, GL_POSITION, 0, 0, 0, 1);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 50.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 4.0f);
    lc_prepare();
    for (int i = 0; i < 16; i++) {
        lc_light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0, 0, (i % 4) < 2 ? -7.0f : -1.0f, 0);
        float a = (float)((5.0 + 5.0 * (i / 4) + 2.5 * (i % 2)) * M_PI / 180.0);
        glNormal3f(0, 0, 1);
        lc_cell(i % 4, i / 4, 2 * sinf(a), 0, -2 * cosf(a), 1, 0);
    }
    return case_finish();
}
