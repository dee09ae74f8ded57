/* clause: GL 2.1 §2.14.1 spot exponent 40 inside a 40° cone: smooth falloff (|s|^40); mesa-behaviour.md §1.2, §1.4.3 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_sphere_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.8f, 0.6f, 1);
    lc_mat4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 16.0f);
    lc_light4(GL_LIGHT0, GL_POSITION, 2, 2, 0, 1);
    lc_light4(GL_LIGHT0, GL_SPOT_DIRECTION, -2, -2, -2.6f, 0);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 40.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 40.0f);
    lc_sphere_at3(1.0f);
    return case_finish();
}
