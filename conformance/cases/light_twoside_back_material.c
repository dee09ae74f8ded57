/* clause: GL 2.1 §2.14.1 two-sided lighting: back faces (rows 2-3) use the back material and the negated normal; mesa-behaviour.md §1.3 */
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
        int back = i >= 8;
        float a = (float)((i % 8 - 4) * 15.0 * M_PI / 180.0);
        float s = back ? -1.0f : 1.0f; /* back cells: normal points away from the viewer, so -n faces it */
        glNormal3f(s * sinf(a), 0, s * cosf(a));
        lc_cell(i % 4, i / 4, 0, 0, -3, 1, back);
    }
    return case_finish();
}
