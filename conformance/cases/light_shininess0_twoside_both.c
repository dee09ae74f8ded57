/* clause: GL 2.1 §2.14.1 shininess 0 on both faces with two-sided lighting: the degenerate path gives specular factor 1 wherever n·L > 0, on front and back faces; mesa-behaviour.md §1.4.1 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_light4(GL_LIGHT0, GL_POSITION, 1, 0, 0.01f, 0);
    lc_mat4(GL_FRONT, GL_SPECULAR, 0.9f, 0.6f, 0.2f, 1);
    lc_mat4(GL_BACK, GL_SPECULAR, 0.2f, 0.6f, 0.9f, 1);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0.0f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    for (int i = 0; i < 16; i++) {
        int back = i >= 8;
        float a = (float)(M_PI * ((i % 8) - 2) / 8.0), s = back ? -1.0f : 1.0f;
        glNormal3f(s * cosf(a), 0, -s * sinf(a));
        lc_cell(i % 4, i / 4, 0, 0, -3, 1, back);
    }
    return case_finish();
}
