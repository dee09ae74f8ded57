/* clause: GL 2.1 §2.14.1 a light with a negative diffuse (-0.5) subtracts from the other lights' sum before the clamp; mesa-behaviour.md §1.2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_sphere_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_DIFFUSE, 1, 1, 1, 1);
    lc_light4(GL_LIGHT0, GL_POSITION, 0, 0, 1, 0);
    lc_light4(GL_LIGHT0, GL_DIFFUSE, 0.9f, 0.8f, 0.6f, 1);
    lc_light4(GL_LIGHT1, GL_POSITION, 1, 1, 0.2f, 0);
    lc_light4(GL_LIGHT1, GL_DIFFUSE, -0.5f, -0.8f, 0.2f, 1);
    lc_sphere_at3(1.0f);
    return case_finish();
}
