/* clause: GL 2.1 §2.14.1/§2.14.7 separate specular with flat shading: both primary and secondary come from the provoking vertex, each clamped; mesa-behaviour.md §1.2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_EMISSION, -0.9f, 0.0f, 0.0f, 1);
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.8f, 0.3f, 0.3f, 1);
    lc_mat4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 5.0f);
    lc_light4(GL_LIGHT0, GL_POSITION, 0, 0, 1, 0);
    for (int i = 0; i < 16; i++) {
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, (i / 4) & 1 ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
        float a = (float)((i % 4) * 0.3 + (i / 8) * 0.15);
        glNormal3f(sinf(a), 0, cosf(a));
        lc_cell(i % 4, i / 4, 0, 0, -3, 1, 0);
    }
    return case_finish();
}
