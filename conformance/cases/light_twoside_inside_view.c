/* clause: GL 2.1 §2.14.1 two-sided lighting on the inside of a sphere (front faces culled): back material with -n; mesa-behaviour.md §1.3 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_sphere_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_DIFFUSE, 1.0f, 0.2f, 0.2f, 1);
    lc_mat4(GL_BACK, GL_DIFFUSE, 0.3f, 0.9f, 0.4f, 1);
    lc_mat4(GL_BACK, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1);
    glMaterialf(GL_BACK, GL_SHININESS, 12.0f);
    lc_light4(GL_LIGHT0, GL_POSITION, 0.5f, 0.5f, -3.0f, 1); /* inside the sphere */
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT);
    lc_sphere_at3(1.0f);
    return case_finish();
}
