/* clause: GL 3.2 ProvokingVertex FIRST for lines, line strips and polygons; mesa-behaviour.md §4.1 provoking vertex */
#include "prim.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glShadeModel(GL_FLAT);
    glProvokingVertex(GL_FIRST_VERTEX_CONVENTION);
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i < 4; i++) {
        glColor3fv(prim_colour[i]);
        glVertex2f(3.3f + 9.1f * i, 5.2f + (i & 1) * 20.4f);
    }
    glEnd();
    glBegin(GL_POLYGON);
    for (int i = 0; i < 5; i++) {
        glColor3fv(prim_colour[i + 3]);
        glVertex2f(44.3f + 16.2f * cosf(i * 1.2566f), 44.1f + 16.3f * sinf(i * 1.2566f));
    }
    glEnd();
    return case_finish();
}
