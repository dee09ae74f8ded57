/* clause: GL 2.1 §2.14.1 infinite-viewer half vector normalize(normalize(P)+(0,0,1)) for directional lights at several angles; mesa-behaviour.md §2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_SPECULAR, 1, 1, 1, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    lc_prepare();
    for (int i = 0; i < 16; i++) {
        float a = (float)(((i % 8) * 6.0) * M_PI / 180.0);
        lc_light4(GL_LIGHT0, GL_POSITION, 3 * sinf(a), 0, 3 * cosf(a), 0); /* unnormalized direction */
        float b = i < 8 ? 0.0f : -0.1f; /* n = +z (rows 0-1) or tilted away from the light (rows 2-3) */
        glNormal3f(sinf(b), 0, cosf(b));
        lc_cell(i % 4, i / 4, 0, 0, -3, 1, 0);
    }
    return case_finish();
}
