/* clause: GL 2.1 §2.14.1 shininess 0 with an attenuated positional light: Mesa uses (n·L)^(n·L)·att, not att; mesa-behaviour.md §1.4.1 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_light4(GL_LIGHT0, GL_POSITION, 0, 0, 8, 1);
    lc_mat4(GL_FRONT, GL_SPECULAR, 1, 1, 1, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 0.0f);
    lc_prepare();
    for (int i = 0; i < 16; i++) {
        /* rows 0-1 kc = 1 (not attenuated: factor 1), rows 2-3 kc = 1.25 (attenuated: quirk) */
        glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, i < 8 ? 1.0f : 1.25f);
        float a = (float)(M_PI * 0.5 * (i % 8) / 8.0);
        glNormal3f(sinf(a), 0, cosf(a));
        lc_cell(i % 4, i / 4, 0, 0, -2, 1, 0);
    }
    return case_finish();
}
