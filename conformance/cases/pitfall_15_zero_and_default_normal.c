/* clause: peers.md §4 pitfall 15 (zero normal, or no glNormal); GL 2.1 §2.14.1: a zero normal leaves emission + ambient (left sphere: all normals 0); with no glNormal the default (0,0,1) is lit (right cells); mesa-behaviour.md §1.1, §2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 128, 64);
    lc_sphere_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_mat4(GL_FRONT, GL_EMISSION, 0.1f, 0.05f, 0.0f, 1);
    lc_mat4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 10.0f);
    lc_light4(GL_LIGHT0, GL_AMBIENT, 0.1f, 0.2f, 0.2f, 1);
    lc_light4(GL_LIGHT0, GL_POSITION, -1, 1, 1, 0);
    glViewport(0, 0, 64, 64);
    glPushMatrix();
    glTranslatef(0, 0, -3);
    lc_sphere_ns(1.0f, 0.0f);
    glPopMatrix();
    glViewport(0, 0, 128, 64);
    lc_cols = 8;
    lc_rows = 4;
    lc_cs = 16;
    glShadeModel(GL_FLAT);
    glDisable(GL_DEPTH_TEST);
    glNormal3f(0, 0, 1); /* the same as never calling glNormal (see pitfall_11) */
    for (int i = 0; i < 16; i++) {
        float a = (float)(i * M_PI / 30.0);
        lc_light4(GL_LIGHT0, GL_POSITION, -sinf(a), 0, cosf(a), 0);
        lc_cell(4 + i % 4, i / 4, 0, 0, -3, 1, 0);
    }
    return case_finish();
}
