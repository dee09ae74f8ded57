/* clause: GL 3.2 ProvokingVertex (EXT_provoking_vertex) FIRST for triangles/strips/fans; mesa-behaviour.md §4.1 provoking vertex */
#include "prim.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glShadeModel(GL_FLAT);
    glProvokingVertex(GL_FIRST_VERTEX_CONVENTION);
    /* left third: separate triangles; middle: strip; right: fan */
    static const float v[3][5][2] = {
        {{2.3f, 4.2f}, {19.6f, 6.1f}, {10.4f, 30.2f}, {3.1f, 34.3f}, {19.2f, 36.6f}},
        {{23.2f, 4.3f}, {40.7f, 5.2f}, {22.6f, 30.1f}, {41.3f, 33.4f}, {24.1f, 60.2f}},
        {{52.3f, 4.2f}, {62.2f, 20.3f}, {61.6f, 40.1f}, {52.2f, 60.4f}, {44.1f, 40.6f}},
    };
    static const GLenum modes[3] = {GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN};
    for (int p = 0; p < 3; p++) {
        glBegin(modes[p]);
        for (int i = 0; i < (p == 0 ? 3 : 5); i++) {
            glColor3fv(prim_colour[i + p]);
            glVertex2fv(v[p][i]);
        }
        glEnd();
    }
    GLint pv;
    glGetIntegerv(GL_PROVOKING_VERTEX, &pv);
    printf("GL_PROVOKING_VERTEX: 0x%04x\n", pv);
    return case_finish();
}
