/* clause: GL 2.1 §2.14.1 local viewer on back faces with two-sided lighting: the half vector uses the per-vertex eye vector and the negated normal (rows 2-3 back-facing); mesa-behaviour.md §1.2, §1.3 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_SPECULAR, 1.0f, 0.8f, 0.5f, 1);
    lc_mat4(GL_BACK, GL_SPECULAR, 0.5f, 0.8f, 1.0f, 1);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 12.0f);
    lc_light4(GL_LIGHT0, GL_POSITION, 0, 0, 1, 0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    lc_prepare();
    for (int i = 0; i < 16; i++) {
        int back = i >= 8;
        float x = -2.0f + 0.55f * (i % 8), s = back ? -1.0f : 1.0f;
        glNormal3f(0, 0, s);
        lc_cell(i % 4, i / 4, x, 0.3f, -2, 1, back);
    }
    return case_finish();
}
