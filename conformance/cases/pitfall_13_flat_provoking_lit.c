/* clause: peers.md §4 pitfall 13 (flat-shading provoking vertex); GL 2.1 §2.14.7 table 2.12: a flat lit triangle takes the last vertex's colour (triangles, strips, fans), a polygon the first; mesa-behaviour.md §4.1 */
#include "light_common.h"
static void nv(float nx, float ny, float nz, float x, float y) {
    glNormal3f(nx, ny, nz);
    glVertex3f(x, y, -3);
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 64, 0, 64, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0.25f, 0.25f, 0.25f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_FLAT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_DIFFUSE, 1, 1, 1, 1);
    lc_light4(GL_LIGHT0, GL_DIFFUSE, 0.9f, 0.2f, 0.1f, 1);
    lc_light4(GL_LIGHT0, GL_POSITION, 1, 0, 0.05f, 0);
    lc_light4(GL_LIGHT1, GL_DIFFUSE, 0.1f, 0.3f, 0.9f, 1);
    lc_light4(GL_LIGHT1, GL_POSITION, -1, 0, 0.05f, 0);
    /* normal +x is red, -x is blue, +z is dim */
    glBegin(GL_TRIANGLES);
    nv(-1, 0, 0, 2.3f, 34.2f); nv(0, 0, 1, 29.6f, 34.4f); nv(1, 0, 0, 3.1f, 61.7f);
    glEnd();
    glBegin(GL_TRIANGLE_STRIP);
    nv(1, 0, 0, 34.2f, 34.3f); nv(0, 0, 1, 34.4f, 61.6f); nv(-1, 0, 0, 47.6f, 34.1f); nv(1, 0, 0, 47.3f, 61.8f);
    nv(-1, 0, 0, 61.7f, 34.6f); nv(0, 0, 1, 61.2f, 61.9f);
    glEnd();
    glBegin(GL_TRIANGLE_FAN);
    nv(-1, 0, 0, 16.1f, 16.3f); nv(1, 0, 0, 29.7f, 2.2f); nv(0, 0, 1, 29.4f, 29.8f); nv(-1, 0, 0, 2.3f, 29.6f);
    glEnd();
    glBegin(GL_POLYGON);
    nv(1, 0, 0, 34.3f, 2.4f); nv(-1, 0, 0, 61.6f, 2.2f); nv(-1, 0, 0, 61.8f, 29.7f); nv(0, 0, 1, 34.6f, 29.5f);
    glEnd();
    return case_finish();
}
