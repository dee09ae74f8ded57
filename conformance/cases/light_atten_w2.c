/* clause: GL 2.1 §2.14.1 attenuation distance for a positional light with w=2 uses P.xyz/w: (0,0,4,2) attenuates like (0,0,2,1) (columns 0-1 w=2, columns 2-3 w=1); mesa-behaviour.md §1.2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.9f, 0.6f, 1);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.2f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.15f);
    lc_prepare();
    glNormal3f(0, 0, 1);
    for (int i = 0; i < 16; i++) {
        if ((i % 4) < 2) lc_light4(GL_LIGHT0, GL_POSITION, 0, 0, 4, 2);
        else lc_light4(GL_LIGHT0, GL_POSITION, 0, 0, 2, 1);
        float z = -0.5f * (i / 4) - 0.7f * (i % 2);
        lc_cell(i % 4, i / 4, 0, 0, z, 1, 0);
    }
    return case_finish();
}
