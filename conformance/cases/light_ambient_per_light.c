/* clause: GL 2.1 §2.14.1 per-light ambient a_cli·a_cm (light diffuse/specular zero); mesa-behaviour.md §1.2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_sphere_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_light4(GL_LIGHT0, GL_AMBIENT, 0.6f, 0.8f, 0.4f, 1);
    lc_light4(GL_LIGHT0, GL_DIFFUSE, 0, 0, 0, 1);
    lc_light4(GL_LIGHT0, GL_SPECULAR, 0, 0, 0, 1);
    lc_mat4(GL_FRONT, GL_AMBIENT, 1.0f, 0.5f, 1.0f, 1);
    lc_mat4(GL_FRONT, GL_DIFFUSE, 1, 1, 1, 1);
    lc_sphere_at3(1.0f);
    return case_finish();
}
