/* clause: GL 2.1 §2.14.1 separate specular with a positional spot light and local viewer: the secondary colour carries att·spot·specular; mesa-behaviour.md §1.2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 128, 64);
    lc_sphere_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.2f, 0.4f, 0.7f, 1);
    lc_mat4(GL_FRONT, GL_SPECULAR, 1.0f, 0.9f, 0.6f, 1);
    lc_mat4(GL_FRONT, GL_EMISSION, 0.0f, 0.0f, -0.3f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    lc_light4(GL_LIGHT0, GL_POSITION, 1.5f, 1.5f, -1.0f, 1);
    lc_light4(GL_LIGHT0, GL_SPOT_DIRECTION, -1.5f, -1.5f, -2.0f, 0);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2.0f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.1f);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glViewport(0, 0, 64, 64);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    lc_sphere_at3(1.0f);
    glViewport(64, 0, 64, 64);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    lc_sphere_at3(1.0f);
    GLint cc;
    glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, &cc);
    printf("color control 0x%04x\n", cc);
    return case_finish();
}
