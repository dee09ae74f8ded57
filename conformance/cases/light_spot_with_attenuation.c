/* clause: GL 2.1 §2.14.1 spot factor and distance attenuation multiply (cutoff 35, exponent 8, kl 0.4); mesa-behaviour.md §1.2 */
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
    lc_light4(GL_LIGHT0, GL_POSITION, -1.5f, 1.5f, -1, 1);
    lc_light4(GL_LIGHT0, GL_SPOT_DIRECTION, 1.5f, -1.5f, -2, 0);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 35.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 8.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.4f);
    lc_sphere_at3(1.0f);
    return case_finish();
}
