/* clause: GL 2.1 §2.14.1 specular term (n·h)^s·s_cli·s_cm, shininess 20, infinite viewer; mesa-behaviour.md §1.2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_sphere_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_light4(GL_LIGHT0, GL_POSITION, 1, 1, 1, 0);
    lc_light4(GL_LIGHT0, GL_DIFFUSE, 0, 0, 0, 1);
    lc_light4(GL_LIGHT0, GL_SPECULAR, 1.0f, 0.9f, 0.5f, 1);
    lc_mat4(GL_FRONT, GL_SPECULAR, 1.0f, 1.0f, 0.8f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    lc_sphere_at3(1.0f);
    return case_finish();
}
