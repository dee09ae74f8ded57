/* clause: GL 2.1 §2.14.1 shininess 0: 0^0 = 1, specular = s_cli·s_cm wherever n·L > 0, even where n·h <= 0; mesa-behaviour.md §1.4.1 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_light4(GL_LIGHT0, GL_POSITION, 1, 0, 0.01f, 0); /* nearly perpendicular to the view: h ~ (0.7,0,0.7) */
    lc_light4(GL_LIGHT0, GL_SPECULAR, 0.9f, 0.6f, 0.3f, 1);
    lc_mat4(GL_FRONT, GL_SPECULAR, 1, 1, 1, 1);
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.0f, 0.2f, 0.4f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 0.0f);
    for (int i = 0; i < 16; i++) {
        float a = (float)(M_PI * (i - 5) / 10.0); /* normals in the xz plane from -90° to +135° from x */
        lc_cell_n(i % 4, i / 4, cosf(a), 0, -sinf(a));
    }
    return case_finish();
}
