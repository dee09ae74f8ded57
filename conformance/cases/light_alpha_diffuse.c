/* clause: GL 2.1 §2.14.1 the lit alpha is the material diffuse alpha, whatever the light colours and other material alphas; mesa-behaviour.md §1.2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_light4(GL_LIGHT0, GL_DIFFUSE, 1, 1, 1, 0.0f);
    lc_light4(GL_LIGHT0, GL_AMBIENT, 0.1f, 0.1f, 0.1f, 0.0f);
    lc_model4(GL_LIGHT_MODEL_AMBIENT, 0.2f, 0.2f, 0.2f, 0.0f);
    lc_mat4(GL_FRONT, GL_AMBIENT, 0.2f, 0.2f, 0.2f, 0.1f);
    lc_mat4(GL_FRONT, GL_SPECULAR, 0.2f, 0.2f, 0.2f, 0.2f);
    lc_mat4(GL_FRONT, GL_EMISSION, 0.0f, 0.0f, 0.0f, 0.3f);
    for (int i = 0; i < 16; i++) {
        /* alpha outside [0,1] is clamped at the vertex */
        lc_mat4(GL_FRONT, GL_DIFFUSE, 0.5f, 0.04f * i, 0.6f, -0.2f + 0.1f * i);
        glNormal3f(0, 0, 1);
        lc_cell(i % 4, i / 4, 0, 0, -3, 1, 0);
    }
    return case_finish();
}
