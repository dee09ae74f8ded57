/* clause: GL 2.1 §2.14.1 shininess 0 with a spot light (cutoff 60): Mesa's spec factor is (n·L)^(n·L)·spot; mesa-behaviour.md §1.4.1 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_sphere_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_light4(GL_LIGHT0, GL_POSITION, 0, 0, 0, 1);
    lc_light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0, 0, -1, 0);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 60.0f);
    lc_light4(GL_LIGHT0, GL_SPECULAR, 0.9f, 0.9f, 0.4f, 1);
    lc_mat4(GL_FRONT, GL_SPECULAR, 1, 1, 1, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 0.0f);
    lc_sphere_at3(1.0f);
    return case_finish();
}
