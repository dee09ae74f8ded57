/* clause: GL 2.1 §2.14.1 no specular when n·L <= 0 even if n·h > 0 (grazing light behind the surface); mesa-behaviour.md §1.2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_SPECULAR, 1, 1, 1, 1);
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.2f, 0.0f, 0.0f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 2.0f);
    lc_light4(GL_LIGHT0, GL_POSITION, 1, 0, -0.2f, 0); /* slightly behind the xy plane */
    lc_prepare();
    for (int i = 0; i < 16; i++) {
        float a = (float)((i - 8) * 3.0 * M_PI / 180.0); /* normals near +z: n·L crosses 0 */
        glNormal3f(sinf(a), 0, cosf(a));
        lc_cell(i % 4, i / 4, 0, 0, -3, 1, 0);
    }
    return case_finish();
}
