/* clause: GL 2.1 §2.14.1 attenuation multiplies the light's ambient term as well (normals facing away); mesa-behaviour.md §1.2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_AMBIENT, 1, 1, 1, 1);
    lc_light4(GL_LIGHT0, GL_AMBIENT, 0.9f, 0.5f, 0.7f, 1);
    lc_light4(GL_LIGHT0, GL_POSITION, 0, 0, 0, 1);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.2f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.3f);
    lc_prepare();
    glNormal3f(0, 0, -1); /* n·L < 0: only the (attenuated) ambient term is left */
    for (int i = 0; i < 16; i++) lc_cell(i % 4, i / 4, 0, 0, -(0.5f + 0.6f * i), 1, 0);
    return case_finish();
}
