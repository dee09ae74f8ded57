/* clause: peers.md §4 pitfall 12 (directional light with an unnormalized direction); GL 2.1 §2.14.1: VP is a unit vector: (0,0,5,0) lights like (0,0,1,0) (rows: 5, 1, 0.2 and 1 again); mesa-behaviour.md §1.2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.6f, 0.3f, 1);
    lc_mat4(GL_FRONT, GL_SPECULAR, 0.3f, 0.3f, 0.3f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 4.0f);
    static const float len[4] = {5.0f, 1.0f, 0.2f, 1.0f};
    for (int i = 0; i < 16; i++) {
        float l = len[i / 4];
        lc_light4(GL_LIGHT0, GL_POSITION, 0.6f * l, 0, 0.8f * l, 0);
        float a = (float)((i % 4) * 0.35);
        glNormal3f(-sinf(a), 0, cosf(a));
        lc_cell(i % 4, i / 4, 0, 0, -3, 1, 0);
    }
    return case_finish();
}
