/* clause: GL 2.1 §2.14.1 separate specular with two-sided lighting: back faces get the back specular as their secondary colour (left: sphere outside, right: inside); mesa-behaviour.md §1.2, §1.3 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 128, 64);
    lc_sphere_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_EMISSION, -0.6f, -0.6f, -0.6f, 1);
    lc_mat4(GL_BACK, GL_EMISSION, -0.6f, -0.6f, -0.6f, 1);
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.8f, 0.4f, 0.2f, 1);
    lc_mat4(GL_BACK, GL_DIFFUSE, 0.2f, 0.5f, 0.8f, 1);
    lc_mat4(GL_FRONT, GL_SPECULAR, 0.9f, 0.9f, 0.6f, 1);
    lc_mat4(GL_BACK, GL_SPECULAR, 0.6f, 0.9f, 0.9f, 1);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 10.0f);
    lc_light4(GL_LIGHT0, GL_POSITION, 0.4f, 0.5f, -2.5f, 1);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glEnable(GL_CULL_FACE);
    glViewport(0, 0, 64, 64);
    glCullFace(GL_BACK);
    lc_light4(GL_LIGHT0, GL_POSITION, -1, 1, 1, 0);
    lc_sphere_at3(1.0f);
    glViewport(64, 0, 64, 64);
    glCullFace(GL_FRONT);
    lc_light4(GL_LIGHT0, GL_POSITION, 0.4f, 0.5f, -2.5f, 1);
    lc_sphere_at3(1.0f);
    return case_finish();
}
