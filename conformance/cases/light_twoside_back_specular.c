/* clause: GL 2.1 §2.14.1 two-sided: back specular colour and back shininess (8) differ from the front (64); mesa-behaviour.md §1.3 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_SPECULAR, 1.0f, 0.8f, 0.2f, 1);
    lc_mat4(GL_BACK, GL_SPECULAR, 0.3f, 0.9f, 1.0f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 64.0f);
    glMaterialf(GL_BACK, GL_SHININESS, 8.0f);
    lc_light4(GL_LIGHT0, GL_POSITION, 0, 0, 1, 0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    for (int i = 0; i < 16; i++) {
        int back = i >= 8;
        float a = (float)((i % 8) * 5.0 * M_PI / 180.0);
        float s = back ? -1.0f : 1.0f;
        glNormal3f(s * sinf(a), 0, s * cosf(a));
        lc_cell(i % 4, i / 4, 0, 0, -3, 1, back);
    }
    return case_finish();
}
