/* clause: peers.md §4 pitfall 14 (affine colour interpolation); GL 2.1 §3.5.1: smooth lit colours are interpolated perspective-correctly across a triangle receding in depth; mesa-behaviour.md §4.1 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 40);
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0.1f, 0.1f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_DIFFUSE, 1, 1, 1, 1);
    lc_light4(GL_LIGHT0, GL_DIFFUSE, 1, 0.1f, 0.1f, 1);
    lc_light4(GL_LIGHT0, GL_POSITION, 0, 1, 0, 0);
    lc_light4(GL_LIGHT1, GL_DIFFUSE, 0.1f, 0.3f, 1, 1);
    lc_light4(GL_LIGHT1, GL_POSITION, 0, 0, 1, 0);
    /* a floor-like triangle from z=-1.2 to z=-30: near vertex normal +y (red), far vertices +z (blue) */
    glBegin(GL_TRIANGLES);
    glNormal3f(0, 1, 0);
    glVertex3f(-0.2f, -0.55f, -1.2f);
    glNormal3f(0, 0, 1);
    glVertex3f(14.0f, -6.0f, -30.0f);
    glNormal3f(0, 0.2f, 1);
    glVertex3f(-16.0f, 12.0f, -30.0f);
    glEnd();
    return case_finish();
}
