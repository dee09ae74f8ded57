/* clause: GL 2.1 §2.14.1 attenuation applies only to positional lights: w=0 ignores kc/kl/kq; mesa-behaviour.md §1.2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.7f, 0.3f, 1);
    lc_prepare();
    for (int i = 0; i < 16; i++) {
        /* even cells directional, odd cells positional at the same direction; same attenuation */
        lc_light4(GL_LIGHT0, GL_POSITION, 0, 0, (i & 1) ? 1.0f : 1.0f, (i & 1) ? 1.0f : 0.0f);
        glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.5f + 0.5f * (i / 2));
        glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.1f * (i / 4));
        glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.05f * (i / 8));
        glNormal3f(0, 0, 1);
        lc_cell(i % 4, i / 4, 0, 0, -1, 1, 0);
    }
    return case_finish();
}
