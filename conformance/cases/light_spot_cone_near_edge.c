/* clause: GL 2.1 §2.14.1 spot cutoff 45: vertices 0.5° inside and outside the cone, for cutoffs 15/30/45/60; mesa-behaviour.md §1.4.3 */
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
    lc_prepare();
    static const float cut[4] = {15, 30, 45, 60};
    static const float off[4] = {-3.0f, -0.5f, 0.5f, 3.0f}; /* degrees relative to the cutoff */
    for (int i = 0; i < 16; i++) {
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, cut[i / 4]);
        float a = (float)((cut[i / 4] + off[i % 4]) * M_PI / 180.0);
        float x = 2 * sinf(a), z = -2 * cosf(a);
        glNormal3f(-sinf(a), 0, cosf(a));
        lc_cell(i % 4, i / 4, x, 0, z, 1, 0);
    }
    return case_finish();
}
