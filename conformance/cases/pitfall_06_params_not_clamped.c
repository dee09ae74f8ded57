/* clause: peers.md §4 pitfall 6 (clamping light/material parameters); GL 2.1 §2.14.1: light diffuse 3 × material 0.25 gives 0.75 (not 0.25), material -0.5 subtracts; only the final colour is clamped; mesa-behaviour.md §1.2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 32);
    lc_grid(4, 2, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_light4(GL_LIGHT0, GL_DIFFUSE, 3.0f, 3.0f, 3.0f, 1);
    lc_light4(GL_LIGHT0, GL_AMBIENT, -0.5f, 0, 0, 1);
    lc_mat4(GL_FRONT, GL_AMBIENT, 1, 1, 1, 1);
    GLfloat v[4];
    glGetLightfv(GL_LIGHT0, GL_DIFFUSE, v);
    lc_print("light diffuse", v, 4);
    glNormal3f(0, 0, 1);
    for (int i = 0; i < 8; i++) {
        float m = 0.04f * (i + 1);
        lc_mat4(GL_FRONT, GL_DIFFUSE, m, 0.3f - m, 0.1f, 1);
        lc_cell(i % 4, i / 4, 0, 0, -3, 1, 0);
    }
    return case_finish();
}
