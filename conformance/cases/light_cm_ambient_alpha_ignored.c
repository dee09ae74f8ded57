/* clause: GL 2.1 §2.14.1/§2.14.3 with AMBIENT tracked the colour's alpha is stored in the ambient and ignored: lit alpha stays the diffuse alpha (0.6); mesa-behaviour.md §1.2, §1.5 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_mat4(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 0.6f);
    lc_model4(GL_LIGHT_MODEL_AMBIENT, 1, 1, 1, 1);
    lc_flush_material();
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT);
    glEnable(GL_COLOR_MATERIAL);
    for (int i = 0; i < 16; i++) {
        float c[4] = {0.05f * i, 0.3f, 0.4f - 0.02f * i, (float)i / 15.0f};
        glNormal3f(0, 0, 1);
        lc_cell_c(i % 4, i / 4, 0, 0, -3, 1, 0, c);
    }
    GLfloat m[4];
    glGetMaterialfv(GL_FRONT, GL_AMBIENT, m);
    lc_print("front ambient", m, 4);
    return case_finish();
}
