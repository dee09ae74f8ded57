/* clause: GL 2.1 §2.14.1 Mesa lights the eye-space vertex without dividing by w: (0,0,-6,2) is lit as if at (0,0,-6), not (0,0,-3); mesa-behaviour.md §1.1, §1.4.4 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_DIFFUSE, 1.0f, 0.9f, 0.7f, 1);
    lc_light4(GL_LIGHT0, GL_POSITION, 0, 0, 0, 1);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.0f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.1f);
    lc_prepare();
    glNormal3f(0, 0, 1);
    for (int i = 0; i < 16; i++) {
        /* row-wise: w = 1, 2, 4, 0.5 with the same x/w, z/w; columns: z/w = -1.5 .. -3 */
        static const float ws[4] = {1, 2, 4, 0.5f};
        float w = ws[i / 4], z = -(1.5f + 0.5f * (i % 4));
        lc_cell(i % 4, i / 4, 0, 0, z * w, w, 0);
    }
    return case_finish();
}
