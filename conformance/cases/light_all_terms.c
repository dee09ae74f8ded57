/* clause: GL 2.1 §2.14.1 the full sum e_m + a_cs·a_cm + att·spot·(a + d + s) with one positional light; mesa-behaviour.md §1.2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_sphere_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_model4(GL_LIGHT_MODEL_AMBIENT, 0.1f, 0.1f, 0.3f, 1);
    lc_mat4(GL_FRONT, GL_EMISSION, 0.1f, 0.0f, 0.0f, 1);
    lc_mat4(GL_FRONT, GL_AMBIENT, 0.5f, 0.5f, 0.5f, 1);
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.2f, 0.7f, 0.3f, 1);
    lc_mat4(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    lc_light4(GL_LIGHT0, GL_POSITION, -2, 2, 1, 1);
    lc_light4(GL_LIGHT0, GL_AMBIENT, 0.2f, 0.1f, 0.0f, 1);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.1f);
    lc_sphere_at3(1.0f);
    return case_finish();
}
