/* clause: GL 2.1 §2.14.1/§2.14.6 stored light, material and light-model colours are not clamped (2 and -1 kept); only the final colour is clamped; mesa-behaviour.md §1.2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_light4(GL_LIGHT0, GL_DIFFUSE, 2.0f, -1.0f, 0.5f, 1);
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.3f, 0.5f, 2.0f, 1);
    lc_mat4(GL_FRONT, GL_EMISSION, 0.0f, 0.8f, -1.0f, 1);
    lc_model4(GL_LIGHT_MODEL_AMBIENT, -1.0f, 2.0f, 0.0f, 1);
    GLfloat v[4];
    glGetLightfv(GL_LIGHT0, GL_DIFFUSE, v);
    lc_print("light diffuse", v, 4);
    glGetMaterialfv(GL_FRONT, GL_EMISSION, v);
    lc_print("material emission", v, 4);
    glGetFloatv(GL_LIGHT_MODEL_AMBIENT, v);
    lc_print("model ambient", v, 4);
    for (int i = 0; i < 16; i++) {
        float a = (float)(i * M_PI / 32.0); /* n·L from 1 down to 0.2 */
        lc_mat4(GL_FRONT, GL_AMBIENT, 0.1f * (i % 4), 0.05f * (i % 4), 0.0f, 1);
        glNormal3f(sinf(a), 0, cosf(a));
        lc_cell(i % 4, i / 4, 0, 0, -3, 1, 0);
    }
    return case_finish();
}
