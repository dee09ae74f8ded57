/* clause: GL 2.1 §2.14.1/§2.14.7 flat shading with two-sided lighting uses the provoking vertex's back colour on back faces; mesa-behaviour.md §1.3 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.5f, 0.2f, 1);
    lc_mat4(GL_FRONT, GL_AMBIENT, 0.3f, 0.1f, 0.0f, 1);
    lc_mat4(GL_BACK, GL_DIFFUSE, 0.2f, 0.6f, 0.9f, 1);
    lc_mat4(GL_BACK, GL_AMBIENT, 0.0f, 0.1f, 0.3f, 1);
    lc_model4(GL_LIGHT_MODEL_AMBIENT, 0.5f, 0.5f, 0.5f, 1);
    lc_light4(GL_LIGHT0, GL_POSITION, 0.3f, 0.4f, 1, 0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    for (int i = 0; i < 16; i++) {
        /* corner vertices get n = -z (they would be dark on both sides), only the provoking vertex gets the test normal */
        int back = i & 1;
        float a = (float)((i / 2) * 11.0 * M_PI / 180.0), s = back ? -1.0f : 1.0f;
        float nc[3] = {0, 0, -s}, np[3] = {s * sinf(a), 0, s * cosf(a)};
        lc_cell_nn(i % 4, i / 4, 0, 0, -3, 1, back, nc, np);
    }
    return case_finish();
}
