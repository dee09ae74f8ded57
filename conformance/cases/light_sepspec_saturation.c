/* clause: GL 2.1 §2.14.1/§3.9 separate specular with a saturating diffuse: per-vertex clamps before interpolation differ from the single-colour sum (left single, right separate); mesa-behaviour.md §1.2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 128, 64);
    lc_sphere_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_DIFFUSE, 1.3f, 0.3f, 0.2f, 1);
    lc_mat4(GL_FRONT, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 6.0f);
    lc_light4(GL_LIGHT0, GL_POSITION, 1, 1, 1, 0);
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
