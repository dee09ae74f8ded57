/* clause: GL 2.1 §2.14.1 linear attenuation kl alone (kc = 0, kl = 0.4, d = 1.5 .. 10.5): att = 1/(kl·d); mesa-behaviour.md §1.2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_DIFFUSE, 1.0f, 0.8f, 0.5f, 1);
    lc_light4(GL_LIGHT0, GL_POSITION, 0, 0, 0, 1); /* positional, at the eye */
    lc_prepare();
    glNormal3f(0, 0, 1);
    for (int i = 0; i < 16; i++) {
        float d = 1.5f + 0.6f * i;
        glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.0f);
        glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.4f);
        lc_cell(i % 4, i / 4, 0, 0, -d, 1, 0);
    }
    return case_finish();
}
