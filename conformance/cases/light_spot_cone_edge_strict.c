/* clause: GL 2.1 §2.14.1 spot cone test at cutoff 90 with s exactly 0: Mesa's test is strict (s > cos c), the vertex is unlit; mesa-behaviour.md §1.4.3 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.8f, 0.6f, 1);
    lc_light4(GL_LIGHT0, GL_POSITION, 0, 0, 0, 1);
    lc_light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0, 0, -1, 0);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90.0f);
    lc_prepare();
    /* vertex at (1,y,z) with the normal towards the light; z = 0 is exactly on the cone (s = 0) */
    static const float z[4] = {0.5f, 0.0f, -0.01f, -1.0f};
    for (int i = 0; i < 16; i++) {
        float y = 0.25f * (i % 4), zz = z[i / 4];
        float len = sqrtf(1 + y * y + zz * zz);
        glNormal3f(-1 / len, -y / len, -zz / len);
        lc_cell(i % 4, i / 4, 1, y, zz, 1, 0);
    }
    return case_finish();
}
