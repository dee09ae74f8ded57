/* clause: GL 2.1 §2.14.1 zero normal (0,0,0): n·L = 0, so only emission, scene ambient and light ambient remain (with and without NORMALIZE); mesa-behaviour.md §1.1 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_mat4(GL_FRONT, GL_EMISSION, 0.1f, 0.0f, 0.2f, 1);
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.5f, 0.6f, 0.4f, 1);
    lc_mat4(GL_FRONT, GL_SPECULAR, 0.3f, 0.3f, 0.3f, 1);
    lc_light4(GL_LIGHT0, GL_POSITION, 0.6f, 0, 0.8f, 0);
    glMaterialf(GL_FRONT, GL_SHININESS, 10.0f);
    lc_light4(GL_LIGHT0, GL_AMBIENT, 0.2f, 0.3f, 0.1f, 1);
    for (int i = 0; i < 16; i++) {
        if ((i / 4) & 1) glEnable(GL_NORMALIZE); else glDisable(GL_NORMALIZE);
        if (i % 2) glNormal3f(0, 0, 0); else glNormal3f(0, 0, 1); /* zero normal in odd columns */
        lc_cell(i % 4, i / 4, 0, 0, -3, 1, 0);
    }
    return case_finish();
}
