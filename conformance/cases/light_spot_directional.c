/* clause: GL 2.1 §2.14.1 spot parameters on a directional light (w=0) apply too: s = -L·dir, the same at every vertex; mesa-behaviour.md §1.2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.8f, 0.6f, 1);
    lc_light4(GL_LIGHT0, GL_POSITION, 0, 0, 1, 0);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 40.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 3.0f);
    lc_prepare();
    for (int i = 0; i < 16; i++) {
        float a = (float)((4.0 * i + 1.5) * M_PI / 180.0); /* spot direction tilted 1.5..61.5° from -L (never on the 40° edge) */
        lc_light4(GL_LIGHT0, GL_SPOT_DIRECTION, sinf(a), 0, -cosf(a), 0);
        glNormal3f(0, 0, 1);
        lc_cell(i % 4, i / 4, 0, 0, -3, 1, 0);
    }
    return case_finish();
}
