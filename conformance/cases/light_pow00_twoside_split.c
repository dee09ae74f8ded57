/* clause: GL 2.1 §2.14.1 0^0 with front shininess 0, back shininess 10, two-sided: llvmpipe gives 0 where n·L>0, n·h<=0; mesa-behaviour.md §1.4.2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_light4(GL_LIGHT0, GL_POSITION, 1, 0, 0.01f, 0);
    lc_mat4(GL_FRONT_AND_BACK, GL_SPECULAR, 1, 1, 1, 1);
    lc_mat4(GL_FRONT_AND_BACK, GL_DIFFUSE, 0, 0, 0.3f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 0.0f);
    glMaterialf(GL_BACK, GL_SHININESS, 10.0f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    for (int i = 0; i < 16; i++) {
        float a = (float)(M_PI * (i - 4) / 12.0); /* some n·h > 0, some n·h <= 0, all with n·L > 0 for i < 10 */
        glNormal3f(cosf(a), 0, -sinf(a));
        lc_cell(i % 4, i / 4, 0, 0, -3, 1, 0);
    }
    return case_finish();
}
