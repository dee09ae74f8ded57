/* clause: peers.md §4 pitfall 2 (spot factor sign); GL 2.1 §2.14.1: s = (-VP)·ŝ, the cone opens along the spot direction (+x here), not against it; mesa-behaviour.md §1.2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 32);
    lc_grid(4, 2, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.4f, 0.9f, 0.5f, 1);
    lc_light4(GL_LIGHT0, GL_POSITION, 0, 0, 0, 1);
    lc_light4(GL_LIGHT0, GL_SPOT_DIRECTION, 1, 0, -0.3f, 0);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2.0f);
    lc_prepare();
    for (int i = 0; i < 8; i++) {
        float x = (i % 4 - 1.5f) * 1.5f, y = (i / 4) * 0.5f; /* vertices left and right of the light */
        float len = sqrtf(x * x + y * y + 1);
        glNormal3f(-x / len, -y / len, 1 / len);
        lc_cell(i % 4, i / 4, x, y, -1, 1, 0);
    }
    return case_finish();
}
