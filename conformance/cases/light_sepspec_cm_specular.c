/* clause: GL 2.1 §2.14.1/§2.14.3 separate specular with GL_COLOR_MATERIAL tracking GL_SPECULAR: the per-vertex colour feeds only the secondary colour; mesa-behaviour.md §1.2, §1.5 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_EMISSION, -0.5f, -0.5f, -0.5f, 1);
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.7f, 0.6f, 0.5f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 3.0f);
    lc_light4(GL_LIGHT0, GL_POSITION, 0, 0, 1, 0);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    lc_flush_material();
    glColorMaterial(GL_FRONT, GL_SPECULAR);
    glEnable(GL_COLOR_MATERIAL);
    for (int i = 0; i < 16; i++) {
        float c[4] = {(i % 4) / 3.0f, (i / 4) / 3.0f, 0.5f, 1};
        float a = 0.3f;
        glNormal3f(sinf(a), 0, cosf(a));
        lc_cell_c(i % 4, i / 4, 0, 0, -3, 1, 0, c);
    }
    return case_finish();
}
